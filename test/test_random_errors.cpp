// Random instrument errors (math/random.h and the blocks that draw them): fixed bits per
// (seed, run, instrument), the statistics of each noise process against its specification, and
// a random constant drift against the deterministic response to the `drift` key.
//
// Statistical bounds: each check compares a sample statistic over M independent draws (one
// stream per run index) with its exact value; the bound is 5 standard errors (a false failure
// has probability < 1e-6 per check for the normal approximation), with the standard error of
// a variance estimate sigma^2 sqrt(2/M) and of a correlation (1 - rho^2)/sqrt(M). The streams
// are fixed, so the outcome is too; the bounds say what a different seed would be held to.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/config/scenario_yaml.h"
#include "free_azimuth_ins/loop/closed_loop.h"
#include "free_azimuth_ins/math/random.h"

namespace {

using namespace fai;

struct Moments {
  double mean = 0.0, var = 0.0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x)
    m.mean += v;
  m.mean /= x.size();
  for (double v : x)
    m.var += (v - m.mean) * (v - m.mean);
  m.var /= (x.size() - 1);
  return m;
}

TEST(RandomStreams, SameSeedSameBitsOtherRunOrInstrumentDiffers) {
  NoiseStream a({7, 3}, Instrument::kGyroX), b({7, 3}, Instrument::kGyroX);
  NoiseStream c({7, 4}, Instrument::kGyroX), d({7, 3}, Instrument::kGyroY),
      e({8, 3}, Instrument::kGyroX);
  int differ_c = 0, differ_d = 0, differ_e = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());  // bit for bit
    differ_c += x != c.normal();
    differ_d += x != d.normal();
    differ_e += x != e.normal();
  }
  EXPECT_EQ(differ_c, 1000);
  EXPECT_EQ(differ_d, 1000);
  EXPECT_EQ(differ_e, 1000);
  // 53-bit uniforms lie strictly inside (0, 1) (Box-Muller takes their log).
  NoiseStream p({0, 0}, Instrument::kStart);
  const double u = p.uniform();
  EXPECT_GT(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(RandomStreams, NormalHasUnitVariance) {
  NoiseStream s({1, 0}, Instrument::kGyroZ);
  const int n = 200000;
  std::vector<double> x(n);
  for (double& v : x)
    v = s.normal();
  const Moments m = moments(x);
  EXPECT_NEAR(m.mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m.var, 1.0, 5.0 * std::sqrt(2.0 / n));
}

// M independent processes (run index i), each stepped K times.
std::vector<std::vector<double>> paths(const NoiseTerms& t, double h, int M, int K) {
  std::vector<std::vector<double>> out(M, std::vector<double>(K));
  for (int i = 0; i < M; ++i) {
    NoiseProcess p(t, h, {42, static_cast<uint64_t>(i)}, Instrument::kPendulum7);
    for (int k = 0; k < K; ++k)
      out[i][k] = p.next();
  }
  return out;
}

TEST(NoiseProcess, RandomConstantHasItsSigmaAndStaysConstant) {
  NoiseTerms t;
  t.constant_sigma = 3.0;
  const auto x = paths(t, 0.5, 20000, 3);
  std::vector<double> c;
  for (const auto& p : x) {
    EXPECT_EQ(p[0], p[2]);
    c.push_back(p[0]);
  }
  const Moments m = moments(c);
  EXPECT_NEAR(m.var / 9.0, 1.0, 5.0 * std::sqrt(2.0 / c.size()));
}

TEST(NoiseProcess, GaussMarkovVarianceAndLagOneCorrelation) {
  NoiseTerms t;
  t.gm_sigma = 2.0;
  t.gm_tau = 10.0;
  const double h = 1.5;
  const int M = 20000, K = 40;
  const auto x = paths(t, h, M, K);
  // Stationary at every step (b_0 ~ N(0, sigma^2)): check the first and the last.
  for (int k : {0, K - 1}) {
    std::vector<double> v;
    for (const auto& p : x)
      v.push_back(p[k]);
    EXPECT_NEAR(moments(v).var / 4.0, 1.0, 5.0 * std::sqrt(2.0 / M)) << "step " << k;
  }
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (const auto& p : x) {
    sxy += p[K - 2] * p[K - 1];
    sxx += p[K - 2] * p[K - 2];
    syy += p[K - 1] * p[K - 1];
  }
  const double rho = std::exp(-h / t.gm_tau);
  EXPECT_NEAR(sxy / std::sqrt(sxx * syy), rho, 5.0 * (1.0 - rho * rho) / std::sqrt(M));
}

TEST(NoiseProcess, WhiteNoiseIntegralGrowsAsDensitySquaredTimesTime) {
  NoiseTerms t;
  t.white_density = 0.3;  // e.g. ARW, rad/sqrt(s): the angle's variance is N^2 t
  const double h = 0.1;
  const int M = 20000, K = 50;
  const auto x = paths(t, h, M, K);
  std::vector<double> angle_half(M), angle(M);
  for (int i = 0; i < M; ++i) {
    double a = 0.0;
    for (int k = 0; k < K; ++k) {
      a += x[i][k] * h;  // the value is held over the step
      if (k == K / 2 - 1)
        angle_half[i] = a;
    }
    angle[i] = a;
  }
  const double N2 = t.white_density * t.white_density;
  EXPECT_NEAR(moments(angle_half).var / (N2 * h * K / 2), 1.0, 5.0 * std::sqrt(2.0 / M));
  EXPECT_NEAR(moments(angle).var / (N2 * h * K), 1.0, 5.0 * std::sqrt(2.0 / M));
}

TEST(NoiseProcess, RandomWalkVarianceGrowsLinearly) {
  NoiseTerms t;
  t.walk_density = 0.2;  // unit/sqrt(s)
  const double h = 2.0;
  const int M = 20000, K = 30;
  const auto x = paths(t, h, M, K);
  std::vector<double> first(M), last(M);
  for (int i = 0; i < M; ++i) {
    first[i] = x[i][0];
    last[i] = x[i][K - 1];  // r_{K-1}: K-1 increments
  }
  for (double v : first)
    EXPECT_EQ(v, 0.0);
  EXPECT_NEAR(moments(last).var / (0.04 * h * (K - 1)), 1.0, 5.0 * std::sqrt(2.0 / M));
}

// A short, low-rate ship (30 min at 1 Hz): the closed loop with random errors.
std::string shipText(const std::string& extra) {
  return "name: rnd\nduration: 1800\nloop_rate: 1\noutput_interval: 1800\n"
         "route:\n  start: {lat_deg: 45, lon_deg: 10, heading_deg: 30, speed: 10}\n"
         "  legs: [{type: great_circle, duration: 100}]\n" +
         extra;
}

// North and east errors (m) at the end of the run.
Eigen::Vector2d finalError(const Scenario& sc) {
  ClosedLoop loop(sc);
  const int64_t n = sc.steps();
  LoopSample s;
  for (int64_t k = 0; k <= n; ++k)
    s = loop.step();
  const double R = sc.earth.R;
  return Eigen::Vector2d(
      (s.nav.lat - s.errors.lat_true) * R,
      std::remainder(s.nav.lon - s.errors.lon_true, 2 * M_PI) * R * std::cos(s.errors.lat_true));
}

TEST(RandomErrorsInTheLoop, SameRunSameBitsOtherRunDiffersZeroBudgetIsDeterministic) {
  const std::string budget =
      "scheme:\n  gyro:\n    random: {arw_deg_rt_h: [0.002, 0.002, 0.002], "
      "bias_instability_deg_h: [0.005, 0.005, 0.005]}\n"
      "  pendulum:\n    random: {white_arcsec_rt_hz: [2, 2]}\n";
  const Scenario a = loadScenarioText(shipText("random: {seed: 5, run: 1}\n" + budget), "a");
  const Scenario b = loadScenarioText(shipText("random: {seed: 5, run: 2}\n" + budget), "b");
  const Eigen::Vector2d ea = finalError(a), ea2 = finalError(a), eb = finalError(b);
  EXPECT_EQ(ea.x(), ea2.x());
  EXPECT_EQ(ea.y(), ea2.y());
  EXPECT_NE(ea.x(), eb.x());
  EXPECT_GT(ea.norm(), 1.0);  // the budget above gives errors of hundreds of metres
  // Zero sigmas (with a seed) draw nothing: the deterministic run, bit for bit.
  const Scenario z = loadScenarioText(
      shipText("random: {seed: 5, run: 1}\nscheme:\n  gyro:\n    random: {drift_sigma_deg_h: "
               "[0, 0, 0]}\n"),
      "z");
  const Scenario d = loadScenarioText(shipText(""), "d");
  const Eigen::Vector2d ez = finalError(z), ed = finalError(d);
  EXPECT_EQ(ez.x(), ed.x());
  EXPECT_EQ(ez.y(), ed.y());
}

// A random constant drift of sigma about x: each run's error is c / d0 times the deterministic
// response to a drift d0 (the `drift` key), c being the run's drawn constant (the first normal
// of its kGyroX stream times sigma), and so the runs' standard deviation is sigma times the
// response to a unit drift.
TEST(RandomErrorsInTheLoop, RandomConstantDriftMatchesDeterministicResponse) {
  const double sigma_deg_h = 0.01, d0_deg_h = 0.01;
  char buf[200];
  std::snprintf(buf, sizeof buf, "scheme:\n  gyro:\n    drift_deg_h: [%g, 0, 0]\n", d0_deg_h);
  const Eigen::Vector2d det = finalError(loadScenarioText(shipText(buf), "det"));
  const Eigen::Vector2d none = finalError(loadScenarioText(shipText(""), "none"));
  const Eigen::Vector2d unit = (det - none) / d0_deg_h;  // m per deg/h
  ASSERT_GT(unit.norm(), 10.0);
  const int M = 48;
  std::vector<double> north, east;
  for (int i = 0; i < M; ++i) {
    std::snprintf(buf, sizeof buf,
                  "random: {seed: 11, run: %d}\nscheme:\n  gyro:\n    random: "
                  "{drift_sigma_deg_h: [%g, 0, 0]}\n",
                  i, sigma_deg_h);
    const Eigen::Vector2d e = finalError(loadScenarioText(shipText(buf), "mc")) - none;
    const double c =
        sigma_deg_h *
        NoiseStream({11, static_cast<uint64_t>(i)}, Instrument::kGyroX).normal();  // deg/h
    // Linear response: the only error is second order in the drift (relative 1e-3 here).
    EXPECT_NEAR(e.x(), c * unit.x(), 2e-3 * std::fabs(c) * unit.norm() + 1e-6) << "run " << i;
    EXPECT_NEAR(e.y(), c * unit.y(), 2e-3 * std::fabs(c) * unit.norm() + 1e-6) << "run " << i;
    north.push_back(e.x());
    east.push_back(e.y());
  }
  // The ensemble: std = sigma |unit response| within 5 standard errors of a std estimate
  // (relative sigma/sqrt(2M)).
  const double bound = 5.0 / std::sqrt(2.0 * M);
  EXPECT_NEAR(std::sqrt(moments(north).var) / (sigma_deg_h * std::fabs(unit.x())), 1.0, bound);
  EXPECT_NEAR(std::sqrt(moments(east).var) / (sigma_deg_h * std::fabs(unit.y())), 1.0, bound);
}

TEST(RandomErrorsInTheLoop, BadBudgetsNameTheKey) {
  auto message = [](const std::string& extra) {
    try {
      loadScenarioText(shipText(extra), "bad.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("scheme:\n  gyro:\n    random: {arw_deg_rt_h: [-1, 0, 0]}\n")
                .find("scheme.gyro.random.arw_deg_rt_h[0]"),
            std::string::npos);
  EXPECT_NE(message("scheme:\n  gyro:\n    random: {bias_instability_tau_s: [0, 1, 1]}\n")
                .find("scheme.gyro.random.bias_instability_tau_s[0]"),
            std::string::npos);
  EXPECT_NE(message("scheme:\n  pendulum:\n    random: {gm_sigma_arcsec: [1, .nan]}\n")
                .find("scheme.pendulum.random.gm_sigma_arcsec"),
            std::string::npos);
  EXPECT_NE(message("scheme:\n  pendulum:\n    random: {colour: 1}\n")
                .find("scheme.pendulum.random.colour"),
            std::string::npos);
  EXPECT_NE(message("random: {seed: -1}\n").find("random.seed"), std::string::npos);
  EXPECT_NE(message("initial:\n  random: {azimuth_sigma_arcmin: -2}\n")
                .find("initial.random.azimuth_sigma_arcmin"),
            std::string::npos);
}

}  // namespace
