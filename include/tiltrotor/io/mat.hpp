// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A small MAT-file (level 5, uncompressed) writer on libmatio, for MATLAB, Octave
/// (`load FILE.mat`) and SciPy (`scipy.io.loadmat`). Values are real double matrices, char
/// strings, 1×n and n×1 cell arrays of strings and (nested) 1×1 structs. Files are written atomically:
/// to a temporary file in the same directory, renamed into place when complete (as WriteFileAtomic).
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace tiltrotor {

struct MatField;

/// A 1×1 MATLAB struct: named fields, written in this order.
struct MatStruct {
  std::vector<MatField> fields;
};

/// An n×1 cell array of char row vectors: a table's text column, beside its numeric n×1 columns
/// (a plain std::vector<std::string> is a 1×n cell, a list of names).
struct MatCellColumn {
  std::vector<std::string> cells;
};

/// One value: a real double matrix (column vectors stay n×1), a char row vector, a 1×n cell array
/// of char row vectors, an n×1 one, or a struct.
using MatValue = std::variant<Eigen::MatrixXd, std::string, std::vector<std::string>, MatCellColumn, MatStruct>;

/// A named value: a variable of the file or a field of a struct. Names must be valid MATLAB
/// identifiers: a letter, then up to 62 letters, digits or underscores.
struct MatField {
  std::string name;
  MatValue value;
};

/// The MAT-file header's descriptive text: "MATLAB 5.0 MAT-file, Created by: tiltrotor with libmatio
/// 1.5.23 on Thu Jan 01 00:00:00 1970 UTC", the time being SOURCE_DATE_EPOCH when it is set
/// (reproducible-builds.org), else now, so that two runs with it set write identical files. Throws
/// std::invalid_argument if SOURCE_DATE_EPOCH is set but not a whole number of seconds >= 0.
std::string MatHeaderText();

/// Write `variables` to `file` (MAT v5) atomically, with the header MatHeaderText(). Throws std::invalid_argument (naming it) for an
/// invalid or repeated variable/field name, before anything is written; std::runtime_error naming
/// the file if libmatio cannot create or write it (the temporary file is then removed).
void WriteMatFile(const std::filesystem::path& file, const std::vector<MatField>& variables);

}  // namespace tiltrotor
