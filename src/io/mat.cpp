// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/mat.hpp"

#include "tiltrotor/io/output.hpp"

#include <fmt/format.h>
#include <matio.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <stdexcept>

namespace tiltrotor {
namespace {

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using VarPtr = std::unique_ptr<matvar_t, VarDeleter>;

/// MATLAB identifier: a letter, then letters, digits or '_', at most 63 characters (namelengthmax).
bool IsMatlabName(const std::string& s) {
  auto alnum = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  return !s.empty() && s.size() <= 63 && std::isalpha(static_cast<unsigned char>(s[0])) &&
         std::all_of(s.begin(), s.end(), alnum);
}

/// Check names recursively (before the file is touched). `where` is "variable" or "field of 'x'".
void CheckNames(const std::vector<MatField>& fields, const std::string& where) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& name = fields[i].name;
    if (!IsMatlabName(name))
      throw std::invalid_argument(fmt::format(
          "WriteMatFile: {} name '{}' is not a MATLAB identifier (a letter, then up to 62 letters, digits or '_')",
          where, name));
    for (std::size_t j = 0; j < i; ++j)
      if (fields[j].name == name) throw std::invalid_argument(fmt::format("WriteMatFile: {} name '{}' is repeated", where, name));
    if (const auto* s = std::get_if<MatStruct>(&fields[i].value)) CheckNames(s->fields, fmt::format("field of '{}'", name));
  }
}

VarPtr Checked(matvar_t* v, const std::string& name) {
  if (!v) throw std::runtime_error(fmt::format("WriteMatFile: libmatio could not create variable '{}'", name));
  return VarPtr(v);
}

VarPtr MakeString(const char* name, const std::string& s) {
  std::size_t dims[2] = {1, s.size()};
  return Checked(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s.data()), 0),
                 name ? name : s);
}

VarPtr MakeVar(const std::string& name, const MatValue& value);

struct Maker {
  const std::string& name;
  VarPtr operator()(const Eigen::MatrixXd& M) const {
    std::size_t dims[2] = {static_cast<std::size_t>(M.rows()), static_cast<std::size_t>(M.cols())};
    // Eigen is column-major, like the MAT format; libmatio copies the data (opt = 0).
    return Checked(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(M.data()), 0),
                   name);
  }
  VarPtr operator()(const std::string& s) const { return MakeString(name.c_str(), s); }
  VarPtr operator()(const std::vector<std::string>& cells) const { return Cells(cells, {1, cells.size()}); }
  VarPtr operator()(const MatCellColumn& column) const { return Cells(column.cells, {column.cells.size(), 1}); }
  /// A cell array of char row vectors, 1×n or n×1 (one dimension is cells.size()).
  VarPtr Cells(const std::vector<std::string>& cells, std::array<std::size_t, 2> dims) const {
    std::vector<matvar_t*> elems(cells.size(), nullptr);
    VarPtr cell = Checked(Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims.data(), elems.data(), 0), name);
    for (std::size_t i = 0; i < cells.size(); ++i)
      Mat_VarSetCell(cell.get(), static_cast<int>(i), MakeString(nullptr, cells[i]).release());  // the cell owns it
    return cell;
  }
  VarPtr operator()(const MatStruct& st) const {
    std::vector<const char*> names;
    for (const MatField& f : st.fields) names.push_back(f.name.c_str());
    names.push_back(nullptr);
    const std::size_t dims[2] = {1, 1};
    VarPtr var = Checked(Mat_VarCreateStruct2(name.c_str(), 2, dims, names.data()), name);
    for (const MatField& f : st.fields)
      Mat_VarSetStructFieldByName(var.get(), f.name.c_str(), 0, MakeVar(f.name, f.value).release());  // owned
    return var;
  }
};

VarPtr MakeVar(const std::string& name, const MatValue& value) { return std::visit(Maker{name}, value); }

}  // namespace

std::string MatHeaderText() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    const std::string_view s(epoch);
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty() || v < 0)
      throw std::invalid_argument(fmt::format("SOURCE_DATE_EPOCH '{}' is not a whole number of seconds since "
                                              "1970-01-01 00:00 UTC: set it to one (e.g. $(git log -1 --format=%ct)) "
                                              "or unset it",
                                              s));
    t = static_cast<std::time_t>(v);
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  char when[64];
  std::strftime(when, sizeof when, "%a %b %d %H:%M:%S %Y UTC", &utc);
  return fmt::format("MATLAB 5.0 MAT-file, Created by: tiltrotor with libmatio {} on {}", MATIO_VERSION_STR, when);
}

void WriteMatFile(const std::filesystem::path& file, const std::vector<MatField>& variables) {
  CheckNames(variables, "variable");
  const std::string header = MatHeaderText();
  WritePathAtomic(file, [&](const std::filesystem::path& tmp) {
    mat_t* mat = Mat_CreateVer(tmp.c_str(), header.c_str(), MAT_FT_MAT5);
    if (!mat) throw std::runtime_error(fmt::format("cannot create MAT-file '{}'", tmp.string()));
    try {
      for (const MatField& v : variables) {
        const VarPtr var = MakeVar(v.name, v.value);
        if (Mat_VarWrite(mat, var.get(), MAT_COMPRESSION_NONE) != 0)
          throw std::runtime_error(fmt::format("writing variable '{}' to '{}' failed", v.name, tmp.string()));
      }
    } catch (...) {
      Mat_Close(mat);
      throw;
    }
    if (Mat_Close(mat) != 0) throw std::runtime_error(fmt::format("closing MAT-file '{}' failed", tmp.string()));
  });
}

}  // namespace tiltrotor
