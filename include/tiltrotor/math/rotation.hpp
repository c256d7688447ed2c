// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rotation conventions, stated once (docs/notation.md):
/// - `R_NB` maps body (FRD) components to inertial (NED) components: v_N = R_NB v_B.
/// - Euler angles are Z-Y-X: R_NB = Rz(psi) Ry(theta) Rx(phi) with active factors (MODEL_SPEC §3.1, thesis [6]).
/// - Quaternions are Hamilton, scalar first, stored as Vector4 [qw qx qy qz]; q_NB rotates B into N,
///   so that v_N = q_NB ⊗ v_B ⊗ q_NB*.
#include <cmath>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// R_NB from Z-Y-X Euler angles (phi, theta, psi) [rad] (MODEL_SPEC §3.1).
template <typename T> Matrix3<T> RotationFromEuler(const T& phi, const T& theta, const T& psi) {
  using std::cos;
  using std::sin;
  const T cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi), sp = sin(psi);
  Matrix3<T> R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return R;
}

/// Euler-rate matrix W(Phi) with Phi_dot = W Omega (MODEL_SPEC (K2)); singular at theta = ±90°.
template <typename T> Matrix3<T> EulerRateMatrix(const T& phi, const T& theta) {
  using std::cos;
  using std::sin;
  using std::tan;
  const T cf = cos(phi), sf = sin(phi), ct = cos(theta), tt = tan(theta);
  Matrix3<T> W;
  W << T(1), sf * tt, cf * tt,  //
      T(0), cf, -sf,            //
      T(0), sf / ct, cf / ct;
  return W;
}

/// Skew-symmetric cross-product matrix: Skew(a) b = a × b.
template <typename T> Matrix3<T> Skew(const Vector3<T>& a) {
  Matrix3<T> S;
  S << T(0), -a.z(), a.y(), a.z(), T(0), -a.x(), -a.y(), a.x(), T(0);
  return S;
}

/// R_NB from a unit quaternion q_NB = [qw qx qy qz] (Hamilton, scalar first).
template <typename T> Matrix3<T> RotationFromQuaternion(const Vector4<T>& q) {
  const T w = q[0], x = q[1], y = q[2], z = q[3];
  Matrix3<T> R;
  R << T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y),  //
      T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x),   //
      T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y);
  return R;
}

/// q_NB from Z-Y-X Euler angles [rad]: q = qz(psi) ⊗ qy(theta) ⊗ qx(phi).
Vector4<double> QuaternionFromEuler(double phi, double theta, double psi);

/// Z-Y-X Euler angles [phi, theta, psi] from R_NB: theta = −asin(R31), phi = atan2(R32, R33),
/// psi = atan2(R21, R11) (MODEL_SPEC §3.1). psi is in (−π, π].
Vector3<double> EulerFromRotation(const Matrix3<double>& R_NB);

/// Quaternion kinematics q_dot = ½ q ⊗ [0, w_NB_B] plus the normalisation-restoring term
/// ½(1 − |q|²) q, which keeps |q| = 1 an attracting invariant of the integrator.
template <typename T> Vector4<T> QuaternionDerivative(const Vector4<T>& q, const Vector3<T>& w) {
  const T k = T(0.5) * (T(1) - q.squaredNorm());
  Vector4<T> qd;
  qd[0] = T(0.5) * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]) + k * q[0];
  qd[1] = T(0.5) * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]) + k * q[1];
  qd[2] = T(0.5) * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]) + k * q[2];
  qd[3] = T(0.5) * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]) + k * q[3];
  return qd;
}

/// Wrap an angle to (−π, π].
double WrapAngle(double a);

}  // namespace tiltrotor
