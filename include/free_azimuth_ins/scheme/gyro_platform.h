// The gyro-platform plant (Fig. 3): platform Pi stabilised about x, y, z by the gyro pairs 1-2,
// 3-4, 5-6, each pair's housings coupled by an anti-parallelogram (precession angles +-delta,
// +-gamma, +-epsilon), with power stabilisation: a motor on each gimbal axis is driven from the
// pairs' angle pick-offs against disturbance torques such as gimbal-bearing friction.
//
// Precession theory (seed, chapter II, 3-deg). The platform's inertial rate follows from the
// moments on the precession axes, (2.19):
//     H sin(delta) omega_x = N12 + N3,   -H sin(gamma) omega_y = N34 + N4,
//    -H sin(epsilon) omega_z = N56 = 0,
// and the precession angles from the angular-momentum balance of the whole assembly, (2.4),
// with the pairs' total momentum H_P = (H cos delta, -H cos gamma, -H cos epsilon) from
// (2.7), (2.12), (2.17):   dH_P/dt + omega x H_P = M   (M: external torque on the platform).
// States are the deviations e = angle - pi/2, so that the ideal pair (e = 0) has exactly zero
// momentum along its axis.
#pragma once

#include <array>
#include <string>

#include "free_azimuth_ins/math/random.h"
#include "free_azimuth_ins/scheme/exchange.h"
#include "free_azimuth_ins/scheme/signals.h"

namespace fai {

struct StabilisationSpec {
  bool enabled = true;
  double kp = 10.0;                  // motor torque per radian of pick-off angle, N m / rad
  double ki = 25.0;                  // integral gain, N m / (rad s)
  double torque_limit = 2.0;         // per motor, N m
  double viscous_friction = 0.0;     // gimbal bearings, N m s / rad
  double coulomb_friction = 0.0;     // gimbal bearings, N m
  double coulomb_rate_scale = 1e-3;  // rad/s: friction = coulomb * tanh(rate / scale)
  void validate(const std::string& prefix) const;
};

struct GyroPlatformSpec {
  double H = 1.0;  // total angular momentum of each pair (H = 2 H^(1,2)), N m s
  // Uncompensated platform drift (gyro drift) about x, y, z, rad/s: torques H * drift on the
  // precession axes. A drift about z breaks "free in azimuth".
  Vector3d drift = Vector3d::Zero();
  // Random drift about x, y, z (math/random.h, rad/s): a constant per run, angle random walk
  // (white rate), bias instability (Gauss-Markov) and rate random walk; held over each loop
  // step and added where `drift` enters. Drawn from the streams of (random, kGyroX..Z).
  std::array<NoiseTerms, 3> noise{};
  RandomSeed random;
  Vector3d initial_precession_error = Vector3d::Zero();  // delta, gamma, epsilon - pi/2, rad
  double gimbal_lock_warning = 10.0 * M_PI / 180.0;      // warn within this of the lock, rad
  StabilisationSpec stabilisation;
  ExchangeOrder hand_on = ExchangeOrder::kStepPolynomial;  // of rotvec_P (exchange.h)
  void validate(const std::string& prefix) const;
  // RK4 substeps per loop step that resolve the pick-off loop and the bearing friction (their
  // fastest rate times the substep at most 0.2); the work of a loop step grows with it.
  double substeps(double loop_step) const;
  // Throws ConfigError naming the setting that makes substeps(loop_step) exceed
  // kMaxGyroSubsteps, with the largest value that fits at this loop step.
  void validateStep(const std::string& prefix, double loop_step) const;
};

// The most substeps a loop step of the plant may take (about 10 us each): bounds the work
// per step, so that a run can always be stopped within a fraction of a second.
constexpr double kMaxGyroSubsteps = 10000;

class GyroPlatform {
 public:
  // N0: the moments on the three pairs' precession axes at t = 0 (N12_0 + N3, N34_0 + N4, N56),
  // known at start because devices 13 and 14 are set from the initial conditions; they give
  // the rate the attitude is extrapolated with over the first step.
  GyroPlatform(const GyroPlatformSpec& spec, const Quaterniond& q_PtoI0, double loop_step,
               const Vector3d& N0 = Vector3d::Zero());

  // The plant's state at t_k (needs the body attitude for the gimbal angles) and its attitude
  // extrapolated over the step from the rate and its derivatives.
  PlatformState output(const VehicleTruth& truth);
  // Advance to t_{k+1} with the correction moments and the body motion over the step.
  void advance(const CorrectionMoments& moments, const VehicleTruth& truth);

  const Quaterniond& attitude() const { return q_PtoI_; }
  int substeps() const { return substeps_; }

 private:
  struct Rates {
    Vector3d e_dot, i_dot;
    Vector3d motor, friction;
    bool saturated;
  };
  Vector3d platformRate(const Vector3d& N, const Vector3d& e) const;
  Rates precessionRates(const Vector3d& e, const Vector3d& integ, const Vector3d& omega_IP_P,
                        const Vector3d& omega_IB_B, const Matrix3d& C_PtoB,
                        const Vector3d& q) const;

  GyroPlatformSpec spec_;
  double h_;
  int substeps_ = 1;
  int64_t step_ = 0;
  Quaterniond q_PtoI_;
  Vector3d e_;      // precession deviations
  Vector3d integ_;  // integral of the pick-off angles (motor PI state)
  Vector3d omega_ = Vector3d::Zero(), omega_dot_ = Vector3d::Zero(), omega_ddot_ = Vector3d::Zero();
  Vector3d gimbal_ = Vector3d::Zero();
  std::array<NoiseProcess, 3> noise_;
  Vector3d noise_rate_ = Vector3d::Zero();  // random drift over the coming step, rad/s
  void drawNoise();
  Rates last_{};
  bool have_gimbal_ = false;
};

}  // namespace fai
