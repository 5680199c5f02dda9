// SampledRoute: a smoothing cubic spline through sampled Up vectors, renormalised onto the sphere.
#include "free_azimuth_ins/routes/sampled_route.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/routes/leg_route.h"

using namespace fai;

namespace {

constexpr double kDeg = M_PI / 180.0;

const EarthModel kEarth;

bool allFinite(const VehicleState& s) {
  return s.n_E.allFinite() && s.v_E.allFinite() && s.a_E.allFinite() && s.C_BtoE.allFinite() &&
         s.omega_EB_B.allFinite() && std::isfinite(s.heading) && std::isfinite(s.speed) &&
         std::isfinite(s.heading_rate);
}

RouteSample sampleOf(const Vector3d& n_E, double t, double heading = LegSpec::kUnset) {
  const GeoPosition g = latLonFromUp(n_E);
  RouteSample s;
  s.t = t;
  s.lat = g.lat;
  s.lon = g.lon;
  s.heading = heading;
  return s;
}

// Samples of a route every dt over [t0, t1].
SampledRouteSpec samplesOf(const Route& r, double t0, double t1, double dt, bool headings) {
  SampledRouteSpec spec;
  const int n = static_cast<int>(std::floor((t1 - t0) / dt + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) {
    const VehicleState s = r.at(t0 + i * dt);
    spec.samples.push_back(sampleOf(s.n_E, s.t, headings ? s.heading : LegSpec::kUnset));
  }
  return spec;
}

LegSpec greatCircle(double duration) {
  LegSpec l;
  l.type = LegSpec::Type::kGreatCircle;
  l.duration = duration;
  return l;
}

// 45 deg N, heading 30 deg, 10 m/s: 600 s straight, 90 deg to starboard at 1 deg/s, 600 s.
LegRoute turnRoute() {
  LegRouteSpec spec;
  spec.lat0 = 45 * kDeg;
  spec.lon0 = 10 * kDeg;
  spec.heading0 = 30 * kDeg;
  spec.speed0 = 10.0;
  spec.jerk_max = 0.05;
  LegSpec turn;
  turn.type = LegSpec::Type::kTurn;
  turn.heading_change = 90 * kDeg;
  turn.rate = 1 * kDeg;
  spec.legs = {greatCircle(600), turn, greatCircle(600)};
  return LegRoute(spec, kEarth);
}

// Cruise at 10 m/s, brake to a stop, stand for 60 s, speed up again and run on.
LegRoute stopRoute() {
  LegRouteSpec spec;
  spec.lat0 = 60 * kDeg;
  spec.heading0 = -50 * kDeg;
  spec.speed0 = 10.0;
  LegSpec stop, go;
  stop.type = go.type = LegSpec::Type::kSpeedChange;
  stop.to_speed = 0.0;
  go.to_speed = 10.0;
  stop.acceleration = go.acceleration = 0.5;
  LegSpec hold;
  hold.type = LegSpec::Type::kHold;
  hold.duration = 60.0;
  spec.legs = {greatCircle(100), stop, hold, go, greatCircle(100)};
  return LegRoute(spec, kEarth);
}

}  // namespace

TEST(SampledRoute, InterpolationPassesThroughSamples) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-30.0, 30.0);  // m
  SampledRouteSpec spec;
  for (int i = 0; i < 200; ++i) {  // an irregular, wiggly track with uneven spacing
    const Matrix3d G = C_GtoE(30 * kDeg, 40 * kDeg);
    const Vector3d r =
        kEarth.R * G.col(2) + (15.0 * i + jitter(rng)) * G.col(1) + jitter(rng) * G.col(0);
    spec.samples.push_back(sampleOf(r.normalized(), 1.5 * i + 0.4 * std::sin(i)));
  }
  const SampledRoute route(spec, kEarth);
  double worst = 0.0;
  for (const RouteSample& s : spec.samples)
    worst = std::max(worst, kEarth.R * (route.at(s.t).n_E - upFromLatLon(s.lat, s.lon)).norm());
  std::printf("interpolation: worst position error at the samples %.3g m\n", worst);
  // The spline takes the sample values exactly; all that is left is the rounding of unit
  // vectors (1e-16 R ~ 1e-9 m). 1e-6 m leaves room for that and would catch any bias.
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(route.endTime(), spec.samples.back().t);
  EXPECT_EQ(route.breakpoints().size(), spec.samples.size() - 1);  // t_1 .. t_last (t_0 = 0)
}

TEST(SampledRoute, ReproducesLegRoute) {
  const LegRoute legs = turnRoute();
  const double T = std::floor(legs.endTime());
  const SampledRoute route(samplesOf(legs, 0.0, T, 1.0, false), kEarth);
  double ep = 0, ev = 0, ea = 0, ea_far = 0, ev_far = 0;
  for (double t = 0.5; t < T; t += 1.0) {
    const VehicleState a = route.at(t), b = legs.at(t);
    ep = std::max(ep, kEarth.R * (a.n_E - b.n_E).norm());
    ev = std::max(ev, (a.v_E - b.v_E).norm());
    ea = std::max(ea, (a.a_E - b.a_E).norm());
    // More than 8 s from the turn's four jerk steps (600, 603.5, 690, 693.5 s): the great
    // circles and the steady turn.
    if (t < 592 || (t > 612 && t < 682) || t > 702) {
      ev_far = std::max(ev_far, (a.v_E - b.v_E).norm());
      ea_far = std::max(ea_far, (a.a_E - b.a_E).norm());
    }
    EXPECT_NEAR(wrapPi(a.heading - b.heading), 0.0, 1e-3) << t;
  }
  std::printf(
      "LegRoute at mid-sample times: position %.3g m, velocity %.3g m/s, "
      "acceleration %.3g m/s^2; away from the turn's ends %.3g m/s, %.3g m/s^2\n",
      ep, ev, ea, ev_far, ea_far);
  // The route's jerk steps by dJ = v rdot = 0.05 m/s^3 at the turn's four transitions. A cubic
  // spline with spacing h = 1 s spreads such a step over a few knot intervals, with errors that
  // scale as c0 dJ h^3, c1 dJ h^2 and c2 dJ h; the coefficients of an interpolating spline fit to
  // a truncated cubic are about c0 = 0.01, c1 = 0.005 (at mid-sample times), c2 = 0.2. That
  // gives 5e-4 m, 2.5e-4 m/s and 1e-2 m/s^2; the tolerances are about twice that. Elsewhere the
  // path is a great circle or a steady turn (f'''' <= a r^2 = 5e-5 m/s^4), whose spline error
  // 5/384 h^4 f'''' ~ 7e-7 m (h^3/24 f'''' ~ 2e-6 m/s, h^2/12 f'''' ~ 4e-6 m/s^2) is far smaller.
  EXPECT_LT(ep, 1e-3);
  EXPECT_LT(ev, 1e-3);
  EXPECT_LT(ea, 2e-2);
  EXPECT_LT(ev_far, 1e-5);
  EXPECT_LT(ea_far, 1e-5);
}

TEST(SampledRoute, DerivativesAreConsistent) {
  const LegRoute legs = turnRoute();
  SampledRouteSpec spec = samplesOf(legs, 0.0, 1200.0, 1.0, false);
  spec.sway.roll_amplitude = 3 * kDeg;
  spec.sway.pitch_amplitude = 2 * kDeg;
  const SampledRoute route(spec, kEarth);
  const double R = kEarth.R, d = 1e-2;
  double ev = 0, ea = 0, ew = 0;
  // Mid-interval times (the jerk jumps at the knots), in the turn and in both extrapolations.
  for (double t : {-20.5, 3.5, 300.5, 601.5, 602.5, 640.5, 692.5, 1199.5, 1250.5}) {
    const VehicleState s = route.at(t), sp = route.at(t + d), sm = route.at(t - d);
    ev = std::max(ev, ((R * sp.n_E - R * sm.n_E) / (2 * d) - s.v_E).norm());
    ea = std::max(ea, ((sp.v_E - sm.v_E) / (2 * d) - s.a_E).norm());
    // d(C_BtoE)/dt = C_BtoE [omega_EB_B x], with a shorter step for the faster sway.
    const double dw = 1e-3;
    const Matrix3d W =
        s.C_BtoE.transpose() * (route.at(t + dw).C_BtoE - route.at(t - dw).C_BtoE) / (2 * dw);
    ew = std::max(ew, (Vector3d(W(2, 1), W(0, 2), W(1, 0)) - s.omega_EB_B).norm());
  }
  std::printf("finite differences: velocity %.3g m/s, acceleration %.3g m/s^2, rate %.3g rad/s\n",
              ev, ea, ew);
  // Step d = 0.01 s: truncation d^2/6 |x'''| is ~1e-6 m/s (jerk <= 0.1 m/s^3) and ~1e-13 m/s^2
  // (a piecewise cubic has no snap but for the tiny normalisation term); rounding is
  // eps R / d ~ 1e-7 m/s. For the rate, dw = 1e-3 s: the sway rate's omega'' ~ 0.013 rad/s^3
  // gives dw^2/6 omega'' ~ 2e-9 rad/s. A wrong chain rule or frame rate would be off by whole
  // terms: v^2/R = 1.6e-5 m/s^2, v/R = 1.6e-6 rad/s.
  EXPECT_LT(ev, 1e-5);
  EXPECT_LT(ea, 1e-7);
  EXPECT_LT(ew, 1e-7);
}

TEST(SampledRoute, AccelerationContinuousAcrossKnots) {
  const LegRoute legs = turnRoute();
  const SampledRoute route(samplesOf(legs, 0.0, 1200.0, 1.0, false), kEarth);
  double jump_a = 0, jump_v = 0, jerk_step = 0;
  for (double ti = 595; ti <= 700; ti += 1.0) {
    const double e = 1e-7;
    const VehicleState l = route.at(ti - e), r = route.at(ti + e);
    jump_a = std::max(jump_a, (r.a_E - l.a_E).norm());
    jump_v = std::max(jump_v, (r.v_E - l.v_E).norm());
    // The jerk does jump (a kink in a_E): the left and right slopes differ.
    const double k = 1e-3;
    const Vector3d jl = (l.a_E - route.at(ti - k).a_E) / k, jr = (route.at(ti + k).a_E - r.a_E) / k;
    jerk_step = std::max(jerk_step, (jr - jl).norm());
  }
  std::printf(
      "across knots: acceleration step %.3g m/s^2, velocity step %.3g m/s, "
      "largest jerk step %.3g m/s^3\n",
      jump_a, jump_v, jerk_step);
  // Over 2e-7 s the acceleration changes by jerk * 2e-7 < 1e-7 m/s^2; a step in it would be of
  // the size of the turn's acceleration, 0.17 m/s^2.
  EXPECT_LT(jump_a, 1e-6);
  EXPECT_LT(jump_v, 1e-6);
  EXPECT_GT(jerk_step, 1e-3);  // the knots are real breakpoints, as breakpoints_ says
}

TEST(SampledRoute, CrossesThePole) {
  // A meridian great circle over the North Pole at 250 m/s, at the pole at t = 200 s.
  const double v = 250.0, tp = 200.0;
  const Vector3d u(std::cos(200 * kDeg), std::sin(200 * kDeg), 0.0);  // toward lon 200 deg
  auto truth = [&](double t) {
    const double th = v * (t - tp) / kEarth.R;
    return std::make_pair(Vector3d(std::cos(th) * Vector3d::UnitZ() + std::sin(th) * u),
                          Vector3d(v * (-std::sin(th) * Vector3d::UnitZ() + std::cos(th) * u)));
  };
  SampledRouteSpec spec;
  for (int i = 0; i <= 400; ++i)
    spec.samples.push_back(sampleOf(truth(i).first, i));
  const SampledRoute route(spec, kEarth);
  double ep = 0, ev = 0, es = 0, ea = 0;
  bool finite = true;
  for (double t = -5.0; t <= 405.0; t += 0.05) {
    const VehicleState s = route.at(t);
    finite = finite && allFinite(s);
    ep = std::max(ep, kEarth.R * (s.n_E - truth(t).first).norm());
    ev = std::max(ev, (s.v_E - truth(t).second).norm());
    es = std::max(es, std::fabs(s.speed - v));
    ea = std::max(ea, (s.a_E + (v * v / kEarth.R) * truth(t).first).norm());
  }
  EXPECT_TRUE(finite);
  EXPECT_TRUE(allFinite(route.at(tp)));  // exactly at the pole
  std::printf(
      "polar crossing: position %.3g m, velocity %.3g m/s, speed %.3g m/s, "
      "acceleration %.3g m/s^2\n",
      ep, ev, es, ea);
  // A great circle's components are sinusoids of rate w = v/R: spline error 5/384 R w^4 h^4 ~
  // 2e-13 m; rounding of the unit vectors is eps R ~ 1e-9 m. The natural ends (s'' = 0 where
  // the truth has the radial -w^2 n) leave |s| - 1 ~ 1e-10 over the last few samples, which the
  // renormalisation turns into a tangential 2 |s|' v ~ 2e-7 m/s^2 at the end sample, decaying
  // ~4x per sample inward (it scales as v^4 and is ~1e-12 m/s^2 at 10 m/s). Tolerances: 100
  // times the rounding for position, 1e-6 m/s for the velocity (measured 3e-8) and 1e-6 m/s^2,
  // 1e-4 of the centripetal v^2/R = 1e-2 m/s^2, for the acceleration.
  EXPECT_LT(ep, 1e-6);
  EXPECT_LT(ev, 1e-6);
  EXPECT_LT(es, 1e-6);
  EXPECT_LT(ea, 1e-6);
  // a_E is the derivative of v_E also where the spline strays most from the sphere, the last
  // samples: there the renormalisation's 2 |s|' p' term is ~2e-7 m/s^2. FD step 0.01 s: rounding
  // eps v / d ~ 1e-12 m/s^2, truncation below that (no snap but for the normalisation).
  double efd = 0;
  for (double t : {0.5, 1.5, 398.5, 399.5}) {
    const double d = 1e-2;
    efd = std::max(
        efd, ((route.at(t + d).v_E - route.at(t - d).v_E) / (2 * d) - route.at(t).a_E).norm());
  }
  EXPECT_LT(efd, 1e-9);
  const double h_before = route.at(tp - 30).heading, h_after = route.at(tp + 30).heading;
  EXPECT_NEAR(h_before, 0.0, 1e-6);  // North, up the meridian of 20 deg
  EXPECT_NEAR(std::fabs(wrapPi(h_after - h_before)), M_PI, 1e-6);  // South, down 200 deg
  EXPECT_NEAR(route.at(tp + 0.5).heading_rate, 0.0, 1e-6);         // a great circle: no turning
}

TEST(SampledRoute, SmoothsNoise) {
  LegRouteSpec ls;
  ls.lat0 = 45 * kDeg;
  ls.heading0 = 30 * kDeg;
  ls.speed0 = 10.0;
  ls.legs = {greatCircle(700)};
  const LegRoute truth(ls, kEarth);
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, 5.0);  // m, east and north
  SampledRouteSpec spec;
  for (int i = 0; i <= 700; ++i) {
    const VehicleState s = truth.at(i);
    const GeoPosition g = latLonFromUp(s.n_E);
    const Matrix3d G = C_GtoE(g.lat, g.lon);
    const Vector3d r = kEarth.R * s.n_E + noise(rng) * G.col(0) + noise(rng) * G.col(1);
    spec.samples.push_back(sampleOf(r.normalized(), i));
  }
  auto measure = [&](const SampledRoute& r, double* rms, double* a_max) {
    double sum = 0;
    int n = 0;
    *a_max = 0;
    for (double t = 100; t <= 600; t += 0.5, ++n) {  // away from the ends' larger variance
      const VehicleState a = r.at(t), b = truth.at(t);
      sum += (kEarth.R * (a.n_E - b.n_E)).squaredNorm();
      *a_max = std::max(*a_max, (a.a_E - b.a_E).norm());
    }
    *rms = std::sqrt(sum / n);
  };
  spec.smoothing_time = 20.0;
  double rms20, a20, rms0, a0;
  measure(SampledRoute(spec, kEarth), &rms20, &a20);
  spec.smoothing_time = 0.0;
  measure(SampledRoute(spec, kEarth), &rms0, &a0);
  std::printf(
      "5 m noise: smoothing 20 s: rms %.3g m, max |a error| %.3g m/s^2; "
      "interpolated: rms %.3g m, max |a error| %.3g m/s^2\n",
      rms20, a20, rms0, a0);
  // The equivalent kernel K of bandwidth T = 20 s (Silverman 1984; int K^2 = 0.265,
  // int K''^2 = 0.088) gives per axis a position noise sigma sqrt(0.265 h / T) = 0.58 m, i.e.
  // 0.81 m in the plane, and an acceleration noise sigma sqrt(0.088 h / T^5) = 8.3e-4 m/s^2.
  // The RMS over 500 s (25 bandwidths) scatters by ~15%: bound 1.2 m. The largest planar
  // acceleration error over ~25 independent stretches is ~3 sigma: bound 6e-3 m/s^2 (7 sigma).
  EXPECT_LT(rms20, 1.2);
  EXPECT_LT(a20, 6e-3);
  // Interpolation follows every noisy sample: metres of error, and accelerations of order
  // sigma / h^2 * 6 (the spline's second-difference gain) -- tens of m/s^2.
  EXPECT_GT(rms0, 3.0);
  EXPECT_GT(a0, 100 * a20);
}

TEST(SampledRoute, RejectsBadInput) {
  SampledRouteSpec good;
  for (int i = 0; i < 30; ++i) {
    RouteSample s;
    s.t = 0.5 * i;
    s.lat = 0.7 + 1e-6 * i;
    s.lon = 0.2;
    good.samples.push_back(s);
  }
  ASSERT_NO_THROW(SampledRoute(good, kEarth));
  auto expectError = [&](const SampledRouteSpec& spec, const std::string& field,
                         const std::string& value) {
    try {
      SampledRoute r(spec, kEarth);
      ADD_FAILURE() << "no error for " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_NE(std::string(e.what()).find(value), std::string::npos) << e.what();
      std::printf("  %s\n", e.what());
    }
  };
  SampledRouteSpec s = good;
  s.samples.resize(1);
  expectError(s, "route.samples", "1 sample");
  s = good;
  s.samples[17].t = s.samples[16].t;
  expectError(s, "route.samples[17].t", "(duplicated)");
  expectError(s, "route.samples[17].t", formatValue(s.samples[16].t));
  s = good;
  s.samples[17].t = 3.0;
  expectError(s, "route.samples[17].t", "(out of order)");
  s = good;
  s.samples[5].lat = std::nan("");
  expectError(s, "route.samples[5].lat_deg", "nan");
  s = good;
  s.samples[5].lat = 91 * kDeg;
  expectError(s, "route.samples[5].lat_deg", "91 is invalid");
  s = good;
  s.samples[8].heading = 0.3;
  expectError(s, "route.samples[8].heading_deg", formatValue(0.3 * kRadToDeg));
  s = good;
  for (auto& x : s.samples)
    x.heading = 1.0;
  s.samples[9].heading = std::nan("");
  expectError(s, "route.samples[9].heading_deg", "absent");
  s = good;
  s.smoothing_time = -1.0;
  expectError(s, "route.smoothing_time", "-1");
  s = good;
  s.min_speed_for_heading = 0.0;
  expectError(s, "route.min_speed_for_heading", "0");
  s = good;
  s.source = "track.csv";
  s.samples[2].lon = INFINITY;
  expectError(s, "track.csv[2].lon_deg", "inf");
}

TEST(SampledRoute, SlowPartsHoldTheHeading) {
  const LegRoute legs = stopRoute();
  const double T = std::floor(legs.endTime());
  const SampledRoute route(samplesOf(legs, 0.0, T, 1.0, false), kEarth);
  const SampledRoute with_headings(samplesOf(legs, 0.0, T, 1.0, true), kEarth);
  bool finite = true;
  double held = NAN, spread = 0, rate = 0, ew = 0, eh = 0;
  int slow = 0;
  for (double t = -10.0; t <= T + 10.0; t += 0.1) {
    const VehicleState s = route.at(t), w = with_headings.at(t);
    finite = finite && allFinite(s) && allFinite(w);
    if (s.speed < 0.5 && t > 0 && t < T) {
      ++slow;
      if (std::isnan(held))
        held = s.heading;
      spread = std::max(spread, std::fabs(wrapPi(s.heading - held)));
      rate = std::max(rate, std::fabs(s.heading_rate));
      eh = std::max(eh, std::fabs(wrapPi(w.heading - legs.at(t).heading)));
    }
  }
  // omega_EB_B while slow, from finite differences of the attitude (both heading sources).
  for (const SampledRoute* r : {&route, &with_headings})
    for (double t : {127.0, 128.3, 140.7, 192.1}) {  // crawling, standing, starting
      const double d = 1e-3;
      const VehicleState s = r->at(t);
      const Matrix3d W =
          s.C_BtoE.transpose() * (r->at(t + d).C_BtoE - r->at(t - d).C_BtoE) / (2 * d);
      ew = std::max(ew, (Vector3d(W(2, 1), W(0, 2), W(1, 0)) - s.omega_EB_B).norm());
    }
  std::printf(
      "stop: %d slow points, held heading %.6f rad (spread %.3g), heading_rate %.3g, "
      "sample-heading error %.3g rad, attitude-rate error %.3g rad/s\n",
      slow, held, spread, rate, eh, ew);
  EXPECT_TRUE(finite);
  EXPECT_GT(slow, 500);    // the 60 s stand and the slow ends of braking and speeding up
  EXPECT_EQ(spread, 0.0);  // held, exactly
  EXPECT_EQ(rate, 0.0);
  // The held heading is the course when the speed fell through 0.5 m/s; the great circle's
  // azimuth drifts by only (distance run) tan(lat) / R ~ 1e-4 rad over the route before it.
  EXPECT_NEAR(wrapPi(held - legs.at(130.0).heading), 0.0, 1e-3);
  // Sample headings interpolated by a spline of their unit vectors: the heading is constant
  // while slow, so only rounding is left.
  EXPECT_LT(eh, 1e-6);
  // At a crawl (0.2 m/s at 60 deg N) the frame turns at ~3e-8 rad/s (v/R) plus the meridians'
  // convergence v_east tan(lat) / R ~ 5e-8 rad/s for a held azimuth. The step resolves that:
  // rounding eps / d ~ 1e-13, truncation d^2/6 omega'' below that, so 1e-10 rad/s catches a
  // missing or wrong term.
  EXPECT_LT(ew, 1e-10);
}

TEST(SampledRoute, SlowCrabUsesSampleHeadings) {
  // Creeping North at 0.3 m/s (below min_speed_for_heading) while facing East: the heading
  // comes from the samples, and the frame rate has the sideways part -(v . y_F) / R.
  SampledRouteSpec spec;
  const double v = 0.3, lat0 = 50 * kDeg, lon0 = -3 * kDeg;
  for (int i = 0; i <= 100; ++i)
    spec.samples.push_back(
        sampleOf(upFromLatLon(lat0 + v * i / kEarth.R, lon0), i, 90 * kDeg + 0.002 * i));
  const SampledRoute route(spec, kEarth);
  double eh = 0, ew = 0, er = 0;
  for (double t = 10.25; t < 90; t += 7.0) {
    const VehicleState s = route.at(t);
    eh = std::max(eh, std::fabs(s.heading - (90 * kDeg + 0.002 * t)));
    er = std::max(er, std::fabs(s.heading_rate - 0.002));
    const double d = 1e-3;
    const Matrix3d W =
        s.C_BtoE.transpose() * (route.at(t + d).C_BtoE - route.at(t - d).C_BtoE) / (2 * d);
    ew = std::max(ew, (Vector3d(W(2, 1), W(0, 2), W(1, 0)) - s.omega_EB_B).norm());
  }
  std::printf("crab: heading %.3g rad, heading rate %.3g rad/s, attitude rate %.3g rad/s\n", eh, er,
              ew);
  // The heading is linear in time: its unit vector's spline is off by ~h^4/384 (2e-3)^4 ~ 0
  // away from the ends, so rounding only; the rates: rounding eps / d ~ 1e-13 rad/s, against
  // v/R = 4.7e-8 rad/s for the sideways term.
  EXPECT_LT(eh, 1e-9);
  EXPECT_LT(er, 1e-9);
  EXPECT_LT(ew, 1e-10);
}

TEST(SampledRoute, DescribesItself) {
  const LegRoute legs = turnRoute();
  SampledRouteSpec spec = samplesOf(legs, 0.0, 100.0, 1.0, false);
  spec.smoothing_time = 5.0;
  const std::string d = SampledRoute(spec, kEarth).describe();
  EXPECT_NE(d.find("101 samples"), std::string::npos) << d;
  EXPECT_NE(d.find("smoothed over 5 s"), std::string::npos) << d;
}
