// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// State estimators a controller runs beside its law (private to src/control): the actuators'
/// positions under the commands sent, and a vertical gust from the vertical acceleration the
/// controller's model does not predict (lqr-scheduled's `gust_pitch_max_deg`; docs/control-lqr.md).
#include <optional>

#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/model/model.hpp"

namespace tiltrotor::controllers {

/// The actuators' positions estimated from the commands alone: each channel's first-order lag
/// (rising and falling) and rate limit of the vehicle file, advanced one control period per command.
class ActuatorEstimate {
 public:
  ActuatorEstimate(const ActuatorLayout& layout, double period);
  void Reset() { applied_.resize(0); }
  /// Advances over one period under the command u (the first time from u itself: the actuators are
  /// taken to sit at their first command); returns the mean of the positions at its two ends.
  InputVector<double> Advance(const InputVector<double>& u);

 private:
  ActuatorLayout layout_;
  double period_;
  InputVector<double> up_, down_;  ///< each channel's lag step per period, 1 − exp(−T/τ)
  InputVector<double> applied_;    ///< the estimate (empty before the first command)
};

/// A synthetic air-data estimate of the vertical gust (NED, down > 0) [m/s]: what the controller's
/// nonlinear model, run on the measured state, the actuators' estimate and the wind estimate, does
/// not predict of the body-z velocity's change is the lift a vertical gust adds, ∂ẇ/∂w_g = s
/// (the design's ∂ẇ/∂w times cos φ cos θ). A second-order observer on (w, w_g) with both poles at
/// −1/τ: ŵ' = f(x, u, ŵ_g) + (2/τ)(w − ŵ), ŵ_g' = (1/(τ² s))(w − ŵ); no differentiation of the
/// measurement. Where s is small (the wing carries little: the hover) the gust is not observable
/// and the estimate relaxes to zero over τ. The returned estimate is high-passed over
/// `highpass` [s]: a steady residual is the model's error (a mass, a thrust coefficient), not the
/// air's. Model-based air data from inertial measurements as in Lie and Gebre-Egziabher's synthetic
/// air data system (J. Aircraft 50(4), 2013); the gust's angle of attack w_g / V as in Hoblit,
/// Gust Loads on Aircraft (AIAA, 1988).
class GustObserver {
 public:
  /// Throws ParameterError (through Model) for invalid vehicle parameters.
  GustObserver(const ControllerSetup& setup, double tau, double highpass, double period);
  void Reset();
  /// Corrects the estimate with the measured state x's body-z velocity; returns the gust estimate
  /// less its slow part [m/s].
  double Measure(const Vector12<double>& x);
  /// Predicts the period ahead from the measured state x, the actuators' mean position u over it,
  /// the horizontal wind estimate wind_NE (north, east) [m/s], the pitot's airspeed [m/s] (the air
  /// velocity along x_B, used from kPitotMin up) and the design's ∂ẇ/∂w [1/s] at the schedule.
  void Predict(const Vector12<double>& x, const InputVector<double>& u, const Eigen::Vector2d& wind_NE, double airspeed,
               double dwdot_dw);

  static constexpr double kPitotMin = 1;          ///< [m/s]
  static constexpr double kMinSensitivity = 0.5;  ///< s [1/s] below which the gust is not observed
  static constexpr double kMaxGust = 15;          ///< |ŵ_g| bound [m/s]: severe turbulence's 3 σ
  static constexpr double kHorizontalFilter = 5;  ///< the horizontal wind's second low-pass [s]

 private:
  Model<double> model_;
  double period_, tau_, highpass_gain_, horizontal_gain_;
  std::optional<Eigen::Vector2d> horizontal_;  ///< the horizontal wind, low-passed over kHorizontalFilter [m/s]
  std::optional<double> w_predicted_;  ///< ŵ at the next measurement [m/s]
  double w_ = 0;                       ///< ŵ [m/s]
  double gust_ = 0;                    ///< ŵ_g [m/s]
  double slow_ = 0;                    ///< ŵ_g low-passed over the high-pass time [m/s]
  double sensitivity_ = 0;             ///< s at the last prediction [1/s]
};

}  // namespace tiltrotor::controllers
