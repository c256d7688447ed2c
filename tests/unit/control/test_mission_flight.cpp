// SPDX-License-Identifier: GPL-3.0-or-later
// The VTOL missions flown by lqr-corridor on tt1-vtol (configs/scenarios/vtol-mission*.yaml, issue 15):
// the mission metrics of summary.json against what the flight must do — the transitions lose at most
// 1.0 m of altitude, the cruise is flown on the wing (rotors forward, tail stopped) at the airplane
// trim's power, the transitions and the cruise keep 3° from the stall, the landing is on the point and
// soft; in calm air, in steady wind, in a gust, and (not all met: docs/CONTROL.md) in turbulence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/references/mission.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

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

/// The shipped scenario `name` with one of its controller's options set to `value`.
Flown FlyWith(const std::string& name, const std::string& option, double value) {
  Flown f{LoadScenario(test::SourcePath("configs/scenarios/" + name + ".yaml")), {}};
  f.scenario.control->controller.options.Set(option, value);
  f.result = RunScenario(f.scenario);
  return f;
}

/// The largest difference of any state component between two flights, sample for sample.
double LargestStateDifference(const Flown& a, const Flown& b) {
  const auto& x = a.result.simulation.samples;
  const auto& y = b.result.simulation.samples;
  EXPECT_EQ(x.size(), y.size());
  double largest = 0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    largest = std::max(largest, (x[i].x - y[i].x).cwiseAbs().maxCoeff());
  return largest;
}

/// A mission nobody ships: tt1-vtol from its gear at the origin, flown for `duration_s` by
/// configs/controllers/`controller`.yaml (with `options` set), its legs the YAML lines `legs`
/// ("      - {type: ...}\n" each).
Flown FlyMission(const std::string& name, const std::string& controller, double duration_s, const std::string& legs,
                 const std::vector<std::pair<std::string, double>>& options = {}) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / (name + ".yaml");
  std::ofstream(file) << "name: " << name << "\nvehicle: " << test::SourcePath("configs/vehicles/tt1-vtol.yaml")
                      << "\nduration_s: " << duration_s << "\ninitial_state: {z: -0.1}\ncontrol:\n  controller: "
                      << test::SourcePath("configs/controllers/" + controller + ".yaml")
                      << "\n  reference:\n    type: mission\n    start_m: [0, 0, -0.1]\n    legs:\n"
                      << legs
                      << "integrator: {type: rk4, dt_s: 0.001}\noutput: {rate_hz: 50}\n"
                         "termination: {ground_altitude_m: 0}\n";
  Flown f{LoadScenario(file.string()), {}};
  for (const auto& [key, value] : options) f.scenario.control->controller.options.Set(key, value);
  f.result = RunScenario(f.scenario);
  return f;
}

/// What every mission flight must do: complete, land within 0.5 m of the point at ≤ 0.5 m/s, and in
/// the forward flight legs keep α ≤ α₀ − 3° where the wing matters. `max_loss`: the altitude a
/// transition may lose (the acceptance: 1.0 m); `max_touchdown`: the touchdown's vertical speed (0.5 m/s).
void ExpectMissionFlown(const Flown& f, double max_loss, double max_touchdown = 0.5) {
  const ScenarioResult& r = f.result;
  ASSERT_EQ(r.simulation.status, SimStatus::kCompleted) << r.simulation.reason;
  ASSERT_TRUE(r.closed_loop && r.closed_loop->mission);
  EXPECT_TRUE(r.closed_loop->metrics.stable) << r.closed_loop->metrics.unstable_reason;
  ASSERT_EQ(f.mission().legs.size(), 6u);
  EXPECT_LE(f.Leg(Type::kTransition).altitude_loss_m, max_loss);
  EXPECT_LE(f.Leg(Type::kBackTransition).altitude_loss_m, max_loss);
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), max_touchdown);
  EXPECT_GE(f.Leg(Type::kTransition).stall_margin_deg, 3.0);
  EXPECT_GE(f.Leg(Type::kCruise).stall_margin_deg, 3.0);
}

TEST(MissionFlight, LqrCorridorFliesTheVtolMission) {
  const Flown f = Fly("vtol-mission");
  ExpectMissionFlown(f, 1.0);
  EXPECT_GE(f.Leg(Type::kBackTransition).stall_margin_deg, 3.0);
  // The land detector disarms kLandedTime after the gear has stopped the descent (the land leg's
  // reference comes to rest 2 cm below the gear's height at its end): from then on the rotors are
  // commanded to 0 and the vehicle sits on its gear.
  ASSERT_TRUE(f.result.closed_loop->disarm_time.has_value());
  const double t_disarm = *f.result.closed_loop->disarm_time;
  EXPECT_GE(t_disarm, f.Leg(Type::kLand).t_end + kLandedTime - 1e-9);
  EXPECT_LE(t_disarm, f.Leg(Type::kLand).t_end + kLandedTime + 0.5);
  {
    const ActuatorLayout layout(f.scenario.vehicle);
    for (const Sample& s : f.result.simulation.samples) {
      if (s.t <= t_disarm + 0.01) continue;
      for (int i = 0; i < 3; ++i) ASSERT_EQ(s.u_cmd[layout.omega(i)], layout[layout.omega(i)].min) << s.t;
    }
    EXPECT_NEAR(f.result.simulation.final_state[2], -0.1, 0.01);  // on the gear
  }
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

// Airframes lqr-corridor was not tuned on (the general case): tt1-vtol 40 % heavier on 8-inch
// propellers, its arms 15 % longer and its wing of the same loading; 20 % lighter; with a 50 % larger
// and a 25 % smaller wing. Each flies the calm mission with the controller designed on it (its
// trims, schedule and gains from that vehicle's numbers): the whole acceptance, and the cruise at the
// mission's 16 m/s, its governor holding nothing back. The larger wing's grid once ended at 8 m/s
// (a min-power trim whose warm start failed read as the top speed): the governor held the cruise
// to 7.2 m/s, the mission 72 s behind, and it never landed.
struct Airframe {
  const char* name;
  double mass_kg, inertia_scale, wing_area_m2, span_m, propeller_m, arm_scale;
};
void PrintTo(const Airframe& a, std::ostream* os) { *os << a.name; }
class MissionOnOtherAirframes : public ::testing::TestWithParam<Airframe> {};
TEST_P(MissionOnOtherAirframes, LqrCorridorFliesTheCalmMission) {
  const Airframe& a = GetParam();
  Flown f{LoadScenario(test::SourcePath("configs/scenarios/vtol-mission.yaml")), {}};
  VehicleParams& v = f.scenario.vehicle;
  v.mass = a.mass_kg;
  for (int i = 0; i < 3; ++i) v.inertia(i, i) *= a.inertia_scale;
  v.wing->area = a.wing_area_m2;
  v.wing->span = a.span_m;
  for (RotorParams& r : v.rotors) {
    r.propeller->diameter = a.propeller_m;
    r.position_B *= a.arm_scale;
  }
  f.result = RunScenario(f.scenario);
  ExpectMissionFlown(f, 1.0);  // measured: losses 0.11-0.25 m, margins 6.7-7.7 deg, landed within 0.0005 m
  EXPECT_GE(f.Leg(Type::kBackTransition).stall_margin_deg, 3.0);
  EXPECT_LT(f.result.closed_loop->reference_delay, 1.0);  // measured: 0 s
}
INSTANTIATE_TEST_SUITE_P(Vehicles, MissionOnOtherAirframes,
                         ::testing::Values(Airframe{"heavy", 1.4, 1.6, 0.28, 0.9, 0.2032, 1.15},
                                           Airframe{"light", 0.8, 0.8, 0.20, 0.76, 0.1778, 1.0},
                                           Airframe{"large_wing", 1.0, 1.1, 0.30, 0.95, 0.1778, 1.0},
                                           Airframe{"small_wing", 1.0, 1.0, 0.15, 0.66, 0.1778, 1.0}),
                         [](const ::testing::TestParamInfo<Airframe>& i) { return std::string(i.param.name); });

TEST(MissionFlight, LqrCorridorCrabsIntoTheCrosswindWithoutSideslip) {
  // 5 m/s from the west across the cruise's first leg (north at 16 m/s over the ground): on the wing
  // the heading is the air velocity's, atan2(−5, 16) = −17.35° (a crab), so the wing flies without
  // sideslip and the two front rotors at one speed; with the track's heading (`heading: reference`)
  // the weathervane and the feedback fought, at 11° of heading with the rotors at 960 and 627 rad/s.
  const Flown f = Fly("vtol-mission-crosswind5");
  const LegMetrics& cruise = f.Leg(Type::kCruise);
  const ActuatorLayout layout(f.scenario.vehicle);
  const double crab = std::atan2(-5.0, 16.0);
  int checked = 0;
  for (const Sample& s : f.result.simulation.samples) {
    if (s.t < cruise.t_start + 2 || s.t > cruise.t_start + 8) continue;  // the straight north leg
    EXPECT_NEAR(s.x[8], crab, 0.5 * M_PI / 180) << s.t;
    const double w_l = s.u_actual[layout.omega(kLeft)], w_r = s.u_actual[layout.omega(kRight)];
    EXPECT_LT(std::abs(w_l - w_r), 0.01 * w_l) << s.t;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(MissionFlight, LqrCorridorFliesAMissionPlannedForAStrongWindAndLandsIntoIt) {
  // 8 m/s from the north, planned for it (airspeeds along the track, the approach into the wind):
  // the whole acceptance for the flight and the landing. On its gear the land detector stops the
  // rotors; without it, still flying in that wind, it rocked by ±4° at 1 Hz and the final window's
  // "stable" criterion (body rates ≤ 1 rad/s) failed. Now it sits still in the wind.
  const Flown f = Fly("vtol-mission-planned-wind8");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  EXPECT_TRUE(f.result.closed_loop->metrics.stable) << f.result.closed_loop->metrics.unstable_reason;
  ASSERT_TRUE(f.result.closed_loop->disarm_time.has_value());
  EXPECT_LE(f.Leg(Type::kTransition).altitude_loss_m, 1.0);
  EXPECT_LE(f.Leg(Type::kBackTransition).altitude_loss_m, 1.0);
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), 0.5);
  for (const Type t : {Type::kTransition, Type::kCruise, Type::kBackTransition})
    EXPECT_GE(f.Leg(t).stall_margin_deg, 3.0) << ToString(t);
  for (const Sample& s : f.result.simulation.samples) {
    if (s.t <= f.result.simulation.samples.back().t - 5) continue;
    EXPECT_LT(std::abs(s.x[6]), 0.1 * M_PI / 180) << s.t;  // measured: 0.002°
    EXPECT_LT(s.x.tail<3>().norm(), 0.01) << s.t;          // measured: 4e-4 rad/s
  }
}

TEST(MissionFlight, TheSameWindUnplannedTurnsIntoItInTheHoverAndLandsOnThePoint) {
  // vtol-mission-wind8-unplanned: vtol-mission-planned-wind8's 8 m/s north wind on the calm mission's
  // plan (ground speeds, the back-transition heading south-west, the hover and the landing heading
  // 198.8°): in that tailwind the wing is a weathervane the wrong way round, beyond the hover's yaw
  // authority (differential tilt). lqr-corridor's weathervane turns the hover into the wind the rotors
  // lean against; without it (`weathervane_gain_1_s: 0`) the vehicle turns sideways to the wind and
  // drifts 133 m downwind.
  Flown f = Fly("vtol-mission-wind8-unplanned");
  ExpectMissionFlown(f, 1.0);  // measured: 0.64 m and 0.44 m lost, landed 0.19 m off at 0.36 m/s
  // On the gear, disarmed: the nose into the wind (north), within 5° (measured: 0.3°).
  EXPECT_LT(std::abs(WrapAngle(f.result.simulation.samples.back().x[8])), 5 * M_PI / 180);
  // The plan's 16 m/s over the ground into the wind is 24 m/s through the air, the fastest trim: the
  // airspeed governor slows the reference's clock to hold 90 % of it, 21.6 m/s (measured: at most
  // 22.5 m/s in the transition and the cruise, 3.2 s behind the plan; 24.0 m/s without it).
  const auto max_airspeed = [](const Flown& flown) {
    double v = 0;
    for (const Sample& s : flown.result.simulation.samples)
      if (s.t >= flown.Leg(Type::kTransition).t_start && s.t <= flown.Leg(Type::kCruise).t_end)
        v = std::max(v, PitotAirspeed(s.x, s.wind_N));
    return v;
  };
  EXPECT_LT(max_airspeed(f), 23.0);
  EXPECT_GT(f.result.closed_loop->reference_delay, 1.0);
  Flown ungoverned = f;
  ungoverned.scenario.control->controller.options.Set("governor_airspeed_fraction", 0.0);
  ungoverned.result = RunScenario(ungoverned.scenario);
  ASSERT_TRUE(ungoverned.result.closed_loop && ungoverned.result.closed_loop->mission);
  EXPECT_GT(max_airspeed(ungoverned), 23.8);
  EXPECT_EQ(ungoverned.result.closed_loop->reference_delay, 0.0);

  f.scenario.control->controller.options.Set("weathervane_gain_1_s", 0.0);
  f.result = RunScenario(f.scenario);
  ASSERT_TRUE(f.result.closed_loop && f.result.closed_loop->mission);
  // It never lands: it ends skimming the ground 0.4 m up, drifting downwind, 177 m from the point.
  EXPECT_TRUE(std::isnan(f.mission().landing_error_m));
  const Vector12<double>& end = f.result.simulation.samples.back().x;
  EXPECT_GT(std::hypot(end[0] - 0.0, end[1] - 300.0), 50.0);  // the landing point: (0, 300)
  EXPECT_LT(end[2], -0.2);                                   // in the air (it rests at z = −0.1 m)
}

TEST(MissionFlight, ALandLegWithADescentGateLandsOverThePoint) {
  // vtol-mission-wind8-unplanned's back-transition ends downwind of the point, in the tailwind, and
  // the land leg descends while the vehicle flies back (landed 0.19 m off, the test above). With
  // `descend_within_m: 2` the descent waits in the air while it is more than 2 m off, until within
  // 1 m, and the land detector does not disarm there: it lands closer, later.
  const std::string file = test::SourcePath("configs/scenarios/vtol-mission-wind8-unplanned.yaml");
  std::ifstream in(file);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string land = "{type: land, altitude_m: 0.08}";
  ASSERT_NE(text.find(land), std::string::npos);
  text.replace(text.find(land), land.size(), "{type: land, altitude_m: 0.08, descend_within_m: 2}");
  text.replace(text.find("duration_s: 190"), 15, "duration_s: 230");
  Flown gated{LoadScenarioFromText(text, "gated.yaml", test::SourcePath("configs/scenarios")), {}};
  gated.result = RunScenario(gated.scenario);
  ExpectMissionFlown(gated, 1.0);
  const Flown plain = Fly("vtol-mission-wind8-unplanned");
  EXPECT_LT(gated.mission().landing_error_m, 0.05);  // measured 0.014 m (0.19 m without the gate)
  EXPECT_LT(gated.mission().landing_error_m, 0.5 * plain.mission().landing_error_m);
  // The wait: the reference held back longer (measured 21.6 s more than the governor's 3.2 s) ...
  EXPECT_GT(gated.result.closed_loop->reference_delay, plain.result.closed_loop->reference_delay + 10);
  // ... while the vehicle was more than 1 m off the point: when the descent went on below 15 m (5 m
  // into the 20-m descent), it was within 1 m.
  const Eigen::Vector2d point(0, 300);
  for (const Sample& s : gated.result.simulation.samples)
    if (s.t >= gated.Leg(Type::kLand).t_start && s.t <= gated.Leg(Type::kLand).t_end && -s.x[2] < 15 && -s.x[2] > 1)
      EXPECT_LT((s.x.head<2>() - point).norm(), 1.0) << s.t;
  // Disarmed on the gear, not in the air while waiting.
  ASSERT_TRUE(gated.result.closed_loop->disarm_time.has_value());
  EXPECT_NEAR(gated.result.simulation.final_state[2], -0.1, 0.01);
}

TEST(MissionFlight, TheLandDetectorDisarmsWhereverTheLandLegEnds) {
  // The calm mission with the back-transition stopping where its deceleration takes it (no to_m):
  // the land leg then ends at 148.5 s with the reference's vertical speed at a rounding residue
  // (−2.2e-16 m/s) instead of exactly 0, and a land detector that asked for exact rest never
  // disarmed (the run's last 16 s on the gear with the rotors spinning).
  std::string text;
  {
    std::ifstream in(test::SourcePath("configs/scenarios/vtol-mission.yaml"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto replace = [&text](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  const std::string to = "to_m: [0, 300], ";
  ASSERT_NE(text.find(to), std::string::npos);
  replace(to, "");
  replace("../", test::SourcePath("configs") + "/");
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "vtol-mission-no-to.yaml";
  std::ofstream(file) << text;
  Flown f{LoadScenario(file.string()), {}};
  f.result = RunScenario(f.scenario);
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  ASSERT_TRUE(f.result.closed_loop->disarm_time.has_value());
  EXPECT_GE(*f.result.closed_loop->disarm_time, f.Leg(Type::kLand).t_end + kLandedTime - 1e-9);
  EXPECT_LE(*f.result.closed_loop->disarm_time, f.Leg(Type::kLand).t_end + kLandedTime + 0.5);
}

TEST(MissionFlight, LqrCorridorCruisesAtTheTopOfItsScheduleWithTheServoLags) {
  // A cruise at 22 m/s (tt1-vtol's fastest trim is 24 m/s): designed without the actuators, the
  // schedule's gains there drove a 6-Hz elevon-servo mode (the 50-ms servo lag, the rate limit) that
  // grew from t ≈ 45 s and ended in a ground impact; min_lagged_damping (0.2, the default) redesigns
  // such points with heavier elevon weights until the loop with the lags is damped.
  Flown f = FlyMission("vtol-cruise-22", "lqr-corridor", 200,
                       "      - {type: takeoff, altitude_m: 20}\n"
                       "      - {type: transition, airspeed_m_s: 22, heading_deg: 0}\n"
                       "      - {type: cruise, waypoints_m: [[800, 0]]}\n"
                       "      - {type: back-transition}\n"
                       "      - {type: land, altitude_m: 0.08}\n");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  EXPECT_LE(f.Leg(Type::kTransition).altitude_loss_m, 1.0);     // measured: 0.27 m
  EXPECT_LE(f.Leg(Type::kBackTransition).altitude_loss_m, 1.0);  // measured: 0.17 m
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  f.scenario.control->controller.options.Set("min_lagged_damping", 0.0);
  f.result = RunScenario(f.scenario);
  EXPECT_EQ(f.result.simulation.status, SimStatus::kGroundImpact);  // measured: at t = 62.6 s
}

TEST(MissionFlight, LqrCorridorsGustMarginLowersTheTrimsAlphaAndIsAnErrorWhereItLeavesNoWing) {
  // gust_margin_m_s w: where the wing matters the trims' α stays a further atan(w/V) below the stall.
  // The calm mission's least stall margin, 7.0° without it, is 9.7° with 0.5 m/s (measured); at
  // 1.5 m/s the trims at 4.72 m/s (the speed from which the wing matters) would need α ≤ α₀ − 25.6°
  // and there is none, so the grid would end below the 10.5 m/s where the wing takes the weight: the
  // mission then never reached its cruise (the governor held its clock), so that is an error.
  Flown f = Fly("vtol-mission");
  const double without = f.mission().MinForwardFlightStallMargin();
  EXPECT_NEAR(without, 7.0, 0.1);
  f.scenario.control->controller.options.Set("gust_margin_m_s", 0.5);
  f.result = RunScenario(f.scenario);
  ExpectMissionFlown(f, 1.0);
  EXPECT_GT(f.mission().MinForwardFlightStallMargin(), without + 2.0);
  f.scenario.control->controller.options.Set("gust_margin_m_s", 1.5);
  try {
    (void)RunScenario(f.scenario);
    ADD_FAILURE() << "gust_margin_m_s 1.5 was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const char* piece : {"gust_margin_m_s", "at 4.72 m/s", "leaves no min-power trim there", "below the 10.5 m/s"})
      EXPECT_NE(what.find(piece), std::string::npos) << "no '" << piece << "' in: " << what;
  }
}

TEST(MissionFlight, BeforeTheTransitionTheWeathervaneTurnsAtMostNinetyDegrees) {
  // 8 m/s from the south on the still-air plan: the take-off and its hover, heading north for the
  // transition, are in a tailwind. The mission leaves the heading free only after its last transition
  // (heading_free), so before it the weathervane turns at most 90° (weathervane_max_offset_deg) and
  // the transition leaves within reach of its heading (measured: 0.66 m lost, landed 0.02 m off).
  // With the heading free there too (before heading_free), the transition began with a 180° turn,
  // rolled to 74° and lost 7.5 m.
  Flown f = Fly("vtol-mission-wind8-unplanned");
  f.scenario.wind.constant_N = Eigen::Vector3d(8, 0, 0);
  f.result = RunScenario(f.scenario);
  ExpectMissionFlown(f, 1.0);
  EXPECT_LT(f.result.closed_loop->metrics.max_attitude_deg, 45.0);  // measured: 31°
}

TEST(MissionFlight, TheWeathervaneLeavesTheCalmMissionAlone) {
  // In calm air the rotors lean against nothing: below 3 % of the weight (`weathervane_min_force`) the
  // heading stays the reference's, and the flight is the one without the weathervane, sample for sample.
  EXPECT_EQ(LargestStateDifference(Fly("vtol-mission"), FlyWith("vtol-mission", "weathervane_gain_1_s", 0.0)), 0.0);
}

TEST(MissionFlight, LqrCorridorInModerateTurbulenceMeetsTheAltitudeAcceptanceWithTheGustPitch) {
  // A 6 m/s headwind with moderate Dryden turbulence (σ_w 1.5 m/s, slow at this mean wind; this seed):
  // it completes and lands on the point, softly, with the airspeed governor holding the reference back
  // in the headwind's gusts. With the gust pitch (gust_pitch_max_deg 10: the nose follows the air,
  // the vertical gust estimated from the vertical acceleration the model does not predict) both
  // transitions lose less than the acceptance's 1.0 m; without it the back-transition loses 1.98 m.
  // Gusts faster than the observer and the pitch loop still take α within 3° of the stall
  // (docs/CONTROL.md): the acceptance's stall margin is not met.
  const Flown f = Fly("vtol-mission-headwind6-turbulence");
  const ScenarioResult& r = f.result;
  ASSERT_EQ(r.simulation.status, SimStatus::kCompleted) << r.simulation.reason;
  ASSERT_TRUE(r.closed_loop && r.closed_loop->mission);
  EXPECT_TRUE(r.closed_loop->metrics.stable) << r.closed_loop->metrics.unstable_reason;
  EXPECT_LE(f.Leg(Type::kTransition).altitude_loss_m, 1.0);      // measured: 0.87 m
  EXPECT_LE(f.Leg(Type::kBackTransition).altitude_loss_m, 1.0);  // measured: 0.45 m
  EXPECT_LE(f.mission().landing_error_m, 0.5);                   // measured: 0.16 m
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), 0.5);     // measured: 0.31 m/s
  EXPECT_GT(r.closed_loop->reference_delay, 1.0);                // measured: 3.05 s
  double margin = 1e9;
  for (const Type t : {Type::kTransition, Type::kCruise, Type::kBackTransition})
    margin = std::min(margin, f.Leg(t).stall_margin_deg);
  EXPECT_LT(margin, 3.0);   // measured: 1.1°
  EXPECT_GT(margin, -3.0);  // −8.4° without the gust pitch
  const Flown without = FlyWith("vtol-mission-headwind6-turbulence", "gust_pitch_max_deg", 0.0);
  ASSERT_EQ(without.result.simulation.status, SimStatus::kCompleted) << without.result.simulation.reason;
  EXPECT_GT(without.Leg(Type::kBackTransition).altitude_loss_m, 1.5);  // measured: 1.98 m
  EXPECT_LT(without.Leg(Type::kBackTransition).stall_margin_deg, -5.0);  // measured: −8.4°
}

TEST(MissionFlight, TheGustPitchBarelyMovesTheCalmMission) {
  // In calm air the model is the plant's and explains every acceleration: the gust estimate stays
  // within millimetres per second of zero (the horizontal wind estimate's errors in the turns), and
  // the flight is the one without the gust pitch to within a few centimetres in any state (SI).
  const Flown with = Fly("vtol-mission"), without = FlyWith("vtol-mission", "gust_pitch_max_deg", 0.0);
  EXPECT_LT(LargestStateDifference(with, without), 0.05);  // measured: 0.027
  EXPECT_NEAR(with.Leg(Type::kBackTransition).altitude_loss_m, without.Leg(Type::kBackTransition).altitude_loss_m, 0.01);
}

TEST(MissionFlight, LqrCorridorWithADegradedTailMeetsTheAcceptanceWithThePitchRelief) {
  // The back rotor at 60 % (the controller does not know), below the 65.9 % a level hover needs of
  // it: the hover then needs the nose up (24.4° with the back rotor at its top speed, more with any
  // margin). With the pitch relief (back_rotor_top_max_pitch_error_deg 10: while the back rotor is at
  // its top and the front ones are not, the hover's pitch bound is 10°, not 2°) the nose rises and
  // the front rotors carry the weight: every transition within 1.0 m (measured 0.03 and 0.78 m), 3°
  // from the stall (3.6°, in the forward transition, which starts from the nose-up hover), landed
  // 0.13 m from the point at 0.17 m/s. Without it the design holds the pitch with the front rotors'
  // lift: the take-off's hover sags 6 m below the reference and the back-transition loses 1.90 m
  // (docs/control-lqr.md "The pitch relief").
  const Flown f = Fly("vtol-mission-degraded-tail");
  ExpectMissionFlown(f, 1.0);
  EXPECT_GE(f.Leg(Type::kBackTransition).stall_margin_deg, 3.0);  // measured 6.3°
  EXPECT_GT(f.Leg(Type::kHover).entry_altitude_m, 19.0);           // measured 19.5 m (the leg's 20 m)
  const Flown without = FlyWith("vtol-mission-degraded-tail", "back_rotor_top_max_pitch_error_deg", 0.0);
  ExpectMissionFlown(without, 2.5);
  EXPECT_GT(without.Leg(Type::kBackTransition).altitude_loss_m, 1.5);  // measured 1.90 m
  EXPECT_LT(without.Leg(Type::kHover).entry_altitude_m, 16.0);        // measured 14.1 m
}

TEST(MissionFlight, ThePitchReliefLeavesTheCalmMissionAlone) {
  // With every rotor as built the back rotor never reaches its top speed with the front ones to
  // spare: the flight is the one without the relief, sample for sample.
  EXPECT_EQ(LargestStateDifference(Fly("vtol-mission"), FlyWith("vtol-mission", "back_rotor_top_max_pitch_error_deg", 0.0)),
            0.0);
}

TEST(MissionFlight, LqrCorridorKeepsItsStallMarginWithALargerWing) {
  // tt1-vtol with a 30 % larger wing (0.26 m², 0.90 m span): the speed from which the wing matters
  // falls from 4.72 to 4.14 m/s. With grid points only every 2 m/s the trim interpolated just above
  // it had the 4-m/s point's free α, and the calm back-transition came within 2.5° of the stall; the
  // grid's point just above that speed keeps 6.4° (measured).
  std::ifstream in(test::SourcePath("configs/vehicles/tt1-vtol.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"area_m2: 0.20 ", "area_m2: 0.26 "},
                                 {"span_m: 0.76 ", "span_m: 0.90 "}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "tt1-vtol-larger-wing.yaml";
  std::ofstream(file) << text;
  Flown f{LoadScenario(test::SourcePath("configs/scenarios/vtol-mission.yaml")), {}};
  f.scenario.vehicle = LoadVehicle(file.string());
  ASSERT_NEAR(f.scenario.vehicle.wing->area, 0.26, 1e-12);
  f.result = RunScenario(f.scenario);
  ExpectMissionFlown(f, 1.0);
  EXPECT_GE(f.Leg(Type::kBackTransition).stall_margin_deg, 3.0);  // measured 6.4°
}

TEST(MissionFlight, LqrCorridorsMomentObserverHoldsTheHoverLevelWithAWeakBackRotor) {
  // The back rotor at 80 % of the model's thrust: the hover's moment balance needs the same thrust
  // of it, so its speed is the nominal hover's / √0.8 (950.41 rad/s: 1062.6 rad/s). Without the
  // observer the LQR finds that moment through a pitch error (measured 1.14°); with it (cancelling
  // what the model does not predict of the rates' change) the hover stays level (0.02°).
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "weak-tail-hover.yaml";
  std::ofstream(file) << "name: weak-tail-hover\nvehicle: " << test::SourcePath("configs/vehicles/tt1-vtol.yaml")
                      << "\nduration_s: 40\ninitial_state: {z: -0.1}\ncontrol:\n  controller: "
                      << test::SourcePath("configs/controllers/lqr-corridor.yaml")
                      << "\n  reference: {type: mission, start_m: [0, 0, -0.1], legs: [{type: takeoff, altitude_m: 10},"
                         " {type: hover, duration_s: 30}]}\nfaults: {rotor_thrust_scale: [1, 1, 0.8]}\n"
                         "integrator: {type: rk4, dt_s: 0.001}\noutput: {rate_hz: 10}\ntermination: {ground_altitude_m: 0}\n";
  Scenario s = LoadScenario(file.string());
  ASSERT_EQ(s.control->controller.options.Number("moment_observer_s", 0), 1.0);  // the shipped file's
  const ScenarioResult with = RunScenario(s);
  s.control->controller.options.Set("moment_observer_s", 0.0);
  const ScenarioResult without = RunScenario(s);
  for (const ScenarioResult* r : {&with, &without}) {
    ASSERT_EQ(r->simulation.status, SimStatus::kCompleted) << r->simulation.reason;
    const Vector12<double>& x = r->simulation.final_state;
    EXPECT_NEAR(x[2], -10.0, 0.01);             // on the reference: the integrals hold the position
    EXPECT_NEAR(x.head<2>().norm(), 0.0, 0.01);
  }
  EXPECT_LT(std::abs(with.simulation.final_state[7]) * kRadToDeg, 0.1);
  EXPECT_GT(std::abs(without.simulation.final_state[7]) * kRadToDeg, 0.8);
  const ActuatorLayout layout(s.vehicle);
  const double omega_b = with.simulation.samples.back().u_actual[layout.omega(kBack)];
  EXPECT_NEAR(omega_b, 950.41 / std::sqrt(0.8), 0.005 * omega_b);  // 0.5 %: the fronts' tilt for the yaw differs
}

}  // namespace
}  // namespace tiltrotor

namespace tiltrotor {
namespace {

/// The mission flown by px4-style instead of the scenario's own controller.
Flown FlyPx4(const std::string& name, const std::string& p1 = "plan") {
  Flown f{LoadScenario(test::SourcePath("configs/scenarios/" + name + ".yaml")), {}};
  f.scenario.control->controller = LoadController(test::SourcePath("configs/controllers/px4-style.yaml"));
  f.scenario.control->controller.options.Set("p1", p1);
  f.result = RunScenario(f.scenario);
  return f;
}

std::vector<std::string> Modes(const Flown& f) {
  std::vector<std::string> modes;
  for (const ModeChange& m : f.result.closed_loop->stats.modes) modes.push_back(m.mode);
  return modes;
}

TEST(MissionFlight, Px4StyleFliesTheCalmMissionThroughItsModes) {
  // The anchor: PX4's mode machine, each switch where the reference's phase or the airspeed says so.
  const Flown f = FlyPx4("vtol-mission");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  EXPECT_EQ(Modes(f), (std::vector<std::string>{"MC", "FRONT_P1", "FRONT_P2", "FW", "BACK", "MC"}));
  const auto& modes = f.result.closed_loop->stats.modes;
  const auto& spans = dynamic_cast<const MissionReference&>(*f.scenario.control->reference).spans();
  EXPECT_EQ(modes[0].t, 0.0);
  EXPECT_NEAR(modes[1].t, spans[2].t_start, 0.01);  // the transition leg begins: FRONT_P1
  EXPECT_GE(modes[2].t - modes[1].t, 5.0);          // P1 lasts at least vt_f_trans_dur
  EXPECT_NEAR(modes[3].t - modes[2].t, 1.0, 0.01);  // P2: vt_trans_p2_dur
  EXPECT_NEAR(modes[4].t, spans[4].t_start, 0.01);  // the back-transition leg: BACK
  EXPECT_NEAR(modes[5].t, spans[5].t_start, 0.01);  // hovering again: MC
  // It completes the mission and lands on the point; its back transition loses more than
  // lqr-corridor's (docs/CONTROL.md has both), less than its 20 m quad-chute limit.
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), 0.5);
  EXPECT_GT(f.Leg(Type::kBackTransition).altitude_loss_m, 1.0);
  EXPECT_LT(f.Leg(Type::kBackTransition).altitude_loss_m, 5.0);
  // FW on the wing: the tilts at 90°, the tail stopped, the cruise at the airplane's power.
  const ActuatorLayout layout(f.scenario.vehicle);
  for (const Sample& s : f.result.simulation.samples) {
    if (s.t < spans[3].t_start + 5 || s.t > spans[3].t_start + 8) continue;
    EXPECT_NEAR(s.u_actual[layout.tilt(0)], M_PI / 2, 0.02) << s.t;
    EXPECT_LT(s.u_actual[layout.omega(kBack)], 1.0) << s.t;
  }
  EXPECT_NEAR(f.Leg(Type::kCruise).mean_power_W, 41.6, 0.15 * 41.6);
}

TEST(MissionFlight, Px4StyleWithPx4sP1LosesAltitudeInTheForwardTransitionAndFollowsThePath) {
  // `p1: px4`, PX4's front transition: the tilt alone takes the vehicle to vt_arsp_trans (13 m/s) in
  // 5.6 s at a level attitude (measured: θ from −3.6° to 0°, |φ| ≤ 0.7°), far ahead of the mission's
  // timed plan (its speed plan is at 2 m/s then: measured 22 m ahead of it), and the forward
  // transition loses 1.5 m (`p1: plan` 0.01 m, lqr-corridor 0.2 m): the rotors tilted to 40° carry the
  // weight alone until the wing lifts, at up to 1146 of their 1171 rad/s, and P2 stops the tail rotor.
  const Flown f = FlyPx4("vtol-mission", "px4");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  EXPECT_EQ(Modes(f), (std::vector<std::string>{"MC", "FRONT_P1", "FRONT_P2", "FW", "BACK", "MC"}));
  const auto& modes = f.result.closed_loop->stats.modes;
  // The legs' flight times are on the reference's clock, which the path follower runs.
  EXPECT_NEAR(modes[1].t, f.Leg(Type::kTransition).t_start, 0.01);
  EXPECT_NEAR(modes[4].t, f.Leg(Type::kBackTransition).t_start, 0.01);
  EXPECT_NEAR(modes[5].t, f.Leg(Type::kLand).t_start, 0.01);
  const auto& S = f.result.simulation.samples;
  const auto p2 = std::find_if(S.begin(), S.end(), [&](const Sample& s) { return s.t >= modes[2].t; });
  ASSERT_NE(p2, S.end());
  EXPECT_GE(modes[2].t - modes[1].t, 5.0);  // P1 lasts at least vt_f_trans_dur
  EXPECT_LT(modes[2].t - modes[1].t, 6.0);
  EXPECT_GT(p2->x[0] - f.scenario.control->reference->At(p2->t).p_N.x(), 15.0);
  for (auto s = S.begin(); s != p2; ++s) {
    if (s->t < modes[1].t) continue;
    EXPECT_LT(std::abs(s->x[7]), 5 * kDegToRad) << s->t;
    EXPECT_LT(std::abs(s->x[6]), 2 * kDegToRad) << s->t;
  }
  EXPECT_GT(f.Leg(Type::kTransition).altitude_loss_m, 1.0);
  EXPECT_LT(f.Leg(Type::kTransition).altitude_loss_m, 2.0);
  // In FW it follows the path, not the plan's time: the reference point it is given stays within 5 m
  // of it (measured: 4.0 m, L1's cross-track overshoot out of the first corner); the run ends with the
  // reference 5.9 s ahead of the flight time.
  const std::vector<ReferenceSample>& ref = f.result.closed_loop->reference;
  ASSERT_EQ(ref.size(), S.size());
  for (std::size_t i = 0; i < S.size(); ++i)
    if (S[i].t > modes[3].t + 3 && S[i].t < modes[4].t) {
      EXPECT_LT((S[i].x.head<2>() - ref[i].p_N.head<2>()).norm(), 5.0) << S[i].t;
    }
  EXPECT_LT(f.result.closed_loop->reference_delay, -5.0);
  EXPECT_LE(f.mission().landing_error_m, 0.5);
}

TEST(MissionFlight, Px4StyleWithPx4sP1AndADegradedTailFliesBackwardIntoTheGround) {
  // The back rotor at 60 %: the hover already flies at 18° of pitch with the back rotor at its top
  // speed. PX4's P1 holds no position: as the rotors tilt on, the weak tail cannot hold the attitude
  // level, the vehicle pitches up to 40°, flies backward and sinks into the ground 4.3 s into P1,
  // before the quad-chute's 45° of pitch or 20 m of altitude loss. `p1: plan` (the shipped file's)
  // loses 8.5 m, quad-chutes and lands where it aborted (the test below).
  const Flown f = FlyPx4("vtol-mission-degraded-tail", "px4");
  EXPECT_EQ(f.result.simulation.status, SimStatus::kGroundImpact);
  ASSERT_EQ(Modes(f), (std::vector<std::string>{"MC", "FRONT_P1"}));
  const double p1 = f.result.closed_loop->stats.modes[1].t;
  EXPECT_LT(f.result.simulation.t_final - p1, 5.0);
  double max_pitch = 0, min_u = 0;
  for (const Sample& s : f.result.simulation.samples) {
    if (s.t < p1) continue;
    max_pitch = std::max(max_pitch, s.x[7]);
    min_u = std::min(min_u, s.x[3]);
  }
  EXPECT_GT(max_pitch, 30 * kDegToRad);  // measured: 39.7°
  EXPECT_LT(max_pitch, 45 * kDegToRad);  // vt_fw_qc_p_deg
  EXPECT_LT(min_u, -10.0);               // backward, measured: −13 m/s
}

TEST(MissionFlight, Px4StyleAlignsItsHeadingBeforeTheTransition) {
  // A transition east from a take-off facing north: the leg turns in place first (90° at 45°/s). P1
  // began with the leg and tilted the rotors forward in the turn: the heading swung 40° past the
  // leg's, the airspeed never reached vt_arsp_trans and the timeout quad-chuted it 15 s later. As
  // PX4's take-off aligns the heading before it transitions, P1 now waits for the turn and a heading
  // within mis_yaw_err (12°).
  const Flown f = FlyMission("vtol-mission-east", "px4-style", 130,
                             "      - {type: takeoff, altitude_m: 20}\n"
                             "      - {type: transition, airspeed_m_s: 16, heading_deg: 90}\n"
                             "      - {type: cruise, waypoints_m: [[0, 400]]}\n"
                             "      - {type: back-transition, to_m: [0, 600]}\n"
                             "      - {type: land, altitude_m: 0.08}\n");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  ASSERT_EQ(Modes(f), (std::vector<std::string>{"MC", "FRONT_P1", "FRONT_P2", "FW", "BACK", "MC"}));
  // P1 begins after the turn in place (90° at ≤ 45°/s takes more than 2 s), with the heading on the leg's.
  const double p1 = f.result.closed_loop->stats.modes[1].t;
  EXPECT_GT(p1, f.Leg(Type::kTransition).t_start + 2.0);  // measured: 2.94 s after the leg began
  const auto& S = f.result.simulation.samples;
  const auto at = std::find_if(S.begin(), S.end(), [&](const Sample& s) { return s.t >= p1; });
  ASSERT_NE(at, S.end());
  EXPECT_LT(std::abs(WrapAngle(at->x[8] - 90 * kDegToRad)), 12 * kDegToRad);
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  EXPECT_LE(f.Leg(Type::kTransition).altitude_loss_m, 1.0);  // measured: 0.04 m
}

TEST(MissionFlight, Px4StylesYawTimeoutStartsTheTransitionUnaligned) {
  // PX4's MIS_YAW_TMT (`mis_yaw_tmt_s`): P1 waits for the heading at most that long after the leg's
  // turn in place. With mis_yaw_err at 0.1°, which the hover reaches 0.21 s after the turn, a
  // 0.05-s timeout starts P1 then, unaligned; without one (−1, PX4's default) P1 waits for the heading.
  const std::string legs = "      - {type: takeoff, altitude_m: 20}\n"
                           "      - {type: transition, airspeed_m_s: 16, heading_deg: 90}\n"
                           "      - {type: cruise, waypoints_m: [[0, 400]]}\n"
                           "      - {type: back-transition, to_m: [0, 600]}\n"
                           "      - {type: land, altitude_m: 0.08}\n";
  const Flown timed = FlyMission("vtol-mission-east-tmt", "px4-style", 130, legs,
                                 {{"mis_yaw_err_deg", 0.1}, {"mis_yaw_tmt_s", 0.05}});
  const Flown waits = FlyMission("vtol-mission-east-err", "px4-style", 130, legs, {{"mis_yaw_err_deg", 0.1}});
  // The turn in place ends where the reference's heading rate comes to rest.
  const Reference& ref = *timed.scenario.control->reference;
  double turn_end = timed.Leg(Type::kTransition).t_start;
  while (std::abs(ref.At(turn_end).psi_rate) > 1e-9 || ref.At(turn_end).psi == ref.At(turn_end - 0.01).psi)
    turn_end += 0.001;
  for (const Flown* f : {&timed, &waits}) {
    ASSERT_EQ(f->result.simulation.status, SimStatus::kCompleted) << f->result.simulation.reason;
    ASSERT_GE(f->result.closed_loop->stats.modes.size(), 2u);
    EXPECT_EQ(f->result.closed_loop->stats.modes[1].mode, "FRONT_P1");
  }
  const double p1_timed = timed.result.closed_loop->stats.modes[1].t - turn_end;
  const double p1_waits = waits.result.closed_loop->stats.modes[1].t - turn_end;
  EXPECT_NEAR(p1_timed, 0.05, 0.005);  // one 250-Hz period
  EXPECT_GT(p1_waits, 0.15);           // measured: 0.21 s
}

TEST(MissionFlight, Px4StyleCompletesTheStrongHeadwindMission) {
  const Flown f = FlyPx4("vtol-mission-headwind12");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  EXPECT_EQ(Modes(f), (std::vector<std::string>{"MC", "FRONT_P1", "FRONT_P2", "FW", "BACK", "MC"}));
  EXPECT_LE(f.mission().landing_error_m, 0.5);
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), 0.5);
}

// docs/CONTROL.md's px4-style rows of the two 8 m/s north-wind missions (not in the benchmark for
// that): the forward transition holds, the back-transition (downwind at 24 m/s over the ground in the
// planned one, into a tailwind hover in the unplanned one) ends in a ground impact, far from the point.
class Px4StrongWind : public ::testing::TestWithParam<const char*> {};
TEST_P(Px4StrongWind, CrashesInTheBackTransition) {
  const Flown f = FlyPx4(GetParam());
  EXPECT_EQ(f.result.simulation.status, SimStatus::kGroundImpact);
  EXPECT_LT(f.Leg(Type::kTransition).altitude_loss_m, 1.0);        // measured: 0.23 m and 0.68 m
  EXPECT_GT(f.Leg(Type::kBackTransition).altitude_loss_m, 10.0);   // measured: 19.7 m and 19.1 m
}
INSTANTIATE_TEST_SUITE_P(MissionFlight, Px4StrongWind,
                         ::testing::Values("vtol-mission-planned-wind8", "vtol-mission-wind8-unplanned"));

TEST(MissionFlight, Px4StyleHoldsTheLandLegsAltitudeUntilOverThePointInTurbulence) {
  // The back transition in turbulence ends ~90 m short of the landing point: MC then holds the
  // altitude it had when the land leg's reference went below it until within 2 m of the point. The
  // hold is latched once; it had followed the vehicle up with every gust that lifted it, and in
  // moderate turbulence ratcheted up from 20 to 30.8 m in 55 s (measured, with the land leg's
  // reference descending to the ground). Measured with the latch: at most 0.43 m above the entry.
  const Flown f = FlyPx4("vtol-mission-headwind6-turbulence");
  const std::vector<std::string> modes = Modes(f);
  ASSERT_EQ(modes.back(), "MC");
  const double t_mc = f.result.closed_loop->stats.modes.back().t;
  const auto& S = f.result.simulation.samples;
  const auto entry = std::find_if(S.begin(), S.end(), [&](const Sample& s) { return s.t >= t_mc; });
  ASSERT_NE(entry, S.end());
  const Eigen::Vector2d point = f.scenario.control->reference->At(S.back().t).p_N.head<2>();
  ASSERT_GT((entry->x.head<2>() - point).norm(), 50.0);  // the premise: it ends the back transition far off
  double rise = 0;
  for (auto s = entry; s != S.end(); ++s)
    if ((s->x.head<2>() - point).norm() > 2) rise = std::max(rise, entry->x[2] - s->x[2]);
  EXPECT_LT(rise, 1.0);
}

TEST(MissionFlight, Px4StyleQuadchutesWithADegradedTailAndLandsWhereItAborted) {
  // The back rotor at 60 %: the forward transition loses altitude and attitude, the quad-chute
  // aborts to hover over the point where it happened and lands there, upright and slowly.
  const Flown f = FlyPx4("vtol-mission-degraded-tail");
  ASSERT_EQ(f.result.simulation.status, SimStatus::kCompleted) << f.result.simulation.reason;
  const std::vector<std::string> modes = Modes(f);
  ASSERT_EQ(modes, (std::vector<std::string>{"MC", "FRONT_P1", "QUADCHUTE"}));
  const ModeChange& abort = f.result.closed_loop->stats.modes[2];
  const auto& S = f.result.simulation.samples;
  const auto at = std::find_if(S.begin(), S.end(), [&](const Sample& s) { return s.t >= abort.t; });
  ASSERT_NE(at, S.end());
  const Sample& end = S.back();
  EXPECT_LT((end.x.head<2>() - at->x.head<2>()).norm(), 0.5);  // over the abort point
  EXPECT_NEAR(end.x[2], -0.1, 0.01);                           // on the gear
  EXPECT_LT(std::abs(end.x[6]), 0.05);
  EXPECT_LT(std::abs(end.x[7]), 0.05);
  EXPECT_LE(std::abs(f.mission().touchdown_speed_m_s), 0.5);
}

}  // namespace
}  // namespace tiltrotor
