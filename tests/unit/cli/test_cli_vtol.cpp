// SPDX-License-Identifier: GPL-3.0-or-later
// The seven-input vehicle (tt1-vtol, VTOL_SPEC §1) through the CLI: rhs, simulate, trim --mode
// airplane|min-power|corridor, linearize (JSON and MAT, read back with libmatio), analyze and
// corridor -o DIR; every output names the channels (eta_l, eta_r), and the five-input vehicle's
// outputs keep their columns.
#include <gtest/gtest.h>
#include <matio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "cli_support.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

constexpr double kDeg = std::numbers::pi / 180;
const char* const kVtol = "configs/vehicles/tt1-vtol.yaml";
const std::vector<std::string> kSeven{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r", "eta_l", "eta_r"};
// The W-6 point of VTOL_SPEC §9.
const char* const kW6State = "0,0,-100,16,0,1.2,0,0.05,0,0.1,-0.05,0.02";
const char* const kW6Input = "800,810,0,1.5,1.52,0.02,-0.01";

std::vector<double> Numbers(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

Eigen::MatrixXd FromRows(const nlohmann::json& rows) {
  const auto r = static_cast<Eigen::Index>(rows.size());
  const auto c = r ? static_cast<Eigen::Index>(rows[0].size()) : 0;
  Eigen::MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index k = 0; k < c; ++k) M(i, k) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>();
  return M;
}

TEST(VtolCli, RhsAtTheW6Point) {
  const CliResult r = Cli(fmt::format("rhs --vehicle {} --state {} --input {}", kVtol, kW6State, kW6Input));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["input_names"].get<std::vector<std::string>>(), kSeven);
  const std::vector<double> xd = Numbers(j["xdot"]);
  ASSERT_EQ(xd.size(), 12u);
  const double want[12] = {16.03997917,  0,     0.3988336041,  0.2993570015, -0.1899690192, -0.5046826233,
                           0.1010008342, -0.05, 0.02002502607, 2.711630874,  1.94212237,    -0.5952685952};
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(xd[static_cast<std::size_t>(i)], want[i], std::max(1e-9 * std::abs(want[i]), 1e-12)) << i;
  ASSERT_TRUE(j["wrenches"].contains("wing"));
  // gravity, rotor thrust, reaction, gyroscopic, body drag, wing, ground contact (zero: `rhs` has no ground)
  EXPECT_EQ(j["wrenches"].size(), 7u);
  for (const char* part : {"force_B", "moment_B"})
    for (int i = 0; i < 3; ++i) EXPECT_EQ(j["wrenches"]["ground_contact"][part][static_cast<std::size_t>(i)].get<double>(), 0.0);
  // The wing's lift at 16 m/s dominates its force; --disable wing removes it from the JSON and the RHS.
  EXPECT_LT(j["wrenches"]["wing"]["force_B"][2].get<double>(), -5);
  const CliResult off = Cli(fmt::format("rhs --vehicle {} --state {} --input {} --disable wing", kVtol, kW6State, kW6Input));
  ASSERT_EQ(off.code, 0) << off.err;
  const nlohmann::json k = nlohmann::json::parse(off.out);
  EXPECT_FALSE(k["wrenches"].contains("wing"));
  EXPECT_NEAR(k["xdot"][5].get<double>() - xd[5], -j["wrenches"]["wing"]["force_B"][2].get<double>(), 1e-9);
}

TEST(VtolCli, SimulateWritesTheElevonAndWingColumns) {
  const fs::path dir = Scratch() / "sim";
  const CliResult r = Cli(fmt::format("simulate --vehicle {} --state {} --input {} --duration 0.5 --output-rate 20 -o '{}'",
                                      kVtol, kW6State, kW6Input, dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> h = CsvHeader(dir / "trajectory.csv");
  const auto col = [&h](const std::string& name) {
    const auto it = std::find(h.begin(), h.end(), name);
    return it == h.end() ? -1 : static_cast<int>(it - h.begin());
  };
  // t, the 12 states, then the seven channels and their commands, in layout order.
  ASSERT_GE(h.size(), 27u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(h[static_cast<std::size_t>(13 + i)], kSeven[static_cast<std::size_t>(i)]);
    EXPECT_EQ(h[static_cast<std::size_t>(20 + i)], "cmd_" + kSeven[static_cast<std::size_t>(i)]);
  }
  for (const char* c : {"wing_Fx_B", "wing_Fy_B", "wing_Fz_B", "wing_Mx_B", "wing_My_B", "wing_Mz_B"})
    EXPECT_GE(col(c), 0) << c;
  const auto rows = CsvRows(dir / "trajectory.csv");
  ASSERT_EQ(rows.size(), 11u);
  // The elevons are held at their command (no step at t = 0); the wing carries most of the weight at t = 0.
  for (const auto& row : rows) {
    EXPECT_NEAR(row[static_cast<std::size_t>(col("eta_l"))], 0.02, 1e-9);
    EXPECT_NEAR(row[static_cast<std::size_t>(col("cmd_eta_r"))], -0.01, 0);
  }
  EXPECT_LT(rows[0][static_cast<std::size_t>(col("wing_Fz_B"))], -5);
  const nlohmann::json s = nlohmann::json::parse(Slurp(dir / "summary.json"));
  EXPECT_EQ(s["status"], "completed");
}

TEST(VtolCli, AMissionCutShortHasNoLanding) {
  // The calm mission's land leg runs from ≈ 119 s to ≈ 159 s: at 130 s the vehicle is still ≈ 14 m up.
  // Its final position is then over the point, which must not count as a landing (a campaign's
  // landing_error_m ≤ 0.5 m would pass it).
  const fs::path dir = Scratch() / "cut";
  const CliResult r = Cli(fmt::format("simulate configs/scenarios/vtol-mission.yaml --duration 130 -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("did not land (at the end 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the mission ends at t = 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("raise duration_s"), std::string::npos) << r.out;
  const nlohmann::json m = nlohmann::json::parse(Slurp(dir / "summary.json"))["mission"];
  EXPECT_TRUE(m["landing_error_m"].is_null()) << m.dump();
  EXPECT_TRUE(m["touchdown_speed_m_s"].is_null()) << m.dump();
}

TEST(VtolCli, AHoverOnlyMissionPrintsWhatItHas) {
  // Take-off, hover, land: no transition, no wing-borne leg, no cruise. The mission line says so,
  // instead of "transitions lose nan m (forward) and nan m (back), least stall margin nan deg".
  const fs::path dir = Scratch() / "hover-mission";
  fs::create_directories(dir);
  const fs::path file = dir / "hover-mission.yaml";
  std::ofstream(file) << "name: hover-mission\nvehicle: " << SourcePath("configs/vehicles/tt1-vtol.yaml")
                      << "\nduration_s: 40\ninitial_state: {z: -0.1}\ncontrol:\n  controller: "
                      << SourcePath("configs/controllers/lqr-corridor.yaml")
                      << "\n  reference:\n    type: mission\n    start_m: [0, 0, -0.1]\n    legs:\n"
                         "      - {type: takeoff, altitude_m: 3}\n      - {type: hover, duration_s: 2}\n"
                         "      - {type: land, altitude_m: 0.08}\n"
                         "integrator: {type: rk4, dt_s: 0.001}\noutput: {rate_hz: 20}\n"
                         "termination: {ground_altitude_m: 0}\n";
  const CliResult r = Cli(fmt::format("simulate '{}' -o '{}'", file.string(), (dir / "out").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("mission: no transitions; landed "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("stall margin"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("kJ/km"), std::string::npos) << r.out;
}

TEST(VtolCli, FiveInputOutputsKeepTheirColumns) {
  const fs::path dir = Scratch() / "sim5";
  const CliResult r = Cli(fmt::format("simulate --vehicle configs/vehicles/tt1.yaml --state 0,0,-10,0,0,0,0,0,0,0,0,0 "
                                      "--input 900,900,900,0,0 --duration 0.1 -o '{}'", dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> want{"t", "x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r",
                                "omega_l", "omega_r", "omega_b", "delta_l", "delta_r",
                                "cmd_omega_l", "cmd_omega_r", "cmd_omega_b", "cmd_delta_l", "cmd_delta_r",
                                "qw", "qx", "qy", "qz", "wind_x_N", "wind_y_N", "wind_z_N"};
  for (const char* comp : {"gravity", "rotor_thrust", "rotor_reaction", "rotor_gyroscopic", "aero_drag"})
    for (const char* q : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) want.push_back(fmt::format("{}_{}_B", comp, q));
  EXPECT_EQ(CsvHeader(dir / "trajectory.csv"), want);
  // rhs and trim of the five-input vehicle: five names, no wing.
  const CliResult rhs = Cli("rhs --vehicle configs/vehicles/tt1.yaml --state 0,0,0,0,0,0,0,0,0,0,0,0 --input 900,900,900,0,0");
  ASSERT_EQ(rhs.code, 0) << rhs.err;
  const nlohmann::json j = nlohmann::json::parse(rhs.out);
  EXPECT_EQ(j["input_names"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r"}));
  EXPECT_FALSE(j["wrenches"].contains("wing"));
  const CliResult trim = Cli("trim --vehicle configs/vehicles/tt1.yaml");
  ASSERT_EQ(trim.code, 0) << trim.err;
  const nlohmann::json t = nlohmann::json::parse(trim.out);
  EXPECT_EQ(t["input"].size(), 5u);
  EXPECT_FALSE(t.contains("alpha_deg"));  // the level trim's keys, not the forward trim's
  EXPECT_TRUE(t.contains("virtual_input_N"));
  // The forward-flight modes need a wing and elevons: bad input would be wrong, it is a vehicle error.
  const CliResult air = Cli("trim --vehicle configs/vehicles/tt1.yaml --mode airplane --airspeed 16");
  EXPECT_NE(air.code, 0);
  EXPECT_NE(air.err.find("no wing"), std::string::npos) << air.err;
}

/// The forward-trim JSON against the library's trim (the same solver, cold start: the same numbers).
void ExpectTrimJson(const nlohmann::json& j, const ForwardTrim& t, const char* mode) {
  SCOPED_TRACE(mode);
  EXPECT_EQ(j["mode"], mode);
  EXPECT_EQ(j["input_names"].get<std::vector<std::string>>(), kSeven);
  EXPECT_EQ(j["feasible"].get<bool>(), t.feasible);
  const std::vector<double> u = Numbers(j["input"]), x = Numbers(j["state"]);
  ASSERT_EQ(u.size(), 7u);
  ASSERT_EQ(x.size(), 12u);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(u[static_cast<std::size_t>(i)], t.u[i], 1e-9 * (1 + std::abs(t.u[i]))) << i;
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)], t.x[i], 1e-9 * (1 + std::abs(t.x[i]))) << i;
  EXPECT_NEAR(j["alpha_deg"].get<double>(), t.alpha / kDeg, 1e-7);
  EXPECT_NEAR(j["beta_deg"].get<double>(), t.beta / kDeg, 1e-9);
  EXPECT_NEAR(j["shaft_power_W"].get<double>(), t.shaft_power, 1e-7 * t.shaft_power);
  ASSERT_EQ(j["thrust_N"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(j["thrust_N"][i].get<double>(), t.thrust[i], 1e-7 * (1 + t.thrust[i]));
  const nlohmann::json& m = j["margins"];
  for (const std::string& n : kSeven) EXPECT_TRUE(m.contains(n)) << n;
  EXPECT_TRUE(m["eta_l"].contains("to_max_rad"));
  EXPECT_TRUE(m["omega_b"].contains("to_min_rad_s"));
  EXPECT_NEAR(m["theta_deg"].get<double>(), t.theta_margin / kDeg, 1e-7);
  EXPECT_NEAR(m["phi_deg"].get<double>(), t.phi_margin / kDeg, 1e-7);
  EXPECT_NEAR(m["stall_deg"].get<double>(), t.stall_margin / kDeg, 1e-7);
  EXPECT_NEAR(m["eta_l"]["to_max_rad"].get<double>(), 30 * kDeg - t.u[5], 1e-9);
  EXPECT_LE(j["residual"].get<double>(), 1e-9);
}

TEST(VtolCli, TrimModesJson) {
  const Model<double> model(LoadVehicle(SourcePath(kVtol)), EnvironmentParams{});
  ForwardTrimSolver solver(model);
  ForwardTrimSpec s;
  s.airspeed = 16;
  {
    const CliResult r = Cli(fmt::format("trim --vehicle {} --mode airplane --airspeed 16", kVtol));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    s.mode = ForwardTrimMode::kAirplane;
    ExpectTrimJson(j, solver.Solve(s), "airplane");
    // VTOL_SPEC §9 W-7 at 16 m/s through the CLI.
    EXPECT_NEAR(j["state"][7].get<double>() / kDeg, 4.435153008, 1e-6 * 4.435153008);
    EXPECT_NEAR(j["shaft_power_W"].get<double>(), 41.60687218, 1e-6 * 41.60687218);
    EXPECT_NEAR(j["thrust_N"][0].get<double>(), 1.088100662, 1e-6 * 1.088100662);
    EXPECT_EQ(j["solver"], "levenberg-marquardt");
    EXPECT_TRUE(j["wing_matters"].get<bool>());
  }
  {
    // min-power is the default mode of a vehicle with a wing and elevons.
    const CliResult r = Cli(fmt::format("trim --vehicle {} --airspeed 16", kVtol));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    s.mode = ForwardTrimMode::kMinPower;
    ExpectTrimJson(j, solver.Solve(s), "min-power");
    EXPECT_NEAR(j["shaft_power_W"].get<double>(), 40.76407676, 1e-6 * 40.76407676);
    EXPECT_EQ(j["solver"], "ipopt");
  }
  {
    const CliResult r = Cli(fmt::format("trim --vehicle {} --mode corridor --airspeed 12 --tilt-deg 45", kVtol));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    s.mode = ForwardTrimMode::kCorridor;
    s.airspeed = 12;
    s.collective_tilt = 45 * kDeg;
    ExpectTrimJson(j, solver.Solve(s), "corridor");
    EXPECT_EQ(j["condition"]["collective_tilt_deg"].get<double>(), 45.0);
    EXPECT_NEAR(0.5 * (j["input"][3].get<double>() + j["input"][4].get<double>()), 45 * kDeg, 1e-9);
    EXPECT_NEAR(j["input"][5].get<double>(), j["input"][6].get<double>(), 1e-9);  // no aileron
  }
  // Bad combinations are bad input (exit 2); an infeasible trim a failed run (exit 1) with the reason.
  EXPECT_EQ(Cli(fmt::format("trim --vehicle {} --mode corridor --airspeed 12", kVtol)).code, 2);
  EXPECT_EQ(Cli(fmt::format("trim --vehicle {} --mode airplane --tilt-deg 45", kVtol)).code, 2);
  EXPECT_EQ(Cli(fmt::format("trim --vehicle {} --mode airplane --airspeed -3", kVtol)).code, 2);
  // Between the stall speed (α = 12°, 10.545 m/s) and the end of the airplane trims (C_L,max): 10.5 m/s.
  const CliResult stall = Cli(fmt::format("trim --vehicle {} --mode airplane --airspeed 10.5", kVtol));
  EXPECT_EQ(stall.code, 1);
  EXPECT_NE(stall.err.find("alpha"), std::string::npos) << stall.err;
  const nlohmann::json js = nlohmann::json::parse(stall.out);
  EXPECT_FALSE(js["feasible"].get<bool>());
  EXPECT_LT(js["margins"]["stall_deg"].get<double>(), 0);
}

TEST(VtolCli, LinearizeJsonAndMatNameTheSevenChannels) {
  const fs::path dir = Scratch();
  const CliResult r = Cli(fmt::format("linearize --vehicle {} --state {} --input {}", kVtol, kW6State, kW6Input));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["input_names"].get<std::vector<std::string>>(), kSeven);
  const Eigen::MatrixXd A = FromRows(j["A"]), B = FromRows(j["B"]);
  ASSERT_EQ(A.rows(), 12);
  ASSERT_EQ(B.cols(), 7);
  // The library's numbers, exactly (JSON doubles round-trip).
  const VehicleParams v = LoadVehicle(SourcePath(kVtol));
  Vector12<double> x;
  x << 0, 0, -100, 16, 0, 1.2, 0, 0.05, 0, 0.1, -0.05, 0.02;
  InputVector<double> u(7);
  u << 800, 810, 0, 1.5, 1.52, 0.02, -0.01;
  const LinearModel lm = LinearizeEuler(Model<AutoDiff16>(v, {}), x, u);
  EXPECT_EQ(A, lm.A);
  EXPECT_EQ(B, lm.B);
  EXPECT_GT(std::abs(B(10, 5)), 1.0);  // the elevator moves q̇ at 16 m/s
  // Actuator form: 19 states, commands named cmd_*.
  const CliResult ra = Cli(fmt::format("linearize --vehicle {} --at trim --form actuator", kVtol));
  ASSERT_EQ(ra.code, 0) << ra.err;
  const nlohmann::json ja = nlohmann::json::parse(ra.out);
  EXPECT_EQ(ja["state_names"].size(), 19u);
  EXPECT_EQ(ja["state_names"][18], "eta_r");
  EXPECT_EQ(ja["input_names"][6], "cmd_eta_r");
  // MAT: the same variables, read back with libmatio.
  const fs::path mat = dir / "lin.mat";
  const CliResult rm = Cli(fmt::format("linearize --vehicle {} --state {} --input {} -o '{}'", kVtol, kW6State, kW6Input,
                                       mat.string()));
  ASSERT_EQ(rm.code, 0) << rm.err;
  mat_t* f = Mat_Open(mat.string().c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(f, nullptr);
  const auto read_matrix = [f](const char* name) -> Eigen::MatrixXd {
    matvar_t* var = Mat_VarRead(f, name);
    if (var == nullptr || var->class_type != MAT_C_DOUBLE || var->rank != 2) {
      ADD_FAILURE() << name << " is not a double matrix";
      if (var) Mat_VarFree(var);
      return {};
    }
    const auto rows = static_cast<Eigen::Index>(var->dims[0]), cols = static_cast<Eigen::Index>(var->dims[1]);
    const Eigen::MatrixXd M = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(var->data), rows, cols);
    Mat_VarFree(var);
    return M;
  };
  EXPECT_EQ(read_matrix("A"), lm.A);
  EXPECT_EQ(read_matrix("B"), lm.B);
  const Eigen::MatrixXd u0 = read_matrix("u0");
  ASSERT_EQ(u0.size(), 7);
  EXPECT_EQ(u0(6), -0.01);
  matvar_t* names = Mat_VarRead(f, "input_names");
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->class_type, MAT_C_CELL);
  ASSERT_EQ(names->dims[0] * names->dims[1], 7u);
  std::vector<std::string> got;
  for (std::size_t i = 0; i < 7; ++i) {
    matvar_t* cell = Mat_VarGetCell(names, static_cast<int>(i));
    ASSERT_NE(cell, nullptr);
    ASSERT_EQ(cell->class_type, MAT_C_CHAR);
    const std::size_t n = cell->dims[0] * cell->dims[1];
    std::string s;
    if (cell->data_type == MAT_T_UINT8 || cell->data_type == MAT_T_UTF8) s.assign(static_cast<const char*>(cell->data), n);
    else
      for (std::size_t k = 0; k < n; ++k) s += static_cast<char>(static_cast<const std::uint16_t*>(cell->data)[k]);
    got.push_back(s);
  }
  Mat_VarFree(names);
  Mat_Close(f);
  EXPECT_EQ(got, kSeven);
}

TEST(VtolCli, AnalyzeTheHoverTrimWithSevenInputs) {
  const CliResult r = Cli(fmt::format("analyze --vehicle {}", kVtol));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["inputs"].get<std::vector<std::string>>(), kSeven);
  EXPECT_EQ(j["input"].size(), 7u);
  EXPECT_TRUE(j["equilibrium"].get<bool>());
  // W-8's hover trim.
  EXPECT_NEAR(j["input"][0].get<double>(), 951.7394625, 1e-6 * 951.7394625);
  EXPECT_EQ(j["input"][5].get<double>(), 0.0);
  // The elevons do nothing in hover (no slipstream, VTOL_SPEC §3): without them the analysis is the same.
  const CliResult five = Cli(fmt::format("analyze --vehicle {} --inputs omega_l,omega_r,omega_b,delta_l,delta_r", kVtol));
  ASSERT_EQ(five.code, 0) << five.err;
  const nlohmann::json k = nlohmann::json::parse(five.out);
  EXPECT_EQ(k["inputs"].size(), 5u);
  const CliResult bad = Cli(fmt::format("analyze --vehicle {} --inputs eta_x", kVtol));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("eta_l"), std::string::npos) << bad.err;
}

/// A closed-loop hover scenario of tt1-vtol (roll 30° at 30 m), written into `dir`.
fs::path VtolHoverScenario(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path f = dir / "vtol-roll30.yaml";
  std::ofstream(f) << "name: vtol-roll30\nvehicle: " << TILTROTOR_SOURCE_DIR << "/" << kVtol << "\n"
                   << "duration_s: 6\ninitial_state: {z: -30, phi_deg: 30}\n"
                   << "control:\n  controller: " << TILTROTOR_SOURCE_DIR << "/configs/controllers/lqr.yaml\n"
                   << "  reference: {type: setpoint, position_m: [0, 0, -30]}\n"
                   << "integrator: {type: rk4, dt_s: 0.001}\noutput: {rate_hz: 50}\n"
                   << "termination: {ground_altitude_m: 0}\n";
  return f;
}

TEST(VtolCli, EvaluateRunsAndSweepWithSevenInputs) {
  // The hover controllers fly the seven-input vehicle: the elevons do nothing in hover (their
  // columns of B are zero), so LQR gives them no gain, and pole placement places in B's column space.
  const fs::path d = Scratch() / "evaluate7";
  const fs::path scenario = VtolHoverScenario(d / "scenarios");
  const CliResult ev = Cli(fmt::format("evaluate --scenarios-dir '{}' --controllers lqr,place,ndi,pid --runs -q -o '{}'",
                                       (d / "scenarios").string(), (d / "ev").string()));
  ASSERT_EQ(ev.code, 0) << ev.err;
  const std::string table = Slurp(d / "ev" / "evaluation.csv");
  for (const char* c : {"lqr", "place", "ndi", "pid"}) {
    EXPECT_NE(table.find(fmt::format("\n{},vtol-roll30,true,", c)), std::string::npos) << c << " not stable:\n" << table;
    const fs::path run = d / "ev" / "runs" / c / "vtol-roll30" / "trajectory.csv";
    const std::vector<std::string> h = CsvHeader(run);
    for (const std::string& name : {std::string("eta_l"), std::string("cmd_eta_r")})
      EXPECT_NE(std::find(h.begin(), h.end(), name), h.end()) << c << ": " << name;
    if (std::string(c) == "lqr" || std::string(c) == "place") {
      const auto eta = static_cast<std::size_t>(std::find(h.begin(), h.end(), "cmd_eta_l") - h.begin());
      for (const auto& row : CsvRows(run)) EXPECT_EQ(row[eta], 0.0) << c;
    }
  }
  // A campaign on it: thrust-law and CoM perturbations of a propeller vehicle with a wing.
  const fs::path campaign = d / "c.yaml";
  std::ofstream(campaign) << "name: vtol\nbase: " << scenario.string() << "\nruns: 4\nseed: 3\n"
                          << "parameters:\n  vehicle.kT_scale: {dist: uniform, low: 0.95, high: 1.05}\n"
                          << "  vehicle.com_offset_m.x: {dist: uniform, low: -0.005, high: 0.005}\n"
                          << "metrics: [stable, max_position_error_m]\npass:\n  stable: true\n";
  const CliResult sw = Cli(fmt::format("sweep '{}' -o '{}' -q", campaign.string(), (d / "sweep").string()));
  ASSERT_EQ(sw.code, 0) << sw.err;
  const std::string runs = Slurp(d / "sweep" / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 5) << runs;  // header + 4 runs
  EXPECT_EQ(runs.find(",false"), std::string::npos) << runs;
}

/// corridor.csv: airspeed, tilt, solved, feasible (the numeric prefix of each row; the last column is text).
std::vector<std::array<double, 4>> CorridorCsv(const fs::path& csv, std::string* header) {
  std::ifstream in(csv);
  std::getline(in, *header);
  std::vector<std::array<double, 4>> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    std::array<double, 4> r{};
    std::string item;
    for (double& v : r) {
      std::getline(ss, item, ',');
      v = std::stod(item);
    }
    rows.push_back(r);
  }
  return rows;
}

TEST(VtolCli, CorridorWritesJsonAndCsv) {
  const fs::path dir = Scratch() / "corridor";
  const CliResult r = Cli(fmt::format("corridor --vehicle {} --airspeeds 0,8,16 --tilts 0:2:94 -o '{}'", kVtol, dir.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "corridor.json"));
  ASSERT_TRUE(fs::exists(dir / "corridor.csv"));
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "corridor.json"));
  EXPECT_EQ(j["vehicle"], "TT-1 VTOL");
  ASSERT_EQ(j["speeds"].size(), 3u);
  EXPECT_EQ(Numbers(j["airspeeds_m_s"]), (std::vector<double>{0, 8, 16}));
  EXPECT_EQ(j["tilts_deg"].size(), 48u);
  // The rows of W-9 on this coarser grid: 0 m/s 0–40, 8 m/s 0–40, 16 m/s 6–94 (±1° for the spec's
  // tolerance, +1° more for the 2° grid).
  const double lo[3] = {0, 0, 6}, hi[3] = {40, 40, 94};
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& s = j["speeds"][i];
    ASSERT_EQ(s["feasible_tilt_intervals_deg"].size(), 1u) << i;
    EXPECT_NEAR(s["feasible_tilt_intervals_deg"][0][0].get<double>(), lo[i], 2.0) << i;
    EXPECT_NEAR(s["feasible_tilt_intervals_deg"][0][1].get<double>(), hi[i], 2.0) << i;
    ASSERT_FALSE(s["min_power"].is_null()) << i;
    EXPECT_TRUE(s["min_power"]["input"].contains("eta_l_deg"));
    EXPECT_TRUE(s["min_power"]["input"].contains("omega_b_rad_s"));
  }
  EXPECT_NEAR(j["speeds"][2]["min_power"]["shaft_power_W"].get<double>(), 40.76407676, 1e-6 * 40.76407676);
  EXPECT_NEAR(j["speeds"][2]["min_power"]["collective_tilt_deg"].get<double>(), 70.21, 0.05);
  EXPECT_NEAR(j["rules"]["theta_max_deg"].get<double>(), 30.0, 1e-12);
  std::string header;
  const auto rows = CorridorCsv(dir / "corridor.csv", &header);
  EXPECT_EQ(header, "airspeed_m_s,tilt_deg,solved,feasible,theta_deg,alpha_deg,shaft_power_W,limit,reason");
  ASSERT_EQ(rows.size(), 3u * 48u);
  int feasible16 = 0;
  for (const auto& row : rows) {
    EXPECT_TRUE(row[0] == 0 || row[0] == 8 || row[0] == 16);
    if (row[0] == 16 && row[3] == 1) ++feasible16;
  }
  // 16 m/s: the interval's grid points, counted again from the CSV.
  const double a = j["speeds"][2]["feasible_tilt_intervals_deg"][0][0].get<double>();
  const double b = j["speeds"][2]["feasible_tilt_intervals_deg"][0][1].get<double>();
  EXPECT_EQ(feasible16, static_cast<int>(std::lround((b - a) / 2)) + 1);
  EXPECT_NE(r.out.find("stall speed"), std::string::npos) << r.out;
  // A vehicle without a wing has no corridor (a parameter error, not a crash).
  const CliResult no_wing = Cli(fmt::format("corridor --vehicle configs/vehicles/tt1.yaml -o '{}'", (dir / "x").string()));
  EXPECT_NE(no_wing.code, 0);
  EXPECT_FALSE(fs::exists(dir / "x" / "corridor.json"));
}

}  // namespace
}  // namespace tiltrotor
