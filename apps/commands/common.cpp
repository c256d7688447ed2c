// SPDX-License-Identifier: GPL-3.0-or-later
#include "common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::cli {

std::optional<std::filesystem::path> InstalledDataDirectory() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const std::filesystem::path dir = exe.parent_path().parent_path() / TILTROTOR_DATADIR_RELATIVE;
  if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
  return dir;
}

std::optional<std::filesystem::path> DefaultConfigDirectory(const std::string& sub, bool* installed) {
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::path("configs") / sub;
  if (installed) *installed = false;
  if (std::filesystem::is_directory(here, ec)) return here;
  if (const auto data = InstalledDataDirectory()) {
    const std::filesystem::path there = *data / "configs" / sub;
    if (std::filesystem::is_directory(there, ec)) {
      if (installed) *installed = true;
      return there;
    }
  }
  return std::nullopt;
}

Eigen::VectorXd ParseVector(const std::string& flag, const std::string& text, int n) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw UsageError(fmt::format("{}: '{}' is not a finite number (in '{}')", flag, item, text));
    values.push_back(v);
  }
  if (!text.empty() && text.back() == ',') throw UsageError(fmt::format("{}: trailing comma in '{}'", flag, text));
  if (static_cast<int>(values.size()) != n)
    throw UsageError(fmt::format("{}: expected {} comma-separated numbers, got {} in '{}'", flag, n, values.size(), text));
  return Eigen::Map<Eigen::VectorXd>(values.data(), n);
}

TrimPoint ResolveTrimPoint(const Model<double>& model, const std::string& at, double airspeed,
                           const std::optional<double>& tilt_deg, double yaw_deg) {
  if (at == "trim") {
    if (airspeed != 0) throw UsageError("--airspeed: the hover trim (--at trim) is at 0 m/s; use --at airplane, min-power or corridor");
    if (tilt_deg) throw UsageError("--tilt-deg: only with --at corridor");
    const HoverTrim t = SolveHoverTrim(model, yaw_deg * kDegToRad);
    return {t.x, t.u, fmt::format("hover trim at yaw {} deg", yaw_deg)};
  }
  ForwardTrimSpec spec;
  spec.mode = ForwardTrimModeFromName(at);
  if ((spec.mode == ForwardTrimMode::kCorridor) != tilt_deg.has_value())
    throw UsageError(spec.mode == ForwardTrimMode::kCorridor ? "--at corridor needs --tilt-deg" : "--tilt-deg: only with --at corridor");
  if (airspeed < 0) throw UsageError(fmt::format("--airspeed: {} m/s must be >= 0", airspeed));
  spec.airspeed = airspeed;
  spec.psi = yaw_deg * kDegToRad;
  spec.collective_tilt = tilt_deg.value_or(0.0) * kDegToRad;
  const ForwardTrim t = SolveForwardTrim(model, spec);
  if (!t.feasible)
    throw std::runtime_error(fmt::format("no feasible {} trim at {} m/s: {}", at, airspeed, fmt::join(t.violations, "; ")));
  return {t.x, t.u,
          tilt_deg ? fmt::format("{} trim at {} m/s, collective tilt {} deg", at, airspeed, *tilt_deg)
                   : fmt::format("{} trim at {} m/s", at, airspeed)};
}

InputVector<double> ParseInputs(const std::string& flag, const std::string& text, const ActuatorLayout& layout) {
  const std::size_t n = static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
  if (n != static_cast<std::size_t>(layout.size()))
    throw UsageError(fmt::format("{}: expected {} comma-separated numbers ({}: this vehicle's actuator channels, "
                                 "rad/s and rad), got {} in '{}'",
                                 flag, layout.size(), fmt::join(layout.names(), ","), n, text));
  return ParseVector(flag, text, layout.size());
}

}  // namespace tiltrotor::cli
