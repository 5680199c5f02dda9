// nav_error_monitor: the computed solution against the truth, and the true platform azimuth
// over the step for the known-course form of the navigation computer.
#pragma once

#include "free_azimuth_ins/signals.h"

namespace free_azimuth_ins {

// Errors at t_k. The platform's angles to the local level follow the seed's Fig. 4 and table
// (2.1): x0 y0 z0 has z0 Up and y0 the horizontal projection of the platform's y axis; alpha
// turns about x0, beta about y, and z_P = (sin b, -sin a cos b, cos a cos b) in x0 y0 z0.
NavErrors computeErrors(const TruthStep& truth, const PlatformStep& platform,
                        const NavSolution& nav, const EarthModel& earth);

// Tilt angles (alpha, beta) of a platform attitude at the Up vector n (same frame).
Eigen::Vector2d levelAngles(const Matrix3d& C_Ptoframe, const Vector3d& n);

// The true platform azimuth over the step (unwrapped near `previous`), from the platform's
// handed-on attitude and the true position.
CourseStep trueCourse(const TruthStep& truth, const PlatformStep& platform, const EarthModel& earth,
                      double previous);

}  // namespace free_azimuth_ins
