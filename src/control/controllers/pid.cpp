// SPDX-License-Identifier: GPL-3.0-or-later
// Cascaded PID flight controller (docs/control-nonlinear.md §2): position P → velocity PID →
// acceleration → thrust direction and desired attitude (flight_common) → attitude P → body-rate PID →
// moment → allocation. Feed-forward: hover thrust (the −g e3 term), the reference velocity and
// acceleration, the heading rate; the trim's differential tilt against the tail reaction torque is
// produced by the allocation itself (B5 contains the reaction torques: the wrench [0, −mg, 0, 0, 0]
// allocates exactly to the hover trim v*). Anti-windup: conditional integration or back-calculation
// from the achieved wrench. Derivatives are taken on the measurement through a first-order filter.
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "controllers.hpp"
#include "flight_common.hpp"
#include "tiltrotor/control/pid_tuning.hpp"

namespace tiltrotor {

PidGains PidGains::FromBandwidths(const VehicleParams& v, const PidBandwidths& b) {
  const std::array<std::pair<const char*, double>, 6> bandwidths{{{"rate", b.rate},
                                                                   {"yaw_rate", b.yaw_rate},
                                                                   {"attitude", b.attitude},
                                                                   {"yaw", b.yaw},
                                                                   {"velocity", b.velocity},
                                                                   {"position", b.position}}};
  for (const auto& [name, w] : bandwidths)
    if (!(w > 0)) throw ParameterError(std::string(name) + "_bandwidth_rad_s", fmt::format("value {} must be > 0", w));
  PidGains g;
  const Eigen::Vector3d w_rate(b.rate, b.rate, b.yaw_rate);
  g.rate_kp = v.inertia.diagonal().cwiseProduct(w_rate);
  g.rate_ki = b.rate_integral_fraction * g.rate_kp.cwiseProduct(w_rate);
  g.rate_kd.setZero();
  g.attitude_kp = Eigen::Vector3d(b.attitude, b.attitude, b.yaw);
  g.velocity_kp.setConstant(b.velocity);
  g.velocity_ki.setConstant(b.velocity_integral_fraction * b.velocity * b.velocity);
  g.velocity_kd.setZero();
  g.position_kp.setConstant(b.position);
  return g;
}

namespace controllers {
namespace {

enum class AntiWindup { kNone, kConditional, kBackCalculation };

struct PidOptions {
  PidGains gains;
  FlightOptions flight;
  AntiWindup anti_windup = AntiWindup::kConditional;
  double tracking_time = 0.1;     ///< back-calculation time constant T_t [s]
  double derivative_filter = 0.01;  ///< first-order derivative filter time constant [s]
  double speed_max_xy = 6, speed_max_z = 3;  ///< [m/s]
  double velocity_integral_max = 3;  ///< [m/s²]
  double rate_integral_max = 0.2;    ///< [N m]
};

PidOptions ReadPidOptions(const ControllerSetup& s, const ControllerOptions& o) {
  PidOptions p;
  PidBandwidths b;
  b.rate = o.Number("rate_bandwidth_rad_s", b.rate, 1e-3, 500);
  b.yaw_rate = o.Number("yaw_rate_bandwidth_rad_s", b.yaw_rate, 1e-3, 500);
  b.attitude = o.Number("attitude_bandwidth_rad_s", b.attitude, 1e-3, 200);
  b.yaw = o.Number("yaw_bandwidth_rad_s", b.yaw, 1e-3, 200);
  b.velocity = o.Number("velocity_bandwidth_rad_s", b.velocity, 1e-3, 100);
  b.position = o.Number("position_bandwidth_rad_s", b.position, 1e-3, 100);
  PidGains& g = p.gains = PidGains::FromBandwidths(s.vehicle, b);
  // Explicit gains override the bandwidth-derived ones.
  g.position_kp = Vec3Option(o, "position_kp_1_s", g.position_kp, 0, 1e3);
  g.velocity_kp = Vec3Option(o, "velocity_kp_1_s", g.velocity_kp, 0, 1e3);
  g.velocity_ki = Vec3Option(o, "velocity_ki_1_s2", g.velocity_ki, 0, 1e4);
  g.velocity_kd = Vec3Option(o, "velocity_kd", g.velocity_kd, 0, 10);
  g.attitude_kp = Vec3Option(o, "attitude_kp_1_s", g.attitude_kp, 0, 1e3);
  g.rate_kp = Vec3Option(o, "rate_kp_n_m_s_rad", g.rate_kp, 0, 1e3);
  g.rate_ki = Vec3Option(o, "rate_ki_n_m_rad", g.rate_ki, 0, 1e4);
  g.rate_kd = Vec3Option(o, "rate_kd_n_m_s2_rad", g.rate_kd, 0, 10);
  p.flight = ReadFlightOptions(o);
  const std::string aw = o.Choice("anti_windup", {"none", "conditional", "back_calculation"}, "conditional");
  p.anti_windup = aw == "none" ? AntiWindup::kNone : aw == "conditional" ? AntiWindup::kConditional
                                                                           : AntiWindup::kBackCalculation;
  p.tracking_time = o.Number("back_calculation_time_s", p.tracking_time, 1e-4, 100);
  p.derivative_filter = o.Number("derivative_filter_s", p.derivative_filter, 0, 1);
  p.speed_max_xy = o.Number("speed_max_xy_m_s", p.speed_max_xy, 0.1, 50);
  p.speed_max_z = o.Number("speed_max_z_m_s", p.speed_max_z, 0.1, 20);
  p.velocity_integral_max = o.Number("velocity_integral_max_m_s2", p.velocity_integral_max, 0, 20);
  p.rate_integral_max = o.Number("rate_integral_max_n_m", p.rate_integral_max, 0, 100);
  return p;
}

/// First-order filtered derivative y ≈ ẋ/(τ s + 1), backward difference; zero on the first sample.
class FilteredDerivative {
 public:
  void Reset() { have_ = false, y_.setZero(); }
  const Eigen::Vector3d& Update(const Eigen::Vector3d& x, double dt, double tau) {
    if (have_) y_ += dt / (tau + dt) * ((x - x_prev_) / dt - y_);
    x_prev_ = x;
    have_ = true;
    return y_;
  }

 private:
  bool have_ = false;
  Eigen::Vector3d x_prev_ = Eigen::Vector3d::Zero(), y_ = Eigen::Vector3d::Zero();
};

class Pid final : public FlightController {
 public:
  Pid(const ControllerSetup& s, const PidOptions& o) : FlightController("pid", s, o.flight.thrust_max_fraction), o_(o) {}

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override {
    ResetFlight();
    i_vel_.setZero();
    i_rate_.setZero();
    d_vel_.Reset();
    d_rate_.Reset();
  }

  /// Integrals are kept in output units (m/s², N m): İ = K_i e (+ (achieved − demanded)/T_t).
  void Integrate(Eigen::Vector3d* I, const Eigen::Vector3d& ki_e, const Eigen::Vector3d& deficit, double limit) {
    for (int i = 0; i < 3; ++i) {
      double dI = ki_e[i] * dt_;
      switch (o_.anti_windup) {
        case AntiWindup::kNone: (*I)[i] += dI; break;
        case AntiWindup::kConditional: (*I)[i] = ConditionalIntegrate((*I)[i], dI, saturated(), limit); continue;
        case AntiWindup::kBackCalculation: (*I)[i] += dI + deficit[i] * dt_ / o_.tracking_time; break;
      }
      (*I)[i] = std::clamp((*I)[i], -limit, limit);
    }
  }

  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    const Measured m = Measure(x);
    const PidGains& g = o_.gains;
    // Achieved − demanded of the previous step, for back-calculation.
    Eigen::Vector3d accel_deficit = Eigen::Vector3d::Zero(), moment_deficit = Eigen::Vector3d::Zero();
    if (saturated()) {
      const VirtualVector dW = last_allocation().wrench - last_W_;
      accel_deficit = m.R_NB * Eigen::Vector3d(dW[0], 0, dW[1]) / mass_;
      moment_deficit = dW.tail<3>();
    }
    // Position → velocity setpoint (limited) → acceleration.
    Eigen::Vector3d v_sp = g.position_kp.cwiseProduct(r.p_N - m.p_N);
    const double h = v_sp.head<2>().norm();
    if (h > o_.speed_max_xy) v_sp.head<2>() *= o_.speed_max_xy / h;
    v_sp.z() = std::clamp(v_sp.z(), -o_.speed_max_z, o_.speed_max_z);
    v_sp += r.v_N;
    const Eigen::Vector3d e_v = v_sp - m.v_N;
    Integrate(&i_vel_, g.velocity_ki.cwiseProduct(e_v), accel_deficit, o_.velocity_integral_max);
    const Eigen::Vector3d v_dot = d_vel_.Update(m.v_N, dt_, o_.derivative_filter);
    const Eigen::Vector3d a_des =
        r.a_N + g.velocity_kp.cwiseProduct(e_v) + i_vel_ + g.velocity_kd.cwiseProduct(r.a_N - v_dot);
    const ThrustAttitude d =
        ThrustAndAttitude(a_des - gravity_ * Eigen::Vector3d::UnitZ(), r.psi, m.R_NB, mass_, gravity_, o_.flight);
    // Attitude → rate setpoint → moment.
    const Eigen::Vector3d e_R = AttitudeError(m.R_NB, d.R_des);
    const Eigen::Vector3d w_sp =
        HeadingRateFeedForward(m.R_NB, d, r.psi_rate) - ClampNorm(g.attitude_kp.cwiseProduct(e_R), o_.flight.rate_max);
    const Eigen::Vector3d e_w = w_sp - m.w_B;
    Integrate(&i_rate_, g.rate_ki.cwiseProduct(e_w), moment_deficit, o_.rate_integral_max);
    const Eigen::Vector3d w_dot = d_rate_.Update(m.w_B, dt_, o_.derivative_filter);
    const Eigen::Vector3d M = g.rate_kp.cwiseProduct(e_w) + i_rate_ - g.rate_kd.cwiseProduct(w_dot);
    last_W_ << d.Fx, d.Fz, M.x(), M.y(), M.z();
    return Allocate(d.Fx, d.Fz, M);
  }

  PidOptions o_;
  Eigen::Vector3d i_vel_ = Eigen::Vector3d::Zero(), i_rate_ = Eigen::Vector3d::Zero();
  FilteredDerivative d_vel_, d_rate_;
  VirtualVector last_W_ = VirtualVector::Zero();
};

}  // namespace

ControllerType PidType() {
  return {"pid",
          "cascaded PID: position → velocity → attitude → body rate, trim and reference-acceleration "
          "feed-forward, anti-windup, filtered derivatives, allocation (docs/control-nonlinear.md)",
          [](const ControllerSetup& s, const ControllerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<Pid>(s, ReadPidOptions(s, o));
          }};
}

}  // namespace controllers
}  // namespace tiltrotor
