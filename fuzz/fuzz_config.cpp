// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target of the YAML loaders (scripts/fuzz.sh): the first byte picks the loader (vehicle,
// scenario, controller, campaign), the rest is the file's text. Every input must end in a value or
// an exception (a ConfigError for bad input); a crash, a sanitizer report, a leak, a hang or an
// out-of-memory is a finding. File references resolve in a scratch mirror of configs/ (symlinks),
// so the seed corpus (configs/**/*.yaml, scripts/fuzz.sh) loads as shipped.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/config.hpp"

namespace fs = std::filesystem;

namespace {

/// scratch/configs/{vehicles,controllers,scenarios} and scratch/configs/campaigns/bases link to the
/// source tree; the inputs are written to scratch/configs/campaigns/ (campaigns and controllers
/// are read from files).
const fs::path& Scratch() {
  static const fs::path dir = [] {
    const fs::path src = fs::path(TILTROTOR_SOURCE_DIR) / "configs";
    const fs::path d = fs::temp_directory_path() / ("tiltrotor-fuzz-" + std::to_string(::getpid())) / "configs";
    fs::create_directories(d / "campaigns");
    for (const char* sub : {"vehicles", "controllers", "scenarios"}) fs::create_directory_symlink(src / sub, d / sub);
    fs::create_directory_symlink(src / "campaigns" / "bases", d / "campaigns" / "bases");
    return d;
  }();
  return dir;
}

fs::path WriteInput(const std::string& text, const char* name) {
  const fs::path f = Scratch() / "campaigns" / name;
  std::ofstream(f, std::ios::binary | std::ios::trunc) << text;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: (void)tiltrotor::LoadVehicleFromText(text, "fuzz-vehicle.yaml"); break;
      case 1: (void)tiltrotor::LoadScenarioFromText(text, "fuzz-scenario.yaml", Scratch() / "scenarios"); break;
      case 2: (void)tiltrotor::LoadController(WriteInput(text, "fuzz-controller.yaml")); break;
      default: (void)tiltrotor::LoadCampaign(WriteInput(text, "fuzz-campaign.yaml")); break;
    }
  } catch (const std::exception& e) {
    // Refused: what a loader must do with bad input (the CLI's exit 2, or exit 1 for a failure
    // while building a controller). Crashes and sanitizer reports are not caught here.
    static const bool verbose = std::getenv("TILTROTOR_FUZZ_VERBOSE") != nullptr;  // triage: why
    if (verbose) std::fprintf(stderr, "refused: %s\n", e.what());
  }
  return 0;
}
