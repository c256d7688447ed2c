// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/model.hpp"

#include <new>

#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/components/rotor_gyroscopic.hpp"

namespace tiltrotor {

const std::array<const char*, 12>& StateNames() {
  static const std::array<const char*, 12> n{"x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r"};
  return n;
}
const std::array<const char*, 12>& StateUnits() {
  static const std::array<const char*, 12> u{"m",   "m",   "m",   "m/s",   "m/s",   "m/s",
                                             "rad", "rad", "rad", "rad/s", "rad/s", "rad/s"};
  return u;
}

template <typename T>
Model<T>::Model(const VehicleParams& vehicle, const EnvironmentParams& env)
    : vehicle_(vehicle),
      env_(env),
      layout_(vehicle),
      actuators_(layout_),
      rotor_models_{RotorModel(vehicle.rotors[0]), RotorModel(vehicle.rotors[1]), RotorModel(vehicle.rotors[2])} {
  vehicle_.Validate();
  env_.Validate();
  components_ = MakeComponents<T>(vehicle_, env_);
  for (const RotorModel& r : rotor_models_) rotors_need_air_ = rotors_need_air_ || r.depends_on_air();
  needs_air_ = rotors_need_air_;
  for (const auto& c : components_) needs_air_ = needs_air_ || c->NeedsAirData();
  has_gyro_ = vehicle_.components.On("rotor_gyroscopic");
  for (int i = 0; i < 3; ++i) sigma_I_r_[i] = vehicle_.rotors[i].sigma * vehicle_.rotors[i].inertia;
  J_ = vehicle_.inertia.cast<T>();
  J_inv_ = vehicle_.inertia.inverse().cast<T>();
  inv_mass_ = T(1.0 / vehicle_.mass);
  air0_ = IsaAtmosphere<T>(T(env_.origin_altitude));
}

template <typename T>
ComponentInput<T> Model<T>::MakeInput(const Matrix3<T>& R_NB, const Vector3<T>& v_NB_B, const Vector3<T>& w_NB_B,
                                      const T& z_N, const InputView<T>& u, const InputView<T>& u_dot,
                                      const Vector3<T>& wind_N) const {
  using std::cos;
  using std::sin;
  ComponentInput<T> in;
  in.R_NB = R_NB;
  in.z_N = z_N;
  in.v_NB_B = v_NB_B;
  in.w_NB_B = w_NB_B;
  in.v_WB_B = v_NB_B - R_NB.transpose() * wind_N;
  // Constructed in place (the ISA writes into in.air): assigned, its result went through a temporary
  // whose one-by-one stores the copy read back as a vector, waiting for them to retire.
  if (needs_air_)
    ::new (&in.air) AirData<T>(env_.constant_atmosphere ? air0_ : IsaAtmosphere<T>(env_.origin_altitude - z_N));
  for (int j = 0; j < 2; ++j) {  // front rotors tilt about −y_B: n = [sδ, 0, −cδ], ṅ = δ̇ [cδ, 0, sδ]
    const int k = layout_.tilt(j);
    const T s = sin(u[k]), c = cos(u[k]);
    const T& dd = u_dot[k];
    in.rotors[j].n_B << s, T(0), -c;
    if (IsExactZero(dd))  // held tilt (always in a linearization): ṅ = 0 exactly, without the products
      in.rotors[j].n_dot_B.setZero();
    else
      in.rotors[j].n_dot_B << dd * c, T(0), dd * s;
  }
  in.rotors[kBack].n_B << T(0), T(0), T(-1);
  in.rotors[kBack].n_dot_B.setZero();
  for (int i = 0; i < 3; ++i) {
    RotorKinematics<T>& rk = in.rotors[i];
    const int k = layout_.omega(i);
    rk.omega = u[k];
    rk.omega_dot = u_dot[k];
    if (rotors_need_air_) {  // axial inflow at the hub, V_ax = (v_a + Ω × r_i) · n_i (VTOL_SPEC §4)
      const Vector3<T> v_hub = in.v_WB_B + w_NB_B.cross(vehicle_.rotors[i].position_B);
      rk.inflow = v_hub.dot(rk.n_B);
      const RotorLoads<T> l = rotor_models_[i].Loads(rk.omega, rk.inflow, in.air.density);
      rk.thrust = l.thrust;
      rk.torque = l.torque;
    } else {
      rk.inflow = T(0);
      const RotorLoads<T> l = rotor_models_[i].StaticLoads(rk.omega);
      rk.thrust = l.thrust;
      rk.torque = l.torque;
    }
  }
  for (int k = 0; k < kMaxSurfaces; ++k) in.surfaces[k] = k < layout_.num_surfaces() ? u[layout_.surface(k)] : T(0);
  return in;
}

template <typename T>
BodyDerivatives<T> Model<T>::Body(const Matrix3<T>& R_NB, const Vector3<T>& v_NB_B, const Vector3<T>& w_NB_B,
                                  const T& z_N, const InputView<T>& u, const InputView<T>& u_dot,
                                  const Vector3<T>& wind_N) const {
  const ComponentInput<T> in = MakeInput(R_NB, v_NB_B, w_NB_B, z_N, u, u_dot, wind_N);
  Wrench<T> total;
  for (const auto& c : components_) c->CalcAndAdd(in, &total);
  BodyDerivatives<T> d;
  d.v_dot_B = total.F_B * inv_mass_ - w_NB_B.cross(v_NB_B);                  // (N1)
  d.w_dot_B = J_inv_ * (total.M_B - w_NB_B.cross(Vector3<T>(J_ * w_NB_B)));  // (N2)
  return d;
}

template <typename T>
Vector12<T> Model<T>::EulerDerivative(const Vector12<T>& x, const InputVector<T>& u, const InputVector<T>& u_dot,
                                      const Vector3<T>& wind_N) const {
  const T &phi = x[6], &theta = x[7], &psi = x[8];
  const Matrix3<T> R = RotationFromEuler(phi, theta, psi);
  const Vector3<T> v = x.template segment<3>(StateIndex::kVel);
  const Vector3<T> w = x.template segment<3>(StateIndex::kRate);
  const BodyDerivatives<T> d = Body(R, v, w, x[2], u, u_dot, wind_N);
  Vector12<T> xd;
  xd.template segment<3>(StateIndex::kPos) = R * v;                                  // (K1)
  xd.template segment<3>(StateIndex::kVel) = d.v_dot_B;                              // (N1)
  xd.template segment<3>(StateIndex::kEuler) = EulerRateMatrix(phi, theta) * w;      // (K2)
  xd.template segment<3>(StateIndex::kRate) = d.w_dot_B;                             // (N2)
  return xd;
}

template <typename T>
Vector13<T> Model<T>::QuaternionDerivative(const Vector13<T>& x, const InputView<T>& u, const InputView<T>& u_dot,
                                           const Vector3<T>& wind_N) const {
  const Vector4<T> q = x.template segment<4>(6);
  const Matrix3<T> R = RotationFromQuaternion(q);
  const Vector3<T> v = x.template segment<3>(3);
  const Vector3<T> w = x.template segment<3>(10);
  const BodyDerivatives<T> d = Body(R, v, w, x[2], u, u_dot, wind_N);
  Vector13<T> xd;
  xd.template segment<3>(0) = R * v;
  xd.template segment<3>(3) = d.v_dot_B;
  xd.template segment<4>(6) = tiltrotor::QuaternionDerivative(q, w);
  xd.template segment<3>(10) = d.w_dot_B;
  return xd;
}

template <typename T>
std::vector<Wrench<T>> Model<T>::ComponentWrenches(const Vector12<T>& x, const InputVector<T>& u, const InputVector<T>& u_dot,
                                                   const Vector3<T>& wind_N) const {
  const Matrix3<T> R = RotationFromEuler(x[6], x[7], x[8]);
  const ComponentInput<T> in = MakeInput(R, x.template segment<3>(StateIndex::kVel),
                                         x.template segment<3>(StateIndex::kRate), x[2], u, u_dot, wind_N);
  std::vector<Wrench<T>> out;
  out.reserve(components_.size());
  for (const auto& c : components_) out.push_back(c->Calc(in));
  return out;
}

template <typename T> Vector3<T> Model<T>::RotorMomentum(const InputVector<T>& u) const {
  if (!has_gyro_) return Vector3<T>::Zero();
  const InputVector<T> u_dot = InputVector<T>::Zero(u.size());  // stored: a view binds only to storage
  const ComponentInput<T> in = MakeInput(Matrix3<T>::Identity(), Vector3<T>::Zero(), Vector3<T>::Zero(), T(0), u,
                                         u_dot, Vector3<T>::Zero());
  return RotorAngularMomentum<T>(sigma_I_r_, in.rotors);
}

template <typename T>
std::array<RotorOperatingPoint<T>, 3> Model<T>::RotorOperatingPoints(const Vector12<T>& x, const InputVector<T>& u,
                                                                     const Vector3<T>& wind_N) const {
  const Matrix3<T> R = RotationFromEuler(x[6], x[7], x[8]);
  const InputVector<T> u_dot = InputVector<T>::Zero(u.size());  // stored: a view binds only to storage
  const ComponentInput<T> in = MakeInput(R, x.template segment<3>(StateIndex::kVel),
                                         x.template segment<3>(StateIndex::kRate), x[2], u, u_dot, wind_N);
  std::array<RotorOperatingPoint<T>, 3> ops;
  for (int i = 0; i < 3; ++i) {
    const RotorKinematics<T>& rk = in.rotors[i];
    ops[i] = {rk.omega, rk.inflow, needs_air_ ? in.air.density : T(0), {rk.thrust, rk.torque}};
  }
  return ops;
}

template <typename T>
std::array<RotorLoads<T>, 3> Model<T>::RotorLoadsAt(const Vector12<T>& x, const InputVector<T>& u,
                                                     const Vector3<T>& wind_N) const {
  const std::array<RotorOperatingPoint<T>, 3> ops = RotorOperatingPoints(x, u, wind_N);
  return {ops[0].loads, ops[1].loads, ops[2].loads};
}

template class Model<double>;
template class Model<AutoDiff16>;

Vector12<double> EulerStateFromQuaternionState(const Vector13<double>& s) {
  Vector12<double> x;
  x.segment<3>(0) = s.segment<3>(0);
  x.segment<3>(3) = s.segment<3>(3);
  const Vector4<double> q = s.segment<4>(6).normalized();
  x.segment<3>(6) = EulerFromRotation(RotationFromQuaternion(q));
  x.segment<3>(9) = s.segment<3>(10);
  return x;
}

Vector13<double> QuaternionStateFromEulerState(const Vector12<double>& x) {
  Vector13<double> s;
  s.segment<3>(0) = x.segment<3>(0);
  s.segment<3>(3) = x.segment<3>(3);
  s.segment<4>(6) = QuaternionFromEuler(x[6], x[7], x[8]);
  s.segment<3>(10) = x.segment<3>(9);
  return s;
}

}  // namespace tiltrotor
