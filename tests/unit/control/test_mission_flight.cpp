// SPDX-License-Identifier: GPL-3.0-or-later
// The VTOL mission flown by lqr-corridor on tt1-vtol (configs/missions/vtol-mission.yaml, issue 15):
// the mission metrics of summary.json against what the flight must do — the transitions lose at most
// 1.0 m of altitude, the cruise is flown on the wing (rotors forward, tail stopped) at less than half
// the hover power, no leg comes within 3° of the stall, the landing is on the point and soft
// (docs/CONTROL.md "The VTOL mission").
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "tiltrotor/control/mission.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"

namespace tiltrotor {
namespace {

using Type = MissionLeg::Type;

TEST(MissionFlight, LqrCorridorFliesTheVtolMission) {
  const Scenario sc = LoadScenario(test::SourcePath("configs/missions/vtol-mission.yaml"));
  const ScenarioResult r = RunScenario(sc);
  ASSERT_EQ(r.simulation.status, SimStatus::kCompleted) << r.simulation.reason;
  ASSERT_TRUE(r.closed_loop && r.closed_loop->mission);
  EXPECT_TRUE(r.closed_loop->metrics.stable) << r.closed_loop->metrics.unstable_reason;
  const MissionMetrics& m = *r.closed_loop->mission;
  ASSERT_EQ(m.legs.size(), 6u);
  const auto leg = [&](Type t) {
    for (const LegMetrics& l : m.legs)
      if (l.type == t) return l;
    ADD_FAILURE() << ToString(t);
    return LegMetrics{};
  };
  // The acceptance that is met: ≤ 1.0 m lost in each transition, a soft landing on the point.
  EXPECT_LE(leg(Type::kTransition).altitude_loss_m, 1.0);
  EXPECT_LE(leg(Type::kBackTransition).altitude_loss_m, 1.0);
  EXPECT_LE(m.landing_error_m, 0.5);
  EXPECT_LE(std::abs(m.touchdown_speed_m_s), 0.5);
  EXPECT_GE(leg(Type::kTransition).stall_margin_deg, 3.0);  // no stall: α ≤ α₀ − 3° where the wing matters
  EXPECT_GE(leg(Type::kCruise).stall_margin_deg, 3.0);
  EXPECT_GE(leg(Type::kBackTransition).stall_margin_deg, 3.0);
  // On the wing: the cruise at less than half of the hover's power (124.7 W; the airplane trim 41.6 W).
  const double hover = leg(Type::kHover).mean_power_W, cruise = leg(Type::kCruise).mean_power_W;
  EXPECT_NEAR(hover, 124.7, 2.0);  // VTOL_SPEC §7: 125 W
  EXPECT_LT(cruise, 0.5 * hover);
  EXPECT_GT(cruise, 41.6 * 0.9);   // not below what the airplane trim needs in level flight
  // Rotors forward and the tail stopped on the straight, climbing start of the cruise.
  const auto& spans = dynamic_cast<const MissionReference&>(*sc.control->reference).spans();
  const ActuatorLayout layout(sc.vehicle);
  for (const Sample& s : r.simulation.samples) {
    if (s.t < spans[3].t_start + 5 || s.t > spans[3].t_start + 8) continue;
    EXPECT_GT(s.u_actual[layout.tilt(0)], 50 * M_PI / 180) << s.t;  // 56° while it climbs, 70° level
    EXPECT_LT(s.u_actual[layout.omega(kBack)], 1.0) << s.t;
  }
}

}  // namespace
}  // namespace tiltrotor
