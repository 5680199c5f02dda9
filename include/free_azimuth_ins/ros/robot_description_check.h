// The platform_visualizer's start-up check of robot_description, as a pure function: the URDF
// that robot_state_publisher and rviz draw must match what the suite publishes on
// joint_states, or the model would silently show joints at zero. No ROS: the node reads the
// parameter and reports what this finds (test/test_robot_description.cpp tests it).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fai {
namespace ros_io {

// What the URDF must agree with.
struct RobotDescriptionExpectation {
  std::vector<std::string> joints;  // the joints the suite publishes, without the prefix
  std::string prefix;               // ~joint_prefix, prepended to each of them
  std::string root_link;            // ~base_frame: the body, placed in the Earth frame
  std::string platform_link;        // ~platform_frame: the platform, where the close-up draws
};

// One problem, in ConfigError's terms: the value at fault (the joint or link named) and what
// was expected of it.
struct RobotDescriptionProblem {
  std::string what;
  std::string why;
};

// The problems of a robot description (nullopt: the parameter is missing), in the order the
// checks run: the parse (a failure stops there), the URDF's movable joints that nobody
// publishes (by name), the published joints missing, fixed or mimic in the URDF (in the
// published order), the root link, the platform link. Empty: the description is good.
std::vector<RobotDescriptionProblem> robotDescriptionProblems(
    const std::optional<std::string>& urdf_xml, const RobotDescriptionExpectation& expected);

// Throws ConfigError for the parameter `param` (its resolved name) naming the first problem,
// and the others after it; returns when there is none.
void checkRobotDescription(const std::string& param, const std::optional<std::string>& urdf_xml,
                           const RobotDescriptionExpectation& expected);

}  // namespace ros_io
}  // namespace fai
