#include "free_azimuth_ins/analysis/perturbation_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

namespace {

std::string shortValue(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Exact-arithmetic-friendly b^2 - 4ac (Kahan): the products' rounding errors are recovered with
// fma, so near a double root the difference is as accurate as the coefficients themselves.
double discriminant(double a, double b, double c) {
  const double p = b * b, ep = std::fma(b, b, -p);
  const double q = 4.0 * a * c, eq = std::fma(4.0 * a, c, -q);
  return (p - q) + (ep - eq);
}

}  // namespace

void PerturbationParams::validate(const std::string& prefix) const {
  const std::string pre = prefix.empty() ? "" : prefix + ".";
  requirePositive(pre + "R", R);
  requirePositive(pre + "j", j);
  requirePositive(pre + "k", k);
  requirePositive(pre + "H", H);
  requireFinite(pre + "v_x0", v_x0);
  requireFinite(pre + "v_y0", v_y0);
  // (3.17) g = j - v^2/R must stay positive, or the pendulums have no vertical to find.
  const double v2 = v_x0 * v_x0 + v_y0 * v_y0;
  if (!(v2 < j * R) || !(j - v2 / R > 0.0))
    throw ConfigError(pre + "speed", shortValue(std::sqrt(v2)) + " m/s",
                      "must be below sqrt(jR) = " + shortValue(std::sqrt(j * R)) +
                          " m/s for an apparent gravity g = j - v^2/R > 0");
}

PerturbationParams PerturbationParams::tuned(double R, double j, double k, double v_x0,
                                             double v_y0) {
  PerturbationParams p;
  p.R = R;
  p.j = j;
  p.k = k;
  p.v_x0 = v_x0;
  p.v_y0 = v_y0;
  p.H = 1.0;  // placeholder so validate() checks the other fields first
  p.validate();
  const double g = j - (v_x0 * v_x0 + v_y0 * v_y0) / R;  // (3.17)
  p.H = k * R / g;                                       // (2.48)
  return p;
}

Eigen::Vector2d solveQuadratic(double c4, double c2, double c0) {
  if (!(c4 != 0.0) || !std::isfinite(c4) || !std::isfinite(c2) || !std::isfinite(c0))
    throw std::domain_error("solveQuadratic: coefficients must be finite with c4 != 0");
  const double d = discriminant(c4, c2, c0);
  if (d < 0.0)
    throw std::domain_error("solveQuadratic: complex roots (discriminant " + formatValue(d) +
                            " < 0)");
  // q has the sign of c2 so c2 + sign(c2) sqrt(d) never cancels; the other root is c0/q.
  const double q = -0.5 * (c2 + std::copysign(std::sqrt(d), c2));
  double r1 = q / c4, r2 = (q != 0.0) ? c0 / q : 0.0;
  if (r1 > r2)
    std::swap(r1, r2);
  return Eigen::Vector2d(r1, r2);
}

PerturbationModel::PerturbationModel(const PerturbationParams& p) : p_(p) {
  p_.validate();
  const double v2 = p_.v_x0 * p_.v_x0 + p_.v_y0 * p_.v_y0;  // (3.12), v_z0 = 0
  v_ = std::sqrt(v2);
  g_ = p_.j - v2 / p_.R;  // (3.17): F - m v^2/R = m g
  eps_ = v2 / (g_ * p_.R);
  if (v_ > 0.0)
    along_v_ = Eigen::Vector2d(p_.v_x0, p_.v_y0) / v_;
}

double PerturbationModel::timeScale() const {
  return std::sqrt(p_.H / p_.k);
}

Eigen::Matrix2d PerturbationModel::K() const {
  // (3.22): right-hand side -(k/(gHR)) v v^T [alpha, beta] moved to the left.
  const Eigen::Vector2d v(p_.v_x0, p_.v_y0);
  return kOverH() * (Eigen::Matrix2d::Identity() + v * v.transpose() / (g_ * p_.R));
}

Eigen::Vector3d PerturbationModel::characteristicCoefficients() const {
  // (3.26), from det(K' - lambda^2 I) = 0 with K' = I + v v^T/(gR) the scaled matrix of (3.24).
  return Eigen::Vector3d(1.0, -(2.0 + eps_), 1.0 + eps_);
}

Eigen::Vector4d PerturbationModel::rootsNumeric() const {
  const Eigen::Vector3d c = characteristicCoefficients();
  const Eigen::Vector2d mu = solveQuadratic(c(0), c(1), c(2));
  const double l1 = std::sqrt(mu(0)), l3 = std::sqrt(mu(1));
  return Eigen::Vector4d(l1, -l1, l3, -l3);
}

Eigen::Vector4d PerturbationModel::rootsClosedForm() const {
  const double l3 = std::sqrt(1.0 + eps_);  // (3.27)
  return Eigen::Vector4d(1.0, -1.0, l3, -l3);
}

TiltMode PerturbationModel::alongTrackMode() const {
  TiltMode m;
  m.lambda = 1.0;  // (3.27) lambda_1,2
  m.omega = std::sqrt(kOverH());
  m.direction = Eigen::Vector2d(-along_v_.y(), along_v_.x());  // K e = (k/H) e for e _|_ v
  return m;
}

TiltMode PerturbationModel::acrossTrackMode() const {
  TiltMode m;
  m.lambda = std::sqrt(1.0 + eps_);  // (3.27) lambda_3,4
  m.omega = m.lambda * std::sqrt(kOverH());
  m.direction = along_v_;  // K v = (k/H)(1 + v^2/gR) v
  return m;
}

TiltState PerturbationModel::state(const TiltInitial& x0, double t) const {
  const Eigen::Vector2d a0(x0.alpha, x0.beta), r0(x0.alpha_dot, x0.beta_dot);
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), r = Eigen::Vector2d::Zero();
  // The modes are orthonormal (K is symmetric), so q_i = e_i . x decouples exactly.
  for (const TiltMode& m : {alongTrackMode(), acrossTrackMode()}) {
    const double q0 = m.direction.dot(a0), qd0 = m.direction.dot(r0);
    const double c = std::cos(m.omega * t), s = std::sin(m.omega * t);
    a += m.direction * (q0 * c + qd0 / m.omega * s);
    r += m.direction * (-q0 * m.omega * s + qd0 * c);
  }
  TiltState out;
  out.t = t;
  out.alpha = a.x();
  out.beta = a.y();
  out.alpha_dot = r.x();
  out.beta_dot = r.y();
  return out;
}

}  // namespace fai
