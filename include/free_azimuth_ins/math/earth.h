// The Earth of the seed: a sphere S of radius R, spinning at U about the Z axis of the inertial
// frame I, attracting radially with j (chapter II, 4-deg; Fig. 7 and 8).
// Frames (REP 103/105 where they apply):
//   I  inertial, Earth-centred, Z along the spin axis; equal to E at t = 0.
//   E  Earth-fixed (ECEF): C_EtoI(t) = Rz(U t).
//   G  local geographic xi-eta-zeta = East, North, Up (ENU) at the vehicle.
//   P  platform: x, y in its plane, z along its normal (Up when level).
// Platform azimuth (ae in the seed): of the platform's y axis, from North toward East (Fig. 9).
#pragma once

#include <string>

#include "free_azimuth_ins/math/rotation.h"

namespace fai {

// The truth's Earth: the seed's sphere S (the default), or the WGS-84 ellipsoid with its normal
// gravity field (math/wgs84.h, GeographicLib). With wgs84, R and j remain the sphere the scheme
// is tuned to and computes on (the seed's H = k R / g, (2.48)); the vehicle moves over the
// ellipsoid and the pendulums feel normal gravity.
enum class EarthShape { kSphere, kWgs84 };
constexpr double kWgs84SpinRate = 7.292115e-5;  // rad/s, WGS-84's defining omega
const char* earthShapeName(EarthShape s);

struct EarthModel {
  EarthShape model = EarthShape::kSphere;
  double R = 6371000.0;    // radius of the sphere S, m
  double U = 7.292115e-5;  // spin rate, rad/s
  double j = 9.81;         // gravitational attraction at S, m/s^2 (radial)

  void validate(const std::string& prefix = "earth") const;
  Matrix3d C_EtoI(double t) const { return Rz(U * t); }
  Vector3d spin_I() const { return Vector3d(0.0, 0.0, U); }
};

struct GeoPosition {
  double lat = 0.0;  // rad
  double lon = 0.0;  // rad, (-pi, pi]
};

// Unit Up vector n_E (position / R) of a latitude and longitude.
Vector3d upFromLatLon(double lat, double lon);
// East, North, Up as the columns of C_GtoE. Defined everywhere, also at the poles, where the
// longitude passed in chooses which meridian's "North" is meant.
Matrix3d C_GtoE(double lat, double lon);
// Latitude and longitude of a (not necessarily unit) Up vector. At a pole the longitude is
// returned as atan2(y, x) of the residual, 0 exactly at the pole.
GeoPosition latLonFromUp(const Vector3d& n_E);
// Platform-to-Earth direction cosines of a level platform at (lat, lon) with azimuth az.
Matrix3d C_PtoE_level(double lat, double lon, double az);
// Azimuth from North toward East of the horizontal projection of y_E at the point n_E.
// Uses the meridian through n_E (the longitude of latLonFromUp) for North; at the pole itself,
// where North is undefined, it uses the meridian of `lon_hint`.
double azimuthOf(const Vector3d& y_E, const Vector3d& n_E, double lon_hint = 0.0);
// Great-circle distance on S between two Up vectors.
double greatCircleDistance(const Vector3d& n1, const Vector3d& n2, double R);

}  // namespace fai
