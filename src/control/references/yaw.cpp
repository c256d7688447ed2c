// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/references/yaw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

using namespace references;

YawProfile YawProfile::Constant(double psi) {
  YawProfile y;
  y.psi = psi;
  return y;
}

YawProfile YawProfile::Step(double t, double psi_to, std::optional<double> psi_from) {
  return Ramp(t, psi_to, kInf, kInf, psi_from);
}

YawProfile YawProfile::Ramp(double t_start, double psi_to, double rate, double accel,
                            std::optional<double> psi_from) {
  YawProfile y;
  y.type = Type::kRamp;
  y.t_start = t_start;
  y.psi = psi_to;
  y.rate = rate;
  y.accel = accel;
  y.psi_from = psi_from;
  return y;
}

YawProfile YawProfile::FaceVelocity(double min_speed) {
  YawProfile y;
  y.type = Type::kFaceVelocity;
  y.min_speed = min_speed;
  return y;
}

YawReference::YawReference(std::shared_ptr<const Reference> position, const YawProfile& yaw)
    : position_(std::move(position)), yaw_(yaw) {
  if (!position_) throw ParameterError("position", "expected a position reference");
  if (!std::isfinite(yaw_.psi)) throw ParameterError("yaw.psi", "expected a finite heading");
  switch (yaw_.type) {
    case YawProfile::Type::kConstant:
      break;
    case YawProfile::Type::kRamp: {
      CheckPositive(yaw_.rate, "yaw.rate", "a turn rate [rad/s]");
      CheckPositive(yaw_.accel, "yaw.accel", "a yaw acceleration limit [rad/s^2]");
      if (!std::isfinite(yaw_.t_start)) throw ParameterError("yaw.t_start", "expected a finite start time");
      if (yaw_.psi_from && !std::isfinite(*yaw_.psi_from))
        throw ParameterError("yaw.psi_from", "expected a finite heading");
      Ramp& r = ramp_;
      r.from = yaw_.psi_from.value_or(position_->At(yaw_.t_start).psi);
      r.sign = yaw_.psi >= r.from ? 1 : -1;
      r.distance = std::abs(yaw_.psi - r.from);
      r.rate = yaw_.rate;
      r.accel = yaw_.accel;
      if (!std::isfinite(r.rate)) {  // a step
        r.duration = 0;
      } else if (!std::isfinite(r.accel)) {  // a linear ramp
        r.duration = r.distance / r.rate;
      } else {
        r.t_accel = r.rate / r.accel;
        if (r.distance >= r.rate * r.t_accel) {  // trapezoid
          r.duration = r.distance / r.rate + r.t_accel;
        } else {  // triangle: the rate limit is not reached
          r.rate = std::sqrt(r.distance * r.accel);
          r.t_accel = r.rate / r.accel;
          r.duration = 2 * r.t_accel;
        }
      }
      break;
    }
    case YawProfile::Type::kFaceVelocity:
      CheckPositive(yaw_.min_speed, "yaw.min_speed", "a minimum speed [m/s]");
      SetUpFaceVelocity();
      break;
  }
}

double YawReference::StartTime() const {
  const double t = position_->StartTime();
  return yaw_.type == YawProfile::Type::kRamp ? std::min(t, yaw_.t_start) : t;
}

double YawReference::EndTime() const {
  const double t = position_->EndTime();
  return yaw_.type == YawProfile::Type::kRamp ? std::max(t, yaw_.t_start + ramp_.duration) : t;
}

void YawReference::SetUpFaceVelocity() {
  const double t0 = position_->StartTime(), t1 = position_->EndTime();
  if (!std::isfinite(t0) || !std::isfinite(t1))
    throw ParameterError("yaw.type", "face-velocity needs a position reference with a finite start and end");
  if (!(t1 > t0)) return;
  // Sample the horizontal speed every ≤ 5 ms; find the phases where it is ≥ min_speed (edges by
  // bisection) and unwrap the velocity heading along each.
  constexpr double kStep = 0.005;
  const double span = t1 - t0;
  const long n = std::max(64L, static_cast<long>(std::ceil(span / kStep)));
  if (n > 20'000'000L)
    throw ParameterError("yaw.type", "face-velocity: the position reference is too long (> 1e5 s)");
  const auto fast = [&](double t) {
    const ReferenceSample s = position_->At(t);
    return std::hypot(s.v_N.x(), s.v_N.y()) >= yaw_.min_speed;
  };
  const auto edge = [&](double slow, double quick) {  // a time where the speed is ≥ min_speed, next to `slow`
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (slow + quick);
      (fast(mid) ? quick : slow) = mid;
    }
    return quick;
  };
  double previous_psi = position_->At(t0).psi;  // the first phase starts on the branch nearest this
  const auto add = [&](MovingPhase& phase, double t) {
    const ReferenceSample s = position_->At(t);
    const double raw = std::atan2(s.v_N.y(), s.v_N.x());
    const double psi = NearestBranch(raw, phase.psi.empty() ? previous_psi : phase.psi.back());
    phase.t.push_back(t);
    phase.psi.push_back(psi);
  };
  bool was_fast = false;
  double t_prev = t0;
  for (long i = 0; i <= n; ++i) {
    const double t = i == n ? t1 : t0 + span * static_cast<double>(i) / static_cast<double>(n);
    const bool is_fast = fast(t);
    if (is_fast && !was_fast) {
      phases_.emplace_back();
      add(phases_.back(), i == 0 ? t : edge(t_prev, t));
    }
    if (is_fast && t > phases_.back().t.back()) add(phases_.back(), t);
    if (!is_fast && was_fast) {
      const double end = edge(t, t_prev);
      if (end > phases_.back().t.back()) add(phases_.back(), end);
    }
    if (!phases_.empty() && (is_fast || was_fast)) previous_psi = phases_.back().psi.back();
    was_fast = is_fast;
    t_prev = t;
  }
  for (MovingPhase& phase : phases_) {
    const auto rate = [&](double t) {
      double r = 0;
      MovingHeading(phase, t, position_->At(t), &r);
      return r;
    };
    phase.rate_front = rate(phase.t.front());
    phase.rate_back = rate(phase.t.back());
  }
}

double YawReference::MovingHeading(const MovingPhase& phase, double t, const ReferenceSample& s,
                                   double* psi_rate) const {
  const double vn = s.v_N.x(), ve = s.v_N.y();
  *psi_rate = (vn * s.a_N.y() - ve * s.a_N.x()) / (vn * vn + ve * ve);
  const auto it = std::lower_bound(phase.t.begin(), phase.t.end(), t);
  std::size_t j = static_cast<std::size_t>(it - phase.t.begin());
  if (j == phase.t.size() || (j > 0 && t - phase.t[j - 1] < phase.t[j] - t)) j = j == 0 ? 0 : j - 1;
  return NearestBranch(std::atan2(ve, vn), phase.psi[j]);
}

void YawReference::FaceVelocityHeading(double t, const ReferenceSample& s, double* psi,
                                       double* psi_rate) const {
  if (phases_.empty()) {
    *psi = s.psi;
    *psi_rate = s.psi_rate;
    return;
  }
  const double t0 = position_->StartTime(), t1 = position_->EndTime();
  const double tc = std::clamp(t, t0, t1);
  const auto it = std::upper_bound(phases_.begin(), phases_.end(), tc,
                                   [](double x, const MovingPhase& p) { return x < p.t.front(); });
  if (it == phases_.begin()) {  // before the first phase: rate 0 at t0, C¹ at its start
    const MovingPhase& p = phases_.front();
    const double a = p.t.front(), r = p.rate_front, c = r / (2 * (a - t0));
    *psi = p.psi.front() + r * (tc - a) + c * (tc - a) * (tc - a);
    *psi_rate = t < t0 ? 0 : r + 2 * c * (tc - a);
    return;
  }
  const MovingPhase& p = *std::prev(it);
  if (tc <= p.t.back()) {
    *psi = MovingHeading(p, tc, s, psi_rate);
    return;
  }
  if (it == phases_.end()) {  // after the last phase: rate 0 at t1
    const double e = p.t.back(), r = p.rate_back, c = -r / (2 * (t1 - e));
    *psi = p.psi.back() + r * (tc - e) + c * (tc - e) * (tc - e);
    *psi_rate = t > t1 ? 0 : r + 2 * c * (tc - e);
    return;
  }
  // Between two phases: cubic Hermite from the end of one to the start of the next.
  const MovingPhase& q = *it;
  const double e = p.t.back(), h = q.t.front() - e, u = (tc - e) / h;
  const double y0 = p.psi.back(), m0 = p.rate_back * h, y1 = q.psi.front(), m1 = q.rate_front * h;
  *psi = (2 * u * u * u - 3 * u * u + 1) * y0 + (u * u * u - 2 * u * u + u) * m0 +
         (-2 * u * u * u + 3 * u * u) * y1 + (u * u * u - u * u) * m1;
  *psi_rate = ((6 * u * u - 6 * u) * y0 + (3 * u * u - 4 * u + 1) * m0 + (-6 * u * u + 6 * u) * y1 +
               (3 * u * u - 2 * u) * m1) /
              h;
}

ReferenceSample YawReference::At(double t) const {
  ReferenceSample s = position_->At(t);
  switch (yaw_.type) {
    case YawProfile::Type::kConstant:
      s.psi = yaw_.psi;
      s.psi_rate = 0;
      break;
    case YawProfile::Type::kRamp: {
      const Ramp& r = ramp_;
      const double tau = t - yaw_.t_start;
      double d = 0, rate = 0;
      if (tau >= r.duration) {
        d = tau >= 0 ? r.distance : 0;
      } else if (tau > 0) {
        if (r.t_accel == 0) {
          d = r.rate * tau;
          rate = r.rate;
        } else if (tau < r.t_accel) {
          d = 0.5 * r.accel * tau * tau;
          rate = r.accel * tau;
        } else if (tau <= r.duration - r.t_accel) {
          d = 0.5 * r.rate * r.t_accel + r.rate * (tau - r.t_accel);
          rate = r.rate;
        } else {
          const double left = r.duration - tau;
          d = r.distance - 0.5 * r.accel * left * left;
          rate = r.accel * left;
        }
      }
      s.psi = r.from + r.sign * d;
      s.psi_rate = r.sign * rate;
      break;
    }
    case YawProfile::Type::kFaceVelocity:
      FaceVelocityHeading(t, s, &s.psi, &s.psi_rate);
      break;
  }
  return s;
}

}  // namespace tiltrotor
