// Shared scenario builders and tolerance helpers for the library's gtests (no roscore).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/config/scenario_yaml.h"
#include "free_azimuth_ins/loop/closed_loop.h"

namespace fai_test {

using namespace fai;
constexpr double kDeg = M_PI / 180.0;

inline LegSpec greatCircle(double duration) {
  LegSpec l;
  l.type = LegSpec::Type::kGreatCircle;
  l.duration = duration;
  return l;
}
inline LegSpec turn(double change_deg, double rate_deg_s) {
  LegSpec l;
  l.type = LegSpec::Type::kTurn;
  l.heading_change = change_deg * kDeg;
  l.rate = rate_deg_s * kDeg;
  return l;
}
inline LegSpec speedChange(double to_speed, double acceleration) {
  LegSpec l;
  l.type = LegSpec::Type::kSpeedChange;
  l.to_speed = to_speed;
  l.acceleration = acceleration;
  return l;
}

// Ship at 10 m/s from 45 N: runs, 90-degree turns at 0.5 deg/s, speed changes, roll sway.
inline Scenario shipWithTurns(double hours) {
  Scenario s;
  s.name = "ship_45N_turns";
  s.duration = hours * 3600.0;
  auto& L = s.route.legs;
  L.lat0 = 45 * kDeg;
  L.lon0 = 10 * kDeg;
  L.heading0 = 30 * kDeg;
  L.speed0 = 10.0;
  for (int i = 0; i < 12; ++i) {
    L.legs.push_back(greatCircle(3000));
    L.legs.push_back(turn(i % 2 ? -90 : 90, 0.5));
    L.legs.push_back(speedChange(i % 2 ? 10 : 6, 0.05));
  }
  L.sway.roll_amplitude = 3 * kDeg;
  L.sway.roll_period = 11;
  L.sway.pitch_amplitude = 1 * kDeg;
  return s;
}

// Straight ship at 10 m/s from 45 N, heading 30 deg (the configuration of model.md's checks).
inline Scenario straightShip(double hours) {
  Scenario s;
  s.name = "straight_ship";
  s.duration = hours * 3600.0;
  auto& L = s.route.legs;
  L.lat0 = 45 * kDeg;
  L.lon0 = 0;
  L.heading0 = 30 * kDeg;
  L.speed0 = 10.0;
  L.legs.push_back(greatCircle(1e6));
  return s;
}

// Aircraft at 250 m/s on a great circle from 50 N.
inline Scenario aircraftGreatCircle(double hours) {
  Scenario s;
  s.name = "aircraft_great_circle";
  s.duration = hours * 3600.0;
  auto& L = s.route.legs;
  L.lat0 = 50 * kDeg;
  L.lon0 = -5 * kDeg;
  L.heading0 = 60 * kDeg;
  L.speed0 = 250.0;
  L.legs.push_back(greatCircle(1e6));
  return s;
}

// Aircraft at 250 m/s from 80 N heading North: over the pole after 4448 s, then on southward
// (and, over 24 h, around the globe through both poles).
inline Scenario polarCrossing(double hours) {
  Scenario s;
  s.name = "polar_crossing";
  s.duration = hours * 3600.0;
  auto& L = s.route.legs;
  L.lat0 = 80 * kDeg;
  L.lon0 = 20 * kDeg;
  L.heading0 = 0.0;
  L.speed0 = 250.0;
  L.legs.push_back(greatCircle(1e6));
  return s;
}

struct RunResult {
  double max_pos = 0, max_tilt = 0, final_pos = 0, final_tilt = 0, max_az_err = 0;
  double max_pos_t = 0;
  int64_t invalid_steps = 0;
};

inline RunResult runLoop(const Scenario& s,
                         const std::function<void(const LoopSample&)>& each = {}) {
  ClosedLoop loop(s);
  RunResult r;
  const int64_t n = s.steps();
  for (int64_t k = 0; k <= n; ++k) {
    const LoopSample& x = loop.step();
    if (x.errors.position_error > r.max_pos) {
      r.max_pos = x.errors.position_error;
      r.max_pos_t = x.truth.t;
    }
    r.max_tilt = std::max(r.max_tilt, x.errors.tilt);
    r.max_az_err = std::max(r.max_az_err, std::fabs(x.errors.azimuth_error));
    r.final_pos = x.errors.position_error;
    r.final_tilt = x.errors.tilt;
    if (!x.nav.valid)
      ++r.invalid_steps;
    if (each)
      each(x);
  }
  return r;
}

// |a - b| <= tol for every component, with the components named on failure.
template <class A, class B>
::testing::AssertionResult vectorsNear(const A& a, const B& b, double tol) {
  for (int i = 0; i < a.size(); ++i) {
    if (!(std::fabs(a[i] - b[i]) <= tol))
      return ::testing::AssertionFailure()
             << "component " << i << ": " << a[i] << " vs " << b[i] << " (tolerance " << tol << ")";
  }
  return ::testing::AssertionSuccess();
}

template <class A, class B>
::testing::AssertionResult matricesNear(const A& a, const B& b, double tol) {
  const double d = (a - b).cwiseAbs().maxCoeff();
  if (d <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max difference " << d << " > " << tol << "\n"
                                       << a << "\nvs\n"
                                       << b;
}

// Loads the scenario text `base` with `replace` substituted for `find`; returns the loader's
// error text ("" if it loads).
inline std::string scenarioErrorOf(const std::string& base, const std::string& find,
                                   const std::string& replace) {
  std::string text = base;
  const size_t at = text.find(find);
  if (at == std::string::npos)
    return "test bug: '" + find + "' not in the base";
  text.replace(at, find.size(), replace);
  try {
    fai::loadScenarioText(text, "case.yaml");
  } catch (const fai::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace fai_test
