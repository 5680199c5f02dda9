#include "free_azimuth_ins/ros/pendulum_sensors_node.h"

#include "free_azimuth_ins/ros/joint_states.h"
#include "free_azimuth_ins/ros/node_params.h"

namespace fai {
namespace ros_io {

PendulumSensorsNode::PendulumSensorsNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : SuiteNode(nh, pnh, "pendulum_sensors"),
      pendulums_(makePendulumSensors(setup_)),
      truth_q_(topics::kTruth, every_step_),
      platform_q_(topics::kPlatform, every_step_) {
  params_.load(pendulumSensorsParams(),
               {{"joint_state_interval", scenario_.output_interval},
                {"angles_subscribers", links(1, topics::kPendulums)},
                {"sample_subscribers", links(1, topics::kPendulumsSample)}},
               setup_.h);
  joint_stride_ =
      std::max<int64_t>(1, std::llround(params_.number("joint_state_interval") / setup_.h));
  prefix_ = params_.text("joint_prefix");
  platform_frame_ = params_.text("platform_frame");
  const int angle_subs = params_.integer("angles_subscribers");
  const int sample_subs = params_.integer("sample_subscribers");
  const int queue = queue_size_;
  angles_pub_ = GatedPublisher<msg::PendulumAngles>(
      nh_.advertise<msg::PendulumAngles>(topics::kPendulums, outQueue(queue)), angle_subs);
  sample_pub_ = GatedPublisher<msg::PendulumAngles>(
      nh_.advertise<msg::PendulumAngles>(topics::kPendulumsSample, outQueue(queue)), sample_subs);
  joints_pub_ = GatedPublisher<sensor_msgs::JointState>(
      nh_.advertise<sensor_msgs::JointState>(topics::kJointStates, outQueue(100)),
      links(0, topics::kJointStates));
  truth_sub_ =
      subscribeSteps<msg::VehicleTruth>(topics::kTruth, &truth_q_, queue, [this] { process(); });
  platform_sub_ = subscribeSteps<msg::PlatformState>(topics::kPlatform, &platform_q_, queue,
                                                     [this] { process(); });
  gate(&angles_pub_);
  gate(&sample_pub_);
  gate(&joints_pub_);
  finishSetup();
}

void PendulumSensorsNode::process() {
  const Busy busy(&busy_);
  if (!busy.entered())
    return;  // the running loop takes what has arrived
  while (k_ <= last_step_ && truth_q_.has(k_) && platform_q_.has(k_)) {
    const PendulumAngles p = pendulums_.update(platform_q_.front(), truth_q_.front());
    truth_q_.pop();
    platform_q_.pop();
    boost::shared_ptr<msg::PendulumAngles> m(new msg::PendulumAngles);
    toMsg(p, m.get());
    m->header.frame_id = platform_frame_;
    angles_pub_.publish(m);
    if (isSample(k_))
      sample_pub_.publish(m);
    if (k_ % joint_stride_ == 0 || k_ == last_step_) {
      const boost::shared_ptr<sensor_msgs::JointState> js(new sensor_msgs::JointState);
      js->header.stamp = m->header.stamp;
      appendPendulumJoints(prefix_, p.theta, p.psi, js.get());
      joints_pub_.publish(js);
    }
    progressed(k_);
    ++k_;
  }
}

std::string PendulumSensorsNode::waitingFor() const {
  if (!angles_pub_.open())
    return "subscribers on " + angles_pub_.topic() + " (correction_integrators)";
  if (k_ > last_step_)
    return "";
  if (!truth_q_.has(k_))
    return "step " + std::to_string(k_) + " on " + truth_sub_.getTopic() +
           publisherNote(truth_sub_);
  return "step " + std::to_string(k_) + " on " + platform_sub_.getTopic() +
         publisherNote(platform_sub_);
}

}  // namespace ros_io
}  // namespace fai
