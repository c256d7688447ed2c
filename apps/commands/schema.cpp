// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor schema [KIND...] [-o DIR]`: the JSON Schemas of the config files (docs/editors.md),
// generated from the loaders' key tables (io/schema.hpp). One kind to stdout, or every kind given
// (default: all) to DIR/KIND.schema.json. The controllers' options are those read when designed
// for the vehicles of --vehicles DIR (default: the shipped configs/vehicles).
#include "tiltrotor/io/schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"

namespace tiltrotor::cli {
namespace {

struct SchemaArgs {
  std::vector<std::string> kinds;
  std::string output;
  std::string vehicles_dir;
  bool quiet = false;
};

/// The vehicles of `given` (a directory of vehicle files), else of the default configs/vehicles.
std::vector<VehicleParams> Vehicles(const SchemaArgs& a) {
  std::filesystem::path dir = a.vehicles_dir;
  if (dir.empty()) {
    bool installed = false;
    const auto found = DefaultConfigDirectory("vehicles", &installed);
    if (!found)
      throw UsageError("schema: no configs/vehicles in the working directory and none installed beside the CLI "
                       "(PREFIX/share/tiltrotor/configs/vehicles): give --vehicles DIR");
    dir = *found;
  } else if (!std::filesystem::is_directory(dir)) {
    throw UsageError(fmt::format("schema: --vehicles '{}' is not a directory", dir.string()));
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  if (files.empty()) throw UsageError(fmt::format("schema: no vehicle files (*.yaml) in '{}'", dir.string()));
  std::sort(files.begin(), files.end());
  std::vector<VehicleParams> vehicles;
  for (const auto& f : files) vehicles.push_back(LoadVehicle(f));
  return vehicles;
}

int RunSchema(SchemaArgs a) {
  const auto names = ConfigKindNames();
  if (a.kinds.empty()) a.kinds.assign(names.begin(), names.end());
  if (a.output.empty() && a.kinds.size() != 1)
    throw UsageError(fmt::format("schema: {} kinds to stdout; name one ({}) or write them all with -o DIR",
                                 a.kinds.size(), fmt::join(names, ", ")));
  const std::vector<ControllerTypeOptions> controllers = ControllerOptionDefaults(Vehicles(a));
  if (!a.output.empty()) std::filesystem::create_directories(a.output);
  for (const std::string& kind : a.kinds) {
    const auto k = static_cast<ConfigKind>(std::find(names.begin(), names.end(), kind) - names.begin());
    const std::string text = ConfigSchema(k, controllers).dump(2) + "\n";
    if (a.output.empty()) {
      std::cout << text;
      continue;
    }
    const auto file = std::filesystem::path(a.output) / (kind + ".schema.json");
    WriteFileAtomic(file, [&](std::ostream& out) { out << text; });
    if (!a.quiet) std::cout << fmt::format("wrote {}\n", file.string());
  }
  return 0;
}

}  // namespace

Command RegisterSchema(CLI::App& parent) {
  auto a = std::make_shared<SchemaArgs>();
  CLI::App* c = parent.add_subcommand(
      "schema", "JSON Schemas of the config files, for editors (docs/editors.md): one kind to stdout, or to -o DIR");
  const auto names = ConfigKindNames();
  c->add_option("kinds", a->kinds, fmt::format("The kinds of file ({}; default: all, with -o)", fmt::join(names, ", ")))
      ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())));
  c->add_option("-o,--output", a->output, "Write DIR/KIND.schema.json for each kind");
  c->add_option("--vehicles", a->vehicles_dir,
                "Vehicle files whose controller designs list the options (default: configs/vehicles)");
  c->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return {c, [a] { return RunSchema(*a); }};
}

}  // namespace tiltrotor::cli
