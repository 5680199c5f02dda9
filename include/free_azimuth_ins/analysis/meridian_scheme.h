// Chapter I of the seed: a platform with one pendulum, moving along a meridian (a great circle)
// of a non-rotating sphere S of radius R. The platform turns at psi' = M/H (1.1) under the
// correction moment M = k1 * integral(alpha + theta) dt + m (1.2), k^2 = k1/H; alpha = phi - psi
// is the tilt of its perpendicular from the true vertical, phi = s/R (1.6), and theta the
// pendulum's deflection from the true vertical, tan(theta) = s''/(j - v^2/R) (1.7) or, small,
// theta = s''/g (1.8). Then alpha'' + k^2 alpha = (1/R - k^2/g) s'' (1.10), and Schuler tuning
// k = sqrt(g/R) (1.11) with psi0 = s(0)/R, m = (H/R) s'(0) (1.20) gives alpha == 0.
//
// Two independent methods: MeridianScheme runs the closed loop the way the chapter-II loop
// runs (blocks exchanging step polynomials, step_poly.h); MeridianPrediction solves (1.10) in
// closed form.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "free_azimuth_ins/math/step_poly.h"
#include "free_azimuth_ins/scheme/exchange.h"

namespace fai {

// ---------------------------------------------------------------------------------------------
// The truth s(t): jerk-limited motion along the meridian, pieces of constant jerk.

struct MeridianLeg {
  enum class Type { kCruise, kSpeedChange };
  Type type = Type::kCruise;
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double duration = kUnset;      // s (cruise)
  double to_speed = kUnset;      // m/s (speed_change)
  double acceleration = kUnset;  // m/s^2, magnitude of the acceleration or deceleration (> 0)

  static MeridianLeg cruise(double duration);
  static MeridianLeg speedChange(double to_speed, double acceleration);
};

struct MeridianProfileSpec {
  double s0 = 0.0;        // m, distance run at t = 0 (s(0) of (1.16))
  double v0 = 0.0;        // m/s, s'(0) (>= 0: the platform runs one way along the meridian)
  double jerk_max = 0.5;  // m/s^3, the limit on |s'''| during speed changes
  std::vector<MeridianLeg> legs;
  void validate(const std::string& prefix = "meridian") const;  // throws ConfigError
};

class MeridianProfile {
 public:
  struct State {
    double s = 0.0, v = 0.0, a = 0.0, jerk = 0.0;  // s, s', s'', s'''
  };
  // s = s0 + v0 tau + a0 tau^2 / 2 + jerk tau^3 / 6 on [t0, t1), tau = t - t0.
  struct Piece {
    double t0 = 0.0, t1 = 0.0;
    double s0 = 0.0, v0 = 0.0, a0 = 0.0, jerk = 0.0;
  };

  explicit MeridianProfile(const MeridianProfileSpec& spec);  // throws ConfigError
  // Before t = 0 and after the last leg: constant speed (s'' = s''' = 0).
  State at(double t) const;
  double endTime() const { return t_end_; }
  const std::vector<Piece>& pieces() const { return pieces_; }
  // Times where s''' jumps (piece boundaries and the end), sorted ascending.
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  // The breakpoints strictly inside (t0, t1): a pointer into breakpoints() and their count.
  const double* breakpointsIn(double t0, double t1, int* count) const;

 private:
  std::vector<Piece> pieces_;
  std::vector<double> breakpoints_;
  double t_end_ = 0.0;
  State end_;
};

// ---------------------------------------------------------------------------------------------
// The scheme's parameters.

struct MeridianSchemeSpec {
  enum class Pendulum { kSmallAngle, kExact };
  double R = 6371000.0;        // m, radius of S
  double j = 9.81;             // m/s^2, attraction (the exact pendulum (1.7))
  double g = 9.81;             // m/s^2, the scheme's constant of (1.8), (1.11)
  double H = 1.0;              // N m s, the gyro's angular momentum
  std::optional<double> k1;    // N m / (rad s); unset: tuned (1.11), k1 = H g / R
  std::optional<double> m;     // N m; unset: (1.20), m = (H/R) s'(0)
  std::optional<double> psi0;  // rad; unset: (1.20), psi0 = s(0)/R
  Pendulum pendulum = Pendulum::kSmallAngle;
  double loop_rate = 100.0;  // Hz
  // The library's polynomial exchange, or a zero- or first-order hold of every exchanged
  // signal, for comparison.
  ExchangeOrder exchange_order = ExchangeOrder::kStepPolynomial;
  void validate(const std::string& prefix = "meridian.scheme") const;  // throws ConfigError
};

// k1, m and psi0 with the defaults of (1.11) and (1.20) filled in from the profile's start.
struct MeridianParameters {
  double k1 = 0.0, m = 0.0, psi0 = 0.0;
  double k = 0.0;  // sqrt(k1 / H)
};
MeridianParameters resolveParameters(const MeridianSchemeSpec& spec,
                                     const MeridianProfile& profile);

// ---------------------------------------------------------------------------------------------
// The closed loop: truth, pendulum, integrator and platform blocks stepped at the loop rate,
// each seeing only the others' step polynomials.

struct MeridianSample {
  double t = 0.0;
  double alpha = 0.0;  // rad, true tilt s/R - psi
  double psi = 0.0;    // rad
  double M = 0.0;      // N m, total correction moment k1 * integral(alpha + theta) + m
};

class MeridianScheme {
 public:
  MeridianScheme(const MeridianSchemeSpec& spec, const MeridianProfile& profile);
  void step();
  double time() const { return static_cast<double>(step_) * h_; }
  int64_t steps() const { return step_; }
  double loopStep() const { return h_; }
  double alpha() const;  // true: s(t)/R - psi(t)
  double psi() const { return psi_; }
  double M() const { return M_int_ + params_.m; }
  const MeridianParameters& parameters() const { return params_; }
  // Steps to (the step nearest) t_end, recording a sample now and every output_interval
  // (rounded to whole steps, at least one).
  std::vector<MeridianSample> run(double t_end, double output_interval);

 private:
  StepPoly3 truthStep(double t) const;
  double pendulumAngle(double a, double v) const;
  StepPoly1 pendulumStep(const StepPoly3& truth, const StepPoly1& psi) const;

  MeridianSchemeSpec spec_;
  MeridianProfile profile_;  // a copy: the truth block owns its motion
  MeridianParameters params_;
  double h_;
  int64_t step_ = 0;
  // Platform: psi and its first two rates at t_k (from the last handed-on moment polynomial).
  double psi_ = 0.0, psi_dot_ = 0.0, psi_ddot_ = 0.0;
  double M_int_ = 0.0;  // integrator: k1 * integral(alpha + theta) from 0 to t_k
};

// ---------------------------------------------------------------------------------------------
// The "second method": (1.10) solved in closed form, independent of the loop. Exact for the
// small-angle pendulum (1.8), to which (1.10) belongs.

class MeridianPrediction {
 public:
  MeridianPrediction(const MeridianSchemeSpec& spec, const MeridianProfile& profile);
  // alpha0 cos kt + (alpha0dot / k) sin kt + (c / k) int_0^t sin k(t - tau) s''(tau) dtau,
  // c = 1/R - k^2/g, the integral closed-form piece by piece (s'' is linear on each).
  double alpha(double t) const;
  double alpha0() const { return alpha0_; }        // (1.16)
  double alpha0dot() const { return alpha0dot_; }  // (1.18)
  double k() const { return k_; }

 private:
  MeridianProfile profile_;
  double k_, c_, alpha0_, alpha0dot_;
};

}  // namespace fai
