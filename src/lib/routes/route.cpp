#include "free_azimuth_ins/routes/route.h"

#include <algorithm>
#include <cmath>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/math/wgs84.h"

namespace fai {

namespace {

// WGS-84: the position is r_E, and the attraction is the normal field's gravitation (without
// its centrifugal part, which the rotating frame's terms supply), so f_I = a_I - G_I is what
// pendulums read: normal gravity's plumb line at the vehicle's height.
InertialKinematics toInertialWgs84(const VehicleState& s, const EarthModel& earth) {
  const Matrix3d C_EtoI = earth.C_EtoI(s.t);
  const Vector3d W(0.0, 0.0, earth.U);
  InertialKinematics k;
  k.n_I = C_EtoI * s.n_E;
  k.v_I = C_EtoI * (s.v_E + W.cross(s.r_E));
  k.a_I = C_EtoI * (s.a_E + 2.0 * W.cross(s.v_E) + W.cross(W.cross(s.r_E)));
  k.f_I = k.a_I - C_EtoI * wgs84Gravitation_E(s.r_E);
  k.C_BtoI = C_EtoI * s.C_BtoE;
  k.omega_IB_B = s.omega_EB_B + s.C_BtoE.transpose() * W;
  return k;
}

}  // namespace

InertialKinematics toInertial(const VehicleState& s, const EarthModel& earth) {
  if (earth.model == EarthShape::kWgs84)
    return toInertialWgs84(s, earth);
  const Matrix3d C_EtoI = earth.C_EtoI(s.t);
  const Vector3d W(0.0, 0.0, earth.U);
  const Vector3d r_E = earth.R * s.n_E;
  InertialKinematics k;
  k.n_I = C_EtoI * s.n_E;
  k.v_I = C_EtoI * (s.v_E + W.cross(r_E));
  k.a_I = C_EtoI * (s.a_E + 2.0 * W.cross(s.v_E) + W.cross(W.cross(r_E)));
  k.f_I = k.a_I + earth.j * k.n_I;
  k.C_BtoI = C_EtoI * s.C_BtoE;
  k.omega_IB_B = s.omega_EB_B + s.C_BtoE.transpose() * W;
  return k;
}

int Route::breakpointsIn(double t0, double t1, double* out, int max_out) const {
  auto it = std::upper_bound(breakpoints_.begin(), breakpoints_.end(), t0);
  int n = 0;
  for (; it != breakpoints_.end() && *it < t1 && n < max_out; ++it)
    out[n++] = *it;
  return n;
}

void SwaySpec::validate(const std::string& prefix) const {
  requireAngleRange(prefix + ".roll_amplitude_deg", roll_amplitude, 0.0, 45.0);
  requirePositive(prefix + ".roll_period", roll_period);
  requireAngleFinite(prefix + ".roll_phase_deg", roll_phase);
  requireAngleRange(prefix + ".pitch_amplitude_deg", pitch_amplitude, 0.0, 45.0);
  requirePositive(prefix + ".pitch_period", pitch_period);
  requireAngleFinite(prefix + ".pitch_phase_deg", pitch_phase);
}

void SwaySpec::evaluate(double t, Matrix3d* C_BtoF, Vector3d* omega_FB_B) const {
  const double wr = 2.0 * M_PI / roll_period, wp = 2.0 * M_PI / pitch_period;
  const double roll = roll_amplitude * std::sin(wr * t + roll_phase);
  const double roll_rate = roll_amplitude * wr * std::cos(wr * t + roll_phase);
  const double pitch = pitch_amplitude * std::sin(wp * t + pitch_phase);
  const double pitch_rate = pitch_amplitude * wp * std::cos(wp * t + pitch_phase);
  // C_BtoF = Ry(pitch) Rx(roll): its body rate is Rx(roll)^T (0, pitch', 0) + (roll', 0, 0).
  const Matrix3d Rr = Rx(roll);
  *C_BtoF = Ry(pitch) * Rr;
  *omega_FB_B = Rr.transpose() * Vector3d(0.0, pitch_rate, 0.0) + Vector3d(roll_rate, 0.0, 0.0);
}

}  // namespace fai
