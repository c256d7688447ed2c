// SPDX-License-Identifier: GPL-3.0-or-later
// The MAT v5 writer: read back by Octave (`load`) and by SciPy (`scipy.io.loadmat`), names checked
// before anything is written, and the atomic replace of an existing file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "../cli/cli_support.hpp"
#include "../octave.hpp"
#include "tiltrotor/io/mat.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
using test::OctaveMatrix;
using test::Scratch;

/// A file with every kind of value: matrices (extreme and non-representable-in-decimal values,
/// a column vector, an empty matrix), a string, a 1×n and an n×1 cell array of strings and a nested struct.
std::vector<MatField> Sample() {
  Eigen::MatrixXd A(2, 3);
  A << 1.0 / 3, -2.5e-300, std::numbers::pi, 1e300, -7, std::numeric_limits<double>::min();
  return {{"A", A},
          {"v", Eigen::MatrixXd(Eigen::Vector3d(0.1, 0.2, 0.3))},
          {"E", Eigen::MatrixXd(0, 3)},
          {"s", std::string("rad/s^2")},
          {"names", std::vector<std::string>{"omega_l", "", "delta_r"}},
          {"col", MatCellColumn{{"lqr", "ndi"}}},
          {"st", MatStruct{{{"state", std::vector<std::string>{"x", "y"}},
                            {"inner", MatStruct{{{"T", Eigen::MatrixXd::Constant(1, 1, 0.02)}, {"label", std::string("zoh")}}}}}}}};
}

/// Run a Python script with Debian's interpreter (which has SciPy) and return its stdout.
std::string RunPython(const fs::path& dir, const std::string& script) {
  const fs::path file = dir / "read.py", out = dir / "python.out";
  std::ofstream(file) << script;
  const int status = std::system(fmt::format("/usr/bin/python3 '{}' >'{}' 2>&1", file.string(), out.string()).c_str());
  const std::string text = test::Slurp(out);
  EXPECT_EQ(status, 0) << text << "\n(SciPy comes from apt: python3-scipy, see scripts/setup.sh)";
  return text;
}

TEST(MatFile, OctaveLoadsMatricesStringsCellsAndNestedStructs) {
  const fs::path dir = Scratch(), file = dir / "sample.mat";
  WriteMatFile(file, Sample());
  ASSERT_TRUE(fs::exists(file));
  // Values are printed with %.17g, which round-trips doubles exactly, so the comparison is exact.
  const Eigen::MatrixXd got = OctaveMatrix(fmt::format(
      "load('{}'); disp_matrix([A(:); size(A)'; v(:); size(v)'; size(E)'; strcmp(s, 'rad/s^2'); ischar(s); "
      "iscellstr(names); size(names)'; strcmp(names{{1}}, 'omega_l'); isempty(names{{2}}); strcmp(names{{3}}, 'delta_r'); "
      "isstruct(st); iscellstr(st.state); strcmp(st.state{{2}}, 'y'); st.inner.T; strcmp(st.inner.label, 'zoh'); "
      "iscellstr(col); size(col)'; strcmp(col{{2}}, 'ndi')])",
      file.string()));
  const Eigen::MatrixXd A = std::get<Eigen::MatrixXd>(Sample()[0].value);
  Eigen::VectorXd expected(32);
  expected << Eigen::Map<const Eigen::VectorXd>(A.data(), 6), 2, 3,  // A, size(A)
      0.1, 0.2, 0.3, 3, 1, 0, 3,                               // v, size(v), size(E)
      1, 1, 1, 1, 3, 1, 1, 1,                                  // s, names
      1, 1, 1, 0.02, 1,                                        // st
      1, 2, 1, 1;                                              // col, a 2×1 cell
  ASSERT_EQ(got.size(), expected.size()) << got;
  for (Eigen::Index i = 0; i < expected.size(); ++i) EXPECT_EQ(got(i, 0), expected[i]) << "entry " << i;
}

TEST(MatFile, ScipyLoadmatReadsTheSameValues) {
  const fs::path dir = Scratch(), file = dir / "sample.mat";
  WriteMatFile(file, Sample());
  // Unsqueezed, as stored: every value is a 2-D array, a string a 1×n char array (SciPy gives an empty
  // one for ''), a cell an object array, a struct a 1×1 record array. repr(float) round-trips exactly.
  const std::string out = RunPython(dir, fmt::format(R"(import json, scipy.io
m = scipy.io.loadmat(r'{}')
text = lambda c: str(c[0]) if c.size else ''
st, inner = m['st'][0, 0], m['st'][0, 0]['inner'][0, 0]
print(json.dumps({{'A': m['A'].tolist(), 'v': m['v'].tolist(), 'E': list(m['E'].shape), 's': text(m['s']),
  'names': [text(c) for c in m['names'][0]], 'names_shape': list(m['names'].shape),
  'col': [text(c) for c in m['col'][:, 0]], 'col_shape': list(m['col'].shape),
  'state': [text(c) for c in st['state'][0]], 'T': inner['T'].tolist(), 'label': text(inner['label'])}}))
)",
                                                     file.string()));
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << out;
  const Eigen::MatrixXd A = std::get<Eigen::MatrixXd>(Sample()[0].value);
  ASSERT_EQ(j["A"].size(), 2u);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(j["A"][r][c].get<double>(), A(r, c)) << r << "," << c;
  EXPECT_EQ(j["v"], nlohmann::json::parse("[[0.1], [0.2], [0.3]]"));  // a 3×1 column
  EXPECT_EQ(j["E"], nlohmann::json({0, 3}));
  EXPECT_EQ(j["s"], "rad/s^2");
  EXPECT_EQ(j["names"], nlohmann::json({"omega_l", "", "delta_r"}));
  EXPECT_EQ(j["names_shape"], nlohmann::json({1, 3}));
  EXPECT_EQ(j["state"], nlohmann::json({"x", "y"}));
  EXPECT_EQ(j["col"], nlohmann::json({"lqr", "ndi"}));
  EXPECT_EQ(j["col_shape"], nlohmann::json({2, 1}));
  EXPECT_EQ(j["T"], nlohmann::json::parse("[[0.02]]"));
  EXPECT_EQ(j["label"], "zoh");
}

TEST(MatFile, InvalidNamesAreRejectedBeforeAnythingIsWritten) {
  const fs::path dir = Scratch(), file = dir / "bad.mat";
  auto message = [&](const std::vector<MatField>& vars) {
    try {
      WriteMatFile(file, vars);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no std::invalid_argument");
  };
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  EXPECT_NE(message({{"1A", one}}).find("variable name '1A' is not a MATLAB identifier"), std::string::npos);
  EXPECT_NE(message({{"f0", one}, {"f0", one}}).find("variable name 'f0' is repeated"), std::string::npos);
  EXPECT_NE(message({{"units", MatStruct{{{"in put", one}}}}}).find("field of 'units' name 'in put'"), std::string::npos);
  EXPECT_NE(message({{std::string(64, 'a'), one}}).find("is not a MATLAB identifier"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir)) << "neither the file nor a temporary may be left behind";
}

TEST(MatFile, ReplacesAnExistingFileAtomicallyAndReportsUnwritableDirectories) {
  const fs::path dir = Scratch(), file = dir / "m.mat";
  WriteMatFile(file, {{"x", Eigen::MatrixXd::Constant(1, 1, 1.0)}});
  WriteMatFile(file, {{"x", Eigen::MatrixXd::Constant(1, 1, 2.0)}, {"y", std::string("new")}});
  const Eigen::MatrixXd got = OctaveMatrix(fmt::format("load('{}'); disp_matrix([x; strcmp(y, 'new')])", file.string()));
  ASSERT_EQ(got.size(), 2);
  EXPECT_EQ(got(0, 0), 2.0);
  EXPECT_EQ(got(1, 0), 1.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "only m.mat, no temporary";
  const fs::path missing = dir / "no-such-dir" / "m.mat";
  try {
    WriteMatFile(missing, {{"x", Eigen::MatrixXd::Ones(1, 1)}});
    ADD_FAILURE() << "no exception for a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-dir"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tiltrotor
