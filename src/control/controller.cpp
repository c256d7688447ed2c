// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/controller.hpp"


#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

namespace tiltrotor {

void Controller::Reset(double t0, const Vector12<double>& x0, const ReferenceSample& r0) {
  stats_ = {};
  DoReset(t0, x0, r0);
}

InputVector<double> Controller::Update(double t, const Vector12<double>& x, const ReferenceSample& r) {
  ++stats_.updates;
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

ClosedLoop::ClosedLoop(Controller& controller, const Reference& reference, const SensorParams& sensor)
    : controller_(controller), reference_(reference), sensor_(sensor), rng_(sensor.seed) {
  if (sensor.delay_steps < 0 || sensor.delay_steps > kMaxSensorDelaySteps)
    throw ParameterError("delay_steps",
                         fmt::format("value {} must be in [0, {}] (kMaxSensorDelaySteps)", sensor.delay_steps,
                                     kMaxSensorDelaySteps));
  for (int i = 0; i < 12; ++i)
    if (!(sensor.noise_std[i] >= 0))
      throw ParameterError(fmt::format("noise_std[{}]", i), fmt::format("value {} must be >= 0", sensor.noise_std[i]));
  pipeline_.resize(static_cast<std::size_t>(sensor.delay_steps) + 1);
}

Vector12<double> ClosedLoop::Measure(const Vector12<double>& x) {
  Vector12<double> y = x;
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int i = 0; i < 12; ++i)
    if (sensor_.noise_std[i] > 0) y[i] += sensor_.noise_std[i] * n01(rng_);
  // The measurement of delay_steps updates ago; until the ring fills, the first one is repeated.
  const long n = static_cast<long>(pipeline_.size());
  pipeline_[measured_ % n] = y;
  ++measured_;
  return pipeline_[measured_ < n ? 0 : measured_ % n];
}

InputVector<double> ClosedLoop::Command(double t, const Vector12<double>& x) {
  const Vector12<double> y = Measure(x);
  const ReferenceSample r = reference_.At(t);
  if (!started_) {
    controller_.Reset(t, y, r);
    started_ = true;
  }
  return controller_.Update(t, y, r);
}

}  // namespace tiltrotor
