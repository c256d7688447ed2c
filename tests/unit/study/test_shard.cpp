// SPDX-License-Identifier: GPL-3.0-or-later
// Shards of a campaign (study/shard.hpp): `--shard I/N`, Slurm's job array, a resumed shard's plan.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tiltrotor/study/shard.hpp"

namespace tiltrotor {
namespace {


/// Sets (or, with nullopt, unsets) an environment variable for the scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    Set(value);
  }
  ~ScopedEnv() { Set(old_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  void Set(const std::optional<std::string>& v) {
    if (v)
      ::setenv(name_, v->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  const char* name_;
  std::optional<std::string> old_;
};

/// The std::invalid_argument message of ResolveShard(text), or "" if it resolves.
std::string ShardError(const std::string& text) {
  try {
    ResolveShard(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Shard, ParsesIOfNAndRefusesTheRest) {
  const ScopedEnv id("SLURM_ARRAY_TASK_ID", std::nullopt), count("SLURM_ARRAY_TASK_COUNT", std::nullopt);
  const Shard s = ResolveShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.Text(), "2/5");
  EXPECT_TRUE(s.Contains(7));
  EXPECT_FALSE(s.Contains(8));
  const Shard whole = ResolveShard("");  // no --shard, no Slurm array: the whole campaign
  EXPECT_EQ(whole.Text(), "0/1");
  for (const char* bad : {"2", "a/3", "1/3x", "1x/3", "/3", "1/"})
    EXPECT_EQ(ShardError(bad), std::string("shard '") + bad + "': expected I/N with integers 0 <= I < N") << bad;
  for (const char* bad : {"3/3", "-1/3", "0/0"})
    EXPECT_EQ(ShardError(bad), std::string("shard '") + bad + "': expected I/N with 0 <= I < N") << bad;
}

TEST(Shard, ComesFromSlurmsJobArrayWithoutShard) {
  const ScopedEnv id("SLURM_ARRAY_TASK_ID", "7"), count("SLURM_ARRAY_TASK_COUNT", "4"), min("SLURM_ARRAY_TASK_MIN", "5");
  EXPECT_EQ(ResolveShard("").Text(), "2/4");  // tasks 5..8 are shards 0..3
  EXPECT_EQ(ResolveShard("1/3").Text(), "1/3");  // --shard wins
  {
    const ScopedEnv no_min("SLURM_ARRAY_TASK_MIN", std::nullopt), three("SLURM_ARRAY_TASK_ID", "3");
    EXPECT_EQ(ResolveShard("").Text(), "3/4");  // tasks numbered from 0
  }
  {
    const ScopedEnv no_count("SLURM_ARRAY_TASK_COUNT", std::nullopt);
    EXPECT_EQ(ResolveShard("").Text(), "0/1");  // ID without COUNT: not an array
  }
  {
    const ScopedEnv word("SLURM_ARRAY_TASK_ID", "seven");
    EXPECT_EQ(ShardError(""), "SLURM_ARRAY_TASK_ID 'seven' / SLURM_ARRAY_TASK_COUNT '4' are not integers");
  }
  const ScopedEnv beyond("SLURM_ARRAY_TASK_ID", "9");
  EXPECT_EQ(ShardError(""), "shard '4/4': expected I/N with 0 <= I < N");
}

RunRecord Record(long run) {
  RunRecord r;
  r.run = run;
  r.status = "completed";
  return r;
}

TEST(Shard, PlanKeepsTheShardsFinishedRunsAndListsTheRest) {
  const Shard shard{1, 3};  // of 11 runs: 1, 4, 7, 10
  const ShardPlan fresh = PlanShardRuns(11, shard, {});
  EXPECT_EQ(fresh.todo, (std::vector<long>{1, 4, 7, 10}));
  EXPECT_TRUE(fresh.finished.empty());
  EXPECT_EQ(fresh.planned, 4);
  // A journal's runs, in its order: 7 and 1 are this shard's, 3 is another shard's (left out).
  const ShardPlan resumed = PlanShardRuns(11, shard, {Record(7), Record(3), Record(1)});
  ASSERT_EQ(resumed.finished.size(), 2u);
  EXPECT_EQ(resumed.finished[0].run, 7);
  EXPECT_EQ(resumed.finished[1].run, 1);
  EXPECT_EQ(resumed.todo, (std::vector<long>{4, 10}));
  EXPECT_EQ(resumed.planned, 4);
  EXPECT_THROW(PlanShardRuns(11, shard, {Record(4), Record(4)}), std::invalid_argument);
  EXPECT_THROW(PlanShardRuns(11, shard, {Record(13)}), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
