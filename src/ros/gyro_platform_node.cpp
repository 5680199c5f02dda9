#include "free_azimuth_ins/ros/gyro_platform_node.h"

#include <cmath>

#include "free_azimuth_ins/ros/joint_states.h"
#include "free_azimuth_ins/ros/node_params.h"

namespace fai {
namespace ros_io {

GyroPlatformNode::GyroPlatformNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : SuiteNode(nh, pnh, "gyro_platform"),
      plant_(makeGyroPlatform(setup_)),
      truth_q_(topics::kTruth, every_step_),
      moments_q_(topics::kMoments, every_step_) {
  const bool known_course = scenario_.nav_form == NavForm::kKnownCourse;
  params_.load(gyroPlatformParams(),
               {{"joint_state_interval", scenario_.output_interval},
                {"state_subscribers", links(known_course ? 2 : 1, topics::kPlatform)},
                {"sample_subscribers", links(1, topics::kPlatformSample)},
                {"tf_interval", scenario_.output_interval}},
               setup_.h);
  progress_every_ = params_.integer("progress_every");
  joint_stride_ =
      std::max<int64_t>(1, std::llround(params_.number("joint_state_interval") / setup_.h));
  prefix_ = params_.text("joint_prefix");
  platform_frame_ = params_.text("platform_frame");
  earth_frame_ = params_.text("earth_frame");
  true_platform_frame_ = params_.text("true_platform_frame");
  tf_steps_ = makeTfSteps(params_.boolean("publish_tf"), params_.number("tf_interval"), setup_.h,
                          last_step_);
  if (tf_steps_.stride > 0)
    tf_.reset(new tf2_ros::TransformBroadcaster);
  const int state_subs = params_.integer("state_subscribers");
  const int sample_subs = params_.integer("sample_subscribers");
  const int queue = queue_size_;
  state_pub_ = GatedPublisher<msg::PlatformState>(
      nh_.advertise<msg::PlatformState>(topics::kPlatform, outQueue(queue)), state_subs);
  sample_pub_ = GatedPublisher<msg::PlatformState>(
      nh_.advertise<msg::PlatformState>(topics::kPlatformSample, outQueue(queue)), sample_subs);
  progress_pub_ = GatedPublisher<msg::LoopProgress>(
      nh_.advertise<msg::LoopProgress>(topics::kPlatformProgress, outQueue(100)),
      1);  // only vehicle_motion listens: recorders leave flow control out
  joints_pub_ = GatedPublisher<sensor_msgs::JointState>(
      nh_.advertise<sensor_msgs::JointState>(topics::kJointStates, outQueue(100)),
      links(0, topics::kJointStates));
  truth_sub_ =
      subscribeSteps<msg::VehicleTruth>(topics::kTruth, &truth_q_, queue, [this] { process(); });
  moments_sub_ = subscribeSteps<msg::CorrectionMoments>(topics::kMoments, &moments_q_, queue,
                                                        [this] { process(); });
  gate(&state_pub_);
  gate(&sample_pub_);
  gate(&progress_pub_);
  gate(&joints_pub_);
  finishSetup();
}

void GyroPlatformNode::process() {
  const Busy busy(&busy_);
  if (!busy.entered())
    return;  // the running loop takes what has arrived
  for (;;) {
    if (!output_done_) {
      if (!truth_q_.has(k_))
        return;
      const PlatformState p = plant_.output(truth_q_.front());
      boost::shared_ptr<msg::PlatformState> m(new msg::PlatformState);
      toMsg(p, m.get());
      m->header.frame_id = platform_frame_;
      state_pub_.publish(m);
      if (isSample(k_))
        sample_pub_.publish(m);
      if (k_ % joint_stride_ == 0 || k_ == last_step_)
        publishJoints(p);
      if (tf_steps_.contains(k_)) {
        // The true platform in the Earth frame, C_PtoE = C_EtoI(t)^T C_PtoI, at the vehicle.
        const VehicleTruth& truth = truth_q_.front();
        const Matrix3d C_PtoE = setup_.earth.C_EtoI(p.t).transpose() * p.q_PtoI.toRotationMatrix();
        tf_->sendTransform(tfTransform(earth_frame_, true_platform_frame_, m->header.stamp,
                                       truePosition_E(setup_.earth, truth.state), C_PtoE));
      }
      output_done_ = true;
      progressed(k_);
      if (k_ % progress_every_ == 0 || k_ == last_step_) {
        const boost::shared_ptr<msg::LoopProgress> pr(
            new msg::LoopProgress);  // by pointer: no copy
        pr->header.stamp = m->header.stamp;
        pr->step = k_;
        pr->node = name_;
        progress_pub_.publish(pr);
      }
    }
    if (k_ == last_step_ || !moments_q_.has(k_))
      return;
    plant_.advance(moments_q_.front(), truth_q_.front());
    truth_q_.pop();
    moments_q_.pop();
    ++k_;
    output_done_ = false;
  }
}

void GyroPlatformNode::publishJoints(const PlatformState& p) {
  const boost::shared_ptr<sensor_msgs::JointState> msg(new sensor_msgs::JointState);
  sensor_msgs::JointState& js = *msg;
  js.header.stamp = ros::Time(p.t);
  appendPlatformJoints(prefix_, p, &js);
  joints_pub_.publish(msg);
}

std::string GyroPlatformNode::waitingFor() const {
  if (!state_pub_.open())
    return "subscribers on " + state_pub_.topic() + " (pendulum_sensors)";
  if (!output_done_)
    return "step " + std::to_string(k_) + " on " + truth_sub_.getTopic() +
           publisherNote(truth_sub_);
  if (k_ < last_step_)
    return "step " + std::to_string(k_) + " on " + moments_sub_.getTopic() +
           publisherNote(moments_sub_);
  return "";
}

}  // namespace ros_io
}  // namespace fai
