// SPDX-License-Identifier: GPL-3.0-or-later
// The actuators' estimate and the gust observer (observers.hpp).
#include "observers.hpp"

#include <algorithm>
#include <cmath>

#include "tiltrotor/math/rotation.hpp"

namespace tiltrotor::controllers {

ActuatorEstimate::ActuatorEstimate(const ActuatorLayout& layout, double period)
    : layout_(layout), period_(period), up_(layout.size()), down_(layout.size()) {
  for (int i = 0; i < layout.size(); ++i) {
    const auto step = [&](double lag) { return lag > 0 ? -std::expm1(-period / lag) : 1.0; };  // 1: no lag
    up_[i] = step(layout[i].tau_up);
    down_[i] = step(layout[i].tau_down);
  }
}

InputVector<double> ActuatorEstimate::Advance(const InputVector<double>& u) {
  if (applied_.size() != u.size()) applied_ = u;
  InputVector<double> next = applied_;
  for (int i = 0; i < u.size(); ++i) {
    const ActuatorChannel& c = layout_[i];
    double step = (u[i] - applied_[i]) * (u[i] > applied_[i] ? up_[i] : down_[i]);
    if (std::isfinite(c.rate_max)) step = std::clamp(step, -c.rate_max * period_, c.rate_max * period_);
    next[i] += step;
  }
  InputVector<double> mean = (applied_ + next) / 2;
  applied_ = std::move(next);
  return mean;
}

GustObserver::GustObserver(const ControllerSetup& setup, double tau, double highpass, double period)
    : model_(setup.vehicle, setup.environment), period_(period), tau_(tau),
      highpass_gain_(period / (highpass + period)), horizontal_gain_(period / (kHorizontalFilter + period)) {}

void GustObserver::Reset() {
  w_predicted_.reset();
  horizontal_.reset();
  w_ = gust_ = slow_ = sensitivity_ = 0;
}

double GustObserver::Measure(const Vector12<double>& x) {
  if (w_predicted_) {
    const double innovation = x[5] - *w_predicted_;
    w_ = *w_predicted_ + 2 * period_ / tau_ * innovation;
    if (sensitivity_ > kMinSensitivity) gust_ += period_ / (tau_ * tau_ * sensitivity_) * innovation;
    else gust_ -= period_ / tau_ * gust_;
    gust_ = std::clamp(gust_, -kMaxGust, kMaxGust);
  } else {
    w_ = x[5];
  }
  slow_ += highpass_gain_ * (gust_ - slow_);
  return gust_ - slow_;
}

void GustObserver::Predict(const Vector12<double>& x, const InputVector<double>& u, const Eigen::Vector2d& wind_NE,
                           double airspeed, double dwdot_dw) {
  const Eigen::Matrix3d R_NB = RotationFromEuler(x[6], x[7], x[8]);
  // The model's wind: the horizontal estimate, low-passed again (kHorizontalFilter: the estimate's
  // errors in a turn's first seconds, which a bank turns into z_B, would read as a gust), and the
  // gust estimate; along x_B the pitot's air velocity where it reads (the horizontal gusts).
  horizontal_ = horizontal_ ? *horizontal_ + horizontal_gain_ * (wind_NE - *horizontal_) : wind_NE;
  Eigen::Vector3d wind_B = R_NB.transpose() * Eigen::Vector3d(horizontal_->x(), horizontal_->y(), gust_);
  if (airspeed > kPitotMin) wind_B.x() = x[3] - airspeed;
  const Eigen::Vector3d wind_N = R_NB * wind_B;
  const InputVector<double> u_dot = InputVector<double>::Zero(u.size());
  const Eigen::Vector3d v_B = x.segment<3>(3), w_B = x.tail<3>();
  const double w_dot = model_.Body(R_NB, v_B, w_B, x[2], u, u_dot, wind_N).v_dot_B.z();
  w_predicted_ = w_ + period_ * w_dot;
  sensitivity_ = -dwdot_dw * R_NB(2, 2);
}

}  // namespace tiltrotor::controllers
