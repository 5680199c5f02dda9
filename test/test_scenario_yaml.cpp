// Scenario files: every shipped file loads; bad input is rejected with the file, line, key,
// value and accepted range in the message, and unknown keys are reported, never ignored.
#include <filesystem>

#include "free_azimuth_ins/scenario_yaml.h"
#include "test_helpers.h"

using namespace fai_test;

namespace {
const char* kBase = R"(
name: t
duration: 100
route:
  type: legs
  start: {lat_deg: 45, lon_deg: 10, heading_deg: 30, speed: 10}
  legs:
    - {type: great_circle, duration: 50}
)";

// Loads kBase with `replace` substituted for `find`; returns the error text ("" if none).
std::string errorOf(const std::string& find, const std::string& replace) {
  std::string text = kBase;
  const size_t at = text.find(find);
  if (at == std::string::npos)
    return "test bug: '" + find + "' not in the base";
  text.replace(at, find.size(), replace);
  try {
    loadScenarioText(text, "case.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

::testing::AssertionResult mentions(const std::string& msg,
                                    std::initializer_list<const char*> parts) {
  if (msg.empty())
    return ::testing::AssertionFailure() << "accepted (no error)";
  for (const char* p : parts)
    if (msg.find(p) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << msg << "' does not mention '" << p << "'";
  return ::testing::AssertionSuccess();
}
}  // namespace

TEST(ScenarioYaml, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("config/scenarios")) {
    if (e.path().extension() != ".yaml")
      continue;
    ++n;
    EXPECT_NO_THROW({
      const Scenario s = loadScenarioFile(e.path().string());
      EXPECT_FALSE(s.name.empty());
      ClosedLoop loop(s);  // and builds
      loop.step();
    }) << e.path();
  }
  EXPECT_GE(n, 2);
}

TEST(ScenarioYaml, ReferenceFileValuesArrive) {
  const Scenario s = loadScenarioFile("config/scenarios/REFERENCE.yaml");
  EXPECT_EQ(s.route.legs.legs.size(), 4u);
  EXPECT_NEAR(s.route.legs.lat0, 45 * kDeg, 1e-15);
  EXPECT_NEAR(s.route.legs.legs[1].rate, 0.5 * kDeg, 1e-15);
  EXPECT_NEAR(s.route.legs.sway.roll_amplitude, 3 * kDeg, 1e-15);
  EXPECT_TRUE(std::isnan(s.k));  // auto: tuned (2.48)
  EXPECT_NEAR(s.gain(), 1.0 * 9.81 / 6371000.0, 1e-20);
  EXPECT_EQ(s.nav_form, NavForm::kDirectionCosine);
  EXPECT_EQ(s.initial.moments, InitialConditions::Moments::kGeneral);
}

TEST(ScenarioYaml, UnknownKeysAreReportedWithTheirLine) {
  EXPECT_TRUE(mentions(errorOf("duration: 100", "duration: 100\ndurration: 5"),
                       {"case.yaml:4", "durration", "unknown key"}));
  EXPECT_TRUE(
      mentions(errorOf("{type: great_circle, duration: 50}", "{type: great_circle, duraton: 50}"),
               {"route.legs[0].duraton", "unknown"}));
  EXPECT_TRUE(mentions(errorOf("speed: 10}", "speed: 10, sped: 3}"), {"route.start.sped"}));
}

TEST(ScenarioYaml, BadValuesNameFieldValueAndRange) {
  EXPECT_TRUE(mentions(errorOf("duration: 100", "duration: 100\nearth: {R: -5}"),
                       {"earth.R", "-5", "> 0"}));
  EXPECT_TRUE(mentions(errorOf("duration: 100", "duration: 100\nscheme: {H: 0}"),
                       {"scheme.H", "0", "> 0"}));
  EXPECT_TRUE(mentions(errorOf("duration: 100", "duration: 100\nscheme: {k: -1e-6}"),
                       {"case.yaml:4", "scheme.k", "-1e-06", "> 0"}));  // a gain of the wrong sign
  EXPECT_TRUE(mentions(errorOf("lat_deg: 45", "lat_deg: .nan"), {"route.start.lat_deg", "finite"}));
  EXPECT_TRUE(mentions(errorOf("lat_deg: 45", "lat_deg: .inf"), {"route.start.lat_deg", "finite"}));
  EXPECT_TRUE(mentions(errorOf("lat_deg: 45", "lat_deg: north"),
                       {"case.yaml:6", "route.start.lat_deg", "'north'", "number"}));
  EXPECT_TRUE(mentions(errorOf("lat_deg: 45", "lat_deg: 95"),
                       {"case.yaml:6", "route.start.lat_deg", "95", "[-90, 90]"}));
  EXPECT_TRUE(mentions(errorOf("duration: 100", "duration: 100.005"),
                       {"duration", "whole number of loop steps"}));
  EXPECT_TRUE(mentions(errorOf("    - {type: great_circle, duration: 50}", "    []"),
                       {"route.legs", "at least one leg"}));
  EXPECT_TRUE(mentions(errorOf("type: legs", "type: lines"), {"route.type", "'lines'", "legs"}));
  EXPECT_TRUE(
      mentions(errorOf("duration: 100", "duration: 100\nscheme: {pendulum: {model: exakt}}"),
               {"scheme.pendulum.model", "small_angle, exact"}));
  EXPECT_TRUE(mentions(errorOf("duration: 100", ""), {"duration", "required"}));
}

TEST(ScenarioYaml, SamplesOutOfOrderOrDuplicated) {
  const std::string samples =
      "route:\n  type: samples\n  samples:\n    - [0, 45, 10]\n    - [60, 45.01, 10]\n";
  auto load = [&](const std::string& rows) -> std::string {
    try {
      loadScenarioText("name: s\nduration: 100\n" + samples + rows, "s.yaml");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(load("    - [120, 45.02, 10]\n"), "");
  EXPECT_TRUE(mentions(load("    - [60, 45.02, 10]\n"), {"samples[2].t", "60", "duplicated"}));
  EXPECT_TRUE(mentions(load("    - [30, 45.02, 10]\n"), {"samples[2].t", "30"}));
  EXPECT_TRUE(mentions(load("    - [120, 45.02]\n"), {"samples[2]", "[t, lat_deg, lon_deg]"}));
  EXPECT_TRUE(mentions(load("    - [120, x, 10]\n"), {"samples[2][1]", "'x'"}));
}

TEST(ScenarioYaml, SyntaxErrorsAndMissingFilesAreClear) {
  try {
    loadScenarioText("name: [unclosed\nduration: 5\n", "broken.yaml");
    ADD_FAILURE() << "accepted broken YAML";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(e.what(), {"broken.yaml:", "not valid YAML"}));
  }
  try {
    loadScenarioFile("/nonexistent/scenario.yaml");
    ADD_FAILURE() << "accepted a missing file";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(e.what(), {"/nonexistent/scenario.yaml", "cannot be opened"}));
  }
}
