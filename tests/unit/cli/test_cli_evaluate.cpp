// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor evaluate` and closed-loop `simulate`: the table's contract (columns, one row per
// (controller, scenario) in order, stable true/false), the metrics in summary.json, the reference
// columns in the CSV, evaluation.mat read by Octave, and the errors for bad selections and bad
// controller options.
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "../octave.hpp"
#include "cli_support.hpp"
#include "tiltrotor/io/provenance.hpp"

namespace tiltrotor::test {
namespace {

/// The CSV's rows as text fields (the table has text columns).
std::vector<std::vector<std::string>> TextRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, item;
  std::getline(in, line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> r;
    std::stringstream ss(line);
    while (std::getline(ss, item, ',')) r.push_back(item);
    rows.push_back(r);
  }
  return rows;
}

TEST(CliEvaluate, OneRowPerControllerAndScenarioWithTheRequiredColumns) {
  const fs::path dir = Scratch();
  const CliResult r = Cli(fmt::format(
      "evaluate --controllers lqr,ndi --scenarios hover-recovery-roll30,position-step-10m -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> header = CsvHeader(dir / "evaluation.csv");
  const std::vector<std::string> required{"controller",          "scenario",         "stable",
                                          "settle_time_s",       "rms_position_error_m", "max_position_error_m",
                                          "max_attitude_deg",    "saturation_fraction"};
  ASSERT_GE(header.size(), required.size());
  for (std::size_t i = 0; i < required.size(); ++i) EXPECT_EQ(header[i], required[i]);
  const auto rows = TextRows(dir / "evaluation.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::pair<std::string, std::string>> order{{"lqr", "hover-recovery-roll30"},
                                                               {"lqr", "position-step-10m"},
                                                               {"ndi", "hover-recovery-roll30"},
                                                               {"ndi", "position-step-10m"}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], order[i].first);
    EXPECT_EQ(rows[i][1], order[i].second);
    // LQR and NDI stabilise every benchmark scenario (issue acceptance); both settle these two
    // well inside the 10 m / 30° initial error.
    EXPECT_EQ(rows[i][2], "true") << rows[i][0] << " " << rows[i][1];
    EXPECT_LT(std::stod(rows[i][3]), 10.0);
    EXPECT_LT(std::stod(rows[i][5]), 10.5);  // max position error: the step itself, little overshoot
  }
  // The roll recovery's max attitude is the initial 30°.
  EXPECT_NEAR(std::stod(rows[0][6]), 30.0, 0.5);
  const std::string md = Slurp(dir / "evaluation.md");
  EXPECT_NE(md.find("| lqr | hover-recovery-roll30 | yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("Stability criterion"), std::string::npos);
  EXPECT_NE(r.err.find("4/4 runs"), std::string::npos) << r.err;  // plain progress lines (not a terminal)
  // Provenance: the last line names the build and the command (the scratch path needs no quotes).
  const std::string footer = fmt::format("Written by tiltrotor {} (commit {}; build {}) in `{}`: `{} evaluate "
                                         "--controllers lqr,ndi --scenarios hover-recovery-roll30,position-step-10m "
                                         "-o {}`\n",
                                         Version(), GitCommit(), BuildId(), TILTROTOR_SOURCE_DIR, TILTROTOR_CLI,
                                         dir.string());
  ASSERT_GE(md.size(), footer.size());
  EXPECT_EQ(md.substr(md.size() - footer.size()), footer);
}

TEST(CliEvaluate, OctaveLoadsEvaluationMatWithTheCsvValues) {
  const fs::path dir = Scratch();
  // lqr never settles in the turbulent wind (docs/CONTROL.md): a NaN settle time in the table.
  const CliResult r = Cli(fmt::format(
      "evaluate -q --controllers lqr,ndi --scenarios wind-5ms-turbulence,hover-recovery-roll30 -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = TextRows(dir / "evaluation.csv");
  const std::vector<std::string> header = CsvHeader(dir / "evaluation.csv");
  ASSERT_EQ(rows.size(), 4u);
  ASSERT_EQ(header.size(), 22u);  // 16, and the mission's 6 (NaN here: no mission reference)
  const std::string mat = (dir / "evaluation.mat").string();
  // The numeric columns (stable .. energy_J) as Octave reads them, printed with %.17g: exactly the CSV's
  // doubles (both are round-trip forms of the same value), NaN where the CSV says nan.
  const Eigen::MatrixXd numbers = OctaveMatrix(fmt::format(
      "load('{}'); disp_matrix([stable settle_time_s rms_position_error_m max_position_error_m max_attitude_deg "
      "saturation_fraction overshoot_m final_position_error_m rms_yaw_error_deg control_effort "
      "command_variation_per_s energy_J])",
      mat));
  ASSERT_EQ(numbers.rows(), 4);
  ASSERT_EQ(numbers.cols(), 12);
  int never = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(numbers(i, 0), rows[i][2] == "true" ? 1.0 : 0.0);
    for (int j = 1; j < 12; ++j) {
      const double csv = std::stod(rows[i][2 + j]);
      if (std::isnan(csv)) {
        EXPECT_TRUE(std::isnan(numbers(i, j))) << header[2 + j] << " row " << i;
        ++never;
      } else {
        EXPECT_EQ(numbers(i, j), csv) << header[2 + j] << " row " << i;
      }
    }
  }
  EXPECT_EQ(never, 1);  // lqr / wind-5ms-turbulence
  // The text columns: n×1 cell arrays of the CSV's strings (the reasons of stable runs are empty, and
  // the CSV line then ends in a comma); `columns` is the header in order.
  auto cell = [&](std::size_t c) {  // CSV column c as an Octave n×1 cell literal
    std::string literal;
    for (const auto& row : rows) literal += fmt::format("'{}';", c < row.size() ? row[c] : "");
    return "{" + literal + "}";
  };
  const Eigen::MatrixXd text = OctaveMatrix(fmt::format(
      "load('{}'); disp_matrix([iscellstr(controller) size(controller) size(reason) all(strcmp(controller, {})) "
      "all(strcmp(scenario, {})) all(strcmp(status, {})) all(strcmp(reason, {})) strcmp(strjoin(columns, ','), '{}') "
      "size(columns)])",
      mat, cell(0), cell(1), cell(20), cell(21), fmt::join(header, ",")));
  const Eigen::RowVectorXd expected{{1, 4, 1, 4, 1, 1, 1, 1, 1, 1, 1, 22}};
  ASSERT_EQ(text.size(), expected.size()) << text;
  for (Eigen::Index k = 0; k < expected.size(); ++k) EXPECT_EQ(text(0, k), expected[k]) << "entry " << k;
  // `provenance` is JSON text: Octave's jsondecode reads the version and the command.
  const Eigen::MatrixXd provenance = OctaveMatrix(fmt::format(
      "load('{}'); p = jsondecode(provenance); disp_matrix([strcmp(p.tiltrotor.version, '{}') "
      "strcmp(p.tiltrotor.git_commit, '{}') strcmp(p.command_line{{2}}, 'evaluate') numel(p.command_line)])",
      mat, Version(), GitCommit()));
  EXPECT_EQ(provenance, Eigen::RowVector4d(1, 1, 1, 9)) << provenance;
}

TEST(CliEvaluate, OutsideASourceTreeWithoutAnInstallItAsksForTheDirectories) {
  // The build tree's CLI has no PREFIX/share/tiltrotor beside it; from a directory without configs/
  // it cannot guess (the installed case is InstallConsumer.FindPackageBuildsAndRuns).
  const fs::path dir = Scratch();
  const CliResult r = Shell(fmt::format("cd '{}' && '{}' evaluate -o out", dir.string(), TILTROTOR_CLI));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("evaluate: no configs/controllers in the working directory and none installed beside the CLI "
                       "(PREFIX/share/tiltrotor/configs/controllers): give --controllers-dir DIR"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // Given directories work from anywhere.
  const fs::path src(TILTROTOR_SOURCE_DIR);
  const CliResult ok = Shell(fmt::format(
      "cd '{}' && '{}' evaluate -q --controllers lqr --scenarios hover-recovery-yaw90 --controllers-dir '{}' "
      "--scenarios-dir '{}' -o out",
      dir.string(), TILTROTOR_CLI, (src / "configs/controllers").string(), (src / "configs/scenarios").string()));
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "evaluation.csv"));
}

TEST(CliEvaluate, QuietPrintsNothingAndRunsWritesEachRun) {
  const fs::path dir = Scratch();
  const CliResult r =
      Cli(fmt::format("evaluate -q --runs --controllers lqr --scenarios hover-recovery-yaw90 -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  const fs::path run = dir / "runs" / "lqr" / "hover-recovery-yaw90";
  const auto summary = nlohmann::json::parse(Slurp(run / "summary.json"));
  EXPECT_EQ(summary["controller"], "lqr");
  EXPECT_TRUE(summary["metrics"]["stable"].get<bool>());
}

TEST(CliEvaluate, AnErrorRowHasNanMetricsAndExitsTwo) {
  // A controller whose options cannot be built (here: a typo in a pole list) is a row with status
  // `error`, its reason, and NaN for every metric (0 would rank it as the best run); the table is
  // still written and says so at the top; the exit code is 2.
  const fs::path dir = Scratch();
  fs::create_directories(dir / "controllers");
  fs::copy_file(fs::path(TILTROTOR_SOURCE_DIR) / "configs/controllers/lqr.yaml", dir / "controllers/lqr.yaml");
  std::ofstream(dir / "controllers/broken.yaml") << "type: place\nrate_hz: 500\noptions: {poles_real_1_s: [-1, -2]}\n";
  const CliResult r = Cli(fmt::format("evaluate --controllers-dir '{}' --scenarios hover-recovery-roll30 -q -o '{}'",
                                      (dir / "controllers").string(), (dir / "out").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("1 of 2 rows are errors"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broken / hover-recovery-roll30"), std::string::npos) << r.err;
  const auto rows = TextRows(dir / "out" / "evaluation.csv");
  ASSERT_EQ(rows.size(), 2u);
  const auto& broken = rows[0][0] == "broken" ? rows[0] : rows[1];
  const auto& lqr = rows[0][0] == "lqr" ? rows[0] : rows[1];
  EXPECT_EQ(broken[2], "false");
  for (std::size_t i = 3; i < 20; ++i) EXPECT_EQ(broken[i], "nan") << "column " << i;
  EXPECT_EQ(broken[20], "error");
  EXPECT_NE(broken[21].find("poles_real_1_s"), std::string::npos) << broken[21];
  EXPECT_EQ(lqr[2], "true");
  EXPECT_EQ(lqr[20], "completed");
  const std::string md = Slurp(dir / "out" / "evaluation.md");
  EXPECT_NE(md.find("**1 of 2 rows are errors**"), std::string::npos) << md;
  EXPECT_NE(md.find("| broken | hover-recovery-roll30 | **no** | – | – | – | – | – | error |"), std::string::npos) << md;
}

TEST(CliEvaluate, BadSelectionsAreUsageErrors) {
  const fs::path dir = Scratch();
  CliResult r = Cli(fmt::format("evaluate --controllers lqr,nope -o '{}'", dir.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown controller 'nope' (no configs/controllers/nope.yaml); valid: "), std::string::npos)
      << r.err;
  r = Cli(fmt::format("evaluate --scenarios tt1-open-loop -o '{}'", dir.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenario 'tt1-open-loop' is open loop"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "evaluation.csv"));
}

TEST(CliEvaluate, AScenarioIsFlownOnlyByTheControllersItNames) {
  // The VTOL missions name lqr-corridor in control.evaluate_with: the default scenario selection
  // pairs them with it only (and skips them for the rest); naming one explicitly with none of its
  // controllers is a usage error that says so.
  const fs::path dir = Scratch();
  CliResult r = Cli(fmt::format("evaluate -q --controllers lqr,lqr-corridor --scenarios hover-recovery-roll30,vtol-mission "
                                "-o '{}'",
                                (dir / "a").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = TextRows(dir / "a" / "evaluation.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][0] + "/" + rows[0][1], "lqr/hover-recovery-roll30");
  EXPECT_EQ(rows[1][0] + "/" + rows[1][1], "lqr-corridor/hover-recovery-roll30");
  EXPECT_EQ(rows[2][0] + "/" + rows[2][1], "lqr-corridor/vtol-mission");
  EXPECT_EQ(rows[2][2], "true");
  // The mission's columns: NaN for the hover recovery, the flight's figures for the mission (the
  // same numbers as its summary.json; test_mission_flight.cpp checks what they must be).
  const std::vector<std::string> header = CsvHeader(dir / "a" / "evaluation.csv");
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(col("cruise_energy_per_km_J"), header.size());
  EXPECT_EQ(rows[0][col("transition_loss_m")], "nan");
  EXPECT_LE(std::stod(rows[2][col("transition_loss_m")]), 1.0);
  EXPECT_LE(std::stod(rows[2][col("back_transition_loss_m")]), 1.0);
  EXPECT_GE(std::stod(rows[2][col("stall_margin_deg")]), 3.0);
  EXPECT_LE(std::stod(rows[2][col("landing_error_m")]), 0.5);
  EXPECT_LE(std::stod(rows[2][col("touchdown_speed_m_s")]), 0.5);
  EXPECT_NEAR(std::stod(rows[2][col("cruise_energy_per_km_J")]), 2600, 300);  // 41.6 W at 16 m/s: 2.6 kJ/km
  r = Cli(fmt::format("evaluate -q --controllers lqr,ndi --scenarios vtol-mission -o '{}'", (dir / "b").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenario 'vtol-mission' is flown only by lqr-corridor, px4-style (its control.evaluate_with), "
                       "none of them selected"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "b" / "evaluation.csv"));
}

TEST(CliSimulate, AMissionControllerOnAWinglessVehicleIsRefusedAtLoad) {
  // px4-style needs the wing and elevons of its fixed-wing mode: on tt1 (five inputs, no wing) the
  // scenario is refused as it loads (exit 2, the controller file and line, why), nothing written; evaluate
  // flies it there only when named, as an error row, and its default selection leaves the pair out.
  const fs::path dir = Scratch();
  std::ofstream(dir / "px4-on-tt1.yaml") << "vehicle: " << TILTROTOR_SOURCE_DIR << "/configs/vehicles/tt1.yaml\n"
                                         << "duration_s: 1\ninitial_state: {z: -10}\ncontrol:\n  controller: "
                                         << TILTROTOR_SOURCE_DIR << "/configs/controllers/px4-style.yaml\n"
                                         << "  reference: {type: setpoint, position_m: [0, 0, -10]}\n";
  CliResult r = Cli(fmt::format("simulate '{}' -o '{}'", (dir / "px4-on-tt1.yaml").string(), (dir / "out").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("configs/controllers/px4-style.yaml:"), std::string::npos) << r.err;  // at its type
  EXPECT_NE(r.err.find("px4-style flies a vehicle with a wing and elevons"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  r = Cli(fmt::format("evaluate -q --controllers px4-style --scenarios hover-recovery-roll30 -o '{}'", (dir / "e").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  const auto rows = TextRows(dir / "e" / "evaluation.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][20], "error");
  r = Cli(fmt::format("evaluate -q --scenarios hover-recovery-roll30 -o '{}'", (dir / "d").string()));
  EXPECT_EQ(r.code, 0) << r.err;
  for (const auto& row : TextRows(dir / "d" / "evaluation.csv")) EXPECT_NE(row[0], "px4-style");
}

TEST(CliSimulate, ClosedLoopScenarioWritesMetricsAndTheReference) {
  const fs::path dir = Scratch();
  const CliResult r = Cli(fmt::format("simulate configs/scenarios/position-step-10m.yaml -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("controller lqr: stable"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(Slurp(dir / "summary.json"));
  EXPECT_EQ(summary["controller"], "lqr");
  EXPECT_TRUE(summary["metrics"]["stable"].get<bool>());
  EXPECT_LT(summary["metrics"]["final_position_error_m"].get<double>(), 0.05);
  const auto header = CsvHeader(dir / "trajectory.csv");
  ASSERT_GE(header.size(), 7u);
  EXPECT_EQ(header[header.size() - 7], "ref_x_N");
  EXPECT_EQ(header.back(), "ref_psi");
  const auto rows = CsvRows(dir / "trajectory.csv");
  EXPECT_DOUBLE_EQ(rows.front()[header.size() - 7], 10.0);  // the step's target, from t = 0
  // Closed loop: the command rate is the controller's; --input-rate is refused.
  const CliResult bad = Cli(fmt::format("simulate configs/scenarios/position-step-10m.yaml --input-rate 100 -o '{}'",
                                        (dir / "x").string()));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--input-rate does not apply to a closed-loop scenario"), std::string::npos) << bad.err;
}

TEST(CliSimulate, BadControllerOptionIsReportedAtItsKey) {
  const fs::path dir = Scratch();
  {
    std::ofstream c(dir / "bad.yaml");
    c << "type: lqr\nrate_hz: 500\noptions:\n  q_positoin: [1, 1, 1]\n";
    std::ofstream s(dir / "scenario.yaml");
    s << "vehicle: " << TILTROTOR_SOURCE_DIR << "/configs/vehicles/tt1.yaml\nduration_s: 1\n"
      << "initial_state: {z: -30}\ncontrol:\n  controller: bad.yaml\n"
      << "  reference: {type: setpoint, position_m: [0, 0, -30]}\n";
  }
  const CliResult r = Cli(fmt::format("simulate '{}' -o '{}'", (dir / "scenario.yaml").string(), (dir / "out").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((dir / "bad.yaml").string() + ":4:3: key 'options.q_positoin': controller 'bad' (type lqr): "
                                                     "unknown option"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace tiltrotor::test

namespace tiltrotor::test {
namespace {

/// The rows of a markdown evaluation table (as evaluation.md writes it) between `begin` and the
/// first line that is not a table row.
std::map<std::pair<std::string, std::string>, std::vector<std::string>> TableRows(const std::string& text,
                                                                                  std::size_t begin) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> rows;
  std::stringstream in(text.substr(begin));
  std::string line;
  bool started = false;
  while (std::getline(in, line)) {
    if (line.rfind('|', 0) != 0) {
      if (started) break;
      continue;
    }
    started = true;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) {
      const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
    }
    if (cells.size() < 9 || cells[0] == "controller" || cells[0].rfind("---", 0) == 0) continue;
    rows[{cells[0], cells[1]}] = cells;
  }
  return rows;
}

TEST(CliEvaluate, TheBenchmarkMeetsItsAcceptanceAndMatchesDocsControl) {
  const fs::path dir = Scratch();
  const CliResult r = Cli(fmt::format("evaluate -q -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto fresh = TableRows(Slurp(dir / "evaluation.md"), 0);
  ASSERT_GE(fresh.size(), 8u * 13u);  // every controller × every closed-loop scenario
  // The acceptance: LQR/LQI and NDI stabilise every scenario; every controller stabilises
  // hover recovery; the best figure-8 RMS error is at most 0.15 m.
  double best_figure8 = 1e9;
  for (const auto& [key, cells] : fresh) {
    const auto& [controller, scenario] = key;
    const bool stable = cells[2] == "yes";
    if (controller == "lqr" || controller == "lqi" || controller == "ndi") {
      EXPECT_TRUE(stable) << controller << " on " << scenario;
    }
    if (scenario.rfind("hover-recovery", 0) == 0 && controller.find("thesis") == std::string::npos) {
      EXPECT_TRUE(stable) << controller << " on " << scenario;
    }
    if (scenario == "figure8-3ms") best_figure8 = std::min(best_figure8, std::stod(cells[4]));
    // Issue 15 §4: the linear laws track with the reference's feed-forward, lqr and lqi on the
    // figure-8 within 0.15 m RMS (1.1 m as regulators chasing the setpoint).
    if (scenario == "figure8-3ms" && (controller == "lqr" || controller == "lqi")) {
      EXPECT_LE(std::stod(cells[4]), 0.15) << controller;
    }
  }
  EXPECT_LE(best_figure8, 0.15);
  // docs/CONTROL.md shows this table: same rows, same verdicts, numbers within 10 % (+ 2 mm, 0.5°):
  // the runs are deterministic, the slack covers other compilers' floating-point contraction.
  const std::string doc = Slurp(fs::path(TILTROTOR_SOURCE_DIR) / "docs" / "CONTROL.md");
  const std::size_t at = doc.find("<!-- evaluation table");
  ASSERT_NE(at, std::string::npos) << "docs/CONTROL.md has no evaluation table marker";
  const auto documented = TableRows(doc, at);
  EXPECT_EQ(documented.size(), fresh.size());
  for (const auto& [key, cells] : fresh) {
    const auto it = documented.find(key);
    if (it == documented.end()) {
      ADD_FAILURE() << "docs/CONTROL.md lacks the row " << key.first << " / " << key.second;
      continue;
    }
    const auto& d = it->second;
    SCOPED_TRACE(key.first + " / " + key.second);
    EXPECT_EQ(d[2], cells[2]);
    EXPECT_NEAR(std::stod(d[4]), std::stod(cells[4]), 0.1 * std::stod(cells[4]) + 2e-3);
    EXPECT_NEAR(std::stod(d[5]), std::stod(cells[5]), 0.1 * std::stod(cells[5]) + 2e-3);
    EXPECT_NEAR(std::stod(d[6]), std::stod(cells[6]), 0.1 * std::stod(cells[6]) + 0.5);
  }
}

}  // namespace
}  // namespace tiltrotor::test

namespace tiltrotor::test {
namespace {

TEST(CliEvaluate, ThesisDesignsFlyWithASteadyHeadingError) {
  // docs/thesis-reproduction.md §5: lqr/dlqr designed on the thesis's model about δ = 0 leave a
  // standing heading error (the uncancelled reaction torque balanced by K_ψ Δψ); about the true trim
  // the error vanishes. Numbers of the doc ± 0.1° and ± 1 mm (deterministic runs; slack for
  // floating-point contraction on other compilers).
  const fs::path dir = Scratch();
  const CliResult r = Cli(fmt::format(
      "evaluate -q --runs --scenarios hover-recovery-pitch20 --controllers lqr,lqr-thesis,dlqr,dlqr-thesis -o '{}'",
      dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto final = [&](const std::string& c) {
    return nlohmann::json::parse(Slurp(dir / "runs" / c / "hover-recovery-pitch20" / "summary.json"));
  };
  const double deg = 180 / M_PI;
  for (const char* c : {"lqr", "dlqr"}) {
    const auto s = final(c);
    EXPECT_NEAR(s["final_state"][8].get<double>() * deg, 0.0, 1e-3) << c;
    EXPECT_LT(s["metrics"]["final_position_error_m"].get<double>(), 1e-4) << c;
  }
  const auto lt = final("lqr-thesis"), dt = final("dlqr-thesis");
  EXPECT_NEAR(lt["final_state"][8].get<double>() * deg, 3.58, 0.1);
  EXPECT_NEAR(dt["final_state"][8].get<double>() * deg, 3.66, 0.1);
  EXPECT_NEAR(lt["metrics"]["final_position_error_m"].get<double>(), 0.0098, 1e-3);
  EXPECT_NEAR(dt["metrics"]["final_position_error_m"].get<double>(), 0.0102, 1e-3);
}

}  // namespace
}  // namespace tiltrotor::test
