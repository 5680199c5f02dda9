// Sinusoid fitting on synthetic tilt records: periods of 1-3 h sampled every 10 s over 24 h,
// amplitudes ~1e-4 rad, a small offset and drift, as the chapter III runs produce.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "free_azimuth_ins/analysis/frequency_fit.h"
#include "free_azimuth_ins/config/config_error.h"

using namespace fai;

namespace {

constexpr double kHour = 3600.0;
constexpr double kOffset = 3e-6, kTrend = 2e-11;  // rad, rad/s (1.7e-6 rad over 24 h)

struct Wave {
  double omega, amplitude, phase;
};

std::vector<double> uniformTimes(double t0, double span, double dt) {
  std::vector<double> t;
  for (double s = 0.0; s <= span + 1e-9; s += dt)
    t.push_back(t0 + s);
  return t;
}

std::vector<double> makeSignal(const std::vector<double>& t, const std::vector<Wave>& waves,
                               double offset, double trend) {
  std::vector<double> y;
  for (double s : t) {
    double v = offset + trend * s;
    for (const Wave& w : waves)
      v += w.amplitude * std::cos(w.omega * s - w.phase);
    y.push_back(v);
  }
  return y;
}

double relErr(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no throw";
}

}  // namespace

TEST(FrequencyFit, SingleFitRecoversFrequencyAmplitudePhaseOffsetTrend) {
  // Noise-free: the least-squares minimum is the true signal, so only rounding limits the
  // result. 1e-8 relative in w is the brief's figure; amplitude/phase follow at the same level.
  const std::vector<double> t = uniformTimes(0.0, 24 * kHour, 10.0);
  for (double period_h : {1.0, 84.4 / 60.0, 2.2, 3.0}) {
    const Wave w{2 * M_PI / (period_h * kHour), 1e-4, 0.7};
    FitOptions o;
    o.fit_trend = true;
    const SinusoidFit f = fitSinusoid(t, makeSignal(t, {w}, kOffset, kTrend), o);
    ASSERT_EQ(f.components.size(), 1u);
    const SinusoidComponent& c = f.components[0];
    std::printf("period %.3f h: rel err w %.1e, amplitude %.1e, phase %.1e rad, rms %.1e, %d it\n",
                period_h, relErr(c.omega, w.omega), relErr(c.amplitude, w.amplitude),
                std::abs(c.phase - w.phase), f.rms_residual, f.iterations);
    EXPECT_TRUE(f.converged);
    EXPECT_LE(relErr(c.omega, w.omega), 1e-8);
    EXPECT_LE(relErr(c.amplitude, w.amplitude), 1e-8);
    EXPECT_NEAR(c.phase, w.phase, 1e-7);  // ~ w T * (rel err of w): 1e-8 * 500
    EXPECT_NEAR(f.offset, kOffset, 1e-12);
    EXPECT_NEAR(f.trend, kTrend, 1e-16);
    EXPECT_LE(f.rms_residual, 1e-14);
  }
}

TEST(FrequencyFit, NoTrendAndShiftedTimeOrigin) {
  // Times starting at 5e5 s: the phase and offset are still reported for the origin t = 0.
  const std::vector<double> t = uniformTimes(5e5, 24 * kHour, 10.0);
  const Wave w{2 * M_PI / (1.7 * kHour), 8e-5, -2.1};
  const SinusoidFit f = fitSinusoid(t, makeSignal(t, {w}, kOffset, 0.0));
  const SinusoidComponent& c = f.components[0];
  EXPECT_LE(relErr(c.omega, w.omega), 1e-8);
  // The phase at t = 0 is extrapolated over 5e5 s: error ~ t0 * dw, hence the 1e-6 tolerance.
  EXPECT_NEAR(std::remainder(c.phase - w.phase, 2 * M_PI), 0.0, 1e-6);
  EXPECT_NEAR(c.cosine, w.amplitude * std::cos(w.phase), 1e-10);
  EXPECT_NEAR(f.offset, kOffset, 1e-12);
  EXPECT_EQ(f.trend, 0.0);
}

TEST(FrequencyFit, ShortNonUniformRecord) {
  // 2.3 periods, jittered sampling (deterministic), with offset and trend: the coarse peak is
  // broad (2 pi/T is 43% of w) but the refined fit is still exact to rounding.
  const Wave w{2 * M_PI / (2.0 * kHour), 1e-4, 1.1};
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-4.0, 4.0);
  std::vector<double> t;
  for (double s = 0.0; s <= 4.6 * kHour; s += 10.0)
    t.push_back(s + jitter(gen));
  FitOptions o;
  o.fit_trend = true;
  const SinusoidFit f = fitSinusoid(t, makeSignal(t, {w}, kOffset, kTrend), o);
  std::printf("2.3-period record: rel err w %.1e\n", relErr(f.components[0].omega, w.omega));
  EXPECT_LE(relErr(f.components[0].omega, w.omega), 1e-8);
  EXPECT_NEAR(f.trend, kTrend, 1e-15);
  // The coarse estimate alone is within a quarter of the resolution cell 2 pi/T.
  const double peak = periodogramPeak(t, makeSignal(t, {w}, kOffset, kTrend));
  EXPECT_NEAR(peak, w.omega, 0.25 * 2 * M_PI / (4.6 * kHour));
}

TEST(FrequencyFit, TwoFrequencyFitRatios108And215) {
  // Ratios of the chapter III modes at about 3 km/s (1.08) and 7 km/s (2.15). At 1.08 the lines
  // are only 1.3 resolution cells apart over 24 h; the guesses are 1% off (0.12 cell).
  const std::vector<double> t = uniformTimes(0.0, 24 * kHour, 10.0);
  for (double ratio : {1.08, 2.15}) {
    const double w1 = 2 * M_PI / (2.5 * kHour);
    const Wave a{w1, 1e-4, 0.3}, b{ratio * w1, 7e-5, -1.2};
    FitOptions o;
    o.fit_trend = true;
    const std::vector<double> y = makeSignal(t, {a, b}, kOffset, kTrend);
    for (double sign : {1.0, -1.0}) {
      const SinusoidFit f =
          fitTwoSinusoids(t, y, a.omega * (1 + 0.01 * sign), b.omega * (1 - 0.01 * sign), o);
      ASSERT_EQ(f.components.size(), 2u);
      std::printf("ratio %.2f: rel err w1 %.1e, w2 %.1e, %d it\n", ratio,
                  relErr(f.components[0].omega, a.omega), relErr(f.components[1].omega, b.omega),
                  f.iterations);
      EXPECT_TRUE(f.converged);
      // Noise-free: 1e-7 (the brief's figure), typically met by many orders of magnitude.
      EXPECT_LE(relErr(f.components[0].omega, a.omega), 1e-7);
      EXPECT_LE(relErr(f.components[1].omega, b.omega), 1e-7);
      EXPECT_LE(relErr(f.components[0].amplitude, a.amplitude), 1e-7);
      EXPECT_LE(relErr(f.components[1].amplitude, b.amplitude), 1e-7);
      EXPECT_NEAR(f.offset, kOffset, 1e-11);
    }
  }
}

TEST(FrequencyFit, NoisyErrorsAreConsistentWithTheNoise) {
  // White noise sigma on N samples over T: the Cramer-Rao bound for w with unknown amplitude
  // and phase is sqrt(24 sigma^2 / (A^2 N T^2)). 40 fixed-seed trials: the formal sigma must
  // match the bound (within 10%: offset/trend barely correlate with w), the normalised errors
  // must have an RMS of 1 (sampling spread 1/sqrt(80) = 0.11; band [0.7, 1.4]) and none beyond
  // 4.5 sigma, and the RMS residual must equal sigma to 3% (its spread is 1/sqrt(2N) = 0.8%).
  const std::vector<double> t = uniformTimes(0.0, 24 * kHour, 10.0);
  const double sigma = 1e-6, T = 24 * kHour, N = static_cast<double>(t.size());
  const Wave w{2 * M_PI / (84.4 * 60.0), 1e-4, 0.4};
  const double crlb = std::sqrt(24.0 * sigma * sigma / (w.amplitude * w.amplitude * N * T * T));
  std::mt19937 gen(20240607);
  std::normal_distribution<double> noise(0.0, sigma);
  FitOptions o;
  o.fit_trend = true;
  o.omega_min = 0.9 * w.omega;  // a narrow band keeps 40 coarse searches cheap
  o.omega_max = 1.1 * w.omega;
  double sum_z2 = 0.0, max_z = 0.0;
  const int trials = 40;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> y = makeSignal(t, {w}, kOffset, kTrend);
    for (double& v : y)
      v += noise(gen);
    const SinusoidFit f = fitSinusoid(t, y, o);
    const SinusoidComponent& c = f.components[0];
    EXPECT_NEAR(c.omega_sigma / crlb, 1.0, 0.1);
    EXPECT_NEAR(f.rms_residual / sigma, 1.0, 0.03);
    const double z = (c.omega - w.omega) / c.omega_sigma;
    sum_z2 += z * z;
    max_z = std::max(max_z, std::abs(z));
  }
  const double rms_z = std::sqrt(sum_z2 / trials);
  std::printf("noise: CRLB %.2e rad/s (%.1e rel), RMS normalised error %.2f, max %.2f\n", crlb,
              crlb / w.omega, rms_z, max_z);
  EXPECT_GT(rms_z, 0.7);
  EXPECT_LT(rms_z, 1.4);
  EXPECT_LT(max_z, 4.5);

  // Two frequencies in the same noise: each error within 4.5 of its formal sigma.
  std::vector<double> y = makeSignal(t, {w, {1.08 * w.omega, 7e-5, 2.0}}, kOffset, kTrend);
  for (double& v : y)
    v += noise(gen);
  const SinusoidFit f = fitTwoSinusoids(t, y, 1.01 * w.omega, 1.07 * w.omega, o);
  EXPECT_TRUE(f.converged);
  EXPECT_LT(std::abs(f.components[0].omega - w.omega), 4.5 * f.components[0].omega_sigma);
  EXPECT_LT(std::abs(f.components[1].omega - 1.08 * w.omega), 4.5 * f.components[1].omega_sigma);
  std::printf("noise, two lines: errors %.2f and %.2f sigma\n",
              (f.components[0].omega - w.omega) / f.components[0].omega_sigma,
              (f.components[1].omega - 1.08 * w.omega) / f.components[1].omega_sigma);
}

TEST(FrequencyFit, BadInputThrows) {
  const std::vector<double> t = uniformTimes(0.0, 6 * kHour, 10.0);
  const std::vector<double> y = makeSignal(t, {{2 * M_PI / kHour, 1e-4, 0.0}}, 0.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  EXPECT_NE(messageOf([] {
              fitSinusoid({0, 1, 2, 3}, {0, 1, 0, 1});
            }).find("too few"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { fitSinusoid(t, std::vector<double>(t.size() - 1)); }).find("y has"),
            std::string::npos);
  std::vector<double> bad = y;
  bad[17] = nan;
  EXPECT_NE(messageOf([&] { fitSinusoid(t, bad); }).find("y[17]"), std::string::npos);
  std::vector<double> tb = t;
  tb[5] = std::numeric_limits<double>::infinity();
  EXPECT_NE(messageOf([&] { fitSinusoid(tb, y); }).find("t[5]"), std::string::npos);
  tb = t;
  tb[9] = tb[8];
  EXPECT_NE(messageOf([&] { fitSinusoid(tb, y); }).find("strictly increasing"), std::string::npos);
  tb = t;
  std::swap(tb[3], tb[4]);
  EXPECT_THROW(fitTwoSinusoids(tb, y, 1e-3, 2e-3), std::invalid_argument);

  FitOptions o;
  o.omega_min = -1.0;
  EXPECT_THROW(fitSinusoid(t, y, o), ConfigError);
  o.omega_min = 2e-3;
  o.omega_max = 1e-3;
  EXPECT_NE(messageOf([&] { fitSinusoid(t, y, o); }).find("FitOptions.omega_max"),
            std::string::npos);
  o = FitOptions();
  o.max_iterations = 0;
  EXPECT_THROW(fitSinusoid(t, y, o), ConfigError);
  EXPECT_NE(messageOf([&] { fitTwoSinusoids(t, y, 1e-3, 1e-3); }).find("omega2_guess"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { fitTwoSinusoids(t, y, -1e-3, 1e-3); }).find("omega1_guess"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { fitTwoSinusoids(t, y, nan, 1e-3); }).find("omega1_guess"),
            std::string::npos);
  // A band too wide for its grid is refused rather than silently slow.
  o = FitOptions();
  o.omega_max = 1e3;
  EXPECT_NE(messageOf([&] { fitSinusoid(t, y, o); }).find("narrow"), std::string::npos);
}
