// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Controller options: a checked key → value map. The io layer fills it from YAML (keeping each
/// key's file/line for messages); controllers read it without knowing about YAML. Every read
/// checks type, size and range and throws ParameterError naming the key, the value and what was
/// expected; CheckAllUsed() rejects keys no controller read (with a did-you-mean).
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

class ControllerOptions {
 public:
  using Value = std::variant<double, std::vector<double>, std::string>;

  /// Set a value (keys are the YAML keys, units in the names: `rate_hz`, `tilt_max_deg`).
  void Set(const std::string& key, Value value) { values_[key] = std::move(value); }
  bool Has(const std::string& key) const { return values_.count(key) > 0; }

  /// A number in [min, max] (or `fallback` if absent).
  double Number(const std::string& key, double fallback, double min = -1e300, double max = 1e300) const;
  /// A required number in [min, max].
  double RequiredNumber(const std::string& key, double min = -1e300, double max = 1e300) const;
  /// A list of exactly n numbers, each in [min, max] (or `fallback` if absent).
  std::vector<double> Numbers(const std::string& key, std::size_t n, const std::vector<double>& fallback,
                              double min = -1e300, double max = 1e300) const;
  /// A string among `choices` (or `fallback` if absent).
  std::string Choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;

  /// Throws ParameterError for the first key that was never read (did-you-mean among the read keys).
  void CheckAllUsed() const;
  /// Every option read so far with the value the reader got: the given one, or the reader's default
  /// (provenance: the controller as it ran, defaults filled in).
  std::map<std::string, Value> Resolved() const;

 private:
  const Value* Find(const std::string& key) const;
  std::map<std::string, Value> values_;
  mutable std::map<std::string, bool> read_;
  mutable std::map<std::string, Value> defaults_;  ///< the fallback of each absent key that was read
};

}  // namespace tiltrotor
