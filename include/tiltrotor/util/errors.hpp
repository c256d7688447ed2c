// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A located configuration error: the io layer raises it for bad YAML and values, the control layer
/// for a controller option a design refuses (at its key in the controller file), the sim layer for
/// a `{type: trim}` input term that has no trim.
#include <stdexcept>
#include <string>

namespace tiltrotor {

/// Where a setting was written (a config file's 1-based line and column; 0 if unknown), so errors
/// found later (e.g. when the controller is built or a trim term resolved) can point at it.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  ///< the dotted key path written there, if any
};

/// A user/config error with its location. what() is "FILE:LINE:COL: key 'K': MESSAGE".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      ///< 1-based; 0 if unknown
  int column() const { return column_; }  ///< 1-based; 0 if unknown
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
  int line_, column_;
};

}  // namespace tiltrotor
