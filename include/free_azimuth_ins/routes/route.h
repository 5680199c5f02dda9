// The truth: a vehicle's motion over the sphere S, relative to the rotating Earth.
// Routes are singularity-free (no integration of latitude and longitude): a state is a unit Up
// vector, a velocity and an acceleration in E, so routes cross the poles like anywhere else.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "free_azimuth_ins/math/earth.h"

namespace fai {

struct VehicleState {
  double t = 0.0;
  Vector3d n_E = Vector3d::UnitZ();  // unit Up at the vehicle (position / R)
  // On WGS-84 (EarthShape::kWgs84) n_E is the ellipsoid normal (geodetic Up), so that
  // latLonFromUp(n_E) is the geodetic latitude and longitude, and the position is r_E:
  Vector3d r_E = Vector3d::Zero();         // ECEF position, m (set by WGS-84 routes only)
  double height = 0.0;                     // above the ellipsoid, m (WGS-84 routes only)
  Vector3d v_E = Vector3d::Zero();         // velocity relative to the Earth, m/s
  Vector3d a_E = Vector3d::Zero();         // d(v_E)/dt in E, m/s^2
  Matrix3d C_BtoE = Matrix3d::Identity();  // body (REP 103: x forward, y left, z up)
  Vector3d omega_EB_B = Vector3d::Zero();  // body rate relative to the Earth, body axes
  double heading = 0.0;                    // course of the track frame, from North toward East, rad
  double speed = 0.0;                      // m/s over S
  double heading_rate = 0.0;               // rad/s
};

// The same state seen from the inertial frame I at time t.
struct InertialKinematics {
  Vector3d n_I;         // unit Up
  Vector3d v_I;         // inertial velocity of the suspension point, m/s
  Vector3d a_I;         // inertial acceleration, m/s^2
  Vector3d f_I;         // specific force a_I - G_I, with G_I = -j n_I (sphere) or WGS-84's
                        //   normal gravitation at r_E (wgs84), m/s^2
  Matrix3d C_BtoI;      // body attitude
  Vector3d omega_IB_B;  // body inertial rate, body axes
};
InertialKinematics toInertial(const VehicleState& s, const EarthModel& earth);

class Route {
 public:
  virtual ~Route() = default;
  // full = false may leave `heading` unset (NaN): the truth block's quadrature nodes need only
  // the kinematics and the body rate, and the heading's trigonometry is a large part of a step.
  virtual VehicleState at(double t, bool full = true) const = 0;
  // Times at which the acceleration has a kink (the jerk jumps), sorted ascending.
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  // Breakpoints strictly inside (t0, t1), written to out (at most max_out); returns the count.
  int breakpointsIn(double t0, double t1, double* out, int max_out) const;
  // Time after which the route continues on a great circle at constant speed.
  virtual double endTime() const = 0;
  virtual std::string describe() const = 0;

 protected:
  std::vector<double> breakpoints_;
};

// Ship-like roll and pitch sway of the body about the track frame (sinusoids).
struct SwaySpec {
  double roll_amplitude = 0.0;   // rad
  double roll_period = 10.0;     // s
  double roll_phase = 0.0;       // rad
  double pitch_amplitude = 0.0;  // rad
  double pitch_period = 7.0;     // s
  double pitch_phase = 0.0;      // rad
  void validate(const std::string& prefix) const;
  // Body attitude relative to the track frame and body rate relative to it, body axes.
  void evaluate(double t, Matrix3d* C_BtoF, Vector3d* omega_FB_B) const;
};

}  // namespace fai
