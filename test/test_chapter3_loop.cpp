// Chapter 3 in the full closed loop: on a non-rotating sphere at constant speed, a platform
// tilted by 1e-4 rad at the start oscillates in two modes, predicted by (3.24)-(3.27) at
// 1 and sqrt(1 + v^2/gR) in units of sqrt(g/R), with g = j - v^2/R (3.17). The measured
// frequencies (least-squares sinusoid fits of the tilt components along and across the track)
// must match within 0.5% at 0, 3000 and 7000 m/s.
#include "free_azimuth_ins/analysis/frequency_fit.h"
#include "free_azimuth_ins/analysis/perturbation_model.h"
#include "test_helpers.h"

using namespace fai_test;

namespace {
void checkSpeed(double v) {
  Scenario s;
  s.name = "chapter3";
  s.duration = 24 * 3600.0;
  s.loop_rate = 10;
  s.earth.U = 0.0;
  s.g = s.earth.j - v * v / s.earth.R;  // tuned for this speed, (3.17) and (2.48)
  auto& L = s.route.legs;
  L.lat0 = 20 * kDeg;
  L.lon0 = 0;
  L.heading0 = 50 * kDeg;
  L.speed0 = v;
  L.legs.push_back(greatCircle(1e6));
  // y_P 35 deg off the track, so the velocity is 55 deg from x_P in the level frame; a tilt
  // vector (alpha, beta) 10 deg from x_P is 45 deg from the velocity: both modes equally.
  s.initial.platform_azimuth = 15 * kDeg;
  s.initial.tilt_x = 1e-4 * std::cos(10 * kDeg);
  s.initial.tilt_y = 1e-4 * std::sin(10 * kDeg);

  // Velocity in the platform's level frame x0 y0 at the start (constant on a great circle of
  // a non-rotating sphere: the free-azimuth platform is parallel-transported along it).
  const LoopSetup setup = makeLoopSetup(s);
  const double az = s.initial.platform_azimuth, course = L.heading0;
  const double v_x0 = v * std::sin(course - az), v_y0 = v * std::cos(course - az);
  const PerturbationModel model(
      PerturbationParams{s.earth.R, s.earth.j, setup.integrators.k, s.H, v_x0, v_y0});
  const TiltMode along = model.alongTrackMode(), across = model.acrossTrackMode();

  std::vector<double> t, a_along, a_across;
  int64_t k = 0;
  runLoop(s, [&](const LoopSample& x) {
    if (k++ % 100 == 0) {  // every 10 s
      const Eigen::Vector2d ab(x.errors.alpha, x.errors.beta);
      t.push_back(x.truth.t);
      a_along.push_back(ab.dot(along.direction));
      a_across.push_back(ab.dot(across.direction));
    }
  });
  const SinusoidFit f_along = fitSinusoid(t, a_along), f_across = fitSinusoid(t, a_across);
  const double w_along = f_along.components.at(0).omega, w_across = f_across.components.at(0).omega;
  const double sg = std::sqrt(s.g / s.earth.R);
  std::printf(
      "v = %5.0f m/s: along-track %.6f (predicted %.6f), across %.6f (predicted %.6f) "
      "in units of sqrt(g/R); amplitudes %.3g, %.3g rad\n",
      v, w_along / sg, along.omega / sg, w_across / sg, across.omega / sg,
      f_along.components[0].amplitude, f_across.components[0].amplitude);
  EXPECT_NEAR(w_along / along.omega, 1.0, 0.005);
  EXPECT_NEAR(w_across / across.omega, 1.0, 0.005);
  EXPECT_NEAR(along.omega / sg, 1.0, 1e-12);  // (3.27), lambda = 1
  EXPECT_NEAR(across.omega / sg, std::sqrt(1 + v * v / (s.g * s.earth.R)), 1e-12);
  if (v > 0) {  // both modes really excited (at rest they coincide, directions arbitrary)
    EXPECT_GT(f_along.components[0].amplitude, 5e-5);
    EXPECT_GT(f_across.components[0].amplitude, 5e-5);
  }
  EXPECT_NEAR(std::hypot(f_along.components[0].amplitude, f_across.components[0].amplitude), 1e-4,
              2e-6);
}
}  // namespace

TEST(Chapter3Loop, TiltModesAtRest) {
  checkSpeed(0.0);
}
TEST(Chapter3Loop, TiltModesAt3000) {
  checkSpeed(3000.0);
}
TEST(Chapter3Loop, TiltModesAt7000) {
  checkSpeed(7000.0);
}
