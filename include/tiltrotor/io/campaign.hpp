// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Monte Carlo robustness campaigns (docs/sweep.md): a base scenario, distributions for a fixed
/// table of numeric parameters, a run count and a master seed, the metrics to collect and pass
/// criteria. Runs are reproducible one by one (each run's seed is RunSeed(master, index)), run in
/// parallel on a TBB pool with results independent of the thread count, and can be split into
/// shards, merged, and resumed from a journal after a crash.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/provenance.hpp"

namespace tiltrotor {

/// A parameter's distribution. Draws use the run's own generator (SplitMix64, docs/sweep.md), so
/// they are identical on every machine with the same libm.
struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal, kLogUniform, kChoice, kGrid };
  Kind kind = Kind::kFixed;
  double a = 0, b = 0;            ///< uniform/log-uniform: low, high; normal: mean, sigma; fixed: a
  std::optional<double> low, high;  ///< normal: truncation bounds (rejection sampling)
  std::vector<double> values;     ///< choice, grid
};

struct CampaignParameter {
  std::string path;  ///< e.g. "vehicle.mass_scale" (CampaignParameterPaths())
  Distribution distribution;
};

/// A pass criterion on one metric: min ≤ value ≤ max (either optional); a boolean metric
/// (`stable`) compares equal to `equals`.
struct PassCriterion {
  std::string metric;
  std::optional<double> min, max;
  std::optional<bool> equals;
};

struct Campaign {
  std::string file;         ///< the campaign file, as given
  std::string name;         ///< defaults to the file stem
  std::string description;
  Scenario base;
  long runs = 0;
  std::uint64_t seed = 0;   ///< master seed
  std::vector<CampaignParameter> parameters;
  std::vector<std::string> metrics;   ///< CSV metric columns, in order
  std::vector<PassCriterion> pass;
  std::string worst_by;     ///< the metric whose largest values are the worst runs
  std::uint64_t fingerprint = 0;  ///< FNV-1a of the campaign file's bytes, with runs and seed
};

/// Every supported parameter path with a one-line description (the documented table).
struct ParameterPathInfo {
  std::string_view path;
  std::string_view description;
};
std::span<const ParameterPathInfo> CampaignParameterPaths();
/// Every metric name with its description; `closed_loop`: only for closed-loop base scenarios.
struct MetricInfo {
  std::string_view name;
  bool closed_loop;
  bool boolean;
  std::string_view description;
};
std::span<const MetricInfo> CampaignMetrics();

/// Load and validate a campaign (base scenario relative to the campaign file). Every error is a
/// ConfigError (FILE:LINE:COL: key ...) raised before anything runs.
Campaign LoadCampaign(const std::filesystem::path& file);
/// Set the run count and refresh the fingerprint (`--runs`).
void SetCampaignRuns(Campaign& campaign, long runs);

/// FNV-1a-64 of the bytes of `s` (the campaign fingerprint and the journal's row checksums).
std::uint64_t Fnv1a(std::string_view s);
/// The SplitMix64 finaliser (Steele, Lea, Flood 2014).
std::uint64_t SplitMix64(std::uint64_t x);
/// Run `index`'s seed: SplitMix64(master + 0x9E3779B97F4A7C15 · (index + 1)), i.e. the
/// (index+1)-th output of a SplitMix64 stream started at the master seed.
std::uint64_t RunSeed(std::uint64_t master, long index);
/// A named sub-seed of a run: SplitMix64(run_seed XOR FNV-1a-64(name)); used for every parameter's
/// draws (name = its path), the turbulence ("wind.turbulence.seed") and the sensor noise
/// ("control.sensor.seed"), so adding a parameter does not change the others' draws.
std::uint64_t SubSeed(std::uint64_t run_seed, std::string_view name);

/// The sampled parameter values of run `index`, in the campaign's order, in the units of the paths.
std::vector<double> SampleParameters(const Campaign& campaign, long index);
/// The base scenario with `values` applied and its random seeds derived from `run_seed`.
Scenario MakeRunScenario(const Campaign& campaign, const std::vector<double>& values, std::uint64_t run_seed);

/// One finished run.
struct RunRecord {
  long run = 0;
  std::uint64_t seed = 0;
  std::vector<double> parameters;
  std::string status;            ///< SimStatus name, or "error" (the run threw: `reason`)
  std::vector<double> metrics;   ///< in Campaign::metrics order; NaN if unavailable
  bool pass = false;
  std::string reason;            ///< not in the CSV
};
/// Run one index (never throws for a failing run: status "error"). If `result` is given, the
/// scenario's full result is stored there (for `--only`).
RunRecord RunCampaignIndex(const Campaign& campaign, long index, ScenarioResult* result = nullptr);

/// Run `indices` on `threads` threads (0: all cores); the records come back in `indices` order and
/// are identical whatever the thread count. `on_done` is called once per run as it finishes,
/// serialised (under a lock), in completion order.
std::vector<RunRecord> RunCampaignIndices(const Campaign& campaign, const std::vector<long>& indices, int threads,
                                          const std::function<void(const RunRecord&)>& on_done = {});

/// What the result files need to know about a campaign (DIR/campaign.json).
struct CampaignHeader {
  std::string name;
  long runs = 0;
  std::uint64_t seed = 0;
  std::uint64_t fingerprint = 0;
  std::vector<std::string> parameters, metrics;
  std::vector<bool> boolean_metrics;
  std::string worst_by;
  /// The build that ran it (BuildId()); sweep-merge refuses shards of different builds.
  std::string build;
  nlohmann::json ToJson() const;
  static CampaignHeader FromJson(const nlohmann::json& j);
};
CampaignHeader MakeHeader(const Campaign& campaign);
/// An advisory lock (flock(2)) on DIR/.lock while the object lives, so that an output directory
/// holds one campaign at a time; the file holds the holder's pid.
class DirectoryLock {
 public:
  /// Throws OutputPathError (naming the holder's pid) when another process holds the lock.
  explicit DirectoryLock(const std::filesystem::path& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

/// runs.csv's header line and one run's row (no newline); numbers with 17 significant digits so
/// they read back exactly.
std::string CsvHeaderLine(const CampaignHeader& h);
std::string CsvRowLine(const CampaignHeader& h, const RunRecord& r);
/// Inverse of CsvRowLine; throws std::runtime_error for a malformed line.
RunRecord ParseCsvRowLine(const CampaignHeader& h, const std::string& line);

/// Write DIR/campaign.json (with `extra`), DIR/runs.csv (rows sorted by run), DIR/runs.mat,
/// DIR/aggregate.json and DIR/aggregate.md, each atomically. `complete`: all runs of the campaign
/// are present (else the aggregate says which shard/part it covers).
void WriteCampaignResults(const std::filesystem::path& dir, const CampaignHeader& header, std::vector<RunRecord> runs,
                          const nlohmann::json& extra = nlohmann::json::object());
/// The aggregate (aggregate.json content) of a set of runs.
nlohmann::json AggregateRuns(const CampaignHeader& header, const std::vector<RunRecord>& runs);

/// The journal DIR/.journal: two header lines (version, campaign fingerprint, build, shard; the CSV
/// columns), then one line per finished run, each appended with a single write and fdatasync'd:
/// its CSV row, " #" and a checksum, FNV-1a-64 of the fingerprint and the row, so a row of another
/// campaign or an edited row is detected and re-run.
class Journal {
 public:
  /// What --resume keeps of an existing journal: the rows of runs of this campaign whose checksum
  /// holds, each run once, and how many lines were dropped (damaged, edited, foreign, duplicated).
  struct Contents {
    std::vector<RunRecord> finished;
    long dropped = 0;
  };
  /// Read `file` for --resume without changing anything (no file: nothing finished). Throws
  /// OutputPathError if it is the journal of another campaign, build, shard or run count.
  static Contents Read(const std::filesystem::path& file, const CampaignHeader& header, const std::string& shard);
  /// Write the journal afresh (atomically: a temporary, fsync'd, renamed) with `finished` (the rows
  /// a resume keeps), then append to it.
  Journal(const std::filesystem::path& file, const CampaignHeader& header, const std::string& shard,
          const std::vector<RunRecord>& finished = {});
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  void Append(const RunRecord& r);

 private:
  CampaignHeader header_;
  int fd_ = -1;
};

/// Read a results directory's header and rows (campaign.json + runs.csv).
std::pair<CampaignHeader, std::vector<RunRecord>> ReadCampaignResults(const std::filesystem::path& dir);
/// Merge shard directories into `out`: same campaign (fingerprint), every run exactly once.
/// Throws std::runtime_error naming the missing / duplicated runs or the mismatching directory.
void MergeCampaignResults(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace tiltrotor
