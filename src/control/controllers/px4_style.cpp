// SPDX-License-Identifier: GPL-3.0-or-later
// px4-style: the VTOL mission flown as the autopilots fly it (VTOL_SPEC §8; PX4's vtol_att_control
// tiltrotor read for its structure, not copied): a mode machine
//   MC → FRONT_P1 → FRONT_P2 → FW → BACK → MC, and QUADCHUTE (abort to hover and land)
// driven by the reference's flight phase (a mission's legs). MC is a multicopter law (lqi: the hover
// LQR with integral action and the reference's feed-forward); FW is a fixed-wing autopilot: total-energy control (TECS)
// of airspeed and altitude through thrust and pitch, an L1 lateral guidance law for the bank, and
// attitude loops on the elevons (pitch, roll) and differential thrust (yaw), designed from the
// linearization at the airplane trim. In the front transition the tilt follows PX4's schedule (to
// vt_tilt_trans over vt_f_trans_dur, then to the airplane tilt over vt_trans_p2_dur once the airspeed
// reaches vt_arsp_trans), and the elevons blend from MC to FW between vt_arsp_blend and
// vt_arsp_trans. `p1: plan` (the default): the MC law flies the mission's timed plan through P1 and
// P2, and FW keeps to it. `p1: px4`, PX4's: the tilt alone accelerates the vehicle, the MC law holding
// the altitude, the heading and a level attitude (the roll is the FW guidance's) with no horizontal
// position to chase, and from the front transition to the back transition it follows the mission's
// path, not its timed plan: it runs the reference's clock so that the reference point keeps up with
// the vehicle along the track (a virtual target, the path parameter's rate chosen by the controller:
// Skjetne, Fossen and Kokotović's maneuvering problem), FW flying the plan's speed at that point.
// Quad-chute: a transition longer than vt_trans_timeout, an altitude loss beyond vt_qc_alt_loss, FW
// more than vt_fw_alt_err below the reference, or a roll or pitch beyond vt_fw_qc_r / vt_fw_qc_p
// aborts to hover over the point and lands there.
// docs/control-px4-style.md.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

#include "controllers.hpp"
#include "linear_feedback.hpp"

namespace tiltrotor::controllers {
namespace {

/// PX4's parameters (VTOL_SPEC §8: the Convergence values) and the fixed-wing loops' (SI).
struct Px4Params {
  double f_trans_dur = 5;       ///< VT_F_TRANS_DUR [s]: the tilt's ramp to vt_tilt_trans
  double tilt_trans = 0.45;     ///< VT_TILT_TRANS: the P1 tilt, a fraction of the airplane tilt
  double arsp_blend = 8;        ///< VT_ARSP_BLEND [m/s]: the elevons start to take over
  double arsp_trans = 10;       ///< VT_ARSP_TRANS [m/s]: P1 → P2
  double trans_p2_dur = 1.0;    ///< VT_TRANS_P2_DUR [s]: the tilt's ramp to the airplane tilt
  double bt_tilt_dur = 1.0;     ///< VT_BT_TILT_DUR [s]: the tilt back up in the back transition
  double trans_timeout = 15;    ///< VT_TRANS_TIMEOUT [s]: quad-chute if the front transition takes longer
  double yaw_err = 12 * kDegToRad;  ///< MIS_YAW_ERR: the heading error within which the transition may begin
  double yaw_tmt = -1;  ///< MIS_YAW_TMT [s]: how long after the turn it waits for that at most (< 0: for ever)
  double qc_alt_loss = 20;      ///< the altitude a transition may lose before the quad-chute [m]
  double fw_qc_roll = 60 * kDegToRad;   ///< VT_FW_QC_R: |φ| beyond it in a transition or FW: quad-chute
  double fw_qc_pitch = 45 * kDegToRad;  ///< VT_FW_QC_P: |θ| beyond it: quad-chute
  double fw_alt_err = 10;       ///< VT_FW_ALT_ERR [m]: FW this far below the reference: quad-chute
  double fw_airspeed_trim = 16;  ///< FW_AIRSPD_TRIM [m/s]: the airplane trim the FW loops are designed at
  double fw_airspeed_min = 12;   ///< FW_AIRSPD_MIN [m/s]
  double fw_airspeed_max = 22;   ///< FW_AIRSPD_MAX [m/s]
  double tecs_alt_tc = 5;        ///< FW_T_ALT_TC [s]: altitude error time constant
  double tecs_spd_tc = 5;        ///< FW_T_TAS_TC [s]: airspeed error time constant
  double tecs_int = 0.1;         ///< FW_T_I_GAIN_* [1/s]: the thrust and pitch integrators
  double l1_period = 15;         ///< NPFG/L1 period [s]
  double l1_damping = 0.75;      ///< L1 damping
  double roll_limit = 30 * kDegToRad;   ///< FW_R_LIM
  double pitch_limit = 20 * kDegToRad;  ///< FW_P_LIM_MAX / MIN
  double att_bandwidth = 4;      ///< the attitude loops' natural frequency [rad/s]
  double yaw_damping = 2;        ///< the yaw-rate loop's gain [1/s]
  bool px4_p1 = false;           ///< `p1: px4`: PX4's front transition and path following (else `plan`)
};

enum class Mode { kMc, kFrontP1, kFrontP2, kFw, kBack, kQuadchute };
const char* Name(Mode m) {
  switch (m) {
    case Mode::kMc: return "MC";
    case Mode::kFrontP1: return "FRONT_P1";
    case Mode::kFrontP2: return "FRONT_P2";
    case Mode::kFw: return "FW";
    case Mode::kBack: return "BACK";
    case Mode::kQuadchute: return "QUADCHUTE";
  }
  return "?";
}

/// The fixed-wing autopilot's plant knowledge: the airplane trim and the control derivatives there.
struct FwDesign {
  InputVector<double> u;   ///< trim input (tilts at the airplane tilt, tail rotor stopped)
  double theta = 0;        ///< trim pitch [rad]
  double dudot_domega = 0;  ///< ∂u̇/∂ω of both front rotors together [m/s² per rad/s]
  double dqdot_deta_e = 0;  ///< ∂q̇/∂η_e, η_e = (η_l + η_r)/2 [1/s² per rad]
  double dpdot_deta_a = 0;  ///< ∂ṗ/∂η_a, η_a = (η_l − η_r)/2
  double drdot_ddomega = 0;  ///< ∂ṙ/∂Δω, ω_l = ω + Δω, ω_r = ω − Δω [1/s² per rad/s]
};

class Px4Style final : public Controller {
 public:
  Px4Style(const VehicleParams& vehicle, std::unique_ptr<Controller> mc, const InputVector<double>& hover_u,
           const FwDesign& fw, const Px4Params& p, double period, double gravity)
      : Controller("px4-style"), layout_(vehicle), mc_(std::move(mc)), hover_u_(hover_u), fw_(fw), p_(p),
        period_(period), g_(gravity), airspeed_gain_(period / (period + kAirspeedTau)),
        rate_gain_(period / (period + kRateTau)) {}

 private:
  void DoReset(double t, const Vector12<double>& x, const ReferenceSample& r) override {
    mc_->Reset(t, x, r, airspeed());
    mode_ = Mode::kMc;
    ModeChange(t, Mode::kMc);
    airspeed_f_ = airspeed();
    airspeed_rate_ = 0;
    thrust_int_ = pitch_int_ = 0;
    ground_z_ = x[2];
    allowed_z_ = std::numeric_limits<double>::infinity();
    last_u_ = hover_u_;
    lateral_accel_.setZero();
    aligning_since_.reset();
  }

  InputVector<double> DoUpdate(double t, const Vector12<double>& x, const ReferenceSample& r) override {
    const double previous = airspeed_f_;
    airspeed_f_ += airspeed_gain_ * (airspeed() - airspeed_f_);
    airspeed_rate_ += airspeed_gain_ * ((airspeed_f_ - previous) / period_ - airspeed_rate_);
    Step(t, x, r);
    last_u_ = Command(t, x, r, t - t_mode_);
    if (p_.px4_p1) FollowPath(x, r);
    return last_u_;
  }

  /// The reference's clock, from this update on. In FRONT_P1, FRONT_P2 and FW the reference point is a
  /// virtual target on the path: its rate λ is the one at which the plan's speed there, λ v(τ), makes
  /// good the vehicle's speed along the track plus its lead over the target over kCatchUpTime, through
  /// a first-order lag of kRateTau (the target then closes on the vehicle critically damped). Where the
  /// plan is at rest (a leg's first instant, a turn in place) and in the multicopter modes the rate
  /// returns to 1 over the same lag: the reference is flown in time again, from where the target is.
  void FollowPath(const Vector12<double>& x, const ReferenceSample& r) {
    const double rate = reference_rate();
    double target = 1;
    const Eigen::Vector2d v_plan = r.v_N.head<2>() / rate;  // the plan's own velocity at τ
    const double speed = v_plan.norm();
    if ((mode_ == Mode::kFrontP1 || mode_ == Mode::kFrontP2 || mode_ == Mode::kFw) && speed >= kPlanAtRest) {
      const Eigen::Vector2d d = v_plan / speed;
      const double lead = d.dot(x.head<2>() - r.p_N.head<2>());
      target = (d.dot(GroundVelocity(x).head<2>()) + lead / kCatchUpTime) / speed;
    }
    double next = rate + rate_gain_ * (target - rate);
    if (target == 1 && std::abs(next - 1) < kRateSnap) next = 1;
    SetReferenceRate(next);
  }

  InputVector<double> Command(double t, const Vector12<double>& x, const ReferenceSample& r, double s) {
    switch (mode_) {
      case Mode::kMc: return Mc(t, x, OverThePoint(x, r));
      case Mode::kQuadchute: return BackToHover(t, x, QuadchuteReference(t), s);
      case Mode::kFrontP1: {
        // Tilt to vt_tilt_trans while the MC law flies the plan (`p1: plan`) or, as PX4's, holds the
        // altitude, the heading and the attitude while the tilt alone accelerates the vehicle; the
        // elevons blend in with the airspeed.
        const InputVector<double> fw = Fw(x, r);
        InputVector<double> u = Mc(t, x, FrontReference(x, r));
        const double tilt0 = hover_u_[layout_.tilt(0)];
        SetTilts(&u, tilt0 + std::min(1.0, s / p_.f_trans_dur) * (p_.tilt_trans * Airplane() - tilt0));
        BlendSurfaces(&u, fw, ElevonBlend());
        return Saturate(layout_, u);
      }
      case Mode::kFrontP2: {
        // Tilt on to the airplane tilt over vt_trans_p2_dur while the rotor speeds hand over to FW.
        const double k = std::min(1.0, s / p_.trans_p2_dur);
        const InputVector<double> fw = Fw(x, r), mc = Mc(t, x, FrontReference(x, r));
        InputVector<double> u = (1 - k) * mc + k * fw;
        SetTilts(&u, p_.tilt_trans * Airplane() + k * (1 - p_.tilt_trans) * Airplane());
        return Saturate(layout_, u);
      }
      case Mode::kFw: return Saturate(layout_, Fw(x, r));
      case Mode::kBack: return BackToHover(t, x, r, s);
    }
    return hover_u_;
  }

  /// BACK and QUADCHUTE, `s` seconds in: the MC law takes over at once (PX4: throttle down, tilt up
  /// over vt_bt_tilt_dur) from the tilt the mode began with; the elevons stay FW's while the
  /// airspeed lasts.
  InputVector<double> BackToHover(double t, const Vector12<double>& x, const ReferenceSample& r, double s) {
    InputVector<double> u = Mc(t, x, r);
    const double k = std::min(1.0, s / p_.bt_tilt_dur);
    const double mc_tilt = 0.5 * (u[layout_.tilt(0)] + u[layout_.tilt(1)]);
    SetTilts(&u, tilt_at_switch_ + k * (mc_tilt - tilt_at_switch_));
    BlendSurfaces(&u, Fw(x, r), ElevonBlend());
    return Saturate(layout_, u);
  }

  /// The mode machine.
  void Step(double t, const Vector12<double>& x, const ReferenceSample& r) {
    const double altitude = -x[2];
    switch (mode_) {
      case Mode::kMc:
        // As PX4's VTOL take-off aligns the heading before it transitions (its ALIGN_HEADING state):
        // P1 begins once the transition leg's turn in place is over and the heading is within
        // mis_yaw_err of it (tilting the rotors forward in the turn, the vehicle swung 40° past the
        // heading and the transition timed out), or mis_yaw_tmt after the turn (PX4's MIS_YAW_TMT: a
        // vehicle that cannot turn into a tailwind goes on), if that is ≥ 0.
        if (r.phase != FlightPhase::kForwardTransition || std::abs(r.psi_rate) > kRestRate) {
          aligning_since_.reset();
        } else if (!aligning_since_) {
          aligning_since_ = t;
        }
        if (aligning_since_ && (std::abs(WrapAngle(x[8] - r.psi)) <= p_.yaw_err ||
                                (p_.yaw_tmt >= 0 && t - *aligning_since_ >= p_.yaw_tmt))) {
          entry_altitude_ = altitude;
          transition_start_ = t;
          Switch(t, Mode::kFrontP1);
        }
        break;
      case Mode::kFrontP1:
      case Mode::kFrontP2:
        if (t - transition_start_ > p_.trans_timeout || entry_altitude_ - altitude > p_.qc_alt_loss ||
            AttitudeLost(x)) {
          Quadchute(t, x);
        } else if (mode_ == Mode::kFrontP1 && airspeed_f_ >= p_.arsp_trans && t - t_mode_ >= p_.f_trans_dur) {
          Switch(t, Mode::kFrontP2);
        } else if (mode_ == Mode::kFrontP2 && t - t_mode_ >= p_.trans_p2_dur) {
          thrust_int_ = pitch_int_ = 0;
          Switch(t, Mode::kFw);
        }
        break;
      case Mode::kFw:
        if (AttitudeLost(x) || -r.p_N.z() - altitude > p_.fw_alt_err) Quadchute(t, x);
        else if (r.phase == FlightPhase::kBackTransition || IsMulticopterPhase(r.phase)) Switch(t, Mode::kBack);
        break;
      case Mode::kBack:
        if (IsMulticopterPhase(r.phase)) Switch(t, Mode::kMc);
        break;
      case Mode::kQuadchute: break;  // until the end: hover, then land, where it aborted
    }
  }
  bool AttitudeLost(const Vector12<double>& x) const {
    return std::abs(x[6]) > p_.fw_qc_roll || std::abs(x[7]) > p_.fw_qc_pitch;
  }
  void Switch(double t, Mode m) {
    mode_ = m;
    t_mode_ = t;
    tilt_at_switch_ = 0.5 * (last_u_[layout_.tilt(0)] + last_u_[layout_.tilt(1)]);
    ModeChange(t, m);
  }
  void ModeChange(double t, Mode m) { RecordMode(t, Name(m)); }
  void Quadchute(double t, const Vector12<double>& x) {
    abort_p_ = x.head<3>();
    abort_psi_ = x[8];
    Switch(t, Mode::kQuadchute);
  }
  /// After a quad-chute: hold the point where it aborted for 5 s, then descend at 0.5 m/s to 2 cm
  /// below the altitude the run started at (the ground, for a mission from the gear).
  ReferenceSample QuadchuteReference(double t) const {
    ReferenceSample q;
    q.p_N = abort_p_;
    q.psi = abort_psi_;
    const double descent = 0.5, start = t_mode_ + 5, floor = ground_z_ + 0.02;
    if (t > start) {
      q.p_N.z() = std::min(floor, abort_p_.z() + descent * (t - start));
      if (q.p_N.z() < floor) q.v_N.z() = descent;
    }
    return q;
  }
  /// MC lands only over the point (PX4's acceptance radius, 2 m): while the vehicle is farther from
  /// the reference horizontally, a reference below it is held at the altitude the vehicle had when
  /// the reference first went below it (latched once: following the vehicle up would ratchet the hold
  /// up with every gust that lifts it); within the radius the hold sinks at the landing speed
  /// (0.5 m/s) until it meets the reference.
  ReferenceSample OverThePoint(const Vector12<double>& x, const ReferenceSample& r) {
    constexpr double kRadius = 2.0, kLandSpeed = 0.5;
    const bool far = (x.head<2>() - r.p_N.head<2>()).norm() > kRadius;
    if (far && r.p_N.z() > x[2] && std::isinf(allowed_z_)) allowed_z_ = x[2];
    if (!far) allowed_z_ += kLandSpeed * period_;
    if (allowed_z_ >= r.p_N.z()) {
      allowed_z_ = std::numeric_limits<double>::infinity();
      return r;
    }
    ReferenceSample held = r;
    held.p_N.z() = allowed_z_;
    held.v_N.z() = far ? 0.0 : kLandSpeed;
    held.a_N.z() = held.j_N.z() = 0;
    return held;
  }
  InputVector<double> Mc(double t, const Vector12<double>& x, const ReferenceSample& r) {
    return mc_->Update(t, x, r, airspeed());
  }
  /// The MC law's reference in the front transition. `p1: px4`, as PX4's transition flight task sets it: the
  /// plan's altitude and heading, nothing to chase horizontally (the position and velocity there are
  /// the vehicle's own) and no horizontal acceleration but the FW guidance's lateral one (PX4 takes
  /// the roll from the fixed-wing attitude setpoint): the pitch is the hover's, level.
  ReferenceSample FrontReference(const Vector12<double>& x, const ReferenceSample& r) const {
    if (!p_.px4_p1) return r;  // `p1: plan`: the mission's plan
    ReferenceSample m = r;
    m.p_N.head<2>() = x.head<2>();
    m.v_N.head<2>() = GroundVelocity(x).head<2>();
    m.a_N.head<2>() = lateral_accel_;
    m.j_N.head<2>().setZero();
    return m;
  }
  static Eigen::Vector3d GroundVelocity(const Vector12<double>& x) {
    return RotationFromEuler(x[6], x[7], x[8]) * x.segment<3>(3);
  }
  double Airplane() const { return fw_.u[layout_.tilt(0)]; }
  /// Both tilts to `tilt`, keeping the MC law's differential tilt (its yaw).
  void SetTilts(InputVector<double>* u, double tilt) const {
    const double half = 0.5 * ((*u)[layout_.tilt(0)] - (*u)[layout_.tilt(1)]);
    (*u)[layout_.tilt(0)] = tilt + half;
    (*u)[layout_.tilt(1)] = tilt - half;
  }
  double ElevonBlend() const {
    return std::clamp((airspeed_f_ - p_.arsp_blend) / std::max(1e-6, p_.arsp_trans - p_.arsp_blend), 0.0, 1.0);
  }
  void BlendSurfaces(InputVector<double>* u, const InputVector<double>& fw, double k) const {
    for (int i = 0; i < layout_.num_surfaces(); ++i) {
      const int c = layout_.surface(i);
      (*u)[c] = (1 - k) * (*u)[c] + k * fw[c];
    }
  }

  /// The fixed-wing autopilot: L1 guidance → bank, TECS → thrust and pitch, attitude loops.
  InputVector<double> Fw(const Vector12<double>& x, const ReferenceSample& r) {
    const Eigen::Vector3d v_N = GroundVelocity(x);
    const Eigen::Vector2d vg = v_N.head<2>();
    const double V = std::max(airspeed_f_, 1.0), Vg = std::max(vg.norm(), 1.0);
    // L1 lateral guidance along the reference's track: a point L1 ahead on the local tangent at the
    // reference point, which the clock keeps abreast of the vehicle (FollowPath).
    const Eigen::Vector2d rv = r.v_N.head<2>() / reference_rate();  // the plan's velocity there
    const double ref_speed = rv.norm();
    const Eigen::Vector2d d = ref_speed > 0.5 ? Eigen::Vector2d(rv / ref_speed)
                                              : Eigen::Vector2d(std::cos(r.psi), std::sin(r.psi));
    const Eigen::Vector2d n(-d.y(), d.x());  // to the right of the track (north-east plane, seen from above)
    const Eigen::Vector2d e = x.head<2>() - r.p_N.head<2>();
    const double cross = n.dot(e), behind = -d.dot(e);
    const double L1 = std::max(5.0, p_.l1_damping * p_.l1_period * Vg / std::numbers::pi);
    const double ahead = std::sqrt(std::max(0.0, L1 * L1 - cross * cross));
    const Eigen::Vector2d to_point = (r.p_N.head<2>() + d * (-behind + ahead)) - x.head<2>();
    // η > 0: the point is to the right of the velocity; a lateral acceleration to the right is a
    // positive (right-wing-down) bank in FRD.
    const double eta = std::atan2(vg.x() * to_point.y() - vg.y() * to_point.x(), vg.dot(to_point));
    const double a_ff = n.dot(r.a_N.head<2>());  // the reference's own turn (its curvature)
    const double a_lat = 2 * Vg * Vg / L1 * std::sin(eta) + a_ff;
    const double phi_sp = std::clamp(std::atan(a_lat / g_), -p_.roll_limit, p_.roll_limit);
    lateral_accel_ = n * (g_ * std::tan(phi_sp));
    // TECS: the airspeed demand is the plan's speed over the ground at the reference point, through the
    // air. `p1: plan`: kept to the plan by the along-track error; `p1: px4` (the clock keeps the point
    // abreast): in the forward transition's leg FW_AIRSPD_TRIM, as PX4 flies once its transition is
    // done (the leg's speed plan is the timed plan's way up to speed, which there the tilt is).
    const double v_along = d.dot(vg);
    const double V_plan = V + (ref_speed - v_along);
    const double V_sp = std::clamp(!p_.px4_p1 ? V_plan + behind / p_.tecs_spd_tc
                                   : r.phase == FlightPhase::kForwardTransition ? p_.fw_airspeed_trim
                                                                               : V_plan,
                                   p_.fw_airspeed_min, p_.fw_airspeed_max);
    const double h = -x[2], hdot = -v_N.z(), h_ref = -r.p_N.z(), hdot_ref = -r.v_N.z();
    const double hdot_sp = std::clamp(hdot_ref + (h_ref - h) / p_.tecs_alt_tc, -3.0, 3.0);
    const double vdot_sp = std::clamp((V_sp - V) / p_.tecs_spd_tc, -2.0, 2.0);
    const double ste_error = (g_ * hdot_sp + V * vdot_sp) - (g_ * hdot + V * airspeed_rate_);
    const double seb_error = (g_ * hdot_sp - V * vdot_sp) - (g_ * hdot - V * airspeed_rate_);
    thrust_int_ = std::clamp(thrust_int_ + period_ * p_.tecs_int * ste_error / V, -3.0, 3.0);
    pitch_int_ = std::clamp(pitch_int_ + period_ * p_.tecs_int * seb_error / (V * g_), -0.2, 0.2);
    const double accel = (g_ * hdot_sp + V * vdot_sp) / V;  // the specific power the setpoints need, as an acceleration
    const double domega = (accel + ste_error / V + thrust_int_) / fw_.dudot_domega;
    const double theta_sp = std::clamp(fw_.theta + (g_ * hdot_sp - V * vdot_sp) / (V * g_) + seb_error / (V * g_) + pitch_int_,
                                       -p_.pitch_limit, p_.pitch_limit);
    // Attitude loops: second order at att_bandwidth (ζ = 0.8) through the control derivatives.
    const double w = p_.att_bandwidth, z = 0.8;
    const double eta_e = (w * w * (theta_sp - x[7]) - 2 * z * w * x[10]) / fw_.dqdot_deta_e;
    const double eta_a = (w * w * (phi_sp - x[6]) - 2 * z * w * x[9]) / fw_.dpdot_deta_a;
    const double r_sp = g_ * std::tan(x[6]) / V;  // coordinated turn
    const double d_omega = p_.yaw_damping * (r_sp - x[11]) / fw_.drdot_ddomega;
    InputVector<double> u = fw_.u;
    const double omega = fw_.u[layout_.omega(kLeft)] + domega;
    u[layout_.omega(kLeft)] = omega + d_omega;
    u[layout_.omega(kRight)] = omega - d_omega;
    const double e0 = 0.5 * (fw_.u[layout_.surface(kElevonLeft)] + fw_.u[layout_.surface(kElevonRight)]);
    const double a0 = 0.5 * (fw_.u[layout_.surface(kElevonLeft)] - fw_.u[layout_.surface(kElevonRight)]);
    u[layout_.surface(kElevonLeft)] = e0 + eta_e + a0 + eta_a;
    u[layout_.surface(kElevonRight)] = e0 + eta_e - a0 - eta_a;
    return u;
  }

  ActuatorLayout layout_;
  std::unique_ptr<Controller> mc_;
  InputVector<double> hover_u_;
  FwDesign fw_;
  Px4Params p_;
  /// The measured airspeed's low-pass (and its rate's): time constant [s], gain per update.
  static constexpr double kAirspeedTau = 0.25;
  /// The reference's heading rate at or below which its turn in place is over [rad/s] (far above a
  /// rounding residue).
  static constexpr double kRestRate = 1e-9;
  /// The virtual target (FollowPath): the time over which it closes its lag behind the vehicle along
  /// the track [s], the lag of its rate [s] (critically damped: kCatchUpTime = 4 kRateTau), the plan's
  /// speed below which the plan is at rest [m/s], and how close to 1 the returning rate is taken as 1.
  static constexpr double kCatchUpTime = 2.0, kRateTau = 0.5, kPlanAtRest = 0.5, kRateSnap = 1e-9;
  double period_, g_, airspeed_gain_, rate_gain_;
  Mode mode_ = Mode::kMc;
  double t_mode_ = 0, transition_start_ = 0, entry_altitude_ = 0;
  std::optional<double> aligning_since_;  ///< MC: since when the transition leg's turn has been over [s]
  double airspeed_f_ = 0, airspeed_rate_ = 0, thrust_int_ = 0, pitch_int_ = 0, ground_z_ = 0;
  double allowed_z_ = std::numeric_limits<double>::infinity();  ///< OverThePoint's hold (NED z) [m]
  InputVector<double> last_u_;   ///< the last command
  double tilt_at_switch_ = 0;    ///< the mean tilt commanded when the mode began [rad]
  Eigen::Vector2d lateral_accel_ = Eigen::Vector2d::Zero();  ///< FW's last lateral demand, north-east [m/s²]
  Eigen::Vector3d abort_p_ = Eigen::Vector3d::Zero();
  double abort_psi_ = 0;
};

/// The airplane trim at the FW trim airspeed and its control derivatives (linearization).
FwDesign DesignFw(const ControllerSetup& setup, double airspeed) {
  const Model<double> model(setup.vehicle, setup.environment);
  ForwardTrimSolver solver(model);
  ForwardTrimSpec spec;
  spec.mode = ForwardTrimMode::kAirplane;
  spec.airspeed = airspeed;
  const ForwardTrim trim = solver.Solve(spec);
  if (!trim.converged)
    throw ParameterError("fw_airspd_trim_m_s", fmt::format("value {} m/s: the airplane trim has no solution ({})",
                                                           airspeed, fmt::join(trim.violations, "; ")));
  const DesignPoint p = LinearizedDesignPoint(setup, trim.x, trim.u);
  const ActuatorLayout layout(setup.vehicle);
  const int wl = layout.omega(kLeft), wr = layout.omega(kRight);
  const int el = layout.surface(kElevonLeft), er = layout.surface(kElevonRight);
  FwDesign d;
  d.u = trim.u;
  d.theta = trim.x[7];
  d.dudot_domega = p.B(3, wl) + p.B(3, wr);
  d.dqdot_deta_e = p.B(10, el) + p.B(10, er);
  d.dpdot_deta_a = p.B(9, el) - p.B(9, er);
  d.drdot_ddomega = p.B(11, wl) - p.B(11, wr);
  for (const auto& [name, value] : {std::pair{"thrust", d.dudot_domega}, {"elevator", d.dqdot_deta_e},
                                    {"aileron", d.dpdot_deta_a}, {"differential thrust", d.drdot_ddomega}})
    if (!(std::abs(value) > 1e-9))
      throw ParameterError("fw_airspd_trim_m_s", fmt::format("the airplane trim at {} m/s has no {} authority "
                                                             "(its control derivative is {})", airspeed, name, value));
  return d;
}

/// The options: key (units in the name), the parameter, its range in the key's unit, SI per that unit.
struct Px4Option {
  const char* key;
  double Px4Params::*field;
  double min, max, unit;
};
constexpr Px4Option kPx4Options[] = {
    {"vt_f_trans_dur_s", &Px4Params::f_trans_dur, 0.1, 60, 1},
    {"vt_tilt_trans", &Px4Params::tilt_trans, 0, 1, 1},
    {"vt_arsp_blend_m_s", &Px4Params::arsp_blend, 0, 100, 1},
    {"vt_arsp_trans_m_s", &Px4Params::arsp_trans, 0.1, 100, 1},
    {"vt_trans_p2_dur_s", &Px4Params::trans_p2_dur, 0.01, 60, 1},
    {"vt_bt_tilt_dur_s", &Px4Params::bt_tilt_dur, 0.01, 60, 1},
    {"vt_trans_timeout_s", &Px4Params::trans_timeout, 1, 600, 1},
    {"mis_yaw_err_deg", &Px4Params::yaw_err, 0.1, 180, kDegToRad},
    {"mis_yaw_tmt_s", &Px4Params::yaw_tmt, -1, 600, 1},
    {"vt_qc_alt_loss_m", &Px4Params::qc_alt_loss, 0.1, 1000, 1},
    {"vt_fw_qc_r_deg", &Px4Params::fw_qc_roll, 1, 180, kDegToRad},
    {"vt_fw_qc_p_deg", &Px4Params::fw_qc_pitch, 1, 180, kDegToRad},
    {"vt_fw_alt_err_m", &Px4Params::fw_alt_err, 0.1, 1000, 1},
    {"fw_airspd_trim_m_s", &Px4Params::fw_airspeed_trim, 1, 100, 1},
    {"fw_airspd_min_m_s", &Px4Params::fw_airspeed_min, 0.1, 100, 1},
    {"fw_airspd_max_m_s", &Px4Params::fw_airspeed_max, 0.1, 200, 1},
    {"fw_t_alt_tc_s", &Px4Params::tecs_alt_tc, 0.1, 100, 1},
    {"fw_t_tas_tc_s", &Px4Params::tecs_spd_tc, 0.1, 100, 1},
    {"fw_l1_period_s", &Px4Params::l1_period, 1, 100, 1},
    {"fw_r_lim_deg", &Px4Params::roll_limit, 1, 80, kDegToRad},
};

}  // namespace

ControllerType Px4StyleType() {
  return {"px4-style",
          "PX4's tilt-rotor mode machine: MC (lqi), front transition P1/P2, FW (TECS, L1, attitude loops), back "
          "transition, quad-chute",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            if (!HasWingAndElevons(setup.vehicle))
              throw ParameterError("type", "px4-style flies a vehicle with a wing and elevons (the fixed-wing mode "
                                           "needs them); this vehicle has none: use a multicopter controller");
            Px4Params p;
            for (const Px4Option& o : kPx4Options)
              p.*o.field = options.Number(o.key, p.*o.field / o.unit, o.min, o.max) * o.unit;
            // The front transition: `plan` (the MC law flies the mission's timed plan) or `px4` (PX4's P1,
            // the tilt alone accelerating, and path following from there to the back transition).
            p.px4_p1 = options.Choice("p1", {"plan", "px4"}, "plan") == "px4";
            if (p.arsp_blend > p.arsp_trans)
              throw ParameterError("vt_arsp_blend_m_s", fmt::format("value {} must not exceed vt_arsp_trans_m_s ({})",
                                                                    p.arsp_blend, p.arsp_trans));
            if (p.fw_airspeed_min > p.fw_airspeed_max)
              throw ParameterError("fw_airspd_min_m_s", fmt::format("value {} must not exceed fw_airspd_max_m_s ({})",
                                                                    p.fw_airspeed_min, p.fw_airspeed_max));
            // MC: the multicopter position and attitude law, lqi at its defaults (integral action, as
            // PX4's multicopter position controller has).
            std::unique_ptr<Controller> mc = MakeController("lqi", setup, ControllerOptions{});
            const HoverTrim hover = SolveHoverTrim(Model<double>(setup.vehicle, setup.environment));
            const FwDesign fw = DesignFw(setup, p.fw_airspeed_trim);
            return std::make_unique<Px4Style>(setup.vehicle, std::move(mc), hover.u, fw, p, 1.0 / setup.rate,
                                              setup.environment.gravity);
          },
          /*needs_wing=*/true};
}

}  // namespace tiltrotor::controllers
