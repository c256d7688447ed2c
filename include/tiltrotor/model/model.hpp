// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The tilt-rotor rigid-body model ẋ = f(x, u, u̇) (MODEL_SPEC §3.7), templated on the scalar so the
/// same code gives values (double) and exact Jacobians (AutoDiff16). Immutable after construction:
/// all changing data is passed in, so one Model can be shared by many threads.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tiltrotor/model/actuators.hpp"
#include "tiltrotor/model/component.hpp"
#include "tiltrotor/model/rotor.hpp"

namespace tiltrotor {

/// 13-element integrator state of the rigid body: [p_NB_N (3), v_NB_B (3), q_NB (4), w_NB_B (3)].
template <typename T> using Vector13 = Eigen::Matrix<T, 13, 1>;

/// Index layout of the 12-state interface x = [x y z u v w φ θ ψ p q r] (MODEL_SPEC §2). The inputs
/// are the vehicle's actuator channels (Model::layout(), model/actuator_layout.hpp).
struct StateIndex {
  static constexpr int kPos = 0, kVel = 3, kEuler = 6, kRate = 9;
};
/// State names, as in CSV headers and JSON.
const std::array<const char*, 12>& StateNames();
/// SI units of the 12 states ("m", "m/s", "rad", "rad/s").
const std::array<const char*, 12>& StateUnits();

/// One rotor's operating point: speed, axial inflow, air density and loads.
template <typename T> struct RotorOperatingPoint {
  T omega;   ///< [rad/s]
  T inflow;  ///< V_ax [m/s] (0 when no rotor of the vehicle depends on the air)
  T density; ///< ρ [kg/m³] (0 when the model evaluates no air data)
  RotorLoads<T> loads;
};

/// Body-axis accelerations (V̇, Ω̇) and the total wrench that produced them.
template <typename T> struct BodyDerivatives {
  Vector3<T> v_dot_B;   ///< V̇ [m/s²], (N1)
  Vector3<T> w_dot_B;   ///< Ω̇ [rad/s²], (N2)
};

template <typename T> class Model {
 public:
  /// Validates both parameter sets (throws ParameterError) and builds the enabled components.
  Model(const VehicleParams& vehicle, const EnvironmentParams& env);

  const VehicleParams& vehicle() const { return vehicle_; }
  const EnvironmentParams& environment() const { return env_; }
  /// The enabled components, in evaluation order.
  const std::vector<std::unique_ptr<ForceMomentComponent<T>>>& components() const { return components_; }

  /// The 12-state Euler-angle derivative (K1), (K2), (N1), (N2). `wind_N` is w_I [m/s], NED.
  Vector12<T> EulerDerivative(const Vector12<T>& x, const InputVector<T>& u, const InputVector<T>& u_dot,
                              const Vector3<T>& wind_N) const;
  /// The 13-state quaternion derivative used by the integrators (q̇ = ½ q ⊗ [0, Ω] + normalisation).
  /// u and u̇ are views: the integrators pass their state's actuator block without copying it.
  Vector13<T> QuaternionDerivative(const Vector13<T>& x, const InputView<T>& u, const InputView<T>& u_dot,
                                   const Vector3<T>& wind_N) const;
  /// V̇ and Ω̇ from the rotation, body velocities and the vehicle's NED z.
  BodyDerivatives<T> Body(const Matrix3<T>& R_NB, const Vector3<T>& v_NB_B, const Vector3<T>& w_NB_B,
                          const T& z_N, const InputView<T>& u, const InputView<T>& u_dot,
                          const Vector3<T>& wind_N) const;
  /// Each enabled component's wrench at a 12-state point, in components() order (for logging, plots,
  /// `tiltrotor rhs`; the names are components()[i]->name()).
  std::vector<Wrench<T>> ComponentWrenches(const Vector12<T>& x, const InputVector<T>& u, const InputVector<T>& u_dot,
                                           const Vector3<T>& wind_N) const;
  /// Net rotor spin angular momentum Σ h_i(u) in B; zero if the gyroscopic component is off
  /// (then rotor angular momentum is not modelled). Used by the ZOH jump rule (MODEL_SPEC §2).
  Vector3<T> RotorMomentum(const InputVector<T>& u) const;
  /// Every rotor's operating point at a 12-state point (the inflow, density and loads the components
  /// see), for trims, metrics and outputs.
  std::array<RotorOperatingPoint<T>, 3> RotorOperatingPoints(const Vector12<T>& x, const InputVector<T>& u,
                                                             const Vector3<T>& wind_N) const;
  /// Thrust and torque of every rotor at a 12-state point (RotorOperatingPoints' loads).
  std::array<RotorLoads<T>, 3> RotorLoadsAt(const Vector12<T>& x, const InputVector<T>& u,
                                            const Vector3<T>& wind_N) const;
  /// The vehicle's actuator channels: the order and meaning of every input vector u.
  const ActuatorLayout& layout() const { return layout_; }
  /// Number of input channels (layout().size()).
  int num_inputs() const { return layout_.size(); }
  /// The vehicle's actuator laws (u̇ of the actual positions under a saturated command).
  const ActuatorDynamics& actuators() const { return actuators_; }
  /// The thrust/torque law of rotor i (RotorIndex).
  const RotorModel& rotor(int i) const { return rotor_models_[static_cast<std::size_t>(i)]; }
  /// J⁻¹ (constant, B).
  const Matrix3<T>& inertia_inverse() const { return J_inv_; }

 private:
  ComponentInput<T> MakeInput(const Matrix3<T>& R_NB, const Vector3<T>& v_NB_B, const Vector3<T>& w_NB_B,
                              const T& z_N, const InputView<T>& u, const InputView<T>& u_dot,
                              const Vector3<T>& wind_N) const;

  VehicleParams vehicle_;
  EnvironmentParams env_;
  ActuatorLayout layout_;
  ActuatorDynamics actuators_;
  std::array<RotorModel, 3> rotor_models_;
  bool rotors_need_air_ = false;
  std::vector<std::unique_ptr<ForceMomentComponent<T>>> components_;
  bool needs_air_ = false;
  bool has_gyro_ = false;
  std::array<double, 3> sigma_I_r_{};
  Matrix3<T> J_, J_inv_;
  T inv_mass_;
  AirData<T> air0_;  ///< ISA at the origin altitude (constant_atmosphere)
};

extern template class Model<double>;
extern template class Model<AutoDiff16>;

/// Convert a 13-state quaternion state to the 12-state Euler interface (ψ not wrapped beyond atan2).
Vector12<double> EulerStateFromQuaternionState(const Vector13<double>& s);
/// Convert a 12-state Euler state to the 13-state quaternion state.
Vector13<double> QuaternionStateFromEulerState(const Vector12<double>& x);

}  // namespace tiltrotor
