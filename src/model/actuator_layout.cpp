// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/actuator_layout.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "tiltrotor/util/suggest.hpp"

namespace tiltrotor {

ActuatorLayout::ActuatorLayout(const VehicleParams& v) {
  constexpr double kNoRateLimit = std::numeric_limits<double>::infinity();
  constexpr std::array<const char*, 3> kSuffix{"l", "r", "b"};
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = v.rotors[static_cast<std::size_t>(i)];
    channels_.push_back({fmt::format("omega_{}", kSuffix[i]), ActuatorKind::kRotorSpeed, i, r.omega_min, r.omega_max,
                         r.tau_up, r.tau_down, kNoRateLimit, false});
  }
  for (int j = 0; j < 2; ++j)
    channels_.push_back({fmt::format("delta_{}", kSuffix[j]), ActuatorKind::kTilt, j, v.tilt.delta_min,
                         v.tilt.delta_max, v.tilt.tau, v.tilt.tau, v.tilt.rate_max, true});
  if (const auto& e = v.elevons) {
    for (int k = 0; k < 2; ++k)
      channels_.push_back({fmt::format("eta_{}", kSuffix[k]), ActuatorKind::kSurface, k, -e->eta_max, e->eta_max,
                           e->tau, e->tau, e->rate_max, true});
    num_surfaces_ = 2;
  }
  for (int i = 0; i < size(); ++i) {
    const ActuatorChannel& c = channels_[static_cast<std::size_t>(i)];
    names_.push_back(c.name);
    const auto t = static_cast<std::size_t>(c.target);
    (c.kind == ActuatorKind::kRotorSpeed ? omega_[t] : c.kind == ActuatorKind::kTilt ? tilt_[t] : surface_[t]) = i;
  }
}

std::optional<int> ActuatorLayout::Find(std::string_view name) const {
  for (int i = 0; i < size(); ++i)
    if (names_[static_cast<std::size_t>(i)] == name) return i;
  return std::nullopt;
}

int ActuatorLayout::Index(std::string_view name, const std::string& what) const {
  if (const auto i = Find(name)) return *i;
  std::vector<std::string_view> candidates(names_.begin(), names_.end());
  const auto near = Suggest(name, candidates);
  throw ParameterError(what, fmt::format("'{}' is not an actuator channel of this vehicle{}; its channels are {}",
                                         name, near ? fmt::format(" (did you mean '{}'?)", *near) : "",
                                         fmt::join(names_, ", ")));
}

InputVector<double> ActuatorLayout::Saturate(const InputVector<double>& cmd) const {
  InputVector<double> s(size());
  for (int i = 0; i < size(); ++i) s[i] = std::clamp(cmd[i], (*this)[i].min, (*this)[i].max);
  return s;
}

void ActuatorLayout::RequireSize(const InputVector<double>& u, const std::string& what) const {
  if (u.size() != size())
    throw std::invalid_argument(fmt::format("{}: expected {} values ({}), got {}", what, size(),
                                            fmt::join(names_, ", "), u.size()));
}

}  // namespace tiltrotor
