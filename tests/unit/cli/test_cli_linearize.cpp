// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor linearize`: the JSON contract, the same numbers as the library, the MAT-file read
// back by Octave, the actuator form with named outputs, and bad input (exit 2, no file).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../octave.hpp"
#include "../test_support.hpp"
#include "cli_support.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

const char* kVehicle = "configs/vehicles/spec-example.yaml";

Eigen::MatrixXd FromRows(const nlohmann::json& rows, Eigen::Index cols) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), cols);
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    EXPECT_EQ(rows[static_cast<std::size_t>(i)].size(), static_cast<std::size_t>(cols));
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  }
  return M;
}

Eigen::VectorXd FromArray(const nlohmann::json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = a[static_cast<std::size_t>(i)].get<double>();
  return v;
}

TEST(CliLinearize, TrimJsonHasNamedMatricesEqualToTheLibrary) {
  const fs::path out = Scratch() / "lin.json";
  const CliResult r = Cli(fmt::format("linearize --vehicle {} --at trim -o '{}'", kVehicle, out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(Slurp(out));
  for (const char* key : {"A", "B", "C", "D", "f0", "x0", "u0", "y0", "state_names", "input_names", "output_names", "units"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["form"], "euler");
  EXPECT_EQ(j["point"], "trim");
  EXPECT_EQ(j["state_names"], nlohmann::json(std::vector<std::string>(StateNames().begin(), StateNames().end())));
  EXPECT_EQ(j["input_names"], nlohmann::json(std::vector<std::string>{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r"}));
  EXPECT_EQ(j["output_names"], j["state_names"]);
  EXPECT_EQ(j["units"]["input"], nlohmann::json({"rad/s", "rad/s", "rad/s", "rad", "rad"}));
  EXPECT_EQ(j["units"]["state"][11], "rad/s");
  // The file's vehicle (aero on) at its hover trim, as the library computes it: JSON doubles
  // round-trip exactly, so the numbers must be identical.
  const VehicleParams v = LoadVehicle(SourcePath(kVehicle));
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, {}));
  const LinearModel lm = LinearizeEuler(Model<AutoDiff16>(v, {}), trim.x, trim.u);
  EXPECT_EQ(FromRows(j["A"], 12), lm.A);
  EXPECT_EQ(FromRows(j["B"], 5), lm.B);
  EXPECT_EQ(FromRows(j["C"], 12), Eigen::MatrixXd::Identity(12, 12));
  EXPECT_EQ(FromRows(j["D"], 5), Eigen::MatrixXd::Zero(12, 5));
  EXPECT_EQ(FromArray(j["f0"]), lm.f0);
  EXPECT_LE(lm.f0.lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(FromArray(j["u0"]), Eigen::VectorXd(trim.u));
  EXPECT_EQ(FromArray(j["x0"]), Eigen::VectorXd(trim.x));
}

TEST(CliLinearize, MatFileHoldsTheSameVariablesAsTheJson) {
  const fs::path dir = Scratch(), json = dir / "lin.json", mat = dir / "lin.mat";
  const std::string args = fmt::format("linearize --vehicle {} --form actuator --outputs state,altitude,specific_force_B", kVehicle);
  ASSERT_EQ(Cli(fmt::format("{} -o '{}'", args, json.string())).code, 0);
  const CliResult r = Cli(fmt::format("{} -o '{}'", args, mat.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(json));
  // Octave prints every matrix with %.17g (exact), then checks the names, units and sizes.
  const Eigen::MatrixXd M = OctaveMatrix(fmt::format(
      "load('{}'); disp_matrix([A(:); B(:); C(:); D(:); f0; x0; u0; y0; size(A)'; size(B)'; size(C)'; size(D)'; "
      "iscellstr(state_names); numel(state_names); strcmp(state_names{{13}}, 'omega_l'); "
      "strcmp(input_names{{1}}, 'cmd_omega_l'); numel(output_names); strcmp(output_names{{18}}, 'h'); "
      "strcmp(output_names{{21}}, 'specific_force_z_B'); strcmp(units.output{{21}}, 'm/s^2'); "
      "strcmp(units.state{{17}}, 'rad'); strcmp(form, 'actuator'); strcmp(point, 'trim')])",
      mat.string()));
  const Eigen::MatrixXd A = FromRows(j["A"], 17), B = FromRows(j["B"], 5), C = FromRows(j["C"], 17), D = FromRows(j["D"], 5);
  ASSERT_EQ(C.rows(), 21);
  const Eigen::VectorXd f0 = FromArray(j["f0"]), x0 = FromArray(j["x0"]), u0 = FromArray(j["u0"]), y0 = FromArray(j["y0"]);
  const Eigen::Index numbers = A.size() + B.size() + C.size() + D.size() + f0.size() + x0.size() + u0.size() + y0.size();
  Eigen::VectorXd expected(numbers + 8 + 11);
  expected << A.reshaped(), B.reshaped(), C.reshaped(), D.reshaped(), f0, x0, u0, y0,  // column-major, as A(:)
      17, 17, 17, 5, 21, 17, 21, 5,                                                   // sizes
      1, 17, 1, 1, 21, 1, 1, 1, 1, 1, 1;                                              // names, units, form, point
  ASSERT_EQ(M.size(), expected.size()) << "Octave printed " << M.size() << " values";
  EXPECT_EQ(Eigen::VectorXd(M.col(0).head(numbers)), Eigen::VectorXd(expected.head(numbers))) << "matrices";
  EXPECT_EQ(Eigen::VectorXd(M.col(0).tail(19)), Eigen::VectorXd(expected.tail(19))) << "sizes, names and units";
}

TEST(CliLinearize, GivenPointWithWindReportsTheAffineTerm) {
  const std::string x = "1,2,-30,3,0.5,-0.2,0.1,-0.05,0.3,0.2,-0.1,0.05", u = "700,750,600,0.2,0.1", w = "2,-1,0.5";
  const CliResult r = Cli(fmt::format("linearize --vehicle {} --state {} --input {} --wind {} --outputs airspeed_B,rates",
                                      kVehicle, x, u, w));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // no -o: JSON on stdout
  EXPECT_EQ(j["point"], "given");
  const VehicleParams v = LoadVehicle(SourcePath(kVehicle));
  const Vector12<double> x0 = (Vector12<double>() << 1, 2, -30, 3, 0.5, -0.2, 0.1, -0.05, 0.3, 0.2, -0.1, 0.05).finished();
  const Vector5d u0(700, 750, 600, 0.2, 0.1);
  const Eigen::Vector3d wind(2, -1, 0.5);
  const LinearModel lm = LinearizeEuler(Model<AutoDiff16>(v, {}), x0, u0, {"airspeed_B", "rates"}, wind);
  EXPECT_EQ(FromArray(j["f0"]), lm.f0);
  EXPECT_EQ(FromRows(j["A"], 12), lm.A);
  EXPECT_EQ(FromRows(j["C"], 12), lm.C);
  // f0 is the model's derivative at the point (not an equilibrium): the double model's value, up to
  // the last bits (the AD scalar's value part may round differently, e.g. by fused multiply-adds).
  const Vector12<double> f = Model<double>(v, {}).EulerDerivative(x0, u0, Vector5d::Zero(), wind);
  EXPECT_LE((lm.f0 - f).lpNorm<Eigen::Infinity>(), 1e-14 * f.lpNorm<Eigen::Infinity>());
  EXPECT_GT(f.lpNorm<Eigen::Infinity>(), 1.0);
  EXPECT_EQ(FromArray(j["y0"]), lm.y0);
  EXPECT_EQ(j["output_names"], nlohmann::json({"v_WB_x_B", "v_WB_y_B", "v_WB_z_B", "p", "q", "r"}));
}

TEST(CliLinearize, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = Scratch();
  const std::string pt = "--state 0,0,0,0,0,0,0,0,0,0,0,0 --input 700,700,600,0,0";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--outputs state,airspeed", "unknown output set 'airspeed'"},
      {"--at trim " + pt, "either --at trim or --state/--input"},
      {"--state 0,0,0,0,0,0,0,0,0,0,0,0", "--state and --input must be given together"},
      {"--state 0,0,0,0,0,0,0,0,0,0,0 --input 700,700,600,0,0", "--state: expected 12"},
      {"--wind 1,0,0", "--wind needs --state/--input"},
      {"--form quaternion", "--form"},
      {"--at hover", "--at"},
      {"--form actuator --state 0,0,0,0,0,0,0,0,0,0,0,0 --input 1600,700,600,0,0", "outside the actuator range"},
      {"--state 0,0,0,0,0,0,0,1.5707963267948966,0,0,0,0 --input 700,700,600,0,0", "singular"},
  };
  for (const auto& [args, msg] : cases) {
    const fs::path out = dir / "lin.json";
    const CliResult r = Cli(fmt::format("linearize --vehicle {} {} -o '{}'", kVehicle, args, out.string()));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(msg), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const CliResult ext = Cli(fmt::format("linearize --vehicle {} -o '{}'", kVehicle, (dir / "lin.csv").string()));
  EXPECT_EQ(ext.code, 2);
  EXPECT_NE(ext.err.find("must end in .json or .mat"), std::string::npos) << ext.err;
  EXPECT_EQ(Cli(fmt::format("linearize --vehicle no-such.yaml -o '{}'", (dir / "x.json").string())).code, 2);
  EXPECT_TRUE(fs::is_empty(dir)) << "no file and no temporary may be left behind";
}

}  // namespace
}  // namespace tiltrotor
