// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The force/moment component interface: the thesis's "modular form" (MODEL_SPEC §3.7).
/// A component reads one ComponentInput and returns its wrench about the CoM in body axes;
/// components never read each other. Public non-virtual entry points, private virtual DoCalc (NVI).
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/types.hpp"
#include "tiltrotor/model/actuator_layout.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

/// Force and moment about the CoM (Bcm), both in body axes B: F_Bcm_B [N], M_Bcm_B [N m].
template <typename T> struct Wrench {
  Vector3<T> F_B = Vector3<T>::Zero();
  Vector3<T> M_B = Vector3<T>::Zero();
  Wrench& operator+=(const Wrench& o) {
    F_B += o.F_B;
    M_B += o.M_B;
    return *this;
  }
};

/// Add a force F_B applied at point r_B (relative to the CoM) to a wrench: F += F_B, M += r × F.
template <typename T>
void AddForceAtPoint(const Eigen::Vector3d& r_B, const Vector3<T>& F_B, Wrench<T>* w) {
  w->F_B += F_B;
  w->M_B += r_B.cross(F_B);
}

/// Per-rotor kinematics, computed once per evaluation (MODEL_SPEC §3.4).
template <typename T> struct RotorKinematics {
  Vector3<T> n_B;      ///< thrust axis (unit), B
  Vector3<T> n_dot_B;  ///< its rate of change in B [1/s]
  T omega;             ///< rotor speed magnitude [rad/s]
  T omega_dot;         ///< its rate [rad/s²]
  T inflow;            ///< axial inflow V_ax,i = (v_a + Ω × r_i)·n_i [m/s] (0 if no rotor needs it)
  T thrust;            ///< T_i along n_i [N] (RotorModel: k_T ω², or the propeller law with inflow)
  T torque;            ///< shaft torque Q_i [N m] (RotorModel)
};

/// Everything a component may read; built once per right-hand-side evaluation.
template <typename T> struct ComponentInput {
  Matrix3<T> R_NB;                          ///< body → inertial rotation
  T z_N;                                    ///< CoM position, z_N (down positive) [m]
  Vector3<T> v_NB_B;                        ///< inertial CoM velocity, B [m/s]
  Vector3<T> w_NB_B;                        ///< body angular velocity Ω, B [rad/s]
  Vector3<T> v_WB_B;                        ///< air-relative velocity v_a = V − R_NBᵀ w_N, B [m/s]
  AirData<T> air;                           ///< ISA at the vehicle's altitude (only if needed)
  std::array<RotorKinematics<T>, 3> rotors; ///< left, right, back
  /// Control-surface deflections η (SurfaceIndex order: left, right elevon) [rad], trailing edge down
  /// positive; zero for a vehicle without surfaces.
  std::array<T, kMaxSurfaces> surfaces;
};

/// Base class of all force/moment components.
template <typename T> class ForceMomentComponent {
 public:
  explicit ForceMomentComponent(std::string name) : name_(std::move(name)) {}
  virtual ~ForceMomentComponent() = default;
  ForceMomentComponent(const ForceMomentComponent&) = delete;
  ForceMomentComponent& operator=(const ForceMomentComponent&) = delete;

  /// Unique component name, as used in configs, logs and `tiltrotor rhs`.
  const std::string& name() const { return name_; }
  /// This component's wrench about the CoM in B.
  Wrench<T> Calc(const ComponentInput<T>& in) const {
    Wrench<T> w;
    DoCalcAndAdd(in, &w);
    return w;
  }
  /// Add this component's wrench to `total` (the hot path: no temporaries).
  void CalcAndAdd(const ComponentInput<T>& in, Wrench<T>* total) const { DoCalcAndAdd(in, total); }
  /// True if the component reads ComponentInput::air (so the model evaluates the atmosphere).
  bool NeedsAirData() const { return DoNeedsAirData(); }

 private:
  virtual void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* total) const = 0;
  virtual bool DoNeedsAirData() const { return false; }
  std::string name_;
};

/// One entry of the component registry (src/model/components.cpp): adding a component is one file
/// in model/components/ and one line in that table.
struct ComponentType {
  std::string_view name;         ///< as in configs (`components:`), logs, CSV columns and `tiltrotor rhs`
  std::string_view description;
  bool default_on;               ///< on unless the vehicle file says otherwise
  /// Controllers add this component's wrench, evaluated on their own model at the measured state, as
  /// a feed-forward (the allocation itself produces thrust and reaction torque; gravity is in the laws).
  bool feed_forward;
  std::unique_ptr<ForceMomentComponent<double>> (*make_double)(const VehicleParams&, const EnvironmentParams&);
  std::unique_ptr<ForceMomentComponent<AutoDiff16>> (*make_autodiff)(const VehicleParams&, const EnvironmentParams&);
};

/// The registry, in evaluation order.
const std::vector<ComponentType>& ComponentTypes();
/// Names of all components the registry knows, in evaluation order.
const std::vector<std::string_view>& ComponentNames();
/// The registry entry called `name`; throws ParameterError listing the valid names if unknown.
const ComponentType& FindComponentType(std::string_view name);

/// Build the enabled components of a vehicle, in registry order.
template <typename T>
std::vector<std::unique_ptr<ForceMomentComponent<T>>> MakeComponents(const VehicleParams& vehicle,
                                                                      const EnvironmentParams& env);

}  // namespace tiltrotor
