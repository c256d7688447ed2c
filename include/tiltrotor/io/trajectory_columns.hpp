// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Operations on a trajectory read back column by column (TrajectoryColumns, io/output.hpp) for a
/// page that plots it (`tiltrotor report`): the position-error columns, a decimation that keeps every
/// column's extremes, and the columns as JSON.
#include <cstddef>
#include <string>
#include <vector>

#include "tiltrotor/io/output.hpp"

namespace tiltrotor {

/// A closed-loop run's position error as four more columns (NED, m): pos_err_{x,y,z}_N = p − p_ref
/// and pos_err_m = |p − p_ref|, from every sample (so that the error's own peaks survive a later
/// decimation). Nothing is added for a run without ref_{x,y,z}_N (open loop).
void AddPositionErrorColumns(TrajectoryColumns* t);

/// The rows a decimation keeps, in time order; `buckets` is 0 if every row is kept.
struct DecimatedRows {
  std::vector<std::size_t> idx;
  std::size_t buckets = 0;
};
/// At most `max_points` rows: every row if they fit; else a min–max decimation with the most buckets
/// that fit (found by bisection): the rows cut into that many runs of equal length, each keeping its
/// first and last row and, for every column of `columns`, the rows of its minimum and maximum
/// (non-finite values aside), so that a one-sample spike of any such column survives however long the
/// run (an evenly spread subset would step over it). Throws std::invalid_argument if even one bucket
/// does not fit, saying how many rows it needs.
DecimatedRows DecimateKeepingExtremes(const TrajectoryColumns& t, const std::vector<std::size_t>& columns,
                                      std::size_t max_points);

/// {"name": [v, ...] or v (a column constant over `rows`), ...} for the columns `shown` at the rows
/// `rows`: 6 significant digits (7 for t), null for a non-finite value.
std::string TrajectoryColumnsJson(const TrajectoryColumns& t, const std::vector<std::size_t>& shown,
                                  const std::vector<std::size_t>& rows);

}  // namespace tiltrotor
