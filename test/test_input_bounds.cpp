// Inputs at the edge of what the package can do: values that would make one loop step take
// unbounded work (stiffness bounds, checked at load against the loop step), repeated YAML keys,
// routes shorter than the scenario, output intervals between loop steps, track files that are
// too large or not text, and file content quoted in messages (NUL and control bytes visible).
// Run from the repository root (test/fixtures/*).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/config/scenario_yaml.h"
#include "free_azimuth_ins/config/yaml_reader.h"
#include "free_azimuth_ins/routes/track_file.h"
#include "free_azimuth_ins/scheme/gyro_platform.h"
#include "free_azimuth_ins/scheme/pendulum_sensors.h"

using namespace fai;

namespace {

// A ship scenario; `extra` is appended at the top level, `scheme` inside scheme:.
std::string scenario(const std::string& top_extra, const std::string& scheme = "") {
  return "name: b\nduration: 100\n" + top_extra + (scheme.empty() ? "" : "scheme:\n" + scheme) +
         "route:\n  type: legs\n  start: {lat_deg: 45, lon_deg: 10, speed: 10}\n"
         "  legs:\n    - {type: great_circle, duration: 50}\n";
}

std::string errorOf(const std::string& text, const std::string& source = "b.yaml") {
  try {
    loadScenarioText(text, source);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

::testing::AssertionResult mentions(const std::string& msg,
                                    std::initializer_list<std::string> parts) {
  if (msg.empty())
    return ::testing::AssertionFailure() << "accepted (no error)";
  for (const std::string& p : parts)
    if (msg.find(p) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << msg << "' does not mention '" << p << "'";
  return ::testing::AssertionSuccess();
}

// The number that follows `after` in msg (NaN if none).
double numberAfter(const std::string& msg, const std::string& after) {
  const size_t at = msg.find(after);
  if (at == std::string::npos)
    return std::nan("");
  return std::strtod(msg.c_str() + at + after.size(), nullptr);
}

bool hasControlBytes(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7F)
      return true;
  return false;
}

}  // namespace

// --- 1. the work per loop step is bounded: stiff settings are rejected at load ---

TEST(InputBounds, StiffGimbalFrictionIsRejectedWithTheLargestValueThatWorks) {
  // Coulomb 1e3 N m over a 1e-3 rad/s scale: a rate of 1e6 1/s, 5e4 substeps at 100 Hz.
  const std::string stab = "  gyro:\n    stabilisation: {coulomb_friction: %}\n";
  auto with = [&](const std::string& v, const std::string& top = "") {
    std::string s = stab;
    s.replace(s.find('%'), 1, v);
    return errorOf(scenario(top, s));
  };
  const std::string msg = with("1000");
  EXPECT_TRUE(mentions(msg, {"b.yaml:", "scheme.gyro.stabilisation.coulomb_friction", "1000",
                             "too stiff", "loop_rate 100 Hz", "50001 RK4 substeps", "10000 allowed",
                             "raise loop_rate to at least 501 Hz"}));
  // The bound quoted is one that loads, and a little above it does not: it is the real limit
  // (the rate kp/H + sqrt(ki/H) = 15 1/s of the defaults takes the rest).
  const double max = numberAfter(msg, "coulomb_friction <= ");
  ASSERT_TRUE(std::isfinite(max)) << msg;
  EXPECT_NEAR(max, (2e5 - 15) * 1e-3, 1.0) << msg;  // 3 significant digits, rounded down
  EXPECT_EQ(with(formatValue(max)), "");
  EXPECT_NE(with(formatValue(max * 1.01)), "");
  // So does the loop rate it names, and the one below it does not.
  EXPECT_EQ(with("1000", "loop_rate: 501\n"), "");
  EXPECT_NE(with("1000", "loop_rate: 500\n"), "");
  // The user's example, 1e6 N m: 5e7 substeps a step (tens of seconds each) before; now named.
  EXPECT_TRUE(mentions(with("1e6"), {"coulomb_friction", "1e+06", "too stiff"}));
}

TEST(InputBounds, StiffStabilisationGainsAreRejected) {
  const std::string ki = errorOf(scenario("", "  gyro:\n    stabilisation: {ki: 1e12}\n"));
  EXPECT_TRUE(mentions(ki, {"scheme.gyro.stabilisation.ki", "1e+12", "too stiff", "ki <= "}));
  // sqrt(ki/H) may reach 2e5 - kp/H = 199990 1/s: ki <= 4.0e10 N m/(rad s) at H = 1.
  const double max_ki = numberAfter(ki, "ki <= ");
  EXPECT_GT(max_ki, 3.9e10);
  EXPECT_LE(max_ki, 199990.0 * 199990.0);
  EXPECT_EQ(
      errorOf(scenario("", "  gyro:\n    stabilisation: {ki: " + formatValue(max_ki) + "}\n")), "");
  EXPECT_TRUE(mentions(errorOf(scenario("", "  gyro:\n    stabilisation: {kp: 1e9}\n")),
                       {"scheme.gyro.stabilisation.kp", "too stiff"}));
  EXPECT_TRUE(
      mentions(errorOf(scenario("", "  gyro:\n    stabilisation: {viscous_friction: 1e9}\n")),
               {"scheme.gyro.stabilisation.viscous_friction", "too stiff"}));
  // A small H makes the same gains stiff: the message says H helps.
  EXPECT_TRUE(mentions(errorOf(scenario("", "  H: 1e-5\n")),
                       {"scheme.gyro.stabilisation.kp", "too stiff", "scheme.H"}));
  // Disabled stabilisation has no pick-off loop: its gains cost nothing.
  EXPECT_EQ(errorOf(scenario("", "  gyro:\n    stabilisation: {enabled: false, kp: 1e9}\n")), "");
}

TEST(InputBounds, ThePlantConstructorEnforcesTheSameBound) {
  GyroPlatformSpec g;
  g.stabilisation.coulomb_friction = 1e6;
  EXPECT_GT(g.substeps(0.01), kMaxGyroSubsteps);
  try {
    GyroPlatform p(g, Quaterniond::Identity(), 0.01);
    ADD_FAILURE() << "constructed a plant of " << g.substeps(0.01) << " substeps per step";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(e.what(), {"coulomb_friction", "too stiff"}));
  }
  g.stabilisation.coulomb_friction = 0.0;
  EXPECT_EQ(g.substeps(0.01), 1.0);  // the defaults at 100 Hz: one substep, as before
  EXPECT_NO_THROW(GyroPlatform(g, Quaterniond::Identity(), 0.01));
}

TEST(InputBounds, ShortPendulumPeriodIsRejectedWithTheShortestThatWorks) {
  const std::string p = "  pendulum: {dynamics: second_order, period: %}\n";
  auto with = [&](const std::string& v, const std::string& top = "") {
    std::string s = p;
    s.replace(s.find('%'), 1, v);
    return errorOf(scenario(top, s));
  };
  // The user's 1e-6 s at 100 Hz: 4e5 substeps per step.
  const std::string msg = with("1e-6");
  EXPECT_TRUE(mentions(msg, {"scheme.pendulum.period", "1e-06", "too short", "loop_rate 100 Hz",
                             "per loop step, above the 10000 allowed", "period >= 4",
                             "raise loop_rate to at least 4", "dynamics: equilibrium"}));
  // 40 substeps per period: 1e4 substeps of a 0.01 s step allow 4e-5 s (3 digits, up).
  const double min_period = numberAfter(msg, "period >= ");
  EXPECT_GE(min_period, 4e-5);
  EXPECT_LE(min_period, 4.01e-5);
  EXPECT_EQ(with(formatValue(min_period)), "");
  EXPECT_NE(with(formatValue(min_period * 0.99)), "");
  EXPECT_EQ(errorOf(scenario("", "  pendulum: {dynamics: equilibrium, period: 1e-6}\n")), "");
  // Overdamped: the fast mode wn (z + sqrt(z^2 - 1)) sets the substeps (RK4 would go unstable
  // at |lambda dt| > 2.78 otherwise): damping 10 needs 19.95 times as many.
  PendulumSensorsSpec s;
  s.dynamics = PendulumSensorsSpec::Dynamics::kSecondOrder;
  s.period = 0.01;
  s.damping = 0.7;
  EXPECT_EQ(s.substeps(0.01), 40.0);
  s.damping = 10.0;
  EXPECT_EQ(s.substeps(0.01), std::ceil(40.0 * (10.0 + std::sqrt(99.0))));
  s.period = 1e-6;
  EXPECT_THROW(PendulumSensors(s, 0.01), ConfigError);
}

// --- 2. a key given twice in one mapping is an error naming both lines ---

TEST(InputBounds, DuplicateKeysNameBothLines) {
  // Top level: lines 2 and 3 (the first used to win silently).
  EXPECT_TRUE(mentions(errorOf(scenario("duration: 200\n")),
                       {"b.yaml:3:1: duration", "duplicate key 'duration'",
                        "already given on line 2 (b.yaml:2:1)"}));
  // Nested, in a flow map.
  EXPECT_TRUE(mentions(errorOf(scenario("", "  gyro: {stabilisation: {kp: 5, kp: 6}}\n")),
                       {"b.yaml:4:", "scheme.gyro.stabilisation.kp", "duplicate key 'kp'",
                        "already given on line 4"}));
  // In a map inside a list.
  std::string legs = scenario("");
  legs.replace(legs.find("duration: 50}"), 13, "duration: 50, duration: 60}");
  EXPECT_TRUE(mentions(errorOf(legs), {"route.legs[0].duration", "duplicate key"}));
  // Equal keys in different maps are not duplicates.
  EXPECT_EQ(errorOf(scenario("", "  pendulum: {period: 2}\n  gyro: {stabilisation: {}}\n")), "");
}

// --- 3. a sampled or recorded route shorter than the scenario ---

TEST(InputBounds, RouteShorterThanTheScenarioIsAnErrorOrAReportedNote) {
  auto samples = [](const std::string& rows, const std::string& extra = "") {
    return "name: s\nduration: 100\nroute:\n  type: samples\n" + extra + "  samples:\n" + rows;
  };
  const std::string short_rows = "    - [0, 45, 10]\n    - [60, 45.01, 10]\n";
  EXPECT_TRUE(mentions(errorOf(samples(short_rows), "s.yaml"),
                       {"s.yaml:", "route.samples", "t = 0 to 60 s", "shorter than the scenario",
                        "the last 40 s", "route.past_end: extrapolate"}));
  EXPECT_TRUE(mentions(errorOf(samples("    - [5, 45, 10]\n    - [100, 45.01, 10]\n"), "s.yaml"),
                       {"route.samples", "the first 5 s"}));
  EXPECT_EQ(errorOf(samples(short_rows + "    - [100, 45.02, 10]\n")), "");
  // Asked for explicitly: loads, and says what it extrapolates.
  const Scenario s = loadScenarioText(samples(short_rows, "  past_end: extrapolate\n"), "s.yaml");
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_TRUE(mentions(s.notes[0], {"route.samples", "the last 40 s", "extrapolated"}));
  EXPECT_TRUE(mentions(errorOf(samples(short_rows, "  past_end: maybe\n")),
                       {"route.past_end", "'maybe'", "error, extrapolate"}));
  // A track file: the harbour fixture spans 1800 s.
  const std::string track = std::filesystem::absolute("test/fixtures/harbour_track.csv").string();
  const std::string t = "name: t\nduration: 1900\nroute:\n  type: track_file\n  file: " + track +
                        "\n  max_speed: 30\n";
  EXPECT_TRUE(mentions(errorOf(t, "t.yaml"), {"t.yaml:5:9: route.file", "t = 0 to 1800 s",
                                              "the last 100 s", "past_end"}));
  const Scenario tx = loadScenarioText(t + "  past_end: extrapolate\n", "t.yaml");
  EXPECT_TRUE(mentions(tx.notes.back(), {"route.file", "the last 100 s", "extrapolated"}));
  // Legs never end (after the last the vehicle keeps its great circle): no such key.
  EXPECT_TRUE(mentions(
      errorOf(scenario("").replace(scenario("").find("  legs:"), 0, "  past_end: extrapolate\n")),
      {"route.past_end", "unknown key"}));
}

// --- 4. output_interval a whole number of loop steps ---

TEST(InputBounds, OutputIntervalBetweenLoopStepsNamesTheNearest) {
  EXPECT_TRUE(mentions(errorOf(scenario("output_interval: 0.015\n")),
                       {"b.yaml:3:", "output_interval", "0.015", "whole number of loop steps",
                        "the nearest are 0.01 s and 0.02 s"}));
  EXPECT_TRUE(mentions(errorOf(scenario("loop_rate: 10\noutput_interval: 2.25\n")),
                       {"output_interval", "2.25", "the nearest are 2.2 s and 2.3 s"}));
  EXPECT_EQ(errorOf(scenario("output_interval: 0.02\n")), "");
  EXPECT_EQ(errorOf(scenario("loop_rate: 3\noutput_interval: 1\n")), "");  // 3 steps
}

// --- 5. track files: bounded reading, visible quoting ---

TEST(InputBounds, EndlessOrHugeTrackFilesStopAtTheLimits) {
  const EarthModel earth;
  TrackOptions opt;
  auto err = [&](const std::string& path) {
    try {
      loadTrackFile(path, opt, earth);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto t0 = std::chrono::steady_clock::now();
  // /dev/zero has no line end: the first line's length stops it after 4 kB.
  EXPECT_TRUE(mentions(err("/dev/zero"),
                       {"/dev/zero:1", "a line longer than 4096 bytes", "a track row holds"}));
  // Long lines allowed, the size limit (lowered to 1 MiB for the test) stops it.
  opt.max_line_bytes = size_t(1) << 30;
  opt.max_bytes = size_t(1) << 20;
  EXPECT_TRUE(
      mentions(err("/dev/zero"), {"/dev/zero", "larger than 1048576 bytes (1 MiB)", "the limit"}));
  opt.max_line_bytes = 4096;  // random bytes have a newline every 256 on average
  EXPECT_TRUE(mentions(err("/dev/urandom"), {"/dev/urandom", "larger than 1048576 bytes"}));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 10.0);  // a few MB read; generous for a loaded machine
  // The default limit, as named in REFERENCE.yaml.
  EXPECT_EQ(TrackOptions().max_bytes, size_t(128) << 20);
  // Text in memory obeys the same limits.
  opt.max_bytes = 20;
  try {
    parseTrackText(std::string(21, '0'), "mem", opt, earth);
    ADD_FAILURE() << "accepted 21 bytes over a limit of 20";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(e.what(), {"mem", "larger than 20 bytes"}));
  }
  // The scenario reader is bounded too.
  try {
    loadScenarioFile("/dev/zero");
    ADD_FAILURE() << "read /dev/zero as a scenario";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(e.what(), {"/dev/zero", "larger than 16777216 bytes"}));
  }
}

TEST(InputBounds, QuotedContentShowsNulAndControlBytes) {
  const EarthModel earth;
  auto err = [&](const std::string& text) {
    try {
      parseTrackText(text, "q.csv", TrackOptions(), earth);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // A NUL inside a number: the message goes on past it, the NUL shown as \0.
  const std::string nul = err(std::string("time,lat,lon\n0,45,10\n1,45\0x,10\n", 32));
  EXPECT_TRUE(mentions(nul, {"q.csv:3 column 2 (lat)", "\"45\\0x\"", "not a number"}));
  EXPECT_FALSE(hasControlBytes(nul)) << nul;
  // An escape sequence and a bell in a row: shown, not sent to the terminal.
  const std::string esc = err("time,lat,lon\n0,45,10\n1,\x1b[31m\x07,10\n");
  EXPECT_TRUE(mentions(esc, {"q.csv:3", "\\x1B[31m\\x07"}));
  EXPECT_FALSE(hasControlBytes(esc)) << esc;
  // Invalid UTF-8 shown as bytes; valid UTF-8 kept.
  EXPECT_EQ(visibleText("h\xC3\xB6he \xFF"), "h\xC3\xB6he \\xFF");
  EXPECT_EQ(visibleText(visibleText(std::string("a\0b\n", 4))), "a\\0b\\n");  // idempotent
  // Notes quote header names: visible too.
  const TrackLoadResult r = parseTrackText("time,lat,lon,x\x1b\n0,45,10,1\n1,45.00001,10,1\n",
                                           "q.csv", TrackOptions(), earth);
  bool found = false;
  for (const std::string& line : r.report) {
    EXPECT_FALSE(hasControlBytes(line)) << line;
    found |= line.find("\"x\\x1B\"") != std::string::npos;
  }
  EXPECT_TRUE(found);
  // A scenario value with a NUL (a YAML "\0" escape) is quoted visibly as well.
  // (it used to read as 1: strtod stopped at the NUL and took it for the end).
  EXPECT_TRUE(mentions(errorOf(scenario("loop_rate: \"1\\0x\"\n")), {"loop_rate", "'1\\0x'"}));
  EXPECT_TRUE(mentions(errorOf(scenario("loop_rate: \"100\\0\"\n")), {"loop_rate", "'100\\0'"}));
  std::string row =
      "name: s\nduration: 1\nroute:\n  type: samples\n  samples:\n"
      "    - [0, 45, 10]\n    - [\"1\\0\", 45, 10]\n";
  EXPECT_TRUE(mentions(errorOf(row), {"route.samples[1][0]", "'1\\0'", "number"}));
}
