// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/sim/input_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace tiltrotor {

double ScheduleTerm::Evaluate(double t) const {
  switch (type) {
    case Type::kConstant:
      return value;
    case Type::kStep:
      return t >= t_start ? value : 0.0;
    case Type::kRamp:
      if (t <= t_start) return from;
      if (t >= t_end) return to;
      return from + (to - from) * (t - t_start) / (t_end - t_start);
    case Type::kTable: {
      if (t <= table_t.front()) return table_value.front();
      if (t >= table_t.back()) return table_value.back();
      const auto it = std::upper_bound(table_t.begin(), table_t.end(), t);
      const std::size_t k = static_cast<std::size_t>(it - table_t.begin());
      const double a = (t - table_t[k - 1]) / (table_t[k] - table_t[k - 1]);
      return table_value[k - 1] + a * (table_value[k] - table_value[k - 1]);
    }
    case Type::kSine:
      return amplitude * std::sin(2 * std::numbers::pi * frequency * t + phase);
    case Type::kTrim:
      throw std::logic_error("an unresolved {type: trim} schedule term: resolve it first (ResolvedInputs, sim/scenario.hpp)");
  }
  return 0.0;
}

InputSchedule::InputSchedule(std::vector<std::vector<ScheduleTerm>> channels) : channels_(std::move(channels)) {
  if (channels_.size() > static_cast<std::size_t>(kMaxInputs))
    throw std::invalid_argument(fmt::format("InputSchedule: {} channels, at most {}", channels_.size(), kMaxInputs));
}

InputSchedule InputSchedule::Constant(const InputVector<double>& u) {
  std::vector<std::vector<ScheduleTerm>> ch(static_cast<std::size_t>(u.size()));
  for (int i = 0; i < u.size(); ++i) {
    ScheduleTerm term;
    term.value = u[i];
    ch[static_cast<std::size_t>(i)].push_back(std::move(term));
  }
  return InputSchedule(std::move(ch));
}

InputVector<double> InputSchedule::Evaluate(double t) const {
  InputVector<double> u = InputVector<double>::Zero(static_cast<Eigen::Index>(channels_.size()));
  for (std::size_t i = 0; i < channels_.size(); ++i)
    for (const ScheduleTerm& term : channels_[i]) u[static_cast<Eigen::Index>(i)] += term.Evaluate(t);
  return u;
}

}  // namespace tiltrotor
