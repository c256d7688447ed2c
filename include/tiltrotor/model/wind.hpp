// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Wind: a constant mean wind, discrete (1 − cos) gusts and Dryden turbulence (MIL-F-8785C /
/// MIL-HDBK-1797 forms), all in the inertial NED frame. The turbulence is generated once per run
/// from a seed (reproducible) and is immutable afterwards, so a WindField can be shared read-only.
#include <cstdint>
#include <optional>
#include <vector>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// One discrete (1 − cos) gust that rises from zero to the amplitude A at mid-window and back:
/// w(t) = ½ A (1 − cos(2π (t − t_start)/duration)) for t_start ≤ t ≤ t_start + duration, else 0.
struct GustParams {
  double t_start = 0;                               ///< [s]
  double duration = 1;                              ///< [s], > 0
  Eigen::Vector3d amplitude_N{0, 0, 0};             ///< peak gust velocity, NED [m/s]
};

/// Dryden turbulence, in axes aligned with the horizontal mean-wind direction (see wind.cpp).
struct TurbulenceParams {
  /// RMS intensities σ_u, σ_v, σ_w [m/s] along the mean-wind (longitudinal), lateral and vertical
  /// axes.
  Eigen::Vector3d sigma{0, 0, 0};
  /// Scale lengths L_u, L_v, L_w [m], MIL-F-8785C convention: the autocorrelations at separation
  /// ξ = V τ are σ_u² e^{−ξ/L_u} and σ² (1 − ξ/(2L)) e^{−ξ/L} (lateral, vertical).
  Eigen::Vector3d scale_length{200, 200, 50};
  /// Speed at which the frozen turbulence field is convected past the vehicle [m/s], > 0
  /// (Taylor's hypothesis). Defaults to the mean wind speed, at least 1 m/s, when unset.
  std::optional<double> airspeed;
  double sample_rate = 200;   ///< generation rate [Hz]; linear interpolation in between
  std::uint64_t seed = 1;     ///< random seed (same seed → bit-identical turbulence)
};

/// Low-altitude MIL-F-8785C intensities and scale lengths from the wind speed at 20 ft [m/s] and
/// the altitude above ground [m], clamped to [3 m, 1000 ft = 304.8 m] (the model's range). Light:
/// W20 = 7.7 m/s (15 kt), moderate: 15.4 (30 kt), severe: 23.1 (45 kt). Throws
/// std::invalid_argument for a negative or non-finite w20 or a non-finite altitude.
TurbulenceParams LowAltitudeTurbulence(double w20, double altitude_agl);

/// Most turbulence samples one wind field generates (duration × sample_rate + 1): 1e8, 24 bytes each,
/// 2.4 GB at the bound (139 hours at the default 200 Hz); docs/limits.md.
inline constexpr double kMaxTurbulenceSamples = 1e8;
/// Throws ParameterError (field `turbulence.sample_rate`, naming the count and the bound) if the
/// turbulence `t` over [0, duration] [s] takes more than kMaxTurbulenceSamples samples.
void CheckTurbulenceSamples(const TurbulenceParams& t, double duration);

struct WindParams {
  Eigen::Vector3d constant_N{0, 0, 0};  ///< mean wind, NED [m/s] (velocity of the air mass)
  std::vector<GustParams> gusts;
  std::optional<TurbulenceParams> turbulence;
};

/// A realised wind field over [0, duration].
class WindField {
 public:
  /// No wind.
  WindField() = default;
  /// Generates the turbulence samples for [0, duration] (if enabled) from params.turbulence->seed.
  /// Throws std::invalid_argument (naming the field) for invalid parameters or duration [s] < 0.
  WindField(const WindParams& params, double duration);

  /// Wind velocity w_N [m/s] at time t [s] (position-independent: frozen-in-time field). The
  /// turbulence is interpolated linearly between samples and held at the first / last sample
  /// outside the sampled span (which covers [0, duration]); O(1) in the duration, no allocation.
  Eigen::Vector3d At(double t) const;

 private:
  WindParams params_;
  double dt_ = 0;                       ///< turbulence sample period [s]
  std::vector<Eigen::Vector3d> turb_N_; ///< turbulence samples, NED, at k dt_
};

}  // namespace tiltrotor
