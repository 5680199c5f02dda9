// Chapter I: the closed loop against the seed's results and against (1.10) solved in closed
// form, the truth profile, and the rejection of bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "free_azimuth_ins/analysis/meridian_scheme.h"
#include "free_azimuth_ins/config/config_error.h"

using namespace fai;

namespace {

using Leg = MeridianLeg;

// About 2.3 h of legs, then constant speed: accelerations and decelerations at several rates,
// including a triangular (small) speed change, from s0 != 0 so that psi0 of (1.20) matters.
MeridianProfileSpec meridianRun() {
  MeridianProfileSpec p;
  p.s0 = 1.0e5;
  p.v0 = 0.0;
  p.jerk_max = 0.5;
  p.legs = {
      Leg::speedChange(250, 2.0), Leg::cruise(3600), Leg::speedChange(100, 1.0), Leg::cruise(1200),
      Leg::speedChange(101, 1.0), Leg::cruise(600),  Leg::speedChange(300, 1.5), Leg::cruise(1800),
      Leg::speedChange(50, 2.5),  Leg::cruise(600)};
  return p;
}
constexpr double kRunEnd = 4.0 * 3600.0;  // s
constexpr double kSample = 1.0;           // s, output interval

double maxAbsAlpha(const std::vector<MeridianSample>& r) {
  double m = 0.0;
  for (const MeridianSample& x : r)
    m = std::max(m, std::fabs(x.alpha));
  return m;
}

// Largest |alpha(t) - expected(t)| over the record, relative to max |alpha|.
double relativeDeviation(const std::vector<MeridianSample>& r,
                         const std::function<double(double)>& expected) {
  double dev = 0.0;
  for (const MeridianSample& x : r)
    dev = std::max(dev, std::fabs(x.alpha - expected(x.t)));
  return dev / maxAbsAlpha(r);
}

// The field a ConfigError names, or "" if f does not throw one.
std::string fieldRejected(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(e.value()), std::string::npos);
    EXPECT_FALSE(e.expected().empty());
    return e.field();
  }
  return "";
}

}  // namespace

TEST(MeridianProfile, JerkLimitedLegs) {
  const MeridianProfileSpec spec = meridianRun();
  const MeridianProfile p(spec);
  // Each speed change ends at its target with s'' back to zero; |s''| and |s'''| stay in
  // their limits; s and s' agree with the finite differences of s and s' (the pieces are
  // cubics: central differences at 1e-3 s are exact to ~1e-9 m/s after rounding).
  double t_leg_end = 0.0;
  for (const MeridianProfile::Piece& q : p.pieces())
    t_leg_end = std::max(t_leg_end, q.t1);
  EXPECT_NEAR(p.endTime(), t_leg_end, 0.0);
  EXPECT_NEAR(p.at(p.endTime() + 10.0).v, 50.0, 1e-9);
  EXPECT_EQ(p.at(p.endTime() + 10.0).a, 0.0);
  double max_da = 0.0;
  for (double bp : p.breakpoints())
    max_da = std::max(max_da, std::fabs(p.at(bp + 1e-9).a - p.at(bp - 1e-9).a));
  EXPECT_LT(max_da, 1e-8);  // s'' continuous at every breakpoint (jerk 0.5 * 2e-9 s)
  for (double t = 0.5; t < p.endTime(); t += 7.3) {
    const MeridianProfile::State st = p.at(t), a = p.at(t - 1e-3), b = p.at(t + 1e-3);
    ASSERT_LE(std::fabs(st.a), 2.5 + 1e-12);
    ASSERT_LE(std::fabs(st.jerk), spec.jerk_max);
    ASSERT_NEAR((b.s - a.s) / 2e-3, st.v, 1e-5);
    ASSERT_NEAR((b.v - a.v) / 2e-3, st.a, 1e-6);
  }
  // The 100 -> 101 m/s change is triangular: peak sqrt(1 m/s * 0.5 m/s^3) < 1 m/s^2.
  double peak = 0.0;
  for (const MeridianProfile::Piece& q : p.pieces())
    if (q.v0 >= 100.0 && q.v0 < 101.0)
      peak = std::max(peak, std::fabs(q.a0));
  EXPECT_NEAR(peak, std::sqrt(0.5), 1e-12);
}

TEST(MeridianScheme, SchulerTunedAlphaStaysZero) {
  // (1.11) with (1.20), small-angle pendulum (1.8): alpha == 0 for any motion. The loop's own
  // error is the Taylor extrapolation of psi (h^3 psi''' / 6, psi''' = s'''/R: ~1e-14 rad per
  // step) and rounding (psi ~ 0.5 rad, 1.4e6 steps: < 1e-10 rad even if every rounding had the
  // same sign). 1e-9 rad bounds both with margin; a zero-order hold (checked below) misses
  // it by two orders of magnitude.
  const MeridianProfile profile(meridianRun());
  for (double rate : {100.0, 10.0}) {
    MeridianSchemeSpec spec;
    spec.loop_rate = rate;
    MeridianScheme scheme(spec, profile);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<MeridianSample> r = scheme.run(kRunEnd, kSample);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double max_alpha = maxAbsAlpha(r);
    std::printf("[ figures  ] tuned, %g Hz: max |alpha| = %.3e rad over %.1f h; %.3g steps/s\n",
                rate, max_alpha, kRunEnd / 3600.0, scheme.steps() / wall);
    EXPECT_LE(max_alpha, 1e-9) << rate << " Hz";
    EXPECT_NEAR(r.back().t, kRunEnd, 1e-6);
  }
  // The bound can fail: with every exchanged signal held constant over the step the error is
  // first order in h (about (h/2) k^2 (s''/g) T ~ 1e-7 rad over a 2-min acceleration).
  MeridianSchemeSpec zoh;
  zoh.exchange_order = ExchangeOrder::kZeroOrderHold;
  MeridianScheme held(zoh, profile);
  const double max_held = maxAbsAlpha(held.run(kRunEnd, kSample));
  std::printf("[ figures  ] tuned, 100 Hz, zero-order hold: max |alpha| = %.3e rad\n", max_held);
  EXPECT_GT(max_held, 1e-8);
}

TEST(MeridianScheme, MistunedFollowsClosedFormSolution) {
  // k1 off the tuned H g / R: (1.10) is forced by (1/R - k^2/g) s'', and alpha reaches
  // ~1e-2 rad. The loop integrates the exchanged polynomials exactly, so its deviation from
  // the closed form is of the order of the tuned loop's error (~1e-12 rad, ~1e-10 of max
  // |alpha|), far inside the required 1% of max |alpha|; a 1% error in the forcing
  // coefficient would fail it. max |alpha| > 1e-4 rad makes sure the two are not both ~0.
  const MeridianProfile profile(meridianRun());
  for (double factor : {0.9, 1.1, 0.7, 1.3}) {
    MeridianSchemeSpec spec;
    spec.k1 = factor * spec.H * spec.g / spec.R;
    MeridianScheme scheme(spec, profile);
    const MeridianPrediction prediction(spec, profile);
    const std::vector<MeridianSample> r = scheme.run(kRunEnd, kSample);
    const double dev = relativeDeviation(r, [&](double t) { return prediction.alpha(t); });
    std::printf(
        "[ figures  ] k1 = %.1f x tuned: max |alpha| = %.4e rad, max deviation from "
        "(1.10) = %.2e of it\n",
        factor, maxAbsAlpha(r), dev);
    EXPECT_GT(maxAbsAlpha(r), 1e-4) << factor;
    EXPECT_LE(dev, 0.01) << factor;
  }
}

TEST(MeridianScheme, InitialErrorsGiveSchulerOscillation) {
  // Tuned (1.11), constant speed, psi0 and m off (1.20): alpha = alpha0 cos kt +
  // (alpha0dot / k) sin kt (1.15), alpha0 = s(0)/R - psi0 (1.16), alpha0dot = s'(0)/R - m/H
  // (1.18), written out here independently of MeridianPrediction.
  MeridianProfileSpec ps;
  ps.s0 = 5.0e5;
  ps.v0 = 200.0;
  ps.legs = {Leg::cruise(100.0)};
  const MeridianProfile profile(ps);
  MeridianSchemeSpec spec;
  const double alpha0 = 1e-4, alpha0dot = 5e-8;
  spec.psi0 = ps.s0 / spec.R - alpha0;
  spec.m = spec.H * (ps.v0 / spec.R - alpha0dot);
  const double k = std::sqrt(spec.g / spec.R);
  const MeridianPrediction prediction(spec, profile);
  EXPECT_NEAR(prediction.alpha0(), alpha0, 1e-15);
  EXPECT_NEAR(prediction.alpha0dot(), alpha0dot, 1e-18);
  EXPECT_NEAR(prediction.k(), k, 1e-15);

  MeridianScheme scheme(spec, profile);
  const std::vector<MeridianSample> r = scheme.run(6.0 * 3600.0, kSample);
  auto seed = [&](double t) { return alpha0 * std::cos(k * t) + alpha0dot / k * std::sin(k * t); };
  const double dev = relativeDeviation(r, seed);
  const double dev_pred = relativeDeviation(r, [&](double t) { return prediction.alpha(t); });
  EXPECT_LE(dev, 0.01);
  EXPECT_LE(dev_pred, 0.01);

  // Amplitude and period. Sampling at 1 s misses the peak by at most (k 0.5 s)^2 / 2 = 2e-7
  // of it and a zero crossing, found by linear interpolation where a sinusoid is straightest,
  // to well under 1 ms; the loop's own error is ~1e-9 of the amplitude. Tolerances of 1e-5
  // of amplitude and period leave margin and still catch, e.g., g/R off by 1e-4 in the loop.
  const double amplitude = std::hypot(alpha0, alpha0dot / k);
  std::vector<double> up;
  for (size_t i = 1; i < r.size(); ++i)
    if (r[i - 1].alpha < 0.0 && r[i].alpha >= 0.0)
      up.push_back(r[i - 1].t + kSample * r[i - 1].alpha / (r[i - 1].alpha - r[i].alpha));
  ASSERT_GE(up.size(), 3u);
  const double period = (up.back() - up.front()) / double(up.size() - 1);
  const double period_seed = 2.0 * M_PI / k;
  std::printf(
      "[ figures  ] psi0, m off (1.20): max dev from (1.15) %.2e of max |alpha|; "
      "amplitude %.6e (seed %.6e) rad; period %.3f (seed %.3f) s\n",
      dev, maxAbsAlpha(r), amplitude, period, period_seed);
  EXPECT_NEAR(maxAbsAlpha(r) / amplitude, 1.0, 1e-5);
  EXPECT_NEAR(period / period_seed, 1.0, 1e-5);
}

TEST(MeridianScheme, ExactPendulumGivesSmallTilt) {
  // With the exact pendulum (1.7), j = g, tuned: the loop is linear in the pendulum reading,
  // so alpha'' + k^2 alpha = -k^2 dtheta, dtheta = atan2(s'', j - v^2/R) - s''/g, i.e.
  // alpha(t) = -k int_0^t sin k(t - tau) dtheta(tau) dtau, |alpha| <= k int |dtheta|. Both are
  // computed here by the midpoint rule at 0.01 s (error ~1e-6 of them). dtheta is about
  // -theta^3/3 (2.7e-3 rad at 2 m/s^2, 5e-3 at 2.5) plus the v^2/(gR) share of theta; over a
  // 100-120 s speed change each kicks an oscillation of ~k dtheta T ~ 5e-4 rad, so alpha
  // reaches ~1e-3 rad. Asserted: nonzero (> 1e-6, far above the small-angle floor of 1e-9),
  // within the bound, and following the convolution within 1% of max |alpha|.
  const MeridianProfile profile(meridianRun());
  MeridianSchemeSpec spec;
  spec.pendulum = MeridianSchemeSpec::Pendulum::kExact;
  MeridianScheme scheme(spec, profile);
  const std::vector<MeridianSample> r = scheme.run(kRunEnd, kSample);
  const double k = std::sqrt(spec.g / spec.R), dt = 0.01;
  auto dtheta = [&](double t) {
    const MeridianProfile::State st = profile.at(t);
    return std::atan2(st.a, spec.j - st.v * st.v / spec.R) - st.a / spec.g;
  };
  // int sin k(t - tau) f = sin kt int cos k tau f - cos kt int sin k tau f: running sums.
  double C = 0.0, S = 0.0, bound = 0.0, dev = 0.0;
  size_t next = 1;
  const int per_sample = static_cast<int>(std::lround(kSample / dt));
  for (int64_t i = 0; next < r.size(); ++i) {
    const double tau = (i + 0.5) * dt, f = dtheta(tau);
    C += std::cos(k * tau) * f * dt;
    S += std::sin(k * tau) * f * dt;
    bound += k * std::fabs(f) * dt;
    if ((i + 1) % per_sample == 0) {
      const double t = r[next].t;
      const double expected = -k * (std::sin(k * t) * C - std::cos(k * t) * S);
      dev = std::max(dev, std::fabs(r[next].alpha - expected));
      ++next;
    }
  }
  const double max_alpha = maxAbsAlpha(r);
  std::printf(
      "[ figures  ] exact pendulum: max |alpha| = %.4e rad (bound k int|dtheta| = "
      "%.4e); deviation from the convolution %.2e of it\n",
      max_alpha, bound, dev / max_alpha);
  EXPECT_GT(max_alpha, 1e-6);
  EXPECT_LE(max_alpha, bound);
  EXPECT_LE(dev / max_alpha, 0.01);
}

TEST(MeridianConfig, BadInputNamesTheField) {
  auto profileWith = [](const std::function<void(MeridianProfileSpec&)>& edit) {
    return [edit]() {
      MeridianProfileSpec p = meridianRun();
      edit(p);
      MeridianProfile profile(p);
    };
  };
  const double nan = std::nan(""), inf = INFINITY;
  EXPECT_EQ(fieldRejected(profileWith([](auto&) {})), "");  // the good one passes
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.s0 = nan; })), "meridian.s0");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.v0 = -1.0; })), "meridian.v0");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.v0 = inf; })), "meridian.v0");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.jerk_max = 0.0; })), "meridian.jerk_max");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs.clear(); })), "meridian.legs");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[1].duration = 0.0; })),
            "meridian.legs[1].duration");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[3].duration = -5.0; })),
            "meridian.legs[3].duration");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[5].duration = inf; })),
            "meridian.legs[5].duration");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[2].acceleration = 0.0; })),
            "meridian.legs[2].acceleration");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[2].acceleration = nan; })),
            "meridian.legs[2].acceleration");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[0].to_speed = -1.0; })),
            "meridian.legs[0].to_speed");
  EXPECT_EQ(fieldRejected(profileWith([&](auto& p) { p.legs[0].to_speed = nan; })),
            "meridian.legs[0].to_speed");

  const MeridianProfile profile(meridianRun());
  auto schemeWith = [&](const std::function<void(MeridianSchemeSpec&)>& edit) {
    return [edit, &profile]() {
      MeridianSchemeSpec s;
      edit(s);
      MeridianScheme scheme(s, profile);
    };
  };
  auto predictionWith = [&](const std::function<void(MeridianSchemeSpec&)>& edit) {
    return [edit, &profile]() {
      MeridianSchemeSpec s;
      edit(s);
      MeridianPrediction prediction(s, profile);
    };
  };
  const std::vector<std::pair<std::string, std::function<void(MeridianSchemeSpec&)>>> bad = {
      {"meridian.scheme.R", [](auto& s) { s.R = 0.0; }},
      {"meridian.scheme.R", [&](auto& s) { s.R = inf; }},
      {"meridian.scheme.j", [&](auto& s) { s.j = nan; }},
      {"meridian.scheme.j", [](auto& s) { s.j = -9.81; }},
      {"meridian.scheme.g", [](auto& s) { s.g = 0.0; }},
      {"meridian.scheme.H", [](auto& s) { s.H = -1.0; }},
      {"meridian.scheme.k1", [](auto& s) { s.k1 = 0.0; }},
      {"meridian.scheme.k1", [&](auto& s) { s.k1 = inf; }},
      {"meridian.scheme.m", [&](auto& s) { s.m = nan; }},
      {"meridian.scheme.psi0", [&](auto& s) { s.psi0 = inf; }},
      {"meridian.scheme.loop_rate", [](auto& s) { s.loop_rate = 0.0; }},
      {"meridian.scheme.loop_rate", [&](auto& s) { s.loop_rate = nan; }},
  };
  EXPECT_EQ(fieldRejected(schemeWith([](auto&) {})), "");
  for (const auto& [field, edit] : bad) {
    EXPECT_EQ(fieldRejected(schemeWith(edit)), field);
    EXPECT_EQ(fieldRejected(predictionWith(edit)), field);
  }
  // Settable values that are fine: negative m and psi0 (the platform may start off either way).
  EXPECT_EQ(fieldRejected(schemeWith([](auto& s) {
              s.m = -1e-3;
              s.psi0 = -0.1;
            })),
            "");
}
