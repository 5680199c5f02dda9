// The platform close-up's markers (rviz/platform.rviz): the true vertical and each
// pendulum's apparent vertical as arrows in the platform's frame, their labels, the status
// text, and the numbers of the seed's Fig. 3 on the bodies. The model itself is the URDF's
// (robot_state_publisher); these are drawn over it.
#pragma once

#include <string>

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "free_azimuth_ins/math/rotation.h"

namespace fai {
namespace ros_io {

struct CloseUpStyle {
  std::string platform_frame;  // the arrows' and texts' frame
  std::string joint_prefix;    // of the links the device labels sit on
  double arrow_length = 0.40;  // m
  double vertical_gain = 1.0;  // exaggeration of the apparent verticals' angles (display)
  double housing_gain = 1.0;   // exaggeration of the housings' precession (said in the text)
  bool labels = true;          // Fig. 3's numbers on the bodies
};

// One step of what the close-up shows.
struct CloseUpStep {
  ros::Time stamp;
  double t = 0.0;         // s of simulated time
  bool finished = false;  // the run's last step
  Quaterniond q_PtoI = Quaterniond::Identity();
  Vector3d n_I = Vector3d::UnitZ();                    // true Up, inertial axes
  double theta = 0.0, psi = 0.0;                       // pendulums 7, 8, rad
  Vector3d precession = Vector3d::Constant(M_PI / 2);  // the pairs' precession angles, rad
};

// The angle between the platform's z axis and the true vertical, rad.
double platformTilt(const Quaterniond& q_PtoI, const Vector3d& n_I);

// The step's markers; note: what is missing when no new step came for a while ("" normally).
visualization_msgs::MarkerArray closeUpMarkers(const CloseUpStyle& style, const CloseUpStep& s,
                                               const std::string& note);

// Before the first step: only the text, in `frame` (the platform's may not exist yet).
visualization_msgs::MarkerArray closeUpWaitingMarkers(const CloseUpStyle& style,
                                                      const std::string& frame,
                                                      const std::string& text);

}  // namespace ros_io
}  // namespace fai
