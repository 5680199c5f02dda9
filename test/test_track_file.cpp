// Track files (recorded time, lat, lon [, height] [, heading]) read into sampled routes: format
// variants, every rejected input naming file:line, column and value, the explicit repairs, and
// the harbour fixture's smoothed route against the noiseless track it was made from.
// Run from the repository root (the fixtures are test/fixtures/*, see
// scripts/make_track_fixture.py).
#include "free_azimuth_ins/routes/track_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "free_azimuth_ins/config/config_error.h"

using namespace fai;

namespace {

constexpr double kDeg = M_PI / 180.0;
const EarthModel kEarth;
const std::string kFixtures = "test/fixtures/";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The ConfigError message of f, or a marker that none was thrown.
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError thrown)";
}

TrackLoadResult parse(const std::string& text, const TrackOptions& opt = TrackOptions()) {
  return parseTrackText(text, "mem.csv", opt, kEarth);
}
std::string parseError(const std::string& text, const TrackOptions& opt = TrackOptions()) {
  return errorOf([&] { parse(text, opt); });
}

bool sameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}
// First difference between two specs, bit for bit ("" if none).
std::string specDifference(const SampledRouteSpec& a, const SampledRouteSpec& b) {
  if (a.samples.size() != b.samples.size())
    return std::to_string(a.samples.size()) + " vs " + std::to_string(b.samples.size()) +
           " samples";
  for (size_t i = 0; i < a.samples.size(); ++i) {
    const RouteSample &p = a.samples[i], &q = b.samples[i];
    if (!sameDouble(p.t, q.t) || !sameDouble(p.lat, q.lat) || !sameDouble(p.lon, q.lon) ||
        !sameDouble(p.heading, q.heading))
      return "sample " + std::to_string(i) + " differs";
  }
  if (a.source != b.source || a.smoothing_time != b.smoothing_time)
    return "source or smoothing_time differ";
  return "";
}

bool reportHas(const TrackLoadResult& r, const std::string& part) {
  for (const std::string& line : r.report)
    if (line.find(part) != std::string::npos)
      return true;
  return false;
}
std::string reportText(const TrackLoadResult& r) {
  std::string s;
  for (const std::string& line : r.report)
    s += "  " + line + "\n";
  return s;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size())
    s.replace(p, from.size(), to);
  return s;
}

// Great-circle RMS and worst distance between a route and reference samples at their times,
// over the samples for which `use` holds.
void trackError(const Route& route, const SampledRouteSpec& ref,
                const std::function<bool(double)>& use, double* rms, double* worst) {
  double sum = 0.0;
  int n = 0;
  *worst = 0.0;
  for (const RouteSample& s : ref.samples) {
    if (!use(s.t))
      continue;
    const double d = greatCircleDistance(route.at(s.t).n_E, upFromLatLon(s.lat, s.lon), kEarth.R);
    sum += d * d;
    ++n;
    *worst = std::max(*worst, d);
  }
  *rms = std::sqrt(sum / n);
}

}  // namespace

TEST(TrackFile, FixturesAreWhatTheScriptWrites) {
  if (access("/usr/bin/python3", X_OK) != 0)
    GTEST_SKIP() << "/usr/bin/python3 not available";
  char dir[] = "/tmp/track_fixture_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string cmd =
      std::string("/usr/bin/python3 scripts/make_track_fixture.py --out ") + dir;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"harbour_track.csv", "harbour_track_truth.csv", "bad_duplicate.csv",
                        "bad_jump.csv", "gap_track.txt"}) {
    const std::string fresh = readFile(std::string(dir) + "/" + f);
    EXPECT_FALSE(fresh.empty()) << f;
    EXPECT_TRUE(fresh == readFile(kFixtures + f))
        << kFixtures << f << " differs from what the script writes: rerun it";
  }
  std::filesystem::remove_all(dir);
}

TEST(TrackFile, HarbourRouteFollowsTheNoiselessTrack) {
  TrackOptions opt;
  opt.smoothing_time = 10.0;
  const std::string path = kFixtures + "harbour_track.csv";
  const TrackLoadResult r = loadTrackFile(path, opt, kEarth);
  std::printf("report:\n%s", reportText(r).c_str());
  ASSERT_EQ(r.spec.samples.size(), 1801u);
  EXPECT_EQ(r.spec.source, path);  // SampledRoute's own errors name the file
  EXPECT_EQ(r.spec.smoothing_time, 10.0);
  EXPECT_EQ(r.time_offset, 1714557600.0);
  EXPECT_EQ(r.spec.samples.back().t, 1800.0);
  EXPECT_TRUE(r.has_height);
  EXPECT_TRUE(r.has_heading);
  EXPECT_EQ(r.dropped_duplicates, 0);
  EXPECT_TRUE(r.gaps.empty());
  // Heights are 14 m +- 3 m (1 sigma): over 1801 samples the extremes fall near 4 and 24 m.
  EXPECT_GT(r.min_height, 0.0);
  EXPECT_LT(r.max_height, 30.0);
  EXPECT_TRUE(reportHas(r, "not used: the scheme runs on the sphere S"));
  EXPECT_NEAR(r.spec.samples[0].heading, 160.12 * kDeg, 1e-15);  // first row's heading
  EXPECT_EQ(r.sample_lines.front(), 3);

  const TrackLoadResult truth =
      loadTrackFile(kFixtures + "harbour_track_truth.csv", TrackOptions(), kEarth);
  ASSERT_EQ(truth.spec.samples.size(), r.spec.samples.size());
  EXPECT_EQ(truth.time_offset, r.time_offset);

  // The samples themselves: 2 m white noise on East and North gives 2 sqrt(2) = 2.83 m RMS.
  double raw_sum = 0.0;
  for (size_t i = 0; i < r.spec.samples.size(); ++i) {
    const RouteSample &a = r.spec.samples[i], &b = truth.spec.samples[i];
    const double d =
        greatCircleDistance(upFromLatLon(a.lat, a.lon), upFromLatLon(b.lat, b.lon), kEarth.R);
    raw_sum += d * d;
  }
  const double raw_rms = std::sqrt(raw_sum / r.spec.samples.size());

  const SampledRoute smoothed(r.spec, kEarth);
  SampledRouteSpec interp_spec = r.spec;
  interp_spec.smoothing_time = 0.0;
  const SampledRoute interpolated(interp_spec, kEarth);
  const auto all = [](double) { return true; };
  // Steady motion (rest, straights at 8 m/s), at least 30 s from the ends of the run-up and the
  // turns (script: run-up 60-180 s, turns 300-380, 800-947.5, 1400-1500 s).
  const auto steady = [](double t) {
    return (t >= 10 && t <= 30) || (t >= 210 && t <= 270) || (t >= 410 && t <= 770) ||
           (t >= 980 && t <= 1370) || (t >= 1530 && t <= 1770);
  };
  double rms, worst, rms0, worst0, rms_steady, worst_steady;
  trackError(smoothed, truth.spec, all, &rms, &worst);
  trackError(interpolated, truth.spec, all, &rms0, &worst0);
  trackError(smoothed, truth.spec, steady, &rms_steady, &worst_steady);
  // Speed on the straight at 8 m/s between the run-up (ends 180 s) and the first turn (300 s).
  double speed_err = 0.0;
  for (double t = 210.0; t <= 270.0; t += 0.5)
    speed_err = std::max(speed_err, std::fabs(smoothed.at(t).speed - 8.0));
  std::printf(
      "harbour: sample noise RMS %.3f m; interpolating route RMS %.3f m; smoothed (10 s) route "
      "RMS %.3f m, worst %.3f m, in steady motion RMS %.3f m; speed on the straight within "
      "%.3f m/s of 8\n",
      raw_rms, rms0, rms, worst, rms_steady, speed_err);
  // 1801 samples: the noise's RMS is within ~2% of 2.83 m; 10% checks it is there at all.
  EXPECT_NEAR(raw_rms, 2.0 * std::sqrt(2.0), 0.28);
  // The interpolating spline keeps the noise: this is what the smoothing must beat.
  EXPECT_NEAR(rms0, raw_rms, 1e-6);
  // Noise: the smoother's equivalent kernel G (transfer 1 / (1 + T^4 w^4), T = 10 s) passes a
  // fraction h int G^2 = 3 h / (8 sqrt(2) T) = 0.0265 of white noise's variance (h = 1 s), so
  // 2.83 m becomes 0.46 m in steady motion; 0.65 m allows the ~10% scatter of an estimate from
  // ~70 independent kernel widths and some leakage of the turns' bias.
  EXPECT_LT(rms_steady, 0.65);
  // Bias: the turns' rate ramps step the jerk by v * rate / 10 s = 0.014 m/s^3; the smoother
  // answers a step s in y''' with an error of up to s T^3 / (2 sqrt(2)) = 4.9 m, partly cancelled
  // by the ramp's opposite step 10 s later (about 2.7 m). Overall the RMS stays below half the
  // 2 m noise, and no point is further off than 3.5 m.
  EXPECT_LT(rms, 1.0);
  EXPECT_LT(worst, 3.5);
  // Velocity noise of the 10 s smoother is ~0.02 m/s per axis; 0.15 m/s flags a bias.
  EXPECT_LT(speed_err, 0.15);
}

TEST(TrackFile, FormatVariantsGiveIdenticalSpecs) {
  const std::string base = readFile(kFixtures + "harbour_track.csv");
  ASSERT_FALSE(base.empty());
  const TrackLoadResult ref = parse(base);
  const size_t header_end = base.find("time,lat,lon,height,heading\n");
  ASSERT_NE(header_end, std::string::npos);
  const std::string headerless = base.substr(0, header_end) + base.substr(header_end + 28);

  std::string decorated;  // comments, blank lines, trailing separators, blanks around fields
  {
    std::istringstream in(base);
    int k = 0;
    for (std::string line; std::getline(in, line); ++k) {
      if (k % 7 == 3)
        decorated += "\n   \n# a comment line, 1,2,3\n";
      if (k > 1 && k % 5 == 0)
        line = " " + replaceAll(line, ",", " , ") + ",, # trailing comment";
      decorated += line + "\n";
    }
  }
  // Columns reordered and renamed through the header (aliases, any case); an extra column.
  std::string reordered = "# reordered\nLatitude,COURSE,Time_S,alt,Lon_Deg,speed\n";
  {
    std::istringstream in(base);
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::istringstream fs(line);
      for (std::string x; std::getline(fs, x, ',');)
        f.push_back(x);
      reordered += f[1] + "," + f[4] + "," + f[0] + "," + f[3] + "," + f[2] + ",fast\n";
    }
  }
  const std::pair<const char*, std::string> variants[] = {
      {"whitespace", replaceAll(base, ",", " ")},
      {"tabs", replaceAll(base, ",", "\t")},
      {"headerless", headerless},
      {"headerless whitespace", replaceAll(headerless, ",", "  ")},
      {"CRLF", replaceAll(base, "\n", "\r\n")},
      {"no final newline", base.substr(0, base.size() - 1)},
      {"byte order mark", "\xEF\xBB\xBF" + base},
      {"comments and blanks", decorated},
      {"reordered header", reordered},
  };
  for (const auto& v : variants) {
    const TrackLoadResult r = parse(v.second);
    EXPECT_EQ(specDifference(r.spec, ref.spec), "") << v.first;
    EXPECT_EQ(r.min_height, ref.min_height) << v.first;
    EXPECT_EQ(r.max_height, ref.max_height) << v.first;
  }
  const TrackLoadResult re = parse(reordered);
  EXPECT_TRUE(reportHas(re, "\"speed\"")) << reportText(re);  // the unknown column is reported
  EXPECT_NE(specDifference(parse(replaceAll(base, "160.12", "160.13")).spec, ref.spec), "")
      << "the comparison must see a changed value";
}

TEST(TrackFile, BadFixturesNameFileLineColumnAndValue) {
  const std::string dup = kFixtures + "bad_duplicate.csv";
  std::string e = errorOf([&] { loadTrackFile(dup, TrackOptions(), kEarth); });
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find(dup + ":15 column 1 (time): 10.0"), std::string::npos) << e;
  EXPECT_NE(e.find("line 14"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicated"), std::string::npos) << e;
  // Drop mode does not rescue samples that disagree (25 m apart, tolerance 1 m).
  TrackOptions drop;
  drop.duplicates = TrackOptions::Duplicates::kDrop;
  e = errorOf([&] { loadTrackFile(dup, drop, kEarth); });
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find(dup + ":15 column 1 (time): 10.0"), std::string::npos) << e;
  EXPECT_NE(e.find(" 25 m away"), std::string::npos) << e;
  drop.duplicate_tolerance_m = 30.0;  // a looser tolerance accepts them: the check is real
  EXPECT_EQ(loadTrackFile(dup, drop, kEarth).dropped_duplicates, 1);

  const std::string jump = kFixtures + "bad_jump.csv";
  TrackOptions lenient;  // every repair on: a jump is still an error
  lenient.duplicates = TrackOptions::Duplicates::kDrop;
  lenient.allow_gaps = true;
  for (const TrackOptions& o : {TrackOptions(), lenient}) {
    e = errorOf([&] { loadTrackFile(jump, o, kEarth); });
    EXPECT_NE(e.find(jump + ":16 columns 2, 3 (lat, lon): 43.04550567, 5.00000000"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("from line 15"), std::string::npos) << e;
    EXPECT_NE(e.find("implies 5005 m/s"), std::string::npos) << e;  // 5 km + 5 m in 1 s
  }
  std::printf("%s\n", e.c_str());
  TrackOptions fast;
  fast.max_speed = 6000.0;  // the user's limit is what is checked
  EXPECT_NO_THROW(loadTrackFile(jump, fast, kEarth));

  const std::string gap = kFixtures + "gap_track.txt";
  e = errorOf([&] { loadTrackFile(gap, TrackOptions(), kEarth); });
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find(gap + ":33 column 1 (time): 1089.0"), std::string::npos) << e;
  EXPECT_NE(e.find("step of 60 s after line 32"), std::string::npos) << e;
  EXPECT_NE(e.find("10 x the median step 1 s"), std::string::npos) << e;
  TrackOptions wide;
  wide.max_gap = 61.0;
  EXPECT_TRUE(loadTrackFile(gap, wide, kEarth).gaps.empty());
}

TEST(TrackFile, GapAllowedIsReportedAndHeightsRead) {
  TrackOptions opt;
  opt.allow_gaps = true;
  const TrackLoadResult r = loadTrackFile(kFixtures + "gap_track.txt", opt, kEarth);
  std::printf("report:\n%s", reportText(r).c_str());
  ASSERT_EQ(r.gaps.size(), 1u);
  EXPECT_EQ(r.gaps[0].first, 29.0);  // times shifted by the first, 1000 s
  EXPECT_EQ(r.gaps[0].second, 89.0);
  EXPECT_EQ(r.time_offset, 1000.0);
  EXPECT_TRUE(reportHas(r, "gap of 60 s after line 32 bridged by the spline")) << reportText(r);
  EXPECT_TRUE(reportHas(r, "times start at 1000.0 s (line 3)")) << reportText(r);
  // Four columns without a header: time, lat, lon, height (10.0 to 15.9 m in the fixture).
  EXPECT_TRUE(r.has_height);
  EXPECT_FALSE(r.has_heading);
  EXPECT_EQ(r.min_height, 10.0);
  EXPECT_EQ(r.max_height, 15.9);
  EXPECT_TRUE(reportHas(r, "heights 10 to 15.9 m read, not used")) << reportText(r);
  EXPECT_TRUE(std::isnan(r.spec.samples[0].heading));
  EXPECT_NO_THROW(SampledRoute(r.spec, kEarth));
}

TEST(TrackFile, MalformedInputsNameLineColumnAndValue) {
  const std::string h = "# test\ntime,lat,lon\n";  // data from line 3
  struct Case {
    const char* what;
    std::string text;
    std::vector<std::string> parts;  // each must appear in the message
  };
  const Case cases[] = {
      {"non-numeric", h + "0,45,10\n1,4x5,10\n", {"mem.csv:4 column 2 (lat): \"4x5\"", "number"}},
      {"empty field", h + "0,45,10\n1,,10\n", {"mem.csv:4 column 2 (lat): \"\"", "number"}},
      {"NaN", h + "0,45,10\n1,45,nan\n", {"mem.csv:4 column 3 (lon): nan", "finite"}},
      {"inf", h + "0,45,10\n1,45,10\n2,-inf,10\n", {"mem.csv:5 column 2 (lat): -inf", "finite"}},
      {"overflow", h + "0,45,10\n1e999,45,10\n", {"mem.csv:4 column 1 (time): 1e999", "finite"}},
      {"latitude", h + "0,45,10\n1,90.5,10\n", {"mem.csv:4 column 2 (lat): 90.5", "[-90, 90]"}},
      {"longitude", h + "0,45,10\n1,45,400\n", {"mem.csv:4 column 3 (lon): 400", "[-360, 360]"}},
      {"too many columns", h + "0,45,10\n1,45,10,7\n", {"mem.csv:4: 4 columns", "3 comma"}},
      {"too few columns", "0 45 10 3\n1 45 10\n", {"mem.csv:2: 3 columns", "4 whitespace"}},
      {"headerless count", "0,45\n1,45\n", {"mem.csv:1: 2 comma", "3 to 5"}},
      {"mixed separators", "0,45,10\n1 45 10\n", {"mem.csv:2: 1 columns", "comma-separated"}},
      {"out of order",
       h + "0,45,10\n2,45,10\n1,45,10\n",
       {"mem.csv:5 column 1 (time): 1", "before line 4's time 2", "out of order"}},
      {"duplicate",
       h + "0,45,10\n1,45,10\n1,45,10\n",
       {"mem.csv:5 column 1 (time): 1", "equal to line 4's time 1", "duplicates: drop"}},
      {"one sample", h + "0,45,10\n", {"mem.csv: 1 sample", "at least 2"}},
      {"empty", "# nothing\n\n", {"mem.csv: 0 samples", "at least 2"}},
      {"no lon column", "time,lat,long\n0,45,10\n", {"mem.csv:1 (header)", "no lon column"}},
      {"twice lat", "t,lat,latitude,lon\n", {"mem.csv:1 column 3: \"latitude\"", "second lat"}},
      {"mixed header", "time,45,10\n", {"mem.csv:1: \"time,45,10\"", "mixes names and numbers"}},
      {"semicolons", "0;45;10\n", {"mem.csv:1 (header): \"0;45;10\"", "names none of"}},
  };
  for (const Case& c : cases) {
    const std::string e = parseError(c.text);
    for (const std::string& p : c.parts)
      EXPECT_NE(e.find(p), std::string::npos) << c.what << ": \"" << p << "\" not in: " << e;
  }
  std::printf("e.g. %s\n", parseError(cases[0].text).c_str());

  TrackOptions bad;
  bad.max_speed = 0.0;
  EXPECT_NE(parseError(h + "0,45,10\n1,45,10\n", bad).find("track.max_speed: 0"),
            std::string::npos);
  bad = TrackOptions();
  bad.max_gap = -1.0;
  EXPECT_NE(parseError(h + "0,45,10\n1,45,10\n", bad).find("track.max_gap: -1"), std::string::npos);
  const std::string missing = kFixtures + "no_such_track.csv";
  const std::string e = errorOf([&] { loadTrackFile(missing, TrackOptions(), kEarth); });
  EXPECT_NE(e.find(missing), std::string::npos) << e;
  EXPECT_NE(e.find("No such file"), std::string::npos) << e;
  const std::string d = errorOf([&] { loadTrackFile("test/fixtures", TrackOptions(), kEarth); });
  EXPECT_NE(d.find("test/fixtures is invalid (must be a readable file (it is a directory"),
            std::string::npos)
      << d;
}

TEST(TrackFile, DropDuplicatesReportsWhatItDropped) {
  // 0.5 m apart in latitude: within the 1 m tolerance. Lines: 5, 6 repeat line 4; 9 repeats 8.
  const double dlat = 0.5 / kEarth.R / kDeg;
  char moved[64];
  std::snprintf(moved, sizeof moved, "%.10f", 45.0 + dlat);
  const std::string text = std::string("# test\ntime,lat,lon\n0,45,10\n1,45,10\n1,") + moved +
                           ",10\n1,45,10\n2,45.0001,10\n3,45.0002,10\n3,45.0002,10\n4,45.0003,10\n";
  EXPECT_NE(parseError(text).find("mem.csv:5 column 1 (time)"), std::string::npos);
  TrackOptions drop;
  drop.duplicates = TrackOptions::Duplicates::kDrop;
  const TrackLoadResult r = parse(text, drop);
  std::printf("report:\n%s", reportText(r).c_str());
  EXPECT_EQ(r.dropped_duplicates, 3);
  EXPECT_TRUE(reportHas(r, "dropped 3 duplicated samples (lines 5, 6, 9)")) << reportText(r);
  ASSERT_EQ(r.spec.samples.size(), 5u);
  EXPECT_EQ(r.sample_lines, (std::vector<int>{3, 4, 7, 8, 10}));
  EXPECT_EQ(r.spec.samples[1].lat, 45.0 * kDeg);  // the first of the run is kept
  drop.duplicate_tolerance_m = 0.4;               // now line 5 is 0.5 m off: an error
  EXPECT_NE(parseError(text, drop).find("mem.csv:5 column 1 (time): 1"), std::string::npos);
}

TEST(TrackFile, DatelineCrossingIsNotAJump) {
  // At the equator 0.0001 deg of longitude is 11.1 m: an 11 m/s track, not a 40000 km jump.
  for (const char* text : {"0,0,179.9998\n1,0,179.9999\n2,0,-180\n3,0,-179.9999\n4,0,-179.9998\n",
                           "0,0,359.9998\n1,0,359.9999\n2,0,0\n3,0,0.0001\n4,0,0.0002\n"}) {
    const TrackLoadResult r = parse(text);
    const SampledRoute route(r.spec, kEarth);
    const double v = route.at(1.5).speed, expected = 0.0001 * kDeg * kEarth.R;
    std::printf("dateline: speed at the crossing %.6f m/s (expected %.6f)\n", v, expected);
    // Uniform motion: the interpolating spline reproduces it to rounding of the inputs.
    EXPECT_NEAR(v, expected, 1e-3);
  }
  // Straight across, as in the brief: 0.0002 deg at 10 N in 1 s is 21.9 m/s.
  EXPECT_NO_THROW(parse("0,10,179.9999\n1,10,-179.9999\n"));
  // A real jump of 1 deg (111 km in 1 s) is still caught.
  EXPECT_NE(parseError("0,0,10\n1,0,11\n").find("mem.csv:2 columns 2, 3 (lat, lon): 0, 11"),
            std::string::npos);
}

TEST(TrackFile, AbsoluteTimesShiftWithoutLosingPrecision) {
  std::string hz1, hz10;
  for (int i = 0; i < 50; ++i) {
    char line[80];
    std::snprintf(line, sizeof line, "%d,45.0,%.7f\n", 1300000000 + i, 10.0 + 1e-5 * i);
    hz1 += line;
    // 10 Hz: "1300000000.1" etc. A double of 1.3e9 s resolves 2.4e-7 s, so subtracting parsed
    // doubles would leave spacing errors of that size; the loader keeps the digits apart.
    std::snprintf(line, sizeof line, "%d.%d,45.0,%.7f\n", 1300000000 + i / 10, i % 10,
                  10.0 + 1e-6 * i);
    hz10 += line;
  }
  const TrackLoadResult a = parse(hz1), b = parse(hz10);
  EXPECT_EQ(a.time_offset, 1.3e9);
  EXPECT_EQ(b.time_offset, 1.3e9);
  EXPECT_TRUE(reportHas(a, "times start at 1300000000 s (line 1)")) << reportText(a);
  double worst1 = 0.0, worst10 = 0.0;
  for (int i = 0; i < 50; ++i) {
    worst1 = std::max(worst1, std::fabs(a.spec.samples[i].t - i));
    worst10 = std::max(worst10, std::fabs(b.spec.samples[i].t - 0.1 * i));
  }
  std::printf("absolute times: worst time error after the shift %.3g s (1 Hz), %.3g s (10 Hz)\n",
              worst1, worst10);
  EXPECT_LT(worst1, 1e-9);
  EXPECT_LT(worst10, 1e-9);
  // Negative and fractional-only forms follow the same rule.
  const TrackLoadResult c = parse("-.5,0,0\n0.25,0,0\n1.,0,0\n");
  EXPECT_EQ(c.time_offset, -0.5);
  EXPECT_EQ(c.spec.samples[1].t, 0.75);
  EXPECT_EQ(c.spec.samples[2].t, 1.5);
}
