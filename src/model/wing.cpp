// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/wing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "tiltrotor/math/units.hpp"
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

namespace {
using S = WingNumber::Sign;
constexpr WingNumber kWingNumbers[] = {
    {"area_m2", &WingParams::area, true, S::kPositive, "the reference (planform) area S > 0 m^2"},
    {"span_m", &WingParams::span, true, S::kPositive, "the span b > 0 m"},
    {"efficiency", &WingParams::efficiency, true, S::kPositive, "the span efficiency e, 0 < e <= 1"},
    {"C_L_0", &WingParams::C_L_0, false, S::kAny, "the lift coefficient at alpha = 0"},
    {"C_L_alpha_per_rad", &WingParams::C_L_alpha, true, S::kAny, "the lift-curve slope C_L_alpha in 1/rad"},
    {"C_L_q", &WingParams::C_L_q, false, S::kAny, "the pitch-rate derivative C_L_q (of c q/(2V))"},
    {"C_L_eta_per_rad", &WingParams::C_L_eta, false, S::kAny, "the elevator lift derivative in 1/rad"},
    {"C_D_p", &WingParams::C_D_p, true, S::kNonNegative, "the parasitic drag coefficient C_D_p >= 0"},
    {"C_D_eta_per_rad", &WingParams::C_D_eta, false, S::kNonNegative, "the elevon drag derivative >= 0 in 1/rad"},
    {"stall_rate_per_rad", &WingParams::stall_rate, true, S::kPositive, "the stall-blend rate M > 0 in 1/rad"},
    {"stall_angle_deg", &WingParams::stall_angle, true, S::kPositive, "the stall angle alpha_0 in (0, 45) deg",
     kDegToRad},
    {"C_N_90", &WingParams::C_N_90, true, S::kNonNegative, "the flat-plate normal-force coefficient >= 0"},
    {"C_m_0", &WingParams::C_m_0, false, S::kAny, "the pitching-moment coefficient at alpha = 0"},
    {"C_m_alpha_per_rad", &WingParams::C_m_alpha, false, S::kAny, "C_m_alpha in 1/rad"},
    {"C_m_q", &WingParams::C_m_q, false, S::kAny, "the pitch damping C_m_q (of c q/(2V))"},
    {"C_m_eta_per_rad", &WingParams::C_m_eta, false, S::kAny, "the elevator moment derivative in 1/rad"},
    {"C_Y_beta_per_rad", &WingParams::C_Y_beta, false, S::kAny, "C_Y_beta in 1/rad"},
    {"C_Y_p", &WingParams::C_Y_p, false, S::kAny, "C_Y_p (of b p/(2V))"},
    {"C_Y_r", &WingParams::C_Y_r, false, S::kAny, "C_Y_r (of b r/(2V))"},
    {"C_l_beta_per_rad", &WingParams::C_l_beta, false, S::kAny, "the dihedral effect C_l_beta in 1/rad"},
    {"C_l_p", &WingParams::C_l_p, false, S::kAny, "the roll damping C_l_p (of b p/(2V))"},
    {"C_l_r", &WingParams::C_l_r, false, S::kAny, "C_l_r (of b r/(2V))"},
    {"C_l_eta_per_rad", &WingParams::C_l_eta, false, S::kAny, "the aileron roll derivative in 1/rad"},
    {"C_n_beta_per_rad", &WingParams::C_n_beta, false, S::kAny, "the weathercock stability C_n_beta in 1/rad"},
    {"C_n_p", &WingParams::C_n_p, false, S::kAny, "C_n_p (of b p/(2V))"},
    {"C_n_r", &WingParams::C_n_r, false, S::kAny, "the yaw damping C_n_r (of b r/(2V))"},
    {"C_n_eta_per_rad", &WingParams::C_n_eta, false, S::kAny, "the aileron yaw derivative in 1/rad"},
};
}  // namespace

std::span<const WingNumber> WingNumbers() { return kWingNumbers; }

const WingNumber* FindWingNumber(std::string_view key) {
  for (const WingNumber& n : kWingNumbers)
    if (n.key == key) return &n;
  return nullptr;
}

std::string WingField(std::string_view key) {
  constexpr std::pair<std::string_view, std::string_view> kFields[] = {
      {"area_m2", "area"}, {"span_m", "span"}, {"stall_rate_per_rad", "stall_rate"}, {"stall_angle_deg", "stall_angle"}};
  for (const auto& [k, f] : kFields)
    if (k == key) return "wing." + std::string(f);
  std::string f(key);
  if (f.ends_with("_per_rad")) f.resize(f.size() - 8);
  return "wing." + f;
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
