#include "free_azimuth_ins/ros/close_up_markers.h"

#include <cmath>

#include "free_azimuth_ins/ros/marker_util.h"

namespace fai {
namespace ros_io {

using viz::fmt;
using viz::marker;
using viz::point;
using viz::rgba;

namespace {

constexpr double kArcsecPerRad = 180.0 / M_PI * 3600.0;
constexpr double kDegPerRad = 180.0 / M_PI;

// The arrows avoid the hues of the platform's materials (blue, red, green, gold) so that they
// read apart from the model (and the screenshot test can tell them apart).
const std_msgs::ColorRGBA kTrueVertical = rgba(1.0f, 1.0f, 1.0f);
const std_msgs::ColorRGBA kApparent7 = rgba(0.0f, 0.9f, 1.0f);
const std_msgs::ColorRGBA kApparent8 = rgba(1.0f, 0.35f, 0.75f);

void addDeviceLabels(const CloseUpStyle& style, visualization_msgs::MarkerArray* a) {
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
    auto m = marker(style.joint_prefix + l.link, ros::Time(), "devices", id++,
                    visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position.z = l.dz;
    m.scale.z = 0.065 * style.arrow_length;
    m.color = viz::kText;
    m.text = l.text;
    a->markers.push_back(m);
  }
}

}  // namespace

double platformTilt(const Quaterniond& q_PtoI, const Vector3d& n_I) {
  return angleBetween(q_PtoI.toRotationMatrix().col(2), n_I);
}

visualization_msgs::MarkerArray closeUpMarkers(const CloseUpStyle& style, const CloseUpStep& s,
                                               const std::string& note) {
  // The true and the apparent verticals in platform axes.
  const Matrix3d C_PtoI = s.q_PtoI.toRotationMatrix();
  const Vector3d up_P = C_PtoI.transpose() * s.n_I;
  const double tilt = platformTilt(s.q_PtoI, s.n_I);
  // Pendulum 7 hangs along Rx(theta) (-z), pendulum 8 along Ry(psi) (-z) (the URDF's joints);
  // the arrows show the apparent "up" each one measures, minus the hanging direction.
  const double th = style.vertical_gain * s.theta, ps = style.vertical_gain * s.psi;
  const Vector3d up7(0.0, -std::sin(th), std::cos(th));
  const Vector3d up8(std::sin(ps), 0.0, std::cos(ps));
  const std::string gain =
      style.vertical_gain != 1.0 ? fmt(" (angle x%g)", style.vertical_gain) : "";

  visualization_msgs::MarkerArray close_up;
  const double L = style.arrow_length;
  auto arrow = [&](int id, const Vector3d& dir, double length, const std_msgs::ColorRGBA& c) {
    auto m =
        marker(style.platform_frame, s.stamp, "verticals", id, visualization_msgs::Marker::ARROW);
    m.points = {point(Vector3d::Zero()), point(length * dir)};
    m.scale.x = 0.02 * L;  // shaft diameter
    m.scale.y = 0.05 * L;  // head diameter
    m.scale.z = 0.10 * L;  // head length
    m.color = c;
    close_up.markers.push_back(m);
  };
  auto label = [&](int id, const Vector3d& at, const std::string& text,
                   const std_msgs::ColorRGBA& c) {
    auto m = marker(style.platform_frame, s.stamp, "labels", id,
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
    auto m = marker(style.platform_frame, s.stamp, "status", 0,
                    visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position = point(Vector3d(0.0, 0.0, 1.35 * L));
    m.scale.z = 0.065 * L;
    m.color = viz::kText;
    const Vector3d dev = (s.precession - Vector3d::Constant(M_PI / 2)) * kDegPerRad;
    m.text = viz::clockText(s.t) + (s.finished ? " (run finished)" : "") + "\n" +
             "precession of the pairs 1-2, 3-4, 5-6: " + fmt("%.3f, ", dev.x()) +
             fmt("%.3f, ", dev.y()) + fmt("%.3f deg", dev.z()) +
             (style.housing_gain != 1.0 ? fmt(" (housings drawn x%g)", style.housing_gain) : "") +
             (note.empty() ? "" : "\n" + note);
    close_up.markers.push_back(m);
  }
  if (style.labels)
    addDeviceLabels(style, &close_up);
  return close_up;
}

visualization_msgs::MarkerArray closeUpWaitingMarkers(const CloseUpStyle& style,
                                                      const std::string& frame,
                                                      const std::string& text) {
  // Stamp 0: now.
  visualization_msgs::MarkerArray close_up;
  auto m = marker(frame, ros::Time(), "status", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
  m.pose.position = point(Vector3d(0.0, 0.0, 1.3 * style.arrow_length));
  m.scale.z = 0.065 * style.arrow_length;
  m.color = viz::kText;
  m.text = text;
  close_up.markers.push_back(m);
  return close_up;
}

}  // namespace ros_io
}  // namespace fai
