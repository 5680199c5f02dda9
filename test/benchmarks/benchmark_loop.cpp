// Benchmark (not a test): accuracy of the closed loop against its rate, and its speed.
//   benchmark_loop [--quick]
// A: the ideal ship with turns, 24 h, default exchange (step polynomials), at 1, 10, 100 and
//    1000 Hz (--quick: not 1000): max position error, max tilt and the observed order of
//    convergence between rates.
// B: the same ship, straight, 3 h, with a zero-order hold of the moments (model.md's checked
//    case), and a first-order hold of every signal, at 1, 10, 100 Hz: observed orders.
// C: steps per second of the library loop and its real-time factor at 100 Hz.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "free_azimuth_ins/loop/closed_loop.h"

using namespace fai;

namespace {
constexpr double kDeg = M_PI / 180.0;

Scenario ship(double hours, bool turns) {
  Scenario s;
  s.duration = hours * 3600;
  auto& L = s.route.legs;
  L.lat0 = 45 * kDeg;
  L.lon0 = 10 * kDeg;
  L.heading0 = 30 * kDeg;
  L.speed0 = 10;
  auto leg = [](LegSpec::Type t) {
    LegSpec l;
    l.type = t;
    return l;
  };
  if (turns) {
    for (int i = 0; i < 12; ++i) {
      LegSpec g = leg(LegSpec::Type::kGreatCircle);
      g.duration = 3000;
      LegSpec t = leg(LegSpec::Type::kTurn);
      t.heading_change = (i % 2 ? -90 : 90) * kDeg;
      t.rate = 0.5 * kDeg;
      LegSpec v = leg(LegSpec::Type::kSpeedChange);
      v.to_speed = i % 2 ? 10 : 6;
      v.acceleration = 0.05;
      L.legs.insert(L.legs.end(), {g, t, v});
    }
    L.sway.roll_amplitude = 3 * kDeg;
    L.sway.roll_period = 11;
  } else {
    LegSpec g = leg(LegSpec::Type::kGreatCircle);
    g.duration = 1e6;
    L.legs.push_back(g);
  }
  return s;
}

struct Result {
  double max_pos = 0, final_pos = 0, max_tilt = 0, wall = 0;
  int64_t steps = 0;
};

Result run(Scenario s, double rate) {
  s.loop_rate = rate;
  s.output_interval = 1.0 / rate;
  ClosedLoop loop(s);
  Result r;
  const auto t0 = std::chrono::steady_clock::now();
  const int64_t n = s.steps();
  for (int64_t k = 0; k <= n; ++k) {
    const LoopSample& x = loop.step();
    r.max_pos = std::max(r.max_pos, x.errors.position_error);
    r.max_tilt = std::max(r.max_tilt, x.errors.tilt);
    r.final_pos = x.errors.position_error;
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = n + 1;
  return r;
}

void table(const char* title, const Scenario& s, const std::vector<double>& rates, bool use_final) {
  std::printf("\n%s\n", title);
  std::printf("  %8s %14s %14s %12s %10s %12s\n", "rate Hz",
              use_final ? "final err m" : "max err m", "max tilt rad", "order", "wall s",
              "steps/s");
  double prev = NAN;
  for (double rate : rates) {
    const Result r = run(s, rate);
    const double e = use_final ? r.final_pos : r.max_pos;
    char order[32] = "";
    if (std::isfinite(prev))
      std::snprintf(order, sizeof order, "%.2f", std::log10(prev / e));
    std::printf("  %8g %14.4g %14.4g %12s %10.2f %12.4g\n", rate, e, r.max_tilt, order, r.wall,
                r.steps / r.wall);
    std::fflush(stdout);
    prev = e;
  }
}
}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf(
      "free_azimuth_ins loop benchmark (order = log10 of the error ratio per tenfold "
      "rate; near the rounding floor it means nothing)\n");
  std::vector<double> rates = {1, 10, 100};
  if (!quick)
    rates.push_back(1000);
  table("A. ideal ship with turns, 24 h, step-polynomial exchange (the default)", ship(24, true),
        rates, false);
  Scenario zoh = ship(3, false);
  zoh.exchange_order = ExchangeOrder::kZeroOrderHold;
  zoh.exchange_moments_only = true;
  table(
      "B1. straight ship, 3 h, zero-order hold of the moments (model.md: ~0.5 m at 10 Hz, "
      "~5 m at 1 Hz)",
      zoh, {1, 10, 100}, true);
  Scenario foh = ship(3, false);
  foh.exchange_order = ExchangeOrder::kFirstOrderHold;
  table("B2. straight ship, 3 h, first-order hold of every signal", foh, {1, 10, 100}, true);
  Scenario zall = ship(3, false);
  zall.exchange_order = ExchangeOrder::kZeroOrderHold;
  table("B3. straight ship, 3 h, zero-order hold of every signal", zall, {1, 10, 100}, true);
  const Result c = run(ship(1, true), 100);
  std::printf(
      "\nC. library loop, ship with turns and sway, 100 Hz: %.4g steps/s, %.4g us/step, "
      "%.0fx real time\n",
      c.steps / c.wall, 1e6 * c.wall / c.steps, 3600.0 / c.wall);
  return 0;
}
