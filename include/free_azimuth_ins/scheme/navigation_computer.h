// The computing device of Fig. 3: latitude phi, longitude lambda and platform azimuth ae from
// the correction moments, assuming the scheme's conditions of 3-deg hold (the platform is
// normal to S and free in azimuth). The platform's inertial rate in its own axes is then
//   omega_x = (N12 + N3) / H,  omega_y = -(N34 + N4) / H,  omega_z = 0.
// Three forms:
//  (a) kSeed: the seed's equations (2.56), with the sign of the second equation corrected
//      (the seed prints +(N34 + N4)/H), solved for the rates:
//        phi' = -(omega_x cos ae + omega_y sin ae)
//        (U + lambda') cos phi = -omega_x sin ae + omega_y cos ae
//        ae' = (U + lambda') sin phi
//      Singular at the poles: inside the polar cap it reports kNearPole (invalid) and, on
//      leaving it, restarts from the direction cosines (kReinitialised).
//  (b) kDirectionCosine: singularity-free, C_PtoI' = C_PtoI [omega x] (Magnus), then
//      C_PtoE = Rz(-U t) C_PtoI; n = C_PtoE e_z gives phi, lambda and y_P gives ae.
//  (c) kKnownCourse: ae(t) known from elsewhere, (2.57) and (2.60) by quadrature:
//        phi' = -(1/H) [(N12 + N3) cos ae - (N34 + N4) sin ae]
//        (U + lambda')^2 = ae'^2 + [(N12 + N3) sin ae + (N34 + N4) cos ae]^2 / H^2
//      The sign of U + lambda' is that of -[(N12 + N3) sin ae + (N34 + N4) cos ae] (it is
//      (U + lambda') cos phi H), or of ae' sin phi where that bracket vanishes.
#pragma once

#include <string>

#include "free_azimuth_ins/math/earth.h"
#include "free_azimuth_ins/scheme/signals.h"

namespace fai {

struct NavigationComputerSpec {
  NavForm form = NavForm::kDirectionCosine;
  double H = 1.0;                            // the pairs' momentum as the computer knows it, N m s
  EarthModel earth;                          // R and U as the computer knows them
  double lat0 = 0.0, lon0 = 0.0, az0 = 0.0;  // initial conditions as it believes them, rad
  double pole_cap = 0.1 * M_PI / 180.0;      // form (a) is reported invalid this near a pole
  int substeps = 1;                          // RK4 substeps per loop step for form (a)
  void validate(const std::string& prefix) const;
};

class NavigationComputer {
 public:
  NavigationComputer(const NavigationComputerSpec& spec, double loop_step);
  NavigationSolution initial() const;
  // Advances over the step of `moments` and returns the solution at its end. `course` is
  // required in the known-course form and ignored otherwise.
  NavigationSolution update(const CorrectionMoments& moments,
                            const PlatformCourse* course = nullptr);

 private:
  Vector3d rate(const CorrectionMoments& m, double s) const;
  NavigationSolution solution() const;

  NavigationComputerSpec spec_;
  double h_;
  int64_t step_ = 0;
  Quaterniond q_PtoI_;     // direction-cosine form (always run: it carries form (a) over
                           // the pole and gives every form's C_PtoE)
  double lat_, lon_, az_;  // forms (a) and (c)
  NavStatus status_ = NavStatus::kOk;
};

}  // namespace fai
