#include "free_azimuth_ins/scheme/correction_integrators.h"

#include <cmath>
#include <stdexcept>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

Eigen::Vector2d initialPlatformRates(double lat0, double vE0, double vN0, double az0,
                                     const EarthModel& earth) {
  const double c = std::cos(az0), s = std::sin(az0);
  const double u_north = earth.U * std::cos(lat0) + vE0 / earth.R;  // (2.53)
  const double u_east = -vN0 / earth.R;
  // (2.61): omega_x0 = u_xi cos ae - u_eta sin ae, omega_y0 = u_xi sin ae + u_eta cos ae.
  return Eigen::Vector2d(u_east * c - u_north * s, u_east * s + u_north * c);
}

Vector3d initialPlatformRatesVector(const Matrix3d& C_PtoI, const Vector3d& n_I,
                                    const Vector3d& v_I, double R) {
  return C_PtoI.transpose() * (n_I.cross(v_I) / R);
}

Eigen::Vector2d constantMoments(double H, const Eigen::Vector2d& omega0) {
  return Eigen::Vector2d(H * omega0.x(), -H * omega0.y());
}

void CorrectionIntegratorsSpec::validate(const std::string& prefix) const {
  requirePositive(prefix + ".k", k);
  requireFinite(prefix + ".N3", N3);
  requireFinite(prefix + ".N4", N4);
  requireRange(prefix + ".gain_error_12", gain_error_12, -0.5, 0.5);
  requireRange(prefix + ".gain_error_34", gain_error_34, -0.5, 0.5);
  requireFinite(prefix + ".N12_0", N12_0);
  requireFinite(prefix + ".N34_0", N34_0);
}

void IntegratorRandomSpec::validate(const std::string& prefix) const {
  for (int i = 0; i < 2; ++i) {
    const std::string ax = i == 0 ? "[0]" : "[1]";
    requireRange(prefix + ".scale_factor_sigma_ppm" + ax, scale_factor_sigma[i] * 1e6, 0.0, 1e5);
    requireRange(prefix + ".moment_sigma_ppm" + ax, moment_sigma[i] * 1e6, 0.0, 1e5);
  }
}

void drawIntegratorErrors(const IntegratorRandomSpec& r, const RandomSeed& seed,
                          CorrectionIntegratorsSpec* spec) {
  // One stream per instrument; a zero sigma draws nothing.
  auto draw = [&](double sigma, Instrument which) {
    return sigma == 0.0 ? 0.0 : sigma * NoiseStream(seed, which).normal();
  };
  spec->gain_error_12 += draw(r.scale_factor_sigma[0], Instrument::kIntegrator9);
  spec->gain_error_34 += draw(r.scale_factor_sigma[1], Instrument::kIntegrator10);
  spec->N3 *= 1.0 + draw(r.moment_sigma[0], Instrument::kDevice13);
  spec->N4 *= 1.0 + draw(r.moment_sigma[1], Instrument::kDevice14);
}

CorrectionIntegrators::CorrectionIntegrators(const CorrectionIntegratorsSpec& spec,
                                             double loop_step)
    : spec_(spec), h_(loop_step), N12_(spec.N12_0), N34_(spec.N34_0) {
  spec_.validate("scheme.integrators");
  requirePositive("loop step", loop_step);
}

CorrectionMoments CorrectionIntegrators::update(const PendulumAngles& p) {
  if (p.step != step_)
    throw std::invalid_argument("correction_integrators: pendulum step " + std::to_string(p.step) +
                                " at integrator step " + std::to_string(step_));
  CorrectionMoments out;
  out.step = step_;
  out.t = p.t;
  out.h = h_;
  out.N12 = N12_;
  out.N34 = N34_;
  out.N3 = spec_.N3;
  out.N4 = spec_.N4;
  out.N56 = 0.0;
  // (2.35), integrated exactly over the step from the handed-on angle polynomials.
  StepPoly2 gained = p.angles;
  gained.c.row(0) *= spec_.k * (1.0 + spec_.gain_error_12);
  gained.c.row(1) *= -spec_.k * (1.0 + spec_.gain_error_34);
  out.moments = gained.integrated(Eigen::Vector2d(N12_, N34_));
  const Eigen::Vector2d end = out.moments.value(1.0);
  N12_ = end.x();
  N34_ = end.y();
  out.moments = handOn(out.moments, spec_.hand_on);  // the state above stays exact
  ++step_;
  return out;
}

}  // namespace fai
