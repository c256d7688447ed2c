// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Campaign files and results (docs/sweep.md): reading a campaign file into a study Campaign
/// (tiltrotor/study/campaign.hpp: the runs themselves), and the result files — campaign.json,
/// runs.csv and .mat, aggregate.json and .md —, merging shards, the output directory's lock and the
/// journal a run resumes from after a crash.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tiltrotor/study/campaign.hpp"

namespace tiltrotor {

/// Load and validate a campaign (base scenario relative to the campaign file). Every error is a
/// ConfigError (FILE:LINE:COL: key ...) raised before anything runs.
Campaign LoadCampaign(const std::filesystem::path& file);
/// Set the run count and refresh the fingerprint (`--runs`).
void SetCampaignRuns(Campaign& campaign, long runs);

/// The header of a campaign's result files, with this build's id.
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
/// Delete the files WriteCampaignResults writes from DIR, where present (a campaign about to run
/// there: an interrupted one must not leave complete-looking results behind); the journal and the
/// lock stay. Throws std::filesystem::filesystem_error if one cannot be deleted.
void RemoveCampaignResults(const std::filesystem::path& dir);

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
