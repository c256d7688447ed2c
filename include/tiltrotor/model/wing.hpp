// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Wing aerodynamics of a tilt-rotor in airplane mode (VTOL_SPEC §2 air data, §3 wing): Beard &
/// McLain's coefficient model (Small Unmanned Aircraft, 2012, ch. 4) with its stall blend σ(α), a
/// flat-plate post-stall law, and the cross-flow principle (lift, drag, pitching moment and surface
/// terms use the flow in the wing's x–z plane, V_xz; sideslip and rate terms use V_a).
///
/// These are pure kernels templated on the scalar (double or an Eigen AutoDiffScalar): they read
/// plain-double parameters and the air-relative state and return the wing's wrench about the CoM in
/// body axes (FRD). They are finite and continuous at V_a → 0 and in hover in a pure crosswind, and
/// never divide by a speed. Frames, names and signs: docs/notation.md.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tiltrotor/math/types.hpp"
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

/// Air data of VTOL_SPEC §2 from the air-relative velocity v_a = v_WB_B = [u_a, v_a, w_a] (B, FRD).
template <typename T> struct AirAngles {
  T V_a;    ///< airspeed |v_a| [m/s]
  T V_xz;   ///< √(u_a² + w_a²), the airspeed in the wing's x–z plane [m/s]
  T alpha;  ///< α = atan2(w_a, u_a) ∈ (−π, π] [rad]; 0 (with zero derivatives) where V_xz = 0
  T beta;   ///< β = atan2(v_a, V_xz) ∈ [−π/2, π/2] [rad]; 0 (with zero derivatives) where V_a = 0
};

/// α, β, V_a, V_xz of VTOL_SPEC §2. Where V_xz = 0 (resp. V_a = 0) the speeds and angles are 0 with
/// zero derivatives: the guard is on the computed squared speed, the same number Eigen's AutoDiff
/// atan2 divides by, so AutoDiff derivatives are finite wherever the guard lets atan2 through.
template <typename T> AirAngles<T> CalcAirAngles(const Vector3<T>& v_WB_B) {
  using std::atan2;
  using std::sqrt;
  AirAngles<T> a{T(0), T(0), T(0), T(0)};
  const T V_xz2 = v_WB_B[0] * v_WB_B[0] + v_WB_B[2] * v_WB_B[2];
  const T V_a2 = V_xz2 + v_WB_B[1] * v_WB_B[1];
  if (ValueOf(V_xz2) > 0) {
    a.V_xz = sqrt(V_xz2);
    a.alpha = atan2(v_WB_B[2], v_WB_B[0]);
  }
  if (ValueOf(V_a2) > 0) {
    a.V_a = sqrt(V_a2);
    a.beta = atan2(v_WB_B[1], a.V_xz);
  }
  return a;
}

/// The stall blend of VTOL_SPEC §3 (Beard eq. 4.10) and its complement, the attached-flow weight.
template <typename T> struct StallBlend {
  T sigma;            ///< σ(α) ∈ [0, 1]: 0 attached flow, 1 fully stalled (flat plate) [-]
  T one_minus_sigma;  ///< 1 − σ(α), computed without cancellation [-]
};

namespace internal {
/// The logistic function s(x) = 1/(1 + e^{−x}) and its complement 1 − s(x) = s(−x), both with
/// full relative accuracy and without overflow for any x (the exponential's argument is ≤ 0).
template <typename T> void LogisticPair(const T& x, T* s, T* s_complement) {
  using std::exp;
  if (ValueOf(x) >= 0) {
    const T e = exp(-x);
    *s = 1.0 / (1.0 + e);
    *s_complement = e * *s;
  } else {
    const T e = exp(x);
    *s_complement = 1.0 / (1.0 + e);
    *s = e * *s_complement;
  }
}
}  // namespace internal

/// σ(α) = [1 + e^{−M(α−α₀)} + e^{M(α+α₀)}] / ([1 + e^{−M(α−α₀)}] [1 + e^{M(α+α₀)}]) (VTOL_SPEC §3).
/// Evaluated in the algebraically identical form σ = s₁ + (1 − s₁) s₂ and 1 − σ = (1 − s₁)(1 − s₂),
/// with the logistics s₁ = 1/(1 + e^{−M(α−α₀)}) (the positive-α stall) and s₂ = 1/(1 + e^{M(α+α₀)})
/// (the negative-α stall): no exponential of a positive argument, hence no overflow for any α and
/// any M > 0, and both σ and 1 − σ keep full relative accuracy where they are small.
template <typename T> StallBlend<T> CalcStallBlend(const WingParams& p, const T& alpha) {
  T s1, c1, s2, c2;
  internal::LogisticPair<T>(p.stall_rate * (alpha - p.stall_angle), &s1, &c1);
  internal::LogisticPair<T>(-p.stall_rate * (alpha + p.stall_angle), &s2, &c2);
  return {s1 + c1 * s2, c1 * c2};
}

/// The static coefficients of VTOL_SPEC §3 at one angle of attack, and the blend they use.
template <typename T> struct WingCoefficients {
  T C_L;  ///< C_L(α) = (1 − σ) C_L,lin + σ C_N90 sin α cos α, C_L,lin = C_L0 + C_Lα α [-]
  T C_D;  ///< C_D(α) = C_Dp + (1 − σ) C_L,lin²/(π e AR) + σ C_N90 sin²α [-]
  T C_m;  ///< C_m(α) = (1 − σ)(C_m0 + C_mα α) − σ C_N90 sin α / 4 (about r_ac) [-]
  StallBlend<T> blend;  ///< σ(α), 1 − σ(α)
};

/// C_L(α), C_D(α), C_m(α) of VTOL_SPEC §3 at α, given sin α and cos α (the wing has them from the
/// air velocity without trigonometry).
template <typename T>
WingCoefficients<T> CalcWingCoefficients(const WingParams& p, const T& alpha, const T& sin_a, const T& cos_a) {
  const StallBlend<T> s = CalcStallBlend<T>(p, alpha);
  const T C_L_lin = p.C_L_0 + p.C_L_alpha * alpha;
  const double k_induced = 1.0 / (std::numbers::pi * p.efficiency * p.aspect_ratio());
  WingCoefficients<T> k;
  k.C_L = s.one_minus_sigma * C_L_lin + s.sigma * (p.C_N_90 * sin_a * cos_a);
  k.C_D = p.C_D_p + s.one_minus_sigma * (k_induced * C_L_lin * C_L_lin) + s.sigma * (p.C_N_90 * sin_a * sin_a);
  k.C_m = s.one_minus_sigma * (p.C_m_0 + p.C_m_alpha * alpha) - s.sigma * (0.25 * p.C_N_90 * sin_a);
  k.blend = s;
  return k;
}

/// C_L(α), C_D(α), C_m(α) of VTOL_SPEC §3 for α in radians (any α ∈ (−π, π]; finite for all α).
template <typename T> WingCoefficients<T> CalcWingCoefficients(const WingParams& p, const T& alpha) {
  using std::cos;
  using std::sin;
  return CalcWingCoefficients<T>(p, alpha, sin(alpha), cos(alpha));
}

/// sin α and cos α of the flow in the wing's x–z plane.
template <typename T> struct FlowDirection {
  T sin_alpha;  ///< w_a / V_xz (0 where V_xz = 0) [-]
  T cos_alpha;  ///< u_a / V_xz (1 where V_xz = 0) [-]
};

/// sin α = w/V_xz, cos α = u/V_xz without trigonometry (α = 0 where V_xz = 0). Below
/// V_xz = 1e-100 m/s the velocity is first divided by its largest component, so that no AutoDiff
/// intermediate overflows where V_xz² is subnormal (the derivative of 1/V_xz is −1/V_xz²).
template <typename T> FlowDirection<T> CalcFlowDirection(const T& u, const T& w, const T& V_xz) {
  using std::abs;
  using std::sqrt;
  if (ValueOf(V_xz) >= 1e-100) {
    const T inv = 1.0 / V_xz;
    return {w * inv, u * inv};
  }
  if (!(ValueOf(V_xz) > 0)) return {T(0), T(1)};
  const double inv_scale = 1.0 / std::max(abs(ValueOf(u)), abs(ValueOf(w)));
  const T u_s = u * inv_scale, w_s = w * inv_scale;
  const T inv = 1.0 / sqrt(u_s * u_s + w_s * w_s);
  return {w_s * inv, u_s * inv};
}

/// The wing's loads at one state: the wrench and the intermediates that tests and logs need.
template <typename T> struct WingLoads {
  Wrench<T> wrench;  ///< F_w and M_w = r_ac × F_w + [M_x, M_y, M_z], about the CoM, B [N, N m]
  Vector3<T> M_ac_B;  ///< [M_x, M_y, M_z], the aerodynamic moment about r_ac, B [N m]
  T lift;   ///< L, in the x–z plane, ⟂ the x–z flow (F_z = −L at α = 0) [N]
  T drag;   ///< D, in the x–z plane, against the x–z flow [N]
  T sigma;  ///< σ(α) [-]
  AirAngles<T> air;  ///< V_a, V_xz, α, β
};

/// The wing wrench of VTOL_SPEC §3 (cross-flow form), about the CoM, in B:
/// ```
/// L  = q̄_xz S [C_L(α) + (1 − σ) C_Lη η_e] + ¼ ρ S c V_xz C_Lq q
/// D  = q̄_xz S [C_D(α) + (1 − σ) C_Dη (|η_l| + |η_r|)/2]
/// M_y = q̄_xz S c [C_m(α) + (1 − σ) C_mη η_e] + ¼ ρ S c² V_xz C_mq q
/// F_x = −D cos α + L sin α,  F_z = −D sin α − L cos α
/// F_y = q̄ S C_Yβ β + ¼ ρ S b V_a (C_Yp p + C_Yr r)
/// M_x = q̄ S b C_lβ β + q̄_xz S b (1 − σ) C_lη η_a + ¼ ρ S b² V_a (C_lp p + C_lr r)
/// M_z = q̄ S b C_nβ β + q̄_xz S b (1 − σ) C_nη η_a + ¼ ρ S b² V_a (C_np p + C_nr r)
/// F_w = [F_x, F_y, F_z],  M_w = r_ac × F_w + [M_x, M_y, M_z]
/// ```
/// with q̄_xz = ½ρV_xz², q̄ = ½ρV_a², η_e = (η_l + η_r)/2, η_a = (η_l − η_r)/2.
/// F_x and F_z are evaluated as F_x = −d u_a + ℓ w_a, F_z = −d w_a − ℓ u_a with ℓ = L/V_xz and
/// d = D/V_xz written out (cos α = u_a/V_xz, sin α = w_a/V_xz): no division, no trigonometry, and
/// exactly 0 at V_xz = 0. Everything is exactly 0 at V_a = 0 (VTOL_SPEC W-3).
///
/// @param p       wing parameters (validated)
/// @param v_WB_B  v_a, air-relative velocity of the CoM, B [m/s]
/// @param w_NB_B  Ω = [p, q, r], body rate, B [rad/s] (enters only through the rate derivatives)
/// @param eta_l   left elevon deflection, trailing edge down positive [rad]
/// @param eta_r   right elevon deflection, trailing edge down positive [rad]
/// @param rho     air density [kg/m³]
template <typename T>
WingLoads<T> CalcWingLoads(const WingParams& p, const Vector3<T>& v_WB_B, const Vector3<T>& w_NB_B, const T& eta_l,
                           const T& eta_r, const T& rho) {
  using std::abs;
  const double S = p.area, b = p.span, c = p.chord();
  const T& u = v_WB_B[0];
  const T& v = v_WB_B[1];
  const T& w = v_WB_B[2];
  const T& roll_rate = w_NB_B[0];
  const T& pitch_rate = w_NB_B[1];
  const T& yaw_rate = w_NB_B[2];

  WingLoads<T> out;
  out.air = CalcAirAngles<T>(v_WB_B);
  const FlowDirection<T> dir = CalcFlowDirection<T>(u, w, out.air.V_xz);
  const WingCoefficients<T> k = CalcWingCoefficients<T>(p, out.air.alpha, dir.sin_alpha, dir.cos_alpha);
  const T& attached = k.blend.one_minus_sigma;  // 1 − σ, the weight of the surface terms
  out.sigma = k.blend.sigma;

  const T eta_e = 0.5 * (eta_l + eta_r);
  const T eta_a = 0.5 * (eta_l - eta_r);
  const T half_rho_S = (0.5 * S) * rho;              // ½ρS
  const T qS_xz = half_rho_S * (u * u + w * w);      // q̄_xz S
  const T qS = half_rho_S * (u * u + v * v + w * w);  // q̄ S
  const T quarter_rho_S = 0.5 * half_rho_S;          // ¼ρS

  // Longitudinal (x–z plane). ℓ = L/V_xz, d = D/V_xz.
  const T C_L_total = k.C_L + attached * (p.C_L_eta * eta_e);
  const T C_D_total = k.C_D + attached * ((0.5 * p.C_D_eta) * (abs(eta_l) + abs(eta_r)));
  const T C_m_total = k.C_m + attached * (p.C_m_eta * eta_e);
  const T half_rho_S_Vxz = half_rho_S * out.air.V_xz;
  const T ell = half_rho_S_Vxz * C_L_total + quarter_rho_S * ((c * p.C_L_q) * pitch_rate);
  const T d = half_rho_S_Vxz * C_D_total;
  out.lift = ell * out.air.V_xz;
  out.drag = d * out.air.V_xz;
  const T F_x = ell * w - d * u;
  const T F_z = -(d * w + ell * u);
  const T M_y = qS_xz * (c * C_m_total) + quarter_rho_S * out.air.V_xz * ((c * c * p.C_m_q) * pitch_rate);

  // Lateral: sideslip and rate terms with V_a, aileron terms with the x–z flow.
  const T& beta = out.air.beta;
  const T quarter_rho_S_b_Va = (quarter_rho_S * b) * out.air.V_a;  // ¼ρSbV_a
  const T qS_xz_b_aileron = (qS_xz * b) * (attached * eta_a);
  const T F_y = qS * (p.C_Y_beta * beta) + quarter_rho_S_b_Va * (p.C_Y_p * roll_rate + p.C_Y_r * yaw_rate);
  const T M_x = (qS * b) * (p.C_l_beta * beta) + qS_xz_b_aileron * p.C_l_eta +
                (quarter_rho_S_b_Va * b) * (p.C_l_p * roll_rate + p.C_l_r * yaw_rate);
  const T M_z = (qS * b) * (p.C_n_beta * beta) + qS_xz_b_aileron * p.C_n_eta +
                (quarter_rho_S_b_Va * b) * (p.C_n_p * roll_rate + p.C_n_r * yaw_rate);

  // M_w from the locals, not read back from `out`: a vector load of scalars just stored there cannot
  // take them from the store buffer and waits for the stores (docs/PERFORMANCE.md).
  const Vector3<T> F_w(F_x, F_y, F_z), M_ac(M_x, M_y, M_z);
  out.wrench.F_B = F_w;
  out.M_ac_B = M_ac;
  out.wrench.M_B = p.r_ac_B.cross(F_w) + M_ac;
  return out;
}

/// The wing wrench of CalcWingLoads alone (F_w, M_w about the CoM, B).
template <typename T>
Wrench<T> CalcWingWrench(const WingParams& p, const Vector3<T>& v_WB_B, const Vector3<T>& w_NB_B, const T& eta_l,
                         const T& eta_r, const T& rho) {
  return CalcWingLoads<T>(p, v_WB_B, w_NB_B, eta_l, eta_r, rho).wrench;
}

/// C_L,max and the angle where it occurs (VTOL_SPEC §5, §7: 0.7197 at 12.83° for tt1-vtol).
struct MaxLiftCoefficient {
  double C_L_max;  ///< max C_L(α) over the attached/blend region [-]
  double alpha;    ///< its angle of attack [rad]
};

/// The maximum of C_L(α) of VTOL_SPEC §3 over the attached and blend region α ∈ [0, α₀ + 10/M]
/// (capped at π/2; beyond it σ > 1 − 5e-5 and C_L is the flat plate's C_N90 sin α cos α, whose lobe
/// at 45° is post-stall lift and not considered). A grid of 4000 points brackets the maximum, then
/// dC_L/dα (forward AutoDiff) is bisected to machine precision, so α is exact to round-off rather
/// than to the √ε of a search on values. Computed once per vehicle; `p` must be valid.
MaxLiftCoefficient CalcMaxLiftCoefficient(const WingParams& p);

}  // namespace tiltrotor
