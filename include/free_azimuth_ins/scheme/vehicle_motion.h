// The truth block: samples a Route for the loop. At each step it hands on the state at t_k and
// the L2 projections over the step of the specific force, the body rate and the Up vector,
// integrated piecewise between the route's breakpoints with 4-point Gauss-Lobatto rules (see
// step_poly.h): the step's end node is the next step's state at t_k, kept for it.
#pragma once

#include <memory>

#include "free_azimuth_ins/routes/route.h"
#include "free_azimuth_ins/scheme/exchange.h"
#include "free_azimuth_ins/scheme/signals.h"

namespace fai {

class VehicleMotion {
 public:
  // hand_on: the order of the polynomials it hands on (exchange.h).
  VehicleMotion(std::shared_ptr<const Route> route, const EarthModel& earth, double loop_step,
                ExchangeOrder hand_on = ExchangeOrder::kStepPolynomial);
  VehicleTruth output(int64_t step) const;  // any step; fastest in increasing order
  double time(int64_t step) const { return step * h_; }
  const Route& route() const { return *route_; }
  const EarthModel& earth() const { return earth_; }

 private:
  std::shared_ptr<const Route> route_;
  EarthModel earth_;
  double h_;
  ExchangeOrder hand_on_;
  // The full state at the end of the last step sampled (valid when end_step_ >= 0).
  mutable int64_t end_step_ = -1;
  mutable VehicleState end_state_;
  mutable InertialKinematics end_inertial_;
};

}  // namespace fai
