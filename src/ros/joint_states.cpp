#include "free_azimuth_ins/ros/joint_states.h"

#include <cmath>

namespace fai {
namespace ros_io {

const std::vector<std::string>& platformJointNames() {
  static const std::vector<std::string> names = {"outer_gimbal_joint", "middle_gimbal_joint",
                                                 "inner_gimbal_joint", "housing_1_joint",
                                                 "housing_3_joint",    "housing_5_joint"};
  return names;
}

const std::vector<std::string>& pendulumJointNames() {
  static const std::vector<std::string> names = {"pendulum_7_joint", "pendulum_8_joint"};
  return names;
}

void appendPlatformJoints(const std::string& prefix, const PlatformState& p,
                          sensor_msgs::JointState* js) {
  for (const auto& n : platformJointNames())
    js->name.push_back(prefix + n);
  const double position[6] = {p.gimbal.x(),
                              p.gimbal.y(),
                              p.gimbal.z(),
                              p.precession.x() - M_PI / 2,
                              p.precession.y() - M_PI / 2,
                              p.precession.z() - M_PI / 2};
  const double velocity[6] = {p.gimbal_rate.x(),     p.gimbal_rate.y(),     p.gimbal_rate.z(),
                              p.precession_rate.x(), p.precession_rate.y(), p.precession_rate.z()};
  js->position.insert(js->position.end(), position, position + 6);
  js->velocity.insert(js->velocity.end(), velocity, velocity + 6);
}

void appendPendulumJoints(const std::string& prefix, double theta, double psi,
                          sensor_msgs::JointState* js) {
  for (const auto& n : pendulumJointNames())
    js->name.push_back(prefix + n);
  js->position.push_back(theta);
  js->position.push_back(psi);
}

}  // namespace ros_io
}  // namespace fai
