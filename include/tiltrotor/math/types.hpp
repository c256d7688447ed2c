// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Eigen aliases and the automatic-differentiation scalar used across tiltrotor.
#include <Eigen/Core>
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace tiltrotor {

template <typename T> using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T> using Vector4 = Eigen::Matrix<T, 4, 1>;
template <typename T> using Vector12 = Eigen::Matrix<T, 12, 1>;
template <typename T> using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Number of states of the 12-state interface [x y z u v w phi theta psi p q r].
inline constexpr int kNumStates = 12;

/// Largest number of actuator channels a vehicle may declare (model/actuator_layout.hpp): 3 rotor
/// speeds, 2 tilts and up to 3 control surfaces. It sizes the fixed-capacity vectors below.
inline constexpr int kMaxInputs = 8;

/// An actuator vector (commands, positions, rates) in the order of the vehicle's actuator layout:
/// runtime size = the number of channels (5 for the thesis vehicle, 7 with elevons), stored on the
/// stack (no allocation on the simulator's hot path).
template <typename T> using InputVector = Eigen::Matrix<T, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxInputs, 1>;
/// A read-only view of an actuator vector: an InputVector, or the actuator block of the simulator's
/// integrator state, without a copy (a copy of a runtime-size vector is a memmove call, and the
/// right-hand side of every integrator stage would pay for two; docs/PERFORMANCE.md). A Map, not a
/// `const Eigen::Ref`: that one holds a fallback vector whose destructor alone is a call to free, and
/// it would silently allocate a copy of an expression; a view binds only to contiguous storage.
template <typename T> class InputView : public Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>> {
 public:
  template <typename Derived>
    requires(Derived::ColsAtCompileTime == 1 && Derived::InnerStrideAtCompileTime == 1)
  InputView(const Eigen::DenseBase<Derived>& v)  // NOLINT(google-explicit-constructor): a view converts implicitly
      : Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>(v.derived().data(), v.size()) {}
};
/// A 12 × m matrix over the inputs (B, D of a linearization; m = number of channels).
using InputMatrix12d = Eigen::Matrix<double, 12, Eigen::Dynamic, Eigen::ColMajor, 12, kMaxInputs>;

/// The forward-mode AD scalar of every Jacobian in tiltrotor: 16 derivative directions, a width
/// Eigen vectorises and inlines (with 17, every AD operation became an out-of-line loop and the
/// Jacobian cost 2.5× more; docs/PERFORMANCE.md). A Jacobian with more columns is taken in chunks
/// of 16 directions, one model evaluation each (SeedDirection, ChunkCount).
using AutoDiff16 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;
inline constexpr int kAdWidth = 16;

/// Number of AutoDiff16 passes for `directions` derivative directions.
constexpr int ChunkCount(int directions) { return (directions + kAdWidth - 1) / kAdWidth; }
/// An AutoDiff16 value whose derivative is the unit vector of global direction `d` if the chunk that
/// starts at direction `offset` holds it (offset ≤ d < offset + 16), and zero otherwise (also for d < 0).
inline AutoDiff16 SeedDirection(double value, int d, int offset) {
  AutoDiff16 a(value, AutoDiff16::DerType::Zero());
  if (d >= offset && d < offset + kAdWidth) a.derivatives()[d - offset] = 1.0;
  return a;
}

/// Derivative directions of the 12-state Euler form: f does not depend on the horizontal position
/// x, y (gravity is uniform, the ISA depends on z only, the wind enters f as a value), so those two
/// columns are exactly zero and get no direction (−1); the other 10 states take directions 0–9 and
/// input j direction 10 + j (tests/unit/model/test_model.cpp checks the invariance bit for bit).
/// The thesis vehicle's 5 inputs make 15 directions: one AutoDiff16 pass.
constexpr int StateDirection(int i) { return i < 2 ? -1 : i - 2; }
constexpr int InputDirection(int j) { return kNumStates - 2 + j; }
/// Number of Euler-form directions for `num_inputs` inputs.
constexpr int EulerDirections(int num_inputs) { return kNumStates - 2 + num_inputs; }

/// An Euler-form point (x, u) as AutoDiff16 values.
struct EulerPointAd {
  Vector12<AutoDiff16> x;
  InputVector<AutoDiff16> u;
};
/// (x0, u0) seeded for the pass that starts at direction `offset` (StateDirection, InputDirection).
inline EulerPointAd SeedEulerPoint(const Vector12<double>& x0, const InputVector<double>& u0, int offset) {
  EulerPointAd p;
  p.u.resize(u0.size());
  for (int i = 0; i < 12; ++i) p.x[i] = SeedDirection(x0[i], StateDirection(i), offset);
  for (int j = 0; j < u0.size(); ++j) p.u[j] = SeedDirection(u0[j], InputDirection(j), offset);
  return p;
}

/// Plain value of a scalar (identity for double, `.value()` for AutoDiff).
inline double ValueOf(double x) { return x; }
template <typename D> double ValueOf(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

}  // namespace tiltrotor
