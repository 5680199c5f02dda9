#include "free_azimuth_ins/scheme/gimbals.h"

#include <algorithm>
#include <cmath>

namespace fai {

namespace {
double clampedCos(double c, double min_margin) {
  return std::fabs(c) >= min_margin ? c : (c >= 0 ? min_margin : -min_margin);
}
}  // namespace

Matrix3d gimbalAttitude(const Vector3d& q) {
  return Rx(q.x()) * Ry(q.y()) * Rz(q.z());
}

Vector3d gimbalAngles(const Matrix3d& C, const Vector3d& previous) {
  // C = Rx(a) Ry(b) Rz(c): C02 = sin b, C12 = -sin a cos b, C22 = cos a cos b,
  // C01 = -cos b sin c, C00 = cos b cos c.
  const double b = std::atan2(C(0, 2), std::hypot(C(1, 2), C(2, 2)));
  double a, c;
  if (std::hypot(C(1, 2), C(2, 2)) > 1e-12) {
    a = std::atan2(-C(1, 2), C(2, 2));
    c = std::atan2(-C(0, 1), C(0, 0));
  } else {  // at the lock only a + c (or a - c) is defined: keep the outer angle
    a = previous.x();
    c = std::atan2(C(1, 0), C(1, 1)) - (b > 0 ? a : -a);
  }
  return Vector3d(unwrapNear(a, previous.x()), b, unwrapNear(c, previous.z()));
}

Matrix3d gimbalAxesInPlatform(const Vector3d& q) {
  const double c2 = std::cos(q.y()), s2 = std::sin(q.y()), c3 = std::cos(q.z()),
               s3 = std::sin(q.z());
  Matrix3d A;
  A.col(0) << c2 * c3, -c2 * s3, s2;
  A.col(1) << s3, c3, 0.0;
  A.col(2) << 0.0, 0.0, 1.0;
  return A;
}

Vector3d gimbalRates(const Vector3d& q, const Vector3d& w, double min_margin) {
  const double c2 = clampedCos(std::cos(q.y()), min_margin), s2 = std::sin(q.y()),
               c3 = std::cos(q.z()), s3 = std::sin(q.z());
  const double q1 = (w.x() * c3 - w.y() * s3) / c2;
  const double q2 = w.x() * s3 + w.y() * c3;
  return Vector3d(q1, q2, w.z() - q1 * s2);
}

Vector3d platformTorqueFromGimbalTorques(const Vector3d& q, const Vector3d& tau,
                                         double min_margin) {
  const double c2 = clampedCos(std::cos(q.y()), min_margin), s2 = std::sin(q.y()),
               c3 = std::cos(q.z()), s3 = std::sin(q.z());
  const double u = (tau.x() - s2 * tau.z()) / c2;  // c3 Mx - s3 My
  const double w = tau.y();                        // s3 Mx + c3 My
  return Vector3d(c3 * u + s3 * w, -s3 * u + c3 * w, tau.z());
}

}  // namespace fai
