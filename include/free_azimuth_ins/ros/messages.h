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
#include <sensor_msgs/NavSatFix.h>

#include "free_azimuth_ins/scheme/signals.h"

namespace fai {
namespace ros_io {

// The package's ROS messages (generated into the package's namespace): msg::PlatformState is
// the message that carries the library's PlatformState, and so on for every block's output.
namespace msg = ::free_azimuth_ins;

void toMsg(const VehicleTruth& in, msg::VehicleTruth* out);
void toMsg(const PlatformState& in, msg::PlatformState* out);
void toMsg(const PendulumAngles& in, msg::PendulumAngles* out);
void toMsg(const CorrectionMoments& in, msg::CorrectionMoments* out);
void toMsg(const NavigationSolution& in, msg::NavigationSolution* out);
void toMsg(const PlatformCourse& in, msg::PlatformCourse* out);
void toMsg(const NavigationErrors& in, msg::NavigationErrors* out);

// false (and *bad names the field) when a number is not finite or a field is malformed.
bool fromMsg(const msg::VehicleTruth& in, VehicleTruth* out, std::string* bad);
bool fromMsg(const msg::PlatformState& in, PlatformState* out, std::string* bad);
bool fromMsg(const msg::PendulumAngles& in, PendulumAngles* out, std::string* bad);
bool fromMsg(const msg::CorrectionMoments& in, CorrectionMoments* out, std::string* bad);
bool fromMsg(const msg::NavigationSolution& in, NavigationSolution* out, std::string* bad);
bool fromMsg(const msg::PlatformCourse& in, PlatformCourse* out, std::string* bad);

// A position as sensor_msgs/NavSatFix (degrees; status FIX, or NO_FIX when `valid` is false),
// by pointer to publish without a copy. lat, lon in rad (geodetic on WGS-84); altitude in m
// above the WGS-84 ellipsoid, as NavSatFix defines it (0 on the sphere S, which has no height).
boost::shared_ptr<sensor_msgs::NavSatFix> makeNavSatFix(const ros::Time& stamp,
                                                        const std::string& frame_id, double lat,
                                                        double lon, double altitude, bool valid);

NavForm navFormFromName(const std::string& s, bool* ok);
NavStatus navStatusFromName(const std::string& s, bool* ok);

}  // namespace ros_io
}  // namespace fai
