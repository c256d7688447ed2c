// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Unit factors for the boundaries (config keys, CLI options, reports with units in their names);
/// everything inside tiltrotor is SI (docs/notation.md).
#include <numbers>

namespace tiltrotor {

inline constexpr double kDegToRad = std::numbers::pi / 180;          ///< deg → rad
inline constexpr double kRadToDeg = 180 / std::numbers::pi;          ///< rad → deg
inline constexpr double kRpmToRadPerSecond = std::numbers::pi / 30;  ///< rpm → rad/s (2π/60)

}  // namespace tiltrotor
