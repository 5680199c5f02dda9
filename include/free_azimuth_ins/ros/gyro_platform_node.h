// gyro_platform: the plant. For each step k: the platform state at t_k (attitude, precession
// and gimbal angles) from the truth of step k, then, with the correction moments of step k,
// the advance to t_{k+1}. Publishes the gimbal and housing angles as sensor_msgs/JointState
// (names of urdf/free_azimuth_platform.urdf) for robot_state_publisher.
#pragma once

#include <memory>

#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>

#include "free_azimuth_ins/ros/standard_outputs.h"
#include "free_azimuth_ins/ros/suite_node.h"
#include "free_azimuth_ins/scheme/gyro_platform.h"

namespace fai {
namespace ros_io {

class GyroPlatformNode : public SuiteNode {
 public:
  GyroPlatformNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool done() const override { return k_ == last_step_ && output_done_; }

 protected:
  std::string waitingFor() const override;

 private:
  void process();
  void publishJoints(const PlatformState& p);

  GyroPlatform plant_;
  StepQueue<VehicleTruth> truth_q_;
  StepQueue<CorrectionMoments> moments_q_;
  StepInput truth_sub_, moments_sub_;
  GatedPublisher<msg::PlatformState> state_pub_, sample_pub_;
  GatedPublisher<msg::LoopProgress> progress_pub_;
  GatedPublisher<sensor_msgs::JointState> joints_pub_;
  int64_t k_ = 0;
  bool output_done_ = false;
  int progress_every_ = 50;
  int64_t joint_stride_ = 1;
  std::string prefix_, platform_frame_, earth_frame_, true_platform_frame_;
  // tf2: earth -> platform_true (the plant's attitude C_PtoE at t, at the vehicle).
  TfSteps tf_steps_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace ros_io
}  // namespace fai
