// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The table of a controller × scenario evaluation (`tiltrotor evaluate`, docs/CONTROL.md; the runs
/// are study/evaluation.hpp's): its columns and files.
#include <filesystem>
#include <string>
#include <vector>

#include "tiltrotor/study/evaluation.hpp"

namespace tiltrotor {

/// The CSV columns: controller, scenario, stable, settle_time_s, rms_position_error_m,
/// max_position_error_m, max_attitude_deg, saturation_fraction, then overshoot_m,
/// final_position_error_m, rms_yaw_error_deg, control_effort, command_variation_per_s, energy_J, the
/// mission's (NaN without a mission reference) transition_loss_m, back_transition_loss_m,
/// stall_margin_deg (the least of the forward-flight legs), landing_error_m, touchdown_speed_m_s,
/// cruise_energy_per_km_J, then status, reason.
std::vector<std::string> EvaluationColumns();

/// Write DIR/evaluation.csv (one row per (controller, scenario), in the given order; a NaN settle
/// time, i.e. never settled, is written as `nan`), DIR/evaluation.mat (the same table for MATLAB,
/// Octave and SciPy: one n×1 variable per column, the text columns as n×1 cell arrays, `stable` as
/// 1/0, plus `columns`, the names in CSV order; docs/matlab.md) and DIR/evaluation.md (a table of
/// the same, plus the stability criterion and the reasons of the failures), each atomically.
void WriteEvaluation(const std::filesystem::path& dir, const std::vector<EvaluationRow>& rows);

}  // namespace tiltrotor
