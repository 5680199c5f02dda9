// The truth routes: derivative consistency (position, velocity, acceleration are one smooth
// path), the jerk limit, the legs doing what they say, the poles, inertial kinematics.
#include "test_helpers.h"

using namespace fai_test;

namespace {
const EarthModel kEarth;

LegRouteSpec shipSpec() {
  return shipWithTurns(24).route.legs;
}

// Central differences of n_E (x R) and v_E against v_E and a_E.
void expectConsistent(const Route& r, double t, double dt, double tol_v, double tol_a) {
  const VehicleState m = r.at(t - dt), p = r.at(t + dt), c = r.at(t);
  const Vector3d v_fd = kEarth.R * (p.n_E - m.n_E) / (2 * dt);
  const Vector3d a_fd = (p.v_E - m.v_E) / (2 * dt);
  EXPECT_TRUE(vectorsNear(v_fd, c.v_E, tol_v)) << "velocity at t = " << t;
  EXPECT_TRUE(vectorsNear(a_fd, c.a_E, tol_a)) << "acceleration at t = " << t;
  EXPECT_NEAR(c.n_E.norm(), 1.0, 1e-15);
  EXPECT_NEAR(c.v_E.dot(c.n_E), 0.0, 1e-9);  // stays on the sphere
}
}  // namespace

TEST(LegRoute, PositionVelocityAccelerationAreOnePath) {
  const LegRoute route(shipSpec(), kEarth);
  // dt = 1e-3 s: FD truncation ~ dt^2 |a'''| and roundoff R 1e-16 / dt ~ 6e-7 m/s; the
  // acceleration's FD truncation near jerk ramps ~ dt^2 jerk' (none inside a piece) + roundoff
  // 1e-16 * 10 / 1e-3. Probe inside pieces (away from breakpoints by more than dt).
  for (double t = 7.3; t < 40000; t += 1234.567)
    expectConsistent(route, t, 1e-3, 2e-6, 2e-8);
  for (double bp : route.breakpoints()) {
    if (bp > 40000)
      break;
    expectConsistent(route, bp + 0.37, 1e-3, 2e-6, 2e-8);  // inside ramps and turns too
  }
}

TEST(LegRoute, AccelerationIsContinuousAndJerkLimited) {
  const LegRouteSpec spec = shipSpec();
  const LegRoute route(spec, kEarth);
  // Across every breakpoint the acceleration is continuous (to the route's roundoff), and
  // everywhere |da/dt| (relative to the track frame) stays within jerk_max plus the tiny
  // geometric terms v^3/R^2 and the turn's centripetal changes.
  for (double bp : route.breakpoints()) {
    const VehicleState a = route.at(bp - 1e-9), b = route.at(bp + 1e-9);
    EXPECT_LT((a.a_E - b.a_E).norm(), 1e-9) << "at " << bp;
  }
  double worst = 0;
  for (double t = 0.05; t < 20000; t += 0.1) {
    const double dt = 0.01;
    const VehicleState m = route.at(t - dt), p = route.at(t + dt);
    // Horizontal part of the acceleration change (the vertical v^2/R part is not a jerk).
    const Vector3d da = (p.a_E - p.a_E.dot(p.n_E) * p.n_E) - (m.a_E - m.a_E.dot(m.n_E) * m.n_E);
    worst = std::max(worst, da.norm() / (2 * dt));
  }
  EXPECT_LT(worst, spec.jerk_max * 1.01);
  EXPECT_GT(worst, spec.jerk_max * 0.5);  // the limit is actually used
}

TEST(LegRoute, LegsDoWhatTheySay) {
  LegRouteSpec s;
  s.lat0 = 30 * kDeg;
  s.lon0 = 0;
  s.heading0 = 0;
  s.speed0 = 20;
  s.legs = {greatCircle(1000), speedChange(5, 0.2), greatCircle(500)};
  const LegRoute r(s, kEarth);
  EXPECT_NEAR(r.at(r.endTime()).speed, 5.0, 1e-12);
  // The first great circle runs 20 km North along the meridian.
  const VehicleState a = r.at(1000);
  EXPECT_NEAR(latLonFromUp(a.n_E).lat, 30 * kDeg + 20000 / kEarth.R, 1e-12);
  EXPECT_NEAR(latLonFromUp(a.n_E).lon, 0.0, 1e-15);
  // A turn changes the heading relative to the parallel-transported track; on the equator,
  // heading East and turning South, the meridian convergence is of second order: about
  // (v/R) * (1 km / R) * 90 s = 3e-8 rad for the 1.1 km turn radius.
  LegRouteSpec e;
  e.lat0 = 0;
  e.heading0 = 90 * kDeg;
  e.speed0 = 20;
  e.legs = {turn(90, 1.0)};
  const LegRoute re(e, kEarth);
  const VehicleState end = re.at(re.endTime());
  EXPECT_NEAR(end.heading, 180 * kDeg, 1e-7);
  EXPECT_NEAR(end.heading_rate, 0.0, 1e-15);
  EXPECT_NEAR(end.speed, 20.0, 1e-15);
}

TEST(LegRoute, CrossesThePoleOnAGreatCircle) {
  const LegRoute r(polarCrossing(3).route.legs, kEarth);
  const double t_pole = 10 * kDeg * kEarth.R / 250.0;
  const VehicleState p = r.at(t_pole);
  EXPECT_NEAR(p.n_E.z(), 1.0, 1e-15);  // at the pole
  const VehicleState after = r.at(t_pole + 600);
  EXPECT_NEAR(latLonFromUp(after.n_E).lat, 90 * kDeg - 600 * 250 / kEarth.R, 1e-12);
  EXPECT_NEAR(wrapPi(latLonFromUp(after.n_E).lon - (20 + 180) * kDeg), 0.0, 1e-12);
  expectConsistent(r, t_pole, 1e-3, 1e-5, 1e-7);
  EXPECT_NEAR(p.speed, 250.0, 1e-12);
}

TEST(LegRoute, InertialKinematicsAreDerivatives) {
  const LegRoute r(shipSpec(), kEarth);
  const double t = 3000.4, dt = 1e-3;  // inside the first turn
  const InertialKinematics m = toInertial(r.at(t - dt), kEarth),
                           p = toInertial(r.at(t + dt), kEarth), c = toInertial(r.at(t), kEarth);
  EXPECT_TRUE(vectorsNear(kEarth.R * (p.n_I - m.n_I) / (2 * dt), c.v_I, 2e-6));
  EXPECT_TRUE(vectorsNear((p.v_I - m.v_I) / (2 * dt), c.a_I, 2e-8));
  // At rest the specific force is j Up minus the centripetal acceleration of the Earth's spin.
  LegRouteSpec rest;
  rest.lat0 = 45 * kDeg;
  rest.legs = {greatCircle(10)};
  const InertialKinematics k = toInertial(LegRoute(rest, kEarth).at(0), kEarth);
  EXPECT_NEAR(k.f_I.dot(k.n_I), kEarth.j - kEarth.U * kEarth.U * kEarth.R * 0.5, 1e-12);
}

TEST(LegRoute, BadInputIsRejectedWithTheField) {
  auto expectError = [](LegRouteSpec s, const std::string& field) {
    try {
      LegRoute r(s, kEarth);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  LegRouteSpec ok;
  ok.lat0 = 0.1;
  ok.speed0 = 10;
  ok.legs = {greatCircle(10)};
  LegRouteSpec s = ok;
  s.legs.clear();
  expectError(s, "route.legs");
  s = ok;
  s.lat0 = 2.0;
  expectError(s, "route.start.lat_deg");
  s = ok;
  s.jerk_max = -1;
  expectError(s, "route.jerk_max");
  s = ok;
  s.legs[0].duration = std::nan("");
  expectError(s, "route.legs[0]");
  s = ok;
  s.legs.push_back(turn(90, -1));
  expectError(s, "route.legs[1].rate_deg_s");
  s = ok;
  s.legs.push_back(speedChange(10, 0));
  expectError(s, "route.legs[1].acceleration");
  s = ok;
  s.speed0 = 0;
  s.legs[0].duration = std::nan("");
  s.legs[0].distance = 100;
  expectError(s, "route.legs[0].distance");
  EarthModel bad;
  bad.R = -1;
  EXPECT_THROW(LegRoute(ok, bad), ConfigError);
}
