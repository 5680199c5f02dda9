// A route of legs over the WGS-84 ellipsoid (earth.model: wgs84): the truth of the real Earth.
// The horizontal path is one geodesic of the ellipsoid (GeographicLib::GeodesicLine; the
// ellipsoid's "great circle"), run at a jerk-limited speed profile; the height above the
// ellipsoid follows jerk-limited climbs. Legs: great_circle (a stretch of the geodesic, by
// duration or geodesic distance), speed_change, hold, climb; turns are not modelled here yet
// (a turn leg is a ConfigError), so the whole route stays on the start's geodesic.
//
// `speed` is the speed of the point below the vehicle along the geodesic (ground speed on the
// ellipsoid surface); at height h the vehicle itself moves faster by the factor (1 + h/rho),
// rho the radius of curvature along the track. The position is r(s, h) = r0(s) + h n(s), with
// r0 the geodesic's point at arc length s and n the ellipsoid normal there; its derivatives in
// s are 5-point central differences of GeographicLib's positions with a 2 km step (truncation
// ~(2 km)^4 / R^5, rounding ~1e-9 m / (2 km)^2: both far below 1e-10 m/s^2 at 250 m/s).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "free_azimuth_ins/routes/leg_route.h"

namespace GeographicLib {
class GeodesicLine;
}

namespace fai {

class Wgs84Route : public Route {
 public:
  Wgs84Route(const LegRouteSpec& spec, const EarthModel& earth);  // throws ConfigError
  VehicleState at(double t, bool full = true) const override;
  double endTime() const override { return end_time_; }
  std::string describe() const override;

  // Arc length along the geodesic (m) and height (m) at t, without the geometry.
  double distanceAt(double t) const;
  double heightAt(double t) const;
  // Geodetic latitude, longitude and azimuth (rad) of the geodesic's point at arc length s.
  void geodesicPoint(double s, double* lat, double* lon, double* azimuth) const;

 private:
  struct Piece {
    double t0 = 0.0, t1 = 0.0;
    double s0 = 0.0, v0 = 0.0, a0 = 0.0, jerk = 0.0;   // along the geodesic
    double h0 = 0.0, w0 = 0.0, b0 = 0.0, hjerk = 0.0;  // height, vertical rate, accel, jerk
    int leg = -1;
  };
  const Piece& pieceAt(double t) const;

  LegRouteSpec spec_;
  EarthModel earth_;
  std::shared_ptr<const GeographicLib::GeodesicLine> line_;
  std::vector<Piece> pieces_;
  std::vector<double> starts_;
  double end_time_ = 0.0;
};

}  // namespace fai
