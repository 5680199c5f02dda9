// pendulum_sensors: pendulums 7 and 8 on the platform, from the platform's attitude over the
// step and the specific force of the vehicle's motion (both handed on per step).
#pragma once

#include <sensor_msgs/JointState.h>

#include "free_azimuth_ins/ros/suite_node.h"
#include "free_azimuth_ins/scheme/pendulum_sensors.h"

namespace fai {
namespace ros_io {

class PendulumSensorsNode : public SuiteNode {
 public:
  PendulumSensorsNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool done() const override { return k_ > last_step_; }

 protected:
  std::string waitingFor() const override;

 private:
  void process();
  PendulumSensors pendulums_;
  StepQueue<VehicleTruth> truth_q_;
  StepQueue<PlatformState> platform_q_;
  StepInput truth_sub_, platform_sub_;
  GatedPublisher<msg::PendulumAngles> angles_pub_, sample_pub_;
  GatedPublisher<sensor_msgs::JointState> joints_pub_;
  int64_t k_ = 0, joint_stride_ = 1;
  std::string prefix_, platform_frame_;
};

}  // namespace ros_io
}  // namespace fai
