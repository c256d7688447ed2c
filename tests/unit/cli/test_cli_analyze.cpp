// SPDX-License-Identifier: GPL-3.0-or-later
// Contract tests of `tiltrotor analyze`: the JSON keys and values against the library, the text
// table, the point selection and the exit codes of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_support.hpp"
#include "cli_support.hpp"
#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

const std::string kVehicle = "--vehicle configs/vehicles/spec-example.yaml";

/// The library's analysis of the spec-example vehicle as the CLI loads it (aero block on) at (x, u).
StructuralAnalysis LibraryAnalysis(const Vector12<double>& x, const Vector5d& u) {
  const Linearization lin = Linearize(Model<AutoDiff16>(LoadVehicle(SourcePath("configs/vehicles/spec-example.yaml")), {}), x, u);
  return AnalyzeStructure(lin.A, lin.B);
}

TEST(CliAnalyze, HoverTrimJsonMatchesTheLibrary) {
  const CliResult r = Cli("analyze " + kVehicle);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"controllable_dim", "uncontrollable_modes", "observable_dim", "kalman_rank", "eigenvalues",
                          "modes", "kalman_tolerance", "staircase_tolerance", "pbh_tolerance", "f0", "equilibrium",
                          "gramian_condition", "notes"})
    EXPECT_TRUE(j.contains(key)) << key;
  const Model<double> m(LoadVehicle(SourcePath("configs/vehicles/spec-example.yaml")), {});
  const HoverTrim trim = SolveHoverTrim(m);
  const StructuralAnalysis s = LibraryAnalysis(trim.x, trim.u);
  EXPECT_EQ(j["point"], "trim");
  EXPECT_EQ(j["equilibrium"], true);
  EXPECT_EQ(j["controllable_dim"], 12);
  EXPECT_EQ(j["controllable_dim"], s.controllability.dim);
  EXPECT_EQ(j["observable_dim"], 12);
  EXPECT_EQ(j["kalman_rank"], s.kalman.rank);
  EXPECT_EQ(j["kalman_tolerance"].get<double>(), s.kalman.tolerance);
  EXPECT_TRUE(j["uncontrollable_modes"].empty());
  ASSERT_EQ(j["eigenvalues"].size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {  // same computation, printed with full precision
    EXPECT_EQ(j["eigenvalues"][i][0].get<double>(), s.modal.eigenvalues[i].real());
    EXPECT_EQ(j["eigenvalues"][i][1].get<double>(), s.modal.eigenvalues[i].imag());
  }
  ASSERT_EQ(j["modes"].size(), s.modal.modes.size());
  const nlohmann::json& gyro = j["modes"][1];
  EXPECT_EQ(gyro["kind"], "oscillatory");
  EXPECT_EQ(gyro["natural_frequency_rad_s"].get<double>(), s.modal.modes[1].natural_frequency);
  EXPECT_EQ(gyro["dominant_states"].size(), 2u);
  double total = 0;
  for (const auto& [name, p] : gyro["participation"].items()) total += p.get<double>();
  EXPECT_NEAR(total, 1.0, 1e-14);
  EXPECT_TRUE(j["modes"][0]["damping_ratio"].is_null());  // λ = 0: ζ undefined
  EXPECT_TRUE(j["gramian_condition"].is_null());          // not Hurwitz
}

TEST(CliAnalyze, StoppedRotorsAreNotAnEquilibriumAndUncontrollable) {
  const CliResult r = Cli("analyze " + kVehicle + " --state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["point"], "state");
  EXPECT_EQ(j["equilibrium"], false);  // free fall: ẇ = g
  EXPECT_NEAR(j["f0_inf_norm"].get<double>(), 9.80665, 1e-12);
  EXPECT_NE(j["description"].get<std::string>().find("not an equilibrium"), std::string::npos);
  EXPECT_EQ(j["controllable_dim"], 0);
  EXPECT_EQ(j["uncontrollable_modes"].size(), 12u);
  EXPECT_EQ(j["kalman_rank"], 0);
}

TEST(CliAnalyze, TextTableAndOutputFile) {
  const fs::path out = Scratch() / "hover.txt";
  const CliResult r = Cli("analyze " + kVehicle + " --at trim --yaw-deg 30 --outputs x,y,z,psi --format text -o '" +
                          out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string t = Slurp(out);
  EXPECT_NE(t.find("hover trim at yaw 30 deg: equilibrium"), std::string::npos) << t;
  EXPECT_NE(t.find("mode  kind         eigenvalue [1/s]"), std::string::npos) << t;
  EXPECT_NE(t.find("dominant states"), std::string::npos);
  EXPECT_NE(t.find("staircase dim 12/12"), std::string::npos);
  EXPECT_NE(t.find("outputs 4"), std::string::npos);
  EXPECT_NE(t.find("oscillatory"), std::string::npos);
  for (const auto& e : fs::directory_iterator(out.parent_path()))  // written atomically: no temporary left
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(CliAnalyze, InputSubsetAnalyzesThoseColumnsOfB) {
  // Thesis [104]–[106]: the tilts frozen, only the three rotor speeds as inputs. The library's
  // analysis of (A, B(:, 0:2)) is the oracle (test_controllability.cpp checks it against Octave).
  const CliResult r = Cli("analyze " + kVehicle + " --inputs omega_l,omega_r,omega_b");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["inputs"], nlohmann::json({"omega_l", "omega_r", "omega_b"}));
  EXPECT_EQ(j["kinematic_rows"], "kept");
  const HoverTrim trim = SolveHoverTrim(Model<double>(LoadVehicle(SourcePath("configs/vehicles/spec-example.yaml")), {}));
  const Linearization lin =
      Linearize(Model<AutoDiff16>(LoadVehicle(SourcePath("configs/vehicles/spec-example.yaml")), {}), trim.x, trim.u);
  const StructuralAnalysis s = AnalyzeStructure(lin.A, lin.B.leftCols(3));
  EXPECT_EQ(j["kalman_rank"], 11);
  EXPECT_EQ(j["kalman_rank"], s.kalman.rank);
  EXPECT_EQ(j["controllable_dim"], s.controllability.dim);  // 12: the borderline case of docs/analyze.md
  EXPECT_EQ(j["staircase_margin"].get<double>(), s.controllability.margin);
  EXPECT_EQ(j["notes"].size(), 2u);
  EXPECT_NE(j["description"].get<std::string>().find("inputs omega_l,omega_r,omega_b only"), std::string::npos);
  // Another order selects the columns in that order: the same subspace, so the same Kalman rank.
  const CliResult tilts = Cli("analyze " + kVehicle + " --inputs delta_r,delta_l --format text");
  ASSERT_EQ(tilts.code, 0) << tilts.err;
  EXPECT_NE(tilts.out.find("states 12, inputs 2, outputs 12"), std::string::npos) << tilts.out;
}

TEST(CliAnalyze, NoKinematicsZeroesTheKinematicRowsOfA) {
  // Thesis [95]: Ṗ and Φ̇ integrated outside f. Only range B (rank 5) is reachable (MODEL_SPEC §6).
  const CliResult r = Cli("analyze " + kVehicle + " --no-kinematics");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kinematic_rows"], "zeroed");
  EXPECT_EQ(j["controllable_dim"], 5);
  EXPECT_EQ(j["kalman_rank"], 5);
  EXPECT_EQ(j["uncontrollable_modes"].size(), 7u);
  EXPECT_EQ(j["equilibrium"], true);  // the point is the trim; only the analysed pair changes
  EXPECT_NE(j["description"].get<std::string>().find("kinematic rows of A zeroed"), std::string::npos);
}

TEST(CliAnalyze, BadInputExitsWithTwo) {
  const CliResult short_state = Cli("analyze " + kVehicle + " --state=0,0,0 --input=0,0,0,0,0");
  EXPECT_EQ(short_state.code, 2);
  EXPECT_NE(short_state.err.find("--state: expected 12 comma-separated numbers, got 3"), std::string::npos)
      << short_state.err;
  EXPECT_EQ(Cli("analyze " + kVehicle + " --state=0,0,0,0,0,0,0,0,0,0,0,0").code, 2);  // no --input
  EXPECT_EQ(Cli("analyze " + kVehicle + " --at trim --state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0").code, 2);
  const CliResult bad_output = Cli("analyze " + kVehicle + " --outputs x,height");
  EXPECT_EQ(bad_output.code, 2);
  EXPECT_NE(bad_output.err.find("'height' is not a state name"), std::string::npos) << bad_output.err;
  const CliResult bad_input = Cli("analyze " + kVehicle + " --inputs omega_l,tilt");
  EXPECT_EQ(bad_input.code, 2);
  EXPECT_NE(bad_input.err.find("--inputs: 'tilt' is not an input name"), std::string::npos) << bad_input.err;
  EXPECT_EQ(Cli("analyze " + kVehicle + " --inputs omega_l,omega_l").code, 2);
  EXPECT_EQ(Cli("analyze " + kVehicle + " --format yaml").code, 2);
  EXPECT_EQ(Cli("analyze --vehicle no/such/vehicle.yaml").code, 2);
}

}  // namespace
}  // namespace tiltrotor
