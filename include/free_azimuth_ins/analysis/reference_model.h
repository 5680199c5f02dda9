// A second method for the accuracy tests: the same physics as one continuous-time ODE system,
// integrated by an adaptive Dormand-Prince 5(4) method with tight tolerances, restarted at the
// route's breakpoints and reading the truth directly (no loop, no exchange, no Magnus). State:
// the platform quaternion, the integrators N12, N34 and the navigation computer's quaternion
// (direction-cosine form). It models equilibrium pendulums (small-angle or exact, with bias),
// gyro drift and integrator gain errors with ideal gyro pairs (precession angles at pi/2); it
// refuses setups with more than that.
#pragma once

#include <vector>

#include "free_azimuth_ins/loop/closed_loop.h"

namespace fai {

struct ReferenceSample {
  double t = 0.0;
  double position_error = 0.0;  // m
  double tilt = 0.0;            // rad
  double alpha = 0.0, beta = 0.0;
  double lat_nav = 0.0, lon_nav = 0.0, azimuth_nav = 0.0;
  double N12 = 0.0, N34 = 0.0;
};

class ContinuousReference {
 public:
  // Throws std::invalid_argument if the setup uses what the reference does not model.
  explicit ContinuousReference(const LoopSetup& setup, double rtol = 1e-13);
  std::vector<ReferenceSample> run(double duration, double output_interval);
  long stepsTaken() const { return steps_; }
  long stepsRejected() const { return rejected_; }

 private:
  using State = Eigen::Matrix<double, 10, 1>;
  State rhs(double t, const State& y) const;
  ReferenceSample sample(double t, const State& y) const;

  LoopSetup setup_;
  double rtol_;
  long steps_ = 0, rejected_ = 0;
};

}  // namespace fai
