// PendulumSensors 7 and 8: the equilibrium angles' signs and forms ((2.29)-(2.33)), and the
// optional second-order dynamics against the closed-form step response of a damped oscillator.
#include "free_azimuth_ins/scheme/pendulum_sensors.h"
#include "test_helpers.h"

using namespace fai_test;

namespace {
VehicleTruth forceStep(int64_t k, double h, const Vector3d& f_I) {
  VehicleTruth t;
  t.step = k;
  t.t = k * h;
  t.h = h;
  t.inertial.f_I = f_I;
  t.f_I = StepPoly3::constant(h, f_I);
  return t;
}
PlatformState fixedPlatform(int64_t k, double h, const Matrix3d& C_PtoI) {
  PlatformState p;
  p.step = k;
  p.t = k * h;
  p.h = h;
  p.q_PtoI = Quaterniond(C_PtoI);
  p.rotvec_P = StepPoly3::constant(h, Vector3d::Zero());
  return p;
}
}  // namespace

TEST(PendulumSensors, EquilibriumSignsFollowFigures5And6) {
  // A platform tilted by a about x under an upward specific force g: pendulum 7 reads -a
  // (its bob y_c1 = rho sin theta swings toward the low side), pendulum 8 reads 0; tilted
  // about y by b: pendulum 8 reads -b.
  PendulumSensorsSpec exact;
  exact.model = PendulumSensorsSpec::Model::kExact;
  PendulumSensorsSpec small;
  const double g = small.g, a = 0.01;
  const Vector3d f_I(0, 0, g);
  Eigen::Vector2d e = pendulumEquilibrium(exact, Rx(a).transpose() * f_I);
  EXPECT_NEAR(e.x(), -a, 1e-15);
  EXPECT_NEAR(e.y(), 0.0, 1e-15);
  e = pendulumEquilibrium(exact, Ry(a).transpose() * f_I);
  EXPECT_NEAR(e.y(), -a, 1e-15);
  // Small-angle (2.33): theta = -f_y / g, psi = f_x / g, equal to first order.
  const Vector3d f_P(0.3, -0.2, 9.7);
  const Eigen::Vector2d s = pendulumEquilibrium(small, f_P);
  EXPECT_DOUBLE_EQ(s.x(), 0.2 / g);
  EXPECT_DOUBLE_EQ(s.y(), 0.3 / g);
  const Eigen::Vector2d x = pendulumEquilibrium(exact, f_P);
  EXPECT_DOUBLE_EQ(x.x(), std::atan2(0.2, 9.7));
  EXPECT_DOUBLE_EQ(x.y(), std::atan2(0.3, 9.7));
}

TEST(PendulumSensors, SecondOrderStepResponseMatchesTheDampedOscillator) {
  // Start at rest at equilibrium 0; at t = 0 the horizontal specific force jumps so that the
  // equilibrium becomes theta1. Then theta(t) = theta1 (1 - e^{-z w t} (cos wd t +
  // z / sqrt(1 - z^2) sin wd t)).
  PendulumSensorsSpec spec;
  spec.model = PendulumSensorsSpec::Model::kExact;
  spec.dynamics = PendulumSensorsSpec::Dynamics::kSecondOrder;
  spec.period = 2.0;
  spec.damping = 0.3;
  const double h = 0.01;
  PendulumSensors p(spec, h);
  const Vector3d f1(0, -0.5, 9.8);
  const double theta1 = std::atan2(0.5, 9.8);
  // Step 0 sees the level force (initialises at rest at 0), every later step the new force;
  // to make the jump happen exactly at t = 0, feed the new force already in step 0's polynomial.
  VehicleTruth t0 = forceStep(0, h, Vector3d(0, 0, 9.8));
  t0.f_I = StepPoly3::constant(h, f1);
  p.update(fixedPlatform(0, h, Matrix3d::Identity()), t0);
  const double w = 2 * M_PI / spec.period, z = spec.damping, wd = w * std::sqrt(1 - z * z);
  double worst = 0;
  for (int64_t k = 1; k <= 600; ++k) {
    const PendulumAngles out =
        p.update(fixedPlatform(k, h, Matrix3d::Identity()), forceStep(k, h, f1));
    const double t = k * h;
    const double ref =
        theta1 * (1 - std::exp(-z * w * t) *
                          (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
    worst = std::max(worst, std::fabs(out.theta - ref));
  }
  // RK4 with 40 substeps per period: relative error ~ (w dt)^4 ~ 1e-7 of the 0.05 rad step.
  EXPECT_LT(worst, 1e-8);
}

TEST(PendulumSensors, BiasAddsAndTheStepPolynomialKeepsTheIntegral) {
  PendulumSensorsSpec spec;
  spec.bias_theta = 1e-4;
  spec.bias_psi = -2e-4;
  const double h = 0.1;
  PendulumSensors p(spec, h);
  // A platform turning about z at 0.5 rad/s under a horizontal specific force along x of I:
  // theta(t) = -f_y/g = (0.2/g) sin(0.5 t), psi = (0.2/g) cos(0.5 t).
  PlatformState plat = fixedPlatform(0, h, Matrix3d::Identity());
  plat.rotvec_P = StepPoly3::taylor(h, Vector3d::Zero(), Vector3d(0, 0, 0.5));
  VehicleTruth tr = forceStep(0, h, Vector3d(0.2, 0, 9.81));
  const PendulumAngles out = p.update(plat, tr);
  EXPECT_NEAR(out.theta, 1e-4, 1e-18);
  EXPECT_NEAR(out.psi, 0.2 / 9.81 - 2e-4, 1e-17);
  const double A = 0.2 / 9.81;
  const double int_theta = A * (1 - std::cos(0.5 * h)) / 0.5 + 1e-4 * h;
  const double int_psi = A * std::sin(0.5 * h) / 0.5 - 2e-4 * h;
  EXPECT_NEAR(out.angles.integral(1.0).x(), int_theta, 1e-17);  // Gauss 4: exact to degree 7
  EXPECT_NEAR(out.angles.integral(1.0).y(), int_psi, 1e-17);
}

TEST(PendulumSensors, RejectsBadSpecs) {
  PendulumSensorsSpec s;
  s.g = 0;
  EXPECT_THROW(PendulumSensors(s, 0.01), ConfigError);
  s = PendulumSensorsSpec();
  s.period = -1;
  EXPECT_THROW(PendulumSensors(s, 0.01), ConfigError);
  s = PendulumSensorsSpec();
  s.bias_theta = std::nan("");
  EXPECT_THROW(PendulumSensors(s, 0.01), ConfigError);
}
