// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/util/errors.hpp"

#include <fmt/format.h>

#include <utility>

namespace tiltrotor {
namespace {

std::string FormatWhat(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  std::string out = file;
  if (line > 0) out += fmt::format(":{}:{}", line, column);
  out += ": ";
  if (!key.empty()) out += fmt::format("key '{}': ", key);
  return out + message;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(FormatWhat(file, line, column, key, message)),
      file_(std::move(file)),
      key_(std::move(key)),
      line_(line),
      column_(column) {}

}  // namespace tiltrotor
