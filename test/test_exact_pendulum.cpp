// The exact pendulum equilibrium (atan2 of the true specific force) breaks the seed's
// approximation (2.27) F - Q_z = m g: the scheme is then no longer exact. The loop's error must
// agree with a second method: the continuous-time reference (DP45, tight tolerance, reading
// the truth directly). model.md's independent model: a ship at 10 m/s from 45 N peaks at
// 6.3e-6 rad of tilt and 40 m of position error over 24 h.
#include "free_azimuth_ins/analysis/reference_model.h"
#include "test_helpers.h"

using namespace fai_test;

namespace {
struct Peaks {
  double pos = 0, tilt = 0;
};
Peaks loopPeaks(const Scenario& s, std::vector<double>* pos_every_10s) {
  Peaks p;
  const int64_t every = std::llround(10.0 * s.loop_rate);
  int64_t k = 0;
  runLoop(s, [&](const LoopSample& x) {
    p.pos = std::max(p.pos, x.errors.position_error);
    p.tilt = std::max(p.tilt, x.errors.tilt);
    if (pos_every_10s && k % every == 0)
      pos_every_10s->push_back(x.errors.position_error);
    ++k;
  });
  return p;
}
}  // namespace

TEST(ExactPendulum, ShipWithTurnsAgreesWithTheContinuousReference) {
  Scenario s = shipWithTurns(24);
  s.pendulum.model = PendulumSensorsSpec::Model::kExact;
  std::vector<double> loop_pos;
  const Peaks lp = loopPeaks(s, &loop_pos);
  ContinuousReference ref(makeLoopSetup(s));
  const std::vector<ReferenceSample> rs = ref.run(s.duration, 10.0);
  Peaks rp;
  for (const auto& x : rs) {
    rp.pos = std::max(rp.pos, x.position_error);
    rp.tilt = std::max(rp.tilt, x.tilt);
  }
  std::printf(
      "exact pendulum, ship with turns: loop %.4f m / %.4g rad, reference %.4f m / "
      "%.4g rad (%ld reference steps)\n",
      lp.pos, lp.tilt, rp.pos, rp.tilt, ref.stepsTaken());
  EXPECT_NEAR(lp.pos, rp.pos, 0.05 * rp.pos);  // issue 2: to 5%
  EXPECT_NEAR(lp.tilt, rp.tilt, 0.05 * rp.tilt);
  // Not just the peaks: the whole record, every 10 s, within 5% of the peak.
  ASSERT_EQ(loop_pos.size(), rs.size());
  double worst = 0;
  for (size_t i = 0; i < rs.size(); ++i)
    worst = std::max(worst, std::fabs(loop_pos[i] - rs[i].position_error));
  EXPECT_LE(worst, 0.05 * rp.pos);
  EXPECT_GT(rp.pos, 10.0);  // the effect is real, not a rounding artefact
}

TEST(ExactPendulum, StraightShipMatchesTheIndependentModel) {
  // model.md's checked facts, 40 m and 6.3e-6 rad; our run gives 40.3 m and 6.32e-6 rad.
  // Tolerance 5%: the independent model's route is described only as "ship, 10 m/s, 45 N";
  // headings 0 to 90 deg give 38 to 43 m here.
  Scenario s = straightShip(24);
  s.loop_rate = 10;
  s.pendulum.model = PendulumSensorsSpec::Model::kExact;
  const Peaks p = loopPeaks(s, nullptr);
  std::printf("exact pendulum, straight ship: %.3f m, %.4g rad\n", p.pos, p.tilt);
  EXPECT_NEAR(p.pos, 40.0, 0.05 * 40.0);
  EXPECT_NEAR(p.tilt, 6.3e-6, 0.05 * 6.3e-6);
}

TEST(ExactPendulum, ReferenceReproducesTheExactIdealScheme) {
  // The second method itself: in the ideal configuration it must show the scheme exact
  // (model.md: about 1e-6 m after 24 h).
  const Scenario s = shipWithTurns(24);
  ContinuousReference ref(makeLoopSetup(s));
  double worst = 0;
  for (const auto& x : ref.run(s.duration, 60.0))
    worst = std::max(worst, x.position_error);
  std::printf("reference, ideal ship: %.3g m\n", worst);
  EXPECT_LT(worst, 1e-5);
}
