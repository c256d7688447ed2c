// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Propellers in axial inflow (VTOL_SPEC §4): thrust and torque from quadratic fits of C_T(J) and
/// C_Q(J) in the advance ratio J = V_ax/(nD), multiplied out so that they hold at n = 0, continued
/// linearly into descent (C¹ through hover) and clipped at zero (windmilling). Pure kernels
/// templated on the scalar (double or an Eigen AutoDiffScalar); parameters are plain SI doubles.
#include <array>
#include <numbers>
#include <string>

#include "tiltrotor/math/types.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

/// Thrust and shaft torque of one propeller.
template <typename T> struct PropellerLoads {
  T thrust;  ///< T ≥ 0, along the thrust axis n [N]
  T torque;  ///< Q ≥ 0, the aerodynamic drag torque opposing the spin [N m]
};

/// VTOL_SPEC §4, with n = ω/(2π) [rev/s] and V_+ = max(V_ax, 0):
/// ```
/// T = max(0, ρ [C_T0 D⁴ n² + C_T1 D³ n V_ax + C_T2 D² V_+²])
/// Q = max(0, ρ [C_Q0 D⁵ n² + C_Q1 D⁴ n V_ax + C_Q2 D³ V_+²])
/// ```
/// (= ρ n² D⁴ C_T(J) for V_ax ≥ 0, J = V_ax/(nD), without the division). C¹ through V_ax = 0; the
/// kinks are V_+ (second derivative) and the max(0, ·) clips, which give 0 with zero derivatives.
/// @param omega  rotor speed ω ≥ 0 [rad/s]
/// @param V_ax   axial inflow at the hub (> 0: air enters the disc from the front) [m/s]
/// @param rho    air density [kg/m³]
template <typename T>
PropellerLoads<T> CalcPropellerLoads(const PropellerParams& p, const T& omega, const T& V_ax, const T& rho) {
  const double D = p.diameter, D2 = D * D, D3 = D2 * D;
  const T n = omega * (0.5 / std::numbers::pi);
  const T V_plus = ValueOf(V_ax) > 0 ? V_ax : T(0);
  const T n2 = n * n, nV = n * V_ax, V2 = V_plus * V_plus;
  const T thrust = rho * ((p.C_T[0] * D2 * D2) * n2 + (p.C_T[1] * D3) * nV + (p.C_T[2] * D2) * V2);
  const T torque = rho * ((p.C_Q[0] * D2 * D3) * n2 + (p.C_Q[1] * D2 * D2) * nV + (p.C_Q[2] * D3) * V2);
  return {ValueOf(thrust) > 0 ? thrust : T(0), ValueOf(torque) > 0 ? torque : T(0)};
}

/// V_ax,i = (v_a + Ω × r_i) · n_i (VTOL_SPEC §4): the axial component of the air-relative velocity
/// of hub i, positive when the air enters the disc from the front (flight along the thrust axis).
/// @param v_WB_B  v_a, air-relative velocity of the CoM, B [m/s]
/// @param w_NB_B  Ω, body rate, B [rad/s]
/// @param r_B     r_i, hub position relative to the CoM, B [m]
/// @param n_B     n_i, unit thrust axis, B
template <typename T>
T CalcAxialInflow(const Vector3<T>& v_WB_B, const Vector3<T>& w_NB_B, const Eigen::Vector3d& r_B,
                  const Vector3<T>& n_B) {
  return (v_WB_B + w_NB_B.cross(r_B)).dot(n_B);
}

}  // namespace tiltrotor
