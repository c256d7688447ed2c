// SPDX-License-Identifier: GPL-3.0-or-later
// The mission metrics' stall count on synthetic samples: α counts where the wing matters by the trims'
// rule (VTOL_SPEC §5, ½ρV²S C_L,max ≥ 0.2 m g: V ≥ 4.7 m/s for tt1-vtol), whatever force the wing
// carries, with the air from ahead or below in the plane of symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../test_support.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/control/references/mission.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/wing.hpp"

namespace tiltrotor {
namespace {

using Type = MissionLeg::Type;

class StallCount : public ::testing::Test {
 protected:
  StallCount()
      : plant_(LoadVehicle(test::SourcePath("configs/vehicles/tt1-vtol.yaml")), EnvironmentParams{}),
        mission_(Start(), Legs()) {
    clock_.Start(0);
    for (const MissionReference::Span& s : mission_.spans())
      if (s.type == Type::kTransition) transition_ = s;
  }
  static MissionStart Start() {
    MissionStart s;
    s.p_N = {0, 0, -0.1};
    return s;
  }
  static std::vector<MissionLeg> Legs() {
    std::vector<MissionLeg> legs(4);
    legs[0].type = Type::kTakeoff;
    legs[0].altitude = 20;
    legs[1].type = Type::kTransition;
    legs[1].airspeed = 16;
    legs[1].heading = 0;
    legs[2].type = Type::kBackTransition;
    legs[3].type = Type::kLand;
    return legs;
  }
  /// The transition leg's α maximum when every sample through it flies level at 20 m with the air
  /// velocity air_B in the body axes (calm air, the body axes the NED ones), and no wing force at all
  /// in the samples (a stalled wing's lift gone).
  double MaxAlphaDeg(const Eigen::Vector3d& air_B) const {
    SimulationResult r;
    for (int k = 0; k <= 10; ++k) {
      Sample s;
      s.t = transition_.t_start + (transition_.t_end - transition_.t_start) * k / 10.0;
      s.x.setZero();
      s.x[2] = -20;
      s.x.segment<3>(3) = air_B;
      s.q_NB = Vector4<double>(1, 0, 0, 0);
      s.u_actual = s.u_cmd = plant_.layout().Zero();
      s.wind_N.setZero();
      r.samples.push_back(s);
    }
    const MissionMetrics m = ComputeMissionMetrics(r, mission_, plant_, clock_);
    for (const LegMetrics& l : m.legs)
      if (l.type == Type::kTransition) return l.max_alpha_deg;
    ADD_FAILURE() << "no transition leg";
    return 0;
  }
  /// The airspeed at which the wing could carry a fifth of the weight at 20 m [m/s].
  double MattersFrom() const {
    const VehicleParams& v = plant_.vehicle();
    const double rho = IsaAtmosphere<double>(20.0).density;
    return std::sqrt(0.2 * v.mass * plant_.environment().gravity /
                     (0.5 * rho * v.wing->area * CalcMaxLiftCoefficient(*v.wing).C_L_max));
  }
  static Eigen::Vector3d Air(double V, double alpha_deg) {
    return {V * std::cos(alpha_deg * kDegToRad), 0, V * std::sin(alpha_deg * kDegToRad)};
  }
  Model<double> plant_;
  MissionReference mission_;
  ReferenceClock clock_;
  MissionReference::Span transition_{};
};

TEST_F(StallCount, CountsAStalledWingWhateverItCarries) {
  // VTOL_SPEC §5: "V ≥ 4.7 m/s for tt1-vtol" (C_L,max = 0.7197, S = 0.2 m², 1 kg).
  EXPECT_NEAR(MattersFrom(), 4.7, 0.05);
  // 20° at 10 m/s, deep in the stall (α₀ = 15°), with no wing force in the samples: counted. The
  // count by the wing's force (≥ 20 % of the weight) missed exactly this.
  EXPECT_NEAR(MaxAlphaDeg(Air(10, 20)), 20, 1e-9);
  // ... just above and just below the airspeed from which the wing matters.
  EXPECT_NEAR(MaxAlphaDeg(Air(1.01 * MattersFrom(), 20)), 20, 1e-9);
  EXPECT_TRUE(std::isnan(MaxAlphaDeg(Air(0.99 * MattersFrom(), 20))));
  // Straight down through the air at 6 m/s (α = 90°, the wing broadside): counted.
  EXPECT_NEAR(MaxAlphaDeg({0, 0, 6}), 90, 1e-9);
}

TEST_F(StallCount, LeavesOutTheAirFromBehindOrTheSide) {
  // A hover drifting tail first in an 8 m/s tailwind (α near 180°): no stall of the wing's.
  EXPECT_TRUE(std::isnan(MaxAlphaDeg({-8, 0, 0.5})));
  // A hover in an 8 m/s crosswind: the airspeed in the plane of symmetry is 0.6 m/s.
  EXPECT_TRUE(std::isnan(MaxAlphaDeg({0.5, 8, 0.3})));
}

}  // namespace
}  // namespace tiltrotor
