// Rotation helpers shared by every block. Naming: C_AtoB maps coordinates in frame A to
// coordinates in frame B (v_B = C_AtoB v_A); omega_AB_C is the angular rate of frame B
// relative to frame A, in C coordinates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fai {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

inline Matrix3d skew(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Elementary right-handed rotations: Rx(a) v rotates v by a about x.
Matrix3d Rx(double a);
Matrix3d Ry(double a);
Matrix3d Rz(double a);

// exp([phi x]) by Rodrigues, accurate for tiny angles (series below 1e-4 rad).
Matrix3d expSO3(const Vector3d& phi);
// Unit quaternion of the rotation vector phi, accurate for tiny angles.
Quaterniond expQuat(const Vector3d& phi);
// Rotation vector of a rotation matrix (angle in [0, pi]).
Vector3d logSO3(const Matrix3d& C);

// Re-orthonormalise a rotation matrix (polar decomposition by two Newton sweeps).
Matrix3d orthonormalize(const Matrix3d& C);

// Angle between two unit vectors, accurate for small and large angles (atan2 form).
double angleBetween(const Vector3d& a, const Vector3d& b);

// Wrap an angle to (-pi, pi].
double wrapPi(double a);
// Unwrap `a` (known modulo 2 pi) to be within pi of `reference`.
double unwrapNear(double a, double reference);

}  // namespace fai
