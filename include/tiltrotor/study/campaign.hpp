// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Monte Carlo robustness campaigns (docs/sweep.md): a base scenario, distributions for a fixed
/// table of numeric parameters, a run count and a master seed, the metrics to collect and pass
/// criteria. Runs are reproducible one by one (each run's seed is RunSeed(master, index)), run in
/// parallel on a TBB pool with results independent of the thread count, and aggregated. Reading a
/// campaign file, the result files, shards and the resume journal are io's
/// (tiltrotor/io/campaign.hpp).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/control/references/mission.hpp"
#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor {

/// A parameter's distribution. Draws use the run's own generator (SplitMix64, docs/sweep.md), so
/// they are identical on every machine with the same libm.
struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal, kLogUniform, kChoice, kGrid };
  Kind kind = Kind::kFixed;
  double a = 0, b = 0;            ///< uniform/log-uniform: low, high; normal: mean, sigma; fixed: a
  std::optional<double> low, high;  ///< normal: truncation bounds (drawn by the inverse CDF within them)
  std::vector<double> values;     ///< choice, grid
};
/// The probability a normal distribution has in its [low, high] (1 without bounds; sigma > 0).
double NormalMass(const Distribution& normal);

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
  bool positive = false;     ///< the value must be > 0 (scales, mass)
  bool closed_loop = false;  ///< needs a `control:` section in the base scenario
};
std::span<const ParameterPathInfo> CampaignParameterPaths();
/// The row of `path`, or null. Besides the table's fixed paths, one family: kControllerOptionPath
/// followed by a key (`control.controller.options.vt_arsp_trans_m_s`) sets that numeric option of
/// the base scenario's controller (its row is the family's, listed last by CampaignParameterPaths).
const ParameterPathInfo* FindCampaignParameterPath(std::string_view path);
inline constexpr std::string_view kControllerOptionPath = "control.controller.options.";
/// The option key of a controller-option path (kControllerOptionPath + key), or empty.
std::string_view ControllerOptionKey(std::string_view path);
/// The second family: `control.reference.legs[N].KEY` sets the numeric key KEY (MissionLegNumbers,
/// in the key's unit as in mission files) of leg N (from 0) of the base scenario's mission.
inline constexpr std::string_view kMissionLegPath = "control.reference.legs[";
struct MissionLegPath {
  std::size_t leg = 0;
  std::string_view key;
};
/// The leg and key of a mission-leg path, or none (not of the family's form).
std::optional<MissionLegPath> ParseMissionLegPath(std::string_view path);
/// The third family: `vehicle.wing.KEY` sets the plant's wing number KEY (WingNumbers(), in the
/// key's unit as in vehicle files: `C_m_alpha_per_rad`, `stall_angle_deg`); the controller keeps the
/// base scenario's wing as its model.
inline constexpr std::string_view kWingNumberPath = "vehicle.wing.";
/// The key of a wing-number path (kWingNumberPath + key), or empty.
std::string_view WingNumberKey(std::string_view path);
/// Sets wing number `key` of `vehicle` to `value` (in the key's unit): std::invalid_argument where
/// the vehicle has no wing or the wing no such number, ParameterError (WingField(key), or the field
/// WingParams::Validate names) where the value breaks the number's sign or the wing's constraints.
void SetWingNumber(VehicleParams& vehicle, std::string_view key, double value);
/// `mission` with each (path, value) set on its leg: std::invalid_argument naming the path where the
/// mission has no such leg or that leg's type no such key, ParameterError (legs[N].FIELD) where the
/// changed mission cannot be flown as planned (MissionReference's checks).
std::shared_ptr<const MissionReference> MissionWithLegValues(
    const MissionReference& mission, std::span<const std::pair<MissionLegPath, double>> values);
/// Every metric name with its description; `closed_loop`: only for closed-loop base scenarios.
struct MetricInfo {
  std::string_view name;
  bool closed_loop;
  bool boolean;
  std::string_view description;
};
std::span<const MetricInfo> CampaignMetrics();
/// The row of `name`, or null.
const MetricInfo* FindCampaignMetric(std::string_view name);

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
/// The exact bytes of a record, for another process of the same campaign (the MPI workers' replies,
/// study/distributed.hpp): every field, `reason` too, in order; integers and doubles as
/// little-endian 64-bit words (a double's IEEE 754 bits: signed zeros and NaN payloads kept),
/// strings and vectors after their length, `pass` as one byte. Unlike the CSV row it needs no
/// header, and DecodeRunRecord(EncodeRunRecord(r)) equals r field for field, bit for bit.
std::string EncodeRunRecord(const RunRecord& r);
/// Inverse of EncodeRunRecord; throws std::invalid_argument for bytes that are not exactly one record.
RunRecord DecodeRunRecord(std::string_view bytes);
/// Run one index (never throws for a failing run: status "error"). If `result` is given, the
/// scenario's full result is stored there (for `--only`).
RunRecord RunCampaignIndex(const Campaign& campaign, long index, ScenarioResult* result = nullptr);

/// Run `indices` on `threads` threads (0: all cores); the records come back in `indices` order and
/// are identical whatever the thread count. `on_done` is called once per run as it finishes,
/// serialised (under a lock), in completion order.
std::vector<RunRecord> RunCampaignIndices(const Campaign& campaign, const std::vector<long>& indices, int threads,
                                          const std::function<void(const RunRecord&)>& on_done = {});

/// What the result files and the aggregate need to know about a campaign (DIR/campaign.json; io
/// writes and reads it, and MakeHeader fills it).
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
};

/// The aggregate (aggregate.json's content) of a set of runs: pass counts with the Wilson 95 %
/// interval, status counts, each metric's count, mean, min, p5, p50, p95 and max, the worst runs.
nlohmann::json AggregateRuns(const CampaignHeader& header, const std::vector<RunRecord>& runs);

}  // namespace tiltrotor
