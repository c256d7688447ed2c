// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The conversion corridor of a winged tilt-rotor (VTOL_SPEC §6): the set of (airspeed V, collective
/// tilt δ_c) at which a feasible corridor(δ_c) trim exists (§5), the min-power schedule through it
/// and the airplane trim's speed limits (stall speed, top speed). Docs: docs/corridor.md.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/analysis/forward_trim.hpp"

namespace tiltrotor {

struct CorridorSpec {
  std::vector<double> airspeeds;  ///< V [m/s], ascending, ≥ 0 (default grid 0:1:25)
  std::vector<double> tilts;      ///< δ_c [rad], ascending (default grid 0:1:95 deg)
  Eigen::Vector3d p_NB_N = Eigen::Vector3d::Zero();  ///< position, NED [m] (ISA density)
  TrimRules rules;
  /// Every grid point is solved, also beyond the first infeasible tilt of an airspeed (finds disjoint
  /// intervals; slower). By default each airspeed is traced outwards from its min-power tilt until the
  /// first infeasible tilt on each side, which finds the one interval VTOL_SPEC §6 expects.
  bool scan_all = false;
  /// Called after each airspeed with (airspeeds done, airspeeds in all) (e.g. a progress bar).
  std::function<void(int, int)> progress;
  /// The default grids of VTOL_SPEC §6: V = 0, 1, …, 25 m/s and δ_c = 0°, 1°, …, 95°.
  static CorridorSpec Default();
  void Validate() const;
};

/// One grid point.
struct CorridorPoint {
  double airspeed = 0;      ///< V [m/s]
  double tilt = 0;          ///< δ_c [rad]
  bool solved = false;      ///< a trim was attempted (false: beyond an edge, not solved)
  bool feasible = false;
  double theta = 0, alpha = 0;  ///< [rad] (solved points)
  double shaft_power = 0;   ///< [W] (solved points)
  /// What makes a solved point infeasible: the first broken rule by name (ForwardTrim::broken_rules,
  /// e.g. "theta", "stall", "omega_l_max", "solver") and its message.
  std::string limit, reason;
};

/// One airspeed of the corridor.
struct CorridorSpeed {
  double airspeed = 0;  ///< V [m/s]
  /// The feasible tilt intervals [δ_lo, δ_hi] on the grid [rad] (empty: none at this speed).
  std::vector<std::pair<double, double>> intervals;
  /// The min-power trim (δ_c free) at this speed, if one is feasible: the schedule's point.
  std::optional<ForwardTrim> min_power;
};

struct Corridor {
  std::string vehicle;
  CorridorSpec spec;
  std::vector<CorridorSpeed> speeds;  ///< one per spec.airspeeds
  std::vector<CorridorPoint> points;  ///< airspeed-major: points[i * tilts + j]
  /// The airplane trim's speed limits (VTOL_SPEC §9 W-9): the stall speed, where its α reaches
  /// α₀ − stall margin, and the top speed, where a rotor reaches ω_max (none unless crossed between two
  /// grid airspeeds).
  std::optional<double> stall_speed, top_speed;
  int trims = 0;         ///< trims solved
  long iterations = 0;   ///< solver iterations, summed
  double wall_time_s = 0;
};

/// Compute the corridor. Throws ParameterError for a vehicle without wing and elevons
/// (ForwardTrimSolver) and std::invalid_argument for a bad spec.
Corridor ComputeCorridor(const Model<double>& model, const CorridorSpec& spec);

/// The airplane trim's stall speed (its α reaches α₀ − stall margin) and top speed (a rotor reaches
/// ω_max), by bisection on the airspeed to 1e-9 m/s within [v_lo, v_hi]; none unless the limit is
/// crossed within the bracket (with converged airplane trims at both ends).
std::optional<double> AirplaneStallSpeed(ForwardTrimSolver& solver, const ForwardTrimSpec& base, double v_lo, double v_hi);
std::optional<double> AirplaneTopSpeed(ForwardTrimSolver& solver, const ForwardTrimSpec& base, double v_lo, double v_hi);

}  // namespace tiltrotor
