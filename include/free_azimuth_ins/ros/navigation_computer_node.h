// navigation_computer: latitude, longitude and platform azimuth from the correction moments,
// in the seed's form, the direction-cosine form or the known-course form (the scenario's
// navigation.form). Publishes the solution for every step (t_0 from the initial conditions,
// then t_{k+1} from the moments of step k) and sensor_msgs/NavSatFix at the output interval.
#pragma once

#include <memory>

#include <sensor_msgs/NavSatFix.h>
#include <tf2_ros/transform_broadcaster.h>

#include "free_azimuth_ins/ros/standard_outputs.h"
#include "free_azimuth_ins/ros/suite_node.h"
#include "free_azimuth_ins/scheme/navigation_computer.h"

namespace fai {
namespace ros_io {

class NavigationComputerNode : public SuiteNode {
 public:
  NavigationComputerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool done() const override { return published_ >= last_step_; }

 protected:
  std::string waitingFor() const override;

 private:
  void process();
  void publish(const fai::NavigationSolution& s);
  NavigationComputer nav_;
  bool known_course_;
  StepQueue<CorrectionMoments> moments_q_;
  StepQueue<PlatformCourse> course_q_;
  StepInput moments_sub_, course_sub_;
  GatedPublisher<msg::NavigationSolution> solution_pub_, sample_pub_;
  GatedPublisher<sensor_msgs::NavSatFix> fix_pub_;
  int64_t published_ = -1;
  std::string earth_frame_, fix_frame_, platform_nav_frame_;
  // tf2: earth -> platform_nav (C_PtoE at the computed position).
  TfSteps tf_steps_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace ros_io
}  // namespace fai
