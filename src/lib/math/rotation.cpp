#include "free_azimuth_ins/math/rotation.h"

#include <cmath>

namespace fai {

Matrix3d Rx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d m;
  m << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return m;
}

Matrix3d Ry(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d m;
  m << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return m;
}

Matrix3d Rz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d m;
  m << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

Matrix3d expSO3(const Vector3d& phi) {
  const double th2 = phi.squaredNorm();
  double a, b;  // sin(th)/th, (1 - cos th)/th^2
  if (th2 < 1e-8) {
    a = 1.0 - th2 / 6.0 * (1.0 - th2 / 20.0);
    b = 0.5 - th2 / 24.0 * (1.0 - th2 / 30.0);
  } else {
    const double th = std::sqrt(th2);
    a = std::sin(th) / th;
    b = (1.0 - std::cos(th)) / th2;
  }
  const Matrix3d K = skew(phi);
  return Matrix3d::Identity() + a * K + b * (K * K);
}

Quaterniond expQuat(const Vector3d& phi) {
  const double th2 = phi.squaredNorm();
  double c, s;  // cos(th/2), sin(th/2)/th
  if (th2 < 1e-8) {
    c = 1.0 - th2 / 8.0 * (1.0 - th2 / 48.0);
    s = 0.5 - th2 / 48.0 * (1.0 - th2 / 80.0);
  } else {
    const double th = std::sqrt(th2);
    c = std::cos(0.5 * th);
    s = std::sin(0.5 * th) / th;
  }
  return Quaterniond(c, s * phi.x(), s * phi.y(), s * phi.z());
}

Vector3d logSO3(const Matrix3d& C) {
  const Eigen::AngleAxisd aa(C);
  return aa.angle() * aa.axis();
}

Matrix3d orthonormalize(const Matrix3d& C) {
  Matrix3d X = C;
  for (int i = 0; i < 2; ++i)
    X = 0.5 * (X + X.inverse().transpose());
  return X;
}

double angleBetween(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double wrapPi(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  if (a <= -M_PI)
    a += 2.0 * M_PI;
  return a;
}

double unwrapNear(double a, double reference) {
  return reference + wrapPi(a - reference);
}

}  // namespace fai
