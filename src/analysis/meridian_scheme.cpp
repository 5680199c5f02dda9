#include "free_azimuth_ins/analysis/meridian_scheme.h"

#include <algorithm>
#include <cmath>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

namespace {
using V1 = StepPoly1::Vec;
}  // namespace

// ---------------------------------------------------------------------------------------------
// Profile.

MeridianLeg MeridianLeg::cruise(double duration) {
  MeridianLeg l;
  l.type = Type::kCruise;
  l.duration = duration;
  return l;
}

MeridianLeg MeridianLeg::speedChange(double to_speed, double acceleration) {
  MeridianLeg l;
  l.type = Type::kSpeedChange;
  l.to_speed = to_speed;
  l.acceleration = acceleration;
  return l;
}

void MeridianProfileSpec::validate(const std::string& prefix) const {
  requireFinite(prefix + ".s0", s0);
  requireNonNegative(prefix + ".v0", v0);
  requirePositive(prefix + ".jerk_max", jerk_max);
  if (legs.empty())
    throw ConfigError(prefix + ".legs", "[]", "a profile needs at least one leg");
  for (size_t i = 0; i < legs.size(); ++i) {
    const MeridianLeg& l = legs[i];
    const std::string f = prefix + ".legs[" + std::to_string(i) + "]";
    switch (l.type) {
      case MeridianLeg::Type::kCruise:
        requirePositive(f + ".duration", l.duration);
        break;
      case MeridianLeg::Type::kSpeedChange:
        requireNonNegative(f + ".to_speed", l.to_speed);
        requirePositive(f + ".acceleration", l.acceleration);
        break;
      default:
        throw ConfigError(f + ".type", std::to_string(static_cast<int>(l.type)),
                          "cruise or speed_change");
    }
  }
}

MeridianProfile::MeridianProfile(const MeridianProfileSpec& spec) {
  spec.validate();
  double t = 0.0, s = spec.s0, v = spec.v0;
  // Appends a piece of constant jerk starting at the current state and advances the state.
  auto push = [&](double T, double a0, double jerk) {
    if (!(T > 0.0))
      return;
    Piece p;
    p.t0 = t;
    p.t1 = t + T;
    p.s0 = s;
    p.v0 = v;
    p.a0 = a0;
    p.jerk = jerk;
    pieces_.push_back(p);
    s += T * (v + T * (a0 / 2.0 + T * jerk / 6.0));
    v += T * (a0 + T * jerk / 2.0);
    t += T;
  };
  const double J = spec.jerk_max;
  for (const MeridianLeg& l : spec.legs) {
    if (l.type == MeridianLeg::Type::kCruise) {
      push(l.duration, 0.0, 0.0);
      continue;
    }
    const double delta = l.to_speed - v;
    if (delta == 0.0)
      continue;
    // S-curve: jerk ramp up, constant acceleration, jerk ramp down; triangular (no constant
    // part, peak sqrt(|delta| J)) when |delta| < A^2 / J.
    const double sgn = delta > 0.0 ? 1.0 : -1.0, d = std::fabs(delta), A = l.acceleration;
    double Tj = A / J, Tc = 0.0, peak = A;
    if (d >= A * Tj) {
      Tc = (d - A * Tj) / A;
    } else {
      peak = std::sqrt(d * J);
      Tj = peak / J;
    }
    push(Tj, 0.0, sgn * J);
    push(Tc, sgn * peak, 0.0);
    push(Tj, sgn * peak, -sgn * J);
    v = l.to_speed;  // exact by construction; drop the rounding
  }
  t_end_ = t;
  end_.s = s;
  end_.v = v;
  for (size_t i = 1; i < pieces_.size(); ++i)
    breakpoints_.push_back(pieces_[i].t0);
  if (!pieces_.empty())
    breakpoints_.push_back(t_end_);
}

MeridianProfile::State MeridianProfile::at(double t) const {
  State st;
  if (pieces_.empty() || t >= t_end_ || t < pieces_.front().t0) {
    const bool before = !pieces_.empty() && t < pieces_.front().t0;
    const double t_ref = before ? pieces_.front().t0 : t_end_;
    st.v = before ? pieces_.front().v0 : end_.v;
    st.s = (before ? pieces_.front().s0 : end_.s) + st.v * (t - t_ref);
    return st;
  }
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const Piece& p) { return x < p.t0; });
  const Piece& p = *(it - 1);
  const double tau = t - p.t0;
  st.jerk = p.jerk;
  st.a = p.a0 + p.jerk * tau;
  st.v = p.v0 + tau * (p.a0 + tau * p.jerk / 2.0);
  st.s = p.s0 + tau * (p.v0 + tau * (p.a0 / 2.0 + tau * p.jerk / 6.0));
  return st;
}

const double* MeridianProfile::breakpointsIn(double t0, double t1, int* count) const {
  const auto first = std::upper_bound(breakpoints_.begin(), breakpoints_.end(), t0);
  const auto last = std::lower_bound(first, breakpoints_.end(), t1);
  *count = static_cast<int>(last - first);
  return breakpoints_.data() + (first - breakpoints_.begin());
}

// ---------------------------------------------------------------------------------------------
// Parameters.

void MeridianSchemeSpec::validate(const std::string& prefix) const {
  requirePositive(prefix + ".R", R);
  requirePositive(prefix + ".j", j);
  requirePositive(prefix + ".g", g);
  requirePositive(prefix + ".H", H);
  if (k1)
    requirePositive(prefix + ".k1", *k1);
  if (m)
    requireFinite(prefix + ".m", *m);
  if (psi0)
    requireFinite(prefix + ".psi0", *psi0);
  if (pendulum != Pendulum::kSmallAngle && pendulum != Pendulum::kExact)
    throw ConfigError(prefix + ".pendulum", std::to_string(static_cast<int>(pendulum)),
                      "small_angle or exact");
  requirePositive(prefix + ".loop_rate", loop_rate);
}

MeridianParameters resolveParameters(const MeridianSchemeSpec& spec,
                                     const MeridianProfile& profile) {
  spec.validate();
  const MeridianProfile::State st0 = profile.at(0.0);
  MeridianParameters p;
  p.k1 = spec.k1.value_or(spec.H * spec.g / spec.R);  // (1.11) with k^2 = k1 / H
  p.m = spec.m.value_or(spec.H * st0.v / spec.R);     // (1.20)
  p.psi0 = spec.psi0.value_or(st0.s / spec.R);        // (1.20)
  p.k = std::sqrt(p.k1 / spec.H);
  return p;
}

// ---------------------------------------------------------------------------------------------
// The closed loop.

MeridianScheme::MeridianScheme(const MeridianSchemeSpec& spec, const MeridianProfile& profile)
    : spec_(spec),
      profile_(profile),
      params_(resolveParameters(spec, profile)),
      h_(1.0 / spec.loop_rate) {
  requirePositive("meridian.scheme.loop_step", h_);  // a tiny rate overflows 1 / rate
  // The platform starts at psi0 (1.4), turning at m / H (1.3); psi'' = k^2 (alpha + theta) is
  // the pendulum's reading at t = 0 times k1 / H.
  const MeridianProfile::State st0 = profile_.at(0.0);
  psi_ = params_.psi0;
  psi_dot_ = params_.m / spec_.H;
  const double mu0 = st0.s / spec_.R - psi_ + pendulumAngle(st0.a, st0.v);
  psi_ddot_ = params_.k1 * mu0 / spec_.H;
}

double MeridianScheme::alpha() const {
  return profile_.at(time()).s / spec_.R - psi_;
}

StepPoly3 MeridianScheme::truthStep(double t) const {
  // Rows s/R (1.6), s' and s'': L2 projections, split where s''' jumps so that the kinks of
  // s'' do not spoil the moments (each piece is a cubic in t: 4-point Gauss is exact on it).
  int n = 0;
  const double* bp = profile_.breakpointsIn(t, t + h_, &n);
  const double R = spec_.R;
  return projectCubic<3>(t, h_, bp, n, [&](double tt) {
    const MeridianProfile::State st = profile_.at(tt);
    return Eigen::Vector3d(st.s / R, st.v, st.a);
  });
}

double MeridianScheme::pendulumAngle(double a, double v) const {
  if (spec_.pendulum == MeridianSchemeSpec::Pendulum::kExact)
    return std::atan2(a, spec_.j - v * v / spec_.R);  // (1.7)
  return a / spec_.g;                                 // (1.8)
}

StepPoly1 MeridianScheme::pendulumStep(const StepPoly3& truth, const StepPoly1& psi) const {
  // The pendulum reads the angle between the apparent vertical and the platform's
  // perpendicular, mu = alpha + theta, alpha = s/R - psi (1.6).
  std::array<V1, 4> nodes;
  for (int i = 0; i < 4; ++i) {
    const double s = GaussLegendre4::node[i];
    const Eigen::Vector3d x = truth.value(s);
    nodes[i](0) = (x(0) - psi.value(s)(0)) + pendulumAngle(x(2), x(1));
  }
  return cubicFromGaussNodes<1>(h_, nodes);
}

void MeridianScheme::step() {
  const ExchangeOrder order = spec_.exchange_order;
  const double H = spec_.H, m = params_.m;
  // Truth -> pendulum.
  const StepPoly3 truth = handOn(truthStep(time()), order);
  // Platform -> pendulum: psi's Taylor polynomial at t_k.
  const StepPoly1 psi = handOn(StepPoly1::taylor(h_, V1(psi_), V1(psi_dot_), V1(psi_ddot_)), order);
  // Pendulum -> integrator.
  const StepPoly1 mu = handOn(pendulumStep(truth, psi), order);
  // Integrator -> platform: k1 * integral of mu (1.2), exact over the step.
  StepPoly1 moment = mu.integrated(V1(M_int_), params_.k1);
  M_int_ = moment.value(1.0)(0);
  moment = handOn(moment, order);
  // Platform (1.1): psi' = (M + m) / H integrated exactly over the step.
  psi_ += (moment.integral(1.0)(0) + m * h_) / H;
  psi_dot_ = (moment.value(1.0)(0) + m) / H;
  psi_ddot_ = moment.rate(1.0)(0) / H;
  ++step_;
}

std::vector<MeridianSample> MeridianScheme::run(double t_end, double output_interval) {
  requireFinite("meridian.run.t_end", t_end);
  requirePositive("meridian.run.output_interval", output_interval);
  const int64_t every = std::max<int64_t>(1, std::llround(output_interval / h_));
  const int64_t last = std::llround(t_end / h_);
  std::vector<MeridianSample> out;
  if (last > step_)
    out.reserve(static_cast<size_t>((last - step_) / every + 2));
  auto record = [&]() { out.push_back({time(), alpha(), psi_, M()}); };
  record();
  const int64_t first = step_;
  while (step_ < last) {
    step();
    if ((step_ - first) % every == 0)
      record();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The second method: (1.10) in closed form.

MeridianPrediction::MeridianPrediction(const MeridianSchemeSpec& spec,
                                       const MeridianProfile& profile)
    : profile_(profile) {
  const MeridianParameters p = resolveParameters(spec, profile);
  const MeridianProfile::State st0 = profile.at(0.0);
  k_ = p.k;
  c_ = 1.0 / spec.R - k_ * k_ / spec.g;        // (1.10)
  alpha0_ = st0.s / spec.R - p.psi0;           // (1.16)
  alpha0dot_ = st0.v / spec.R - p.m / spec.H;  // (1.18)
}

double MeridianPrediction::alpha(double t) const {
  // int sin k(t - tau) s''(tau) dtau with s'' = a0 + J (tau - t0) on a piece has the
  // antiderivative F = s''(tau) cos k(t - tau) / k + J sin k(t - tau) / k^2.
  const double k = k_;
  double conv = 0.0;
  for (const MeridianProfile::Piece& p : profile_.pieces()) {
    if (p.t0 >= t)
      break;
    if (p.a0 == 0.0 && p.jerk == 0.0)
      continue;
    auto F = [&](double tau) {
      const double u = k * (t - tau);
      return (p.a0 + p.jerk * (tau - p.t0)) * std::cos(u) / k + p.jerk * std::sin(u) / (k * k);
    };
    conv += F(std::min(p.t1, t)) - F(p.t0);
  }
  // (1.15) plus the forced response of (1.10).
  return alpha0_ * std::cos(k * t) + alpha0dot_ / k * std::sin(k * t) + c_ / k * conv;
}

}  // namespace fai
