// Pendulums 7 and 8 on the platform (Fig. 3, 5, 6): pendulum 7 swings about the platform's x
// axis (angle theta in the yz plane), pendulum 8 about its y axis (angle psi in the xz plane),
// both from the platform's perpendicular toward the apparent vertical, the direction of minus
// the specific force f_P = C_PtoI^T (a_I - G_I) at the suspension point (2.20)-(2.32).
//   exact equilibrium in its swing plane:  theta = atan2(-f_y, f_z),  psi = atan2(f_x, f_z)
//   seed's small-angle form (2.33):        theta = -f_y / g,          psi = f_x / g
// where g is the scheme's constant (2.27): the small-angle form with the same g as the tuning
// H = kR/g is what makes the ideal scheme exact. Optionally each pendulum is a damped
// second-order system about that equilibrium, with a natural period and a damping ratio.
#pragma once

#include <array>
#include <string>

#include "free_azimuth_ins/math/random.h"
#include "free_azimuth_ins/scheme/exchange.h"
#include "free_azimuth_ins/scheme/signals.h"

namespace fai {

struct PendulumSensorsSpec {
  enum class Model { kSmallAngle, kExact };
  enum class Dynamics { kEquilibrium, kSecondOrder };
  Model model = Model::kSmallAngle;
  Dynamics dynamics = Dynamics::kEquilibrium;
  double g = 9.81;          // the scheme's g of (2.27), (2.33), (2.48), m/s^2
  double period = 1.0;      // natural period of each pendulum (second-order only), s
  double damping = 0.7;     // damping ratio (second-order only)
  double bias_theta = 0.0;  // instrument error of pendulum 7's pick-off, rad
  double bias_psi = 0.0;    // instrument error of pendulum 8's pick-off, rad
  // Random pick-off errors of pendulums 7, 8 (math/random.h, rad): a constant per run, white
  // noise (density rad sqrt(s)) and Gauss-Markov; held over each loop step and added where
  // bias_theta/psi enter. Drawn from the streams of (random, kPendulum7/8).
  std::array<NoiseTerms, 2> noise{};
  RandomSeed random;
  ExchangeOrder hand_on = ExchangeOrder::kStepPolynomial;  // of the angles (exchange.h)
  void validate(const std::string& prefix) const;
  // Second-order dynamics: RK4 substeps per loop step (40 per period of the fastest mode,
  // which for damping > 1 is wn (z + sqrt(z^2 - 1))); 0 at equilibrium.
  double substeps(double loop_step) const;
  // Throws ConfigError naming period when substeps(loop_step) exceeds kMaxPendulumSubsteps,
  // with the shortest period that fits at this loop step.
  void validateStep(const std::string& prefix, double loop_step) const;
};

// The most substeps a loop step of the pendulums may take: bounds the work per step.
constexpr double kMaxPendulumSubsteps = 10000;

// Equilibrium angles (theta, psi) for a specific force in platform axes.
Eigen::Vector2d pendulumEquilibrium(const PendulumSensorsSpec& spec, const Vector3d& f_P);

class PendulumSensors {
 public:
  PendulumSensors(const PendulumSensorsSpec& spec, double loop_step);
  PendulumAngles update(const PlatformState& platform, const VehicleTruth& truth);

 private:
  PendulumSensorsSpec spec_;
  double h_;
  int64_t step_ = 0;
  // Second-order dynamics: angles and rates, started at equilibrium on the first step.
  Eigen::Vector2d angle_ = Eigen::Vector2d::Zero(), rate_ = Eigen::Vector2d::Zero();
  bool started_ = false;
  std::array<NoiseProcess, 2> noise_;
};

}  // namespace fai
