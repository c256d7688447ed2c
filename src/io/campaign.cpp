// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign results (io/campaign.hpp): the header, runs.csv rows, the result files, the merge of
// shards, the directory lock and the journal.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(',', start);
    out.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

double ParseDouble(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw std::runtime_error(fmt::format("'{}' is not a number", s));
  return v;
}

std::string Fmt(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("-"); }

std::string HexFingerprint(std::uint64_t f) { return fmt::format("{:016x}", f); }

}  // namespace

CampaignHeader MakeHeader(const Campaign& c) {
  CampaignHeader h;
  h.name = c.name;
  h.runs = c.runs;
  h.seed = c.seed;
  h.fingerprint = c.fingerprint;
  for (const CampaignParameter& p : c.parameters) h.parameters.push_back(p.path);
  h.metrics = c.metrics;
  for (const std::string& m : c.metrics) {
    bool boolean = false;
    for (const MetricInfo& mi : CampaignMetrics())
      if (mi.name == m) boolean = mi.boolean;
    h.boolean_metrics.push_back(boolean);
  }
  h.worst_by = c.worst_by;
  h.build = BuildId();
  return h;
}

namespace {

/// campaign.json's header fields (and back).
nlohmann::json HeaderJson(const CampaignHeader& h) {
  return {{"name", h.name},
          {"runs", h.runs},
          {"seed", h.seed},
          {"fingerprint", HexFingerprint(h.fingerprint)},
          {"parameters", h.parameters},
          {"metrics", h.metrics},
          {"boolean_metrics", h.boolean_metrics},
          {"worst_by", h.worst_by},
          {"build", h.build}};
}

CampaignHeader HeaderFromJson(const nlohmann::json& j) {
  CampaignHeader h;
  h.name = j.at("name").get<std::string>();
  h.runs = j.at("runs").get<long>();
  h.seed = j.at("seed").get<std::uint64_t>();
  h.fingerprint = std::stoull(j.at("fingerprint").get<std::string>(), nullptr, 16);
  h.parameters = j.at("parameters").get<std::vector<std::string>>();
  h.metrics = j.at("metrics").get<std::vector<std::string>>();
  h.boolean_metrics = j.at("boolean_metrics").get<std::vector<bool>>();
  h.worst_by = j.at("worst_by").get<std::string>();
  h.build = j.value("build", std::string("(not recorded)"));
  return h;
}

}  // namespace

std::string CsvHeaderLine(const CampaignHeader& h) {
  std::string s = "run";
  for (const std::string& p : h.parameters) s += "," + p;
  s += ",status";
  for (const std::string& m : h.metrics) s += "," + m;
  s += ",pass,seed";
  return s;
}

std::string CsvRowLine(const CampaignHeader& h, const RunRecord& r) {
  // fmt's "{}" is the shortest representation that reads back to the same double.
  std::string s = fmt::format("{}", r.run);
  for (const double v : r.parameters) s += fmt::format(",{}", v);
  s += "," + r.status;
  for (std::size_t k = 0; k < r.metrics.size(); ++k)
    s += h.boolean_metrics[k] && std::isfinite(r.metrics[k]) ? fmt::format(",{}", r.metrics[k] != 0 ? 1 : 0)
                                                              : fmt::format(",{}", r.metrics[k]);
  s += fmt::format(",{},{}", r.pass ? "true" : "false", r.seed);
  return s;
}

RunRecord ParseCsvRowLine(const CampaignHeader& h, const std::string& line) {
  const std::vector<std::string> f = Split(line);
  const std::size_t n = 1 + h.parameters.size() + 1 + h.metrics.size() + 2;
  if (f.size() != n) throw std::runtime_error(fmt::format("row has {} fields, expected {}: '{}'", f.size(), n, line));
  RunRecord r;
  std::size_t i = 0;
  r.run = std::stol(f[i++]);
  for (std::size_t k = 0; k < h.parameters.size(); ++k) r.parameters.push_back(ParseDouble(f[i++]));
  r.status = f[i++];
  for (std::size_t k = 0; k < h.metrics.size(); ++k) r.metrics.push_back(ParseDouble(f[i++]));
  if (f[i] != "true" && f[i] != "false") throw std::runtime_error(fmt::format("pass '{}' is not true/false", f[i]));
  r.pass = f[i++] == "true";
  r.seed = std::stoull(f[i++]);
  return r;
}

namespace {

std::string AggregateMarkdown(const CampaignHeader& h, const nlohmann::json& a) {
  std::string s = fmt::format("# Campaign {}\n\n", h.name);
  const long n = a["runs"].get<long>();
  if (const auto e = a["status_counts"].find("error"); e != a["status_counts"].end())
    s += fmt::format("**{} of {} runs are errors**: the run could not be built or failed (status `error`, every "
                     "metric NaN; `tiltrotor sweep --only RUN` prints a run's reason).\n\n",
                     e->get<long>(), n);
  s += fmt::format("{} of {} planned runs{}.\n\n", n, h.runs, a["complete"].get<bool>() ? "" : " (incomplete)");
  if (n > 0) {
    const auto& ci = a["success_rate_wilson95"];
    s += fmt::format("**Passed: {} of {} = {:.1f} %** (Wilson 95 % interval {:.1f} - {:.1f} %)\n\n",
                     a["passed"].get<long>(), n, 100 * a["success_rate"].get<double>(), 100 * ci[0].get<double>(),
                     100 * ci[1].get<double>());
  }
  s += "Status: ";
  bool first = true;
  for (const auto& [status, count] : a["status_counts"].items()) {
    s += fmt::format("{}{} {}", first ? "" : ", ", status, count.get<long>());
    first = false;
  }
  s += "\n\n| metric | count | mean | min | p5 | p50 | p95 | max |\n|---|---|---|---|---|---|---|---|\n";
  const auto num = [](const nlohmann::json& v) { return v.is_null() ? std::string("-") : Fmt(v.get<double>()); };
  for (const std::string& m : h.metrics) {
    const auto& st = a["metrics"][m];
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", m, st["count"].get<long>(), num(st["mean"]),
                     num(st["min"]), num(st["p5"]), num(st["p50"]), num(st["p95"]), num(st["max"]));
  }
  s += fmt::format("\n## Worst runs (failed first, then by {})\n\n| run | status | pass | {} |", h.worst_by, h.worst_by);
  for (const std::string& p : h.parameters) s += fmt::format(" {} |", p);
  s += "\n|---|---|---|---|";
  for (std::size_t i = 0; i < h.parameters.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& e : a["worst_runs"]) {
    s += fmt::format("| {} | {} | {} | {} |", e["run"].get<long>(), e["status"].get<std::string>(),
                     e["pass"].get<bool>() ? "yes" : "no", e.contains(h.worst_by) ? num(e[h.worst_by]) : "-");
    for (const std::string& p : h.parameters) s += fmt::format(" {} |", num(e["parameters"][p]));
    s += "\n";
  }
  return s;
}

}  // namespace

void WriteCampaignResults(const fs::path& dir, const CampaignHeader& h, std::vector<RunRecord> runs,
                          const nlohmann::json& extra) {
  CreateOutputDirectory(dir);
  std::sort(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  nlohmann::json info = HeaderJson(h);
  info.update(extra);
  const nlohmann::json provenance = ProvenanceJson();
  if (!info.contains("provenance")) info["provenance"] = provenance;
  WriteFileAtomic(dir / "campaign.json", [&](std::ostream& os) { os << info.dump(2) << "\n"; });
  WriteFileAtomic(dir / "runs.csv", [&](std::ostream& os) {
    os << CsvHeaderLine(h) << "\n";
    for (const RunRecord& r : runs) os << CsvRowLine(h, r) << "\n";
  });
  // runs.mat: `columns` (run, parameters, metrics, pass), `data` (runs x columns), `status` (cell).
  std::vector<std::string> columns{"run"};
  columns.insert(columns.end(), h.parameters.begin(), h.parameters.end());
  columns.insert(columns.end(), h.metrics.begin(), h.metrics.end());
  columns.emplace_back("pass");
  Eigen::MatrixXd data(static_cast<Eigen::Index>(runs.size()), static_cast<Eigen::Index>(columns.size()));
  std::vector<std::string> status;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    Eigen::Index c = 0;
    const auto row = static_cast<Eigen::Index>(i);
    data(row, c++) = static_cast<double>(runs[i].run);
    for (const double v : runs[i].parameters) data(row, c++) = v;
    for (const double v : runs[i].metrics) data(row, c++) = v;
    data(row, c++) = runs[i].pass ? 1 : 0;
    status.push_back(runs[i].status);
  }
  WriteMatFile(dir / "runs.mat", {{"columns", columns}, {"data", data}, {"status", status}});
  nlohmann::json a = AggregateRuns(h, runs);
  a["provenance"] = provenance;
  WriteFileAtomic(dir / "aggregate.json", [&](std::ostream& os) { os << a.dump(2) << "\n"; });
  WriteFileAtomic(dir / "aggregate.md", [&](std::ostream& os) { os << AggregateMarkdown(h, a) << ProvenanceMarkdown(provenance); });
}

void RemoveCampaignResults(const fs::path& dir) {
  for (const char* f : {"runs.csv", "runs.mat", "aggregate.json", "aggregate.md", "campaign.json"}) fs::remove(dir / f);
}

std::pair<CampaignHeader, std::vector<RunRecord>> ReadCampaignResults(const fs::path& dir) {
  std::ifstream jin(dir / "campaign.json");
  if (!jin) throw std::runtime_error(fmt::format("'{}' has no campaign.json", dir.string()));
  const CampaignHeader h = HeaderFromJson(nlohmann::json::parse(jin));
  std::ifstream in(dir / "runs.csv");
  if (!in) throw std::runtime_error(fmt::format("'{}' has no runs.csv", dir.string()));
  std::string line;
  std::getline(in, line);
  if (line != CsvHeaderLine(h))
    throw std::runtime_error(fmt::format("'{}': runs.csv's columns do not match campaign.json", dir.string()));
  std::vector<RunRecord> runs;
  while (std::getline(in, line)) runs.push_back(ParseCsvRowLine(h, line));
  return {h, runs};
}

void MergeCampaignResults(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw std::invalid_argument("sweep-merge: no input directory");
  std::optional<CampaignHeader> header;
  std::map<long, RunRecord> runs;
  std::map<long, std::string> from;
  for (const fs::path& d : dirs) {
    auto [h, rows] = ReadCampaignResults(d);
    if (header && (h.fingerprint != header->fingerprint || CsvHeaderLine(h) != CsvHeaderLine(*header)))
      throw std::runtime_error(fmt::format("'{}' holds another campaign (fingerprint {}) than '{}' ({})", d.string(),
                                           HexFingerprint(h.fingerprint), dirs.front().string(),
                                           HexFingerprint(header->fingerprint)));
    if (header && h.build != header->build)
      throw std::runtime_error(fmt::format("'{}' was run by another build ('{}') than '{}' ('{}'): results of "
                                           "different builds may differ in the last bits; run every shard with one build",
                                           d.string(), h.build, dirs.front().string(), header->build));
    if (!header) header = h;
    for (RunRecord& r : rows) {
      if (from.count(r.run))
        throw std::runtime_error(
            fmt::format("run {} is in both '{}' and '{}'", r.run, from[r.run], d.string()));
      from[r.run] = d.string();
      runs.emplace(r.run, std::move(r));
    }
  }
  std::vector<long> missing;
  for (long i = 0; i < header->runs; ++i)
    if (!runs.count(i)) missing.push_back(i);
  if (!missing.empty())
    throw std::runtime_error(fmt::format("{} of {} runs are missing (first: {})", missing.size(), header->runs,
                                         fmt::join(missing.begin(), missing.begin() + std::min<std::size_t>(10, missing.size()), ", ")));
  std::vector<RunRecord> all;
  for (auto& [i, r] : runs) all.push_back(std::move(r));
  WriteCampaignResults(out, *header, std::move(all));
}

// ---- lock and journal ---------------------------------------------------------------------------

DirectoryLock::DirectoryLock(const fs::path& dir) {
  const fs::path file = dir / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputPathError(fmt::format("output directory '{}': cannot create its lock file '{}' ({})", dir.string(),
                                      file.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream in(file);
    std::string holder;
    std::getline(in, holder);
    ::close(fd_);
    fd_ = -1;
    throw OutputPathError(fmt::format("output directory '{}' is in use by another sweep ({}, holding '{}'): wait for "
                                      "it to finish or choose another output directory",
                                      dir.string(), holder.empty() ? "pid unknown" : holder, file.string()));
  }
  const std::string holder = fmt::format("pid {}\n", static_cast<long>(::getpid()));
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, holder.data(), holder.size(), 0) != static_cast<ssize_t>(holder.size()))
    throw OutputPathError(fmt::format("output directory '{}': cannot write its lock file '{}' ({})", dir.string(),
                                      file.string(), std::strerror(errno)));
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (removing it would race a new holder)
}

namespace {

std::string JournalHead(const CampaignHeader& h, const std::string& shard) {
  return fmt::format("# tiltrotor sweep journal v2 fingerprint={} build={} shard={}\n{}\n",
                     HexFingerprint(h.fingerprint), h.build, shard, CsvHeaderLine(h));
}

/// A journal line without its newline: the CSV row, " #" and the row's checksum.
std::string JournalLine(const CampaignHeader& h, const std::string& row) {
  return fmt::format("{} #{}", row, HexFingerprint(Fnv1a(HexFingerprint(h.fingerprint) + "," + row)));
}

void WriteAll(int fd, const std::string& text, const fs::path& file) {
  if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
    throw std::runtime_error(fmt::format("cannot write '{}': {}", file.string(), std::strerror(errno)));
}

}  // namespace

Journal::Contents Journal::Read(const fs::path& file, const CampaignHeader& header, const std::string& shard) {
  Contents c;
  std::error_code ec;
  if (!fs::exists(file, ec)) return c;
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string head = JournalHead(header, shard);
  if (text.compare(0, head.size(), head) != 0) {
    const std::string found = text.substr(0, text.find('\n'));
    throw OutputPathError(fmt::format("'{}' is the journal of another campaign, build, shard or run count: cannot "
                                      "--resume (it starts '{}', this campaign's would be '{}'); nothing was changed: "
                                      "run without --resume to start afresh, or use another output directory",
                                      file.string(), found, head.substr(0, head.find('\n'))));
  }
  // Whole lines only: a line is complete when its newline was written (one write per line).
  std::set<long> seen;
  for (std::size_t pos = head.size(), nl; (nl = text.find('\n', pos)) != std::string::npos; pos = nl + 1) {
    const std::string line = text.substr(pos, nl - pos);
    const std::size_t mark = line.rfind(" #");
    try {
      if (mark == std::string::npos || JournalLine(header, line.substr(0, mark)) != line)
        throw std::runtime_error("checksum");
      RunRecord r = ParseCsvRowLine(header, line.substr(0, mark));
      if (r.run < 0 || r.run >= header.runs || !seen.insert(r.run).second) throw std::runtime_error("run");
      c.finished.push_back(std::move(r));
    } catch (const std::exception&) {
      ++c.dropped;  // not trusted: the run is done again
    }
  }
  return c;
}

Journal::Journal(const fs::path& file, const CampaignHeader& header, const std::string& shard,
                 const std::vector<RunRecord>& finished)
    : header_(header) {
  CreateOutputDirectory(file.parent_path());
  std::string text = JournalHead(header, shard);
  for (const RunRecord& r : finished) text += JournalLine(header, CsvRowLine(header, r)) + "\n";
  const fs::path tmp = file.parent_path() / fmt::format(".journal.tmp-{}", static_cast<long>(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot create '{}': {}", tmp.string(), std::strerror(errno)));
  try {
    WriteAll(fd, text, tmp);
    if (::fsync(fd) != 0) throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    ::close(fd);
    fs::rename(tmp, file);
  } catch (...) {
    ::close(fd);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open '{}' for appending", file.string()));
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::Append(const RunRecord& r) {
  const std::string line = JournalLine(header_, CsvRowLine(header_, r)) + "\n";
  // One write(2) per line on an O_APPEND descriptor: a crash leaves whole lines and at most one
  // partial last line, which a resume drops.
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()) || ::fdatasync(fd_) != 0)
    throw std::runtime_error("cannot append to the sweep journal");
}

}  // namespace tiltrotor
