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

/// The full mission planned for a wind (from the north-north-west, 5.4 m/s): every turn then has a
/// ground speed that varies with the track.
MissionStart WindyStart() {
  MissionStart s = Start();
  s.wind = {-5, 2};
  return s;
}

class MissionDerivatives : public ::testing::TestWithParam<bool> {};

TEST_P(MissionDerivatives, AreThoseOfThePositionAndContinuousAtTheJoins) {
  const MissionReference m(GetParam() ? WindyStart() : Start(), FullMission());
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
INSTANTIATE_TEST_SUITE_P(StillAirAndPlannedWind, MissionDerivatives, ::testing::Bool());

/// Planned for a wind, the legs' speeds are airspeeds along the track: the ground speed is the airspeed
/// plus the wind's component along the track, in the straight lines and all along the turns; the
/// transition ends at that ground speed; the stop point is still reached, at rest.
// The heading is the controller's to choose (a weathervane at rest) in the legs after the last
// transition that are not forward flight; before a transition it is the one the transition leaves on.
// Without a transition every leg leaves it free.
TEST(Mission, TheHeadingIsFreeAfterTheLastTransition) {
  const MissionReference m(Start(), FullMission());
  const auto& spans = m.spans();
  const std::vector<bool> free = {false, false, false, false, false, true, true};  // the legs' order
  ASSERT_EQ(spans.size(), free.size());
  for (std::size_t i = 0; i < spans.size(); ++i) {
    for (double f : {0.0, 0.5, 0.999})
      EXPECT_EQ(m.At(spans[i].t_start + f * (spans[i].t_end - spans[i].t_start)).heading_free, free[i])
          << ToString(spans[i].type) << " at " << f;
  }
  EXPECT_TRUE(m.At(m.EndTime() + 10).heading_free);  // held after the end: the land leg's
  MissionLeg takeoff = Leg(Type::kTakeoff);
  takeoff.altitude = 10;
  MissionLeg hover = Leg(Type::kHover);
  hover.duration = 5;
  const MissionReference multicopter(Start(), {takeoff, hover, Leg(Type::kLand)});
  for (const MissionReference::Span& span : multicopter.spans())
    EXPECT_TRUE(multicopter.At(0.5 * (span.t_start + span.t_end)).heading_free) << ToString(span.type);
}

TEST(Mission, InAPlannedWindTheSpeedsAreAirspeedsAlongTheTrack) {
  const MissionStart start = WindyStart();
  const MissionReference m(start, FullMission());
  const auto& spans = m.spans();
  const auto air_along = [&](const ReferenceSample& r) {
    return r.v_N.head<2>().norm() - (start.wind.x() * std::cos(r.psi) + start.wind.y() * std::sin(r.psi));
  };
  // The transition heads 30°: the wind along it is −5 cos 30° + 2 sin 30° = −3.33 m/s, so it ends at
  // 12.67 m/s over the ground after 1.875 · 12.67 / 1.5 s of acceleration.
  const double w30 = -5 * std::cos(30 * kDeg) + 2 * std::sin(30 * kDeg);
  const ReferenceSample fast = m.At(spans[2].t_end);
  EXPECT_NEAR(fast.v_N.norm(), 16 + w30, 1e-9);
  const double yaw = std::sqrt(90 * kDeg * 30 * kDeg / 1.875);
  EXPECT_NEAR(spans[2].t_end - spans[2].t_start, 2 * 1.875 * yaw / (90 * kDeg) + 1.875 * (16 + w30) / 1.5, 1e-9);
  // Cruise and loiter: 16 m/s through the air along the track everywhere, the ground speed varying
  // between 16 − 5.39 and 16 + 5.39 m/s over the loiter's full circle.
  double lo = 1e9, hi = 0;
  for (double t = spans[3].t_start; t < spans[4].t_end; t += 0.05) {
    const ReferenceSample r = m.At(t);
    EXPECT_NEAR(air_along(r), 16, 1e-6) << t;
    if (t > spans[4].t_start) {
      lo = std::min(lo, r.v_N.head<2>().norm());
      hi = std::max(hi, r.v_N.head<2>().norm());
    }
  }
  EXPECT_NEAR(lo, 16 - start.wind.norm(), 1e-3);
  EXPECT_NEAR(hi, 16 + start.wind.norm(), 1e-3);
  // The loiter still closes on itself, and the waypoints are still passed.
  EXPECT_LT((m.At(spans[4].t_end).p_N - m.At(spans[3].t_end).p_N).norm(), 1e-6);
  EXPECT_NEAR(m.At(spans[3].t_end).p_N.y(), 400, 1e-6);
  // The back-transition stops over home, at rest, hovering.
  const ReferenceSample stop = m.At(spans[5].t_end);
  EXPECT_LT(stop.p_N.head<2>().norm(), 1e-6);
  EXPECT_LT(stop.v_N.norm(), 1e-9);
  EXPECT_LT(stop.a_N.norm(), 1e-6);
  // The turns drawn from the bank limit (not the loiter's given radius) are those of the fastest
  // ground speed: their normal acceleration is ≤ g tan 30°.
  for (double t = spans[3].t_start; t < spans[5].t_end; t += 0.05) {
    if (t >= spans[4].t_start && t < spans[4].t_end) continue;
    const ReferenceSample r = m.At(t);
    const Eigen::Vector2d v = r.v_N.head<2>();
    const double normal = std::abs(v.x() * r.a_N.y() - v.y() * r.a_N.x()) / v.norm();
    EXPECT_LE(normal, kG * std::tan(30 * kDeg) * (1 + 1e-9)) << t;
  }
}

/// A back-transition with an approach heading: a turn, a straight and a turn onto that track, which is
/// then flown straight for one turn radius and the stop; the stop point is reached on that heading.
TEST(Mission, AnApproachHeadingEndsTheBackTransitionOnThatTrack) {
  for (const double chi_deg : {0.0, 90.0, 180.0, -135.0}) {
    std::vector<MissionLeg> legs = FullMission();
    legs[5].approach_heading = chi_deg * kDeg;
    for (const bool windy : {false, true}) {
      const MissionReference m(windy ? WindyStart() : Start(), legs);
      const auto& spans = m.spans();
      const ReferenceSample stop = m.At(spans[5].t_end);
      EXPECT_LT(stop.p_N.head<2>().norm(), 1e-6) << chi_deg;
      EXPECT_LT(stop.v_N.norm(), 1e-9) << chi_deg;
      // 5 s before the stop (its deceleration takes ≥ 1.875 (16 − 5.4) / 1.5 = 13 s): on the final
      // straight, on the approach heading.
      const ReferenceSample before = m.At(spans[5].t_end - 5);
      const double track = std::atan2(before.v_N.y(), before.v_N.x());
      EXPECT_NEAR(std::remainder(track - chi_deg * kDeg, 2 * std::numbers::pi), 0, 1e-9) << chi_deg;
      EXPECT_NEAR(std::remainder(stop.psi - chi_deg * kDeg, 2 * std::numbers::pi), 0, 1e-9) << chi_deg;
      EXPECT_LT(std::abs(before.psi_rate), 1e-12) << chi_deg;
    }
  }
}

// A land leg's descend_within is the gate its samples carry (ReferenceSample::wait_within: the loop's
// clock waits for the vehicle there), in that leg only and held after the end; 0 by default.
TEST(Mission, ALandLegCarriesItsDescentGate) {
  std::vector<MissionLeg> legs = FullMission();
  EXPECT_EQ(legs.back().descend_within, 0.0);
  legs.back().descend_within = 2.5;
  const MissionReference m(Start(), legs);
  for (const MissionReference::Span& span : m.spans())
    for (double f : {0.0, 0.5, 0.999})
      EXPECT_EQ(m.At(span.t_start + f * (span.t_end - span.t_start)).wait_within, span.type == Type::kLand ? 2.5 : 0.0)
          << ToString(span.type) << " at " << f;
  EXPECT_EQ(m.At(m.EndTime() + 10).wait_within, 2.5);
  EXPECT_EQ(MissionReference(Start(), FullMission()).At(m.EndTime()).wait_within, 0.0);
  for (const double bad : {-1.0, std::nan("")}) {
    legs.back().descend_within = bad;
    try {
      const MissionReference refused(Start(), legs);
      ADD_FAILURE() << bad << ": accepted";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.field(), "legs[6].descend_within") << e.what();
      EXPECT_NE(std::string(e.what()).find("must be >= 0 m"), std::string::npos) << e.what();
    }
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
  MissionLeg heading_only = back;
  heading_only.approach_heading = 0;
  MissionLeg slow = transition;
  slow.airspeed = 5;
  const std::vector<Case> cases{
      {{takeoff, cruise}, "legs[1].type", "needs forward flight"},
      {{takeoff, transition, land}, "legs[2].type", "put a back-transition before it"},
      {{low}, "legs[0].altitude", "a takeoff goes up"},
      {{takeoff, transition, cruise}, "legs", "ends in forward flight"},
      {{takeoff, transition, cruise, near_stop}, "legs[3].to", "takes 160 m"},
      {{takeoff, transition, tight, back}, "legs[2].waypoints[1]", "too close"},
      {{takeoff, transition, inside, back}, "legs[2].waypoints[0]", "inside the turn circle"},
      {{takeoff, transition, both, back}, "legs[2].waypoints", "either waypoints or a loiter circle"},
      {{takeoff, transition, heading_only}, "legs[2].heading", "needs the point to stop over"},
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
  // Planned for a wind: a headwind as strong as the airspeed, a stop in a turn (where the wind along
  // the track varies: it would miss the point).
  MissionStart gale = Start();
  gale.wind = {-6, 0};
  // The transition ends at (62.5, 0) at 10 m/s over the ground (16 through the air); the turns' radius
  // is that of 16 + 6 m/s. A point 40 m along the tangent from the right-turn circle: the final straight
  // (40 m, east: no wind along it) is shorter than the 160-m stop from 16 m/s, the whole track is not.
  const double R = 22.0 * 22.0 / (kG * std::tan(30 * kDeg));
  MissionLeg crawl = cruise;  // slowing to 5 m/s through the air into the 6 m/s headwind
  crawl.airspeed = 5;
  MissionLeg stop_in_turn = back;
  stop_in_turn.waypoints = {{62.5 + R, R + 40}};
  const std::vector<std::pair<MissionStart, Case>> windy{
      {gale, {{takeoff, slow}, "legs[1].airspeed", "leaves no speed over the ground"}},
      {gale, {{takeoff, transition, stop_in_turn}, "legs[2].to", "must lie on the final straight"}},
      {gale, {{takeoff, transition, crawl, back}, "legs[2].airspeed", "would stop over the ground"}},
  };
  for (const auto& [start, c] : windy) {
    try {
      const MissionReference m(start, c.legs);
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
  // A planned wind and an approach heading read from the file; an approach heading without the stop
  // point is refused at that leg's key, a planned wind of three numbers at its own.
  const std::string windy = "    planned_wind_m_s: [-6, 0]\n    legs:\n" + legs;
  const std::string approach = std::string(windy).replace(windy.find("to_m: [0, 300]"), 14,
                                                          "to_m: [0, 300], heading_deg: 0");
  const Scenario w = LoadScenarioFromText(head.substr(0, head.size() - 10) + approach, "mission.yaml",
                                          test::SourcePath("configs/scenarios"));
  const auto* planned = dynamic_cast<const MissionReference*>(w.control->reference.get());
  ASSERT_NE(planned, nullptr);
  const ReferenceSample end = planned->At(planned->EndTime());
  EXPECT_NEAR(end.p_N.y(), 300, 1e-6);
  EXPECT_NEAR(std::remainder(end.psi, 2 * std::numbers::pi), 0, 1e-9);  // landed facing north, into the wind
  const auto refused = [&](const std::string& text, int line, const std::string& key, const std::string& piece) {
    try {
      LoadScenarioFromText(head.substr(0, head.size() - 10) + text, "mission.yaml", test::SourcePath("configs/scenarios"));
      ADD_FAILURE() << key << ": accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
    }
  };
  refused(std::string(windy).replace(windy.find("to_m: [0, 300]"), 14, "heading_deg: 0"), 14,
          "control.reference.legs[3].heading_deg", "needs the point to stop over");
  refused("    planned_wind_m_s: [-6, 0, 0]\n    legs:\n" + legs, 9, "control.reference.planned_wind_m_s",
          "two numbers");
  // The land leg's gate from the file, in m; a negative one at its key.
  const std::string gated = std::string(legs).replace(legs.find("{type: land}"), 12, "{type: land, descend_within_m: 1.5}");
  const Scenario g = LoadScenarioFromText(head + gated, "mission.yaml", test::SourcePath("configs/scenarios"));
  const auto* gate = dynamic_cast<const MissionReference*>(g.control->reference.get());
  ASSERT_NE(gate, nullptr);
  EXPECT_EQ(gate->At(gate->EndTime()).wait_within, 1.5);
  refused("    legs:\n" + std::string(legs).replace(legs.find("{type: land}"), 12, "{type: land, descend_within_m: -1}"), 14,
          "control.reference.legs[4].descend_within_m", ">= 0 m");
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
