// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target of the YAML loaders (scripts/fuzz.sh): the first byte picks the loader (vehicle,
// scenario, controller, campaign, SITL servo map) or the SITL servo-packet decoder, the rest is the
// file's text (or the datagram). Every input must end in a value or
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
#include "tiltrotor/io/sitl.hpp"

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

/// The vehicle whose channels the fuzzed servo maps and packets drive (tt1-vtol, seven channels).
const tiltrotor::ActuatorLayout& VtolLayout() {
  static const tiltrotor::ActuatorLayout layout(
      tiltrotor::LoadVehicle(fs::path(TILTROTOR_SOURCE_DIR) / "configs" / "vehicles" / "tt1-vtol.yaml"));
  return layout;
}

/// A datagram as `tiltrotor sitl` takes it: decoded, and if it is a servo packet, through the shipped map.
void ServePacket(const std::string& datagram) {
  static const tiltrotor::ServoMap map =
      tiltrotor::LoadServoMap(fs::path(TILTROTOR_SOURCE_DIR) / "configs" / "sitl" / "tt1-vtol-servos.yaml", VtolLayout());
  const auto packet = tiltrotor::DecodeServoPacket(
      std::span<const std::byte>(reinterpret_cast<const std::byte*>(datagram.data()), datagram.size()));
  if (packet && packet->num_servos >= map.max_servo()) (void)map.Command(*packet, VtolLayout().Zero());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 6) {
      case 0: (void)tiltrotor::LoadVehicleFromText(text, "fuzz-vehicle.yaml"); break;
      case 1: (void)tiltrotor::LoadScenarioFromText(text, "fuzz-scenario.yaml", Scratch() / "scenarios"); break;
      case 2: (void)tiltrotor::LoadController(WriteInput(text, "fuzz-controller.yaml")); break;
      case 3: (void)tiltrotor::LoadCampaign(WriteInput(text, "fuzz-campaign.yaml")); break;
      case 4: (void)tiltrotor::LoadServoMapFromText(text, "fuzz-servos.yaml", VtolLayout()); break;
      default: ServePacket(text); break;
    }
  } catch (const std::exception& e) {
    // Refused: what a loader must do with bad input (the CLI's exit 2, or exit 1 for a failure
    // while building a controller). Crashes and sanitizer reports are not caught here.
    static const bool verbose = std::getenv("TILTROTOR_FUZZ_VERBOSE") != nullptr;  // triage: why
    if (verbose) std::fprintf(stderr, "refused: %s\n", e.what());
  }
  return 0;
}
