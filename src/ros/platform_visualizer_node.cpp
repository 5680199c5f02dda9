#include "free_azimuth_ins/ros/platform_visualizer_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "free_azimuth_ins/config/scenario_yaml.h"
#include "free_azimuth_ins/math/earth.h"
#include "free_azimuth_ins/ros/joint_states.h"
#include "free_azimuth_ins/ros/suite_node.h"  // topic and parameter names

namespace fai {
namespace ros_io {

namespace {

constexpr double kArcsecPerRad = 180.0 / M_PI * 3600.0;
constexpr double kDegPerRad = 180.0 / M_PI;

// Collects what the URDF parser reports through console_bridge (its only error channel).
class ParserMessages : public console_bridge::OutputHandler {
 public:
  ParserMessages() { console_bridge::useOutputHandler(this); }
  ~ParserMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::string joinNames(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

geometry_msgs::Point point(const Vector3d& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

// Marker colours. The arrows avoid the hues of the platform's materials (blue, red, green,
// gold) so that they read apart from the model (and the screenshot test can tell them apart).
const std_msgs::ColorRGBA kTrueVertical = rgba(1.0f, 1.0f, 1.0f);
const std_msgs::ColorRGBA kApparent7 = rgba(0.0f, 0.9f, 1.0f);
const std_msgs::ColorRGBA kApparent8 = rgba(1.0f, 0.35f, 0.75f);
const std_msgs::ColorRGBA kText = rgba(0.95f, 0.95f, 0.95f);
const std_msgs::ColorRGBA kGlobe = rgba(0.10f, 0.30f, 0.62f, 0.8f);
const std_msgs::ColorRGBA kGraticule = rgba(0.55f, 0.65f, 0.78f, 0.55f);
const std_msgs::ColorRGBA kGraticuleMain = rgba(0.85f, 0.88f, 0.95f, 0.8f);
const std_msgs::ColorRGBA kTrackTrue = rgba(0.10f, 0.90f, 0.20f);
const std_msgs::ColorRGBA kTrackNav = rgba(1.00f, 0.55f, 0.00f);

visualization_msgs::Marker marker(const std::string& frame, const ros::Time& stamp,
                                  const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  return m;
}

geometry_msgs::TransformStamped makeTransform(const std::string& parent, const std::string& child,
                                              const ros::Time& stamp, const Vector3d& r,
                                              const Matrix3d& C_childToParent) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = r.x();
  t.transform.translation.y = r.y();
  t.transform.translation.z = r.z();
  const Quaterniond q(orthonormalize(C_childToParent));
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

bool finite(const Vector3d& v) {
  return v.allFinite();
}

Vector3d vec(const geometry_msgs::Vector3& v) {
  return Vector3d(v.x, v.y, v.z);
}

Matrix3d mat(const boost::array<double, 9>& a) {
  Matrix3d m;
  m << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
  return m;
}

std::string clock(double t) {
  const long s = std::lround(std::floor(t));
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.1f s (%ld:%02ld:%02ld)", t, s / 3600, (s / 60) % 60,
                s % 60);
  return buf;
}

std::string fmt(const char* f, double x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string stripSlash(const std::string& topic) {
  return !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic;
}

}  // namespace

const std::vector<std::string>& publishedJointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v = platformJointNames();
    v.insert(v.end(), pendulumJointNames().begin(), pendulumJointNames().end());
    return v;
  }();
  return names;
}

void checkRobotDescription(const std::string& param, const std::string& urdf_xml,
                           const std::string& prefix, const std::string& base_frame,
                           const std::string& platform_frame) {
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    ParserMessages messages;
    try {
      model = urdf::parseURDF(urdf_xml);
    } catch (const std::exception& e) {
      reason = e.what();
    }
    if (!model && reason.empty())
      reason = messages.text();
  }
  if (!model)
    throw ConfigError(param, "(not a valid URDF)",
                      "the URDF parser says: " + (reason.empty() ? "no reason given" : reason));
  std::set<std::string> published;
  std::vector<std::string> published_list;
  for (const auto& n : publishedJointNames()) {
    published.insert(prefix + n);
    published_list.push_back(prefix + n);
  }
  // A movable joint that nothing drives would sit at 0 and robot_state_publisher would never
  // publish its child: the model would be drawn wrong without a word.
  std::vector<std::string> joint_names;
  for (const auto& j : model->joints_)
    joint_names.push_back(j.first);
  std::sort(joint_names.begin(), joint_names.end());
  for (const auto& name : joint_names) {
    const auto& j = model->joints_.at(name);
    if (j->type == urdf::Joint::FIXED || j->mimic)
      continue;
    if (!published.count(name))
      throw ConfigError(param, "joint '" + name + "'",
                        "a movable joint of the URDF that the suite does not publish on "
                        "joint_states (~joint_prefix '" +
                            prefix + "'); it publishes: " + joinNames(published_list));
  }
  for (const auto& name : published_list) {
    const auto j = model->getJoint(name);
    if (!j)
      throw ConfigError(param, "joint '" + name + "'",
                        "published by the suite on joint_states but not in the URDF (check "
                        "~joint_prefix, now '" +
                            prefix + "')");
    if (j->type == urdf::Joint::FIXED || j->mimic)
      throw ConfigError(param, "joint '" + name + "'",
                        "published by the suite on joint_states but fixed or a mimic joint in "
                        "the URDF");
  }
  if (!model->getRoot() || model->getRoot()->name != base_frame)
    throw ConfigError(param, "root link '" + (model->getRoot() ? model->getRoot()->name : "") + "'",
                      "must be the body frame ~base_frame '" + base_frame +
                          "', the frame this node places in the Earth frame");
  if (!model->getLink(platform_frame))
    throw ConfigError(param, "(no link '" + platform_frame + "')",
                      "must have the platform link named by ~platform_frame");
}

PlatformVisualizerNode::PlatformVisualizerNode(const ros::NodeHandle& nh,
                                               const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), params_(pnh) {
  scenario_ = loadScenarioFile(RosParams::requiredGlobalText(topics::kScenarioParam));
  R_ = scenario_.earth.R;
  h_ = scenario_.loopStep();
  last_step_ = scenario_.steps();

  // Every parameter, validated here.
  const double interval = params_.number("interval", 0.1, h_ * 0.999, 1e6);
  stride_ = std::max<int64_t>(1, std::llround(interval / h_));
  max_rate_ = params_.number("max_rate", 30.0, 0.0, 1000.0);
  globe_rate_ = params_.number("globe_rate", 5.0, 0.01, 1000.0);
  track_interval_ = params_.number("track_interval", 10.0, 0.0, 1e7);
  max_track_points_ = static_cast<size_t>(params_.integer("max_track_points", 5000, 2, 10000000));
  globe_scale_ = params_.number("globe_scale", 1e-6, 1e-12, 1.0);
  globe_marker_size_ = params_.number("globe_marker_size", 0.002, 1e-9, 1e6);
  arrow_length_ = params_.number("arrow_length", 0.40, 0.01, 100.0);
  vertical_gain_ = params_.number("apparent_vertical_gain", 1.0, 1.0, 1e4);
  stale_timeout_ = params_.number("stale_timeout", 2.0, 0.1, 3600.0);
  labels_ = params_.boolean("labels", true);
  housing_gain_ = params_.number("housing_angle_gain", 1.0, 1.0, 1e4);
  const int queue = params_.integer("queue_size", 5, 1, 1000);
  const std::string prefix = params_.text("joint_prefix", "");
  joint_prefix_ = prefix;
  std::set<std::string> frames;
  auto frame = [&](const char* name, const std::string& fallback) {
    const std::string f = params_.text(name, fallback);
    if (f.empty() || f[0] == '/' || f.find_first_of(" \t\n") != std::string::npos)
      throw ConfigError(pnh_.getNamespace() + "/" + name, "'" + f + "'",
                        "must be a tf2 frame name: not empty, no leading '/', no spaces");
    if (!frames.insert(f).second)
      throw ConfigError(pnh_.getNamespace() + "/" + name, "'" + f + "'",
                        "must differ from the other frames of this node");
    return f;
  };
  earth_frame_ = frame("earth_frame", "earth");
  base_frame_ = frame("base_frame", prefix + "base_link");
  enu_frame_ = frame("enu_frame", "enu");
  platform_frame_ = frame("platform_frame", prefix + "platform");
  platform_nav_frame_ = frame("platform_nav_frame", "platform_nav");
  globe_frame_ = frame("globe_frame", "globe");
  globe_vehicle_frame_ = frame("globe_vehicle_frame", "globe_vehicle");
  params_.finish();

  // The robot description robot_state_publisher and rviz draw: it must match what the suite
  // publishes, or the model would silently show joints at zero.
  const std::string description = nh_.resolveName("robot_description");
  XmlRpc::XmlRpcValue urdf_value;
  if (!ros::param::get(description, urdf_value))
    throw ConfigError(description, "(missing)",
                      "is required: the platform's URDF (urdf/free_azimuth_platform.urdf; "
                      "view.launch loads it), also read by robot_state_publisher and rviz");
  if (urdf_value.getType() != XmlRpc::XmlRpcValue::TypeString)
    throw ConfigError(description, "(not text)", "must be the URDF's XML as a string");
  checkRobotDescription(description, static_cast<std::string>(urdf_value), prefix, base_frame_,
                        platform_frame_);

  close_up_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("close_up", 2);
  globe_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("globe", 2);
  globe_static_pub_ =
      pnh_.advertise<visualization_msgs::MarkerArray>("globe_static", 1, /*latch=*/true);
  joints_pub_ = pnh_.advertise<sensor_msgs::JointState>("joint_states", 10);
  // Small queues: when this node falls behind, roscpp drops the oldest messages here; the
  // suite never waits for it.
  truth_sub_ = nh_.subscribe(topics::kTruth, queue, &PlatformVisualizerNode::onTruth, this);
  platform_sub_ =
      nh_.subscribe(topics::kPlatform, queue, &PlatformVisualizerNode::onPlatform, this);
  pendulums_sub_ =
      nh_.subscribe(topics::kPendulums, queue, &PlatformVisualizerNode::onPendulums, this);
  nav_sub_ = nh_.subscribe(topics::kNav, queue, &PlatformVisualizerNode::onNav, this);
  const double period = max_rate_ > 0.0 ? 1.0 / max_rate_ : 0.1;
  timer_ = nh_.createWallTimer(ros::WallDuration(period), &PlatformVisualizerNode::onTimer, this);
  last_complete_wall_ = ros::WallTime::now();
  ROS_INFO(
      "platform_visualizer: every %ld steps (%.3g s) of %s, frames %s -> %s, %s, %s; "
      "globe %s at scale %g",
      static_cast<long>(stride_), stride_ * h_, scenario_.name.c_str(), earth_frame_.c_str(),
      base_frame_.c_str(), enu_frame_.c_str(), platform_nav_frame_.c_str(), globe_frame_.c_str(),
      globe_scale_);
}

PlatformVisualizerNode::Sample* PlatformVisualizerNode::slot(int64_t step, unsigned topic) {
  if (step < 0 || step > last_step_ || (step % stride_ != 0 && step != last_step_))
    return nullptr;
  const int index = topic == kTruth ? 0 : topic == kPlatform ? 1 : topic == kPendulums ? 2 : 3;
  newest_[index] = std::max(newest_[index], step);
  if (step <= newest_complete_)
    return nullptr;  // a newer step is complete already
  // Bounded: steps that never complete (a dropped message) fall out at the old end.
  constexpr size_t kMaxPending = 512;
  if (pending_.size() >= kMaxPending && !pending_.count(step) && step < pending_.begin()->first)
    return nullptr;
  Sample* s = &pending_[step];
  while (pending_.size() > kMaxPending)
    pending_.erase(pending_.begin());
  return s;
}

void PlatformVisualizerNode::onTruth(const msg::VehicleTruth::ConstPtr& m) {
  const Vector3d n_E = vec(m->n_E), n_I = vec(m->n_I);
  const Matrix3d C_BtoE = mat(m->C_BtoE);
  if (!finite(n_E) || !finite(n_I) || !C_BtoE.allFinite() || !std::isfinite(m->t))
    return;  // the suite reports it; nothing to draw
  const int64_t step = static_cast<int64_t>(m->step);
  Sample* s = slot(step, kTruth);
  if (!s)
    return;
  s->have |= kTruth;
  s->stamp = m->header.stamp;
  s->t = m->t;
  s->n_E = n_E.normalized();
  s->n_I = n_I.normalized();
  s->C_BtoE = C_BtoE;
  if (step > newest_truth_) {
    newest_truth_ = step;
    newest_truth_sample_ = *s;
  }
  if (s->have == kAll)
    completed(step, s);
}

void PlatformVisualizerNode::onPlatform(const msg::PlatformState::ConstPtr& m) {
  Sample* s = slot(static_cast<int64_t>(m->step), kPlatform);
  if (!s)
    return;  // off the grid: not converted at all
  PlatformState p;
  std::string bad;
  if (!fromMsg(*m, &p, &bad))
    return;  // the suite reports it; nothing to draw
  s->have |= kPlatform;
  s->q_PtoI = p.q_PtoI.normalized();
  s->platform = p;
  if (s->have == kAll)
    completed(static_cast<int64_t>(m->step), s);
}

void PlatformVisualizerNode::onPendulums(const msg::PendulumAngles::ConstPtr& m) {
  if (!std::isfinite(m->theta) || !std::isfinite(m->psi))
    return;
  Sample* s = slot(static_cast<int64_t>(m->step), kPendulums);
  if (!s)
    return;
  s->have |= kPendulums;
  s->theta = m->theta;
  s->psi = m->psi;
  if (s->have == kAll)
    completed(static_cast<int64_t>(m->step), s);
}

void PlatformVisualizerNode::onNav(const msg::NavigationSolution::ConstPtr& m) {
  const Matrix3d C = mat(m->C_PtoE);
  const bool usable = std::isfinite(m->lat) && std::isfinite(m->lon) && C.allFinite();
  Sample* s = slot(static_cast<int64_t>(m->step), kNav);
  if (!s)
    return;
  s->have |= kNav;
  s->nav_valid = m->valid && usable;
  s->nav_status = m->status;
  s->nav_form = m->form;
  if (usable) {
    s->lat_nav = m->lat;
    s->lon_nav = m->lon;
    s->C_PtoE_nav = C;
  }
  if (s->have == kAll)
    completed(static_cast<int64_t>(m->step), s);
}

void PlatformVisualizerNode::completed(int64_t step, Sample* s) {
  complete_ = *s;
  newest_complete_ = step;
  last_complete_wall_ = ros::WallTime::now();
  pending_.erase(pending_.begin(), pending_.upper_bound(step));
  // The tracks take a point every track_interval of simulated time (ring buffers).
  if (next_track_t_ < 0.0 || complete_.t >= next_track_t_ - 1e-9 || step == last_step_) {
    track_true_.push_back(complete_.n_E);
    track_nav_.push_back(upFromLatLon(complete_.lat_nav, complete_.lon_nav));
    while (track_true_.size() > max_track_points_)
      track_true_.pop_front();
    while (track_nav_.size() > max_track_points_)
      track_nav_.pop_front();
    next_track_t_ = complete_.t + track_interval_;
  }
  if (max_rate_ <= 0.0)
    render();
}

void PlatformVisualizerNode::onTimer(const ros::WallTimerEvent&) {
  render();
}

void PlatformVisualizerNode::render() {
  const ros::WallTime now = ros::WallTime::now();
  if (newest_complete_ > drawn_) {
    drawn_ = newest_complete_;
    last_draw_wall_ = now;
    drawStep(drawn_, complete_, "");
    return;
  }
  // Nothing new: keep the last picture fresh for late viewers, saying what is missing.
  if (now - last_draw_wall_ < ros::WallDuration(0.5))
    return;
  last_draw_wall_ = now;
  if (drawn_ < 0)
    return drawWaiting();
  const double idle = (now - last_complete_wall_).toSec();
  std::string note;
  if (drawn_ != last_step_ && idle > stale_timeout_) {
    note = fmt("no new step for %.0f s: ", idle) + missingInput();
    // The body may still move (only the platform's or the computer's data missing).
    std::vector<geometry_msgs::TransformStamped> tf;
    if (newest_truth_ > drawn_)
      sendTruthFrames(newest_truth_, newest_truth_sample_, &tf);
    if (!tf.empty())
      tf_.sendTransform(tf);
  }
  drawStep(drawn_, complete_, note);  // markers only: tf2 refuses a stamp twice
}

std::string PlatformVisualizerNode::missingInput() const {
  const ros::Subscriber* subs[4] = {&truth_sub_, &platform_sub_, &pendulums_sub_, &nav_sub_};
  int worst = 0;
  for (int i = 0; i < 4; ++i) {
    if (newest_[i] < 0) {
      worst = i;
      break;
    }
    if (newest_[i] < newest_[worst])
      worst = i;
  }
  bool any_publisher = false;
  for (const auto* sub : subs)
    any_publisher = any_publisher || sub->getNumPublishers() > 0;
  if (!any_publisher && newest_[worst] >= 0)
    return "the suite has stopped (nothing publishes its topics)";
  const std::string what = stripSlash(subs[worst]->getTopic());
  return "waiting for " + what +
         (subs[worst]->getNumPublishers() == 0 ? " (nothing publishes it)" : "") + " ...";
}

void PlatformVisualizerNode::sendTruthFrames(int64_t step, const Sample& s,
                                             std::vector<geometry_msgs::TransformStamped>* tf) {
  if (step <= truth_frames_step_)
    return;  // tf2 rejects a repeated or older stamp
  truth_frames_step_ = step;
  const GeoPosition g = latLonFromUp(s.n_E);
  const Matrix3d C_GtoE_true = C_GtoE(g.lat, g.lon);
  tf->push_back(makeTransform(earth_frame_, base_frame_, s.stamp, R_ * s.n_E, s.C_BtoE));
  tf->push_back(makeTransform(earth_frame_, enu_frame_, s.stamp, R_ * s.n_E, C_GtoE_true));
  // The globe's tree is for display only, and latched (/tf_static, replaced at each step):
  // an rviz started after the run has ended still finds the vehicle on the globe.
  globe_tf_.sendTransform(makeTransform(globe_frame_, globe_vehicle_frame_, s.stamp,
                                        globe_scale_ * R_ * s.n_E, C_GtoE_true));
}

void PlatformVisualizerNode::drawStep(int64_t step, const Sample& s, const std::string& note) {
  const bool fresh_tf = step > truth_frames_step_;
  std::vector<geometry_msgs::TransformStamped> tf;
  sendTruthFrames(step, s, &tf);
  const Vector3d n_nav = upFromLatLon(s.lat_nav, s.lon_nav);
  if (fresh_tf) {
    tf.push_back(
        makeTransform(earth_frame_, platform_nav_frame_, s.stamp, R_ * n_nav, s.C_PtoE_nav));
    // The same step's joints, for robot_state_publisher (positions only: the pendulums'
    // messages carry no rates).
    const boost::shared_ptr<sensor_msgs::JointState> js(new sensor_msgs::JointState);
    js->header.stamp = s.stamp;
    appendPlatformJoints(joint_prefix_, s.platform, js.get());
    for (size_t i = 3; i < 6; ++i)  // housings 1, 3, 5 (and their mimics): display only
      js->position[i] *= housing_gain_;
    appendPendulumJoints(joint_prefix_, s.theta, s.psi, js.get());
    js->velocity.clear();
    joints_pub_.publish(js);
  }
  if (!tf.empty())
    tf_.sendTransform(tf);

  // The true and the apparent verticals in platform axes.
  const Matrix3d C_PtoI = s.q_PtoI.toRotationMatrix();
  const Vector3d up_P = C_PtoI.transpose() * s.n_I;
  const double tilt = angleBetween(C_PtoI.col(2), s.n_I);
  // Pendulum 7 hangs along Rx(theta) (-z), pendulum 8 along Ry(psi) (-z) (the URDF's joints);
  // the arrows show the apparent "up" each one measures, minus the hanging direction.
  const double th = vertical_gain_ * s.theta, ps = vertical_gain_ * s.psi;
  const Vector3d up7(0.0, -std::sin(th), std::cos(th));
  const Vector3d up8(std::sin(ps), 0.0, std::cos(ps));
  const std::string gain = vertical_gain_ != 1.0 ? fmt(" (angle x%g)", vertical_gain_) : "";

  visualization_msgs::MarkerArray close_up;
  const double L = arrow_length_;
  auto arrow = [&](int id, const Vector3d& dir, double length, const std_msgs::ColorRGBA& c) {
    auto m = marker(platform_frame_, s.stamp, "verticals", id, visualization_msgs::Marker::ARROW);
    m.points = {point(Vector3d::Zero()), point(length * dir)};
    m.scale.x = 0.02 * L;  // shaft diameter
    m.scale.y = 0.05 * L;  // head diameter
    m.scale.z = 0.10 * L;  // head length
    m.color = c;
    close_up.markers.push_back(m);
  };
  auto label = [&](int id, const Vector3d& at, const std::string& text,
                   const std_msgs::ColorRGBA& c) {
    auto m = marker(platform_frame_, s.stamp, "labels", id,
                    visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position = point(at);
    m.scale.z = 0.055 * L;  // text height
    m.color = c;
    m.text = text;
    close_up.markers.push_back(m);
  };
  // Different lengths keep the tips and labels apart when the verticals nearly coincide.
  arrow(0, up_P, L, kTrueVertical);
  arrow(1, up7, 0.85 * L, kApparent7);
  arrow(2, up8, 0.70 * L, kApparent8);
  label(0, (L + 0.06 * L) * up_P,
        "true vertical (tilt " + fmt("%.3g", tilt * kArcsecPerRad) + "\")", kTrueVertical);
  label(1, 0.85 * L * up7 + Vector3d(0.0, 0.0, 0.06 * L),
        "apparent vertical, pendulum 7: theta " + fmt("%.3f", s.theta * kDegPerRad) + " deg" + gain,
        kApparent7);
  label(2, 0.70 * L * up8 + Vector3d(0.0, 0.0, 0.06 * L),
        "apparent vertical, pendulum 8: psi " + fmt("%.3f", s.psi * kDegPerRad) + " deg" + gain,
        kApparent8);
  {
    auto m =
        marker(platform_frame_, s.stamp, "status", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position = point(Vector3d(0.0, 0.0, 1.35 * L));
    m.scale.z = 0.065 * L;
    m.color = kText;
    const Vector3d dev = (s.platform.precession - Vector3d::Constant(M_PI / 2)) * kDegPerRad;
    m.text = clock(s.t) + (step == last_step_ ? " (run finished)" : "") + "\n" +
             "precession of the pairs 1-2, 3-4, 5-6: " + fmt("%.3f, ", dev.x()) +
             fmt("%.3f, ", dev.y()) + fmt("%.3f deg", dev.z()) +
             (housing_gain_ != 1.0 ? fmt(" (housings drawn x%g)", housing_gain_) : "") +
             (note.empty() ? "" : "\n" + note);
    close_up.markers.push_back(m);
  }
  if (labels_)
    addDeviceLabels(&close_up);
  close_up_pub_.publish(close_up);

  const double error = greatCircleDistance(s.n_E, n_nav, R_);
  std::string text = clock(s.t) + (step == last_step_ ? " (run finished)" : "") + "\n" +
                     "position error " + fmt("%.3g m", error) + "\n" + "tilt " +
                     fmt("%.3g arcsec", tilt * kArcsecPerRad) + "\n" + "navigation " +
                     (s.nav_valid ? "valid" : "INVALID") + " (" + s.nav_status + ", " + s.nav_form +
                     ")" + (note.empty() ? "" : "\n" + note);
  publishGlobe(&s, text, !fresh_tf);  // a refresh goes out at once
}

void PlatformVisualizerNode::addDeviceLabels(visualization_msgs::MarkerArray* a) const {
  // The numbers of the seed's Fig. 3 on the bodies, each in its own link's frame (stamp 0:
  // rviz takes the newest transform of that link).
  struct Label {
    const char* link;
    const char* text;
    double dz;  // m above (or below) the link's origin, clear of the body
  };
  static const Label kLabels[] = {{"platform", "platform \u03a0", 0.0},
                                  {"housing_1", "1", 0.075},
                                  {"housing_2", "2", 0.075},
                                  {"housing_3", "3", 0.075},
                                  {"housing_4", "4", 0.075},
                                  {"housing_5", "5", 0.06},
                                  {"housing_6", "6", 0.06},
                                  {"pendulum_7", "7", -0.075},
                                  {"pendulum_8", "8", -0.075},
                                  {"integrator_9", "9", -0.035},
                                  {"integrator_10", "10", -0.035},
                                  {"corrector_11", "11", -0.03},
                                  {"corrector_12", "12", -0.03},
                                  {"constant_moment_13", "13", -0.03},
                                  {"constant_moment_14", "14", -0.03}};
  int id = 0;
  for (const Label& l : kLabels) {
    auto m = marker(joint_prefix_ + l.link, ros::Time(), "devices", id++,
                    visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position.z = l.dz;
    m.scale.z = 0.065 * arrow_length_;
    m.color = kText;
    m.text = l.text;
    a->markers.push_back(m);
  }
}

void PlatformVisualizerNode::drawWaiting() {
  const std::string text = missingInput();
  const Sample* truth = newest_truth_ >= 0 ? &newest_truth_sample_ : nullptr;
  if (truth) {
    std::vector<geometry_msgs::TransformStamped> tf;
    sendTruthFrames(newest_truth_, *truth, &tf);
    if (!tf.empty())
      tf_.sendTransform(tf);
  }
  // In the close-up's fixed frame (the platform's frame may not exist yet); stamp 0: now.
  visualization_msgs::MarkerArray close_up;
  auto m =
      marker(enu_frame_, ros::Time(), "status", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
  m.pose.position = point(Vector3d(0.0, 0.0, 1.3 * arrow_length_));
  m.scale.z = 0.065 * arrow_length_;
  m.color = kText;
  m.text = text;
  close_up.markers.push_back(m);
  close_up_pub_.publish(close_up);
  publishGlobe(truth, text, true);
}

void PlatformVisualizerNode::publishGlobe(const Sample* s, const std::string& text, bool force) {
  const ros::WallTime now = ros::WallTime::now();
  if (!force && (now - last_globe_wall_).toSec() < 1.0 / globe_rate_)
    return;
  last_globe_wall_ = now;
  const double Rg = globe_scale_ * R_;  // the globe's radius in its own units
  const double u = globe_marker_size_;  // sizes of lines, dots and text, globe units
  const ros::Time stamp;                // markers in rviz's fixed frame: no transform to wait for
  const double d = M_PI / 180.0;
  visualization_msgs::MarkerArray a;
  // Everything on the surface is lifted radially a little above it: rviz's sphere is a mesh
  // inside the true sphere, and the lifts keep the lines from fighting over depth.
  auto on = [&](double lift, const Vector3d& n) { return point((Rg + lift * u) * n); };

  // The globe and its graticule: every 15 deg, and every 1 deg near the vehicle (a ship's
  // track is centimetres long at 1e-6). On a latched topic of its own (~globe_static), so
  // that a viewer that starts late has it at once; again when the vehicle has moved on.
  const GeoPosition here = s ? latLonFromUp(s->n_E) : GeoPosition{};
  const double lat_c = std::round(here.lat / d), lon_c = std::round(here.lon / d);
  if (last_static_wall_.isZero() || (s && !static_has_position_) ||
      (s && (lat_c != static_lat_c_ || lon_c != static_lon_c_))) {
    last_static_wall_ = now;
    static_has_position_ = s != nullptr;
    static_lat_c_ = lat_c;
    static_lon_c_ = lon_c;
    visualization_msgs::MarkerArray globe;
    auto sphere = marker(globe_frame_, stamp, "globe", 0, visualization_msgs::Marker::SPHERE);
    sphere.scale.x = sphere.scale.y = sphere.scale.z = 2.0 * Rg;
    sphere.color = kGlobe;
    globe.markers.push_back(sphere);
    auto coarse =
        marker(globe_frame_, stamp, "graticule", 0, visualization_msgs::Marker::LINE_LIST);
    auto main = marker(globe_frame_, stamp, "graticule", 1, visualization_msgs::Marker::LINE_LIST);
    auto fine = marker(globe_frame_, stamp, "graticule", 2, visualization_msgs::Marker::LINE_LIST);
    coarse.scale.x = 0.3 * u;
    main.scale.x = 0.6 * u;
    fine.scale.x = 0.12 * u;
    coarse.color = kGraticule;
    main.color = kGraticuleMain;
    fine.color = kGraticule;
    auto add = [&](visualization_msgs::Marker* m, double lat0, double lon0, double lat1,
                   double lon1) {
      m->points.push_back(on(0.05, upFromLatLon(lat0 * d, lon0 * d)));
      m->points.push_back(on(0.05, upFromLatLon(lat1 * d, lon1 * d)));
    };
    for (int lon = 0; lon < 360; lon += 15)
      for (int lat = -90; lat < 90; lat += 3)
        add(lon == 0 ? &main : &coarse, lat, lon, lat + 3, lon);
    for (int lat = -75; lat <= 75; lat += 15)
      for (int lon = 0; lon < 360; lon += 3)
        add(lat == 0 ? &main : &coarse, lat, lon, lat, lon + 3);
    if (s) {
      const double lat_lo = std::max(-90.0, lat_c - 6), lat_hi = std::min(90.0, lat_c + 6);
      // Meridians converge toward the poles: wider in longitude there, and sparser.
      const double c = std::max(std::cos(lat_c * d), 0.05);
      const double lon_half = std::min(180.0, std::ceil(6.0 / c));
      const double lon_step = lon_half > 24 ? 5.0 : 1.0;
      for (double lon = lon_c - lon_half; lon <= lon_c + lon_half; lon += lon_step)
        for (double lat = lat_lo; lat < lat_hi - 1e-9; lat += 0.25)
          add(&fine, lat, lon, lat + 0.25, lon);
      for (double lat = std::ceil(lat_lo); lat <= lat_hi; lat += 1.0)
        for (double lon = lon_c - lon_half; lon < lon_c + lon_half - 1e-9; lon += 0.25)
          add(&fine, lat, lon, lat, lon + 0.25);
    }
    globe.markers.push_back(coarse);
    globe.markers.push_back(main);
    if (!fine.points.empty())
      globe.markers.push_back(fine);
    globe_static_pub_.publish(globe);
  }

  // The tracks: the computed one above the true one and narrower, so that both stay visible
  // where they coincide (the ideal scheme: micrometres apart). Radial lifts leave the
  // horizontal separation as it is.
  auto track = [&](int id, const std::deque<Vector3d>& pts, double lift, double width,
                   const std_msgs::ColorRGBA& c) {
    if (pts.size() < 2)
      return;
    auto m = marker(globe_frame_, stamp, "tracks", id, visualization_msgs::Marker::LINE_STRIP);
    m.scale.x = width * u;
    m.color = c;
    m.points.reserve(pts.size());
    for (const auto& n : pts)
      m.points.push_back(on(lift, n));
    a.markers.push_back(m);
  };
  track(0, track_true_, 0.15, 0.6, kTrackTrue);
  track(1, track_nav_, 0.30, 0.3, kTrackNav);
  if (s) {
    auto dot = [&](int id, const Vector3d& n, double lift, double size,
                   const std_msgs::ColorRGBA& c) {
      auto m = marker(globe_frame_, stamp, "positions", id, visualization_msgs::Marker::SPHERE);
      m.pose.position = on(lift, n);
      m.scale.x = m.scale.y = m.scale.z = size * u;
      m.color = c;
      a.markers.push_back(m);
    };
    dot(0, s->n_E, 0.15, 1.6, kTrackTrue);
    if (s->have == kAll)
      dot(1, upFromLatLon(s->lat_nav, s->lon_nav), 0.30, 1.1, kTrackNav);
  }
  auto label =
      marker(globe_frame_, stamp, "status", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
  label.pose.position = s ? on(25.0, s->n_E) : point(Vector3d(0.0, 0.0, 1.15 * Rg));
  label.scale.z = (s ? 2.5 : 100.0) * u;  // without a position: readable from afar
  label.color = kText;
  label.text = text;
  a.markers.push_back(label);
  globe_pub_.publish(a);
}

}  // namespace ros_io
}  // namespace fai
