// SPDX-License-Identifier: GPL-3.0-or-later
// The VTOL mission reference: each leg's closed-form values (altitudes, speeds, the coordinated-turn
// radius and rate, the loiter closing on itself, the stop point), the derivatives against finite
// differences over the whole mission, continuity at the leg joins, and every ordering or geometry
// mistake refused with the leg and field named (and, from a scenario file, the file and line).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"
#include "tiltrotor/control/references/mission.hpp"
#include "tiltrotor/io/config.hpp"

namespace tiltrotor {
namespace {

using Type = MissionLeg::Type;
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kG = 9.80665;

MissionLeg Leg(Type t) {
  MissionLeg l;
  l.type = t;
  return l;
}

/// Take-off to 15 m, hover 2 s, transition to 16 m/s heading 30°, cruise through two waypoints
/// (a corner) climbing to 30 m, a loiter turn, back-transition to stop over home, land.
std::vector<MissionLeg> FullMission() {
  MissionLeg takeoff = Leg(Type::kTakeoff);
  takeoff.altitude = 15;
  MissionLeg hover = Leg(Type::kHover);
  hover.duration = 2;
  MissionLeg transition = Leg(Type::kTransition);
  transition.airspeed = 16;
  transition.heading = 30 * kDeg;
  MissionLeg cruise = Leg(Type::kCruise);
  cruise.waypoints = {{300, 100}, {300, 400}};
  cruise.altitude = 30;
  MissionLeg loiter = Leg(Type::kCruise);
  loiter.loiter_turns = 1;
  loiter.loiter_radius = 60;
  loiter.loiter_clockwise = false;
  MissionLeg back = Leg(Type::kBackTransition);
  back.waypoints = {{0, 0}};
  MissionLeg land = Leg(Type::kLand);
  return {takeoff, hover, transition, cruise, loiter, back, land};
}

MissionStart Start() {
  MissionStart s;
  s.p_N = {0, 0, -0.1};
  s.psi = 0;
  return s;
}

TEST(Mission, EachLegReachesItsClosedFormValues) {
  const MissionReference m(Start(), FullMission());
  const auto& spans = m.spans();
  ASSERT_EQ(spans.size(), 7u);
  EXPECT_EQ(spans[0].type, Type::kTakeoff);
  EXPECT_EQ(m.StartTime(), 0);
  EXPECT_EQ(m.EndTime(), spans.back().t_end);
  // Take-off: rest to rest at ≤ 1.5 m/s, ≤ 1 m/s²: 14.9 m takes 14.9/1.5 + 1.875·1.5/1 s.
  EXPECT_NEAR(spans[0].t_end, 14.9 / 1.5 + 1.875 * 1.5, 1e-12);
  const ReferenceSample up = m.At(spans[0].t_end);
  EXPECT_NEAR(-up.p_N.z(), 15, 1e-12);
  EXPECT_NEAR(up.v_N.norm(), 0, 1e-12);
  EXPECT_NEAR(m.At(0.5 * spans[0].t_end).v_N.z(), -1.5, 1e-12);  // the climb's cruise: 1.5 m/s up
  // Hover: 2 s in place.
  EXPECT_NEAR(spans[1].t_end - spans[1].t_start, 2, 1e-12);
  // Transition: a turn in place to 30° (rest to rest at ≤ 45°/s, ≤ 90°/s²), then 0 → 16 m/s in 1.875·16/1.5 s.
  const double yaw = std::sqrt(90 * kDeg * 30 * kDeg / 1.875);  // the peak rate: the turn is too short for 45°/s
  const double t_yaw = 2 * 1.875 * yaw / (90 * kDeg);
  EXPECT_NEAR(spans[2].t_end - spans[2].t_start, t_yaw + 1.875 * 16 / 1.5, 1e-9);
  const ReferenceSample fast = m.At(spans[2].t_end);
  EXPECT_NEAR(fast.v_N.norm(), 16, 1e-9);
  EXPECT_NEAR(fast.psi, 30 * kDeg, 1e-12);
  EXPECT_NEAR(std::atan2(fast.v_N.y(), fast.v_N.x()), 30 * kDeg, 1e-12);
  EXPECT_NEAR(-fast.p_N.z(), 15, 1e-12);
  // Cruise: speed held, a coordinated turn of radius V²/(g tan 30°) somewhere in the leg: |a| = g tan 30°,
  // ψ̇ = V/R; the climb to 30 m is done by the end.
  const double R = 16.0 * 16.0 / (kG * std::tan(30 * kDeg));
  double max_a = 0, max_rate = 0;
  for (double t = spans[3].t_start; t < spans[3].t_end; t += 0.05) {
    const ReferenceSample r = m.At(t);
    EXPECT_NEAR(r.v_N.head<2>().norm(), 16, 1e-9) << t;
    max_a = std::max(max_a, r.a_N.head<2>().norm());
    max_rate = std::max(max_rate, std::abs(r.psi_rate));
  }
  EXPECT_NEAR(max_a, kG * std::tan(30 * kDeg), 1e-9);
  EXPECT_NEAR(max_rate, 16 / R, 1e-9);
  const ReferenceSample corner_done = m.At(spans[3].t_end);
  EXPECT_NEAR(corner_done.p_N.x(), 300, 1e-6);  // over the last waypoint, flying east
  EXPECT_NEAR(corner_done.p_N.y(), 400, 1e-6);
  EXPECT_NEAR(corner_done.psi, 90 * kDeg, 1e-9);
  EXPECT_NEAR(-corner_done.p_N.z(), 30, 1e-9);
  // Loiter: one counter-clockwise turn of 60 m back to where it began, heading −270° relative.
  const ReferenceSample loiter_end = m.At(spans[4].t_end);
  EXPECT_NEAR((loiter_end.p_N - corner_done.p_N).norm(), 0, 1e-6);
  EXPECT_NEAR(spans[4].t_end - spans[4].t_start, 2 * std::numbers::pi * 60 / 16, 1e-9);
  EXPECT_NEAR(loiter_end.psi, corner_done.psi - 2 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(m.At(0.5 * (spans[4].t_start + spans[4].t_end)).a_N.norm(), 16.0 * 16.0 / 60, 1e-9);
  // Back-transition: stops over home at rest.
  const ReferenceSample stop = m.At(spans[5].t_end);
  EXPECT_NEAR(stop.p_N.head<2>().norm(), 0, 1e-6);
  EXPECT_NEAR(stop.v_N.norm(), 0, 1e-9);
  EXPECT_NEAR(stop.a_N.norm(), 0, 1e-9);
  // Land: down to the ground (altitude 0) at ≤ 0.5 m/s, then held.
  const ReferenceSample down = m.At(m.EndTime() + 10);
  EXPECT_NEAR(down.p_N.z(), 0, 1e-12);
  EXPECT_NEAR(down.v_N.norm(), 0, 1e-12);
  EXPECT_NEAR(m.At(0.5 * (spans[6].t_start + spans[6].t_end)).v_N.z(), 0.5, 1e-12);
}

TEST(Mission, DerivativesAreThoseOfThePositionAndContinuousAtTheJoins) {
  const MissionReference m(Start(), FullMission());
  const double h = 1e-4;
  long checked = 0, skipped = 0;
  for (double t = 0.01; t < m.EndTime(); t += 0.0937) {
    const ReferenceSample r = m.At(t), a = m.At(t - h), b = m.At(t + h);
    // p is C¹ everywhere (the velocity never jumps): its central difference is v to O(h Δa).
    EXPECT_LT(((b.p_N - a.p_N) / (2 * h) - r.v_N).norm(), 1e-3) << t;
    EXPECT_LT(std::abs((b.psi - a.psi) / (2 * h) - r.psi_rate), 1e-3) << t;
    // a and j: where a (or j) does not step within ±h (a turn rolling in, a speed change's end).
    const bool a_smooth = (b.a_N - r.a_N).norm() < 1e-2 && (r.a_N - a.a_N).norm() < 1e-2;
    const bool j_smooth = (b.j_N - r.j_N).norm() < 1e-1 && (r.j_N - a.j_N).norm() < 1e-1;
    if (!a_smooth || !j_smooth) {
      ++skipped;
      continue;
    }
    ++checked;
    EXPECT_LT(((b.v_N - a.v_N) / (2 * h) - r.a_N).norm(), 1e-5) << t;
    EXPECT_LT(((b.a_N - a.a_N) / (2 * h) - r.j_N).norm(), 1e-4) << t;
  }
  EXPECT_GT(checked, 20 * skipped) << "most points are away from the joins";
  // Position and velocity are continuous at every leg join.
  for (const auto& s : m.spans()) {
    const ReferenceSample l = m.At(s.t_end - 1e-9), r = m.At(s.t_end + 1e-9);
    EXPECT_LT((l.p_N - r.p_N).norm(), 1e-6) << ToString(s.type);
    EXPECT_LT((l.v_N - r.v_N).norm(), 1e-6) << ToString(s.type);
  }
}

TEST(Mission, MistakesAreRefusedNamingTheLegAndField) {
  struct Case {
    std::vector<MissionLeg> legs;
    std::string field, piece;
  };
  MissionLeg takeoff = Leg(Type::kTakeoff);
  takeoff.altitude = 10;
  MissionLeg transition = Leg(Type::kTransition);
  transition.airspeed = 16;
  MissionLeg cruise = Leg(Type::kCruise);
  cruise.waypoints = {{500, 0}};
  MissionLeg back = Leg(Type::kBackTransition);
  MissionLeg land = Leg(Type::kLand);
  MissionLeg low = takeoff;
  low.altitude = -5;
  MissionLeg near_stop = back;
  near_stop.waypoints = {{560, 0}};  // 60 m ahead of the cruise's end; 16 m/s at 1.5 m/s² needs 160 m
  MissionLeg tight = cruise;
  tight.waypoints = {{300, 0}, {300, 10}};  // a right-angle corner 10 m before the end: R = 45 m
  MissionLeg inside = cruise;
  inside.waypoints = {{160, 30}};  // abeam at 30 m (the transition ends at (160, 0)): inside the 45-m turn circle
  MissionLeg both = cruise;
  both.loiter_turns = 1;
  const std::vector<Case> cases{
      {{takeoff, cruise}, "legs[1].type", "needs forward flight"},
      {{takeoff, transition, land}, "legs[2].type", "put a back-transition before it"},
      {{low}, "legs[0].altitude", "a takeoff goes up"},
      {{takeoff, transition, cruise}, "legs", "ends in forward flight"},
      {{takeoff, transition, cruise, near_stop}, "legs[3].to", "takes 160 m"},
      {{takeoff, transition, tight, back}, "legs[2].waypoints[1]", "too close"},
      {{takeoff, transition, inside, back}, "legs[2].waypoints[0]", "inside the turn circle"},
      {{takeoff, transition, both, back}, "legs[2].waypoints", "either waypoints or a loiter circle"},
  };
  for (const Case& c : cases) {
    try {
      const MissionReference m(Start(), c.legs);
      ADD_FAILURE() << c.field << ": accepted";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.piece), std::string::npos) << e.what();
    }
  }
}

TEST(Mission, FromAScenarioFileWithFileLineErrors) {
  const std::string head = "vehicle: ../vehicles/tt1-vtol.yaml\nduration_s: 200\ninitial_state: {z: -0.1}\n"
                           "control:\n  controller: ../controllers/lqr.yaml\n  reference:\n    type: mission\n    start_m: [0, 0, -0.1]\n"
                           "    legs:\n";
  const std::string legs = "      - {type: takeoff, altitude_m: 15}\n"
                           "      - {type: transition, airspeed_m_s: 16, heading_deg: 0}\n"
                           "      - {type: cruise, waypoints_m: [[400, 0], [400, 300]], bank_max_deg: 30}\n"
                           "      - {type: back-transition, to_m: [0, 300]}\n"
                           "      - {type: land}\n";
  const Scenario s = LoadScenarioFromText(head + legs, "mission.yaml", test::SourcePath("configs/scenarios"));
  const auto* mission = dynamic_cast<const MissionReference*>(s.control->reference.get());
  ASSERT_NE(mission, nullptr);
  EXPECT_EQ(mission->spans().size(), 5u);
  EXPECT_NEAR(mission->At(mission->EndTime()).p_N.y(), 300, 1e-6);
  // A cruise leg straight after the take-off: the error is at that leg's type, line 11.
  const std::string bad = "      - {type: takeoff, altitude_m: 15}\n      - {type: cruise, waypoints_m: [[400, 0]]}\n";
  try {
    LoadScenarioFromText(head + bad, "mission.yaml", test::SourcePath("configs/scenarios"));
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 11) << e.what();
    EXPECT_EQ(e.key(), "control.reference.legs[1].type") << e.what();
    EXPECT_NE(std::string(e.what()).find("needs forward flight"), std::string::npos) << e.what();
  }
  // An unknown leg type: the valid ones are listed.
  try {
    LoadScenarioFromText(head + "      - {type: hover-ish}\n", "mission.yaml", test::SourcePath("configs/scenarios"));
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 10) << e.what();
    EXPECT_NE(std::string(e.what()).find("back-transition"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tiltrotor
