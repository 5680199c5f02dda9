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

Eigen::Vector2d pendulumEquilibrium(const PendulumSensorsSpec& spec, const Vector3d& f) {
  if (spec.model == PendulumSensorsSpec::Model::kSmallAngle)
    return Eigen::Vector2d(-f.y() / spec.g, f.x() / spec.g);  // (2.33)
  return Eigen::Vector2d(std::atan2(-f.y(), f.z()), std::atan2(f.x(), f.z()));
}

PendulumSensors::PendulumSensors(const PendulumSensorsSpec& spec, double loop_step)
    : spec_(spec), h_(loop_step) {
  spec_.validate("scheme.pendulum");
  requirePositive("loop step", loop_step);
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
    const int n_sub = std::max(1, static_cast<int>(std::ceil(h_ / (spec_.period / 40.0))));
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
