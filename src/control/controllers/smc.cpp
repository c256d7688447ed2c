// SPDX-License-Identifier: GPL-3.0-or-later
// Sliding mode flight controller with boundary layers (docs/control-nonlinear.md §4).
// Translational surface (NED, per axis): s_p = e_v + sat_v(Λ_p e_p) + Λ_i ∫e_p, e = actual − reference;
// a_des = a_ref − Λ_p e_v − Λ_i e_p − k_p s_p − η_p sat(s_p/Φ_p).
// Rotational surface (body, per axis): s_R = e_Ω + sat_Ω(Λ_R e_R) + Λ_Ri ∫e_R, e_Ω = Ω − Ω_d;
// Ω̇_des = −Λ_R e_Ω − Λ_Ri e_R − k_R s_R − η_R sat(s_R/Φ_R), M = J Ω̇_des + Ω × J Ω − M̂_other (the model's
// rotor gyroscopics, drag and H-force as in ndi). sat(s/Φ) replaces sign(s): inside the layer
// |s| < Φ the law is linear (gain k + η/Φ on s), which bounds the chattering; outside it the
// switching gain η dominates model errors up to η (the reaching condition s ṡ < −η' |s|).
#include <cmath>

#include "controllers.hpp"
#include "flight_common.hpp"

namespace tiltrotor::controllers {
namespace {

struct SmcOptions {
  FlightOptions flight;
  Eigen::Vector3d lambda_p, lambda_i, k_p, eta_p, phi_p;  ///< [1/s, 1/s², 1/s, m/s², m/s]
  Eigen::Vector3d lambda_R, lambda_Ri, k_R, eta_R, phi_R;  ///< [1/s, 1/s², 1/s, rad/s², rad/s]
  double attitude_integral_max = 0.5;                      ///< |Λ_Ri ∫e_R| limit [rad/s] (surface units)
  double speed_max_xy = 6, speed_max_z = 3;                ///< [m/s]
  double integral_accel_max = 2;                           ///< |Λ_i ∫e| limit [m/s] (surface units)
  bool model_wrench = true;
};

SmcOptions ReadSmcOptions(const ControllerOptions& o) {
  SmcOptions s;
  s.flight = ReadFlightOptions(o);
  s.lambda_p = Vec3Option(o, "position_lambda_1_s", {1.8, 1.8, 2.0}, 0.01, 50);
  s.lambda_i = Vec3Option(o, "position_integral_1_s2", {0.8, 0.8, 1.0}, 0, 50);
  s.k_p = Vec3Option(o, "velocity_k_1_s", {1.0, 1.0, 1.0}, 0, 100);
  s.eta_p = Vec3Option(o, "velocity_eta_m_s2", {2.5, 2.5, 3.0}, 0, 100);
  s.phi_p = Vec3Option(o, "velocity_boundary_m_s", {1.0, 1.0, 1.0}, 1e-6, 100);
  s.lambda_R = Vec3Option(o, "attitude_lambda_1_s", {8.0, 8.0, 3.0}, 0.01, 500);
  s.lambda_Ri = Vec3Option(o, "attitude_integral_1_s2", {2.0, 2.0, 1.0}, 0, 500);
  s.attitude_integral_max = o.Number("attitude_integral_max_rad_s", s.attitude_integral_max, 0, 100);
  s.k_R = Vec3Option(o, "rate_k_1_s", {4.0, 4.0, 2.0}, 0, 500);
  s.eta_R = Vec3Option(o, "rate_eta_rad_s2", {20.0, 20.0, 6.0}, 0, 1e4);
  s.phi_R = Vec3Option(o, "rate_boundary_rad_s", {2.0, 2.0, 1.5}, 1e-6, 100);
  s.speed_max_xy = o.Number("speed_max_xy_m_s", s.speed_max_xy, 0.1, 50);
  s.speed_max_z = o.Number("speed_max_z_m_s", s.speed_max_z, 0.1, 20);
  s.integral_accel_max = o.Number("integral_max_m_s", s.integral_accel_max, 0, 20);
  s.model_wrench = o.Choice("model_wrench_feedforward", {"on", "off"}, "on") == "on";
  return s;
}

Eigen::Vector3d SatVec(const Eigen::Vector3d& s, const Eigen::Vector3d& phi) {
  return Eigen::Vector3d(Sat(s.x() / phi.x()), Sat(s.y() / phi.y()), Sat(s.z() / phi.z()));
}

class Smc final : public FlightController {
 public:
  Smc(const ControllerSetup& s, const SmcOptions& o) : FlightController("smc", s, o.flight.thrust_max_fraction), o_(o) {}

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override {
    ResetFlight();
    integral_.setZero();
    integral_R_.setZero();
  }

  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    const Measured m = Measure(x);
    const Eigen::Vector3d e_p = m.p_N - r.p_N, e_v = m.v_N - r.v_N;
    // Λ_p e_p is the velocity the surface asks for: limited so large steps fly at a bounded speed.
    Eigen::Vector3d v_p = o_.lambda_p.cwiseProduct(e_p);
    const double h = v_p.head<2>().norm();
    // Integrate only where the speed limit is inactive (no wind-up on large steps), conditionally.
    const bool limited[3] = {h > o_.speed_max_xy, h > o_.speed_max_xy, std::abs(v_p.z()) > o_.speed_max_z};
    for (int i = 0; i < 3; ++i)
      if (!limited[i])
        integral_[i] = ConditionalIntegrate(integral_[i], e_p[i] * dt_, saturated(),
                                            o_.lambda_i[i] > 0 ? o_.integral_accel_max / o_.lambda_i[i] : 0.0);
    if (h > o_.speed_max_xy) v_p.head<2>() *= o_.speed_max_xy / h;
    v_p.z() = std::clamp(v_p.z(), -o_.speed_max_z, o_.speed_max_z);
    const Eigen::Vector3d s_p = e_v + v_p + o_.lambda_i.cwiseProduct(integral_);
    // d/dt of the surface's e-terms (outside the speed limit the Λ_p e_v term is dropped).
    Eigen::Vector3d lam_ev = o_.lambda_p.cwiseProduct(e_v);
    if (h > o_.speed_max_xy) lam_ev.head<2>().setZero();
    if (std::abs(o_.lambda_p.z() * e_p.z()) > o_.speed_max_z) lam_ev.z() = 0;
    const Eigen::Vector3d a_des = r.a_N - lam_ev - o_.lambda_i.cwiseProduct(e_p) - o_.k_p.cwiseProduct(s_p) -
                                  o_.eta_p.cwiseProduct(SatVec(s_p, o_.phi_p));
    const Wrench<double> other =
        o_.model_wrench ? ModelWrench(model_, x, actuators_.u(), actuators_.u_dot()) : Wrench<double>{};
    const Eigen::Vector3d f_N = a_des - gravity_ * Eigen::Vector3d::UnitZ() - m.R_NB * other.F_B / mass_;
    const ThrustAttitude d = ThrustAndAttitude(f_N, r.psi, m.R_NB, mass_, gravity_, o_.flight);
    // Rotational surface.
    const Eigen::Vector3d e_R = AttitudeError(m.R_NB, d.R_des);
    const Eigen::Vector3d e_w = m.w_B - HeadingRateFeedForward(m.R_NB, d, r.psi_rate);
    const bool rate_limited = o_.lambda_R.cwiseProduct(e_R).norm() > o_.flight.rate_max;
    if (!rate_limited)
      for (int i = 0; i < 3; ++i)
        integral_R_[i] = ConditionalIntegrate(integral_R_[i], e_R[i] * dt_, saturated(),
                                              o_.lambda_Ri[i] > 0 ? o_.attitude_integral_max / o_.lambda_Ri[i] : 0.0);
    const Eigen::Vector3d s_R = e_w + ClampNorm(o_.lambda_R.cwiseProduct(e_R), o_.flight.rate_max) +
                                o_.lambda_Ri.cwiseProduct(integral_R_);
    const Eigen::Vector3d alpha = -(rate_limited ? Eigen::Vector3d::Zero() : Eigen::Vector3d(o_.lambda_R.cwiseProduct(e_w))) -
                                  o_.lambda_Ri.cwiseProduct(e_R) - o_.k_R.cwiseProduct(s_R) -
                                  o_.eta_R.cwiseProduct(SatVec(s_R, o_.phi_R));
    const Eigen::Vector3d M = J_ * alpha + m.w_B.cross(J_ * m.w_B) - other.M_B;
    return Allocate(d.Fx, d.Fz, M);
  }

  SmcOptions o_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero(), integral_R_ = Eigen::Vector3d::Zero();
};

}  // namespace

ControllerType SmcType() {
  return {"smc",
          "sliding mode control with boundary layers on position and attitude surfaces, model-based "
          "equivalent control, allocation (docs/control-nonlinear.md)",
          [](const ControllerSetup& s, const ControllerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<Smc>(s, ReadSmcOptions(o));
          }};
}

}  // namespace tiltrotor::controllers
