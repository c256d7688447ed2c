// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/allocation.hpp"

#include <algorithm>
#include <cmath>

#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/model/rotor.hpp"

namespace tiltrotor {
namespace {

// Rows of W = [Fx, Fz, Mx, My, Mz] in each priority group (1 = keep first).
const VirtualVector kGroup1 = (VirtualVector() << 0, 1, 1, 1, 0).finished();
const VirtualVector kGroup2 = (VirtualVector() << 0, 0, 0, 0, 1).finished();
const VirtualVector kGroup3 = (VirtualVector() << 1, 0, 0, 0, 0).finished();

/// Largest s in [0, 1] with feasible(s), assuming feasible(0) (bisection to 1e-6).
template <typename F> double LargestFeasible(const F& feasible) {
  if (feasible(1.0)) return 1.0;
  double lo = 0, hi = 1;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

Allocator::Allocator(const VehicleParams& vehicle, const EnvironmentParams& env)
    : vehicle_(vehicle),
      layout_(vehicle),
      rho_(IsaAtmosphere<double>(env.origin_altitude).density),
      B5_(VirtualInputMatrix(vehicle)) {
  vehicle_.Validate();
  const Eigen::FullPivLU<Matrix5d> lu(B5_);
  if (!lu.isInvertible()) throw ParameterError("rotors", "the virtual-input matrix B5 is singular for this layout");
  B5_inv_ = lu.inverse();
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = vehicle.rotors[i];
    const RotorModel rotor(r);
    T_min_[i] = rotor.Thrust(r.omega_min, 0.0, rho_);
    T_max_[i] = rotor.Thrust(r.omega_max, 0.0, rho_);
  }
}

bool Allocator::Feasible(const VirtualVector& v) const {
  for (int j = 0; j < 2; ++j) {
    const double T = std::hypot(v[2 * j], v[2 * j + 1]);
    if (T < T_min_[j] - 1e-12 || T > T_max_[j] * (1 + 1e-12)) return false;
    if (T > 0) {
      const double d = std::atan2(v[2 * j], v[2 * j + 1]);
      if (d < vehicle_.tilt.delta_min - 1e-12 || d > vehicle_.tilt.delta_max + 1e-12) return false;
    }
  }
  return v[4] >= T_min_[kBack] - 1e-12 && v[4] <= T_max_[kBack] * (1 + 1e-12);
}

VirtualVector Allocator::Clamp(const VirtualVector& v) const {
  VirtualVector c = v;
  for (int j = 0; j < 2; ++j) {
    const double T = std::clamp(std::hypot(v[2 * j], v[2 * j + 1]), T_min_[j], T_max_[j]);
    const double d = std::clamp(std::atan2(v[2 * j], v[2 * j + 1]), vehicle_.tilt.delta_min, vehicle_.tilt.delta_max);
    c[2 * j] = T * std::sin(d);
    c[2 * j + 1] = T * std::cos(d);
  }
  c[4] = std::clamp(v[4], T_min_[kBack], T_max_[kBack]);
  return c;
}

Allocation Allocator::Allocate(const VirtualVector& W) const {
  Allocation a;
  const VirtualVector W1 = W.cwiseProduct(kGroup1), W2 = W.cwiseProduct(kGroup2), W3 = W.cwiseProduct(kGroup3);
  auto v_of = [&](const VirtualVector& w) { return VirtualVector(B5_inv_ * w); };
  if (Feasible(v_of(W))) {
    a.v = v_of(W);
  } else if (Feasible(v_of(W1 + W2))) {  // drop part of Fx
    const double s = LargestFeasible([&](double k) { return Feasible(v_of(W1 + W2 + k * W3)); });
    a.v = v_of(W1 + W2 + s * W3);
  } else if (Feasible(v_of(W1))) {  // no Fx, part of Mz
    const double s = LargestFeasible([&](double k) { return Feasible(v_of(W1 + k * W2)); });
    a.v = v_of(W1 + s * W2);
  } else {  // keep Fz, scale roll/pitch moments, then clamp each rotor
    VirtualVector Wz = VirtualVector::Zero();
    Wz[1] = W[1];
    const VirtualVector Wm = W1 - Wz;
    const double s = Feasible(v_of(Wz)) ? LargestFeasible([&](double k) { return Feasible(v_of(Wz + k * Wm)); }) : 0.0;
    a.v = Clamp(v_of(Wz + s * Wm));
  }
  a.wrench = B5_ * a.v;
  const double norm = W.norm();
  a.reduction = norm > 0 ? (W - a.wrench).norm() / norm : 0.0;
  a.saturated = a.reduction > 1e-9;
  a.u = InputsFromVirtual(vehicle_, layout_, a.v, rho_);
  for (int i = 0; i < 3; ++i) {
    const ActuatorChannel& c = layout_[layout_.omega(i)];
    a.u[layout_.omega(i)] = std::clamp(a.u[layout_.omega(i)], c.min, c.max);  // rounding only
  }
  return a;
}

}  // namespace tiltrotor
