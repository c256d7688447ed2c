// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/trim.hpp"

#include <fmt/format.h>

#include <cmath>

namespace tiltrotor {

Matrix5d VirtualInputMatrix(const VehicleParams& v) {
  Matrix5d B = Matrix5d::Zero();  // rows Fx, Fz, Mx, My, Mz
  const bool react = v.components.rotor_reaction;
  for (int j = 0; j < 2; ++j) {
    const RotorParams& r = v.rotors[j];
    const double sk = react ? r.sigma * r.k_Q / r.k_T : 0.0;
    const Eigen::Vector3d& p = r.position_B;
    B.col(2 * j) << 1, 0, -sk, p.z(), -p.y();        // X_j
    B.col(2 * j + 1) << 0, -1, -p.y(), p.x(), sk;    // Z_j
  }
  const RotorParams& b = v.rotors[kBack];
  B.col(4) << 0, -1, -b.position_B.y(), b.position_B.x(), react ? b.sigma * b.k_Q / b.k_T : 0.0;
  return B;
}

Vector5<double> InputsFromVirtual(const VehicleParams& vehicle, const Vector5<double>& v) {
  Vector5<double> u;
  for (int j = 0; j < 2; ++j) {
    const double T = std::hypot(v[2 * j], v[2 * j + 1]);
    u[j] = std::sqrt(T / vehicle.rotors[j].k_T);
    u[3 + j] = std::atan2(v[2 * j], v[2 * j + 1]);
  }
  u[kBack] = std::sqrt(std::max(v[4], 0.0) / vehicle.rotors[kBack].k_T);
  return u;
}

HoverTrim SolveHoverTrim(const Model<double>& model, double psi, const Eigen::Vector3d& p_N, double theta) {
  const VehicleParams& veh = model.vehicle();
  if (!veh.components.rotor_thrust) throw TrimError("the rotor_thrust component is disabled: no hover trim exists");
  for (int i = 0; i < 3; ++i)
    if (!(veh.rotors[i].k_T > 0))
      throw TrimError(fmt::format("rotor {} has k_T = 0: no hover trim exists", kRotorNames[i]));
  const double mg = veh.mass * (veh.components.gravity ? model.environment().gravity : 0.0);
  const Matrix5d B5 = VirtualInputMatrix(veh);
  Vector5<double> w;
  w << mg * std::sin(theta), -mg * std::cos(theta), 0, 0, 0;
  const Eigen::FullPivLU<Matrix5d> lu(B5);
  if (!lu.isInvertible()) throw TrimError("the virtual-input matrix B5 is singular for this rotor layout");
  HoverTrim trim;
  trim.v = lu.solve(w);
  const double Tb = trim.v[4];
  if (Tb < 0)
    throw TrimError(fmt::format("hover needs tail thrust {:.4g} N < 0: the CoM is not between the front-rotor "
                                "station and the tail rotor, so no hover trim exists", Tb));
  trim.u = InputsFromVirtual(veh, trim.v);
  for (int j = 0; j < 2; ++j)
    if (trim.v[2 * j + 1] <= 0)
      throw TrimError(fmt::format("hover needs a downward thrust component on the {} rotor: no hover trim exists",
                                  kRotorNames[j]));
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = veh.rotors[i];
    if (trim.u[i] > r.omega_max)
      throw TrimError(fmt::format("{} rotor: thrust needed {:.4g} N exceeds the rotor limit {:.4g} N "
                                  "(omega {:.1f} > omega_max {:.1f} rad/s)",
                                  kRotorNames[i], r.k_T * trim.u[i] * trim.u[i],
                                  r.k_T * r.omega_max * r.omega_max, trim.u[i], r.omega_max));
  }
  for (int j = 3; j < 5; ++j)
    if (trim.u[j] < veh.tilt.delta_min || trim.u[j] > veh.tilt.delta_max)
      throw TrimError(fmt::format("{} tilt {:.4g} deg is outside the servo range [{:.4g}, {:.4g}] deg",
                                  kRotorNames[j - 3], trim.u[j] * 180 / M_PI, veh.tilt.delta_min * 180 / M_PI,
                                  veh.tilt.delta_max * 180 / M_PI));
  trim.x.setZero();
  trim.x.segment<3>(StateIndex::kPos) = p_N;
  trim.x[7] = theta;
  trim.x[8] = psi;
  const Vector12<double> f =
      model.EulerDerivative(trim.x, trim.u, Vector5<double>::Zero(), Eigen::Vector3d::Zero());
  trim.residual = f.lpNorm<Eigen::Infinity>();
  return trim;
}

}  // namespace tiltrotor
