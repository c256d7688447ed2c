// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/allocation.hpp"

#include <algorithm>
#include <cmath>

namespace tiltrotor {
namespace {

// Rows of W = [Fx, Fz, Mx, My, Mz] in each priority group (1 = keep first).
const Vector5<double> kGroup1 = (Vector5<double>() << 0, 1, 1, 1, 0).finished();
const Vector5<double> kGroup2 = (Vector5<double>() << 0, 0, 0, 0, 1).finished();
const Vector5<double> kGroup3 = (Vector5<double>() << 1, 0, 0, 0, 0).finished();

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

Allocator::Allocator(const VehicleParams& vehicle) : vehicle_(vehicle), B5_(VirtualInputMatrix(vehicle)) {
  vehicle_.Validate();
  const Eigen::FullPivLU<Matrix5d> lu(B5_);
  if (!lu.isInvertible()) throw ParameterError("rotors", "the virtual-input matrix B5 is singular for this layout");
  B5_inv_ = lu.inverse();
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = vehicle.rotors[i];
    T_min_[i] = r.k_T * r.omega_min * r.omega_min;
    T_max_[i] = r.k_T * r.omega_max * r.omega_max;
  }
}

bool Allocator::Feasible(const Vector5<double>& v) const {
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

Vector5<double> Allocator::Clamp(const Vector5<double>& v) const {
  Vector5<double> c = v;
  for (int j = 0; j < 2; ++j) {
    const double T = std::clamp(std::hypot(v[2 * j], v[2 * j + 1]), T_min_[j], T_max_[j]);
    const double d = std::clamp(std::atan2(v[2 * j], v[2 * j + 1]), vehicle_.tilt.delta_min, vehicle_.tilt.delta_max);
    c[2 * j] = T * std::sin(d);
    c[2 * j + 1] = T * std::cos(d);
  }
  c[4] = std::clamp(v[4], T_min_[kBack], T_max_[kBack]);
  return c;
}

Allocation Allocator::Allocate(const Vector5<double>& W) const {
  Allocation a;
  const Vector5<double> W1 = W.cwiseProduct(kGroup1), W2 = W.cwiseProduct(kGroup2), W3 = W.cwiseProduct(kGroup3);
  auto v_of = [&](const Vector5<double>& w) { return Vector5<double>(B5_inv_ * w); };
  if (Feasible(v_of(W))) {
    a.v = v_of(W);
  } else if (Feasible(v_of(W1 + W2))) {  // drop part of Fx
    const double s = LargestFeasible([&](double k) { return Feasible(v_of(W1 + W2 + k * W3)); });
    a.v = v_of(W1 + W2 + s * W3);
  } else if (Feasible(v_of(W1))) {  // no Fx, part of Mz
    const double s = LargestFeasible([&](double k) { return Feasible(v_of(W1 + k * W2)); });
    a.v = v_of(W1 + s * W2);
  } else {  // keep Fz, scale roll/pitch moments, then clamp each rotor
    Vector5<double> Wz = Vector5<double>::Zero();
    Wz[1] = W[1];
    const Vector5<double> Wm = W1 - Wz;
    const double s = Feasible(v_of(Wz)) ? LargestFeasible([&](double k) { return Feasible(v_of(Wz + k * Wm)); }) : 0.0;
    a.v = Clamp(v_of(Wz + s * Wm));
  }
  a.wrench = B5_ * a.v;
  const double norm = W.norm();
  a.reduction = norm > 0 ? (W - a.wrench).norm() / norm : 0.0;
  a.saturated = a.reduction > 1e-9;
  a.u = InputsFromVirtual(vehicle_, a.v);
  for (int i = 0; i < 3; ++i)
    a.u[i] = std::clamp(a.u[i], vehicle_.rotors[i].omega_min, vehicle_.rotors[i].omega_max);  // rounding only
  return a;
}

}  // namespace tiltrotor
