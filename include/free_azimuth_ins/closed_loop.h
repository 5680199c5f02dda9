// The closed-loop stepping routine: couples the blocks at a fixed loop rate exactly the way
// the ROS nodes do. Each block sees only the other blocks' outputs, exchanged once per step:
//
//   vehicle_motion(k) -> gyro_platform.output(k) -> pendulum_sensors(k)
//     -> correction_integrators(k) -> gyro_platform.advance(k -> k+1),
//                                     navigation_computer(k -> k+1)
//
// What is handed on is a polynomial over the step (step_poly.h): the plant hands on its
// attitude's Taylor expansion, the truth and the pendulums the L2 projection of their signals,
// the integrators the exact integral of the pendulum polynomial. The loop therefore closes
// once per step without the first-order error of a zero-order hold.
#pragma once

#include <memory>

#include "free_azimuth_ins/correction_integrators.h"
#include "free_azimuth_ins/error_monitor.h"
#include "free_azimuth_ins/gyro_platform.h"
#include "free_azimuth_ins/navigation_computer.h"
#include "free_azimuth_ins/pendulums.h"
#include "free_azimuth_ins/scenario.h"
#include "free_azimuth_ins/vehicle_motion.h"

namespace free_azimuth_ins {

// Everything at one time t_k.
struct LoopSample {
  TruthStep truth;
  PlatformStep platform;
  PendulumStep pendulums;
  CorrectionStep moments;
  NavSolution nav;
  NavErrors errors;
};

// The blocks' configurations derived from a scenario: initial platform attitude, the constant
// moments (2.45)/(2.61), the believed initial conditions. Nodes and the batch loop share it.
struct LoopSetup {
  std::shared_ptr<const Route> route;
  EarthModel earth;
  double h = 0.01;
  int exchange_order = 3;
  bool exchange_moments_only = false;
  Quaterniond q_PtoI0;
  GyroPlatformSpec gyro;
  PendulumSpec pendulum;
  IntegratorSpec integrators;
  NavigationSpec navigation;
};
LoopSetup makeLoopSetup(const Scenario& s);
// The moments on the pairs' precession axes at t = 0.
Vector3d initialMoments(const LoopSetup& setup);

// What a block hands on at the given exchange order (3: unchanged; 1, 0: first/zero-order hold).
TruthStep exchanged(const TruthStep& m, int order);
PlatformStep exchanged(const PlatformStep& m, int order);
PendulumStep exchanged(const PendulumStep& m, int order);
CorrectionStep exchanged(const CorrectionStep& m, int order);

class ClosedLoop {
 public:
  explicit ClosedLoop(const Scenario& scenario);
  explicit ClosedLoop(const LoopSetup& setup);
  // Computes every block's output at t_k, advances the loop to t_{k+1}, returns the t_k sample.
  const LoopSample& step();
  int64_t stepIndex() const { return k_; }
  double time() const { return k_ * setup_.h; }
  const LoopSetup& setup() const { return setup_; }

 private:
  LoopSetup setup_;
  VehicleMotion vehicle_;
  GyroPlatform plant_;
  Pendulums pendulums_;
  CorrectionIntegrators integrators_;
  NavigationComputer nav_;
  NavSolution nav_now_;
  double course_prev_ = 0.0;
  int64_t k_ = 0;
  LoopSample sample_;
};

}  // namespace free_azimuth_ins
