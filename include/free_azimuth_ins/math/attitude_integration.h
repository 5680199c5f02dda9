// Attitude propagation over one step from a body-rate signal: fourth-order Magnus expansion.
// For C' = C [omega x] (omega in body axes) over [0, h]:
//   Omega = integral of omega (3-point Gauss, exact for omega of degree <= 5)
//         + (sqrt(3)/12) h^2 omega(c1) x omega(c2)   (c1,2 = 1/2 -+ sqrt(3)/6, the commutator)
//   C(h) = C(0) exp([Omega x]).
// The integral term carries all of the first-order effect of the correction moments, so it is
// taken with a rule that is exact for the degree-4 moment polynomials the integrators hand on.
#pragma once

#include <cmath>

#include "free_azimuth_ins/math/rotation.h"
#include "free_azimuth_ins/math/step_poly.h"

namespace fai {

// omega(s) returns the body rate at scaled time s in [0, 1] of a step of length h.
template <class OmegaFn>
Vector3d magnusRotationVector(double h, OmegaFn&& omega) {
  Vector3d integral = Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    integral += GaussLegendre3::weight[i] * omega(GaussLegendre3::node[i]);
  const double d = std::sqrt(3.0) / 6.0;
  const Vector3d w1 = omega(0.5 - d), w2 = omega(0.5 + d);
  return h * integral + (std::sqrt(3.0) / 12.0) * h * h * w1.cross(w2);
}

}  // namespace fai
