// Small perturbations of the platform about the local level frame x0 y0 z0 (seed, chapter III,
// (3.1)-(3.27)). The vehicle moves at constant velocity (v_x0, v_y0) in the free-azimuth
// local-level frame over a non-rotating sphere S of radius R; alpha is the platform's rotation
// about x0, beta about y (Fig. 4). To first order in alpha, beta, theta, psi (3.18)-(3.21):
//
//   alpha'' + (k/H) alpha = -(k/(g H R)) (v_x0^2 alpha + v_x0 v_y0 beta)        (3.22)
//   beta''  + (k/H) beta  = -(k/(g H R)) (v_x0 v_y0 alpha + v_y0^2 beta)
//
// with g = j - v^2/R the apparent gravity of (3.17) (j the attraction). In scaled time
// t' = t sqrt(k/H) (3.23) this is (3.24); its characteristic equation (3.26)
//   lambda^4 - (2 + v^2/gR) lambda^2 + (1 + v^2/gR) = 0
// has the real roots (3.27) lambda = +-1, +-sqrt(1 + v^2/gR): undamped, stable oscillation.
// The model holds for any k and H; with the tuning (2.48) H = kR/g the physical frequencies
// are sqrt(g/R) (along-track tilt) and sqrt(j/R) (across-track tilt).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace fai {

struct PerturbationParams {
  double R = 6371000.0;         // radius of the sphere S, m
  double j = 9.81;              // gravitational attraction on S, m/s^2
  double k = 1.0;               // correction integrator gain of N12 = k int(theta), N m/(rad s)
  double H = 6371000.0 / 9.81;  // angular momentum of a gyro pair, N m s (tuned at rest)
  double v_x0 = 0.0;            // vehicle velocity over S along x0, m/s
  double v_y0 = 0.0;            // vehicle velocity over S along y0, m/s
  // Throws ConfigError naming the field ("<prefix>.R", ..., "<prefix>.speed").
  void validate(const std::string& prefix = "perturbation") const;
  // H set by the tuning (2.48) H = kR/g with the apparent gravity g = j - v^2/R of (3.17).
  static PerturbationParams tuned(double R, double j, double k, double v_x0, double v_y0);
};

// One normal mode of (3.22): (alpha, beta)(t) = direction * q(t), q'' + omega^2 q = 0.
struct TiltMode {
  double lambda = 0.0;  // positive root of (3.26), the frequency in scaled time t'
  double omega = 0.0;   // physical angular frequency lambda sqrt(k/H), rad/s
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit vector in (alpha, beta)
};

struct TiltInitial {
  double alpha = 0.0, beta = 0.0;          // rad
  double alpha_dot = 0.0, beta_dot = 0.0;  // rad/s
};

struct TiltState {
  double t = 0.0;                          // physical time, s
  double alpha = 0.0, beta = 0.0;          // rad
  double alpha_dot = 0.0, beta_dot = 0.0;  // rad/s
};

// Roots of c4 mu^2 + c2 mu + c0 = 0 (mu = lambda^2), ascending, by the cancellation-free
// formula; the discriminant is formed with fma so a (near-)double root keeps full accuracy.
// Throws std::domain_error if the roots are complex (c4 must be nonzero).
Eigen::Vector2d solveQuadratic(double c4, double c2, double c0);

class PerturbationModel {
 public:
  explicit PerturbationModel(const PerturbationParams& p);

  const PerturbationParams& params() const { return p_; }
  double g() const { return g_; }          // apparent gravity (3.17), m/s^2
  double speed() const { return v_; }      // v of (3.12), m/s
  double epsilon() const { return eps_; }  // v^2 / (g R), the coupling of (3.24)
  double kOverH() const { return p_.k / p_.H; }
  double timeScale() const;  // sqrt(H/k) of (3.23): t = t' sqrt(H/k), s

  // (3.22) as alpha'' = -K [alpha, beta]^T, K = (k/H) (I + v v^T / (g R)), 1/s^2.
  Eigen::Matrix2d K() const;

  // (3.26): coefficients (c4, c2, c0) of c4 lambda^4 + c2 lambda^2 + c0.
  Eigen::Vector3d characteristicCoefficients() const;
  // Roots ordered as (3.27): (+l1, -l1, +l3, -l3), l1 <= l3, scaled-time frequencies.
  Eigen::Vector4d rootsNumeric() const;     // (3.26) solved as a quadratic in lambda^2
  Eigen::Vector4d rootsClosedForm() const;  // (3.27): l1 = 1, l3 = sqrt(1 + v^2/gR)

  // Tilt axis perpendicular to the velocity (lambda = 1): the platform tilts along track.
  // At v = 0 the modes are degenerate; the convention is then direction (0, 1).
  TiltMode alongTrackMode() const;
  // Tilt axis along the velocity (lambda = sqrt(1 + v^2/gR)): across-track tilt.
  // At v = 0 the convention is direction (1, 0).
  TiltMode acrossTrackMode() const;

  // Exact solution of (3.22) at physical time t (s from the initial instant) by modal
  // decomposition: each mode coordinate q = e . x obeys q'' + omega^2 q = 0.
  TiltState state(const TiltInitial& x0, double t) const;

 private:
  PerturbationParams p_;
  double v_ = 0.0, g_ = 0.0, eps_ = 0.0;
  Eigen::Vector2d along_v_ = Eigen::Vector2d::UnitX();  // unit velocity direction
};

}  // namespace fai
