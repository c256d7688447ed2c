// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Metrics of a flown VTOL mission (issue 15, docs/CONTROL.md "Mission metrics"): per leg the time
/// span, the altitude lost below the leg's entry altitude, peak pitch and angle of attack, the stall
/// margin, the shaft energy and the distance flown; per mission the landing position error and the
/// touchdown speed. From the logged samples (the output rate).
#include <span>
#include <string_view>
#include <vector>

#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/references/mission.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

struct LegMetrics {
  MissionLeg::Type type = MissionLeg::Type::kHover;
  double t_start = 0, t_end = 0;    ///< the flight times at which the leg's reference starts and ends [s]
  double entry_altitude_m = 0;      ///< the vehicle's altitude at the leg's start
  double altitude_loss_m = 0;       ///< max(entry altitude − altitude) over the leg, ≥ 0
  double max_pitch_deg = 0;         ///< max |θ|
  /// max angle of attack where the wing matters: its force holds up ≥ 20 % of the weight, as in the
  /// corridor's stall rule (TrimRules::wing_weight_fraction; NaN: never)
  double max_alpha_deg = 0;
  double stall_margin_deg = 0;      ///< α₀ − max α (the wing's stall angle; NaN where max α is)
  double energy_J = 0;              ///< rotor shaft energy ∫ Σ Q_i ω_i dt over the leg
  double distance_m = 0;            ///< ground track flown over the leg
  double mean_power_W = 0;          ///< energy / duration
};

/// The least ground distance an energy per km is given for [m]: a leg that goes nowhere (a hover
/// after an abort) has none.
inline constexpr double kMinEnergyPerKmDistance = 10;

struct MissionMetrics {
  std::vector<LegMetrics> legs;     ///< one per leg of the mission, in order
  /// Horizontal distance from the final position to the last landing leg's end point [m] (NaN: no
  /// landing leg, or not landed at the end: in the air with a ground contact component, else before
  /// the land leg's reference ends).
  double landing_error_m = 0;
  /// Descent speed at the last touchdown: the first ground contact after the vehicle was last 5 cm or
  /// more above where it rests at the end [m/s] (NaN: no landing leg, no ground contact component, or
  /// not on the ground at the end).
  double touchdown_speed_m_s = 0;

  // Summaries for one row per mission (evaluation.csv); NaN where no leg qualifies.
  /// The largest altitude loss of the legs of this type [m].
  double MaxAltitudeLoss(MissionLeg::Type type) const;
  /// The smallest stall margin of the forward-flight legs (transition, cruise, back-transition) [deg].
  double MinForwardFlightStallMargin() const;
  /// Energy per ground distance over the legs of this type [J/km] (NaN below kMinEnergyPerKmDistance).
  double EnergyPerKm(MissionLeg::Type type) const;
};

/// One number that sums a mission up in a table's row (evaluation.csv, a campaign's runs.csv): its
/// name (the column), what it is, and how it is read from the mission's metrics.
struct MissionSummaryField {
  std::string_view name;
  std::string_view description;
  double (*value)(const MissionMetrics&);
};
/// transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m,
/// touchdown_speed_m_s, cruise_energy_per_km_J (NaN where MissionMetrics has none).
std::span<const MissionSummaryField> MissionSummaryFields();
/// The row of `name`, or null.
const MissionSummaryField* FindMissionSummaryField(std::string_view name);

/// The mission's metrics from a run of `plant` that flew `mission` on the reference clock `clock`
/// (the closed loop's): a sample belongs to the leg its reference time lies in, and a leg's times are
/// the flight times at which its reference starts and ends.
MissionMetrics ComputeMissionMetrics(const SimulationResult& result, const MissionReference& mission,
                                     const Model<double>& plant, const ReferenceClock& clock);

}  // namespace tiltrotor
