// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor sweep` / `sweep-merge`: thread-count independence, --only reproduces a run bit for bit,
// shards + merge equal a single run byte for byte, a SIGKILLed campaign resumes with no lost or
// duplicated run, and bad campaigns fail before any run.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "cli_support.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/provenance.hpp"

extern char** environ;

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

const std::string kCampaign = "configs/campaigns/tt1-open-loop-sweep.yaml";

/// A result file without its provenance (the command line and directory that made it differ
/// between equivalent campaigns): aggregate.json without "provenance", aggregate.md without its
/// "Written by" footer; other files as they are.
std::string WithoutProvenance(const fs::path& file) {
  const std::string text = Slurp(file);
  if (file.filename() == "aggregate.json") {
    nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_TRUE(j.contains("provenance")) << file;
    j.erase("provenance");
    return j.dump(2);
  }
  if (file.filename() == "aggregate.md") {
    const auto footer = text.rfind("\n---\nWritten by tiltrotor ");
    EXPECT_NE(footer, std::string::npos) << file;
    return text.substr(0, footer);
  }
  return text;
}

/// The content of the result files that must match between equivalent campaigns (byte for byte,
/// but for the provenance of the aggregate files).
void ExpectSameResults(const fs::path& a, const fs::path& b) {
  for (const char* f : {"runs.csv", "aggregate.json", "aggregate.md"}) {
    const std::string x = WithoutProvenance(a / f), y = WithoutProvenance(b / f);
    EXPECT_FALSE(x.empty()) << a / f;
    EXPECT_EQ(x, y) << f;
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

/// The comma-separated fields of a runs.csv line (unquoted: good for the leading numeric columns).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

TEST(CliSweep, ThreadsGiveIdenticalResultsInRunOrder) {
  const fs::path d = Scratch();
  const CliResult one = Cli(fmt::format("sweep {} -o '{}' --runs 24 --threads 1 -q", kCampaign, (d / "t1").string()));
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(one.err, "");  // -q: no progress
  const CliResult two = Cli(fmt::format("sweep {} -o '{}' --runs 24 --threads 2 -q", kCampaign, (d / "t2").string()));
  ASSERT_EQ(two.code, 0) << two.err;
  ExpectSameResults(d / "t1", d / "t2");
  const auto rows = CsvHeader(d / "t1" / "runs.csv");
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[0], "run");
  EXPECT_EQ(rows[1], "vehicle.mass_scale");
  const auto lines = Lines(Slurp(d / "t1" / "runs.csv"));
  ASSERT_EQ(lines.size(), 25u);
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(lines[i].substr(0, lines[i].find(',')), std::to_string(i - 1));
  // The aggregate counts what runs.csv says.
  const nlohmann::json a = nlohmann::json::parse(Slurp(d / "t1" / "aggregate.json"));
  long passed = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) passed += lines[i].find(",true,") != std::string::npos;
  EXPECT_EQ(a["runs"], 24);
  EXPECT_EQ(a["passed"], passed);
  EXPECT_TRUE(fs::exists(d / "t1" / "runs.mat"));
  // Provenance: the aggregate names the command that made it; campaign.json also the configuration,
  // the campaign file first, then the base scenario, each with its text as read.
  const nlohmann::json& command = a["provenance"]["command_line"];
  ASSERT_EQ(command.size(), 10u) << command;
  EXPECT_EQ(command[1], "sweep");
  EXPECT_EQ(command[4], (d / "t1").string());
  EXPECT_EQ(a["provenance"]["tiltrotor"]["version"], Version());
  const nlohmann::json info = nlohmann::json::parse(Slurp(d / "t1" / "campaign.json"));
  const nlohmann::json& files = info["provenance"]["configuration"]["files"];
  ASSERT_EQ(files.size(), 3u) << files;  // the campaign, its base scenario and the scenario's vehicle
  EXPECT_EQ(files[0]["path"], kCampaign);
  EXPECT_EQ(files[0]["text"], Slurp(fs::path(TILTROTOR_SOURCE_DIR) / kCampaign));
  EXPECT_EQ(fs::path(files[1]["path"].get<std::string>()).lexically_normal(), "configs/scenarios/tt1-open-loop.yaml");
  EXPECT_EQ(info["provenance"]["configuration"]["vehicle"]["name"],
            LoadScenario(fs::path(TILTROTOR_SOURCE_DIR) / "configs/scenarios/tt1-open-loop.yaml").vehicle.name);
}

TEST(CliSweep, OnlyReproducesOneRunBitForBit) {
  const fs::path d = Scratch();
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 12 -q", kCampaign, (d / "all").string())).code, 0);
  const CliResult r = Cli(fmt::format("sweep {} -o '{}' --runs 12 --only 7 -q", kCampaign, (d / "one").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto all = Lines(Slurp(d / "all" / "runs.csv")), one = Lines(Slurp(d / "one" / "runs.csv"));
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0], all[0]);
  EXPECT_EQ(one[1], all[8]);  // header + runs 0..6 before it
  EXPECT_TRUE(fs::exists(d / "one" / "run-7" / "trajectory.csv"));
  // summary.json records run 7's plant layout for `tiltrotor report`: TT-1's hubs (configs/vehicles/tt1.yaml)
  // moved by minus the sampled CoM offset along x (a runs.csv column), y and z untouched.
  const auto header = Fields(one[0]), row = Fields(one[1]);
  const auto col = std::find(header.begin(), header.end(), "vehicle.com_offset_m.x");
  ASSERT_NE(col, header.end());
  const double dx = std::stod(row[static_cast<std::size_t>(col - header.begin())]);
  ASSERT_NE(dx, 0.0);
  const nlohmann::json g = nlohmann::json::parse(Slurp(d / "one" / "run-7" / "summary.json"))["geometry"];
  const double hubs[3][3] = {{0.12, -0.20, 0}, {0.12, 0.20, 0}, {-0.24, 0, 0}};
  ASSERT_EQ(g["rotors"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto& p = g["rotors"][static_cast<std::size_t>(i)]["position_m"];
    EXPECT_NEAR(p[0].get<double>(), hubs[i][0] - dx, 1e-12) << i;  // CSV has 17 digits; the shift is exact
    EXPECT_EQ(p[1].get<double>(), hubs[i][1]) << i;
    EXPECT_EQ(p[2].get<double>(), hubs[i][2]) << i;
  }
  // Out of range.
  EXPECT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 12 --only 12 -q", kCampaign, (d / "bad").string())).code, 2);
}

TEST(CliSweep, ShardsMergeIntoTheSingleRun) {
  const fs::path d = Scratch();
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 15 -q", kCampaign, (d / "all").string())).code, 0);
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 15 --shard 0/2 -q", kCampaign, (d / "s0").string())).code, 0);
  // The second shard through the Slurm job-array variables (tasks numbered from 1).
  const std::string env = "SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=2";
  const std::string cmd = fmt::format("cd '{}' && {} '{}' sweep {} -o '{}' --runs 15 -q", TILTROTOR_SOURCE_DIR, env,
                                      TILTROTOR_CLI, kCampaign, (d / "s1").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Lines(Slurp(d / "s0" / "runs.csv")).size(), 1u + 8u);  // runs 0, 2, ..., 14
  EXPECT_EQ(Lines(Slurp(d / "s1" / "runs.csv")).size(), 1u + 7u);  // runs 1, 3, ..., 13
  const nlohmann::json part = nlohmann::json::parse(Slurp(d / "s1" / "aggregate.json"));
  EXPECT_FALSE(part["complete"].get<bool>());
  const CliResult m = Cli(fmt::format("sweep-merge '{}' '{}' -o '{}'", (d / "s1").string(), (d / "s0").string(),
                                      (d / "merged").string()));
  ASSERT_EQ(m.code, 0) << m.err;
  ExpectSameResults(d / "all", d / "merged");
  // A shard missing, or given twice: refused with the runs named.
  const CliResult missing = Cli(fmt::format("sweep-merge '{}' -o '{}'", (d / "s0").string(), (d / "m2").string()));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("7 of 15 runs are missing (first: 1, 3, 5"), std::string::npos) << missing.err;
  const CliResult twice = Cli(fmt::format("sweep-merge '{}' '{}' -o '{}'", (d / "s0").string(), (d / "s0").string(),
                                          (d / "m3").string()));
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("run 0 is in both"), std::string::npos) << twice.err;
}

TEST(CliSweep, KilledCampaignResumesWithoutLostOrDuplicatedRuns) {
  const fs::path d = Scratch();
  const fs::path out = d / "killed";
  constexpr int kRuns = 300;
  // Start a single-threaded campaign and SIGKILL it once the journal holds at least 10 runs.
  const std::string runs = std::to_string(kRuns);
  const std::string campaign = fmt::format("{}/{}", TILTROTOR_SOURCE_DIR, kCampaign);
  const std::string out_s = out.string();
  std::vector<const char*> argv{TILTROTOR_CLI, "sweep", campaign.c_str(), "-o", out_s.c_str(), "--runs", runs.c_str(),
                                "--threads", "1", "-q", nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, TILTROTOR_CLI, nullptr, nullptr, const_cast<char**>(argv.data()), environ), 0);
  std::size_t journal_lines = 0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    journal_lines = Lines(Slurp(out / ".journal")).size();
    if (journal_lines >= 2 + 10) break;  // two header lines
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it was killed";
  EXPECT_FALSE(fs::exists(out / "runs.csv"));  // no complete-looking results from a killed campaign
  const std::size_t before = Lines(Slurp(out / ".journal")).size() - 2;
  EXPECT_GE(before, 10u);
  EXPECT_LT(before, static_cast<std::size_t>(kRuns));
  // Simulate a torn last line as well: a crash in the middle of a write.
  { std::ofstream(out / ".journal", std::ios::app) << "299,1.0"; }

  const CliResult resumed = Cli(fmt::format("sweep {} -o '{}' --runs {} --threads 2 --resume", kCampaign, out_s, kRuns));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(fmt::format("resuming: {} of {} runs already done", before, kRuns)), std::string::npos)
      << resumed.err;
  const auto journal = Lines(Slurp(out / ".journal"));
  EXPECT_EQ(journal.size(), 2u + kRuns);  // every run exactly once, the torn line cut off
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs {} --threads 2 -q", kCampaign, (d / "clean").string(), kRuns)).code, 0);
  ExpectSameResults(out, d / "clean");
  // --resume with another run count: the journal is refused.
  const CliResult other = Cli(fmt::format("sweep {} -o '{}' --runs 10 --resume -q", kCampaign, out_s));
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("journal of another campaign"), std::string::npos) << other.err;
}

/// The result files of a campaign directory and their bytes.
std::map<std::string, std::string> ResultFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const char* f : {"runs.csv", "runs.mat", "aggregate.json", "aggregate.md", "campaign.json", ".journal"})
    files[f] = Slurp(dir / f);
  return files;
}

TEST(CliSweep, ARefusedResumeTouchesNoFile) {
  const fs::path out = Scratch() / "c";
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 4 -q", kCampaign, out.string())).code, 0);
  const auto before = ResultFiles(out);
  for (const auto& [name, bytes] : before) EXPECT_FALSE(bytes.empty()) << name;
  // Another run count is another campaign: refused (it deleted runs.csv, runs.mat, aggregate.* and
  // campaign.json before refusing), with exit 2 (an input error, not a failed run).
  const CliResult r = Cli(fmt::format("sweep {} -o '{}' --runs 5 --resume -q", kCampaign, out.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is the journal of another campaign, build, shard or run count: cannot --resume"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing was changed"), std::string::npos) << r.err;
  EXPECT_EQ(ResultFiles(out), before);
}

TEST(CliSweep, ASecondWriterIsRefusedNamingTheHolder) {
  const fs::path out = Scratch() / "shared";
  const std::string campaign = fmt::format("{}/{}", TILTROTOR_SOURCE_DIR, kCampaign);
  const std::string out_s = out.string();
  std::vector<const char*> argv{TILTROTOR_CLI, "sweep", campaign.c_str(), "-o", out_s.c_str(), "--runs", "5000",
                                "--threads", "1", "-q", nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, TILTROTOR_CLI, nullptr, nullptr, const_cast<char**>(argv.data()), environ), 0);
  const auto start = std::chrono::steady_clock::now();
  while (Lines(Slurp(out / ".journal")).size() < 3 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto head = Lines(Slurp(out / ".journal"));
  ASSERT_GE(head.size(), 3u) << "the first sweep did not start";
  // Both exited 0 before, and a later resume mixed the two campaigns' rows under one header.
  for (const char* resume : {"", " --resume"}) {
    const CliResult second = Cli(fmt::format("sweep {} -o '{}' --runs 3 -q{}", kCampaign, out_s, resume));
    // Refused at once, not after waiting for the lock: the first sweep (5000 runs) still runs.
    int running = 0;
    EXPECT_EQ(::waitpid(pid, &running, WNOHANG), 0) << "the second sweep returned only after the first ended";
    EXPECT_EQ(second.code, 2) << resume;
    EXPECT_NE(second.err.find(fmt::format("output directory '{}' is in use by another sweep (pid {}", out_s, pid)),
              std::string::npos)
        << second.err;
  }
  const auto journal = Lines(Slurp(out / ".journal"));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_GE(journal.size(), 3u);
  EXPECT_EQ(std::vector<std::string>(journal.begin(), journal.begin() + 2),
            std::vector<std::string>(head.begin(), head.begin() + 2));  // still the first campaign's journal
  EXPECT_NE(journal[0].find("fingerprint="), std::string::npos);
  // Once the holder is gone, the directory is free again.
  EXPECT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 3 -q", kCampaign, out_s)).code, 0);
}

TEST(CliSweep, EditedOrForeignJournalRowsAreRunAgain) {
  const fs::path d = Scratch();
  const fs::path out = d / "c";
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 6 --threads 1 -q", kCampaign, out.string())).code, 0);
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 7 --threads 1 -q", kCampaign, (d / "other").string())).code, 0);
  const std::string clean = Slurp(out / "runs.csv");
  auto journal = Lines(Slurp(out / ".journal"));
  const auto foreign = Lines(Slurp(d / "other" / ".journal"));
  ASSERT_EQ(journal.size(), 2u + 6u);
  ASSERT_EQ(foreign.size(), 2u + 7u);
  // Run 2's row edited (its pass verdict flipped, the checksum kept) and run 3's row taken from the
  // 7-run campaign (the same row, another campaign's checksum).
  std::string& edited = journal[2 + 2];
  ASSERT_EQ(edited.rfind("2,", 0), 0u) << edited;
  const std::size_t verdict = edited.find(",true,") != std::string::npos ? edited.find(",true,") : edited.find(",false,");
  ASSERT_NE(verdict, std::string::npos) << edited;
  const bool passed = edited.compare(verdict, 6, ",true,") == 0;
  edited.replace(verdict, passed ? 6 : 7, passed ? ",false," : ",true,");
  ASSERT_EQ(foreign[2 + 3].rfind("3,", 0), 0u);
  ASSERT_NE(foreign[2 + 3], journal[2 + 3]);  // the checksums differ
  journal[2 + 3] = foreign[2 + 3];
  {
    std::ofstream f(out / ".journal", std::ios::trunc);
    for (const std::string& line : journal) f << line << "\n";
  }
  const CliResult r = Cli(fmt::format("sweep {} -o '{}' --runs 6 --resume", kCampaign, out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming: 2 journal lines failed the checksum"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resuming: 4 of 6 runs already done"), std::string::npos) << r.err;
  EXPECT_EQ(Slurp(out / "runs.csv"), clean);  // the edited verdict was not trusted
  EXPECT_EQ(Lines(Slurp(out / ".journal")).size(), 2u + 6u);
}

TEST(CliSweep, MergeRefusesShardsOfAnotherBuild) {
  const fs::path d = Scratch();
  for (const char* shard : {"0/2", "1/2"})
    ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 4 --shard {} -q", kCampaign,
                              (d / fmt::format("s{}", shard[0])).string(), shard)).code, 0);
  nlohmann::json info = nlohmann::json::parse(Slurp(d / "s1" / "campaign.json"));
  const std::string build = info["build"].get<std::string>();
  EXPECT_EQ(build.rfind("tiltrotor 0.", 0), 0u) << build;
  info["build"] = "tiltrotor 0.0.1 GNU 10.0.0 Debug generic 000000000000";
  std::ofstream(d / "s1" / "campaign.json", std::ios::trunc) << info.dump(2) << "\n";
  const CliResult m = Cli(fmt::format("sweep-merge '{}' '{}' -o '{}'", (d / "s0").string(), (d / "s1").string(),
                                      (d / "merged").string()));
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find(fmt::format("was run by another build ('tiltrotor 0.0.1 GNU 10.0.0 Debug generic 000000000000') "
                                   "than '{}' ('{}')", (d / "s0").string(), build)),
            std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(d / "merged"));
}

TEST(CliSweep, ClosedLoopPassFollowsTheCriteria) {
  const fs::path d = Scratch();
  const CliResult r = Cli(fmt::format("sweep configs/campaigns/pid-hover-robustness.yaml -o '{}' --runs 6 -q",
                                      (d / "pid").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto header = CsvHeader(d / "pid" / "runs.csv");
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(col("max_position_error_m"), header.size());
  const auto lines = Lines(Slurp(d / "pid" / "runs.csv"));
  ASSERT_EQ(lines.size(), 7u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> f;
    std::stringstream ss(lines[i]);
    for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
    // pass: completed, stable and max_position_error_m <= 2 (the campaign's criteria).
    const bool expect = f[col("status")] == "completed" && f[col("stable")] == "1" &&
                        std::stod(f[col("max_position_error_m")]) <= 2;
    EXPECT_EQ(f[col("pass")], expect ? "true" : "false") << lines[i];
  }
}

/// `mpirun -np NP tiltrotor ARGS`; as root, OpenMPI needs the OMPI_ALLOW_RUN_AS_ROOT* variables, and more
/// ranks than cores need oversubscription (docs/sweep.md).
std::string Mpirun(int np, const std::string& args) {
  return fmt::format("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
                     "mpirun -np {} '{}' {}",
                     np, TILTROTOR_CLI, args);
}

/// A campaign file of `runs` runs that are all errors: a sampled mass whose weight overflows, so no
/// run's scenario can be built.
fs::path ErrorCampaign(const fs::path& dir, int runs) {
  const fs::path c = dir / "c.yaml";
  std::ofstream(c) << "name: bad\nbase: " << TILTROTOR_SOURCE_DIR << "/configs/scenarios/tt1-open-loop.yaml\n"
                   << "runs: " << runs << "\nseed: 1\nparameters:\n  vehicle.mass_kg: {dist: uniform, low: 1e308, high: 1.5e308}\n"
                   << "metrics: [final_distance_m]\n";
  return c;
}

TEST(CliSweep, MpiRanksGiveTheSingleRunsResults) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path d = Scratch();
  ASSERT_EQ(Cli(fmt::format("sweep {} -o '{}' --runs 13 --threads 1 -q", kCampaign, (d / "single").string())).code, 0);
  // 2 ranks (rank 0 distributes and runs on a thread of its own, rank 1 runs) and 3 ranks (dynamic balancing).
  for (const int np : {2, 3}) {
    const fs::path out = d / fmt::format("mpi{}", np);
    const CliResult r = Shell(Mpirun(np, fmt::format("sweep {} -o '{}' --runs 13 -q", kCampaign, out.string())));
    ASSERT_EQ(r.code, 0) << np << r.err;
    ExpectSameResults(d / "single", out);
    EXPECT_EQ(Lines(Slurp(out / ".journal")).size(), 2u + 13u);
  }
}

TEST(CliSweep, MpiErrorRunsKeepTheirReason) {
  // A worker sends its run back whole (study's exact encoding), the error's reason too: the message
  // names the first error's reason whichever rank ran it (a runs.csv row, which has no reason, would lose it).
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path d = Scratch();
  const CliResult r = Shell(Mpirun(3, fmt::format("sweep '{}' -o '{}' -q", ErrorCampaign(d, 8).string(),
                                                  (d / "out").string())));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("8 of 8 runs are errors"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gives a weight m g0 = inf N"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(Slurp(d / "out" / "runs.csv")).size(), 1u + 8u);
}

TEST(CliSweep, BadCampaignFailsBeforeAnyRun) {
  const fs::path d = Scratch();
  const fs::path f = d / "bad.yaml";
  std::ofstream(f) << "base: " << TILTROTOR_SOURCE_DIR << "/configs/scenarios/tt1-open-loop.yaml\nruns: 5\n"
                   << "parameters:\n  vehicle.mass_scale: {dist: uniform, low: 1.1, high: 0.9}\n";
  const CliResult r = Cli(fmt::format("sweep '{}' -o '{}'", f.string(), (d / "out").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("low 1.1 > high 0.9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));  // nothing ran, nothing was written
}

TEST(CliSweep, ErrorRunsHaveNanMetricsAndExitTwo) {
  // Runs whose scenario cannot be built (a sampled mass whose weight overflows) are errors: NaN
  // metrics, status error, the results still written and saying so, exit 2 with the first reason.
  const fs::path d = Scratch();
  const CliResult r = Cli(fmt::format("sweep '{}' -o '{}' -q", ErrorCampaign(d, 3).string(), (d / "out").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("3 of 3 runs are errors"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("weight m g0 = inf N"), std::string::npos) << r.err;
  const std::vector<std::string> lines = Lines(Slurp(d / "out" / "runs.csv"));
  ASSERT_EQ(lines.size(), 4u);
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_NE(lines[i].find(",error,nan,false,"), std::string::npos) << lines[i];
  EXPECT_NE(Slurp(d / "out" / "aggregate.md").find("**3 of 3 runs are errors**"), std::string::npos);
}

}  // namespace
}  // namespace tiltrotor
