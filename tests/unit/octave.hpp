// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Octave (with the control package) as an independent oracle in tests:
//   const Eigen::MatrixXd K = test::OctaveMatrix("pkg load control; A = ...; disp_matrix(lqr(A,B,Q,R))");
// The script must print exactly one matrix with the `disp_matrix` helper defined below.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tiltrotor::test {

/// An Octave literal of a matrix, full precision: [a b; c d].
inline std::string OctaveLiteral(const Eigen::MatrixXd& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += fmt::format("{:.17g}{}", M(i, j), j + 1 < M.cols() ? " " : "");
    if (i + 1 < M.rows()) s += "; ";
  }
  return s + "]";
}

/// Run an Octave script (octave-cli -q --no-history --no-init-file, OpenBLAS on one thread) and
/// parse the matrix it prints with disp_matrix(M): a "rows cols" line, then the entries row by row.
inline Eigen::MatrixXd OctaveMatrix(const std::string& script) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tiltrotor-octave";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / fmt::format("script-{}-{}.m", ::getpid(), std::rand());
  std::ofstream(file) << "function disp_matrix(M)\n  printf('%d %d\\n', rows(M), columns(M));\n"
                         "  printf('%.17g\\n', M.');\nend\n"
                      << script << "\n";
  const std::string cmd =
      fmt::format("OPENBLAS_NUM_THREADS=1 octave-cli -q --no-history --no-init-file '{}' 2>&1", file.string());
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  std::filesystem::remove(file);
  std::istringstream in(out);
  long rows = -1, cols = -1;
  std::string line;
  while (std::getline(in, line)) {  // skip warnings until the "rows cols" line
    std::istringstream ls(line);
    if (ls >> rows >> cols && ls.eof()) break;
    rows = cols = -1;
  }
  if (rows < 0) {
    ADD_FAILURE() << "Octave printed no matrix:\n" << out;
    return {};
  }
  Eigen::MatrixXd M(rows, cols);
  for (long i = 0; i < rows; ++i)
    for (long j = 0; j < cols; ++j) {
      std::string v;
      in >> v;
      M(i, j) = v == "NaN" ? std::nan("") : v == "Inf" ? INFINITY : v == "-Inf" ? -INFINITY : std::stod(v);
    }
  return M;
}

}  // namespace tiltrotor::test
