// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A located configuration error: the io layer raises it for bad YAML and values, the control layer
/// for a controller option a design refuses (at its key in the controller file).
#include <stdexcept>
#include <string>

namespace tiltrotor {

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
