// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// "Did you mean …?" suggestions for misspelt keys and names (config files, controller options).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace tiltrotor {

/// Damerau (optimal string alignment) edit distance.
std::size_t EditDistance(std::string_view a, std::string_view b);
/// A candidate that is `word` plus a unit suffix (`mass` → `mass_kg`), else the candidate closest to
/// `word` if it is close enough (edit distance ≤ max(2, |word|/3)); otherwise none.
std::optional<std::string_view> Suggest(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace tiltrotor
