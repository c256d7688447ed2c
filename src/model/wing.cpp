// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/wing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

void RequireFinite(const std::string& field, double v) {
  if (!std::isfinite(v)) throw ParameterError(field, fmt::format("value {} is not a finite number", v));
}

}  // namespace

void WingParams::Validate(const std::string& prefix) const {
  const std::pair<const char*, double> numbers[] = {
      {"area", area},         {"span", span},           {"efficiency", efficiency}, {"C_L_0", C_L_0},
      {"C_L_alpha", C_L_alpha}, {"C_L_q", C_L_q},       {"C_L_eta", C_L_eta},       {"C_D_p", C_D_p},
      {"C_D_eta", C_D_eta},   {"stall_rate", stall_rate}, {"stall_angle", stall_angle}, {"C_N_90", C_N_90},
      {"C_m_0", C_m_0},       {"C_m_alpha", C_m_alpha}, {"C_m_q", C_m_q},           {"C_m_eta", C_m_eta},
      {"C_Y_beta", C_Y_beta}, {"C_Y_p", C_Y_p},         {"C_Y_r", C_Y_r},           {"C_l_beta", C_l_beta},
      {"C_l_p", C_l_p},       {"C_l_r", C_l_r},         {"C_l_eta", C_l_eta},       {"C_n_beta", C_n_beta},
      {"C_n_p", C_n_p},       {"C_n_r", C_n_r},         {"C_n_eta", C_n_eta}};
  for (const auto& [name, value] : numbers) RequireFinite(prefix + name, value);
  for (int i = 0; i < 3; ++i) RequireFinite(fmt::format("{}r_ac_B[{}]", prefix, i), r_ac_B[i]);

  if (!(area > 0)) throw ParameterError(prefix + "area", fmt::format("value {} m^2 must be > 0", area));
  if (!(span > 0)) throw ParameterError(prefix + "span", fmt::format("value {} m must be > 0", span));
  if (!(efficiency > 0 && efficiency <= 1))
    throw ParameterError(prefix + "efficiency", fmt::format("value {} must be in (0, 1]", efficiency));
  if (!(stall_rate > 0))
    throw ParameterError(prefix + "stall_rate", fmt::format("value {} 1/rad must be > 0", stall_rate));
  if (!(stall_angle > 0 && stall_angle < std::numbers::pi / 4))
    throw ParameterError(prefix + "stall_angle",
                         fmt::format("value {} rad ({} deg) must be in (0, 45 deg)", stall_angle,
                                     stall_angle * 180 / std::numbers::pi));
  if (!(C_N_90 >= 0)) throw ParameterError(prefix + "C_N_90", fmt::format("value {} must be >= 0", C_N_90));
}

MaxLiftCoefficient CalcMaxLiftCoefficient(const WingParams& p) {
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const auto C_L = [&p](double alpha) { return CalcWingCoefficients<double>(p, alpha).C_L; };
  const auto dC_L = [&p](double alpha) {
    return CalcWingCoefficients<Dual>(p, Dual(alpha, Eigen::Matrix<double, 1, 1>::Ones())).C_L.derivatives()[0];
  };
  const double hi = std::min(p.stall_angle + 10.0 / p.stall_rate, std::numbers::pi / 2);
  constexpr int kGrid = 4000;
  int best = 0;
  double best_value = C_L(0.0);
  for (int i = 1; i <= kGrid; ++i) {
    const double value = C_L(hi * i / kGrid);
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  if (best == 0 || best == kGrid) return {best_value, hi * best / kGrid};  // the maximum is at an end
  // C_L rises at grid point best − 1 and falls at best + 1: bisect dC_L/dα = 0 between them.
  double lo_a = hi * (best - 1) / kGrid, hi_a = hi * (best + 1) / kGrid;
  if (!(dC_L(lo_a) > 0 && dC_L(hi_a) < 0)) return {best_value, hi * best / kGrid};
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo_a + hi_a);
    if (mid <= lo_a || mid >= hi_a) break;  // adjacent doubles
    (dC_L(mid) > 0 ? lo_a : hi_a) = mid;
  }
  const double alpha = C_L(lo_a) >= C_L(hi_a) ? lo_a : hi_a;
  return {C_L(alpha), alpha};
}

}  // namespace tiltrotor
