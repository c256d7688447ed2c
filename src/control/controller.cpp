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
  reference_rate_ = 1;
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

void Controller::SetReferenceRate(double rate) {
  reference_rate_ = std::clamp(rate, kMinReferenceRate, kMaxReferenceRate);
}

void ReferenceClock::Start(double t0) { segments_.assign(1, Segment{t0, 0, 1, 0}); }

const ReferenceClock::Segment& ReferenceClock::At(double t) const {
  const auto after = std::upper_bound(segments_.begin(), segments_.end(), t,
                                      [](double x, const Segment& s) { return x < s.t; });
  return after == segments_.begin() ? segments_.front() : *(after - 1);
}

void ReferenceClock::SetRate(double t, double rate) {
  const Segment& last = segments_.back();
  if (rate == last.rate && last.rate_dot == 0) return;
  const double delay = last.delay + (1 - last.rate) * (t - last.t);
  const double rate_dot = t > last.t ? (rate - last.rate) / (t - last.t) : 0.0;
  if (t == last.t) segments_.pop_back();
  segments_.push_back(Segment{t, delay, rate, rate_dot});
}

double ReferenceClock::Tau(double t) const {
  const Segment& s = At(t);
  if (t < s.t) return t;  // before the start
  return t - (s.delay + (1 - s.rate) * (t - s.t));
}

double ReferenceClock::Rate(double t) const { return At(t).rate; }

double ReferenceClock::FlightTime(double tau) const {
  // τ is increasing (rate ≥ kMinReferenceRate > 0): the last segment that starts at or before tau.
  const auto after = std::upper_bound(segments_.begin(), segments_.end(), tau,
                                      [](double x, const Segment& s) { return x < s.t - s.delay; });
  if (after == segments_.begin()) return tau;
  const Segment& s = *(after - 1);
  return s.t + (tau - (s.t - s.delay)) / s.rate;
}

ReferenceSample ReferenceClock::Sample(const Reference& reference, double t) const {
  const Segment& s = At(t);
  ReferenceSample r = reference.At(Tau(t));
  if (s.rate == 1 && s.rate_dot == 0) return r;
  const double l = s.rate, ld = s.rate_dot;
  r.j_N = l * l * l * r.j_N + 3 * l * ld * r.a_N;
  r.a_N = l * l * r.a_N + ld * r.v_N;
  r.v_N *= l;
  r.psi_rate *= l;
  return r;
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
  // At rest: a plan's end can evaluate to a rounding residue (2e-16 m/s), not exactly 0.
  // (A land leg waiting over its start for the vehicle to come over the point is at rest too, in the air.)
  const bool now = r.phase == FlightPhase::kLand && !waiting_ && r.v_N.norm() <= kRestSpeed &&
                   r.p_N.z() - x[2] <= kLandedHeight &&
                   std::abs((RotationFromEuler(x[6], x[7], x[8]) * x.segment<3>(3)).z()) <= kLandedSpeed;
  if (now && !landed_) landed_since_ = t;
  landed_ = now;
  return landed_ && t - landed_since_ >= kLandedTime;
}

InputVector<double> ClosedLoop::Command(double t, const Vector12<double>& x) {
  if (disarm_time_) return last_;  // disarmed: nothing is measured or flown any more
  const Measurement y = Measure(t, x);
  if (!started_) clock_.Start(t);
  const ReferenceSample r = clock_.Sample(reference_, t);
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
  clock_.SetRate(t, Waiting(y.x, r) ? 0.0 : controller_.reference_rate());
  return last_;
}

bool ClosedLoop::Waiting(const Vector12<double>& x, const ReferenceSample& r) {
  waiting_ = r.wait_within > 0 && (x.head<2>() - r.p_N.head<2>()).norm() > (waiting_ ? 0.5 : 1.0) * r.wait_within;
  return waiting_;
}

}  // namespace tiltrotor
