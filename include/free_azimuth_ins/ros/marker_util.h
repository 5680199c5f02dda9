// The common pieces of the platform_visualizer's rviz markers and tf2 frames: points and
// colours, a marker with its defaults, a transform, the texts' number formats.
#pragma once

#include <string>

#include <geometry_msgs/Point.h>
#include <ros/time.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/Marker.h>

#include "free_azimuth_ins/math/rotation.h"

namespace fai {
namespace ros_io {
namespace viz {

geometry_msgs::Point point(const Vector3d& v);
std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f);

// The texts' colour (both views).
extern const std_msgs::ColorRGBA kText;

// An ADD marker of unit scale and identity pose.
visualization_msgs::Marker marker(const std::string& frame, const ros::Time& stamp,
                                  const std::string& ns, int id, int type);

// "t = 12.3 s (0:00:12)".
std::string clockText(double t);
// printf of one number.
std::string fmt(const char* f, double x);

}  // namespace viz
}  // namespace ros_io
}  // namespace fai
