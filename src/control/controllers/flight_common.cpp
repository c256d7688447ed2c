// SPDX-License-Identifier: GPL-3.0-or-later
#include "flight_common.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/model/actuators.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::controllers {

FlightOptions ReadFlightOptions(const ControllerOptions& o, const std::string& forward_default) {
  FlightOptions f;
  const std::string mode = o.Choice("forward_force", {"tilt", "pitch", "blend"}, forward_default);
  f.forward = mode == "tilt" ? ForwardForce::kTilt : mode == "pitch" ? ForwardForce::kPitch : ForwardForce::kBlend;
  f.tilt_accel_max = o.Number("tilt_accel_max_m_s2", f.tilt_accel_max, 0, 20);
  f.tilt_max = o.Number("tilt_max_deg", f.tilt_max / kDegToRad, 1, 80) * kDegToRad;
  f.thrust_min = o.Number("thrust_min_g", f.thrust_min, 0.01, 1);
  f.rate_max = o.Number("rate_max_deg_s", f.rate_max / kDegToRad, 1, 2000) * kDegToRad;
  f.thrust_max_fraction = o.Number("thrust_max_fraction", f.thrust_max_fraction, 0.3, 1);
  return f;
}

ThrustAttitude ThrustAndAttitude(const Eigen::Vector3d& f_in, double psi_des, const Eigen::Matrix3d& R_NB,
                                 double mass, double gravity, const FlightOptions& opt) {
  Eigen::Vector3d f = f_in;
  f.z() = std::min(f.z(), -opt.thrust_min * gravity);
  const double h = std::hypot(f.x(), f.y()), h_max = std::tan(opt.tilt_max) * -f.z();
  if (h > h_max) f.head<2>() *= h_max / h;
  const double c = std::cos(psi_des), s = std::sin(psi_des);
  const Eigen::Vector3d fH(c * f.x() + s * f.y(), -s * f.x() + c * f.y(), f.z());
  double fx_pitch = 0;  // the part of the forward demand produced by pitching
  switch (opt.forward) {
    case ForwardForce::kTilt: fx_pitch = 0; break;
    case ForwardForce::kPitch: fx_pitch = fH.x(); break;
    case ForwardForce::kBlend: fx_pitch = fH.x() - std::clamp(fH.x(), -opt.tilt_accel_max, opt.tilt_accel_max); break;
  }
  ThrustAttitude d;
  d.theta = std::atan2(-fx_pitch, -fH.z());
  const double ct = std::cos(d.theta), st = std::sin(d.theta);
  const Eigen::Vector3d g(ct * fH.x() - st * fH.z(), fH.y(), st * fH.x() + ct * fH.z());  // Ry(θ)ᵀ f_H
  d.phi = std::atan2(g.y(), -g.z());
  d.psi = psi_des;
  d.R_des = RotationFromEuler(d.phi, d.theta, d.psi);
  d.Fx = mass * g.x();
  d.Fz = mass * (R_NB.transpose() * f).z();
  return d;
}

Eigen::Vector3d AttitudeError(const Eigen::Matrix3d& R_NB, const Eigen::Matrix3d& R_des) {
  const Eigen::Quaterniond q(R_des.transpose() * R_NB);
  return (q.w() >= 0 ? 2.0 : -2.0) * q.vec();
}

Eigen::Vector3d HeadingRateFeedForward(const Eigen::Matrix3d& R_NB, const ThrustAttitude& d, double psi_rate) {
  // W(φ, θ)⁻¹ [0, 0, ψ̇] = ψ̇ [−sθ, sφ cθ, cφ cθ] (MODEL_SPEC (K2)).
  const Eigen::Vector3d w_des(-std::sin(d.theta), std::sin(d.phi) * std::cos(d.theta),
                              std::cos(d.phi) * std::cos(d.theta));
  return R_NB.transpose() * d.R_des * (psi_rate * w_des);
}

void ActuatorEstimate::Reset(const InputVector<double>& u0) {
  u_ = u0;
  u_dot_.setZero(u0.size());
  first_ = true;
}

void ActuatorEstimate::Advance(const InputVector<double>& cmd_in, double dt) {
  const InputVector<double> cmd = layout_.Saturate(cmd_in);
  if (first_) {
    u_ = cmd;
    first_ = false;
  }
  u_dot_ = dynamics_.Rates<double>(u_, cmd);
  for (int i = 0; i < layout_.size(); ++i) {  // exact discretisation of each channel's lag over dt
    const ActuatorChannel& c = layout_[i];
    if (c.kind == ActuatorKind::kRotorSpeed) {
      const double tau = cmd[i] > u_[i] ? c.tau_up : c.tau_down;
      u_[i] += (1 - std::exp(-dt / tau)) * (cmd[i] - u_[i]);
    } else {
      const double step = (1 - std::exp(-dt / c.tau_up)) * (cmd[i] - u_[i]);
      u_[i] += std::clamp(step, -c.rate_max * dt, c.rate_max * dt);
    }
  }
}

Wrench<double> ModelWrench(const Model<double>& model, const Vector12<double>& x, const InputVector<double>& u,
                           const InputVector<double>& u_dot) {
  Wrench<double> w;
  const std::vector<Wrench<double>> ws = model.ComponentWrenches(x, u, u_dot, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < ws.size(); ++i)
    if (FindComponentType(model.components()[i]->name()).feed_forward) w += ws[i];
  return w;
}

FlightController::FlightController(std::string name, const ControllerSetup& setup, double thrust_max_fraction)
    : Controller(std::move(name)),
      model_(setup.vehicle, setup.environment),
      allocator_(setup.vehicle, setup.environment),
      actuators_(setup.vehicle),
      u_trim_(SolveHoverTrim(model_).u),
      dt_(1.0 / setup.rate),
      mass_(setup.vehicle.mass),
      gravity_(setup.environment.gravity),
      J_(setup.vehicle.inertia) {
  const double rho = IsaAtmosphere<double>(setup.environment.origin_altitude).density;
  for (const RotorParams& r : setup.vehicle.rotors)
    thrust_max_ += thrust_max_fraction * RotorModel(r).StaticThrustCoefficient(rho) * r.omega_max * r.omega_max;
  if (!(setup.rate > 0)) throw ParameterError("rate", fmt::format("value {} must be > 0 Hz", setup.rate));
}

FlightController::Measured FlightController::Measure(const Vector12<double>& x) {
  Measured m;
  m.p_N = x.segment<3>(StateIndex::kPos);
  m.v_B = x.segment<3>(StateIndex::kVel);
  m.w_B = x.segment<3>(StateIndex::kRate);
  m.R_NB = RotationFromEuler(x[6], x[7], x[8]);
  m.v_N = m.R_NB * m.v_B;
  return m;
}

void FlightController::ResetFlight() {
  actuators_.Reset(u_trim_);
  last_.u = u_trim_;
  last_.v.setZero();
  last_.wrench.setZero();
  last_.saturated = false;
  last_.reduction = 0;
}

InputVector<double> FlightController::Allocate(double Fx, double Fz, const Eigen::Vector3d& M_B) {
  VirtualVector W;
  W << Fx, Fz, M_B.x(), M_B.y(), M_B.z();
  VirtualVector W_limited = W;
  W_limited[1] = std::max(Fz, -thrust_max_);
  last_ = allocator_.Allocate(W_limited);
  if (W_limited[1] != Fz) {
    last_.saturated = true;
    last_.reduction = (W - last_.wrench).norm() / W.norm();
  }
  RecordSaturation(last_.saturated, last_.reduction);
  actuators_.Advance(last_.u, dt_);
  return last_.u;
}

Eigen::Vector3d Vec3Option(const ControllerOptions& o, const std::string& key, const Eigen::Vector3d& fallback,
                           double min, double max) {
  const std::vector<double> v = o.Numbers(key, 3, {fallback.x(), fallback.y(), fallback.z()}, min, max);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace tiltrotor::controllers
