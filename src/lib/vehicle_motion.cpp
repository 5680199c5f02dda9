#include "free_azimuth_ins/vehicle_motion.h"

#include <stdexcept>

#include "free_azimuth_ins/config_error.h"

namespace free_azimuth_ins {

VehicleMotion::VehicleMotion(std::shared_ptr<const Route> route, const EarthModel& earth,
                             double loop_step)
    : route_(std::move(route)), earth_(earth), h_(loop_step) {
  if (!route_)
    throw std::invalid_argument("vehicle_motion: no route");
  earth_.validate();
  requirePositive("loop step", loop_step);
}

TruthStep VehicleMotion::output(int64_t step) const {
  TruthStep out;
  out.step = step;
  out.t = step * h_;
  out.h = h_;
  out.state = route_->at(out.t);
  out.inertial = toInertial(out.state, earth_);
  double bp[8];
  const int nbp = route_->breakpointsIn(out.t, out.t + h_, bp, 8);
  // One route evaluation per quadrature node serves all three projections.
  Vector3d cache_f[36], cache_w[36], cache_n[36];
  int calls = 0;
  auto eval = [&](double t) {
    const InertialKinematics k = toInertial(route_->at(t, false), earth_);
    cache_f[calls] = k.f_I;
    cache_w[calls] = k.omega_IB_B;
    cache_n[calls] = k.n_I;
    return cache_f[calls++];
  };
  out.f_I = projectCubic<3>(out.t, h_, bp, nbp, eval);
  int replay = 0;
  out.omega_IB_B = projectCubic<3>(out.t, h_, bp, nbp, [&](double) { return cache_w[replay++]; });
  replay = 0;
  out.n_I = projectCubic<3>(out.t, h_, bp, nbp, [&](double) { return cache_n[replay++]; });
  return out;
}

}  // namespace free_azimuth_ins
