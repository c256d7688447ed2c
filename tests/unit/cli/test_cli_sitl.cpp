// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor sitl` on the command line: bad input is exit 2 with a message naming what is wrong, and
// nothing is written; a served flight writes the record (the server side is tests/unit/io/test_sitl.cpp).
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace tiltrotor::test {
namespace {

TEST(SitlCli, BadInputIsExitTwoWithTheReasonAndWritesNothing) {
  const fs::path d = Scratch();
  struct Case {
    std::string args, piece;
  };
  const std::vector<Case> cases{
      // The five-input tt1 has no landing gear to arm on.
      {"--vehicle configs/vehicles/tt1.yaml", "has no landing gear"},
      // A servo map whose channels the vehicle does not have: the file, its line and the channels.
      {"--vehicle configs/vehicles/tt1.yaml --scenario configs/scenarios/tt1-open-loop.yaml", "one of them"},
      {"--vehicle configs/vehicles/tt1-vtol.yaml --servo-map configs/vehicles/tt1.yaml", "unknown key"},
      {"--vehicle configs/vehicles/tt1-vtol.yaml --instance -1", "--instance -1 is not in 0..100"},
      {"--vehicle configs/vehicles/tt1-vtol.yaml --duration 0", "--duration 0 must be > 0"},
      {"--vehicle configs/vehicles/tt1-vtol.yaml --address nowhere", "'nowhere' is not an IPv4 address"},
      {"--scenario configs/scenarios/figure8-3ms.yaml", "the autopilot is the controller"},
  };
  for (const Case& c : cases) {
    const CliResult r = Cli(fmt::format("sitl {} --idle-timeout 1 -o '{}'", c.args, (d / "out").string()));
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.piece), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << c.args;
  }
  // A servo map with channels the vehicle lacks: tt1's open-loop scenario starts in the air (no gear
  // needed), but the tt1-vtol map drives elevons tt1 does not have. The error names the map's file
  // and line, the key and tt1's channels.
  const CliResult map = Cli(fmt::format("sitl --scenario configs/scenarios/tt1-open-loop.yaml --servo-map "
                                        "configs/sitl/tt1-vtol-servos.yaml -o '{}'",
                                        (d / "out").string()));
  EXPECT_EQ(map.code, 2) << map.err;
  for (const std::string piece : {"configs/sitl/tt1-vtol-servos.yaml:13:", "key 'outputs[0].actuator'", "eta_r",
                                  "omega_l, omega_r, omega_b, delta_l, delta_r"})
    EXPECT_NE(map.err.find(piece), std::string::npos) << piece << " in " << map.err;
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
}  // namespace tiltrotor::test
