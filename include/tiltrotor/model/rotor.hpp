// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The thrust and torque law of one rotor, the single place every layer asks "what thrust does this
/// rotor give at ω?" (components, trim, allocation, controllers, metrics, the CLI):
///  * a static rotor: T = k_T ω², Q = k_Q ω² (MODEL_SPEC (R1)–(R3)), independent of the air;
///  * a propeller in axial inflow (VTOL_SPEC §4): T, Q from C_T(J), C_Q(J) and the air density.
#include <cmath>

#include <optional>

#include "tiltrotor/model/params.hpp"
#include "tiltrotor/model/propeller.hpp"

namespace tiltrotor {

/// Thrust along the rotor axis and shaft torque of one rotor.
template <typename T> struct RotorLoads {
  T thrust;  ///< T_i ≥ 0 [N]
  T torque;  ///< Q_i ≥ 0 [N m] (the reaction on the airframe is −σ_i Q_i n_i, MODEL_SPEC (R3))
};

class RotorModel {
 public:
  explicit RotorModel(const RotorParams& rotor) : k_T_(rotor.k_T), k_Q_(rotor.k_Q), propeller_(rotor.propeller) {}

  /// True if the loads depend on the axial inflow and the air density (a propeller), so the model
  /// must supply them; a static rotor ignores both.
  bool depends_on_air() const { return propeller_.has_value(); }

  /// T and Q at rotor speed ω [rad/s], axial inflow V_ax [m/s] (> 0: air enters the disc from the
  /// front, VTOL_SPEC §4) and density ρ [kg/m³].
  template <typename T> RotorLoads<T> Loads(const T& omega, const T& V_ax, const T& rho) const {
    if (!propeller_) return StaticLoads(omega);
    const PropellerLoads<T> l = CalcPropellerLoads<T>(*propeller_, omega, V_ax, rho);
    return {l.thrust, l.torque};
  }

  /// T = k_T ω², Q = k_Q ω² of a rotor that does not depend on the air (!depends_on_air()).
  template <typename T> RotorLoads<T> StaticLoads(const T& omega) const {
    return {k_T_ * omega * omega, k_Q_ * omega * omega};
  }

  /// The static (hover, V_ax = 0) coefficients at density ρ: T = k_T ω², Q = k_Q ω² (a propeller's
  /// k_T = ρ C_T0 D⁴/(4π²), k_Q = ρ C_Q0 D⁵/(4π²), VTOL_SPEC §4).
  double StaticThrustCoefficient(double rho) const {
    return propeller_ ? propeller_->StaticThrustCoefficient(rho) : k_T_;
  }
  double StaticTorqueCoefficient(double rho) const {
    return propeller_ ? propeller_->StaticTorqueCoefficient(rho) : k_Q_;
  }
  /// κ = k_Q/k_T of the static law (independent of the density) [m].
  double TorqueToThrust() const {
    return propeller_ ? propeller_->C_Q[0] * propeller_->diameter / propeller_->C_T[0] : k_Q_ / k_T_;
  }
  /// T(ω, V_ax, ρ) [N].
  double Thrust(double omega, double V_ax, double rho) const { return Loads<double>(omega, V_ax, rho).thrust; }
  /// Shaft power Q ω [W] (k_Q ω³ for a static rotor).
  double ShaftPower(double omega, double V_ax, double rho) const {
    return propeller_ ? Loads(omega, V_ax, rho).torque * omega : k_Q_ * std::pow(omega, 3);
  }
  /// The rotor speed ω ≥ 0 that gives thrust T ≥ 0 at V_ax, ρ [rad/s]: √(T/k_T) for a static rotor;
  /// for a propeller the positive root of ρ [C_T0 D⁴ n² + C_T1 D³ n V_ax + C_T2 D² V_+²] = T in
  /// n = ω/2π (0 if the inflow alone gives T).
  double SpeedForThrust(double thrust, double V_ax, double rho) const;

 private:
  double k_T_, k_Q_;
  std::optional<PropellerParams> propeller_;
};

}  // namespace tiltrotor
