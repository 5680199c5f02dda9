#include "free_azimuth_ins/ros/standard_outputs.h"

#include <algorithm>
#include <cmath>

#include "free_azimuth_ins/math/wgs84.h"
#include "free_azimuth_ins/scheme/gimbals.h"

namespace fai {
namespace ros_io {

namespace {
void putQuaternion(const Matrix3d& C, geometry_msgs::Quaternion* q) {
  const Quaterniond e(orthonormalize(C));
  q->x = e.x();
  q->y = e.y();
  q->z = e.z();
  q->w = e.w();
}
}  // namespace

geometry_msgs::TransformStamped tfTransform(const std::string& parent, const std::string& child,
                                            const ros::Time& stamp, const Vector3d& r,
                                            const Matrix3d& C_childToParent) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = r.x();
  t.transform.translation.y = r.y();
  t.transform.translation.z = r.z();
  putQuaternion(C_childToParent, &t.transform.rotation);
  return t;
}

Vector3d truePosition_E(const EarthModel& earth, const VehicleState& s) {
  return earth.model == EarthShape::kWgs84 ? s.r_E : Vector3d(earth.R * s.n_E);
}

Vector3d computedPosition_E(const EarthModel& earth, double lat, double lon, double height) {
  if (earth.model != EarthShape::kWgs84)
    return earth.R * upFromLatLon(lat, lon);
  Vector3d r;
  Matrix3d C;
  wgs84Forward(lat, lon, height, &r, &C);
  return r;
}

InstrumentAttitude instrumentAttitude(const PlatformState& platform,
                                      const NavigationSolution& nav) {
  InstrumentAttitude a;
  const Matrix3d C_PtoB = gimbalAttitude(platform.gimbal);
  a.C_BtoE = nav.C_PtoE * C_PtoB.transpose();
  a.C_BtoG = C_GtoE(nav.lat, nav.lon).transpose() * a.C_BtoE;
  return a;
}

boost::shared_ptr<sensor_msgs::Imu> makeAttitudeImu(const ros::Time& stamp,
                                                    const std::string& body_frame,
                                                    const InstrumentAttitude& a) {
  const boost::shared_ptr<sensor_msgs::Imu> m(new sensor_msgs::Imu);
  m->header.stamp = stamp;
  m->header.frame_id = body_frame;
  putQuaternion(a.C_BtoG, &m->orientation);
  // Zero-initialised: the orientation's covariance unknown; the rest not provided.
  m->angular_velocity_covariance[0] = -1.0;
  m->linear_acceleration_covariance[0] = -1.0;
  return m;
}

boost::shared_ptr<nav_msgs::Odometry> makeOdometry(const ros::Time& stamp,
                                                   const std::string& earth_frame,
                                                   const std::string& body_frame,
                                                   const Vector3d& r_E, const Matrix3d& C_BtoE) {
  const boost::shared_ptr<nav_msgs::Odometry> m(new nav_msgs::Odometry);
  m->header.stamp = stamp;
  m->header.frame_id = earth_frame;
  m->child_frame_id = body_frame;
  m->pose.pose.position.x = r_E.x();
  m->pose.pose.position.y = r_E.y();
  m->pose.pose.position.z = r_E.z();
  putQuaternion(C_BtoE, &m->pose.pose.orientation);
  for (int i = 0; i < 6; ++i)
    m->twist.covariance[7 * i] = -1.0;  // the solution has no velocity: not provided
  return m;
}

TfSteps makeTfSteps(bool publish, double interval, double h, int64_t last_step) {
  TfSteps s;
  s.last = last_step;
  s.stride = publish ? std::max<int64_t>(1, std::llround(interval / h)) : 0;
  return s;
}

}  // namespace ros_io
}  // namespace fai
