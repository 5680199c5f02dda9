// The suite's outputs in standard ROS messages, as a ROS user expects them of an inertial
// navigator: tf2 frames of the run and the computed attitude and pose.
//
// Frames (REP 103/105): `earth` is ECEF (the Earth-fixed frame E); `base_link` the vehicle
// body (REP 103: x forward, y left, z up); `enu` the local level East-North-Up at the true
// position; `platform_true` the gyro platform (x, y in its plane, z its normal) and
// `platform_nav` the platform as the navigation computer believes it, both children of
// `earth`. Positions in ECEF metres: on the sphere S, R n; on WGS-84 the geodetic point.
#pragma once

#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Imu.h>

#include "free_azimuth_ins/math/earth.h"
#include "free_azimuth_ins/scheme/signals.h"

namespace fai {
namespace ros_io {

// parent -> child: the child's origin at r (parent coordinates), its axes C_childToParent.
geometry_msgs::TransformStamped tfTransform(const std::string& parent, const std::string& child,
                                            const ros::Time& stamp, const Vector3d& r,
                                            const Matrix3d& C_childToParent);

// ECEF position of the true vehicle: R n_E on the sphere, r_E on WGS-84.
Vector3d truePosition_E(const EarthModel& earth, const VehicleState& s);
// ECEF position of a computed latitude and longitude: R n(lat, lon) on the sphere; on WGS-84
// the computed angles read as geodetic (as the monitor reads them) at `height` above the
// ellipsoid (the height the computer takes from outside, as nav/fix's altitude).
Vector3d computedPosition_E(const EarthModel& earth, double lat, double lon, double height);

// The vehicle's attitude as the instrument gives it, from its own quantities only: the gimbal
// angles (C_PtoB = Rx(q1) Ry(q2) Rz(q3), gimbals.h) and the computed platform C_PtoE, so
// C_BtoE = C_PtoE C_PtoB^T; relative to the computed local level (ENU at the computed lat,
// lon) C_BtoG = C_GtoE(lat, lon)^T C_BtoE, whose roll, pitch and yaw (REP 103: yaw from East
// toward North, true heading = pi/2 - yaw) are the instrument's. In the ideal scheme equal to
// the truth's C_BtoE and the true local level.
struct InstrumentAttitude {
  Matrix3d C_BtoE = Matrix3d::Identity();
  Matrix3d C_BtoG = Matrix3d::Identity();
};
InstrumentAttitude instrumentAttitude(const PlatformState& platform, const NavigationSolution& nav);

// sensor_msgs/Imu with the orientation only (REP 145: of frame_id relative to ENU): angular
// velocity and linear acceleration not provided (covariance[0] = -1), the orientation's
// covariance unknown (all zeros).
boost::shared_ptr<sensor_msgs::Imu> makeAttitudeImu(const ros::Time& stamp,
                                                    const std::string& body_frame,
                                                    const InstrumentAttitude& a);
// nav_msgs/Odometry of the computed solution: pose of child_frame (the body) in frame_id
// (ECEF), covariance unknown (zeros); the twist is not provided: zero, covariance diagonal -1.
boost::shared_ptr<nav_msgs::Odometry> makeOdometry(const ros::Time& stamp,
                                                   const std::string& earth_frame,
                                                   const std::string& body_frame,
                                                   const Vector3d& r_E, const Matrix3d& C_BtoE);

// Steps on which a node publishes its tf2 frames: every `stride` steps and the last; stride 0
// means never (publish_tf false).
struct TfSteps {
  int64_t stride = 0, last = 0;
  bool contains(int64_t k) const { return stride > 0 && (k % stride == 0 || k == last); }
};
// From a node's publish_tf and tf_interval (s) at loop step h.
TfSteps makeTfSteps(bool publish, double interval, double h, int64_t last_step);

}  // namespace ros_io
}  // namespace fai
