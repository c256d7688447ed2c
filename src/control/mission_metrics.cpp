// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/mission_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/control/metrics.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/wing.hpp"

namespace tiltrotor {

MissionMetrics ComputeMissionMetrics(const SimulationResult& result, const MissionReference& mission,
                                     const Model<double>& plant, const ReferenceClock& clock) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MissionMetrics out;
  out.landing_error_m = out.touchdown_speed_m_s = kNaN;
  const auto& S = result.samples;
  const VehicleParams& v = plant.vehicle();
  const bool wing = v.wing && v.components.On("wing");
  // The ground contact component's index in the samples' wrenches.
  std::optional<std::size_t> ground;
  for (std::size_t c = 0; c < result.component_names.size(); ++c)
    if (result.component_names[c] == "ground_contact") ground = c;
  const double weight = v.mass * plant.environment().gravity;
  const double cl_max = wing ? CalcMaxLiftCoefficient(*v.wing).C_L_max : 0.0;
  for (const MissionReference::Span& span : mission.spans()) {
    LegMetrics L;
    L.type = span.type;
    L.t_start = clock.FlightTime(span.t_start);
    L.t_end = clock.FlightTime(span.t_end);
    L.max_alpha_deg = kNaN;
    bool entered = false;
    double power_prev = 0, t_prev = 0;
    Eigen::Vector2d p_prev = Eigen::Vector2d::Zero();
    for (const Sample& s : S) {
      const double tau = clock.Tau(s.t);
      if (tau < span.t_start - 1e-12 || tau > span.t_end + 1e-12) continue;
      const double altitude = -s.x[2];
      const double power = ShaftPower(plant, s);
      if (!entered) {
        L.entry_altitude_m = altitude;
        entered = true;
      } else {
        L.energy_J += 0.5 * (power + power_prev) * (s.t - t_prev);
        L.distance_m += (s.x.head<2>() - p_prev).norm();
      }
      power_prev = power;
      t_prev = s.t;
      p_prev = s.x.head<2>();
      L.altitude_loss_m = std::max(L.altitude_loss_m, L.entry_altitude_m - altitude);
      L.max_pitch_deg = std::max(L.max_pitch_deg, std::abs(s.x[7]) * kRadToDeg);
      const Eigen::Matrix3d R = RotationFromEuler(s.x[6], s.x[7], s.x[8]);
      const Eigen::Vector3d air_B = s.x.segment<3>(3) - R.transpose() * s.wind_N;
      // α counts where the wing matters, by the trims' stall rule (VTOL_SPEC §5): at an airspeed where
      // it could carry TrimRules' wing_weight_fraction (20 %) of the weight, ½ρV²S C_L,max ≥ 0.2 m g
      // (tt1-vtol: V ≥ 4.7 m/s), whatever it carries: a stalled wing carries less, and its α must not
      // drop out of the count for that. V is the airspeed in the plane of symmetry, √(u² + w²), and
      // the air comes from ahead or below (|α| ≤ 90°): a hover in a crosswind (the air along y_B)
      // or drifting tail first in a tailwind (α near ±180°) is no stall of the wing's.
      const double q = 0.5 * plant.environment().AirDensity(s.x[2]) * (air_B.x() * air_B.x() + air_B.z() * air_B.z());
      if (wing && air_B.x() >= 0 && q * v.wing->area * cl_max >= TrimRules{}.wing_weight_fraction * weight) {
        const double alpha = std::atan2(air_B.z(), air_B.x()) * kRadToDeg;
        L.max_alpha_deg = std::isnan(L.max_alpha_deg) ? alpha : std::max(L.max_alpha_deg, alpha);
      }
    }
    const double duration = L.t_end - L.t_start;
    L.mean_power_W = duration > 0 ? L.energy_J / duration : 0;
    L.stall_margin_deg = wing && !std::isnan(L.max_alpha_deg) ? v.wing->stall_angle * kRadToDeg - L.max_alpha_deg : kNaN;
    out.legs.push_back(L);
  }
  // The landing: the last land leg.
  const auto& spans = mission.spans();
  const auto land = std::find_if(spans.rbegin(), spans.rend(),
                                 [](const MissionReference::Span& s) { return s.type == MissionLeg::Type::kLand; });
  if (land != spans.rend() && !S.empty()) {
    const auto contact = [&](const Sample& x) { return x.wrenches[*ground].F_B.norm() != 0; };
    // Landed: on the ground at the end (with a ground contact component), else the land leg's reference
    // has ended. A run that ends in the air (its duration shorter than the mission) has no landing.
    const bool landed = ground ? contact(S.back()) : clock.Tau(S.back().t) >= land->t_end;
    const Eigen::Vector3d target = mission.At(land->t_end).p_N;
    if (landed) out.landing_error_m = (S.back().x.head<2>() - target.head<2>()).norm();
    if (ground) {
      // The last touchdown: the first ground contact after the vehicle was last airborne, 5 cm or more
      // above where it rests at the end, in contact (a landing before the land leg, e.g. after an
      // abort, counts; the gear's millimetre settling after it does not).
      std::size_t i = S.size();
      if (landed) {
        const double rest = S.back().x[2];
        std::size_t airborne = S.size();
        while (airborne > 0 && (contact(S[airborne - 1]) || S[airborne - 1].x[2] > rest - 0.05)) --airborne;
        i = airborne;
        while (i < S.size() && !contact(S[i])) ++i;
      }
      if (i > 0 && i < S.size()) {
        const Sample& before = S[i - 1];
        out.touchdown_speed_m_s = (RotationFromEuler(before.x[6], before.x[7], before.x[8]) * before.x.segment<3>(3)).z();
      }
    }
  }
  return out;
}

double MissionMetrics::MaxAltitudeLoss(MissionLeg::Type type) const {
  double loss = std::numeric_limits<double>::quiet_NaN();
  for (const LegMetrics& l : legs)
    if (l.type == type) loss = std::isnan(loss) ? l.altitude_loss_m : std::max(loss, l.altitude_loss_m);
  return loss;
}

double MissionMetrics::MinForwardFlightStallMargin() const {
  using T = MissionLeg::Type;
  double margin = std::numeric_limits<double>::quiet_NaN();
  for (const LegMetrics& l : legs)
    if ((l.type == T::kTransition || l.type == T::kCruise || l.type == T::kBackTransition) &&
        !std::isnan(l.stall_margin_deg))
      margin = std::isnan(margin) ? l.stall_margin_deg : std::min(margin, l.stall_margin_deg);
  return margin;
}

double MissionMetrics::EnergyPerKm(MissionLeg::Type type) const {
  double energy = 0, distance = 0;
  for (const LegMetrics& l : legs)
    if (l.type == type) {
      energy += l.energy_J;
      distance += l.distance_m;
    }
  return distance >= kMinEnergyPerKmDistance ? 1000 * energy / distance : std::numeric_limits<double>::quiet_NaN();
}

namespace {
using Leg = MissionLeg::Type;
constexpr MissionSummaryField kSummaryFields[] = {
    {"transition_loss_m", "the largest altitude loss of the forward transitions [m]",
     [](const MissionMetrics& m) { return m.MaxAltitudeLoss(Leg::kTransition); }},
    {"back_transition_loss_m", "the largest altitude loss of the back-transitions [m]",
     [](const MissionMetrics& m) { return m.MaxAltitudeLoss(Leg::kBackTransition); }},
    {"stall_margin_deg", "the least stall margin of the forward-flight legs [deg]",
     [](const MissionMetrics& m) { return m.MinForwardFlightStallMargin(); }},
    {"landing_error_m", "horizontal distance from the final position to the landing point [m]",
     [](const MissionMetrics& m) { return m.landing_error_m; }},
    {"touchdown_speed_m_s", "descent speed at the last touchdown [m/s]",
     [](const MissionMetrics& m) { return m.touchdown_speed_m_s; }},
    {"cruise_energy_per_km_J", "shaft energy per km of ground track in the cruise legs [J/km]",
     [](const MissionMetrics& m) { return m.EnergyPerKm(Leg::kCruise); }},
};
}  // namespace

std::span<const MissionSummaryField> MissionSummaryFields() { return kSummaryFields; }

const MissionSummaryField* FindMissionSummaryField(std::string_view name) {
  for (const MissionSummaryField& f : kSummaryFields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace tiltrotor
