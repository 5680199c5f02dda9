// The globe view's camera (globe_view.h), against a pinhole camera and ray-sphere
// intersections computed here: the whole track is in the picture, the box fit is tight, the
// horizon is where it was asked to be, with space above it, for a ship's track, a continent-
// sized one, a followed vehicle and the whole globe. No ROS.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "free_azimuth_ins/math/earth.h"
#include "free_azimuth_ins/ros/globe_view.h"

namespace fai {
namespace ros_io {
namespace {

constexpr double kR = 6.371;  // the Earth at 1e-6, globe units
constexpr double kDeg = M_PI / 180.0;

Matrix3d localLevel(const Vector3d& n) {  // East, North, Up
  const GeoPosition g = latLonFromUp(n);
  return C_GtoE(g.lat, g.lon);
}

// Picture coordinates of a point: (left, up) as fractions of the half width and half height
// (within [-1, 1] when in the picture), for a camera of the spec's field of view and aspect.
Eigen::Vector2d picture(const GlobeCamera& c, const GlobeCameraSpec& s, const Vector3d& p) {
  const Vector3d v = c.C_viewToGlobe.transpose() * (p - c.eye);
  EXPECT_GT(v.x(), 0.0) << "behind the camera";
  const double t = std::tan(s.half_fov);
  return {v.y() / v.x() / (t * s.aspect), v.z() / v.x() / t};
}

// Whether the ray through the picture's centre column at height y (fraction of the half
// height) hits the sphere: |eye + s ray| = R has a positive root.
bool hitsGlobe(const GlobeCamera& c, const GlobeCameraSpec& s, double y) {
  const Vector3d ray =
      (c.C_viewToGlobe * Vector3d(1.0, 0.0, y * std::tan(s.half_fov))).normalized();
  const double b = c.eye.dot(ray), q = c.eye.squaredNorm() - kR * kR;
  const double disc = b * b - q;
  return disc >= 0.0 && (-b + std::sqrt(disc)) > 0.0;
}

// The horizon's height in the picture: the highest centre-column row that sees the globe.
double horizonRow(const GlobeCamera& c, const GlobeCameraSpec& s) {
  double lo = -1.0, hi = 1.0;  // lo hits, hi (when above the horizon) does not
  if (hitsGlobe(c, s, hi))
    return 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hitsGlobe(c, s, mid) ? lo : hi) = mid;
  }
  return lo;
}

// An L-shaped track: `a` m north-east, then `b` m south-east, from (lat, lon) degrees.
std::vector<Vector3d> track(double lat, double lon, double a, double b) {
  std::vector<Vector3d> ups;
  const Matrix3d G = C_GtoE(lat * kDeg, lon * kDeg);
  const Vector3d n0 = G.col(2);
  const Vector3d ne = (G.col(0) + G.col(1)).normalized(), se = (G.col(0) - G.col(1)).normalized();
  for (int i = 0; i <= 100; ++i)
    ups.push_back((n0 + (a * i / 100.0) / 6371000.0 * ne).normalized());
  const Vector3d corner = ups.back();
  for (int i = 1; i <= 100; ++i)
    ups.push_back((corner + (b * i / 100.0) / 6371000.0 * se).normalized());
  return ups;
}

void expectFramed(const std::vector<Vector3d>& ups, const GlobeCamera& c,
                  const GlobeCameraSpec& s) {
  double widest = 0.0;
  for (const auto& n : ups) {
    const Eigen::Vector2d p = picture(c, s, kR * n);
    // Inside the fraction `fill`, with 1e-6 for the bisection's resolution.
    EXPECT_LE(std::abs(p.x()), s.fill + 1e-6);
    EXPECT_LE(std::abs(p.y()), s.fill + 1e-6);
    widest = std::max({widest, std::abs(p.x()), std::abs(p.y())});
  }
  // Tight: the box around the track reaches `fill`; the track itself at least 60 % of that
  // (an L fills its box's corners only on two sides; perspective shrinks the far side).
  EXPECT_GT(widest, 0.6 * s.fill);
  // The horizon where asked (the tangent formula against ray casting), with sky above it.
  EXPECT_NEAR(horizonRow(c, s), s.horizon, 1e-3);
  EXPECT_FALSE(hitsGlobe(c, s, 1.0));
  EXPECT_TRUE(hitsGlobe(c, s, -1.0));
  // Looking north: the picture's left is west, its up has a northward part.
  const Matrix3d G = localLevel(c.centre);
  EXPECT_GT(c.C_viewToGlobe.col(0).dot(G.col(1)), 0.0);
  EXPECT_LT(c.C_viewToGlobe.col(1).dot(G.col(0)), 0.0);
  EXPECT_GT(c.eye.norm(), kR);
}

TEST(GlobeView, ShipTrackFillsThePictureWithTheHorizonAbove) {
  const GlobeCameraSpec s;
  const auto ups = track(43.0, 5.0, 20000.0, 12000.0);  // 32 km: 3.2 cm on the globe
  const GlobeCamera c = frameOnGlobe(ups, kR, 0.005, s);
  expectFramed(ups, c, s);
  // Close to the track (a few times its size), tipped down more than the least pitch.
  EXPECT_LT(c.distance, 0.2);
  EXPECT_GT(c.pitch, s.min_pitch);
}

TEST(GlobeView, ContinentSizedTrack) {
  const GlobeCameraSpec s;
  const auto ups = track(10.0, -40.0, 3000e3, 2000e3);
  const GlobeCamera c = frameOnGlobe(ups, kR, 0.005, s);
  expectFramed(ups, c, s);
  // Higher up, the horizon dips: a steeper view than the ship's.
  EXPECT_GT(c.pitch, frameOnGlobe(track(43.0, 5.0, 20000.0, 12000.0), kR, 0.005, s).pitch);
}

TEST(GlobeView, FollowingOneVehicleFramesTheDiscAroundIt) {
  const GlobeCameraSpec s;
  const Vector3d n = upFromLatLon(-33.0 * kDeg, 151.0 * kDeg);
  const double half = 0.01;  // 10 km at 1e-6
  const GlobeCamera c = frameOnGlobe({n}, kR, half, s);
  EXPECT_LT(angleBetween(c.centre, n), 1e-12);
  const Matrix3d G = localLevel(n);
  // The box's edges (10 km east, west, north, south) are inside, the north-south pair at the
  // limit of the height or the east-west pair at that of the width.
  double widest = 0.0;
  const std::vector<Vector3d> dirs = {G.col(0), -G.col(0), G.col(1), -G.col(1)};
  for (const Vector3d& dir : dirs) {
    const Eigen::Vector2d p = picture(c, s, kR * (n + half / kR * dir).normalized());
    EXPECT_LE(std::abs(p.x()), s.fill + 1e-6);
    EXPECT_LE(std::abs(p.y()), s.fill + 1e-6);
    widest = std::max({widest, std::abs(p.x()), std::abs(p.y())});
  }
  EXPECT_GT(widest, 0.5 * s.fill);
  EXPECT_NEAR(horizonRow(c, s), s.horizon, 1e-3);
  // The same disc further along: the camera moves with the vehicle, at the same distance.
  const GlobeCamera c2 = frameOnGlobe({upFromLatLon(-33.1 * kDeg, 151.2 * kDeg)}, kR, half, s);
  EXPECT_NEAR(c2.distance, c.distance, 1e-6 * c.distance);
}

TEST(GlobeView, NearThePoleStaysFinite) {
  const GlobeCameraSpec s;
  const auto ups = track(89.99, 0.0, 5000.0, 5000.0);
  const GlobeCamera c = frameOnGlobe(ups, kR, 0.005, s);
  EXPECT_TRUE(c.eye.allFinite());
  EXPECT_TRUE(c.C_viewToGlobe.allFinite());
  EXPECT_NEAR(c.C_viewToGlobe.determinant(), 1.0, 1e-9);
  for (const auto& n : ups)
    EXPECT_LE(picture(c, s, kR * n).cwiseAbs().maxCoeff(), s.fill + 1e-6);
}

TEST(GlobeView, WholeGlobe) {
  const GlobeCameraSpec s;
  const GlobeCamera c = wholeGlobe(upFromLatLon(30.0 * kDeg, 0.0), kR, s);
  EXPECT_NEAR(c.C_viewToGlobe.determinant(), 1.0, 1e-12);
  // The outline touches `fill` of the half height: the ray just inside hits, just outside not.
  EXPECT_TRUE(hitsGlobe(c, s, s.fill - 1e-3));
  EXPECT_FALSE(hitsGlobe(c, s, s.fill + 1e-3));
  EXPECT_FALSE(hitsGlobe(c, s, -s.fill - 1e-3));
  // North up in the picture.
  EXPECT_GT(c.C_viewToGlobe.col(2).z(), 0.0);
}

}  // namespace
}  // namespace ros_io
}  // namespace fai
