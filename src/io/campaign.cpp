// SPDX-License-Identifier: GPL-3.0-or-later
// Campaigns: running runs (TBB), the result files, the journal and the merge of shards.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/output.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double MetricValue(const std::string& name, const Scenario& s, const ScenarioResult& r) {
  const SimulationResult& sim = r.simulation;
  if (name == "t_final_s") return sim.t_final;
  if (name == "final_distance_m") return (sim.final_state.head<3>() - s.initial.x0.head<3>()).norm();
  if (!r.closed_loop) return kNaN;
  const FlightMetrics& m = r.closed_loop->metrics;
  if (name == "stable") return m.stable ? 1.0 : 0.0;
  if (name == "settle_time_s") return m.settle_time_s;
  if (name == "overshoot_m") return m.overshoot_m;
  if (name == "rms_position_error_m") return m.rms_position_error_m;
  if (name == "max_position_error_m") return m.max_position_error_m;
  if (name == "final_position_error_m") return m.final_position_error_m;
  if (name == "rms_yaw_error_deg") return m.rms_yaw_error_deg;
  if (name == "max_attitude_deg") return m.max_attitude_deg;
  if (name == "saturation_fraction") return m.saturation_fraction;
  if (name == "max_saturation") return m.max_saturation;
  if (name == "control_effort") return m.control_effort;
  if (name == "command_variation_per_s") return m.command_variation_per_s;
  if (name == "energy_J") return m.energy_J;
  throw std::logic_error("unknown metric " + name);
}

bool Passes(const Campaign& c, const RunRecord& r) {
  if (r.status != ToString(SimStatus::kCompleted)) return false;
  for (const PassCriterion& p : c.pass) {
    const auto it = std::find(c.metrics.begin(), c.metrics.end(), p.metric);
    const double v = r.metrics[static_cast<std::size_t>(it - c.metrics.begin())];
    if (p.equals && (v != 0) != *p.equals) return false;
    if (p.min && !(v >= *p.min)) return false;  // NaN fails
    if (p.max && !(v <= *p.max)) return false;
  }
  return true;
}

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

/// Linear-interpolation percentile (type 7) of sorted values.
double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string Fmt(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("-"); }

std::string HexFingerprint(std::uint64_t f) { return fmt::format("{:016x}", f); }

}  // namespace

RunRecord RunCampaignIndex(const Campaign& c, long index, ScenarioResult* result) {
  RunRecord r;
  r.run = index;
  r.seed = RunSeed(c.seed, index);
  r.parameters = SampleParameters(c, index);
  r.metrics.assign(c.metrics.size(), kNaN);
  try {
    const Scenario s = MakeRunScenario(c, r.parameters, r.seed);
    ScenarioResult res = RunScenario(s);
    r.status = ToString(res.simulation.status);
    r.reason = res.simulation.reason;
    for (std::size_t k = 0; k < c.metrics.size(); ++k) r.metrics[k] = MetricValue(c.metrics[k], s, res);
    if (result) *result = std::move(res);
  } catch (const std::exception& e) {
    r.status = "error";
    r.reason = e.what();
  }
  r.pass = Passes(c, r);
  return r;
}

std::vector<RunRecord> RunCampaignIndices(const Campaign& c, const std::vector<long>& indices, int threads,
                                          const std::function<void(const RunRecord&)>& on_done) {
  std::vector<RunRecord> out(indices.size());
  std::mutex mutex;
  const auto body = [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      out[i] = RunCampaignIndex(c, indices[i]);
      if (on_done) {
        const std::lock_guard<std::mutex> lock(mutex);
        on_done(out[i]);
      }
    }
  };
  // One task per run (grain 1, simple partitioner): runs differ in length, TBB's work stealing balances.
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, indices.size(), 1), body, tbb::simple_partitioner());
  });
  return out;
}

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

nlohmann::json CampaignHeader::ToJson() const {
  return {{"name", name},
          {"runs", runs},
          {"seed", seed},
          {"fingerprint", HexFingerprint(fingerprint)},
          {"parameters", parameters},
          {"metrics", metrics},
          {"boolean_metrics", boolean_metrics},
          {"worst_by", worst_by},
          {"build", build}};
}

CampaignHeader CampaignHeader::FromJson(const nlohmann::json& j) {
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

nlohmann::json AggregateRuns(const CampaignHeader& h, const std::vector<RunRecord>& runs) {
  const long n = static_cast<long>(runs.size());
  const long k = std::count_if(runs.begin(), runs.end(), [](const RunRecord& r) { return r.pass; });
  nlohmann::json a;
  a["campaign"] = h.name;
  a["runs"] = n;
  a["runs_planned"] = h.runs;
  a["complete"] = n == h.runs;
  a["passed"] = k;
  // Wilson score interval, 95 % (z = Φ⁻¹(0.975)).
  constexpr double z = 1.959963984540054;
  if (n > 0) {
    const double nd = static_cast<double>(n), p = static_cast<double>(k) / nd;
    const double denom = 1 + z * z / nd, centre = (p + z * z / (2 * nd)) / denom;
    const double half = z * std::sqrt(p * (1 - p) / nd + z * z / (4 * nd * nd)) / denom;
    a["success_rate"] = p;
    a["success_rate_wilson95"] = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
  } else {
    a["success_rate"] = nullptr;
    a["success_rate_wilson95"] = nullptr;
  }
  std::map<std::string, long> statuses;
  for (const RunRecord& r : runs) ++statuses[r.status];
  a["status_counts"] = statuses;
  nlohmann::json metrics = nlohmann::json::object();
  for (std::size_t m = 0; m < h.metrics.size(); ++m) {
    std::vector<double> v;
    for (const RunRecord& r : runs)
      if (std::isfinite(r.metrics[m])) v.push_back(r.metrics[m]);
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (const double x : v) sum += x;
    nlohmann::json s = {{"count", v.size()},
                        {"mean", Num(v.empty() ? kNaN : sum / static_cast<double>(v.size()))},
                        {"min", Num(v.empty() ? kNaN : v.front())},
                        {"p5", Num(Percentile(v, 0.05))},
                        {"p50", Num(Percentile(v, 0.50))},
                        {"p95", Num(Percentile(v, 0.95))},
                        {"max", Num(v.empty() ? kNaN : v.back())}};
    metrics[h.metrics[m]] = s;
  }
  a["metrics"] = metrics;
  // Worst runs: failed runs first, then by worst_by, largest first (NaN counts as worst); ties by index.
  const auto wi = std::find(h.metrics.begin(), h.metrics.end(), h.worst_by);
  const std::size_t w = static_cast<std::size_t>(wi - h.metrics.begin());
  std::vector<const RunRecord*> order;
  for (const RunRecord& r : runs) order.push_back(&r);
  const auto key = [&](const RunRecord* r) {
    const double v = wi == h.metrics.end() ? 0.0 : r->metrics[w];
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  std::sort(order.begin(), order.end(), [&](const RunRecord* x, const RunRecord* y) {
    if (x->pass != y->pass) return !x->pass;
    const double kx = key(x), ky = key(y);
    if (kx != ky) return kx > ky;
    return x->run < y->run;
  });
  nlohmann::json worst = nlohmann::json::array();
  for (std::size_t i = 0; i < std::min<std::size_t>(10, order.size()); ++i) {
    const RunRecord& r = *order[i];
    nlohmann::json e = {{"run", r.run}, {"status", r.status}, {"pass", r.pass}};
    nlohmann::json params = nlohmann::json::object();
    for (std::size_t p = 0; p < h.parameters.size(); ++p) params[h.parameters[p]] = Num(r.parameters[p]);
    e["parameters"] = params;
    if (wi != h.metrics.end()) e[h.worst_by] = Num(r.metrics[w]);
    worst.push_back(e);
  }
  a["worst_by"] = h.worst_by;
  a["worst_runs"] = worst;
  return a;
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
  nlohmann::json info = h.ToJson();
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

std::pair<CampaignHeader, std::vector<RunRecord>> ReadCampaignResults(const fs::path& dir) {
  std::ifstream jin(dir / "campaign.json");
  if (!jin) throw std::runtime_error(fmt::format("'{}' has no campaign.json", dir.string()));
  const CampaignHeader h = CampaignHeader::FromJson(nlohmann::json::parse(jin));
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
