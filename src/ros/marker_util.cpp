#include "free_azimuth_ins/ros/marker_util.h"

#include <cmath>
#include <cstdio>

namespace fai {
namespace ros_io {
namespace viz {

geometry_msgs::Point point(const Vector3d& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

const std_msgs::ColorRGBA kText = rgba(0.95f, 0.95f, 0.95f);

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

std::string clockText(double t) {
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

}  // namespace viz
}  // namespace ros_io
}  // namespace fai
