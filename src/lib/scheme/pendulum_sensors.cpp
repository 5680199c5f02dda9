#include "free_azimuth_ins/scheme/pendulum_sensors.h"

#include <cmath>
#include <stdexcept>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/math/rk4.h"

namespace fai {

void PendulumSensorsSpec::validate(const std::string& prefix) const {
  requirePositive(prefix + ".g", g);
  requirePositive(prefix + ".period", period);
  requireRange(prefix + ".damping", damping, 0.0, 10.0);
  requireAngleRange(prefix + ".bias_deg[0]", bias_theta, -5.7, 5.7);
  requireAngleRange(prefix + ".bias_deg[1]", bias_psi, -5.7, 5.7);
  for (int i = 0; i < 2; ++i) {
    const NoiseTerms& n = noise[i];
    const std::string r = prefix + ".random.", ax = i == 0 ? "[0]" : "[1]";
    requireNonNegative(r + "bias_sigma_arcsec" + ax, n.constant_sigma);
    requireNonNegative(r + "white_arcsec_rt_hz" + ax, n.white_density);
    requireNonNegative(r + "gm_sigma_arcsec" + ax, n.gm_sigma);
    requirePositive(r + "gm_tau_s" + ax, n.gm_tau);
    if (n.walk_density != 0.0)
      throw ConfigError(r + "walk", formatValue(n.walk_density), "pendulums have no random walk");
  }
}

namespace {
constexpr double kSubstepsPerPeriod = 40.0;
// The fastest mode's rate over wn: 1 up to critical damping, z + sqrt(z^2 - 1) beyond (RK4 is
// unstable above |lambda dt| = 2.78: the overdamped fast mode must be resolved too).
double fastFactor(double z) {
  return z > 1.0 ? z + std::sqrt(z * z - 1.0) : 1.0;
}
}  // namespace

double PendulumSensorsSpec::substeps(double loop_step) const {
  if (dynamics != Dynamics::kSecondOrder)
    return 0.0;
  return std::max(1.0,
                  std::ceil(loop_step / (period / (kSubstepsPerPeriod * fastFactor(damping)))));
}

void PendulumSensorsSpec::validateStep(const std::string& prefix, double loop_step) const {
  const double n = substeps(loop_step);
  if (n <= kMaxPendulumSubsteps)
    return;
  const double f = fastFactor(damping);
  const std::string lo =
      quotedBound(loop_step * kSubstepsPerPeriod * f / kMaxPendulumSubsteps, true, [&](double T) {
        PendulumSensorsSpec p = *this;
        p.period = T;
        return p.substeps(loop_step) <= kMaxPendulumSubsteps;
      });
  const std::string hi =
      quotedBound(kSubstepsPerPeriod * f / (period * kMaxPendulumSubsteps), true,
                  [&](double rate) { return substeps(1.0 / rate) <= kMaxPendulumSubsteps; });
  throw ConfigError(
      prefix + ".period", formatValue(period),
      "too short for the loop step " + formatValue(loop_step) + " s (loop_rate " +
          formatValue(1.0 / loop_step) + " Hz): the second-order pendulums take " +
          formatValue(kSubstepsPerPeriod) + " RK4 substeps per period" +
          (damping > 1.0 ? " of their fast mode (damping " + formatValue(damping) + ")" : "") +
          ", " + formatValue(n) + " per loop step, above the " + formatValue(kMaxPendulumSubsteps) +
          " allowed; at this loop rate period >= " + lo + " s; or raise loop_rate to at least " +
          hi + " Hz, or use dynamics: equilibrium");
}

Eigen::Vector2d pendulumEquilibrium(const PendulumSensorsSpec& spec, const Vector3d& f) {
  if (spec.model == PendulumSensorsSpec::Model::kSmallAngle)
    return Eigen::Vector2d(-f.y() / spec.g, f.x() / spec.g);  // (2.33)
  return Eigen::Vector2d(std::atan2(-f.y(), f.z()), std::atan2(f.x(), f.z()));
}

PendulumSensors::PendulumSensors(const PendulumSensorsSpec& spec, double loop_step)
    : spec_(spec), h_(loop_step) {
  spec_.validate("scheme.pendulum");
  requirePositive("loop step", loop_step);
  spec_.validateStep("scheme.pendulum", loop_step);
  noise_[0] = NoiseProcess(spec_.noise[0], h_, spec_.random, Instrument::kPendulum7);
  noise_[1] = NoiseProcess(spec_.noise[1], h_, spec_.random, Instrument::kPendulum8);
}

PendulumAngles PendulumSensors::update(const PlatformState& platform, const VehicleTruth& truth) {
  if (platform.step != step_ || truth.step != step_)
    throw std::invalid_argument("pendulum_sensors: platform step " + std::to_string(platform.step) +
                                " and truth step " + std::to_string(truth.step) +
                                " at pendulum step " + std::to_string(step_));
  const Matrix3d C_PtoI = platform.q_PtoI.toRotationMatrix();
  // The pick-off error over this step: the constant bias and the random errors (one draw per
  // step each, in step order).
  const Eigen::Vector2d bias(spec_.bias_theta + noise_[0].next(),
                             spec_.bias_psi + noise_[1].next());
  // Equilibrium at scaled time s of the step: the platform from its handed-on rotation, the
  // specific force from the truth's polynomial.
  auto equilibrium = [&](double s) {
    const Matrix3d C = C_PtoI * expSO3(platform.rotvec_P.value(s));
    return pendulumEquilibrium(spec_, C.transpose() * truth.f_I.value(s));
  };
  PendulumAngles out;
  out.step = step_;
  out.t = truth.t;
  out.h = h_;
  std::array<Eigen::Vector2d, 4> nodes;
  Eigen::Vector2d now;
  if (spec_.dynamics == PendulumSensorsSpec::Dynamics::kEquilibrium) {
    now = pendulumEquilibrium(spec_, C_PtoI.transpose() * truth.inertial.f_I);
    for (int i = 0; i < 4; ++i)
      nodes[i] = equilibrium(GaussLegendre4::node[i]);
  } else {
    const double wn = 2.0 * M_PI / spec_.period, z = spec_.damping;
    if (!started_) {
      angle_ = pendulumEquilibrium(spec_, C_PtoI.transpose() * truth.inertial.f_I);
      rate_.setZero();
      started_ = true;
    }
    now = angle_;
    // Linear pendulum about the moving equilibrium, RK4 through the Gauss nodes to the end.
    const int n_sub = static_cast<int>(spec_.substeps(h_));  // bounded by validateStep
    // State (angle, rate).
    auto f = [&](double s, const Eigen::Vector4d& y) {
      Eigen::Vector4d d;
      d << y.tail<2>(), wn * wn * (equilibrium(s) - y.head<2>()) - 2.0 * z * wn * y.tail<2>();
      return d;
    };
    auto integrate = [&](double sa, double sb) {
      const int n = std::max(1, static_cast<int>(std::ceil((sb - sa) * n_sub)));
      const double ds = (sb - sa) / n, dt = ds * h_;
      for (int i = 0; i < n; ++i) {
        const double s0 = sa + i * ds, sm = s0 + 0.5 * ds, s1 = s0 + ds;
        Eigen::Vector4d y;
        y << angle_, rate_;
        y = rk4Step(f, y, dt, s0, sm, s1);
        angle_ = y.head<2>();
        rate_ = y.tail<2>();
      }
    };
    double s = 0.0;
    for (int i = 0; i < 4; ++i) {
      integrate(s, GaussLegendre4::node[i]);
      s = GaussLegendre4::node[i];
      nodes[i] = angle_;
    }
    integrate(s, 1.0);
  }
  for (auto& v : nodes)
    v += bias;
  out.theta = now.x() + bias.x();
  out.psi = now.y() + bias.y();
  out.angles = handOn(cubicFromGaussNodes<2>(h_, nodes), spec_.hand_on);
  ++step_;
  return out;
}

}  // namespace fai
