// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/options.hpp"

#include "tiltrotor/util/suggest.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace tiltrotor {
namespace {

void CheckRange(const std::string& key, double v, double min, double max) {
  if (!std::isfinite(v) || v < min || v > max)
    throw ParameterError(key, fmt::format("value {} is out of range: expected a finite number in [{}, {}]", v, min, max));
}

}  // namespace

const ControllerOptions::Value* ControllerOptions::Find(const std::string& key) const {
  read_[key] = true;
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

double ControllerOptions::Number(const std::string& key, double fallback, double min, double max) const {
  const Value* v = Find(key);
  if (!v) return std::get<double>(defaults_[key] = fallback);
  const double* d = std::get_if<double>(v);
  if (!d) throw ParameterError(key, "expected a number");
  CheckRange(key, *d, min, max);
  return *d;
}

double ControllerOptions::RequiredNumber(const std::string& key, double min, double max) const {
  if (!Has(key)) {
    read_[key] = true;
    throw ParameterError(key, "required option is missing: expected a number");
  }
  return Number(key, 0.0, min, max);
}

std::vector<double> ControllerOptions::Numbers(const std::string& key, std::size_t n,
                                               const std::vector<double>& fallback, double min, double max) const {
  const Value* v = Find(key);
  if (!v) return std::get<std::vector<double>>(defaults_[key] = fallback);
  const auto* list = std::get_if<std::vector<double>>(v);
  if (!list) throw ParameterError(key, fmt::format("expected a list of {} numbers", n));
  if (list->size() != n)
    throw ParameterError(key, fmt::format("expected a list of {} numbers, got {}", n, list->size()));
  for (std::size_t i = 0; i < n; ++i) CheckRange(fmt::format("{}[{}]", key, i), (*list)[i], min, max);
  return *list;
}

std::string ControllerOptions::Choice(const std::string& key, const std::vector<std::string>& choices,
                                      const std::string& fallback) const {
  const Value* v = Find(key);
  if (!v) return std::get<std::string>(defaults_[key] = fallback);
  const auto* s = std::get_if<std::string>(v);
  if (!s || std::find(choices.begin(), choices.end(), *s) == choices.end())
    throw ParameterError(key, fmt::format("expected one of {}", fmt::join(choices, ", ")));
  return *s;
}

std::map<std::string, ControllerOptions::Value> ControllerOptions::Resolved() const {
  std::map<std::string, Value> out = defaults_;
  for (const auto& [key, value] : values_)
    if (read_.count(key)) out[key] = value;
  return out;
}

void ControllerOptions::CheckAllUsed() const {
  std::vector<std::string_view> known;
  for (const auto& [name, unused] : read_) known.push_back(name);
  for (const auto& [key, value] : values_) {
    if (read_.count(key)) continue;
    const auto best = Suggest(key, known);
    throw ParameterError(key, fmt::format("unknown option{}; valid options are {}",
                                          best ? fmt::format(" (did you mean '{}'?)", *best) : "",
                                          fmt::join(known, ", ")));
  }
}

}  // namespace tiltrotor
