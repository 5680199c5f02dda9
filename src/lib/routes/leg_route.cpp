#include "free_azimuth_ins/routes/leg_route.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/math/attitude_integration.h"

namespace fai {

namespace {

// A heading change needs a lateral jerk of v * r'; below this speed the turn-rate ramp is
// limited as if the vehicle moved at it, so that turning on the spot stays smooth too.
constexpr double kTurnRampSpeedFloor = 1.0;  // m/s

bool isSet(double v) {
  return !std::isnan(v);
}

// Heading (from North toward East) of the x axis of a track frame.
double headingOf(const Matrix3d& C_FtoE) {
  return azimuthOf(C_FtoE.col(0), C_FtoE.col(2));
}

}  // namespace

void LegRouteSpec::validate(const std::string& prefix) const {
  requireAngleRange(prefix + ".start.lat_deg", lat0, -90.0, 90.0);
  requireAngleRange(prefix + ".start.lon_deg", lon0, -360.0, 360.0);
  requireAngleFinite(prefix + ".start.heading_deg", heading0);
  requireRange(prefix + ".start.speed", speed0, 0.0, 20000.0);
  requireRange(prefix + ".start.height_m", height0, kMinHeight, kMaxHeight);
  requirePositive(prefix + ".jerk_max", jerk_max);
  if (legs.empty())
    throw ConfigError(prefix + ".legs", "[]", "a route needs at least one leg");
  for (size_t i = 0; i < legs.size(); ++i) {
    const LegSpec& l = legs[i];
    const std::string f = prefix + ".legs[" + std::to_string(i) + "]";
    switch (l.type) {
      case LegSpec::Type::kGreatCircle:
        if (isSet(l.duration) == isSet(l.distance))
          throw ConfigError(f, "great_circle", "give exactly one of duration or distance");
        if (isSet(l.duration))
          requirePositive(f + ".duration", l.duration);
        if (isSet(l.distance))
          requirePositive(f + ".distance", l.distance);
        break;
      case LegSpec::Type::kHold:
        requirePositive(f + ".duration", l.duration);
        break;
      case LegSpec::Type::kTurn:
        if (isSet(l.heading_change) == isSet(l.to_heading))
          throw ConfigError(f, "turn", "give exactly one of heading_change_deg or to_heading_deg");
        if (isSet(l.heading_change))
          requireAngleFinite(f + ".heading_change_deg", l.heading_change);
        if (isSet(l.to_heading))
          requireAngleFinite(f + ".to_heading_deg", l.to_heading);
        requireAnglePositive(f + ".rate_deg_s", l.rate);
        requireAngleRange(f + ".rate_deg_s", l.rate, 0.0, 57.0);
        break;
      case LegSpec::Type::kSpeedChange:
        requireRange(f + ".to_speed", l.to_speed, 0.0, 20000.0);
        requirePositive(f + ".acceleration", l.acceleration);
        break;
      case LegSpec::Type::kClimb:
        if (isSet(l.to_height) == isSet(l.by_height))
          throw ConfigError(f, "climb", "give exactly one of to_height_m or by_height_m");
        if (isSet(l.to_height))
          requireRange(f + ".to_height_m", l.to_height, kMinHeight, kMaxHeight);
        if (isSet(l.by_height))
          requireRange(f + ".by_height_m", l.by_height, kMinHeight - kMaxHeight,
                       kMaxHeight - kMinHeight);
        requireRange(f + ".rate_m_s", l.climb_rate, 0.0, 1000.0);
        requirePositive(f + ".rate_m_s", l.climb_rate);
        requirePositive(f + ".acceleration", l.acceleration);
        break;
    }
  }
  sway.validate(prefix + ".sway");
}

LegRoute::LegRoute(const LegRouteSpec& spec, const EarthModel& earth) : spec_(spec), earth_(earth) {
  earth_.validate();
  spec_.validate("route");
  // The sphere has no height: heights and climbs need the WGS-84 truth (wgs84_route.h).
  if (spec_.height0 != 0.0)
    throw ConfigError("route.start.height_m", formatValue(spec_.height0),
                      "heights need earth.model: wgs84 (the sphere S has none)");
  for (size_t i = 0; i < spec_.legs.size(); ++i)
    if (spec_.legs[i].type == LegSpec::Type::kClimb)
      throw ConfigError("route.legs[" + std::to_string(i) + "]", "climb",
                        "a climb needs earth.model: wgs84 (the sphere S has no height)");
  const double J = spec_.jerk_max;
  // Initial track frame: x along the heading, y to the left, z Up.
  const Matrix3d G = C_GtoE(spec_.lat0, spec_.lon0);
  Matrix3d C;
  C.col(0) = std::sin(spec_.heading0) * G.col(0) + std::cos(spec_.heading0) * G.col(1);
  C.col(2) = G.col(2);
  C.col(1) = C.col(2).cross(C.col(0));
  double t = 0.0, v = spec_.speed0;

  // Appends one piece starting at the current state and advances the state to its end.
  auto push = [&](double T, double a0, double jerk, double r0, double rdot, int leg) {
    Piece p;
    p.t0 = t;
    p.t1 = t + T;
    p.C0 = C;
    p.v0 = v;
    p.a0 = a0;
    p.jerk = jerk;
    p.r0 = r0;
    p.rdot = rdot;
    p.leg = leg;
    addPiece(p);
    if (std::isfinite(T)) {
      C = frameAt(pieces_.back(), T);
      v = v + a0 * T + 0.5 * jerk * T * T;
      t += T;
    }
  };
  // Trapezoidal profile of a rate (acceleration or turn rate) for a total change delta, rate
  // limit A and limit on the rate of the rate Jr: ramp up, hold, ramp down.
  auto trapezoid = [&](double delta, double A, double Jr, bool is_turn, int leg) {
    const double sgn = delta >= 0 ? 1.0 : -1.0, d = std::fabs(delta);
    double Tj = A / Jr, Tc = 0.0, peak = A;
    if (d >= A * Tj) {
      Tc = (d - A * Tj) / A;
    } else {
      peak = std::sqrt(d * Jr);
      Tj = peak / Jr;
    }
    if (is_turn) {
      push(Tj, 0, 0, 0.0, sgn * Jr, leg);
      if (Tc > 0)
        push(Tc, 0, 0, sgn * peak, 0.0, leg);
      push(Tj, 0, 0, sgn * peak, -sgn * Jr, leg);
    } else {
      push(Tj, 0.0, sgn * Jr, 0, 0, leg);
      if (Tc > 0)
        push(Tc, sgn * peak, 0.0, 0, 0, leg);
      push(Tj, sgn * peak, -sgn * Jr, 0, 0, leg);
    }
  };

  for (size_t i = 0; i < spec_.legs.size(); ++i) {
    const LegSpec& l = spec_.legs[i];
    const std::string f = "route.legs[" + std::to_string(i) + "]";
    const int leg = static_cast<int>(i);
    switch (l.type) {
      case LegSpec::Type::kGreatCircle: {
        double T = l.duration;
        if (isSet(l.distance)) {
          if (v <= 0.0)
            throw ConfigError(f + ".distance", formatValue(l.distance),
                              "the vehicle is at rest here: give a duration or change speed first");
          T = l.distance / v;
        }
        push(T, 0, 0, 0, 0, leg);
        break;
      }
      case LegSpec::Type::kHold:
        push(l.duration, 0, 0, 0, 0, leg);
        break;
      case LegSpec::Type::kClimb:  // rejected above
        break;
      case LegSpec::Type::kSpeedChange:
        if (l.to_speed != v)
          trapezoid(l.to_speed - v, l.acceleration, J, false, leg);
        break;
      case LegSpec::Type::kTurn: {
        double delta = l.heading_change;
        if (isSet(l.to_heading)) {
          const Vector3d n = C.col(2);
          if (std::hypot(n.x(), n.y()) < 1e-9)
            throw ConfigError(f + ".to_heading_deg", formatValue(l.to_heading * kRadToDeg),
                              "a heading is undefined at the pole: use heading_change");
          delta = wrapPi(l.to_heading - headingOf(C));
        }
        if (delta != 0.0)
          trapezoid(delta, l.rate, J / std::max(v, kTurnRampSpeedFloor), true, leg);
        break;
      }
    }
  }
  if (pieces_.empty())
    throw ConfigError("route.legs", std::to_string(spec_.legs.size()) + " legs",
                      "the legs leave nothing to do: every leg has zero length");
  for (size_t i = 1; i < pieces_.size(); ++i)
    breakpoints_.push_back(pieces_[i].t0);
  end_time_ = pieces_.back().t1;
  breakpoints_.push_back(end_time_);
  // After the last leg the vehicle keeps its speed on a great circle.
  push(std::numeric_limits<double>::infinity(), 0, 0, 0, 0, -1);
  pieces_.back().t1 = std::numeric_limits<double>::infinity();
}

void LegRoute::addPiece(Piece p) {
  const bool ramp =
      !(p.r0 == 0.0 && p.rdot == 0.0) && !(p.rdot == 0.0 && p.a0 == 0.0 && p.jerk == 0.0);
  if (ramp) {
    const double T = p.t1 - p.t0;
    const int n = static_cast<int>(std::ceil(T / kCheckpointDt)) + 1;
    p.checkpoints.reserve(n);
    p.checkpoints.push_back(p.C0);
    for (int i = 1; i < n; ++i)
      p.checkpoints.push_back(orthonormalize(magnusStep(
          p, p.checkpoints.back(), (i - 1) * kCheckpointDt, i * kCheckpointDt, earth_.R)));
  }
  starts_.push_back(p.t0);
  pieces_.push_back(std::move(p));
}

Matrix3d LegRoute::magnusStep(const Piece& p, const Matrix3d& C, double ta, double tb, double R) {
  const double h = tb - ta;
  // Track-frame rate relative to the Earth, in its own axes: (0, v/R, -heading rate).
  auto omega = [&](double s) {
    const double tau = ta + s * h;
    const double v = p.v0 + p.a0 * tau + 0.5 * p.jerk * tau * tau;
    return Vector3d(0.0, v / R, -(p.r0 + p.rdot * tau));
  };
  return C * expSO3(magnusRotationVector(h, omega));
}

Matrix3d LegRoute::frameAt(const Piece& p, double tau) const {
  const double R = earth_.R;
  if (p.r0 == 0.0 && p.rdot == 0.0) {
    // Great circle: rotation about the track frame's y axis by the distance run over R.
    const double s = tau * (p.v0 + tau * (0.5 * p.a0 + tau * p.jerk / 6.0));
    return p.C0 * Ry(s / R);
  }
  if (p.rdot == 0.0 && p.a0 == 0.0 && p.jerk == 0.0)
    return p.C0 * expSO3(Vector3d(0.0, p.v0 / R, -p.r0) * tau);  // steady turn: small circle
  const int last = static_cast<int>(p.checkpoints.size()) - 1;
  const int k = std::clamp(static_cast<int>(std::floor(tau / kCheckpointDt)), 0, last);
  return magnusStep(p, p.checkpoints[k], k * kCheckpointDt, tau, R);
}

VehicleState LegRoute::at(double t, bool full) const {
  auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
  const size_t idx = it == starts_.begin() ? 0 : static_cast<size_t>(it - starts_.begin()) - 1;
  const Piece& p = pieces_[idx];
  const double tau = t - p.t0;
  const Matrix3d C = frameAt(p, tau);
  const double v = p.v0 + p.a0 * tau + 0.5 * p.jerk * tau * tau;
  const double a = p.a0 + p.jerk * tau;
  const double r = p.r0 + p.rdot * tau;
  VehicleState s;
  s.t = t;
  s.n_E = C.col(2);
  s.v_E = v * C.col(0);
  // d/dt (v x_F) = v' x_F + v (omega_F x x_F) = v' x_F - (v^2/R) z_F - v r y_F.
  s.a_E = a * C.col(0) - (v * v / earth_.R) * C.col(2) - v * r * C.col(1);
  s.speed = v;
  s.heading_rate = r;
  s.heading = full ? headingOf(C) : std::numeric_limits<double>::quiet_NaN();
  Matrix3d C_BtoF;
  Vector3d omega_FB_B;
  spec_.sway.evaluate(t, &C_BtoF, &omega_FB_B);
  s.C_BtoE = C * C_BtoF;
  s.omega_EB_B = C_BtoF.transpose() * Vector3d(0.0, v / earth_.R, -r) + omega_FB_B;
  return s;
}

std::string LegRoute::describe() const {
  std::ostringstream o;
  o << "route of " << spec_.legs.size() << " legs (" << pieces_.size() - 1 << " pieces), "
    << endTime() << " s";
  return o.str();
}

}  // namespace fai
