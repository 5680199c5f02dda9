#include "free_azimuth_ins/math/earth.h"

#include <cmath>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

const char* earthShapeName(EarthShape s) {
  return s == EarthShape::kWgs84 ? "wgs84" : "sphere";
}

void EarthModel::validate(const std::string& prefix) const {
  requirePositive(prefix + ".R", R);
  requireFinite(prefix + ".U", U);
  requirePositive(prefix + ".j", j);
  // Normal gravity's centrifugal part and flattening belong to WGS-84's own spin rate.
  if (model == EarthShape::kWgs84 && U != kWgs84SpinRate)
    throw ConfigError(prefix + ".U", formatValue(U),
                      "must be WGS-84's 7.292115e-5 rad/s with model wgs84 (its normal gravity "
                      "field is that of this spin)");
}

Vector3d upFromLatLon(double lat, double lon) {
  return Vector3d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}

Matrix3d C_GtoE(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Matrix3d m;
  m.col(0) << -so, co, 0.0;            // East
  m.col(1) << -sl * co, -sl * so, cl;  // North
  m.col(2) << cl * co, cl * so, sl;    // Up
  return m;
}

GeoPosition latLonFromUp(const Vector3d& n_E) {
  GeoPosition g;
  g.lat = std::atan2(n_E.z(), std::hypot(n_E.x(), n_E.y()));
  g.lon = std::atan2(n_E.y(), n_E.x());
  return g;
}

Matrix3d C_PtoE_level(double lat, double lon, double az) {
  const Matrix3d G = C_GtoE(lat, lon);
  const double c = std::cos(az), s = std::sin(az);
  Matrix3d m;
  m.col(0) = c * G.col(0) - s * G.col(1);  // x_P = cos ae xi - sin ae eta
  m.col(1) = s * G.col(0) + c * G.col(1);  // y_P = sin ae xi + cos ae eta
  m.col(2) = G.col(2);
  return m;
}

double azimuthOf(const Vector3d& y_E, const Vector3d& n_E, double lon_hint) {
  // East = z x n / |z x n|, North = n x East: no trigonometry off the pole.
  const Vector3d n = n_E.normalized();
  const double rho = std::hypot(n.x(), n.y());
  Vector3d east, north;
  if (rho > 0.0) {
    east = Vector3d(-n.y() / rho, n.x() / rho, 0.0);
    north = Vector3d(-n.z() * n.x() / rho, -n.z() * n.y() / rho, rho);
  } else {
    const Matrix3d G = C_GtoE(std::copysign(M_PI / 2, n.z()), lon_hint);
    east = G.col(0);
    north = G.col(1);
  }
  return std::atan2(y_E.dot(east), y_E.dot(north));
}

double greatCircleDistance(const Vector3d& n1, const Vector3d& n2, double R) {
  return R * angleBetween(n1, n2);
}

}  // namespace fai
