// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/params.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <utility>

#include "tiltrotor/math/atmosphere.hpp"

namespace tiltrotor {
namespace {

void RequireFinite(const std::string& field, double v) {
  if (!std::isfinite(v)) throw ParameterError(field, fmt::format("value {} is not a finite number", v));
}
void RequirePositive(const std::string& field, double v) {
  RequireFinite(field, v);
  if (!(v > 0)) throw ParameterError(field, fmt::format("value {} must be > 0", v));
}
void RequireNonNegative(const std::string& field, double v) {
  RequireFinite(field, v);
  if (v < 0) throw ParameterError(field, fmt::format("value {} must be >= 0", v));
}
template <typename Derived> void RequireFinite(const std::string& field, const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) RequireFinite(fmt::format("{}[{}]", field, i), m.derived().data()[i]);
}

}  // namespace

void VehicleParams::Validate() const {
  RequirePositive("mass", mass);
  // Derived quantities must be finite too (docs/limits.md): a finite but huge number can overflow
  // in the model's first product and turn every result into NaN.
  if (!std::isfinite(mass * Isa::kG0))
    throw ParameterError("mass", fmt::format("value {} kg gives a weight m g0 = {} N at standard gravity: expected a "
                                             "mass whose weight is a finite number (< {:.3g} kg)",
                                             mass, mass * Isa::kG0, std::numeric_limits<double>::max() / Isa::kG0));
  RequireFinite("inertia", inertia);
  if (!inertia.isApprox(inertia.transpose(), 1e-12))
    throw ParameterError("inertia", "the inertia tensor must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(inertia);
  const Eigen::Vector3d I = es.eigenvalues();  // ascending principal moments
  if (!(I[0] > 0))
    throw ParameterError("inertia", fmt::format("the inertia tensor is not positive definite "
                                                "(principal moments {:.6g}, {:.6g}, {:.6g} kg m^2)",
                                                I[0], I[1], I[2]));
  // Triangle inequality of principal moments: I_max <= I_a + I_b (a physical mass distribution).
  if (I[2] > (I[0] + I[1]) * (1 + 1e-12))
    throw ParameterError("inertia", fmt::format("principal moments {:.6g}, {:.6g}, {:.6g} kg m^2 violate the "
                                                "triangle inequality (largest must be <= sum of the others)",
                                                I[0], I[1], I[2]));
  if (!std::isfinite(1 / I[0]))
    throw ParameterError("inertia", fmt::format("the smallest principal moment {:.6g} kg m^2 has no finite inverse",
                                                I[0]));
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = rotors[i];
    const std::string p = fmt::format("rotors.{}.", kRotorNames[i]);
    RequireFinite(p + "position", r.position_B);
    RequireNonNegative(p + "k_T", r.k_T);
    RequireNonNegative(p + "k_Q", r.k_Q);
    if (r.sigma != 1 && r.sigma != -1) throw ParameterError(p + "spin", fmt::format("value {} must be +1 or -1", r.sigma));
    RequireNonNegative(p + "inertia", r.inertia);
    RequireNonNegative(p + "omega_min", r.omega_min);
    RequirePositive(p + "omega_max", r.omega_max);
    if (r.omega_min >= r.omega_max)
      throw ParameterError(p + "omega_min", fmt::format("value {} must be < omega_max = {}", r.omega_min, r.omega_max));
    // Static thrust at full speed (sea-level density for a propeller) and the rotor's momentum.
    const double k_T = r.propeller ? r.propeller->StaticThrustCoefficient(Isa::kP0 / (Isa::kR * Isa::kT0)) : r.k_T;
    for (const auto& [what, v] : {std::pair{"thrust", k_T * r.omega_max * r.omega_max},
                                  std::pair{"drag torque", r.k_Q * r.omega_max * r.omega_max},
                                  std::pair{"angular momentum", r.inertia * r.omega_max}})
      if (!std::isfinite(v))
        throw ParameterError(p + "omega_max", fmt::format("value {} rad/s gives a {} of {} at full speed: expected "
                                                          "a speed at which thrust, torque and momentum are finite",
                                                          r.omega_max, what, v));
    RequirePositive(p + "tau_up", r.tau_up);
    RequirePositive(p + "tau_down", r.tau_down);
    RequireNonNegative(p + "k_drag", r.k_drag);
    if (r.propeller) {
      r.propeller->Validate(p + "propeller.");
      if (r.k_T != 0 || r.k_Q != 0)
        throw ParameterError(p + "propeller", fmt::format("a rotor has either a propeller or static coefficients: "
                                                          "k_T = {}, k_Q = {} must be 0 with a propeller",
                                                          r.k_T, r.k_Q));
    }
  }
  RequireFinite("tilt.delta_min", tilt.delta_min);
  RequireFinite("tilt.delta_max", tilt.delta_max);
  if (tilt.delta_min >= tilt.delta_max)
    throw ParameterError("tilt.delta_min", fmt::format("tilt limits reversed: min {} rad must be < max {} rad",
                                                       tilt.delta_min, tilt.delta_max));
  RequirePositive("tilt.tau", tilt.tau);
  RequirePositive("tilt.rate_max", tilt.rate_max);
  if (elevons) {
    RequirePositive("elevons.eta_max", elevons->eta_max);
    if (elevons->eta_max >= 1.5707963267948966)
      throw ParameterError("elevons.eta_max", fmt::format("value {} rad must be < pi/2 (90 deg)", elevons->eta_max));
    RequirePositive("elevons.tau", elevons->tau);
    RequirePositive("elevons.rate_max", elevons->rate_max);
  }
  if (wing) wing->Validate("wing.");
  if (landing_gear) landing_gear->Validate("landing_gear.");
  if (components.On("ground_contact") && !landing_gear)
    throw ParameterError("components.ground_contact",
                         "the ground_contact component is on but the vehicle has no landing_gear");
  if (components.On("wing") && !wing)
    throw ParameterError("components.wing", "the wing component is on but the vehicle has no wing parameters");
  for (int j = 0; j < 3; ++j) {
    RequireNonNegative(fmt::format("aero.area[{}]", j), aero.area[j]);
    RequireNonNegative(fmt::format("aero.cd[{}]", j), aero.cd[j]);
    RequireNonNegative(fmt::format("aero.wetted_area[{}]", j), aero.wetted_area[j]);
  }
  RequirePositive("aero.reference_length", aero.reference_length);
  RequireFinite("aero.center_of_pressure", aero.center_of_pressure_B);
}

void RotorParams::ScaleThrust(double s) {
  k_T *= s;
  if (propeller)
    for (double& c : propeller->C_T) c *= s;
}

void RotorParams::ScaleTorque(double s) {
  k_Q *= s;
  if (propeller)
    for (double& c : propeller->C_Q) c *= s;
}

void LandingGearParams::Validate(const std::string& prefix) const {
  if (points_B.empty()) throw ParameterError(prefix + "points", "landing gear needs at least one contact point");
  for (std::size_t i = 0; i < points_B.size(); ++i)
    RequireFinite(fmt::format("{}points[{}]", prefix, i), points_B[i]);
  RequirePositive(prefix + "stiffness", stiffness);
  RequireNonNegative(prefix + "damping", damping);
  RequireNonNegative(prefix + "friction", friction);
  RequirePositive(prefix + "friction_speed", friction_speed);
}

double EnvironmentParams::AirDensity(double z_N) const {
  return IsaAtmosphere<double>(constant_atmosphere ? origin_altitude : origin_altitude - z_N).density;
}

void EnvironmentParams::Validate() const {
  RequireNonNegative("gravity", gravity);
  RequireFinite("origin_altitude", origin_altitude);
  if (origin_altitude < -1000 || origin_altitude > 20000)
    throw ParameterError("origin_altitude",
                         fmt::format("value {} m is outside the ISA model's range [-1000, 20000] m", origin_altitude));
  if (ground_altitude) RequireFinite("ground_altitude", *ground_altitude);
}

}  // namespace tiltrotor
