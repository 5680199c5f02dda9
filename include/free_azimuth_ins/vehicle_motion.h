// The truth block: samples a Route for the loop. At each step it hands on the state at t_k and
// the L2 projections over the step of the specific force, the body rate and the Up vector,
// integrated piecewise between the route's breakpoints (see step_poly.h).
#pragma once

#include <memory>

#include "free_azimuth_ins/route.h"
#include "free_azimuth_ins/signals.h"

namespace free_azimuth_ins {

class VehicleMotion {
 public:
  VehicleMotion(std::shared_ptr<const Route> route, const EarthModel& earth, double loop_step);
  TruthStep output(int64_t step) const;
  double time(int64_t step) const { return step * h_; }
  const Route& route() const { return *route_; }
  const EarthModel& earth() const { return earth_; }

 private:
  std::shared_ptr<const Route> route_;
  EarthModel earth_;
  double h_;
};

}  // namespace free_azimuth_ins
