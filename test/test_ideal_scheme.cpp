// The ideal scheme (small-angle pendulums, exact initial moments, no instrument errors) is
// exact in continuous time (seed 3-deg; model.md's independent model: 1e-6 m after 24 h), so
// any error here is the implementation's: the loop at 100 Hz for 24 h must stay within 1 cm of
// the true position and 1e-9 rad of the true vertical. Measured: about 1e-4 m and 1e-11 rad,
// the rounding floor of 8.6 million steps.
#include "test_helpers.h"

using namespace fai_test;

namespace {
void expectIdeal(const Scenario& s) {
  const RunResult r = runLoop(s);
  ::testing::Test::RecordProperty("max_position_error_m", std::to_string(r.max_pos));
  ::testing::Test::RecordProperty("max_tilt_rad", std::to_string(r.max_tilt));
  std::printf(
      "%s: max position error %.3g m at %.0f s, max tilt %.3g rad, max azimuth error "
      "%.3g rad\n",
      s.name.c_str(), r.max_pos, r.max_pos_t, r.max_tilt, r.max_az_err);
  EXPECT_LE(r.max_pos, 0.01);
  EXPECT_LE(r.max_tilt, 1e-9);
  EXPECT_LE(r.max_az_err, 1e-8);  // azimuth error: as tight (a few R * 1e-9 / R)
  EXPECT_EQ(r.invalid_steps, 0);
}
}  // namespace

TEST(IdealScheme, ShipWithTurnsFrom45N24h) {
  expectIdeal(shipWithTurns(24));
}

TEST(IdealScheme, AircraftGreatCircleFrom50N24h) {
  expectIdeal(aircraftGreatCircle(24));
}

TEST(IdealScheme, AircraftAcrossTheNorthPole24hDirectionCosines) {
  Scenario s = polarCrossing(24);
  s.nav_form = NavForm::kDirectionCosine;
  // Near the poles the azimuth (from North) is ill-defined and is not compared; the platform's
  // attitude and the position are.
  const RunResult r = runLoop(s);
  std::printf("%s: max position error %.3g m, max tilt %.3g rad\n", s.name.c_str(), r.max_pos,
              r.max_tilt);
  EXPECT_LE(r.max_pos, 0.01);
  EXPECT_LE(r.max_tilt, 1e-9);
}

TEST(IdealScheme, RunsAreBitIdentical) {
  // Determinism: the same scenario twice gives the same bits (1 h of the ship).
  const Scenario s = shipWithTurns(1);
  std::vector<double> a, b;
  runLoop(s, [&](const LoopSample& x) { a.push_back(x.errors.position_error + x.nav.lat); });
  runLoop(s, [&](const LoopSample& x) { b.push_back(x.errors.position_error + x.nav.lat); });
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a[i], b[i]) << "step " << i;
}
