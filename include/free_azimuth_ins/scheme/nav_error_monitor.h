// nav_error_monitor: the computed solution against the truth, and the true platform azimuth
// over the step for the known-course form of the navigation computer.
#pragma once

#include "free_azimuth_ins/scheme/signals.h"

namespace fai {

// Errors at t_k. The platform's angles to the local level follow the seed's Fig. 4 and table
// (2.1): x0 y0 z0 has z0 Up and y0 the horizontal projection of the platform's y axis; alpha
// turns about x0, beta about y, and z_P = (sin b, -sin a cos b, cos a cos b) in x0 y0 z0.
NavigationErrors computeErrors(const VehicleTruth& truth, const PlatformState& platform,
                               const NavigationSolution& nav, const EarthModel& earth);

// Tilt angles (alpha, beta) of a platform attitude at the Up vector n (same frame).
Eigen::Vector2d levelAngles(const Matrix3d& C_Ptoframe, const Vector3d& n);

// The true platform azimuth over the step (unwrapped near `previous`), from the platform's
// handed-on attitude and the true position.
PlatformCourse trueCourse(const VehicleTruth& truth, const PlatformState& platform,
                          const EarthModel& earth, double previous);

// The monitor block: the errors of each sample, and for the known-course form the true course
// of every step, unwrapped step to step (so it keeps the previous azimuth).
class NavErrorMonitor {
 public:
  NavErrorMonitor(const EarthModel& earth, double initial_azimuth)
      : earth_(earth), course_prev_(initial_azimuth) {}
  NavigationErrors errors(const VehicleTruth& truth, const PlatformState& platform,
                          const NavigationSolution& nav) const {
    return computeErrors(truth, platform, nav, earth_);
  }
  // Steps must come in order.
  PlatformCourse course(const VehicleTruth& truth, const PlatformState& platform) {
    const PlatformCourse c = trueCourse(truth, platform, earth_, course_prev_);
    course_prev_ = c.azimuth.value(1.0).x();
    return c;
  }

 private:
  EarthModel earth_;
  double course_prev_;
};

}  // namespace fai
