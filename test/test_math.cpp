// Frames, rotations, step polynomials, gimbal kinematics and the initial moments: each checked
// against an independent computation (closed forms, Eigen's own rotations, fine integration).
#include <random>

#include "free_azimuth_ins/math/attitude_integration.h"
#include "free_azimuth_ins/scheme/correction_integrators.h"
#include "free_azimuth_ins/scheme/gimbals.h"
#include "test_helpers.h"

using namespace fai_test;

TEST(Frames, LatLonRoundTripEverywhereIncludingPoles) {
  // Tolerance: a few ulps of the angle; the atan2 forms are well conditioned everywhere.
  for (double lat = -90; lat <= 90; lat += 7.5) {
    for (double lon = -180 + 1; lon < 180; lon += 23) {
      const GeoPosition g = latLonFromUp(upFromLatLon(lat * kDeg, lon * kDeg));
      EXPECT_NEAR(g.lat, lat * kDeg, 1e-15);
      if (std::fabs(lat) < 90) {
        EXPECT_NEAR(wrapPi(g.lon - lon * kDeg), 0.0, 1e-14);
      }
      const Matrix3d G = C_GtoE(lat * kDeg, lon * kDeg);
      EXPECT_TRUE(matricesNear(G.transpose() * G, Matrix3d::Identity(), 1e-15));
      EXPECT_NEAR(G.determinant(), 1.0, 1e-15);
    }
  }
}

TEST(Frames, LevelPlatformAzimuthFollowsFig9) {
  // model.md: x_P = cos ae xi - sin ae eta, y_P = sin ae xi + cos ae eta.
  for (double az = -170; az < 180; az += 35) {
    const double lat = 37 * kDeg, lon = -100 * kDeg, a = az * kDeg;
    const Matrix3d P = C_PtoE_level(lat, lon, a), G = C_GtoE(lat, lon);
    EXPECT_TRUE(vectorsNear(P.col(0), std::cos(a) * G.col(0) - std::sin(a) * G.col(1), 1e-15));
    EXPECT_NEAR(wrapPi(azimuthOf(P.col(1), P.col(2)) - a), 0.0, 1e-14);
    EXPECT_NEAR(P.determinant(), 1.0, 1e-14);
  }
  // At the pole itself North is that of the meridian passed in.
  const Matrix3d Pp = C_PtoE_level(M_PI / 2, 0.7, 0.3);
  EXPECT_NEAR(azimuthOf(Pp.col(1), Pp.col(2), 0.7), 0.3, 1e-12);
}

TEST(Rotations, ExpMapsAgreeWithEigen) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const double scale = std::pow(10.0, -8 + 8 * (i % 9) / 8.0);  // 1e-8 .. 1 rad
    const Vector3d phi = scale * Vector3d(u(rng), u(rng), u(rng));
    const Matrix3d ref = phi.norm() > 0
                             ? Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix()
                             : Matrix3d::Identity();
    EXPECT_TRUE(matricesNear(expSO3(phi), ref, 4e-16));
    EXPECT_TRUE(matricesNear(expQuat(phi).toRotationMatrix(), ref, 4e-16));
    EXPECT_TRUE(vectorsNear(logSO3(expSO3(phi)), phi, 1e-14 * std::max(1.0, scale)));
  }
}

namespace {
// Body rate with all components time-varying, about 1 rad/s (far harsher than the platform's).
Vector3d testRate(double t) {
  return Vector3d(0.8 * std::sin(1.3 * t), 0.6 * std::cos(2.1 * t), 0.5 * t - 0.2);
}
Matrix3d fineRk4(double t0, double h, int n) {
  Matrix3d C = Matrix3d::Identity();
  const double dt = h / n;
  auto f = [](double t, const Matrix3d& X) { return Matrix3d(X * skew(testRate(t))); };
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * dt;
    const Matrix3d k1 = f(t, C), k2 = f(t + dt / 2, C + dt / 2 * k1),
                   k3 = f(t + dt / 2, C + dt / 2 * k2), k4 = f(t + dt, C + dt * k3);
    C += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return C;
}
double magnusError(double h) {
  const double t0 = 0.4;
  const Matrix3d C =
      expSO3(magnusRotationVector(h, [&](double s) { return testRate(t0 + s * h); }));
  return (C - fineRk4(t0, h, 4000)).cwiseAbs().maxCoeff();
}
}  // namespace

TEST(Rotations, MagnusStepIsFourthOrderForBodyRates) {
  // A wrong sign of the commutator term leaves an h^3 local error; the right one h^5.
  const double e1 = magnusError(0.1), e2 = magnusError(0.05);
  EXPECT_LT(e1, 1e-6);
  EXPECT_GT(e1 / e2, 25.0);  // 2^5 = 32 for a fifth-order local error
  EXPECT_LT(e1 / e2, 40.0);
}

TEST(StepPoly, TaylorIntegralAndRates) {
  const double h = 0.01;
  const StepPoly1 p =
      StepPoly1::taylor(h, Eigen::Matrix<double, 1, 1>(2.0), Eigen::Matrix<double, 1, 1>(3.0),
                        Eigen::Matrix<double, 1, 1>(4.0), Eigen::Matrix<double, 1, 1>(5.0));
  const double t = 0.7 * h;
  EXPECT_NEAR(p.value(0.7)(0), 2 + 3 * t + 2 * t * t + 5 * t * t * t / 6, 1e-15);
  EXPECT_NEAR(p.rate(0.7)(0), 3 + 4 * t + 2.5 * t * t, 1e-13);
  EXPECT_NEAR(p.rate2(0.7)(0), 4 + 5 * t, 1e-10);
  EXPECT_NEAR(p.integral(0.7)(0), 2 * t + 1.5 * t * t + 4 * t * t * t / 6 + 5 * t * t * t * t / 24,
              1e-17);
  const StepPoly1 q = p.integrated(Eigen::Matrix<double, 1, 1>(1.0), 2.0);
  EXPECT_NEAR(q.value(0.7)(0), 1 + 2 * p.integral(0.7)(0), 1e-15);
}

TEST(StepPoly, ProjectionKeepsMomentsAcrossAKink) {
  // f = |t - tb| has a kink at tb inside the step; its moments are known in closed form. With
  // the breakpoint given, the projection's moments 0..3 are exact; without it, they are not.
  const double t0 = 10.0, h = 0.5, tb = 10.17;
  auto f = [&](double t) { return Eigen::Matrix<double, 1, 1>(std::fabs(t - tb)); };
  auto exact = [&](int j) {  // integral over the step of |t - tb| (t - t0)^j, by pieces
    auto F = [&](double a, double b, double sgn) {
      // integral of sgn (t - tb) (t - t0)^j over [a, b], with u = t - t0
      const double ua = a - t0, ub = b - t0, c = tb - t0;
      auto P = [&](double u) {
        return std::pow(u, j + 2) / (j + 2) - c * std::pow(u, j + 1) / (j + 1);
      };
      return sgn * (P(ub) - P(ua));
    };
    return F(t0, tb, -1.0) + F(tb, t0 + h, 1.0);
  };
  auto moment = [&](const StepPoly1& p, int j) {  // by 8-point exactness: the cubic is smooth
    double m = 0;
    for (int i = 0; i < 4; ++i) {
      const double s = GaussLegendre4::node[i];
      m += GaussLegendre4::weight[i] * p.value(s)(0) * std::pow(s * h, j);
    }
    return m * h;
  };
  const StepPoly1 split = projectCubic<1>(t0, h, &tb, 1, f);
  const StepPoly1 naive = projectCubic<1>(t0, h, nullptr, 0, f);
  double worst_naive = 0;
  for (int j = 0; j <= 3; ++j) {
    EXPECT_NEAR(moment(split, j), exact(j), 1e-15) << "moment " << j;
    worst_naive = std::max(worst_naive, std::fabs(moment(naive, j) - exact(j)));
  }
  EXPECT_GT(worst_naive, 1e-6);
}

TEST(StepPoly, GaussNodeCubicIsExactForCubics) {
  std::array<Eigen::Matrix<double, 1, 1>, 4> v;
  auto c = [](double s) { return 1.5 - 2 * s + 0.25 * s * s + 3 * s * s * s; };
  for (int i = 0; i < 4; ++i)
    v[i](0) = c(GaussLegendre4::node[i]);
  const StepPoly1 p = cubicFromGaussNodes<1>(1.0, v);
  for (double s = 0; s <= 1.0; s += 0.125)
    EXPECT_NEAR(p.value(s)(0), c(s), 1e-14);
}

TEST(Gimbals, AnglesRoundTripAndRatesMatchFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Vector3d q(3 * u(rng), 1.4 * u(rng), 3 * u(rng));
    EXPECT_TRUE(vectorsNear(gimbalAngles(gimbalAttitude(q), q), q, 1e-12));
    // Platform rotating relative to the body: C_PtoB(t) = C0 exp(w t) (w in platform axes).
    const Vector3d w(u(rng), u(rng), u(rng));
    const double dt = 1e-6;
    const Matrix3d C0 = gimbalAttitude(q);
    const Vector3d qp = gimbalAngles(C0 * expSO3(w * dt), q),
                   qm = gimbalAngles(C0 * expSO3(-w * dt), q);
    EXPECT_TRUE(vectorsNear(gimbalRates(q, w), (qp - qm) / (2 * dt), 1e-6));
    // Torques about the gimbal axes are the projections of the platform torque on them.
    const Vector3d tau(u(rng), u(rng), u(rng));
    const Vector3d M = platformTorqueFromGimbalTorques(q, tau);
    EXPECT_TRUE(vectorsNear(gimbalAxesInPlatform(q).transpose() * M, tau, 1e-12));
  }
}

TEST(InitialMoments, SeedFormulaEqualsVectorForm) {
  // (2.61) against omega0 = C_PtoI^T (n x v_I) / R for a level platform, any motion.
  const EarthModel earth;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const double lat = 1.5 * u(rng), lon = 3 * u(rng), az = 3 * u(rng);
    const double vE = 300 * u(rng), vN = 300 * u(rng);
    const Matrix3d G = C_GtoE(lat, lon);
    const Matrix3d C_PtoI = C_PtoE_level(lat, lon, az);  // t = 0: I = E
    const Vector3d n = G.col(2);
    const Vector3d v_I = vE * G.col(0) + vN * G.col(1) + Vector3d(0, 0, earth.U).cross(earth.R * n);
    const Vector3d w = initialPlatformRatesVector(C_PtoI, n, v_I, earth.R);
    const Eigen::Vector2d seed = initialPlatformRates(lat, vE, vN, az, earth);
    EXPECT_NEAR(seed.x(), w.x(), 1e-18);
    EXPECT_NEAR(seed.y(), w.y(), 1e-18);
    EXPECT_NEAR(w.z(), 0.0, 1e-18);  // free in azimuth
  }
  // (2.62) at rest.
  const Eigen::Vector2d r = initialPlatformRates(0.6, 0, 0, 0.4, earth);
  EXPECT_NEAR(r.x(), -earth.U * std::cos(0.6) * std::sin(0.4), 1e-20);
  EXPECT_NEAR(r.y(), earth.U * std::cos(0.6) * std::cos(0.4), 1e-20);
  const Eigen::Vector2d N = constantMoments(2.0, r);  // (2.45)
  EXPECT_DOUBLE_EQ(N.x(), 2.0 * r.x());
  EXPECT_DOUBLE_EQ(N.y(), -2.0 * r.y());
}
