// The gyro-platform plant against closed forms of precession theory: (2.19) for the platform
// rate, (2.4) for the housings' precession under a disturbance torque, the power-stabilisation
// loop's step response, and the gimbal kinematics of the suspension.
#include "free_azimuth_ins/scheme/gyro_platform.h"
#include "test_helpers.h"

using namespace fai_test;

namespace {

// A truth message carrying only body motion: attitude at t_k and a constant body rate.
VehicleTruth bodyMotion(int64_t k, double h, const Matrix3d& C_BtoI, const Vector3d& omega_IB_B) {
  VehicleTruth t;
  t.step = k;
  t.t = k * h;
  t.h = h;
  t.inertial.C_BtoI = C_BtoI;
  t.inertial.omega_IB_B = omega_IB_B;
  t.omega_IB_B = StepPoly3::constant(h, omega_IB_B);
  return t;
}

CorrectionMoments moments(int64_t k, double h, double N12, double N34) {
  CorrectionMoments m;
  m.step = k;
  m.t = k * h;
  m.h = h;
  m.N12 = N12;
  m.N34 = N34;
  m.moments = StepPoly2::constant(h, Eigen::Vector2d(N12, N34));
  return m;
}

// Body rolling at a constant rate about its x axis, platform held by the plant.
struct Rolling {
  GyroPlatform plant;
  double h, rho;
  Rolling(const GyroPlatformSpec& spec, double h_, double rho_)
      : plant(spec, Quaterniond::Identity(), h_), h(h_), rho(rho_) {}
  PlatformState run(double seconds) {
    PlatformState out;
    const int64_t n = std::llround(seconds / h);
    for (int64_t k = 0; k <= n; ++k) {
      const VehicleTruth t = bodyMotion(k, h, Rx(rho * k * h), Vector3d(rho, 0, 0));
      out = plant.output(t);
      if (k < n)
        plant.advance(moments(k, h, 0, 0), t);
    }
    return out;
  }
};

}  // namespace

TEST(Plant, PlatformRateFollows219WithTheHousingAngle) {
  // delta = pi/2 + e (no disturbance, no motors): omega_x = N12 / (H sin delta), and by (2.4)
  // nothing moves delta while omega_y = omega_z = 0 (the cross terms omega x H_P vanish).
  GyroPlatformSpec spec;
  spec.H = 2.0;
  spec.stabilisation.enabled = false;
  spec.initial_precession_error = Vector3d(0.2, 0.0, 0.0);
  const double h = 0.01, N12 = 3e-4;
  GyroPlatform plant(spec, Quaterniond::Identity(), h, Vector3d(N12, 0, 0));
  for (int64_t k = 0; k < 1000; ++k) {
    const VehicleTruth t = bodyMotion(k, h, Matrix3d::Identity(), Vector3d::Zero());
    plant.output(t);
    plant.advance(moments(k, h, N12, 0.0), t);
  }
  const double wx = N12 / (2.0 * std::sin(M_PI / 2 + 0.2));
  EXPECT_TRUE(matricesNear(plant.attitude().toRotationMatrix(), Rx(wx * 10.0), 1e-15));
  const PlatformState out =
      plant.output(bodyMotion(1000, h, Matrix3d::Identity(), Vector3d::Zero()));
  EXPECT_DOUBLE_EQ(out.precession.x(), M_PI / 2 + 0.2);
}

TEST(Plant, GyroscopicCouplingOfThePairs) {
  // (2.4) with e_delta != 0: the x pair has momentum H_x = -H sin e_delta. A platform rate
  // omega_y turns the platform under that momentum, which stays fixed in inertial space, so it
  // passes to the z pair: with u = sin e_delta, v = sin e_eps the x and z rows of (2.4) give
  // u' = omega_y v, v' = -omega_y u, i.e. u = sin(0.3) cos(w t), v = -sin(0.3) sin(w t).
  GyroPlatformSpec spec;
  spec.H = 1.0;
  spec.stabilisation.enabled = false;
  spec.initial_precession_error = Vector3d(0.3, 0.0, 0.0);
  const double h = 0.01, N34 = -1e-3;  // omega_y = -N34 / H = 1e-3 rad/s
  GyroPlatform plant(spec, Quaterniond::Identity(), h, Vector3d(0, N34, 0));
  PlatformState out;
  for (int64_t k = 0; k <= 2000; ++k) {
    const VehicleTruth t = bodyMotion(k, h, Matrix3d::Identity(), Vector3d::Zero());
    out = plant.output(t);
    if (k < 2000)
      plant.advance(moments(k, h, 0.0, N34), t);
  }
  const double wt = 1e-3 * 20.0;
  // RK4 in 0.01 s substeps of a slow rotation (w h = 1e-5): error far below 1e-12.
  EXPECT_NEAR(out.precession.z() - M_PI / 2, std::asin(-std::sin(0.3) * std::sin(wt)), 1e-12);
  EXPECT_NEAR(out.precession.x() - M_PI / 2, std::asin(std::sin(0.3) * std::cos(wt)), 1e-12);
}

TEST(Plant, DisturbanceTorquePrecessesTheHousingsWithoutMotors) {
  // Gimbal-bearing friction c_v * roll rate about x: by (2.4), delta' = -M_x / (H sin delta),
  // a drift of the housings while the platform itself stays put (gyroscopic stiffness).
  GyroPlatformSpec spec;
  spec.H = 1.0;
  spec.stabilisation.enabled = false;
  spec.stabilisation.viscous_friction = 0.01;
  Rolling r(spec, 0.01, 0.1);
  const PlatformState out = r.run(10.0);
  // e' cos e = -c_v rho / H, so sin e = -c_v rho t / H (RK4 in 0.01 s steps: error << 1e-9).
  const double expected = std::asin(-0.01 * 0.1 * 10.0 / 1.0);
  EXPECT_NEAR(out.precession.x() - M_PI / 2, expected, 1e-9);
  EXPECT_NEAR(out.friction_torque.x(), 0.01 * 0.1, 1e-12);
  EXPECT_NEAR(r.plant.attitude().angularDistance(Quaterniond::Identity()), 0.0, 1e-15);
}

TEST(Plant, PowerStabilisationHoldsThePickOffAgainstFriction) {
  // With the PI motor (kp = 10, ki = 25, H = 1: critically damped, double root -5/s) a step of
  // friction torque M gives e(t) = -(M/H) t exp(-5 t): peak -(M/H)/(5 e) at 0.2 s, then zero.
  GyroPlatformSpec spec;
  spec.H = 1.0;
  spec.stabilisation.viscous_friction = 0.01;
  const double M = 0.01 * 0.1;
  Rolling r(spec, 0.001, 0.1);
  const PlatformState at_peak = r.run(0.2);
  EXPECT_NEAR(at_peak.precession.x() - M_PI / 2, -M * 0.2 * std::exp(-1.0), 1e-3 * M);
  Rolling r2(spec, 0.01, 0.1);
  const PlatformState later = r2.run(5.0);
  EXPECT_NEAR(later.precession.x() - M_PI / 2, -M * 5.0 * std::exp(-25.0), 1e-9);
  EXPECT_NEAR(later.motor_torque.x(), -M, 1e-6 * M);  // the motor carries the friction
  EXPECT_FALSE(later.motor_saturated);
}

TEST(Plant, GimbalAnglesAndLockWarning) {
  GyroPlatformSpec spec;
  spec.gimbal_lock_warning = 10 * kDeg;
  for (double pitch_deg : {30.0, 60.0, 85.0}) {
    GyroPlatform plant(spec, Quaterniond::Identity(), 0.01);
    // Body pitched relative to a level platform: C_PtoB = Ry(-pitch), so q2 = -pitch.
    const PlatformState p =
        plant.output(bodyMotion(0, 0.01, Ry(pitch_deg * kDeg), Vector3d::Zero()));
    EXPECT_NEAR(p.gimbal.y(), -pitch_deg * kDeg, 1e-14);
    EXPECT_NEAR(p.gimbal_lock_margin, std::cos(pitch_deg * kDeg), 1e-14);
    EXPECT_EQ(p.gimbal_lock_warning, pitch_deg > 80.0);
  }
}

TEST(Plant, RejectsBadSpecsAndMismatchedSteps) {
  GyroPlatformSpec spec;
  spec.H = -1;
  EXPECT_THROW(GyroPlatform(spec, Quaterniond::Identity(), 0.01), ConfigError);
  spec = GyroPlatformSpec();
  spec.stabilisation.kp = std::nan("");
  EXPECT_THROW(GyroPlatform(spec, Quaterniond::Identity(), 0.01), ConfigError);
  GyroPlatform plant(GyroPlatformSpec(), Quaterniond::Identity(), 0.01);
  EXPECT_THROW(plant.output(bodyMotion(5, 0.01, Matrix3d::Identity(), Vector3d::Zero())),
               std::invalid_argument);
}
