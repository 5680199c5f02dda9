// The platform's joints as sensor_msgs/JointState: the names of the URDF's driven joints
// (urdf/free_azimuth_platform.urdf; housings 2, 4, 6 are mimics of 1, 3, 5 with multiplier
// -1, the anti-parallelogram) and their values from the plant's and the pendulums' steps.
// One place, so that the plant, the pendulum node and the visualizer publish the same values.
#pragma once

#include <string>
#include <vector>

#include <sensor_msgs/JointState.h>

#include "free_azimuth_ins/scheme/signals.h"

namespace fai {
namespace ros_io {

const std::vector<std::string>& platformJointNames();  // the gimbals, housings 1, 3, 5
const std::vector<std::string>& pendulumJointNames();  // pendulums 7, 8

// Appends the gimbal angles q1..q3 and the housings' turns (each pair's precession angle
// minus pi/2: the housing's deviation from its neutral position), with their rates.
void appendPlatformJoints(const std::string& prefix, const PlatformState& p,
                          sensor_msgs::JointState* js);
// Appends the pendulums' swing angles theta (7) and psi (8).
void appendPendulumJoints(const std::string& prefix, double theta, double psi,
                          sensor_msgs::JointState* js);

}  // namespace ros_io
}  // namespace fai
