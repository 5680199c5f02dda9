#include "free_azimuth_ins/analysis/reference_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fai {

namespace {

Quaterniond quat(const Eigen::Matrix<double, 10, 1>& y, int at) {
  return Quaterniond(y[at], y[at + 1], y[at + 2], y[at + 3]);
}

// q' = q (0, omega) / 2 as a 4-vector (w, x, y, z).
Eigen::Vector4d quatRate(const Quaterniond& q, const Vector3d& w) {
  const Quaterniond d = q * Quaterniond(0.0, w.x(), w.y(), w.z());
  return 0.5 * Eigen::Vector4d(d.w(), d.x(), d.y(), d.z());
}

}  // namespace

ContinuousReference::ContinuousReference(const LoopSetup& setup, double rtol)
    : setup_(setup), rtol_(rtol) {
  if (setup_.pendulum.dynamics != PendulumSensorsSpec::Dynamics::kEquilibrium)
    throw std::invalid_argument("reference model: only equilibrium pendulums are modelled");
  const StabilisationSpec& st = setup_.gyro.stabilisation;
  if (st.viscous_friction > 0 || st.coulomb_friction > 0 ||
      !setup_.gyro.initial_precession_error.isZero(0.0))
    throw std::invalid_argument(
        "reference model: gyro pairs must be ideal (no friction, "
        "precession angles at pi/2)");
  if (setup_.navigation.form != NavForm::kDirectionCosine)
    throw std::invalid_argument("reference model: direction-cosine navigation only");
}

ContinuousReference::State ContinuousReference::rhs(double t, const State& y) const {
  const InertialKinematics k = toInertial(setup_.route->at(t), setup_.earth);
  const Quaterniond qP = quat(y, 0).normalized();
  const Vector3d f_P = qP.toRotationMatrix().transpose() * k.f_I;
  Eigen::Vector2d ang = pendulumEquilibrium(setup_.pendulum, f_P);
  ang += Eigen::Vector2d(setup_.pendulum.bias_theta, setup_.pendulum.bias_psi);
  const CorrectionIntegratorsSpec& in = setup_.integrators;
  const double H = setup_.gyro.H, Hn = setup_.navigation.H;
  const double A = y[4] + in.N3, B = y[5] + in.N4;
  const Vector3d omega_P = Vector3d(A / H, -B / H, 0.0) + setup_.gyro.drift;  // (2.19)
  const Vector3d omega_N(A / Hn, -B / Hn, 0.0);
  State d;
  d.segment<4>(0) = quatRate(qP, omega_P);
  d[4] = in.k * (1.0 + in.gain_error_12) * ang.x();  // (2.35)
  d[5] = -in.k * (1.0 + in.gain_error_34) * ang.y();
  d.segment<4>(6) = quatRate(quat(y, 6).normalized(), omega_N);
  return d;
}

ReferenceSample ContinuousReference::sample(double t, const State& y) const {
  const VehicleState truth = setup_.route->at(t);
  const Matrix3d C_ItoE = setup_.earth.C_EtoI(t).transpose();
  const Matrix3d C_PtoI = quat(y, 0).normalized().toRotationMatrix();
  const Matrix3d C_NtoE = C_ItoE * quat(y, 6).normalized().toRotationMatrix();
  ReferenceSample s;
  s.t = t;
  const Vector3d n_I = C_ItoE.transpose() * truth.n_E;
  s.tilt = angleBetween(C_PtoI.col(2), n_I);
  const Eigen::Vector2d ab = levelAngles(C_PtoI, n_I);
  s.alpha = ab.x();
  s.beta = ab.y();
  s.position_error = greatCircleDistance(C_NtoE.col(2), truth.n_E, setup_.earth.R);
  const GeoPosition g = latLonFromUp(C_NtoE.col(2));
  s.lat_nav = g.lat;
  s.lon_nav = g.lon;
  s.azimuth_nav = azimuthOf(C_NtoE.col(1), C_NtoE.col(2));
  s.N12 = y[4];
  s.N34 = y[5];
  return s;
}

std::vector<ReferenceSample> ContinuousReference::run(double duration, double output_interval) {
  // Dormand-Prince 5(4) tableau.
  static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static const double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45,
                      a42 = -56.0 / 15, a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187,
                      a53 = 64448.0 / 6561, a54 = -212.0 / 729, a61 = 9017.0 / 3168,
                      a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                      a65 = -5103.0 / 18656, a71 = 35.0 / 384, a73 = 500.0 / 1113,
                      a74 = 125.0 / 192, a75 = -2187.0 / 6784, a76 = 11.0 / 84;
  static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                      e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
  State y;
  const Quaterniond q0 = setup_.q_PtoI0.normalized();
  y << q0.w(), q0.x(), q0.y(), q0.z(), setup_.integrators.N12_0, setup_.integrators.N34_0, 0, 0, 0,
      0;
  const Quaterniond qn(
      C_PtoE_level(setup_.navigation.lat0, setup_.navigation.lon0, setup_.navigation.az0));
  y.segment<4>(6) << qn.w(), qn.x(), qn.y(), qn.z();
  // Error scale: attitude components are O(1); moments are O(H U).
  State scale;
  const double Nscale = setup_.gyro.H * 1e-4;
  scale << 1, 1, 1, 1, Nscale, Nscale, 1, 1, 1, 1;

  std::vector<ReferenceSample> out;
  out.push_back(sample(0.0, y));
  const std::vector<double>& bps = setup_.route->breakpoints();
  double t = 0.0, h = 1.0;
  State k1 = rhs(t, y);
  int64_t next_out = 1;
  while (t < duration) {
    const double t_out = std::min(duration, next_out * output_interval);
    auto bp = std::upper_bound(bps.begin(), bps.end(), t + 1e-12);
    const double t_stop = (bp != bps.end() && *bp < t_out) ? *bp : t_out;
    h = std::min(h, t_stop - t);
    const State k2 = rhs(t + c2 * h, y + h * a21 * k1);
    const State k3 = rhs(t + c3 * h, y + h * (a31 * k1 + a32 * k2));
    const State k4 = rhs(t + c4 * h, y + h * (a41 * k1 + a42 * k2 + a43 * k3));
    const State k5 = rhs(t + c5 * h, y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const State k6 = rhs(t + h, y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    const State y5 = y + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    const State k7 = rhs(t + h, y5);
    const State err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double en = (err.cwiseQuotient(scale)).cwiseAbs().maxCoeff() / rtol_;
    if (en <= 1.0) {
      t = (t + h >= t_stop - 1e-12 * std::max(1.0, t_stop)) ? t_stop : t + h;
      y = y5;
      y.segment<4>(0).normalize();
      y.segment<4>(6).normalize();
      ++steps_;
      // A breakpoint is a kink of the forcing: restart the FSAL derivative there.
      k1 = (t == t_stop) ? rhs(t, y) : k7;
      if (t == t_out) {
        out.push_back(sample(t, y));
        ++next_out;
      }
    } else {
      ++rejected_;
    }
    const double factor = en > 0 ? 0.9 * std::pow(en, -0.2) : 5.0;
    h *= std::clamp(factor, 0.2, 5.0);
    h = std::min(h, 600.0);
  }
  return out;
}

}  // namespace fai
