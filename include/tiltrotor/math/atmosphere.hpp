// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ISA atmosphere, troposphere and lower stratosphere (MODEL_SPEC §3.6), templated on the scalar.
#include <cmath>

namespace tiltrotor {

/// ISA constants (MODEL_SPEC §3.6).
struct Isa {
  static constexpr double kT0 = 288.15;          ///< sea-level temperature [K]
  static constexpr double kP0 = 101325.0;        ///< sea-level pressure [Pa]
  static constexpr double kLapse = 0.0065;       ///< tropospheric lapse rate [K/m]
  static constexpr double kR = 287.05287;        ///< specific gas constant of air [J/(kg K)]
  static constexpr double kG0 = 9.80665;         ///< standard gravity [m/s²]
  static constexpr double kGamma = 1.4;          ///< ratio of specific heats
  static constexpr double kEarthRadius = 6356766.0;  ///< for geopotential altitude [m]
  static constexpr double kT11 = 216.65;         ///< temperature above 11 km geopotential [K]
  static constexpr double kP11 = 22632.04;       ///< pressure at 11 km geopotential [Pa]
  static constexpr double kH11 = 11000.0;        ///< tropopause geopotential altitude [m]
};

/// Air state at one altitude.
template <typename T> struct AirData {
  T temperature;    ///< [K]
  T pressure;       ///< [Pa]
  T density;        ///< rho [kg/m³]
  T speed_of_sound; ///< a [m/s]
  T viscosity;      ///< dynamic viscosity mu [Pa s] (Sutherland)
};

/// ISA at geopotential altitude H [m]. The density is computed directly, ρ = ρ0 (T/T0)^(g0/(R L) − 1)
/// (ρ11 e^(−g0 (H − H11)/(R T11)) above the tropopause), and p = ρ R T from it: the same ISA as
/// p = p0 (T/T0)^(g0/(R L)), ρ = p/(R T), with one division fewer on the path to ρ (every RHS needs it).
template <typename T> AirData<T> IsaAtGeopotential(const T& H) {
  using std::exp;
  using std::pow;
  using std::sqrt;
  constexpr double kRho0 = Isa::kP0 / (Isa::kR * Isa::kT0), kRho11 = Isa::kP11 / (Isa::kR * Isa::kT11);
  AirData<T> a;
  if (H <= Isa::kH11) {
    a.temperature = Isa::kT0 - Isa::kLapse * H;
    a.density = kRho0 * pow(a.temperature * (1.0 / Isa::kT0), Isa::kG0 / (Isa::kR * Isa::kLapse) - 1.0);
  } else {
    a.temperature = T(Isa::kT11);
    a.density = kRho11 * exp(-Isa::kG0 * (H - Isa::kH11) / (Isa::kR * Isa::kT11));
  }
  a.pressure = (Isa::kR * a.temperature) * a.density;
  a.speed_of_sound = sqrt(Isa::kGamma * Isa::kR * a.temperature);
  a.viscosity = 1.458e-6 * a.temperature * sqrt(a.temperature) / (a.temperature + 110.4);
  return a;
}

/// ISA at geometric altitude h [m] above mean sea level: H = R_E h/(R_E + h) (MODEL_SPEC §3.6).
template <typename T> AirData<T> IsaAtmosphere(const T& h) {
  return IsaAtGeopotential<T>(Isa::kEarthRadius * h / (Isa::kEarthRadius + h));
}

}  // namespace tiltrotor
