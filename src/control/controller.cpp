// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/controller.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tiltrotor/math/rotation.hpp"

namespace tiltrotor {

void Controller::Reset(double t0, const Vector12<double>& x0, const ReferenceSample& r0, double airspeed) {
  stats_ = {};
  airspeed_ = airspeed;
  DoReset(t0, x0, r0);
}

InputVector<double> Controller::Update(double t, const Vector12<double>& x, const ReferenceSample& r,
                                       double airspeed) {
  ++stats_.updates;
  airspeed_ = airspeed;
  const InputVector<double> u = DoUpdate(t, x, r);
  if (!u.allFinite())
    throw std::runtime_error(fmt::format("controller '{}' produced a non-finite command [{}] at t = {:.6g} s", name_,
                                         fmt::join(u, ", "), t));
  return u;
}

void Controller::RecordSaturation(bool saturated, double amount) {
  if (saturated) ++stats_.saturated_updates;
  stats_.max_saturation = std::max(stats_.max_saturation, amount);
}

InputVector<double> Controller::Saturate(const ActuatorLayout& layout, const InputVector<double>& u) {
  const InputVector<double> s = layout.Saturate(u);
  const double cut = (s - u).norm();
  RecordSaturation(cut > 0, u.norm() > 0 ? cut / u.norm() : 0.0);
  return s;
}

bool HasWingAndElevons(const VehicleParams& vehicle) {
  return vehicle.wing && vehicle.components.On("wing") && vehicle.elevons;
}

std::unique_ptr<Controller> MakeController(const std::string& type, const ControllerSetup& setup,
                                           const ControllerOptions& options) {
  std::vector<std::string> names;
  for (const ControllerType& c : ControllerTypes()) {
    if (c.name == type) {
      std::unique_ptr<Controller> ctrl = c.make(setup, options);
      options.CheckAllUsed();
      return ctrl;
    }
    names.push_back(c.name);
  }
  throw ParameterError("type", fmt::format("unknown controller type '{}'; valid types are {}", type,
                                           fmt::join(names, ", ")));
}

double PitotAirspeed(const Vector12<double>& x, const Eigen::Vector3d& w_N) {
  const Eigen::Matrix3d R_NB = RotationFromEuler(x[6], x[7], x[8]);
  return std::max(0.0, x[3] - (R_NB.transpose() * w_N).x());
}

ClosedLoop::ClosedLoop(Controller& controller, const Reference& reference, const SensorParams& sensor,
                       const WindField* wind, const ActuatorLayout* layout)
    : controller_(controller), reference_(reference), sensor_(sensor), wind_(wind), rng_(sensor.seed),
      layout_(layout) {
  if (sensor.delay_steps < 0 || sensor.delay_steps > kMaxSensorDelaySteps)
    throw ParameterError("delay_steps",
                         fmt::format("value {} must be in [0, {}] (kMaxSensorDelaySteps)", sensor.delay_steps,
                                     kMaxSensorDelaySteps));
  for (int i = 0; i < 12; ++i)
    if (!(sensor.noise_std[i] >= 0))
      throw ParameterError(fmt::format("noise_std[{}]", i), fmt::format("value {} must be >= 0", sensor.noise_std[i]));
  if (!(sensor.airspeed_noise_std >= 0 && std::isfinite(sensor.airspeed_noise_std)))
    throw ParameterError("airspeed_noise_std", fmt::format("value {} must be finite and >= 0", sensor.airspeed_noise_std));
  pipeline_.resize(static_cast<std::size_t>(sensor.delay_steps) + 1);
}

ClosedLoop::Measurement ClosedLoop::Measure(double t, const Vector12<double>& x) {
  Measurement y{x, PitotAirspeed(x, wind_ ? wind_->At(t) : Eigen::Vector3d::Zero())};
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int i = 0; i < 12; ++i)
    if (sensor_.noise_std[i] > 0) y.x[i] += sensor_.noise_std[i] * n01(rng_);
  if (sensor_.airspeed_noise_std > 0) y.airspeed = std::max(0.0, y.airspeed + sensor_.airspeed_noise_std * n01(rng_));
  // The measurement of delay_steps updates ago; until the ring fills, the first one is repeated.
  const long n = static_cast<long>(pipeline_.size());
  pipeline_[measured_ % n] = y;
  ++measured_;
  return pipeline_[measured_ < n ? 0 : measured_ % n];
}

bool ClosedLoop::Landed(double t, const Vector12<double>& x, const ReferenceSample& r) {
  // The climb rate (a rotation) only where it can matter: at rest in a land leg, near the ground.
  const bool now = r.phase == FlightPhase::kLand && r.v_N.isZero(0) && r.p_N.z() - x[2] <= kLandedHeight &&
                   std::abs((RotationFromEuler(x[6], x[7], x[8]) * x.segment<3>(3)).z()) <= kLandedSpeed;
  if (now && !landed_) landed_since_ = t;
  landed_ = now;
  return landed_ && t - landed_since_ >= kLandedTime;
}

InputVector<double> ClosedLoop::Command(double t, const Vector12<double>& x) {
  const Measurement y = Measure(t, x);
  const ReferenceSample r = reference_.At(t);
  if (disarm_time_) return last_;
  if (layout_ && started_ && Landed(t, y.x, r)) {
    disarm_time_ = t;
    for (int i = 0; i < 3; ++i) last_[layout_->omega(i)] = (*layout_)[layout_->omega(i)].min;
    return last_;
  }
  if (!started_) {
    controller_.Reset(t, y.x, r, y.airspeed);
    started_ = true;
  }
  last_ = controller_.Update(t, y.x, r, y.airspeed);
  return last_;
}

}  // namespace tiltrotor
