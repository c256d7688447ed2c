// SPDX-License-Identifier: GPL-3.0-or-later
// Shards of a campaign (study/shard.hpp): `--shard I/N` or a Slurm job array, and a resumed shard's plan.
#include "tiltrotor/study/shard.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <exception>
#include <set>
#include <stdexcept>

namespace tiltrotor {

std::string Shard::Text() const { return fmt::format("{}/{}", index, count); }

Shard ResolveShard(const std::string& text) {
  Shard s;
  std::string spec = text;
  if (spec.empty()) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    if (!id || !count) return s;
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    try {
      spec = fmt::format("{}/{}", std::stol(id) - (min ? std::stol(min) : 0), count);
    } catch (const std::exception&) {
      throw std::invalid_argument(
          fmt::format("SLURM_ARRAY_TASK_ID '{}' / SLURM_ARRAY_TASK_COUNT '{}' are not integers", id, count));
    }
  }
  const auto slash = spec.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stol(spec.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    s.count = std::stol(spec.substr(slash + 1), &used);
    if (used != spec.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("shard '{}': expected I/N with integers 0 <= I < N", spec));
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument(fmt::format("shard '{}': expected I/N with 0 <= I < N", spec));
  return s;
}

ShardPlan PlanShardRuns(long runs, const Shard& shard, const std::vector<RunRecord>& finished) {
  ShardPlan plan;
  std::set<long> done;
  for (const RunRecord& r : finished) {
    if (r.run < 0 || r.run >= runs || !done.insert(r.run).second)
      throw std::invalid_argument(fmt::format("PlanShardRuns: run {} is out of [0, {}) or given twice", r.run, runs));
    if (shard.Contains(r.run)) plan.finished.push_back(r);
  }
  for (long i = shard.index; i < runs; i += shard.count) {
    ++plan.planned;
    if (!done.count(i)) plan.todo.push_back(i);
  }
  return plan;
}

}  // namespace tiltrotor
