// Scenario files: every shipped file loads; bad input is rejected with the file, line, key,
// value and accepted range in the message, and unknown keys are reported, never ignored.
#include <stdlib.h>  // mkdtemp

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "free_azimuth_ins/config/scenario_yaml.h"
#include "free_azimuth_ins/routes/track_file.h"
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
  return fai_test::scenarioErrorOf(kBase, find, replace);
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

// --- route type track_file: a recorded track read by loadTrackFile (track_file.h) ---
namespace {
namespace fs = std::filesystem;

// A fresh directory under the system's temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "test_scenario_yaml_XXXXXX").string();
    if (!mkdtemp(tmpl.data()))
      throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  // Writes `text` to the relative path `name` (creating directories); returns the full path.
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// duration 3: within every track these tests load (the shortest, tracks/t.csv, spans 3 s; a
// shorter track is an error, see RouteShorterThanTheScenario).
const char* kTrackBase = R"(name: track
duration: 3
route:
  type: track_file
  file: FILE
)";

// Loads kTrackBase with FILE replaced and `extra` route lines appended, from `source`.
Scenario loadTrack(const std::string& file, const std::string& extra = "",
                   const std::string& source = "track.yaml") {
  std::string text = kTrackBase;
  text.replace(text.find("FILE"), 4, file);
  return loadScenarioText(text + extra, source);
}
std::string trackError(const std::string& file, const std::string& extra = "",
                       const std::string& source = "track.yaml") {
  try {
    loadTrack(file, extra, source);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool notesHave(const Scenario& s, const std::string& part) {
  for (const std::string& n : s.notes)
    if (n.find(part) != std::string::npos)
      return true;
  return false;
}
std::string notesText(const Scenario& s) {
  std::string t;
  for (const std::string& n : s.notes)
    t += "  " + n + "\n";
  return t;
}

const std::string kFix = "test/fixtures/";
}  // namespace

TEST(ScenarioYamlTrack, ShippedHarbourScenarioLoadsTheTrack) {
  const std::string scen = "config/scenarios/harbour_track.yaml";
  const Scenario s = loadScenarioFile(scen);
  std::printf("notes:\n%s", notesText(s).c_str());
  ASSERT_EQ(s.route.kind, RouteConfig::Kind::kSamples);
  const SampledRouteSpec& S = s.route.samples;
  // ../../test/fixtures/harbour_track.csv from config/scenarios, shown normalised.
  EXPECT_EQ(S.source, kFix + "harbour_track.csv");
  EXPECT_EQ(S.smoothing_time, 10.0);
  EXPECT_NEAR(S.sway.roll_amplitude, 2.0 * kDeg, 1e-15);
  EXPECT_EQ(S.sway.pitch_period, 6.0);
  // Exactly what the track loader gives with the same options.
  TrackOptions opt;
  opt.smoothing_time = 10.0;
  opt.max_speed = 30.0;
  opt.sway = S.sway;
  const TrackLoadResult r = loadTrackFile(kFix + "harbour_track.csv", opt, s.earth);
  ASSERT_EQ(S.samples.size(), r.spec.samples.size());
  EXPECT_EQ(S.samples.size(), 1801u);
  for (size_t i = 0; i < S.samples.size(); ++i) {
    ASSERT_EQ(S.samples[i].t, r.spec.samples[i].t) << i;
    ASSERT_EQ(S.samples[i].lat, r.spec.samples[i].lat) << i;
    ASSERT_EQ(S.samples[i].lon, r.spec.samples[i].lon) << i;
    ASSERT_EQ(S.samples[i].heading, r.spec.samples[i].heading) << i;
  }
  // The notes: the resolved path, then every line of the loader's report, naming the file.
  ASSERT_EQ(s.notes.size(), r.report.size() + 1);
  EXPECT_EQ(s.notes[0],
            "route.file: ../../test/fixtures/harbour_track.csv -> " + kFix + "harbour_track.csv");
  for (size_t i = 0; i < r.report.size(); ++i)
    EXPECT_EQ(s.notes[i + 1], kFix + "harbour_track.csv: " + r.report[i]);
  EXPECT_TRUE(notesHave(s, "1801 samples from lines 3 to 1803")) << notesText(s);
  EXPECT_TRUE(notesHave(s, "shifted by that, to start at t = 0")) << notesText(s);
  // The route runs: the vehicle starts at the first sample's position, at rest.
  ClosedLoop loop(s);
  loop.step();
  const VehicleState v = makeRoute(s)->at(0.0);
  EXPECT_LT(v.speed, 0.5);
  // Scenarios of other route types carry no notes.
  EXPECT_TRUE(loadScenarioFile("config/scenarios/REFERENCE.yaml").notes.empty());
}

TEST(ScenarioYamlTrack, RelativePathResolvesAgainstTheScenarioDirectory) {
  const TempDir tmp;
  const std::string track_path = tmp.write(
      "tracks/t.csv", "time,lat,lon\n0,45,10\n1,45.00001,10\n2,45.00002,10\n3,45.00003,10\n");
  std::string text = kTrackBase;
  text.replace(text.find("FILE"), 4, "../tracks/t.csv");
  const std::string scen = tmp.write("scenarios/s.yaml", text);
  // The working directory is the repository: ../tracks/t.csv from here does not exist, so the
  // file found is the one beside the scenario's directory.
  ASSERT_FALSE(fs::exists("../tracks/t.csv"));
  const Scenario s = loadScenarioFile(scen);
  EXPECT_EQ(s.route.samples.source, track_path);  // tmp/scenarios/../tracks/t.csv, normalised
  ASSERT_EQ(s.route.samples.samples.size(), 4u);
  EXPECT_NEAR(s.route.samples.samples[3].lat, 45.00003 * kDeg, 1e-15);
  EXPECT_TRUE(notesHave(s, "route.file: ../tracks/t.csv -> " + track_path)) << notesText(s);
  // The same text loaded from memory resolves against the directory of its source name.
  EXPECT_EQ(loadTrack("../tracks/t.csv", "", scen).route.samples.source, track_path);
  // An absolute path is used as it is.
  EXPECT_EQ(loadTrack(track_path).route.samples.source, track_path);
  // Relative to the scenario's directory, not the working directory: a scenario elsewhere
  // does not find it, and the error says which path was tried.
  const std::string other = (tmp.path() / "elsewhere" / "s.yaml").string();
  EXPECT_TRUE(mentions(trackError("../tracks/t.csv", "", other),
                       {"route.file", "'../tracks/t.csv'",
                        (tmp.path() / "elsewhere" / ".." / "tracks" / "t.csv").string().c_str(),
                        "must be a readable file", "No such file"}));
  EXPECT_TRUE(
      mentions(trackError("no_such_track.csv"), {"track.yaml:5:9: route.file", "no_such_track"}));
  EXPECT_TRUE(mentions(trackError(tmp.path().string()), {"route.file", "it is a directory"}));
}

TEST(ScenarioYamlTrack, BadTrackFileErrorNamesTheTrackFileAndLine) {
  // A position jump at line 16 (not repairable), with the scenario's key and line first.
  const std::string jump = fs::absolute(kFix + "bad_jump.csv").string();
  EXPECT_TRUE(mentions(trackError(jump),
                       {"track.yaml:5:9: route.file: ", (jump + ":16").c_str(),
                        "columns 2, 3 (lat, lon)", "43.04550567", "above max_speed = 350 m/s"}));
  // The options reach the loader: a user's limit above the jump accepts it.
  EXPECT_NO_THROW(loadTrack(jump, "  max_speed: 6000\n"));
  // A duplicated time (line 15 of the fixture) with a different position.
  const std::string dup = fs::absolute(kFix + "bad_duplicate.csv").string();
  EXPECT_TRUE(mentions(trackError(dup),
                       {"route.file", (dup + ":15 column 1 (time)").c_str(), "duplicated"}));
  EXPECT_TRUE(mentions(trackError(dup, "  duplicates: drop\n"),
                       {(dup + ":15 column 1 (time)").c_str(), "25 m away"}));
  // A bad value in a track written here, named by file, line, column and value.
  const TempDir tmp;
  const std::string bad = tmp.write("bad.csv", "# a test\ntime,lat,lon\n0,45,10\n1,95,10\n");
  EXPECT_TRUE(mentions(trackError(bad),
                       {"route.file", (bad + ":4 column 2 (lat)").c_str(), "95", "[-90, 90]"}));
  // A gap, not allowed by default: the error says what allows it.
  const std::string gap = fs::absolute(kFix + "gap_track.txt").string();
  EXPECT_TRUE(
      mentions(trackError(gap), {(gap + ":33 column 1 (time)").c_str(), "1089.0", "gaps: allow"}));
  // A scenario file on disk: its own path and line come first.
  const std::string scen =
      tmp.write("s.yaml", "name: x\nduration: 20\nroute:\n  type: track_file\n  file: bad.csv\n");
  try {
    loadScenarioFile(scen);
    ADD_FAILURE() << "accepted a latitude of 95";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(
        e.what(), {(scen + ":5:9: route.file: ").c_str(), (bad + ":4 column 2 (lat)").c_str()}));
  }
}

TEST(ScenarioYamlTrack, BadOptionsNameTheKeyValueAndRange) {
  const std::string f = fs::absolute(kFix + "harbour_track.csv").string();
  // The options start at line 6 of the scenario text (kTrackBase has 5 lines).
  EXPECT_TRUE(mentions(trackError(f, "  duplicates: maybe\n"),
                       {"track.yaml:6", "route.duplicates", "'maybe'", "error, drop"}));
  EXPECT_TRUE(mentions(trackError(f, "  gaps: yes\n"),
                       {"track.yaml:6", "route.gaps", "'yes'", "error, allow"}));
  EXPECT_TRUE(mentions(trackError(f, "  max_gap: soon\n"),
                       {"track.yaml:6", "route.max_gap", "'soon'", "number"}));
  EXPECT_TRUE(
      mentions(trackError(f, "  max_gap: -2\n"), {"track.yaml:6", "route.max_gap", "-2", "> 0"}));
  EXPECT_TRUE(
      mentions(trackError(f, "  max_speed: 0\n"), {"track.yaml:6", "route.max_speed", "0", "> 0"}));
  EXPECT_TRUE(mentions(trackError(f, "  smoothing_time: -1\n"),
                       {"track.yaml:6", "route.smoothing_time", "-1", ">= 0"}));
  EXPECT_TRUE(mentions(trackError(f, "  duplicate_tolerance_m: -0.5\n"),
                       {"track.yaml:6", "route.duplicate_tolerance_m", "-0.5", ">= 0"}));
  EXPECT_TRUE(mentions(trackError(f, "  min_speed_for_heading: 0\n"),
                       {"track.yaml:6", "route.min_speed_for_heading", "0", "> 0"}));
  EXPECT_TRUE(mentions(trackError(f, "  sway: {roll_amplitude_deg: 50}\n"),
                       {"track.yaml:6", "route.sway.roll_amplitude_deg", "50", "[0, 45]"}));
  EXPECT_TRUE(mentions(trackError(f, "  smothing_time: 10\n"),
                       {"track.yaml:6", "route.smothing_time", "unknown key", "smoothing_time"}));
  // Keys of the other route types are not settings of this one.
  EXPECT_TRUE(mentions(trackError(f, "  legs: []\n"), {"route.legs", "unknown key"}));
  try {
    loadScenarioText("name: x\nduration: 20\nroute: {type: track_file}\n", "nofile.yaml");
    ADD_FAILURE() << "accepted a track_file route without a file";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(mentions(e.what(), {"nofile.yaml:3", "route.file", "(missing)", "required"}));
  }
  EXPECT_TRUE(mentions(trackError("[a, b]"), {"route.file", "a list", "text"}));
  EXPECT_TRUE(mentions(errorOf("type: legs", "type: track"),
                       {"route.type", "'track'", "legs, samples, track_file"}));
  // auto is the automatic gap (10 x the median step), as when absent.
  EXPECT_NO_THROW(loadTrack(f, "  max_gap: auto\n"));
}

TEST(ScenarioYamlTrack, NotesCarryTheLoadersRepairs) {
  // gap_track.txt: 1 Hz with one 60 s gap after line 32; gaps: allow bridges and reports it.
  const std::string gap = fs::absolute(kFix + "gap_track.txt").string();
  const Scenario s = loadTrack(gap, "  gaps: allow\n");
  std::printf("notes:\n%s", notesText(s).c_str());
  EXPECT_TRUE(notesHave(s, gap + ": gap of 60 s after line 32 bridged by the spline"))
      << notesText(s);
  EXPECT_TRUE(notesHave(s, "times start at 1000.0 s (line 3)")) << notesText(s);
  EXPECT_TRUE(notesHave(s, "heights 10 to 15.9 m read, not used")) << notesText(s);
  EXPECT_TRUE(notesHave(s, "smoothing_time 0: the spline passes through every sample"))
      << notesText(s);
  // A longer max_gap makes it no gap: no repair to report.
  const Scenario wide = loadTrack(gap, "  max_gap: 61\n");
  EXPECT_FALSE(notesHave(wide, "gap of")) << notesText(wide);
  // duplicates: drop with a tolerance that covers the 25 m: the dropped line is reported.
  const std::string dup = fs::absolute(kFix + "bad_duplicate.csv").string();
  const Scenario d = loadTrack(dup, "  duplicates: drop\n  duplicate_tolerance_m: 30\n");
  EXPECT_TRUE(notesHave(d, dup + ": dropped 1 duplicated sample (line 15)")) << notesText(d);
  // Smoothing on: no note that the noise is followed.
  const Scenario sm = loadTrack(gap, "  gaps: allow\n  smoothing_time: 5\n");
  EXPECT_FALSE(notesHave(sm, "smoothing_time 0")) << notesText(sm);
  EXPECT_EQ(sm.route.samples.smoothing_time, 5.0);
}
