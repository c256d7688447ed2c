// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor sweep`: a Monte Carlo campaign on all cores (docs/sweep.md); `tiltrotor sweep-merge`:
// combine shard directories into the results of a single run.
#include <fmt/format.h>

#include <algorithm>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#ifdef TILTROTOR_HAVE_MPI
#include <mpi.h>
#endif

#include "common.hpp"
#include "progress.hpp"
#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"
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

/// MPI (when built with it and started by mpirun): rank and size, MPI_Finalize on scope exit.
struct MpiSession {
  int rank = 0, size = 1;
  bool active = false;
  MpiSession() {
#ifdef TILTROTOR_HAVE_MPI
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")) {
      MPI_Init(nullptr, nullptr);
      active = true;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      MPI_Comm_size(MPI_COMM_WORLD, &size);
    }
#endif
  }
  ~MpiSession() {
#ifdef TILTROTOR_HAVE_MPI
    if (active) MPI_Finalize();
#endif
  }
};

#ifdef TILTROTOR_HAVE_MPI
constexpr int kTagIndex = 1, kTagRow = 2;

/// A worker rank: receive a run index (tag 1; < 0: stop), run it, send its CSV row back (tag 2).
void MpiWorker(const Campaign& c, const CampaignHeader& header) {
  while (true) {
    long index = -1;
    MPI_Recv(&index, 1, MPI_LONG, 0, kTagIndex, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    const std::string row = CsvRowLine(header, RunCampaignIndex(c, index));
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kTagRow, MPI_COMM_WORLD);
  }
}

/// Rank 0: hand out run indices to whichever rank finishes first (dynamic balancing). Each worker
/// holds up to kMpiQueueDepth indices, and a finished run's next index is sent before rank 0
/// parses and journals (fdatasync) its row, so a worker never waits for rank 0. Rank 0 runs
/// campaign runs too, on one thread of its own that takes indices from the same list (only the
/// main thread calls MPI), so N ranks on N cores keep N cores computing.
constexpr int kMpiQueueDepth = 4;
std::vector<RunRecord> MpiMaster(const Campaign& c, const CampaignHeader& header, const std::vector<long>& todo,
                                 int size, const std::function<void(const RunRecord&)>& on_done) {
  std::vector<RunRecord> out;
  std::mutex mutex;  // guards next, local_done and local_error
  std::size_t next = 0;
  std::vector<RunRecord> local_done;
  std::exception_ptr local_error;
  auto take = [&]() -> std::optional<long> {
    const std::lock_guard lock(mutex);
    if (next < todo.size()) return todo[next++];
    return std::nullopt;
  };
  std::thread local([&] {
    try {
      while (const std::optional<long> index = take()) {
        RunRecord r = RunCampaignIndex(c, *index);
        const std::lock_guard lock(mutex);
        local_done.push_back(std::move(r));
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      local_error = std::current_exception();
    }
  });
  struct Join {  // on any exit (an exception too) the list is closed: the local thread ends after its run
    std::thread& t;
    std::mutex& m;
    std::size_t& next;
    std::size_t end;
    ~Join() {
      {
        const std::lock_guard lock(m);
        next = end;
      }
      t.join();
    }
  } join{local, mutex, next, todo.size()};
  const long stop = -1;
  std::vector<int> outstanding(static_cast<std::size_t>(size), 0);
  auto feed = [&](int w) {  // one more index for worker w, or its stop once it has none left
    if (const std::optional<long> index = take()) {
      MPI_Send(&*index, 1, MPI_LONG, w, kTagIndex, MPI_COMM_WORLD);
      ++outstanding[static_cast<std::size_t>(w)];
    } else if (outstanding[static_cast<std::size_t>(w)] == 0) {
      MPI_Send(&stop, 1, MPI_LONG, w, kTagIndex, MPI_COMM_WORLD);
      outstanding[static_cast<std::size_t>(w)] = -1;  // stopped
    }
  };
  for (int k = 0; k < kMpiQueueDepth; ++k)
    for (int w = 1; w < size; ++w)
      if (outstanding[static_cast<std::size_t>(w)] >= 0) feed(w);
  while (out.size() < todo.size()) {
    // MPI_Probe would spin on a core (OpenMPI polls); a run takes milliseconds and every worker has
    // its next indices queued, so a 1-ms poll costs the workers nothing and leaves the core to the
    // local thread.
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRow, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int n = 0;
      MPI_Get_count(&st, MPI_CHAR, &n);
      std::string row(static_cast<std::size_t>(n), '\0');
      MPI_Recv(row.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagRow, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      --outstanding[static_cast<std::size_t>(st.MPI_SOURCE)];
      feed(st.MPI_SOURCE);
      out.push_back(ParseCsvRowLine(header, row));  // the row reads back to the same values
      on_done(out.back());
      continue;
    }
    std::vector<RunRecord> mine;
    {
      const std::lock_guard lock(mutex);
      if (local_error) std::rethrow_exception(local_error);
      mine.swap(local_done);
    }
    for (RunRecord& r : mine) {
      out.push_back(std::move(r));
      on_done(out.back());
    }
    if (mine.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return out;
}

void MpiStopWorkers(int size) {
  const long stop = -1;
  for (int w = 1; w < size; ++w) MPI_Send(&stop, 1, MPI_LONG, w, kTagIndex, MPI_COMM_WORLD);
}
#endif

int RunSweepOn(const SweepArgs& a, const MpiSession& mpi);

int RunSweep(const SweepArgs& a) {
  MpiSession mpi;
  return RunSweepOn(a, mpi);
}

int RunSweepOn(const SweepArgs& a, const MpiSession& mpi) {
  Campaign c = LoadCampaign(a.campaign);
  if (a.runs) SetCampaignRuns(c, *a.runs);
  if (a.threads < 0) throw UsageError(fmt::format("sweep: --threads {}: expected >= 0 (0: all cores)", a.threads));
  const CampaignHeader header = MakeHeader(c);
#ifdef TILTROTOR_HAVE_MPI
  if (mpi.size > 1 && mpi.rank > 0) {
    if (!a.only) MpiWorker(c, header);
    return 0;
  }
#endif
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

  const bool distributed = mpi.size > 1;
#ifdef TILTROTOR_HAVE_MPI
  // Rank 0 must release the workers whatever happens before the distribution starts.
  struct StopOnError {
    int size;
    bool armed = true;
    ~StopOnError() {
      if (armed && size > 1) MpiStopWorkers(size);
    }
  } stop_on_error{mpi.size};
#endif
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
  std::vector<RunRecord> fresh;
#ifdef TILTROTOR_HAVE_MPI
  if (distributed) {
    stop_on_error.armed = false;  // MpiMaster stops every worker itself
    fresh = MpiMaster(c, header, plan.todo, mpi.size, on_done);
  }
#endif
  if (!distributed) fresh = RunCampaignIndices(c, plan.todo, a.threads, on_done);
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
