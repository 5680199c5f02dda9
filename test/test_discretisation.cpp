// What the blocks hand on each step decides the loop's accuracy. A zero-order hold of the
// correction moments has a first-order error (model.md's checked fact: about 0.5 m after 3 h at
// 10 Hz and 5 m at 1 Hz, for the ship); the step polynomials of the default exchange do not.
#include "test_helpers.h"

using namespace fai_test;

namespace {
double finalError(Scenario s, double rate, int order, bool moments_only) {
  EXPECT_TRUE(exchangeOrderFromInt(order, &s.exchange_order));
  s.loop_rate = rate;
  s.output_interval = 1.0 / rate;
  s.exchange_moments_only = moments_only;
  return runLoop(s).final_pos;
}
}  // namespace

TEST(Discretisation, ZeroOrderHoldOfTheMomentsMatchesTheCheckedFact) {
  const Scenario s = straightShip(3);
  const double e10 = finalError(s, 10, 0, true), e1 = finalError(s, 1, 0, true);
  std::printf("zero-order hold of the moments, 3 h: %.3f m at 10 Hz, %.3f m at 1 Hz\n", e10, e1);
  // Tolerance 10%: model.md gives "about" 0.5 m and 5 m.
  EXPECT_NEAR(e10, 0.5, 0.05);
  EXPECT_NEAR(e1, 5.0, 0.5);
  EXPECT_NEAR(e1 / e10, 10.0, 1.0);  // first order in the step
}

TEST(Discretisation, StepPolynomialsAreAtTheRoundingFloorEvenAt1Hz) {
  // Same ship and 3 h, default exchange: the error is not first order in h at all.
  const Scenario s = straightShip(3);
  const double e1 = finalError(s, 1, 3, false), e10 = finalError(s, 10, 3, false);
  std::printf("step polynomials, 3 h: %.3g m at 1 Hz, %.3g m at 10 Hz\n", e1, e10);
  EXPECT_LT(e1, 1e-3);
  EXPECT_LT(e10, 1e-3);
}
