// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor {
namespace {

/// The command normalised to [0, 1] per channel by the actuator ranges.
InputVector<double> Normalised(const ActuatorLayout& layout, const InputVector<double>& u) {
  InputVector<double> n(layout.size());
  for (int i = 0; i < layout.size(); ++i) n[i] = (u[i] - layout[i].min) / (layout[i].max - layout[i].min);
  return n;
}

}  // namespace

void MetricOptions::Validate() const {
  const auto check = [](const char* field, double value) {
    if (!(value > 0 && std::isfinite(value)))
      throw ParameterError(field, fmt::format("value {} must be a finite number > 0", value));
  };
  check("settle_position", settle_position);
  check("settle_yaw", settle_yaw);
  check("stable_position", stable_position);
  check("stable_rate", stable_rate);
  check("stable_attitude", stable_attitude);
  check("final_window", final_window);
}

double ShaftPower(const Model<double>& plant, const Sample& s) {
  double power = 0;
  const auto ops = plant.RotorOperatingPoints(s.x, s.u_actual, s.wind_N);
  for (int k = 0; k < 3; ++k) power += plant.rotor(k).ShaftPower(ops[k].omega, ops[k].inflow, ops[k].density);
  return power;
}

std::span<const FlightMetricField> FlightMetricFields() {
  static constexpr FlightMetricField kFields[] = {
      {"settle_time_s", &FlightMetrics::settle_time_s, "settling time [s] (NaN: never settles)"},
      {"overshoot_m", &FlightMetrics::overshoot_m, "overshoot [m]"},
      {"rms_position_error_m", &FlightMetrics::rms_position_error_m, "RMS position error [m]"},
      {"max_position_error_m", &FlightMetrics::max_position_error_m, "largest position error [m]"},
      {"final_position_error_m", &FlightMetrics::final_position_error_m, "final position error [m]"},
      {"rms_yaw_error_deg", &FlightMetrics::rms_yaw_error_deg, "RMS heading error [deg]"},
      {"max_attitude_deg", &FlightMetrics::max_attitude_deg, "largest |roll| or |pitch| [deg]"},
      {"saturation_fraction", &FlightMetrics::saturation_fraction, "fraction of control updates that saturated"},
      {"max_saturation", &FlightMetrics::max_saturation, "largest fraction of a command that was cut"},
      {"control_effort", &FlightMetrics::control_effort, "normalised RMS command deviation"},
      {"command_variation_per_s", &FlightMetrics::command_variation_per_s,
       "normalised command total variation per second"},
      {"energy_J", &FlightMetrics::energy_J, "rotor shaft energy [J]"},
  };
  return kFields;
}

const FlightMetricField* FindFlightMetric(std::string_view name) {
  for (const FlightMetricField& f : FlightMetricFields())
    if (f.name == name) return &f;
  return nullptr;
}

FlightMetrics ComputeMetrics(const SimulationResult& result, const std::vector<ReferenceSample>& reference,
                             const ControllerStats& stats, const Model<double>& plant, const MetricOptions& o) {
  if (reference.size() != result.samples.size())
    throw std::invalid_argument(fmt::format("ComputeMetrics: {} reference samples for {} logged samples",
                                            reference.size(), result.samples.size()));
  FlightMetrics m;
  m.stable_criterion = fmt::format(
      "run completed, |roll|,|pitch| <= {:g} deg throughout, and over the final {:g} s position error <= {:g} m and "
      "|body rate| <= {:g} rad/s",
      o.stable_attitude * kRadToDeg, o.final_window, o.stable_position, o.stable_rate);
  const auto& S = result.samples;
  const std::size_t n = S.size();
  const double count = static_cast<double>(n);
  m.settle_time_s = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) {
    m.unstable_reason = "no samples";
    return m;
  }
  std::vector<double> e_pos(n), e_yaw(n);
  Eigen::Vector3d e0 = Eigen::Vector3d::Zero();
  double sum_e2 = 0, sum_yaw2 = 0, sum_effort = 0, variation = 0, energy = 0;
  const ActuatorLayout& layout = plant.layout();
  const InputVector<double> n0 = Normalised(layout, S.front().u_cmd);
  InputVector<double> un_prev = n0;
  double power_prev = 0;
  double worst_final_pos = 0, worst_final_rate = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = S[i];
    const Eigen::Vector3d e = s.x.head<3>() - reference[i].p_N;
    if (i == 0) e0 = e;
    e_pos[i] = e.norm();
    e_yaw[i] = std::abs(WrapAngle(s.x[8] - reference[i].psi));
    m.max_position_error_m = std::max(m.max_position_error_m, e_pos[i]);
    m.max_attitude_deg = std::max({m.max_attitude_deg, std::abs(s.x[6]) * kRadToDeg, std::abs(s.x[7]) * kRadToDeg});
    // Trapezoid-free sample means: the samples are equally spaced except the final one.
    sum_e2 += e_pos[i] * e_pos[i];
    sum_yaw2 += e_yaw[i] * e_yaw[i];
    const InputVector<double> un = Normalised(layout, s.u_cmd);
    sum_effort += (un - n0).squaredNorm();
    const double power = ShaftPower(plant, s);
    if (i > 0) {
      variation += (un - un_prev).cwiseAbs().sum();
      energy += 0.5 * (power + power_prev) * (s.t - S[i - 1].t);  // trapezoid
    }
    un_prev = un;
    power_prev = power;
    if (s.t >= result.t_final - o.final_window) {
      worst_final_pos = std::max(worst_final_pos, e_pos[i]);
      worst_final_rate = std::max(worst_final_rate, s.x.tail<3>().norm());
    }
  }
  m.rms_position_error_m = std::sqrt(sum_e2 / count);
  m.rms_yaw_error_deg = std::sqrt(sum_yaw2 / count) * kRadToDeg;
  m.final_position_error_m = e_pos.back();
  m.control_effort = std::sqrt(sum_effort / count);
  const double span = S.back().t - S.front().t;
  m.command_variation_per_s = span > 0 ? variation / span : 0;
  m.energy_J = energy;
  m.saturation_fraction = stats.updates > 0 ? static_cast<double>(stats.saturated_updates) / static_cast<double>(stats.updates) : 0;
  m.max_saturation = stats.max_saturation;

  // Settle time: the first sample from which on both errors stay inside their bands.
  std::size_t settled = n;
  for (std::size_t i = n; i-- > 0;) {
    if (e_pos[i] > o.settle_position || e_yaw[i] > o.settle_yaw) break;
    settled = i;
  }
  if (settled < n && result.status == SimStatus::kCompleted) m.settle_time_s = S[settled].t - S.front().t;
  // Overshoot: past the first entry into the position band, the largest error component along −e0
  // (i.e. beyond the target, away from where the vehicle came from).
  if (e0.norm() > o.settle_position) {
    const Eigen::Vector3d d = e0.normalized();
    std::size_t entered = n;
    for (std::size_t i = 0; i < n; ++i)
      if (e_pos[i] <= o.settle_position) {
        entered = i;
        break;
      }
    for (std::size_t i = entered; i < n; ++i)
      m.overshoot_m = std::max(m.overshoot_m, -(S[i].x.head<3>() - reference[i].p_N).dot(d));
  }

  if (result.status != SimStatus::kCompleted)
    m.unstable_reason = fmt::format("run ended early: {} ({})", ToString(result.status), result.reason);
  else if (m.max_attitude_deg > o.stable_attitude * kRadToDeg)
    m.unstable_reason = fmt::format("attitude reached {:.1f} deg > {:g} deg", m.max_attitude_deg,
                                    o.stable_attitude * kRadToDeg);
  else if (worst_final_pos > o.stable_position)
    m.unstable_reason = fmt::format("position error {:.3g} m > {:g} m in the final {:g} s", worst_final_pos,
                                    o.stable_position, o.final_window);
  else if (worst_final_rate > o.stable_rate)
    m.unstable_reason = fmt::format("body rate {:.3g} rad/s > {:g} rad/s in the final {:g} s", worst_final_rate,
                                    o.stable_rate, o.final_window);
  m.stable = m.unstable_reason.empty();
  return m;
}

}  // namespace tiltrotor
