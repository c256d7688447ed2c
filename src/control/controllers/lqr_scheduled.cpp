// SPDX-License-Identifier: GPL-3.0-or-later
// lqr-scheduled: CARE gains on a grid of forward-flight trims (level or the corridor's min-power
// ones), from hover to the fastest trimmable speed, interpolated linearly in the reference's airspeed
// (its ground speed less the measured wind) (K, u*, and the trim attitude of x*), optionally with
// integral action, and optionally with the heading of the air velocity where the wing matters
// (`heading: air`, a crab in a crosswind), a weathervane in the hover (`weathervane_gain_1_s`) and an
// airspeed governor on the reference's clock (`governor_airspeed_fraction`), a moment observer
// where the rotors carry the weight (`moment_observer_s`), a gust margin on the trims' stall
// margin (`gust_margin_m_s`), a pitch relief while the back rotor is at its top speed
// (`back_rotor_top_max_pitch_error_deg`) and a gust pitch where the wing matters (`gust_pitch_max_deg`).
// Precomputed in the factory. docs/control-lqr.md.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/lqr.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

#include "controllers.hpp"
#include "linear_feedback.hpp"
#include "observers.hpp"

namespace tiltrotor::controllers {
namespace {

/// The rows of the design's linearization the moment observer uses: those of ẇ (the vertical force
/// in B) and of the body rates' derivative (ṗ, q̇, ṙ), of A and of B.
using ObservedRowsA = Eigen::Matrix<double, 4, 12>;
using ObservedRowsB = Eigen::Matrix<double, 4, Eigen::Dynamic, Eigen::RowMajor, 4, kMaxInputs>;

struct GridPoint {
  double speed;  ///< [m/s]
  IntegralGain K;  ///< [K_x K_ξ]; K_ξ = 0 without integral action
  /// The gains while the back rotor is at its top speed and the front ones are not
  /// (`back_rotor_top_max_pitch_error_deg`: the pitch's bound relaxed where the wing carries little); K otherwise.
  IntegralGain K_top;
  Vector12<double> x;  ///< the trim state (its attitude φ, θ; its velocity the air's, in B)
  InputVector<double> u;
  ReferenceFeedForward ff;
  /// How much of the weight the wing can carry at this speed, ½ρV²S C_L,max / m g, from none where
  /// it does not matter (TrimRules' wing_weight_fraction) to all of it (the stall speed), in [0, 1]
  /// (min-power trims; 0 otherwise): how far `heading: air` turns the heading toward the air
  /// velocity's, and how little the moment observer cancels.
  double wing;
  ObservedRowsA A_obs;  ///< for the moment observer
  ObservedRowsB B_obs;
};

/// The moment observer (`moment_observer_s` τ > 0): a disturbance observer on the body rates. What
/// the design's linear model, run on the measured state (its velocity less the wind estimate) and
/// on the inputs the actuators are estimated to give (their lags and rate limits), does not predict
/// of the rates' change is the angular acceleration of a moment the design does not know — a rotor
/// weaker than the model's, a CoM off the design's, a wing moment the trims lack. Low-pass filtered
/// (τ), it is cancelled through the inputs' moment authority: the least-norm inverse of the rate
/// rows of B weighted by R⁻¹ (the design's input costs), within the inputs that leave the vertical
/// force alone and without those the command saturates. While the ground carries the vehicle (an
/// upward acceleration the model does not predict, filtered over kGroundFilter, of more than
/// kGroundShare of g: on its gear before the take-off, at the touchdown) the estimate holds: the
/// ground's moments are not the vehicle's. Disturbance-observer-based control (Chen, Yang, Guo and
/// Li, IEEE Trans. Ind. Electron. 63(2), 2016); INDI cancels the same residual with measured
/// accelerations (Smeur, Chu and de Croon, JGCD 39(3), 2016).
class MomentObserver {
 public:
  static constexpr double kGroundFilter = 0.1;  ///< [s]
  static constexpr double kGroundShare = 0.2;   ///< of g
  MomentObserver(const ActuatorLayout& layout, const Eigen::MatrixXd& R, double tau, double period, double gravity)
      : layout_(layout), r_inv_(R.diagonal().cwiseInverse()), gain_(period / (tau + period)),
        ground_gain_(period / (kGroundFilter + period)), period_(period), ground_accel_(kGroundShare * gravity) {}
  void Reset() {
    d_.setZero();
    vertical_ = 0;
    measured_.reset();
  }
  /// The estimate [rad/s²] after the measured state x: the change of its (w, p, q, r) since the last
  /// update less what the model predicted for it.
  const Eigen::Vector3d& Measure(const Vector12<double>& x) {
    const Eigen::Vector4d now(x[5], x[9], x[10], x[11]);
    if (measured_) {
      const Eigen::Vector4d residual = (now - *measured_) / period_ - predicted_;
      vertical_ += ground_gain_ * (residual[0] - vertical_);
      if (vertical_ > -ground_accel_) d_ += gain_ * (residual.tail<3>() - d_);
    }
    measured_ = now;
    return d_;
  }
  /// The input offset that cancels `share` of the estimate through B's rate rows without changing
  /// the vertical force (its ẇ row), added to the command u0 (Solve; W = R⁻¹ less the channels the
  /// sum would saturate).
  InputVector<double> Cancel(const ObservedRowsB& B, const InputVector<double>& u0, double share) const {
    InputVector<double> w = r_inv_;
    const InputVector<double> du = share * Solve(B, w);
    bool saturated = false;
    for (int i = 0; i < du.size(); ++i)
      if (u0[i] + du[i] > layout_[i].max || u0[i] + du[i] < layout_[i].min) {
        w[i] = 0;
        saturated = true;
      }
    return saturated ? InputVector<double>(share * Solve(B, w)) : du;
  }
  /// After the command: the model's rows A, B at the trim (u_trim; dx the state's offset from the
  /// trim's) predict the change of (w, p, q, r) over the period from the actuators' mean position
  /// over it (ActuatorEstimate, their lags and rate limits).
  void Commanded(const InputVector<double>& u_mean, const ObservedRowsA& A, const ObservedRowsB& B,
                 const Vector12<double>& dx, const InputVector<double>& u_trim) {
    predicted_ = A * dx + B * (u_mean - u_trim);
  }

 private:
  /// −W^½ (B_r W^½ P)⁺ d, damped: least-norm in the inputs scaled by W^½, within P, the inputs that
  /// leave the vertical force alone (B's ẇ row b_w; B_r its rate rows): a moment is never bought
  /// with lift.
  InputVector<double> Solve(const ObservedRowsB& B, const InputVector<double>& w) const {
    const InputVector<double> root = w.cwiseSqrt();
    const InputVector<double> v = root.cwiseProduct(B.row(0).transpose());
    using RateMatrix = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxInputs>;
    RateMatrix BW = B.bottomRows<3>() * root.asDiagonal();
    if (v.squaredNorm() > 0) BW -= (BW * v) * v.transpose() / v.squaredNorm();
    // Damped least squares, BWᵀ (BW BWᵀ + λ² I)⁻¹ d with λ² a hundredth of BW BWᵀ's largest
    // eigenvalue: a direction the inputs move less than a tenth as well as the best one (a pitch
    // moment in the hover without the back rotor, which only the front tilts' second-order loss of
    // lift would give) is not pushed for.
    Eigen::Matrix3d M = BW * BW.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(M, Eigen::EigenvaluesOnly);
    const double largest = eigen.eigenvalues()[2];
    if (!(largest > 0)) return InputVector<double>::Zero(w.size());
    M.diagonal().array() += 0.01 * largest;
    return -root.cwiseProduct(BW.transpose() * M.llt().solve(d_));
  }
  ActuatorLayout layout_;
  InputVector<double> r_inv_;
  double gain_, ground_gain_, period_, ground_accel_;
  Eigen::Vector3d d_ = Eigen::Vector3d::Zero();          ///< the estimate [rad/s²]
  double vertical_ = 0;                                  ///< the filtered ẇ residual [m/s²]
  Eigen::Vector4d predicted_ = Eigen::Vector4d::Zero();  ///< the model's (ẇ, ṗ, q̇, ṙ) over the period
  std::optional<Eigen::Vector4d> measured_;              ///< the last measured (w, p, q, r)
};

/// Weathervaning in the hover (after PX4's and ArduPilot's weathervane for VTOL hover): the heading
/// reference turns toward the wind, as the rotors' horizontal force reveals it. Held in a wind, the
/// rotors push against what the air does to the vehicle, so that force less the mass times the
/// reference's acceleration points into the wind, whatever the heading and without air data (a
/// forward pitot reads nothing in a tailwind or a crosswind). A wing in a tailwind is a weathervane
/// the wrong way round, which the hover's yaw authority (differential tilt) cannot hold in a few m/s.
class Weathervane {
 public:
  struct Params {
    double gain;            ///< the offset's rate per radian of heading error [1/s]
    double rate_max;        ///< [rad/s]
    double force_min;       ///< the force, as a fraction of the weight, below which it does not turn [-]
    double filter_s;        ///< the force's low-pass time constant [s]
    double speed;           ///< the reference's horizontal speed from which it does not turn [m/s]
    double max_offset;      ///< the most it turns from a heading that is not free [rad]
  };
  Weathervane(const ControllerSetup& setup, const Params& p, double period)
      : p_(p), layout_(setup.vehicle), mass_(setup.vehicle.mass), period_(period),
        weight_(setup.vehicle.mass * setup.environment.gravity), filter_gain_(period / (p.filter_s + period)) {
    // The static thrust law T = k_T ω² (a propeller's at the origin's air density): the direction of
    // a hover's force, which the inflow barely changes.
    const double rho = IsaAtmosphere(setup.environment.origin_altitude).density;
    for (std::size_t i = 0; i < k_T_.size(); ++i) {
      const RotorParams& rotor = setup.vehicle.rotors[i];
      k_T_[i] = rotor.propeller ? rotor.propeller->StaticThrustCoefficient(rho) : rotor.k_T;
    }
  }
  void Reset() {
    force_N_.setZero();
    offset_ = 0;
    u_.reset();
  }
  /// The heading offset to add to the reference's [rad].
  double offset() const { return offset_; }
  /// Advance by one period at the measured attitude R_NB and reference r, turning by `share` ∈ [0, 1]
  /// of the way (the hover's: 0 where the wing carries the weight); returns the offset's rate [rad/s].
  double Update(const Eigen::Matrix3d& R_NB, const ReferenceSample& r, double share) {
    if (u_) {
      // The rotors' force in B: the front ones along n = [sin δ, 0, −cos δ], the back one along −z_B.
      const InputVector<double>& u = *u_;
      Eigen::Vector3d F_B(0, 0, -k_T_[kBack] * u[layout_.omega(kBack)] * u[layout_.omega(kBack)]);
      for (int j = 0; j < 2; ++j) {
        const double w = u[layout_.omega(j)], T = k_T_[static_cast<std::size_t>(j)] * w * w, delta = u[layout_.tilt(j)];
        F_B += T * Eigen::Vector3d(std::sin(delta), 0, -std::cos(delta));
      }
      const Eigen::Vector2d F_N = (R_NB * F_B).head<2>() - mass_ * r.a_N.head<2>();
      force_N_ += filter_gain_ * (F_N - force_N_);
      // With a rotor at its top speed the force is not the one the controller asked for, and says
      // nothing of the wind (a climb in a downdraft): the offset holds, as the integrals do.
      if (RotorAtTop(u)) return 0;
    }
    // At rest (the reference's horizontal speed 0, none from `speed` on: PX4's "not while moving")
    // the offset turns toward the force's heading, by the share of the turn: none below force_min of
    // the weight, all of it from twice that; where the reference does not leave the heading free
    // (ReferenceSample::heading_free: before a mission's transition, which leaves on the reference's
    // heading; a setpoint) by at most max_offset from the reference's. Moving, it returns to it.
    const double rest = std::clamp(1 - r.v_N.head<2>().norm() / p_.speed, 0.0, 1.0);
    const double f = force_N_.norm() / weight_;
    const double h = rest * share * std::clamp((f - p_.force_min) / p_.force_min, 0.0, 1.0);
    const double wanted = h > 0 ? WrapAngle(std::atan2(force_N_.y(), force_N_.x()) - r.psi) : 0.0;
    const double into = r.heading_free ? WrapAngle(wanted - offset_)
                                       : std::clamp(wanted, -p_.max_offset, p_.max_offset) - offset_;
    const double rate = std::clamp(p_.gain * (h * into - (1 - rest) * offset_), -p_.rate_max, p_.rate_max);
    offset_ += rate * period_;
    return rate;
  }
  /// The command sent this period (the rotors' force of the next Update).
  void Commanded(const InputVector<double>& u) { u_ = u; }

 private:
  bool RotorAtTop(const InputVector<double>& u) const {
    for (int i = 0; i < 3; ++i)
      if (u[layout_.omega(i)] >= layout_[layout_.omega(i)].max) return true;
    return false;
  }
  Params p_;
  ActuatorLayout layout_;
  std::array<double, 3> k_T_{};  ///< left, right, back [N s²]
  double mass_, period_, weight_, filter_gain_;
  std::optional<InputVector<double>> u_;
  Eigen::Vector2d force_N_ = Eigen::Vector2d::Zero();  ///< filtered horizontal rotor force less m a_ref [N]
  double offset_ = 0;
};

/// The gust pitch (`gust_pitch_max_deg` > 0): the gust observer and the largest pitch offset [rad].
struct GustPitch {
  std::optional<GustObserver> observer;
  double max = 0;
};

/// The airspeed governor's options: `governor_airspeed_fraction` of the grid's fastest trim (0, the
/// default: none) and its rate filter's time constant.
struct Governor {
  double fraction;
  double filter_s;
};
Governor ReadGovernor(const ControllerOptions& options) {
  return {options.Number("governor_airspeed_fraction", 0.0, 0.0, 1.0), options.Number("governor_filter_s", 2.0, 0.0, 600.0)};
}

/// The weathervane's options (`weathervane_gain_1_s` 0, the default: none).
std::optional<Weathervane::Params> ReadWeathervane(const ControllerOptions& options) {
  const double gain = options.Number("weathervane_gain_1_s", 0.0, 0.0, 100.0);
  const double rate = options.Number("weathervane_rate_deg_s", 30.0, 0.1, 360.0) * kDegToRad;
  const double force = options.Number("weathervane_min_force", 0.03, 0.001, 1.0);
  const double filter = options.Number("weathervane_filter_s", 3.0, 0.0, 600.0);
  const double speed = options.Number("weathervane_speed_m_s", 2.0, 0.1, 100.0);
  const double max_offset = options.Number("weathervane_max_offset_deg", 90.0, 0.0, 180.0) * kDegToRad;
  if (gain == 0) return std::nullopt;
  return Weathervane::Params{gain, rate, force, filter, speed, max_offset};
}

class LqrScheduled final : public Controller {
  /// The grid points either side of the scheduling speed and its fraction of the way between them.
  struct Bracket {
    const GridPoint* lo;
    const GridPoint* hi;
    double s;
  };

 public:
  /// `filter_gain`: the low-pass filter's gain per update, dt / (τ + dt); `period`: the control period [s].
  LqrScheduled(const ControllerSetup& setup, std::vector<GridPoint> grid, bool air_heading, double position_limit,
               double filter_gain, double period, const std::optional<Weathervane::Params>& vane,
               const Governor& governor, std::optional<MomentObserver> observer, double top_filter_gain,
               double top_pitch, GustPitch gust)
      : Controller("lqr-scheduled"), layout_(setup.vehicle), grid_(std::move(grid)),
        air_heading_(air_heading && std::any_of(grid_.begin(), grid_.end(), [](const GridPoint& p) { return p.wing > 0; })),
        position_limit_(position_limit), filter_gain_(filter_gain), period_(period),
        governor_speed_(governor.fraction * grid_.back().speed), governor_gain_(period / (governor.filter_s + period)),
        observer_(std::move(observer)), top_gain_(top_filter_gain), top_pitch_(top_pitch),
        gust_(std::move(gust.observer)), gust_max_(gust.max) {
    if (vane) vane_.emplace(setup, *vane, period);
    if (observer_ || gust_) actuators_.emplace(layout_, period);
  }

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override {
    wind_ = 0;
    wind_N_.setZero();
    top_ = 0;
    xi_.Reset();
    if (vane_) vane_->Reset();
    if (observer_) observer_->Reset();
    if (gust_) gust_->Reset();
    if (actuators_) actuators_->Reset();
  }
  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r_ref) override {
    ReferenceSample r = r_ref;
    // The measured wind, low-pass filtered (turbulence, noise): along the body x axis, the ground
    // velocity's x_B component less the pitot's airspeed; horizontally (for `heading: air`), the
    // horizontal ground velocity less the air velocity of a flight without sideslip, the pitot's
    // airspeed along the heading. Without sideslip that is the wind; with it, the estimate's air
    // velocity lies along the nose, and the heading it asks for is the present one, so that the
    // wing's weathervane stability (C_nβ) turns the nose into the air without the feedback resisting.
    wind_ += filter_gain_ * (x[3] - airspeed() - wind_);
    const bool horizontal_wind = air_heading_ || observer_ || gust_;
    const Eigen::Matrix3d R_NB = horizontal_wind || vane_ ? RotationFromEuler(x[6], x[7], x[8]) : Eigen::Matrix3d();
    if (horizontal_wind) {
      const Eigen::Vector2d v_N = (R_NB * x.segment<3>(3)).head<2>();
      wind_N_ += filter_gain_ * (v_N - airspeed() * Eigen::Vector2d(std::cos(x[8]), std::sin(x[8])) - wind_N_);
    }
    // The airspeed governor: where the reference's speed through the air (its ground speed along its
    // heading, on its own clock, less the wind along x_B) would pass governor_speed_, the reference's
    // clock slows to the rate that keeps it there, through a first-order filter.
    if (governor_speed_ > 0) {
      const double rate = reference_rate();
      const double along = (r_ref.v_N.x() * std::cos(r_ref.psi) + r_ref.v_N.y() * std::sin(r_ref.psi)) / rate;
      const double target = along > 0 ? std::clamp((governor_speed_ + wind_) / along, kMinReferenceRate, 1.0) : 1.0;
      SetReferenceRate(rate + governor_gain_ * (target - rate));
    }
    // Scheduling variable: the reference's speed through the air, clamped to the grid: its horizontal
    // speed along its heading less the wind along x_B, so that the trims follow the air in wind and
    // the reference, without lag, in calm air.
    const auto locate = [this, &r] {
      const double V = std::clamp(r.v_N.x() * std::cos(r.psi) + r.v_N.y() * std::sin(r.psi) - wind_,
                                  grid_.front().speed, grid_.back().speed);
      std::size_t i = 0;
      while (i + 2 < grid_.size() && grid_[i + 1].speed < V) ++i;
      const GridPoint& lo = grid_[i];
      const GridPoint& hi = grid_[std::min(i + 1, grid_.size() - 1)];
      return Bracket{&lo, &hi, hi.speed > lo.speed ? (V - lo.speed) / (hi.speed - lo.speed) : 0.0};
    };
    Bracket at = locate();
    const double wing = (1 - at.s) * at.lo->wing + at.s * at.hi->wing;
    const double k = air_heading_ ? wing : 0.0;  // the heading's turn toward the air velocity's
    if (vane_) {
      // In the hover (by the complementary share of the wing's, 1 − k) the heading turns into the wind
      // that the rotors' horizontal force says there is.
      const double offset_rate = vane_->Update(R_NB, r, 1 - k);
      r.psi += vane_->offset();
      r.psi_rate += offset_rate;
      xi_.TurnHeading(offset_rate * period_);
      at = locate();
    }
    if (k > 0) {
      // Where the wing matters the heading turns toward that of the air velocity the reference asks
      // for (its ground velocity less the wind): a crab into a crosswind, the wing and the rotors
      // flying without sideslip, as the design's trims do.
      const Eigen::Vector2d air = r.v_N.head<2>() - wind_N_;
      if (air.norm() > 0) r.psi += k * WrapAngle(std::atan2(air.y(), air.x()) - r.psi);
      at = locate();
    }
    const GridPoint& a = *at.lo;
    const GridPoint& b = *at.hi;
    const double s = at.s;
    IntegralGain K = (1 - s) * a.K + s * b.K;
    // The back rotor at its top with the front ones to spare (the filtered indicator top_): the
    // gains whose pitch gives way (back_rotor_top_max_pitch_error_deg), by less from kReliefFade
    // below top_pitch_ and not at all beyond it.
    if (top_ > 0) {
      const double share = top_ * std::clamp((top_pitch_ - std::abs(x[7])) / kReliefFade, 0.0, 1.0);
      K += share * ((1 - s) * (a.K_top - a.K) + s * (b.K_top - b.K));
    }
    const InputVector<double> u_trim = (1 - s) * a.u + s * b.u;
    // The gust pitch: where the wing matters and the reference moves over the ground, the trim's
    // pitch less the angle of attack the estimated vertical gust adds, atan(w_g,B / V), bounded: α
    // (and the lift) stay the trim's, as the nose follows the air. At rest (the hover, the landing)
    // none: there the height over the ground matters, and the vehicle would ride the air's motion.
    double gust_pitch = 0;
    if (gust_) {
      const double g = gust_->Measure(x);
      const double moving = std::clamp(r.v_N.head<2>().norm() / kGustMovingSpeed, 0.0, 1.0);
      const double w_air = -R_NB(2, 2) * g;  // the gust's air velocity along z_B
      gust_pitch = -wing * moving * std::clamp(std::atan2(w_air, std::max(airspeed(), 1.0)), -gust_max_, gust_max_);
    }
    const ReferenceFeedForward::Offset fa = a.ff.At(r), fb = b.ff.At(r);
    ReferenceFeedForward::Offset ff;
    ff.dx = (1 - s) * fa.dx + s * fb.dx;
    ff.du = (1 - s) * fa.du + s * fb.du;
    const Vector12<double> e = ff.Error(x, r, (1 - s) * a.x[6] + s * b.x[6], (1 - s) * a.x[7] + s * b.x[7] + gust_pitch,
                                        position_limit_);
    // The heading's integral acts where the heading is the reference's (weight 1 − k): it holds the
    // yaw moment a hover needs (a crosswind on the wing, the rotors' torques), which on the wing the
    // weathervane gives, and that hover's value returns with the next hover instead of biasing the
    // cruise into a sideslip.
    Eigen::Vector4d xi = xi_.value();
    xi[3] *= 1 - k;
    InputVector<double> u_raw = u_trim + ff.du - K.leftCols<12>() * e - K.rightCols<4>() * xi;
    ObservedRowsB B_obs;
    if (observer_) {
      B_obs = (1 - s) * a.B_obs + s * b.B_obs;
      observer_->Measure(x);
      // Where the rotors carry the weight (1 − wing: none of it from the stall speed up): on the wing
      // the moments are the air's, faster than the estimate, and the elevons' to answer.
      if (wing < 1) u_raw += observer_->Cancel(B_obs, u_raw, 1 - wing);
    }
    if (top_gain_ > 0) top_ += top_gain_ * (BackRotorAtTop(u_raw) - top_);
    const InputVector<double> u = Saturate(layout_, u_raw);
    const InputVector<double> u_mean = actuators_ ? actuators_->Advance(u) : InputVector<double>();
    if (gust_) gust_->Predict(x, u_mean, wind_N_, airspeed(), (1 - s) * a.A_obs(0, 5) + s * b.A_obs(0, 5));
    if (observer_) {
      // The state's offset from the trim's, in the air (the trims' velocities are air velocities);
      // position and heading move no rate.
      // The horizontal wind estimate in B (its sideslip matters to the wing's moments).
      Vector12<double> dx = x - ((1 - s) * a.x + s * b.x);
      dx.segment<3>(3) -= R_NB.transpose() * Eigen::Vector3d(wind_N_.x(), wind_N_.y(), 0);
      dx.head<3>().setZero();
      dx[8] = 0;
      observer_->Commanded(u_mean, (1 - s) * a.A_obs + s * b.A_obs, B_obs, dx, u_trim);
    }
    Vector12<double> e_integrated = e;
    e_integrated[8] *= 1 - k;
    xi_.Step(period_, e_integrated, x, r, position_limit_, u != u_raw);
    if (vane_) vane_->Commanded(u);
    return u;
  }
  ActuatorLayout layout_;
  std::vector<GridPoint> grid_;
  bool air_heading_;  ///< `heading: air`, and some grid point where the wing matters
  double position_limit_;
  double filter_gain_, period_;
  double wind_ = 0;      ///< the filtered wind along x_B [m/s]
  Eigen::Vector2d wind_N_ = Eigen::Vector2d::Zero();  ///< the filtered horizontal wind (north, east) [m/s]
  ErrorIntegrator xi_;   ///< stays zero without integral action
  std::optional<Weathervane> vane_;  ///< `weathervane_gain_1_s` > 0
  double governor_speed_;  ///< the airspeed the governor holds the reference to [m/s] (0: none)
  double governor_gain_;   ///< its rate filter's gain per update
  std::optional<MomentObserver> observer_;  ///< `moment_observer_s` > 0
  /// 1 when the back rotor's command u is at (or beyond) its top speed while each front rotor's is
  /// more than kFrontSpare below its own, else 0: the nose-down moment is what the rotors lack, and
  /// the front ones have the lift a pitched-up hover needs.
  double BackRotorAtTop(const InputVector<double>& u) const {
    const auto top = [&](int rotor) { return layout_[layout_.omega(rotor)].max; };
    if (u[layout_.omega(kBack)] < top(kBack)) return 0.0;
    for (int j = 0; j < 2; ++j)
      if (u[layout_.omega(j)] >= (1 - kFrontSpare) * top(j)) return 0.0;
    return 1.0;
  }
  static constexpr double kFrontSpare = 0.05;  ///< of the front rotors' top speed
  static constexpr double kReliefFade = 10 * kDegToRad;  ///< the pitch over which the relief fades out [rad]
  double top_gain_;  ///< BackRotorAtTop's low-pass filter gain per update (0: the relief is off)
  double top_pitch_;  ///< |θ| from which the relief is gone (back_rotor_top_max_pitch_deg) [rad]
  double top_ = 0;   ///< BackRotorAtTop, low-pass filtered, in [0, 1]
  std::optional<GustObserver> gust_;  ///< `gust_pitch_max_deg` > 0 and a wing
  double gust_max_;                   ///< the gust pitch's bound [rad]
  /// The reference's horizontal speed from which the gust pitch acts fully (none at rest) [m/s].
  static constexpr double kGustMovingSpeed = 2;
  std::optional<ActuatorEstimate> actuators_;  ///< for the moment and the gust observers
};

/// Where the min-power trims end (spec, infeasible) below the speed at which the wing could carry
/// the weight, because of the options' margins (the corridor's own 3° finds a trim there): a
/// ParameterError at the margin that does it, since the controller would never fly on the wing.
void CheckMarginsLeaveTheWing(ForwardTrimSolver& corridor, ForwardTrimSpec spec, const ForwardTrim* previous,
                              double gust) {
  const double capacity = corridor.WingCapacity(spec.airspeed, spec.p_NB_N);
  if (!(capacity > 0) || capacity >= 1) return;
  const double margin = spec.rules.stall_margin;
  spec.rules.stall_margin = TrimRules{}.stall_margin;
  if (margin <= spec.rules.stall_margin || !corridor.Solve(spec, previous).feasible) return;
  const double stall_speed = spec.airspeed / std::sqrt(capacity);
  throw ParameterError(gust > 0 ? "gust_margin_m_s" : "stall_margin_deg",
                       fmt::format("the trims' stall margin of {:.3g} deg at {:.3g} m/s (stall_margin_deg{}) leaves no "
                                   "min-power trim there, below the {:.3g} m/s from which the wing carries the "
                                   "weight (with the corridor's {:g} deg there is one): lower it",
                                   margin * kRadToDeg, spec.airspeed,
                                   gust > 0 ? fmt::format(" + atan({:g} m/s gust_margin_m_s / V)", gust) : "",
                                   stall_speed, TrimRules{}.stall_margin * kRadToDeg));
}

}  // namespace

ControllerType LqrScheduledType() {
  return {"lqr-scheduled", "LQR gains scheduled on airspeed over a grid of trims, hover to the fastest trim",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            const LqrWeights w = ReadLqrWeights(options, ActuatorLayout(setup.vehicle));
            const double step = options.Number("speed_step_m_s", 2.0, 0.1, 20.0);
            const double max_speed = options.Number("max_speed_m_s", 40.0, 0.0, 200.0);
            // The wind estimate's low-pass time constant: turbulence and pitot noise must not shake the trims.
            const double tau = options.Number("wind_filter_s", 2.0, 0.0, 600.0);
            // The trims: `level` (SolveTrim's level flight) or `min-power` (the conversion corridor's
            // least-power trims, VTOL_SPEC §5-§6: the wing carries the weight as the speed grows);
            // `auto`: min-power for a vehicle with a wing, level otherwise.
            std::string trims = options.Choice("trims", {"auto", "level", "min-power"}, "auto");
            // The min-power trims' stall margin (their α ≤ α₀ − margin where the wing matters): more than
            // the corridor's 3° leaves room for the pitch a deceleration adds.
            const double stall_margin = options.Number("stall_margin_deg", 3.0, 0.0, 30.0) * kDegToRad;
            // ... and, for turbulence, by the angle a vertical gust of `gust_margin_m_s` adds at the
            // trim's airspeed, atan(w/V) (0, the default: none): 6° at 4.7 m/s, 1.8° at 16 m/s for 0.5 m/s.
            const double gust = options.Number("gust_margin_m_s", 0.0, 0.0, 10.0);
            // ... and keep the control surfaces this far inside their ranges: the least power would
            // otherwise put the elevons on a stop at low speed (where they buy a little lift for
            // nothing), leaving the feedback one side of them.
            const double surface_margin = options.Number("trim_surface_margin_deg", 0.0, 0.0, 90.0) * kDegToRad;
            if (trims == "auto") trims = setup.vehicle.wing && setup.vehicle.components.On("wing") ? "min-power" : "level";
            // Integral action on the position and the heading (as lqi's): `on` removes the steady
            // errors of a wind the trims do not know (a crosswind, a tailwind in hover).
            const bool integral = options.Choice("integral", {"off", "on"}, "off") == "on";
            const Eigen::Vector4d limits = integral ? ReadIntegralLimits(options) : Eigen::Vector4d::Zero();
            // The heading: `reference` (the reference's) or `air`: toward that of the air velocity the
            // reference asks for (a crab in a crosswind), by how much of the weight the wing can carry
            // at the trim's speed, ½ρV²S C_L,max / m g: none where it does not matter (TrimRules'
            // wing_weight_fraction, 20 %), all of it from the stall speed up (100 %); min-power trims only.
            const bool air_heading = options.Choice("heading", {"reference", "air"}, "reference") == "air";
            // The least damping of each design's closed loop with the actuators' lags
            // (LaggedClosedLoopDamping): the design model has none, and as the speed grows the
            // elevons' authority grows with the dynamic pressure while their servo lag stays, so that
            // on tt1-vtol a mode at 4-7 Hz lost its damping (0.08 at 16 m/s, 0.001 at 22, unstable at
            // 24; the cruise above 21.5 m/s diverged). Below it the surfaces' weights in R double, and
            // the point is designed again, while that helps (at most 10 times).
            const double min_damping = options.Number("min_lagged_damping", 0.2, 0.0, 0.99);
            // The pitch relief (0, the default: none): while the back rotor's command is at its top
            // speed and the front rotors have thrust to spare (BackRotorAtTop, low-pass filtered over
            // back_rotor_top_filter_s), the gains are those designed with this Bryson bound on the
            // pitch where the wing can carry none of the weight, blending to max_attitude_error_deg's
            // as its capacity grows to TrimRules' 20 % (min-power trims; with level trims, at the
            // hover point only). A tight pitch bound holds the wing's α in a transition; in the
            // hover, with the back rotor too weak for its share, it makes the design hold the pitch
            // with the front rotors' lift, and the vehicle sinks. Given way, the nose rises and the
            // front rotors, tilted forward by the design, carry the weight (docs/control-lqr.md).
            const double relief = options.Number("back_rotor_top_max_pitch_error_deg", 0.0, 0.0, 90.0) * kDegToRad;
            const double relief_filter = options.Number("back_rotor_top_filter_s", 2.0, 0.0, 600.0);
            // ... fading out over the 10° of pitch below `back_rotor_top_max_pitch_deg` (50°): the nose
            // rises as far as a nose-up hover needs (on tt1-vtol 40° for a back rotor at half its
            // thrust) and no further (its CoM passes over the back gear at 67°).
            const double relief_pitch = options.Number("back_rotor_top_max_pitch_deg", 50.0, 10.0, 90.0) * kDegToRad;
            const ActuatorLayout layout(setup.vehicle);
            std::vector<GridPoint> grid;
            // A grid point: `wing` as GridPoint's; `matters_share` the wing's capacity at V as a share of
            // the 20 % of the weight from which it matters (0 at rest, 1 from that speed up).
            const auto add = [&](double V, const DesignPoint& p, double wing, double matters_share) {
              const auto design = [&](const LqrWeights& weights) {
                IntegralGain K = IntegralGain::Zero(p.B.cols(), 16);
                if (integral) K = IntegralDesign(p, weights, limits);
                else K.leftCols<12>() = Care(p.A, p.B, weights.Q, weights.R, weights.N).K;
                return K;
              };
              LqrWeights wp = w;
              IntegralGain K = design(wp);
              double damping = LaggedClosedLoopDamping(p, K, layout);
              for (int i = 0; i < 10 && damping < min_damping && layout.num_surfaces() > 0; ++i) {
                LqrWeights detuned = wp;
                for (int k = 0; k < layout.num_surfaces(); ++k) detuned.R(layout.surface(k), layout.surface(k)) *= 2;
                const IntegralGain K_detuned = design(detuned);
                const double d = LaggedClosedLoopDamping(p, K_detuned, layout);
                if (d <= damping + 1e-3) break;  // the surfaces are not what lacks damping: keep the last
                wp = std::move(detuned);
                K = K_detuned;
                damping = d;
              }
              IntegralGain K_top = K;
              if (relief > 0 && matters_share < 1) {
                LqrWeights relieved = wp;
                const double bound = relief + matters_share * (1 / std::sqrt(wp.Q(7, 7)) - relief);
                relieved.Q(7, 7) = 1 / (bound * bound);
                K_top = design(relieved);
              }
              constexpr int kObserved[] = {5, 9, 10, 11};  // ẇ, ṗ, q̇, ṙ
              grid.push_back({V, K, K_top, p.x, p.u, ReferenceFeedForward(p, wp.Q, wp.R), wing, p.A(kObserved, Eigen::all),
                              p.B(kObserved, Eigen::all)});
            };
            add(0.0, HoverDesignPoint(setup, ControllerOptions{}), 0.0, 0.0);
            std::optional<Model<double>> model;  // the corridor's solver refers to it
            std::optional<ForwardTrimSolver> corridor;
            std::optional<ForwardTrim> previous;
            if (trims == "min-power") corridor.emplace(model.emplace(setup.vehicle, setup.environment));
            // The grid's speeds: every speed_step_m_s, and with min-power trims one just above the
            // speed from which the wing matters (its capacity ½ρV²S C_L,max at the corridor's 20 % of
            // the weight, ∝ V²): below it the trims' α is free, above it α ≤ α₀ − stall_margin, and
            // between grid points either side of it the interpolated trim asked the wing for the
            // α of the slower one (tt1-vtol's calm back-transition: 10.6° at 4.7 m/s; with a 30 %
            // larger wing 12.5°, 2.5° from the stall).
            std::vector<double> speeds;
            for (int k = 1; k * step <= max_speed + 1e-9; ++k) speeds.push_back(k * step);
            if (corridor) {
              const double capacity_1 = corridor->WingCapacity(1.0, Eigen::Vector3d::Zero());  // at 1 m/s
              const double matters = std::sqrt(TrimRules{}.wing_weight_fraction / capacity_1) * (1 + 1e-3);
              if (capacity_1 > 0 && matters < max_speed &&
                  std::none_of(speeds.begin(), speeds.end(), [&](double v) { return std::abs(v - matters) < 1e-6; }))
                speeds.insert(std::upper_bound(speeds.begin(), speeds.end(), matters), matters);
            }
            for (const double V : speeds) {
              DesignPoint p;
              double wing = 0, matters_share = 1;
              try {
                if (corridor) {
                  ForwardTrimSpec spec;
                  spec.mode = ForwardTrimMode::kMinPower;
                  spec.airspeed = V;
                  spec.rules.stall_margin = stall_margin + std::atan(gust / V);
                  spec.rules.surface_margin = surface_margin;
                  ForwardTrim trim = corridor->Solve(spec, previous ? &*previous : nullptr);
                  if (!trim.feasible) {  // beyond the corridor's top speed (a rule or a limit)
                    CheckMarginsLeaveTheWing(*corridor, spec, previous ? &*previous : nullptr, gust);
                    break;
                  }
                  previous = std::move(trim);
                  p = LinearizedDesignPoint(setup, previous->x, previous->u);
                  const double f = spec.rules.wing_weight_fraction;
                  const double capacity = corridor->WingCapacity(spec.airspeed, spec.p_NB_N);
                  wing = std::clamp((capacity - f) / (1 - f), 0.0, 1.0);
                  matters_share = std::clamp(capacity / f, 0.0, 1.0);
                } else {
                  p = ForwardFlightDesignPoint(setup, V);
                }
              } catch (const TrimError&) {
                break;  // beyond the fastest trimmable speed (a limit is hit)
              }
              add(V, p, wing, matters_share);
            }
            const double dt = 1.0 / setup.rate;
            // The moment observer's time constant (MomentObserver; 0, the default: none): slower than
            // the actuators' lags, faster than a transition.
            const double observer_tau = options.Number("moment_observer_s", 0.0, 0.0, 60.0);
            std::optional<MomentObserver> observer;
            if (observer_tau > 0) observer.emplace(layout, w.R, observer_tau, dt, setup.environment.gravity);
            // The gust pitch (0, the default: none; min-power trims only, where the wing matters): the
            // trim's pitch less the α a vertical gust adds, estimated by the gust observer over
            // gust_observer_s and high-passed over gust_highpass_s, bounded by gust_pitch_max_deg.
            GustPitch gust_pitch{std::nullopt, options.Number("gust_pitch_max_deg", 0.0, 0.0, 30.0) * kDegToRad};
            const double gust_tau = options.Number("gust_observer_s", 0.05, 0.01, 10.0);
            const double gust_highpass = options.Number("gust_highpass_s", 20.0, 0.1, 1000.0);
            // The observer's discrete error dynamics, λ² − (2 − 2h − h²) λ + 1 − 2h with h = T/τ, are
            // stable for h < 0.83 and free of ringing well below: τ at least 4 control periods.
            if (gust_pitch.max > 0 && gust_tau < 4 * dt)
              throw ParameterError("gust_observer_s",
                                   fmt::format("{:g} s is less than 4 control periods ({:g} s at rate_hz {:g}): the gust "
                                               "observer's update would ring or diverge; raise it or the rate",
                                               gust_tau, 4 * dt, setup.rate));
            if (gust_pitch.max > 0 && corridor) gust_pitch.observer.emplace(setup, gust_tau, gust_highpass, dt);
            return std::make_unique<LqrScheduled>(setup, std::move(grid), air_heading, w.position_error_limit,
                                                  dt / (tau + dt), dt,
                                                  ReadWeathervane(options), ReadGovernor(options), std::move(observer),
                                                  relief > 0 ? dt / (relief_filter + dt) : 0.0, relief_pitch,
                                                  std::move(gust_pitch));
          }};
}

}  // namespace tiltrotor::controllers
