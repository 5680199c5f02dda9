// A route of legs: great-circle runs, turns at a rate, speed changes at an acceleration and
// holds. Transitions are jerk-limited (as real vehicles are), so the acceleration is continuous:
// a jump in acceleration would turn, in any sampled loop, into a velocity error. Between
// breakpoints each piece is a closed-form rotation of the track frame (straight runs and steady
// turns), or, while the turn rate ramps, an accurate Magnus integration from dense checkpoints.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "free_azimuth_ins/routes/route.h"

namespace fai {

struct LegSpec {
  // kClimb: WGS-84 only (the sphere has no height).
  enum class Type { kGreatCircle, kTurn, kSpeedChange, kHold, kClimb };
  Type type = Type::kHold;
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double duration = kUnset;        // s (great_circle or hold)
  double distance = kUnset;        // m (great_circle, instead of duration)
  double heading_change = kUnset;  // rad, positive to starboard (clockwise seen from above)
  double to_heading = kUnset;      // rad, instead of heading_change: the shorter way round
  double rate = kUnset;            // rad/s, turn rate (> 0)
  double to_speed = kUnset;        // m/s (speed_change)
  double acceleration = kUnset;    // m/s^2 (> 0); climb: the vertical acceleration limit
  double to_height = kUnset;       // m above the ellipsoid (climb)
  double by_height = kUnset;       // m, instead of to_height: the change (climb)
  double climb_rate = kUnset;      // m/s (> 0): the vertical speed of a climb or descent
};
// Accepted heights above the ellipsoid: from below the Dead Sea to the edge of space.
constexpr double kMinHeight = -500.0, kMaxHeight = 100000.0;

struct LegRouteSpec {
  double lat0 = 0.0;       // rad
  double lon0 = 0.0;       // rad
  double heading0 = 0.0;   // rad, from North toward East
  double speed0 = 0.0;     // m/s
  double height0 = 0.0;    // m above the ellipsoid (WGS-84 only)
  double jerk_max = 0.05;  // m/s^3, limit on the rate of change of acceleration
  std::vector<LegSpec> legs;
  SwaySpec sway;
  void validate(const std::string& prefix) const;
};

class LegRoute : public Route {
 public:
  LegRoute(const LegRouteSpec& spec, const EarthModel& earth);  // throws ConfigError
  VehicleState at(double t, bool full = true) const override;
  double endTime() const override { return end_time_; }
  std::string describe() const override;
  int pieceCount() const { return static_cast<int>(pieces_.size()); }

 private:
  struct Piece {
    double t0 = 0.0, t1 = 0.0;
    Matrix3d C0 = Matrix3d::Identity();     // C_FtoE at t0
    double v0 = 0.0, a0 = 0.0, jerk = 0.0;  // speed v = v0 + a0 tau + jerk tau^2 / 2
    double r0 = 0.0, rdot = 0.0;            // heading rate r = r0 + rdot tau
    int leg = -1;
    std::vector<Matrix3d> checkpoints;  // ramps only: C_FtoE every kCheckpointDt from t0
  };
  static constexpr double kCheckpointDt = 0.25;

  Matrix3d frameAt(const Piece& p, double tau) const;
  static Matrix3d magnusStep(const Piece& p, const Matrix3d& C, double ta, double tb, double R);
  void addPiece(Piece p);

  LegRouteSpec spec_;
  EarthModel earth_;
  std::vector<Piece> pieces_;
  std::vector<double> starts_;
  double end_time_ = 0.0;
};

}  // namespace fai
