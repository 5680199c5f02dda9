// The navigation computer's three forms against each other on the same ideal runs: the seed's
// equations (2.56) and the known-course formulas (2.57)/(2.60) must agree with the
// direction-cosine solution off the poles, and the seed form must report the pole.
#include "test_helpers.h"

using namespace fai_test;

namespace {
struct Track {
  std::vector<double> lat, lon, az;
  std::vector<bool> valid;
  std::vector<NavStatus> status;
};
Track track(Scenario s, NavForm form) {
  s.nav_form = form;
  Track t;
  runLoop(s, [&](const LoopSample& x) {
    t.lat.push_back(x.nav.lat);
    t.lon.push_back(x.nav.lon);
    t.az.push_back(x.nav.azimuth);
    t.valid.push_back(x.nav.valid);
    t.status.push_back(x.nav.status);
  });
  return t;
}
double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i)
    m = std::max(m, std::fabs(wrapPi(a[i] - b[i])));
  return m;
}
}  // namespace

TEST(NavigationForms, KnownCourseAgreesWithTheFullSolutionFor1h) {
  // (2.57)/(2.60) with the true platform azimuth: 1e-9 rad over 1 h (issue 2). Quadrature
  // errors are ~h^4 of rates ~1e-4 rad/s; what remains is rounding.
  for (Scenario s : {shipWithTurns(1), aircraftGreatCircle(1)}) {
    s.loop_rate = 100;
    const Track dcm = track(s, NavForm::kDirectionCosine);
    const Track kc = track(s, NavForm::kKnownCourse);
    const double dlat = maxDiff(dcm.lat, kc.lat), dlon = maxDiff(dcm.lon, kc.lon);
    std::printf("%s: known course vs direction cosines: lat %.3g rad, lon %.3g rad\n",
                s.name.c_str(), dlat, dlon);
    EXPECT_LE(dlat, 1e-9);
    EXPECT_LE(dlon, 1e-9);
  }
}

TEST(NavigationForms, KnownCourseKeepsTheSignOfUPlusLambdaDotWestwardAtHighLatitude) {
  // 250 m/s due West at 70 N outruns the Earth's surface (U R cos 70 = 159 m/s): U + lambda'
  // < 0, which (2.60) only gives squared; the sign must come from the unsquared bracket.
  Scenario s = aircraftGreatCircle(1);
  s.route.legs.lat0 = 70 * kDeg;
  s.route.legs.heading0 = 270 * kDeg;
  const Track dcm = track(s, NavForm::kDirectionCosine);
  const Track kc = track(s, NavForm::kKnownCourse);
  EXPECT_LE(maxDiff(dcm.lon, kc.lon), 1e-9);
  EXPECT_LE(maxDiff(dcm.lat, kc.lat), 1e-9);
}

TEST(NavigationForms, SeedEquationsAgreeOffThePoles) {
  // (2.56) by RK4: error ~ h^5 of smooth rates; 1e-9 rad over 2 h.
  const Scenario s = aircraftGreatCircle(2);
  const Track dcm = track(s, NavForm::kDirectionCosine);
  const Track seed = track(s, NavForm::kSeed);
  EXPECT_LE(maxDiff(dcm.lat, seed.lat), 1e-9);
  EXPECT_LE(maxDiff(dcm.lon, seed.lon), 1e-9);
  EXPECT_LE(maxDiff(dcm.az, seed.az), 1e-9);
  for (bool v : seed.valid)
    ASSERT_TRUE(v);
}

TEST(NavigationForms, SeedEquationsReportThePoleAndRecoverAfterIt) {
  Scenario s = polarCrossing(2);  // over the pole at 4448 s
  s.nav_pole_cap = 0.1 * kDeg;
  const Track dcm = track(s, NavForm::kDirectionCosine);
  const Track seed = track(s, NavForm::kSeed);
  int64_t near_pole = 0, reinit = 0, first_bad = -1;
  for (size_t i = 0; i < seed.status.size(); ++i) {
    if (seed.status[i] == NavStatus::kNearPole) {
      ++near_pole;
      if (first_bad < 0)
        first_bad = i;
      EXPECT_FALSE(seed.valid[i]);
    }
    if (seed.status[i] == NavStatus::kReinitialised)
      ++reinit;
  }
  // The cap of 0.1 deg (11.1 km) is crossed in about 2 * 11.1 km / 250 m/s = 89 s.
  const double h = 1.0 / s.loop_rate;
  EXPECT_NEAR(near_pole * h, 2 * 0.1 * kDeg * 6371000.0 / 250.0, 2.0);
  EXPECT_GE(reinit, 1);
  EXPECT_NEAR(first_bad * h, 4448.0 - 0.1 * kDeg * 6371000.0 / 250.0, 2.0);
  // Before the cap and after the restart the seed form agrees with the direction cosines.
  const size_t end = seed.lat.size() - 1;
  EXPECT_NEAR(seed.lat[end], dcm.lat[end], 1e-9);
  EXPECT_NEAR(wrapPi(seed.lon[end] - dcm.lon[end]), 0.0, 1e-9);
  EXPECT_NEAR(seed.lat[first_bad / 2], dcm.lat[first_bad / 2], 1e-9);
}
