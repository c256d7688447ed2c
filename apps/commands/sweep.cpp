// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor sweep`: a Monte Carlo campaign on all cores or MPI ranks (docs/sweep.md); `tiltrotor
// sweep-merge`: combine shard directories into the results of a single run. The shards and the MPI
// distribution are study's (study/shard.hpp, study/distributed.hpp), the result files, the lock and
// the journal io's (io/campaign.hpp); this file parses the options, calls them and prints.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common.hpp"
#include "progress.hpp"
#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/study/distributed.hpp"
#include "tiltrotor/study/shard.hpp"

namespace tiltrotor::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string campaign, output_dir, shard;
  std::optional<long> runs, only;
  int threads = 0;
  bool resume = false, quiet = false;
};

int RunSweep(const SweepArgs& a) {
  const MpiSession mpi;  // under mpirun: MPI from here to the end (study/distributed.hpp)
  Campaign c = LoadCampaign(a.campaign);
  CheckScenario(c.base);  // its trims and controller, before anything runs
  if (a.runs) SetCampaignRuns(c, *a.runs);
  if (a.threads < 0) throw UsageError(fmt::format("sweep: --threads {}: expected >= 0 (0: all cores)", a.threads));
  const CampaignHeader header = MakeHeader(c);
  if (mpi.rank() > 0) {
    if (!a.only) RunMpiWorker(mpi, c);
    return 0;
  }
  const fs::path dir = a.output_dir;
  if (a.only && (*a.only < 0 || *a.only >= c.runs))
    throw UsageError(fmt::format("sweep: --only {}: expected a run index in [0, {})", *a.only, c.runs));
  Shard shard;
  try {
    shard = ResolveShard(a.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("sweep: {}", e.what()));
  }
  // Everything is checked before a file is touched: the directory can hold results, no other sweep
  // writes there (the lock, held to the end), and a --resume journal is of this campaign.
  CreateOutputDirectory(dir);
  const DirectoryLock lock(dir);

  if (a.only) {
    const long i = *a.only;
    ScenarioResult result;
    const RunRecord r = RunCampaignIndex(c, i, &result);
    WriteFileAtomic(dir / "runs.csv", [&](std::ostream& os) { os << CsvHeaderLine(header) << "\n" << CsvRowLine(header, r) << "\n"; });
    if (r.status != "error") {
      // The run's scenario: its plant's geometry (CoM shifts move the hubs) is drawn by `tiltrotor report`.
      nlohmann::json extra = ScenarioDescriptionJson(MakeRunScenario(c, r.parameters, r.seed));
      extra.update({{"campaign", c.name}, {"run", i}, {"seed", r.seed}});
      WriteScenarioOutputs(dir / fmt::format("run-{}", i), result, extra);
    }
    if (!a.quiet)
      std::cout << fmt::format("run {}: {}, {}{}\n", i, r.status, r.pass ? "pass" : "fail",
                               r.reason.empty() ? "" : " (" + r.reason + ")");
    return 0;
  }

  MpiMaster master(mpi);  // from here the workers are released whatever happens before the distribution
  Journal::Contents resumed;
  if (a.resume) resumed = Journal::Read(dir / ".journal", header, shard.Text());
  ShardPlan plan = PlanShardRuns(c.runs, shard, resumed.finished);
  if (!a.quiet && resumed.dropped > 0)
    std::cerr << fmt::format("sweep: resuming: {} journal line{} failed the checksum (edited, or of another "
                             "campaign) or repeated a run: {} run again\n",
                             resumed.dropped, resumed.dropped == 1 ? "" : "s", resumed.dropped == 1 ? "it is" : "they are");
  // Results of an earlier run in this directory would be stale: removed before anything runs, so an
  // interrupted campaign never leaves complete-looking result files behind.
  RemoveCampaignResults(dir);
  Journal journal(dir / ".journal", header, shard.Text(), plan.finished);
  if (!a.quiet && !plan.finished.empty())
    std::cerr << fmt::format("sweep: resuming: {} of {} runs already done\n", plan.finished.size(), plan.planned);

  Progress progress(static_cast<long>(plan.todo.size()), "runs", a.quiet);
  const auto on_done = [&](const RunRecord& r) {
    journal.Append(r);
    progress.Step(fmt::format("run {}: {}", r.run, r.pass ? "pass" : r.status == "completed" ? "fail" : r.status));
  };
  const std::vector<RunRecord> fresh =
      mpi.distributed() ? master.Run(c, plan.todo, on_done) : RunCampaignIndices(c, plan.todo, a.threads, on_done);
  progress.Finish();
  std::vector<RunRecord> all = std::move(plan.finished);
  all.insert(all.end(), fresh.begin(), fresh.end());
  nlohmann::json extra = {{"provenance", ScenarioProvenanceJson(c.base)}};  // the base scenario and the campaign file
  if (shard.count > 1) extra["shard"] = shard.Text();
  WriteCampaignResults(dir, header, all, extra);
  if (!a.quiet) {
    const nlohmann::json agg = AggregateRuns(header, all);
    std::cout << fmt::format("{} of {} runs passed ({:.1f} %, Wilson 95 % [{:.1f}, {:.1f}] %); wrote {}/runs.csv, aggregate.json, aggregate.md\n",
                             agg["passed"].get<long>(), all.size(), 100 * agg["success_rate"].get<double>(),
                             100 * agg["success_rate_wilson95"][0].get<double>(),
                             100 * agg["success_rate_wilson95"][1].get<double>(), dir.string());
  }
  // A run that could not be built (or threw) is a configuration error: exit 2, after writing the results.
  const auto error = std::find_if(all.begin(), all.end(), [](const RunRecord& r) { return r.status == "error"; });
  if (error != all.end()) {
    const auto n = std::count_if(all.begin(), all.end(), [](const RunRecord& r) { return r.status == "error"; });
    std::cerr << fmt::format("tiltrotor: sweep: {} of {} runs are errors (NaN metrics, status error), the first: run {}: {}\n",
                             n, all.size(), error->run, error->reason);
    return 2;
  }
  return 0;
}

}  // namespace

Command RegisterSweep(CLI::App& parent) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sw = parent.add_subcommand("sweep", "Run a Monte Carlo campaign (runs.csv, aggregate.json, aggregate.md)");
  sw->add_option("campaign", a->campaign, "Campaign YAML file")->required();
  sw->add_option("-o,--output", a->output_dir, "Output directory")->required();
  sw->add_option("--runs", a->runs, "Override the file's number of runs");
  sw->add_option("--threads", a->threads, "Worker threads (default 0: all cores)");
  sw->add_option("--only", a->only, "Run only this run index (0-based) and write its trajectory to DIR/run-I/");
  sw->add_option("--shard", a->shard, "Run shard I of N (runs with index % N == I); default from SLURM_ARRAY_TASK_ID/COUNT");
  sw->add_flag("--resume", a->resume, "Skip the runs already in DIR/.journal");
  sw->add_flag("-q,--quiet", a->quiet, "No progress and no summary line");
  return {sw, [a] { return RunSweep(*a); }};
}

Command RegisterSweepMerge(CLI::App& parent) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* m = parent.add_subcommand("sweep-merge", "Merge shard directories of one campaign into complete results");
  m->add_option("dirs", *dirs, "Shard output directories")->required();
  m->add_option("-o,--output", *out, "Output directory")->required();
  return {m, [dirs, out] {
            std::vector<fs::path> paths(dirs->begin(), dirs->end());
            CheckOutputDirectory(*out);
            try {
              MergeCampaignResults(paths, *out);
            } catch (const std::runtime_error& e) {
              throw UsageError(fmt::format("sweep-merge: {}", e.what()));
            }
            std::cout << fmt::format("merged {} directories into {}/runs.csv\n", paths.size(), *out);
            return 0;
          }};
}

}  // namespace tiltrotor::cli
