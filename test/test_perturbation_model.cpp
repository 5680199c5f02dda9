// Chapter III small perturbations: roots (3.26)-(3.27), the matrix of (3.22), the modal
// solution and the physical frequencies sqrt(g/R), sqrt(j/R) of the tuned scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "free_azimuth_ins/analysis/frequency_fit.h"
#include "free_azimuth_ins/analysis/perturbation_model.h"
#include "free_azimuth_ins/config/config_error.h"

using namespace fai;

namespace {

constexpr double kR = 6371000.0, kJ = 9.81, kK = 0.37;
constexpr double kHeading = 0.61;  // rad: both v_x0 and v_y0 nonzero, so K has coupling

PerturbationParams tunedAt(double v) {
  return PerturbationParams::tuned(kR, kJ, kK, v * std::cos(kHeading), v * std::sin(kHeading));
}

// Untuned on purpose (H 1.3 times the tuned value): (3.22) and its solution hold for any k, H.
PerturbationParams untunedAt(double v) {
  PerturbationParams p = tunedAt(v);
  p.H *= 1.3;
  return p;
}

double relErr(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

}  // namespace

TEST(PerturbationModel, NumericRootsEqualClosedForm327) {
  // 1e-12 relative (the brief's figure): the fma-formed discriminant makes the numeric roots
  // good to a few ulp; a wrong coefficient in (3.26) moves them by O(v^2/gR).
  for (double v : {0.0, 3000.0, 7000.0}) {
    const PerturbationModel m(tunedAt(v));
    const Eigen::Vector4d num = m.rootsNumeric(), closed = m.rootsClosedForm();
    for (int i = 0; i < 4; ++i)
      EXPECT_LE(relErr(num(i), closed(i)), 1e-12) << "v=" << v;
    std::printf("v = %5.0f m/s: g = %.6f, v^2/gR = %.6f, lambda_3 = %.15f (rel diff %.1e)\n", v,
                m.g(), m.epsilon(), closed(2), relErr(num(2), closed(2)));
    // The roots must satisfy (3.26) itself, not just agree with each other.
    const Eigen::Vector3d c = m.characteristicCoefficients();
    for (int i = 0; i < 4; ++i) {
      const double l2 = num(i) * num(i);
      EXPECT_LE(std::abs(c(0) * l2 * l2 + c(1) * l2 + c(2)), 1e-13 * (c(0) * l2 * l2 + c(2)));
    }
  }
}

TEST(PerturbationModel, SolveQuadraticRejectsComplexRoots) {
  EXPECT_THROW(solveQuadratic(1.0, 0.0, 1.0), std::domain_error);
  EXPECT_THROW(solveQuadratic(0.0, 1.0, 1.0), std::domain_error);
  const Eigen::Vector2d r = solveQuadratic(1.0, -1e8, 1.0);  // cancellation-prone textbook case
  EXPECT_LE(relErr(r(0), 1e-8), 1e-15);
}

TEST(PerturbationModel, EigenvaluesOfKAreKOverHTimesLambdaSquared) {
  // Eigen's direct 2x2 solver is accurate to ~1e-16 of ||K||; ||K|| / lambda_min <= 5 here,
  // so 1e-13 relative leaves margin while any wrong entry of K fails by O(v^2/gR).
  for (double v : {0.0, 3000.0, 7000.0}) {
    const PerturbationModel m(untunedAt(v));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
    es.computeDirect(m.K(), Eigen::EigenvaluesOnly);  // Eigen's closed form for 2x2
    const Eigen::Vector4d l = m.rootsClosedForm();
    EXPECT_LE(relErr(es.eigenvalues()(0), m.kOverH() * l(0) * l(0)), 1e-13) << "v=" << v;
    EXPECT_LE(relErr(es.eigenvalues()(1), m.kOverH() * l(2) * l(2)), 1e-13) << "v=" << v;
  }
}

TEST(PerturbationModel, ModalHistorySatisfies322AndInitialConditions) {
  const PerturbationModel m(untunedAt(3000.0));
  const TiltInitial x0{1e-4, -5e-5, 2e-8, 3e-8};
  const TiltState s0 = m.state(x0, 0.0);
  // At t = 0 cos = 1, sin = 0: only rounding of the modal projection, a few ulp.
  EXPECT_NEAR(s0.alpha, x0.alpha, 1e-19);
  EXPECT_NEAR(s0.beta, x0.beta, 1e-19);
  EXPECT_NEAR(s0.alpha_dot, x0.alpha_dot, 1e-23);
  EXPECT_NEAR(s0.beta_dot, x0.beta_dot, 1e-23);

  // Central differences with step h: x'' error <= h^2/12 w^4 |x|, x' error <= h^2/6 w^3 |x|,
  // plus rounding ~4 eps |x| / h^2. |x| <= sum of the modal amplitudes.
  const double h = 5.0, w = m.acrossTrackMode().omega, eps = 2.2e-16;
  const double xmax = std::hypot(x0.alpha, x0.beta) +
                      std::hypot(x0.alpha_dot, x0.beta_dot) / m.alongTrackMode().omega;
  const double tol2 = 2.0 * (h * h / 12.0 * std::pow(w, 4) * xmax + 4.0 * eps * xmax / (h * h));
  const double tol1 = 2.0 * (h * h / 6.0 * std::pow(w, 3) * xmax + eps * xmax / h);
  const Eigen::Matrix2d K = m.K(), K_uncoupled = m.kOverH() * Eigen::Matrix2d::Identity();
  double worst = 0.0, worst_uncoupled = 0.0, worst_rate = 0.0;
  for (double t = 0.0; t <= 86400.0; t += 997.0) {
    const TiltState a = m.state(x0, t - h), b = m.state(x0, t), c = m.state(x0, t + h);
    const Eigen::Vector2d xa(a.alpha, a.beta), xb(b.alpha, b.beta), xc(c.alpha, c.beta);
    const Eigen::Vector2d acc = (xa - 2.0 * xb + xc) / (h * h);
    worst = std::max(worst, (acc + K * xb).norm());
    worst_uncoupled = std::max(worst_uncoupled, (acc + K_uncoupled * xb).norm());
    const Eigen::Vector2d rate_fd = (xc - xa) / (2.0 * h);
    worst_rate = std::max(worst_rate, (rate_fd - Eigen::Vector2d(b.alpha_dot, b.beta_dot)).norm());
  }
  std::printf(
      "(3.22) residual %.2e (tol %.2e), without the v coupling %.2e; rate %.2e (tol "
      "%.2e)\n",
      worst, tol2, worst_uncoupled, worst_rate, tol1);
  EXPECT_LE(worst, tol2);
  EXPECT_LE(worst_rate, tol1);
  // The check has teeth: dropping the right-hand side of (3.22) misses by orders of magnitude.
  EXPECT_GT(worst_uncoupled, 100.0 * tol2);
}

TEST(PerturbationModel, TunedFrequenciesAreSqrtGOverRAndSqrtJOverR) {
  // A handful of roundings between the model's path and the direct formulas: 1e-13 relative.
  for (double v : {0.0, 3000.0, 7000.0}) {
    const PerturbationModel m(tunedAt(v));
    const double g = kJ - v * v / kR;  // (3.17), computed independently
    EXPECT_LE(relErr(m.g(), g), 1e-15);
    EXPECT_LE(relErr(m.alongTrackMode().omega, std::sqrt(g / kR)), 1e-13) << "v=" << v;
    EXPECT_LE(relErr(m.acrossTrackMode().omega, std::sqrt(kJ / kR)), 1e-13) << "v=" << v;
    std::printf("v = %5.0f m/s: along-track period %.2f s, across-track period %.2f s\n", v,
                2 * M_PI / m.alongTrackMode().omega, 2 * M_PI / m.acrossTrackMode().omega);
  }
  // model.md: Schuler period 84.4 min for R = 6371 km, g = 9.81 m/s^2 (at rest, to 0.05 min).
  const PerturbationModel rest(tunedAt(0.0));
  EXPECT_NEAR(2 * M_PI / rest.alongTrackMode().omega / 60.0, 84.4, 0.05);
  // Scaled time (3.23): one period in t' is 2 pi / lambda.
  EXPECT_LE(relErr(rest.timeScale() * 2 * M_PI, 2 * M_PI / rest.alongTrackMode().omega), 1e-15);
}

TEST(PerturbationModel, ModeDirectionsAlongAndAcrossVelocity) {
  const double v = 7000.0;
  const PerturbationModel m(untunedAt(v));
  const Eigen::Vector2d u(std::cos(kHeading), std::sin(kHeading));
  const TiltMode along = m.alongTrackMode(), across = m.acrossTrackMode();
  // Unit vectors built from u: a few ulp.
  EXPECT_NEAR(across.direction.dot(u), 1.0, 1e-15);
  EXPECT_NEAR(along.direction.dot(u), 0.0, 1e-15);
  EXPECT_NEAR(along.direction.norm(), 1.0, 1e-15);
  // Eigenvectors of K with eigenvalue omega^2 (relative to ||K||, a few ulp of 2x2 products).
  const Eigen::Matrix2d K = m.K();
  EXPECT_LE((K * along.direction - along.omega * along.omega * along.direction).norm(),
            1e-14 * K.norm());
  EXPECT_LE((K * across.direction - across.omega * across.omega * across.direction).norm(),
            1e-14 * K.norm());
  // An initial tilt along one mode stays in it at that mode's frequency.
  const TiltInitial x0{1e-4 * across.direction.x(), 1e-4 * across.direction.y(), 0.0, 0.0};
  const TiltState s = m.state(x0, 1234.5);
  EXPECT_NEAR(s.alpha, 1e-4 * across.direction.x() * std::cos(across.omega * 1234.5), 1e-19);
  EXPECT_NEAR(s.beta, 1e-4 * across.direction.y() * std::cos(across.omega * 1234.5), 1e-19);
}

TEST(PerturbationModel, FittedHistoryShowsBothModes) {
  // Like model.md's checked fact (17 h record, 3 and 7 km/s), but on the exact modal history:
  // noise-free, so the fit must give sqrt(g/R) and sqrt(j/R) to 1e-9 relative.
  for (double v : {3000.0, 7000.0}) {
    const PerturbationModel m(tunedAt(v));
    std::vector<double> t, alpha;
    for (double s = 0.0; s <= 17 * 3600.0; s += 10.0) {
      t.push_back(s);
      alpha.push_back(m.state({1e-4, -5e-5, 2e-8, 3e-8}, s).alpha);
    }
    const double g = kJ - v * v / kR, w1 = std::sqrt(g / kR), w2 = std::sqrt(kJ / kR);
    const SinusoidFit f = fitTwoSinusoids(t, alpha, 1.01 * w1, 0.99 * w2);
    ASSERT_TRUE(f.converged);
    EXPECT_LE(relErr(f.components[0].omega, w1), 1e-9) << "v=" << v;
    EXPECT_LE(relErr(f.components[1].omega, w2), 1e-9) << "v=" << v;
  }
}

TEST(PerturbationModel, BadInputThrowsNamingTheField) {
  auto fieldOf = [](const PerturbationParams& p) {
    try {
      PerturbationModel m(p);
    } catch (const ConfigError& e) {
      return e.field() + " | " + e.what();
    }
    return std::string("no throw");
  };
  PerturbationParams p;
  p.v_x0 = 8000.0;
  const std::string speed = fieldOf(p);
  EXPECT_EQ(speed.rfind("perturbation.speed |", 0), 0u) << speed;
  EXPECT_NE(speed.find("8000 m/s"), std::string::npos) << speed;
  EXPECT_NE(speed.find("sqrt(jR) = 7905.66"), std::string::npos) << speed;
  p = PerturbationParams();
  p.R = -1.0;
  EXPECT_EQ(fieldOf(p).rfind("perturbation.R |", 0), 0u) << fieldOf(p);
  p = PerturbationParams();
  p.k = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOf(p).rfind("perturbation.k |", 0), 0u) << fieldOf(p);
  p = PerturbationParams();
  p.v_y0 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOf(p).rfind("perturbation.v_y0 |", 0), 0u) << fieldOf(p);
  p = PerturbationParams();
  p.H = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fieldOf(p).rfind("perturbation.H |", 0), 0u) << fieldOf(p);
  p = PerturbationParams();
  p.j = 0.0;
  EXPECT_EQ(fieldOf(p).rfind("perturbation.j |", 0), 0u) << fieldOf(p);
  EXPECT_THROW(PerturbationParams::tuned(kR, kJ, kK, 6000.0, 6000.0), ConfigError);
  // Just below the limit is still accepted (g tiny but positive).
  EXPECT_NO_THROW(PerturbationModel(tunedAt(7900.0)));
}
