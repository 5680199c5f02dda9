// vehicle_motion: the truth. Publishes the vehicle's motion for every loop step, running ahead
// of the loop by a bounded window (the truth depends on nothing), paced by the plant's and the
// monitor's progress, optionally at a real-time factor; publishes /clock (simulated time).
#pragma once

#include <map>
#include <memory>

#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_ros/transform_broadcaster.h>

#include "free_azimuth_ins/ros/standard_outputs.h"
#include "free_azimuth_ins/ros/suite_node.h"
#include "free_azimuth_ins/scheme/vehicle_motion.h"

namespace fai {
namespace ros_io {

class VehicleMotionNode : public SuiteNode {
 public:
  VehicleMotionNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool done() const override { return next_ > last_step_ && truth_pub_.held() == 0; }

 protected:
  std::string waitingFor() const override;
  void addDiagnostics(diagnostic_msgs::DiagnosticStatus* st) const override;

 private:
  void pump();
  void publishStep(int64_t k);

  VehicleMotion vehicle_;
  GatedPublisher<msg::VehicleTruth> truth_pub_, sample_pub_;
  GatedPublisher<sensor_msgs::NavSatFix> fix_pub_;
  ros::Publisher clock_pub_;
  ros::Subscriber progress_sub_, errors_sub_;
  int64_t recorder_window_ = 2000;  // steps ahead of the slowest recorder's acknowledgement
  ros::WallTimer pump_timer_;
  int64_t next_ = 0, plant_done_ = -1, monitor_done_ = -1;
  int64_t window_ = 200, monitor_window_ = 0;
  bool pace_plant_ = true, pace_monitor_ = true;
  double clock_period_ = 0.1, next_clock_ = 0.0;
  std::string earth_frame_, fix_frame_, base_frame_, enu_frame_;
  // tf2: earth -> base_link (the true body), earth -> enu (the true local level).
  TfSteps tf_steps_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  ros::WallTime start_wall_;
  bool started_ = false;
};

}  // namespace ros_io
}  // namespace fai
