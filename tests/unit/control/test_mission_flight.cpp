// SPDX-License-Identifier: GPL-3.0-or-later
// The VTOL missions flown by lqr-corridor on tt1-vtol (configs/scenarios/vtol-mission*.yaml, issue 15):
// the mission metrics of summary.json against what the flight must do — the transitions lose at most
// 1.0 m of altitude, the cruise is flown on the wing (rotors forward, tail stopped) at the airplane
// trim's power, the transitions and the cruise keep 3° from the stall, the landing is on the point and
// soft; in calm air, in steady wind, in a gust, and (not all met: docs/CONTROL.md) in turbulence.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "../test_support.hpp"
#include "tiltrotor/control/mission.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"

namespace tiltrotor {
namespace {

using Type = MissionLeg::Type;

struct Flown {
  Scenario scenario;
  ScenarioResult result;
  const LegMetrics& Leg(Type t) const {
    for (const LegMetrics& l : result.closed_loop->mission->legs)
      if (l.type == t) return l;
    throw std::runtime_error(std::string("no leg ") + ToString(t));
  }
  const MissionMetrics& mission() const { return *result.closed_loop->mission; }
};

Flown Fly(const std::string& name) {
  Flown f{LoadScenario(test::SourcePath("configs/scenarios/" + name + ".yaml")), {}};
  f.result = RunScenario(f.scenario);
  return f;
}

/// What every mission flight must do: complete, land within 0.5 m of the point at ≤ 0.5 m/s, and in
/// the forward flight legs keep α ≤ α₀ − 3° where the wing matters. `max_loss`: the altitude a
/// transition may lose (the acceptance: 1.0 m).
void ExpectMissionFlown(const Flown& f, double max_loss) {
  const ScenarioResult& r = f.result;
  ASSERT_EQ(r.simulation.status, SimStatus::kCompleted) << r.simulation.reason;
  ASSERT_TRUE(r.closed_loop && r.closed_loop->mission);
  EXPECT_TRUE(r.closed_loop->metrics.stable) << r.closed_loop->metrics.unstable_reason;
  ASSERT_EQ(f.mission().legs.size(), 6u);
  EXPECT_LE(f.Leg(Type::kTransition).altitude_loss_m, max_loss);
  EXPECT_LE(f.Leg(Type::kBackTransition).altitude_loss_m, max_loss);
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), 0.5);
  EXPECT_GE(f.Leg(Type::kTransition).stall_margin_deg, 3.0);
  EXPECT_GE(f.Leg(Type::kCruise).stall_margin_deg, 3.0);
}

TEST(MissionFlight, LqrCorridorFliesTheVtolMission) {
  const Flown f = Fly("vtol-mission");
  ExpectMissionFlown(f, 1.0);
  EXPECT_GE(f.Leg(Type::kBackTransition).stall_margin_deg, 3.0);
  // On the wing: the level cruise within 10 % of the airplane trim's power (VTOL_SPEC §7: 41.6 W at
  // 16 m/s; the 15°-bank turns and the trims' 8° stall margin move it), a third of the hover's.
  const double hover = f.Leg(Type::kHover).mean_power_W, cruise = f.Leg(Type::kCruise).mean_power_W;
  EXPECT_NEAR(hover, 124.7, 2.0);  // VTOL_SPEC §7: 125 W
  EXPECT_NEAR(cruise, 41.6, 0.1 * 41.6);
  EXPECT_LT(cruise, hover / 2.5);
  // Rotors forward (70° in the level cruise) and the tail stopped on the straight start of the cruise.
  const auto& spans = dynamic_cast<const MissionReference&>(*f.scenario.control->reference).spans();
  const ActuatorLayout layout(f.scenario.vehicle);
  for (const Sample& s : f.result.simulation.samples) {
    if (s.t < spans[3].t_start + 5 || s.t > spans[3].t_start + 8) continue;
    EXPECT_GT(s.u_actual[layout.tilt(0)], 65 * M_PI / 180) << s.t;
    EXPECT_LT(s.u_actual[layout.omega(kBack)], 1.0) << s.t;
  }
}

// In steady wind (the trims follow the airspeed, the integral removes what they do not know) and in
// a gust in the forward transition: the whole acceptance.
class MissionInWind : public ::testing::TestWithParam<const char*> {};
TEST_P(MissionInWind, LqrCorridorFliesIt) {
  const Flown f = Fly(GetParam());
  ExpectMissionFlown(f, 1.0);
  EXPECT_GE(f.Leg(Type::kBackTransition).stall_margin_deg, 3.0);
}
INSTANTIATE_TEST_SUITE_P(Scenarios, MissionInWind,
                         ::testing::Values("vtol-mission-tailwind5", "vtol-mission-crosswind5", "vtol-mission-gust",
                                           "vtol-mission-headwind12"));

TEST(MissionFlight, LqrCorridorInModerateTurbulenceLandsButLosesMoreThanAMetre) {
  // A 6 m/s headwind with moderate Dryden turbulence (σ_w 1.5 m/s, slow at this mean wind): it lands
  // on the point, but the forward transition loses 1.8 m (the acceptance's 1.0 m is not met) and the
  // back-transition, downwind, ends with the wing in reversed flow (docs/CONTROL.md).
  const Flown f = Fly("vtol-mission-headwind6-turbulence");
  ExpectMissionFlown(f, 2.0);
}

}  // namespace
}  // namespace tiltrotor
