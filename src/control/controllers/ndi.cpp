// SPDX-License-Identifier: GPL-3.0-or-later
// Nonlinear dynamic inversion (MODEL_SPEC §7, docs/control-nonlinear.md §3). Outer loop: desired
// acceleration a_des = a_ref + K_d (v_sp − v) + K_i ∫(p_ref − p), v_sp = v_ref + sat(K_p/K_d (p_ref − p));
// the rotors must give the specific force f = a_des − g e3 − R F̂_other/m, which sets the desired
// attitude and (Fx, Fz). Inner loop: Ω̇_des = K_Ω (Ω_sp − Ω) − K_Ri ∫e_R, Ω_sp = Ω_d − sat(K_R/K_Ω e_R), and
// M = J Ω̇_des + Ω × J Ω − M̂_other, where "other" is the model's rotor gyroscopics (from the
// estimated rotor speeds, tilts and their rates), body drag and H-force. Then the allocation.
#include <cmath>
#include <numbers>

#include "controllers.hpp"
#include "flight_common.hpp"

namespace tiltrotor::controllers {
namespace {

struct NdiOptions {
  FlightOptions flight;
  Eigen::Vector3d kp, kd, ki;          ///< outer loop, NED axes [1/s², 1/s, 1/s³]
  double integral_accel_max = 2.0;     ///< |K_i ∫e| limit per axis [m/s²]
  double speed_max_xy = 6.0, speed_max_z = 3.0;  ///< limits of the position loop's velocity setpoint [m/s]
  Eigen::Vector3d kR, kW;              ///< inner loop, body axes [1/s², 1/s]
  Eigen::Vector3d kRi;                 ///< attitude integral gain K_R ω_i,R [1/s³]
  double attitude_integral_max = 5.0;  ///< |K_Ri ∫e_R| limit per axis [rad/s²]
  double ff_filter = 0.02;             ///< time constant of the filtered R_des derivative [s]; 0: heading rate only
  bool model_wrench = true;            ///< feed forward the model's gyroscopic/drag wrench
};

NdiOptions ReadNdiOptions(const ControllerOptions& o) {
  NdiOptions n;
  n.flight = ReadFlightOptions(o);
  const Eigen::Vector3d wp = Vec3Option(o, "position_bandwidth_rad_s", {2.0, 2.0, 2.5}, 0.01, 50);
  const double zp = o.Number("position_damping", 1.0, 0.1, 5);
  const Eigen::Vector3d ip = Vec3Option(o, "position_integral_rad_s", {0.4, 0.4, 0.5}, 0, 50);
  n.kp = wp.cwiseProduct(wp);
  n.kd = 2 * zp * wp;
  // Integral zero at ω_i: a_des = K_p (e + ω_i ∫e) + ...; K_i = K_p ω_i.
  n.ki = n.kp.cwiseProduct(ip);
  n.integral_accel_max = o.Number("integral_accel_max_m_s2", n.integral_accel_max, 0, 20);
  const Eigen::Vector3d ia = Vec3Option(o, "attitude_integral_rad_s", {0.5, 0.5, 0.5}, 0, 50);
  n.attitude_integral_max = o.Number("attitude_integral_max_rad_s2", n.attitude_integral_max, 0, 1e3);
  n.speed_max_xy = o.Number("speed_max_xy_m_s", n.speed_max_xy, 0.1, 50);
  n.speed_max_z = o.Number("speed_max_z_m_s", n.speed_max_z, 0.1, 20);
  const Eigen::Vector3d wa = Vec3Option(o, "attitude_bandwidth_rad_s", {10.0, 10.0, 4.0}, 0.1, 200);
  const double za = o.Number("attitude_damping", 0.9, 0.1, 5);
  n.kR = wa.cwiseProduct(wa);
  n.kW = 2 * za * wa;
  n.kRi = n.kR.cwiseProduct(ia);
  n.ff_filter = o.Number("rate_feedforward_filter_s", n.ff_filter, 0, 1);
  n.model_wrench = o.Choice("model_wrench_feedforward", {"on", "off"}, "on") == "on";
  return n;
}

class Ndi final : public FlightController {
 public:
  Ndi(const ControllerSetup& s, const NdiOptions& o) : FlightController("ndi", s, o.flight.thrust_max_fraction), o_(o) {}

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override {
    ResetFlight();
    integral_.setZero();
    integral_R_.setZero();
    w_ff_.setZero();
    have_prev_ = false;
  }

  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    const Measured m = Measure(x);
    // Outer loop.
    const Eigen::Vector3d e_p = r.p_N - m.p_N;
    Eigen::Vector3d v_sp = e_p.cwiseProduct(o_.kp).cwiseQuotient(o_.kd);
    const double h = v_sp.head<2>().norm();
    // Integrate only while the speed setpoint is not limited (a large step would wind up ∫e) and,
    // conditionally, while the allocation is saturated.
    const bool limited[3] = {h > o_.speed_max_xy, h > o_.speed_max_xy, std::abs(v_sp.z()) > o_.speed_max_z};
    for (int i = 0; i < 3; ++i)
      if (!limited[i])
        integral_[i] = ConditionalIntegrate(integral_[i], e_p[i] * dt_, saturated(),
                                            o_.ki[i] > 0 ? o_.integral_accel_max / o_.ki[i] : 0.0);
    if (h > o_.speed_max_xy) v_sp.head<2>() *= o_.speed_max_xy / h;
    v_sp.z() = std::clamp(v_sp.z(), -o_.speed_max_z, o_.speed_max_z);
    v_sp += r.v_N;
    const Eigen::Vector3d a_des = r.a_N + o_.kd.cwiseProduct(v_sp - m.v_N) + o_.ki.cwiseProduct(integral_);
    // Rotor specific force: m a = R (F_rot + F_other) + m g e3.
    const Wrench<double> other =
        o_.model_wrench ? ModelWrench(model_, x, actuators_.u(), actuators_.u_dot()) : Wrench<double>{};
    const Eigen::Vector3d f_N = a_des - gravity_ * Eigen::Vector3d::UnitZ() - m.R_NB * other.F_B / mass_;
    const ThrustAttitude d = ThrustAndAttitude(f_N, r.psi, m.R_NB, mass_, gravity_, o_.flight);
    // Desired body rate: filtered derivative of the *reference* attitude R_ref (the attitude that
    // gives a_ref at ψ_ref, no feedback terms, so measurement noise is not differentiated). It
    // contains ψ̇_ref and the thrust-direction rate, i.e. the jerk feed-forward. Without the filter
    // option: the reference heading rate alone.
    Eigen::Vector3d w_d;
    if (o_.ff_filter > 0) {
      const Eigen::Matrix3d R_ref =
          ThrustAndAttitude(r.a_N - gravity_ * Eigen::Vector3d::UnitZ(), r.psi, m.R_NB, mass_, gravity_, o_.flight).R_des;
      if (have_prev_) {
        const Eigen::Vector3d w_raw = ClampNorm(AttitudeError(R_ref, R_ref_prev_) / dt_, o_.flight.rate_max);
        w_ff_ += dt_ / (o_.ff_filter + dt_) * (w_raw - w_ff_);
      }
      w_d = m.R_NB.transpose() * R_ref * w_ff_;
      R_ref_prev_ = R_ref;
      have_prev_ = true;
    } else {
      w_d = HeadingRateFeedForward(m.R_NB, d, r.psi_rate);
    }
    // Inner loop: dynamic inversion of J Ω̇ = M − Ω × J Ω + M_other.
    const Eigen::Vector3d e_R = AttitudeError(m.R_NB, d.R_des);
    const Eigen::Vector3d w_sp =
        w_d - ClampNorm(e_R.cwiseProduct(o_.kR).cwiseQuotient(o_.kW), o_.flight.rate_max);
    // Attitude integral (constant moment errors: e.g. a k_T mismatch changes the rotor reaction
    // torque for a given thrust); only while the rate setpoint is not limited.
    if (e_R.cwiseProduct(o_.kR).cwiseQuotient(o_.kW).norm() <= o_.flight.rate_max)
      for (int i = 0; i < 3; ++i)
        integral_R_[i] = ConditionalIntegrate(integral_R_[i], e_R[i] * dt_, saturated(),
                                              o_.kRi[i] > 0 ? o_.attitude_integral_max / o_.kRi[i] : 0.0);
    const Eigen::Vector3d alpha = o_.kW.cwiseProduct(w_sp - m.w_B) - o_.kRi.cwiseProduct(integral_R_);
    const Eigen::Vector3d M = J_ * alpha + m.w_B.cross(J_ * m.w_B) - other.M_B;
    return Allocate(d.Fx, d.Fz, M);
  }

  NdiOptions o_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero(), integral_R_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_ff_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_ref_prev_ = Eigen::Matrix3d::Identity();
  bool have_prev_ = false;
};

}  // namespace

ControllerType NdiType() {
  return {"ndi",
          "nonlinear dynamic inversion: PD+I position loop with reference acceleration, inverted rotational "
          "dynamics with rotor gyroscopic and drag feed-forward, allocation (docs/control-nonlinear.md)",
          [](const ControllerSetup& s, const ControllerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<Ndi>(s, ReadNdiOptions(o));
          }};
}

}  // namespace tiltrotor::controllers
