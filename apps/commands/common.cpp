// SPDX-License-Identifier: GPL-3.0-or-later
#include "common.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

namespace tiltrotor::cli {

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

}  // namespace tiltrotor::cli
