// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Shards of a campaign (docs/sweep.md "Threads, shards, Slurm"): a static split of the run indices
/// over independent jobs — shard I of N runs the indices i with i mod N = I — chosen by `--shard I/N`
/// or by a Slurm job array's variables, and what a resumed shard still has to run. The shard
/// directories' merge and the journal a shard resumes from are io's (tiltrotor/io/campaign.hpp); the
/// dynamic split of one job's runs over MPI ranks is study/distributed.hpp's.
#include <string>
#include <vector>

#include "tiltrotor/study/campaign.hpp"

namespace tiltrotor {

/// Shard `index` of `count`: the runs i with i mod count = index (0 <= index < count; 0/1 is the
/// whole campaign).
struct Shard {
  long index = 0, count = 1;
  /// "I/N": how the journal and campaign.json name the shard.
  std::string Text() const;
  /// Whether run `run` (>= 0) is this shard's.
  bool Contains(long run) const { return run % count == index; }
};

/// The shard of `text` ("I/N", integers with 0 <= I < N), or, when `text` is empty, of Slurm's job
/// array: SLURM_ARRAY_TASK_ID minus SLURM_ARRAY_TASK_MIN (0 if unset) of SLURM_ARRAY_TASK_COUNT,
/// when both ID and COUNT are set; else the whole campaign (0/1). Throws std::invalid_argument for
/// a malformed text or non-integer Slurm variables (the message names them: "shard '1/0': expected
/// I/N with 0 <= I < N").
Shard ResolveShard(const std::string& text);

/// What a shard runs, given the runs an earlier attempt already finished (`--resume`).
struct ShardPlan {
  std::vector<RunRecord> finished;  ///< the given finished runs of this shard, in their order
  std::vector<long> todo;           ///< the shard's other runs, ascending
  long planned = 0;                 ///< the shard's runs in all (finished + todo)
};
/// The plan of `shard` of a campaign of `runs` runs. `finished` holds each run at most once, each in
/// [0, runs) (a journal's rows, Journal::Read); those of other shards are left out.
ShardPlan PlanShardRuns(long runs, const Shard& shard, const std::vector<RunRecord>& finished);

}  // namespace tiltrotor
