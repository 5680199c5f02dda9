#include "free_azimuth_ins/scheme/nav_error_monitor.h"

#include <cmath>

#include "free_azimuth_ins/math/wgs84.h"

namespace fai {

Eigen::Vector2d levelAngles(const Matrix3d& C, const Vector3d& n_in) {
  const Vector3d n = n_in.normalized();
  const Vector3d y = C.col(1), z = C.col(2);
  const Vector3d y0 = (y - y.dot(n) * n).normalized();
  const Vector3d x0 = y0.cross(n);
  const double zx = z.dot(x0), zy = z.dot(y0), zz = z.dot(n);
  return Eigen::Vector2d(std::atan2(-zy, zz), std::atan2(zx, std::hypot(zy, zz)));
}

NavigationErrors computeErrors(const VehicleTruth& truth, const PlatformState& platform,
                               const NavigationSolution& nav, const EarthModel& earth) {
  NavigationErrors e;
  e.step = truth.step;
  e.t = truth.t;
  const GeoPosition g = latLonFromUp(truth.state.n_E);
  e.lat_true = g.lat;
  e.lon_true = g.lon;
  const Matrix3d C_PtoI = platform.q_PtoI.toRotationMatrix();
  const Matrix3d C_PtoE = earth.C_EtoI(truth.t).transpose() * C_PtoI;
  e.azimuth_true = azimuthOf(C_PtoE.col(1), truth.state.n_E);
  if (earth.model == EarthShape::kWgs84) {
    // Like with like on WGS-84: the computer's latitude and longitude (from its sphere, the
    // direction of its platform normal) are read as geodetic coordinates, which is what a user
    // of them would do, and the error is the geodesic distance on the ellipsoid to the true
    // geodetic position (latLonFromUp of the ellipsoid normal n_E). Heights are not compared.
    const GeoPosition c = nav.form == NavForm::kDirectionCosine ? latLonFromUp(nav.C_PtoE.col(2))
                                                                : GeoPosition{nav.lat, nav.lon};
    e.position_error = wgs84GeodesicDistance(g.lat, g.lon, c.lat, c.lon);
  } else {
    e.position_error = greatCircleDistance(nav.C_PtoE.col(2), truth.state.n_E, earth.R);
    if (nav.form != NavForm::kDirectionCosine)
      e.position_error =
          greatCircleDistance(upFromLatLon(nav.lat, nav.lon), truth.state.n_E, earth.R);
  }
  e.tilt = angleBetween(C_PtoI.col(2), truth.inertial.n_I);
  const Eigen::Vector2d ab = levelAngles(C_PtoI, truth.inertial.n_I);
  e.alpha = ab.x();
  e.beta = ab.y();
  e.azimuth_error = wrapPi(nav.azimuth - e.azimuth_true);
  return e;
}

PlatformCourse trueCourse(const VehicleTruth& truth, const PlatformState& platform,
                          const EarthModel& earth, double previous) {
  PlatformCourse c;
  c.step = truth.step;
  c.t = truth.t;
  c.h = truth.h;
  const Matrix3d C_PtoI = platform.q_PtoI.toRotationMatrix();
  std::array<Eigen::Matrix<double, 1, 1>, 4> nodes;
  double ref = previous;
  for (int i = 0; i < 4; ++i) {
    const double s = GaussLegendre4::node[i];
    const Matrix3d C_ItoE = earth.C_EtoI(truth.t + s * truth.h).transpose();
    const Vector3d y_E = C_ItoE * C_PtoI * expSO3(platform.rotvec_P.value(s)).col(1);
    const double az = unwrapNear(azimuthOf(y_E, C_ItoE * truth.n_I.value(s)), ref);
    nodes[i](0) = az;
    ref = az;
  }
  c.azimuth = cubicFromGaussNodes<1>(truth.h, nodes);
  return c;
}

}  // namespace fai
