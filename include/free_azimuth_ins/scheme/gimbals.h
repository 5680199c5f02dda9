// Three-gimbal suspension of the platform in the vehicle (Fig. 3): the outer ring turns about
// the body x axis, the middle ring about its y axis, the inner ring (the platform) about its z
// axis: C_PtoB = Rx(q1) Ry(q2) Rz(q3). Gimbal lock is q2 = +-90 deg, where the outer and inner
// axes align and the rings can no longer follow an arbitrary rotation.
#pragma once

#include "free_azimuth_ins/math/rotation.h"

namespace fai {

// Gimbal angles of C_PtoB; q1 and q3 are unwrapped to stay continuous with `previous`.
Vector3d gimbalAngles(const Matrix3d& C_PtoB, const Vector3d& previous);
Matrix3d gimbalAttitude(const Vector3d& q);  // Rx(q1) Ry(q2) Rz(q3)

// The gimbal axes as unit vectors in platform axes (columns a1, a2, a3).
Matrix3d gimbalAxesInPlatform(const Vector3d& q);

// Gimbal rates from the platform's rate relative to the body, in platform axes. Near the lock
// (|cos q2| < min_margin) the outer rate is computed with cos q2 clamped to min_margin.
Vector3d gimbalRates(const Vector3d& q, const Vector3d& omega_BP_P, double min_margin = 1e-9);

// Torque on the platform (platform axes) from torques about the three gimbal axes: massless
// rings pass on torque so that its component along each axis equals that axis's torque.
Vector3d platformTorqueFromGimbalTorques(const Vector3d& q, const Vector3d& tau,
                                         double min_margin = 1e-9);

}  // namespace fai
