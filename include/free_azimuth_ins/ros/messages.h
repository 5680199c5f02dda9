// Library structs <-> ROS messages. Lossless (doubles copied bit for bit, matrices as 9
// numbers), so a node suite gives bit-identical results to the library's batch loop. Every
// fromMsg checks that all numbers are finite and names the first field that is not.
#pragma once

#include <string>

#include <free_azimuth_ins/CorrectionMoments.h>
#include <free_azimuth_ins/LoopProgress.h>
#include <free_azimuth_ins/NavigationErrors.h>
#include <free_azimuth_ins/NavigationSolution.h>
#include <free_azimuth_ins/PendulumAngles.h>
#include <free_azimuth_ins/PlatformCourse.h>
#include <free_azimuth_ins/PlatformState.h>
#include <free_azimuth_ins/VehicleTruth.h>

#include "free_azimuth_ins/signals.h"

namespace free_azimuth_ins {
namespace ros_io {

void toMsg(const TruthStep& in, VehicleTruth* out);
void toMsg(const PlatformStep& in, PlatformState* out);
void toMsg(const PendulumStep& in, free_azimuth_ins::PendulumAngles* out);
void toMsg(const CorrectionStep& in, free_azimuth_ins::CorrectionMoments* out);
void toMsg(const free_azimuth_ins::NavSolution& in, NavigationSolution* out);
void toMsg(const CourseStep& in, PlatformCourse* out);
void toMsg(const NavErrors& in, NavigationErrors* out);

// false (and *bad names the field) when a number is not finite or a field is malformed.
bool fromMsg(const VehicleTruth& in, TruthStep* out, std::string* bad);
bool fromMsg(const PlatformState& in, PlatformStep* out, std::string* bad);
bool fromMsg(const free_azimuth_ins::PendulumAngles& in, PendulumStep* out, std::string* bad);
bool fromMsg(const free_azimuth_ins::CorrectionMoments& in, CorrectionStep* out, std::string* bad);
bool fromMsg(const NavigationSolution& in, free_azimuth_ins::NavSolution* out, std::string* bad);
bool fromMsg(const PlatformCourse& in, CourseStep* out, std::string* bad);

NavForm navFormFromName(const std::string& s, bool* ok);
NavStatus navStatusFromName(const std::string& s, bool* ok);

}  // namespace ros_io
}  // namespace free_azimuth_ins
