#include "free_azimuth_ins/closed_loop.h"

#include <cmath>

namespace free_azimuth_ins {

LoopSetup makeLoopSetup(const Scenario& s) {
  s.validate();
  LoopSetup L;
  L.route = makeRoute(s);
  L.earth = s.earth;
  L.h = s.loopStep();
  L.exchange_order = s.exchange_order;
  L.exchange_moments_only = s.exchange_moments_only;
  const double R = s.earth.R;
  const VehicleState st0 = L.route->at(0.0);
  double lat0, lon0;
  if (s.route.kind == RouteConfig::Kind::kLegs) {  // exact, and meaningful at a pole
    lat0 = s.route.legs.lat0;
    lon0 = s.route.legs.lon0;
  } else {
    const GeoPosition g = latLonFromUp(st0.n_E);
    lat0 = g.lat;
    lon0 = g.lon;
  }
  const InitialConditions& ic = s.initial;
  // The true platform: level at the start with its azimuth, then tilted about its own axes.
  // I = E at t = 0.
  const Matrix3d C_PtoE0 =
      C_PtoE_level(lat0, lon0, ic.platform_azimuth) * Rx(ic.tilt_x) * Ry(ic.tilt_y);
  L.q_PtoI0 = Quaterniond(C_PtoE0).normalized();

  // What the operator believes, for devices 13, 14 and the navigation computer.
  const double lat_b = lat0 + ic.position_error_north / R;
  const double cl = std::cos(lat0);
  const double lon_b = cl > 1e-12 ? lon0 + ic.position_error_east / (R * cl) : lon0;
  const double az_b = ic.platform_azimuth + ic.azimuth_error;
  const Matrix3d G = C_GtoE(lat0, lon0);
  const double vE = st0.v_E.dot(G.col(0)) + ic.velocity_error_east;
  const double vN = st0.v_E.dot(G.col(1)) + ic.velocity_error_north;
  Eigen::Vector2d omega0 = Eigen::Vector2d::Zero();
  if (ic.moments == InitialConditions::Moments::kGeneral)
    omega0 = initialPlatformRates(lat_b, vE, vN, az_b, s.earth);  // (2.61)
  else if (ic.moments == InitialConditions::Moments::kAtRest)
    omega0 = initialPlatformRates(lat_b, 0.0, 0.0, az_b, s.earth);  // (2.62)
  const Eigen::Vector2d N34 = constantMoments(s.H, omega0);         // (2.45)

  L.integrators.k = s.gain();
  L.integrators.N3 = N34.x();
  L.integrators.N4 = N34.y();
  L.integrators.gain_error_12 = s.integrator_gain_error_12;
  L.integrators.gain_error_34 = s.integrator_gain_error_34;
  L.gyro = s.gyro;
  L.gyro.H = s.H;
  L.pendulum = s.pendulum;
  L.pendulum.g = s.schemeG();
  L.navigation.form = s.nav_form;
  L.navigation.H = s.H;
  L.navigation.earth = s.earth;
  L.navigation.lat0 = lat_b;
  L.navigation.lon0 = lon_b;
  L.navigation.az0 = az_b;
  L.navigation.pole_cap = s.nav_pole_cap;
  L.navigation.substeps = s.nav_substeps;
  return L;
}

Vector3d initialMoments(const LoopSetup& L) {
  return Vector3d(L.integrators.N12_0 + L.integrators.N3, L.integrators.N34_0 + L.integrators.N4,
                  0.0);
}

TruthStep exchanged(const TruthStep& m, int order) {
  TruthStep x = m;
  x.f_I = m.f_I.degraded(order);
  x.omega_IB_B = m.omega_IB_B.degraded(order);
  x.n_I = m.n_I.degraded(order);
  return x;
}
PlatformStep exchanged(const PlatformStep& m, int order) {
  PlatformStep x = m;
  x.rotvec_P = m.rotvec_P.degraded(order);
  return x;
}
PendulumStep exchanged(const PendulumStep& m, int order) {
  PendulumStep x = m;
  x.angles = m.angles.degraded(order);
  return x;
}
CorrectionStep exchanged(const CorrectionStep& m, int order) {
  CorrectionStep x = m;
  x.moments = m.moments.degraded(order);
  return x;
}

ClosedLoop::ClosedLoop(const Scenario& scenario) : ClosedLoop(makeLoopSetup(scenario)) {}

ClosedLoop::ClosedLoop(const LoopSetup& setup)
    : setup_(setup),
      vehicle_(setup.route, setup.earth, setup.h),
      plant_(setup.gyro, setup.q_PtoI0, setup.h, initialMoments(setup)),
      pendulums_(setup.pendulum, setup.h),
      integrators_(setup.integrators, setup.h),
      nav_(setup.navigation, setup.h),
      nav_now_(nav_.initial()),
      course_prev_(setup.navigation.az0) {}

const LoopSample& ClosedLoop::step() {
  const int o = setup_.exchange_order;
  const bool full = o >= 3 || setup_.exchange_moments_only;
  sample_.truth = vehicle_.output(k_);
  sample_.platform = plant_.output(sample_.truth);
  TruthStep truth_x;
  PlatformStep plat_x;
  CorrectionStep mom_x;
  const TruthStep& tx = full ? sample_.truth : (truth_x = exchanged(sample_.truth, o));
  const PlatformStep& px = full ? sample_.platform : (plat_x = exchanged(sample_.platform, o));
  sample_.pendulums = pendulums_.update(px, tx);
  sample_.moments = integrators_.update(full ? sample_.pendulums : exchanged(sample_.pendulums, o));
  const CorrectionStep& mx = o >= 3 ? sample_.moments : (mom_x = exchanged(sample_.moments, o));
  sample_.nav = nav_now_;
  sample_.errors = computeErrors(sample_.truth, sample_.platform, nav_now_, setup_.earth);
  plant_.advance(mx, tx);
  if (setup_.navigation.form == NavForm::kKnownCourse) {
    const CourseStep course = trueCourse(sample_.truth, px, setup_.earth, course_prev_);
    course_prev_ = course.azimuth.value(1.0).x();
    nav_now_ = nav_.update(mx, &course);
  } else {
    nav_now_ = nav_.update(mx);
  }
  ++k_;
  return sample_;
}

}  // namespace free_azimuth_ins
