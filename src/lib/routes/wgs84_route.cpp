#include "free_azimuth_ins/routes/wgs84_route.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

namespace {

constexpr double kStencil = 2000.0;  // m, arc-length step of the central differences

bool isSet(double v) {
  return !std::isnan(v);
}

// Duration of a jerk-limited change of a rate by w (> 0) at acceleration limit A and jerk J.
double rampDuration(double w, double A, double J) {
  return w >= A * A / J ? w / A + A / J : 2.0 * std::sqrt(w / J);
}

}  // namespace

Wgs84Route::Wgs84Route(const LegRouteSpec& spec, const EarthModel& earth)
    : spec_(spec), earth_(earth) {
  earth_.validate();
  spec_.validate("route");
  if (earth_.model != EarthShape::kWgs84)
    throw ConfigError("earth.model", earthShapeName(earth_.model),
                      "this route is the WGS-84 truth: needs wgs84");
  line_ = std::make_shared<const GeographicLib::GeodesicLine>(GeographicLib::Geodesic::WGS84().Line(
      spec_.lat0 * kRadToDeg, spec_.lon0 * kRadToDeg, spec_.heading0 * kRadToDeg,
      GeographicLib::Geodesic::LATITUDE | GeographicLib::Geodesic::LONGITUDE |
          GeographicLib::Geodesic::AZIMUTH | GeographicLib::Geodesic::DISTANCE_IN));
  const double J = spec_.jerk_max;
  double t = 0.0, s = 0.0, v = spec_.speed0, h = spec_.height0, w = 0.0;

  auto push = [&](double T, double a0, double jerk, double b0, double hjerk, int leg) {
    Piece p;
    p.t0 = t;
    p.t1 = t + T;
    p.s0 = s;
    p.v0 = v;
    p.a0 = a0;
    p.jerk = jerk;
    p.h0 = h;
    p.w0 = w;
    p.b0 = b0;
    p.hjerk = hjerk;
    p.leg = leg;
    starts_.push_back(p.t0);
    pieces_.push_back(p);
    if (std::isfinite(T)) {
      s += T * (v + T * (0.5 * a0 + T * jerk / 6.0));
      v += T * (a0 + 0.5 * jerk * T);
      h += T * (w + T * (0.5 * b0 + T * hjerk / 6.0));
      w += T * (b0 + 0.5 * hjerk * T);
      t += T;
    }
  };
  // Trapezoidal profile of an acceleration for a change delta of a rate (the speed, or the
  // vertical rate), acceleration limit A, jerk limit J: ramp up, hold, ramp down.
  auto trapezoid = [&](double delta, double A, bool vertical, int leg) {
    const double sgn = delta >= 0 ? 1.0 : -1.0, d = std::fabs(delta);
    double Tj = A / J, Tc = 0.0, peak = A;
    if (d >= A * Tj) {
      Tc = (d - A * Tj) / A;
    } else {
      peak = std::sqrt(d * J);
      Tj = peak / J;
    }
    auto piece = [&](double T, double acc, double jerk) {
      if (vertical)
        push(T, 0, 0, acc, jerk, leg);
      else
        push(T, acc, jerk, 0, 0, leg);
    };
    piece(Tj, 0.0, sgn * J);
    if (Tc > 0)
      piece(Tc, sgn * peak, 0.0);
    piece(Tj, sgn * peak, -sgn * J);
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
      case LegSpec::Type::kSpeedChange:
        if (l.to_speed != v)
          trapezoid(l.to_speed - v, l.acceleration, false, leg);
        break;
      case LegSpec::Type::kTurn:
        throw ConfigError(f, "turn",
                          "turns are not modelled on earth.model wgs84 yet (great_circle, "
                          "speed_change, hold and climb are): the route follows one geodesic");
      case LegSpec::Type::kClimb: {
        const double target = isSet(l.to_height) ? l.to_height : h + l.by_height;
        if (!(target >= kMinHeight && target <= kMaxHeight))
          throw ConfigError(f + (isSet(l.to_height) ? ".to_height_m" : ".by_height_m"),
                            formatValue(isSet(l.to_height) ? l.to_height : l.by_height),
                            "the climb would end at " + formatValue(target) +
                                " m: heights must stay in [" + formatValue(kMinHeight) + ", " +
                                formatValue(kMaxHeight) + "] m");
        const double dh = target - h, d = std::fabs(dh), A = l.acceleration;
        if (d == 0.0)
          break;
        // Vertical rate: up to the leg's rate, held, and back to 0; the rate's ramps average
        // half the rate, so the height covered is rate * (ramp + hold). A climb too short to
        // reach its rate peaks lower: w * rampDuration(w) = d, solved by bisection (monotonic).
        double rate = l.climb_rate, hold = 0.0;
        if (d >= rate * rampDuration(rate, A, J)) {
          hold = d / rate - rampDuration(rate, A, J);
        } else {
          double lo = 0.0, hi = rate;
          for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
            const double mid = 0.5 * (lo + hi);
            (mid * rampDuration(mid, A, J) < d ? lo : hi) = mid;
            if (mid == lo && mid == hi)
              break;
          }
          rate = 0.5 * (lo + hi);
        }
        const double sgn = dh > 0 ? 1.0 : -1.0;
        trapezoid(sgn * rate, A, true, leg);
        if (hold > 0.0)
          push(hold, 0, 0, 0, 0, leg);
        trapezoid(-sgn * rate, A, true, leg);
        w = 0.0;  // rounding residue of the two ramps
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
  // After the last leg the vehicle keeps its speed and height on the geodesic.
  push(std::numeric_limits<double>::infinity(), 0, 0, 0, 0, -1);
  pieces_.back().t1 = std::numeric_limits<double>::infinity();
}

const Wgs84Route::Piece& Wgs84Route::pieceAt(double t) const {
  auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
  const size_t idx = it == starts_.begin() ? 0 : static_cast<size_t>(it - starts_.begin()) - 1;
  return pieces_[idx];
}

double Wgs84Route::distanceAt(double t) const {
  const Piece& p = pieceAt(t);
  const double tau = t - p.t0;
  return p.s0 + tau * (p.v0 + tau * (0.5 * p.a0 + tau * p.jerk / 6.0));
}

double Wgs84Route::heightAt(double t) const {
  const Piece& p = pieceAt(t);
  const double tau = t - p.t0;
  return p.h0 + tau * (p.w0 + tau * (0.5 * p.b0 + tau * p.hjerk / 6.0));
}

void Wgs84Route::geodesicPoint(double s, double* lat, double* lon, double* azimuth) const {
  double la, lo, az;
  line_->Position(s, la, lo, az);
  *lat = la * kDegToRad;
  *lon = lo * kDegToRad;
  *azimuth = az * kDegToRad;
}

VehicleState Wgs84Route::at(double t, bool) const {
  const Piece& p = pieceAt(t);
  const double tau = t - p.t0;
  const double s = p.s0 + tau * (p.v0 + tau * (0.5 * p.a0 + tau * p.jerk / 6.0));
  const double sd = p.v0 + tau * (p.a0 + 0.5 * p.jerk * tau);
  const double sdd = p.a0 + p.jerk * tau;
  const double h = p.h0 + tau * (p.w0 + tau * (0.5 * p.b0 + tau * p.hjerk / 6.0));
  const double hd = p.w0 + tau * (p.b0 + 0.5 * p.hjerk * tau);
  const double hdd = p.b0 + p.hjerk * tau;

  // The geodesic's surface point r0 and normal n at s + k * kStencil, k = -2..2.
  Vector3d r0[5], n[5];
  double az_c = 0.0;
  for (int k = 0; k < 5; ++k) {
    double la, lo, az;
    line_->Position(s + (k - 2) * kStencil, la, lo, az);
    double X, Y, Z;
    GeographicLib::Geocentric::WGS84().Forward(la, lo, 0.0, X, Y, Z);
    r0[k] = Vector3d(X, Y, Z);
    n[k] = upFromLatLon(la * kDegToRad, lo * kDegToRad);  // Geocentric's Up column, exactly
    if (k == 2)
      az_c = az;
  }
  auto d1 = [](const Vector3d* f) {
    return ((f[0] - f[2]) - 8.0 * (f[1] - f[2]) + 8.0 * (f[3] - f[2]) - (f[4] - f[2])) /
           (12.0 * kStencil);
  };
  auto d2 = [](const Vector3d* f) {
    return (-(f[0] - f[2]) + 16.0 * (f[1] - f[2]) + 16.0 * (f[3] - f[2]) - (f[4] - f[2])) /
           (12.0 * kStencil * kStencil);
  };
  const Vector3d dn = d1(n), ddn = d2(n);
  const Vector3d ps = d1(r0) + h * dn;    // d r / d s
  const Vector3d pss = d2(r0) + h * ddn;  // d2 r / d s2

  VehicleState st;
  st.t = t;
  st.n_E = n[2];
  st.r_E = r0[2] + h * n[2];
  st.height = h;
  st.v_E = ps * sd + n[2] * hd;
  st.a_E = pss * (sd * sd) + ps * sdd + 2.0 * dn * (sd * hd) + n[2] * hdd;
  // Track frame F: x horizontal along the geodesic, z the ellipsoid normal, y to the left.
  const Vector3d z = n[2];
  const Vector3d x = (ps - ps.dot(z) * z).normalized();
  const Vector3d y = z.cross(x);
  const Vector3d zdot = dn * sd;
  const Vector3d xdot = (pss * sd + dn * hd - x * x.dot(pss * sd + dn * hd)) / ps.norm();
  const Vector3d ydot = zdot.cross(x) + z.cross(xdot);
  const Vector3d omega_EF_E = 0.5 * (x.cross(xdot) + y.cross(ydot) + z.cross(zdot));
  Matrix3d C_FtoE;
  C_FtoE.col(0) = x;
  C_FtoE.col(1) = y;
  C_FtoE.col(2) = z;
  const Vector3d omega_EF_F = C_FtoE.transpose() * omega_EF_E;
  st.speed = sd;
  st.heading = wrapPi(az_c * kDegToRad);
  st.heading_rate = -omega_EF_F.z();  // the sphere's convention: omega_F = (0, v/R, -r)
  Matrix3d C_BtoF;
  Vector3d omega_FB_B;
  spec_.sway.evaluate(t, &C_BtoF, &omega_FB_B);
  st.C_BtoE = C_FtoE * C_BtoF;
  st.omega_EB_B = C_BtoF.transpose() * omega_EF_F + omega_FB_B;
  return st;
}

std::string Wgs84Route::describe() const {
  std::ostringstream o;
  o << "WGS-84 route of " << spec_.legs.size() << " legs (" << pieces_.size() - 1
    << " pieces) on one geodesic, " << endTime() << " s";
  return o.str();
}

}  // namespace fai
