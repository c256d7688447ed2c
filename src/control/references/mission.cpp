// SPDX-License-Identifier: GPL-3.0-or-later
// The VTOL mission reference: legs built from path segments (lines, horizontal arcs) flown with
// smooth speed plans.
#include "tiltrotor/control/references/mission.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "common.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

constexpr double kPi = std::numbers::pi;

// ---- speed plans: pieces of quintic speed change ----------------------------------------------------

/// One piece of a speed plan: the speed goes from v0 to v1 over T with the quintic smoothstep
/// S(σ) = 10σ³ − 15σ⁴ + 6σ⁵ (a constant speed when v0 = v1).
struct SpeedPiece {
  double T, v0, v1;
  /// Distance, speed, acceleration and jerk τ ∈ [0, T] into the piece.
  Eigen::Vector4d At(double tau) const {
    const double d = v1 - v0;
    if (T <= 0) return {0, v1, 0, 0};
    const double s = std::clamp(tau / T, 0.0, 1.0);
    const double s2 = s * s, s3 = s2 * s;
    return {v0 * tau + d * T * (2.5 * s2 * s2 - 3 * s2 * s3 + s3 * s3), v0 + d * (10 * s3 - 15 * s2 * s2 + 6 * s3 * s2),
            d / T * (30 * s2 - 60 * s3 + 30 * s2 * s2), d / (T * T) * (60 * s - 180 * s2 + 120 * s3)};
  }
  double Distance() const { return 0.5 * (v0 + v1) * T; }
};
/// Duration of a quintic speed change of `dv` whose peak acceleration is `accel`: 1.875 |dv|/accel.
double RampTime(double dv, double accel) { return 1.875 * std::abs(dv) / accel; }

/// A sequence of speed pieces: s(τ) and its derivatives, τ from the plan's start.
class SpeedPlan {
 public:
  void Add(double T, double v0, double v1) {
    if (T > 0) pieces_.push_back({T, v0, v1});
  }
  /// Rest-to-rest over `distance` with speed ≤ v_max and acceleration ≤ accel.
  static SpeedPlan RestToRest(double distance, double v_max, double accel) {
    SpeedPlan p;
    const double v = std::min(v_max, std::sqrt(accel * distance / 1.875));
    const double ramp = RampTime(v, accel);
    p.Add(ramp, 0, v);
    p.Add((distance - v * ramp) / v, v, v);
    p.Add(ramp, v, 0);
    return p;
  }
  double Duration() const {
    double t = 0;
    for (const SpeedPiece& q : pieces_) t += q.T;
    return t;
  }
  double Distance() const {
    double s = 0;
    for (const SpeedPiece& q : pieces_) s += q.Distance();
    return s;
  }
  /// [s, ṡ, s̈, s⃛] at τ (held at the ends: before the start at rest at 0, after the end at the final speed).
  Eigen::Vector4d At(double tau) const {
    double s0 = 0;
    for (const SpeedPiece& q : pieces_) {
      if (tau < q.T) {
        Eigen::Vector4d r = q.At(std::max(tau, 0.0));
        r[0] += s0;
        return r;
      }
      tau -= q.T;
      s0 += q.Distance();
    }
    const double v = pieces_.empty() ? 0 : pieces_.back().v1;
    return {s0 + v * tau, v, 0, 0};
  }

 private:
  std::vector<SpeedPiece> pieces_;
};

// ---- paths: lines and horizontal arcs ----------------------------------------------------------------

/// A segment parametrised by arc length s ∈ [0, length]: position and the first three s-derivatives.
struct Segment {
  bool arc = false;
  Eigen::Vector3d p0, d;  ///< line: start and unit direction
  Eigen::Vector3d c;      ///< arc: centre (at the arc's altitude)
  double R = 0, theta0 = 0, sigma = 1;  ///< arc: radius, start angle (from north toward east), +1 clockwise
  double length = 0;
  double psi0 = 0;        ///< the track heading at the segment's start (continuous along the path)

  /// [P, P', P'', P'''] at s.
  std::array<Eigen::Vector3d, 4> At(double s) const {
    if (!arc) return {p0 + d * s, d, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    const double th = theta0 + sigma * s / R;
    const Eigen::Vector3d radial(std::cos(th), std::sin(th), 0), tangent(-std::sin(th), std::cos(th), 0);
    return {c + R * radial, sigma * tangent, -radial / R, -sigma * tangent / (R * R)};
  }
  double Heading(double s) const { return arc ? psi0 + sigma * s / R : psi0; }
  double HeadingRate() const { return arc ? sigma / R : 0; }  ///< dψ/ds
};

/// Heading of a horizontal direction (north, east).
double HeadingOf(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

class Path {
 public:
  void Line(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double psi) {
    Segment g;
    g.p0 = p0;
    g.length = (p1 - p0).norm();
    if (g.length <= 0) return;
    g.d = (p1 - p0) / g.length;
    g.psi0 = psi;
    Push(g);
  }
  /// A horizontal arc about `c` from the point at angle theta0, sweeping `sweep` (signed: > 0 clockwise).
  void Arc(const Eigen::Vector3d& c, double R, double theta0, double sweep, double psi0) {
    if (std::abs(sweep) <= 0) return;
    Segment g;
    g.arc = true;
    g.c = c;
    g.R = R;
    g.theta0 = theta0;
    g.sigma = sweep > 0 ? 1 : -1;
    g.length = std::abs(sweep) * R;
    g.psi0 = psi0;
    Push(g);
  }
  double Length() const { return starts_.empty() ? 0 : starts_.back() + segments_.back().length; }
  bool Empty() const { return segments_.empty(); }
  const Segment& Find(double s, double* local) const {
    std::size_t i = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), s) - starts_.begin());
    i = i == 0 ? 0 : i - 1;
    *local = std::clamp(s - starts_[i], 0.0, segments_[i].length);
    return segments_[i];
  }
  const Segment& Last() const { return segments_.back(); }
  /// The end point and the track heading there.
  Eigen::Vector3d End() const { return segments_.back().At(segments_.back().length)[0]; }
  double EndHeading() const { return segments_.back().Heading(segments_.back().length); }

 private:
  void Push(const Segment& g) {
    starts_.push_back(Length());
    segments_.push_back(g);
  }
  std::vector<Segment> segments_;
  std::vector<double> starts_;
};

/// The turn of radius R from (p, ψ) toward the horizontal point w after which the track points at w
/// (the C of a Dubins CS path), appended to `path`; *tangent gets the point where the turn ends (p if
/// w is straight ahead). False if w lies inside the turn circle (it cannot be reached).
bool TurnToward(Path& path, const Eigen::Vector3d& p, double psi, const Eigen::Vector2d& w, double R,
                Eigen::Vector2d* tangent) {
  const Eigen::Vector2d f(std::cos(psi), std::sin(psi)), right(-std::sin(psi), std::cos(psi));
  const Eigen::Vector2d q0 = w - p.head<2>();
  const double cross = f.x() * q0.y() - f.y() * q0.x();
  *tangent = p.head<2>();
  if (std::abs(cross) < 1e-9 * std::max(1.0, q0.norm()) && f.dot(q0) > 0) return true;  // straight ahead
  const double sigma = cross > 0 ? 1 : -1;
  const Eigen::Vector2d c = p.head<2>() + sigma * R * right;
  const Eigen::Vector2d q = w - c;
  const double dq = q.norm();
  if (dq < R * (1 + 1e-9)) return false;
  const double theta_t = std::atan2(q.y(), q.x()) - sigma * std::acos(R / dq);
  const Eigen::Vector2d r0 = p.head<2>() - c;
  const double theta0 = std::atan2(r0.y(), r0.x());
  double sweep = sigma * (theta_t - theta0);
  sweep = std::fmod(std::fmod(sweep, 2 * kPi) + 2 * kPi, 2 * kPi);
  path.Arc(Eigen::Vector3d(c.x(), c.y(), p.z()), R, theta0, sigma * sweep, psi);
  *tangent = c + R * Eigen::Vector2d(std::cos(theta_t), std::sin(theta_t));
  return true;
}

/// An angle reduced to [0, 2π), a whisker below 2π counted as 0 (no turn).
double Sweep(double a) {
  a = std::fmod(std::fmod(a, 2 * kPi) + 2 * kPi, 2 * kPi);
  return a > 2 * kPi - 1e-9 ? 0.0 : a;
}

/// The shortest turn–straight–turn path (Dubins CSC) of radius R from (p, ψ) to the horizontal point
/// `a` reached with track heading χ, appended to `path`: of the four (a right or left turn at each
/// end), the shortest that exists (the two with turns of opposite sense need the circles ≥ 2R apart;
/// the two of the same sense always exist).
void ApproachAlong(Path& path, const Eigen::Vector3d& p, double psi, const Eigen::Vector2d& a, double chi, double R) {
  const auto right = [](double h) { return Eigen::Vector2d(-std::sin(h), std::cos(h)); };
  struct Candidate {
    double length = std::numeric_limits<double>::infinity();
    double s1 = 1, s2 = 1, sweep1 = 0, sweep2 = 0, line = 0;
    Eigen::Vector2d c1, c2, t1, t2;
  } best;
  for (const double s1 : {1.0, -1.0})
    for (const double s2 : {1.0, -1.0}) {
      Candidate k;
      k.s1 = s1;
      k.s2 = s2;
      k.c1 = p.head<2>() + s1 * R * right(psi);
      k.c2 = a + s2 * R * right(chi);
      const Eigen::Vector2d d = k.c2 - k.c1;
      const double D = d.norm();
      if (s1 == s2) {
        k.line = D > 1e-9 * R ? HeadingOf(d) : chi;  // one circle: the turn alone
      } else {
        if (D < 2 * R) continue;
        k.line = HeadingOf(d) + std::atan2(2 * s1 * R, std::sqrt(D * D - 4 * R * R));
      }
      k.t1 = k.c1 - s1 * R * right(k.line);
      k.t2 = k.c2 - s2 * R * right(k.line);
      k.sweep1 = Sweep(s1 * (k.line - psi));
      k.sweep2 = Sweep(s2 * (chi - k.line));
      k.length = R * (k.sweep1 + k.sweep2) + (k.t2 - k.t1).norm();
      if (k.length < best.length) best = k;
    }
  const double z = p.z();
  const Eigen::Vector2d r1 = p.head<2>() - best.c1, r2 = best.t2 - best.c2;
  path.Arc(Eigen::Vector3d(best.c1.x(), best.c1.y(), z), R, std::atan2(r1.y(), r1.x()), best.s1 * best.sweep1, psi);
  const double psi_line = psi + best.s1 * best.sweep1;
  path.Line(Eigen::Vector3d(best.t1.x(), best.t1.y(), z), Eigen::Vector3d(best.t2.x(), best.t2.y(), z), psi_line);
  path.Arc(Eigen::Vector3d(best.c2.x(), best.c2.y(), z), R, std::atan2(r2.y(), r2.x()), best.s2 * best.sweep2,
           psi_line);
}

/// The cubic Hermite interpolant at u ∈ [0, 1] of a step of length h from (s0, ṡ0) to (s1, ṡ1).
double Hermite(double s0, double v0, double s1, double v1, double h, double u) {
  return (1 + 2 * u) * (1 - u) * (1 - u) * s0 + u * (1 - u) * (1 - u) * h * v0 + u * u * (3 - 2 * u) * s1 +
         u * u * (u - 1) * h * v1;
}

/// The along-track motion s(τ) of a forward-flight leg: its speed through the air along the track
/// follows a speed plan V(τ), and the wind the mission is planned for adds its component along the
/// track, W(χ) = w_N cos χ + w_E sin χ (a tailwind > 0): ṡ = V(τ) + W(χ(s)). In still air that is the
/// plan itself. In wind, s(τ) is integrated once (classical RK4 on a 10-ms grid, cubic Hermite between
/// the nodes) and ṡ, s̈ = V̇ + W′ χ′ ṡ, s⃛ = V̈ − W χ′² ṡ² + W′ χ′ s̈ (χ′ = dχ/ds) follow from the
/// equation at s(τ), so the derivatives are those of the position to the integration's accuracy.
class TrackMotion {
 public:
  explicit TrackMotion(const Eigen::Vector2d& wind = Eigen::Vector2d::Zero()) : wind_(wind) {}
  bool still() const { return wind_.isZero(0); }
  /// The wind's component along the track heading χ [m/s].
  double Along(double chi) const { return wind_.x() * std::cos(chi) + wind_.y() * std::sin(chi); }
  /// Appends a speed change v0 → v1 of the airspeed along the track over T.
  void Add(double T, double v0, double v1) { air_.Add(T, v0, v1); }
  /// How long the airspeed v, held after the plan's end, takes to bring the track distance to `s`
  /// (negative if the plan already goes beyond it); NaN if the ground speed falls to zero first (a
  /// headwind as strong as the airspeed).
  double HoldTime(double v, double s, const Path& path) const {
    if (still()) return (s - air_.Distance()) / v;
    const Table t = Integrate(path, s, std::numeric_limits<double>::infinity(), v);
    return t.reached ? t.T - air_.Duration() : std::numeric_limits<double>::quiet_NaN();
  }
  /// Integrates the complete plan along `path` (a no-op in still air).
  void Finish(const Path& path) {
    if (!still())
      table_ = Integrate(path, std::numeric_limits<double>::infinity(), air_.Duration(), air_.At(air_.Duration())[1]);
  }
  double Duration() const { return air_.Duration(); }
  /// [s, ṡ, s̈, s⃛] at τ (held at the ends as SpeedPlan::At).
  Eigen::Vector4d At(double tau, const Path& path) const {
    if (still()) return air_.At(tau);
    tau = std::clamp(tau, 0.0, table_.T);
    const std::size_t n = table_.s.size();
    const std::size_t k = std::min(static_cast<std::size_t>(tau / kStep), n - 2);
    const double s = Hermite(table_.s[k], table_.v[k], table_.s[k + 1], table_.v[k + 1], kStep,
                             (tau - static_cast<double>(k) * kStep) / kStep);
    const Eigen::Vector4d a = air_.At(tau);
    double local = 0;
    const Segment& g = path.Find(s, &local);
    const double chi = g.Heading(local), chi_s = g.HeadingRate();
    const double W = Along(chi), dW = -wind_.x() * std::sin(chi) + wind_.y() * std::cos(chi);
    const double v = a[1] + W;
    const double acc = a[2] + dW * chi_s * v;
    return {s, v, acc, a[3] - W * chi_s * chi_s * v * v + dW * chi_s * acc};
  }

 private:
  static constexpr double kStep = 0.01;  ///< [s]
  struct Table {
    std::vector<double> s, v;  ///< s and ṡ at the nodes k·kStep
    double T = 0;              ///< where the integration stopped
    bool reached = false;      ///< the target distance was reached (T: when)
  };
  /// RK4 from s = 0 until the distance `target` (a crossing: T is when) or the time `t_end`, or until
  /// the ground speed falls to zero; the airspeed `v_hold` after the plan's end.
  Table Integrate(const Path& path, double target, double t_end, double v_hold) const {
    const double plan_end = air_.Duration();
    const auto f = [&](double tau, double s) {
      double local = 0;
      const Segment& g = path.Find(s, &local);
      return (tau < plan_end ? air_.At(tau)[1] : v_hold) + Along(g.Heading(local));
    };
    Table t;
    double tau = 0, s = 0;
    t.s.push_back(s);
    t.v.push_back(f(0, 0));
    for (;;) {
      const double h = kStep;
      const double k1 = f(tau, s), k2 = f(tau + h / 2, s + h / 2 * k1), k3 = f(tau + h / 2, s + h / 2 * k2),
                   k4 = f(tau + h, s + h * k3);
      const double s1 = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), v1 = f(tau + h, s1);
      if (s1 >= target) {  // the crossing, by bisection on the node-to-node Hermite cubic
        double lo = 0, hi = 1;
        const double v0 = t.v.back();
        for (int i = 0; i < 60; ++i) {
          const double u = 0.5 * (lo + hi);
          (Hermite(s, v0, s1, v1, h, u) < target ? lo : hi) = u;
        }
        t.T = tau + 0.5 * (lo + hi) * h;
        t.reached = true;
        t.s.push_back(s1);
        t.v.push_back(v1);
        return t;
      }
      if (v1 <= 0 || tau + h >= t_end) {
        t.T = std::min(tau + h, t_end);
        t.s.push_back(s1);
        t.v.push_back(v1);
        return t;
      }
      tau += h;
      s = s1;
      t.s.push_back(s);
      t.v.push_back(v1);
    }
  }
  SpeedPlan air_;
  Eigen::Vector2d wind_;
  Table table_;
};

/// Straight lines through the horizontal points pts[0] → … → pts[n−1] at height z, each interior
/// corner cut by a turn of radius R that begins R tan(|Δ|/2) before it and ends as far after it
/// (Δ: the change of track). `psi` is the heading of the first line, continued. Returns the index of
/// the first point whose lines are too short for its turns, or 0 if all fit.
std::size_t Polyline(Path& path, const std::vector<Eigen::Vector2d>& pts, double z, double R, double psi) {
  const std::size_t n = pts.size();
  std::vector<double> cut(n, 0.0), turn(n, 0.0);
  const auto dir = [&](std::size_t i) -> Eigen::Vector2d { return (pts[i + 1] - pts[i]).normalized(); };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = dir(i - 1), b = dir(i);
    turn[i] = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    cut[i] = R * std::tan(std::abs(turn[i]) / 2);
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
    if ((pts[i + 1] - pts[i]).norm() < cut[i] + cut[i + 1] - 1e-9) return i + 1;
  psi = references::NearestBranch(HeadingOf(dir(0)), psi);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = dir(i);
    const Eigen::Vector2d a = pts[i] + d * cut[i], b = pts[i + 1] - d * cut[i + 1];
    path.Line(Eigen::Vector3d(a.x(), a.y(), z), Eigen::Vector3d(b.x(), b.y(), z), psi);
    if (i + 2 < n && turn[i + 1] != 0) {
      const double sigma = turn[i + 1] > 0 ? 1 : -1;
      const Eigen::Vector2d c = b + sigma * R * Eigen::Vector2d(-d.y(), d.x());
      const Eigen::Vector2d r0 = b - c;
      path.Arc(Eigen::Vector3d(c.x(), c.y(), z), R, std::atan2(r0.y(), r0.x()), turn[i + 1], psi);
      psi += turn[i + 1];
    }
  }
  return 0;
}

/// Everything the mission reference evaluates for one leg.
struct LegMotion {
  MissionLeg::Type type;
  double t0 = 0, t1 = 0;     ///< the leg's time span [s]
  Eigen::Vector3d p0;        ///< where it starts
  double psi0 = 0;           ///< heading at the start
  // The horizontal (or vertical, for take-off and landing) path and its speed plan, from t_path:
  // `speed` for take-off and landing, `track` (the airspeed along the track in the planned wind) for
  // the transition and the forward-flight legs.
  Path path;
  SpeedPlan speed;
  std::optional<TrackMotion> track;
  double t_path = 0;
  // A vertical move superimposed (take-off and landing have theirs on the path): Δz over `vertical`.
  double dz = 0;
  SpeedPlan vertical;
  // A turn in place before the path (transition): Δψ over `yaw`.
  double dpsi = 0;
  SpeedPlan yaw;
  bool track_heading = false;  ///< ψ follows the path's track (forward flight); else ψ0 + yaw
  bool heading_free = false;   ///< ReferenceSample::heading_free (set once every leg is known)
  double wait_within = 0;      ///< ReferenceSample::wait_within (a land leg's descend_within)
};

}  // namespace

const char* ToString(MissionLeg::Type type) {
  switch (type) {
    case MissionLeg::Type::kTakeoff: return "takeoff";
    case MissionLeg::Type::kHover: return "hover";
    case MissionLeg::Type::kTransition: return "transition";
    case MissionLeg::Type::kCruise: return "cruise";
    case MissionLeg::Type::kBackTransition: return "back-transition";
    case MissionLeg::Type::kLand: return "land";
  }
  return "?";
}

namespace {
using LegType = MissionLeg::Type;
// Each leg type's numeric keys (io/mission_config.cpp reads the same keys; a test holds the two alike).
constexpr MissionLegNumber kAltitude{"altitude_m", 1, [](MissionLeg& l, double v) { l.altitude = v; }};
constexpr MissionLegNumber kClimbRate{"climb_rate_m_s", 1, [](MissionLeg& l, double v) { l.vertical_speed = v; }};
constexpr MissionLegNumber kVerticalAccel{"vertical_accel_m_s2", 1, [](MissionLeg& l, double v) { l.vertical_accel = v; }};
constexpr MissionLegNumber kAirspeed{"airspeed_m_s", 1, [](MissionLeg& l, double v) { l.airspeed = v; }};
constexpr MissionLegNumber kAccel{"accel_m_s2", 1, [](MissionLeg& l, double v) { l.accel = v; }};
constexpr MissionLegNumber kBankMax{"bank_max_deg", kDegToRad, [](MissionLeg& l, double v) { l.bank_max = v; }};
constexpr MissionLegNumber kTakeoffNumbers[] = {kAltitude, kClimbRate, kVerticalAccel};
constexpr MissionLegNumber kHoverNumbers[] = {{"duration_s", 1, [](MissionLeg& l, double v) { l.duration = v; }}};
constexpr MissionLegNumber kTransitionNumbers[] = {
    kAirspeed,
    {"heading", 1, [](MissionLeg& l, double v) { l.heading = v; }},
    {"heading_deg", kDegToRad, [](MissionLeg& l, double v) { l.heading = v; }},
    kAccel,
    {"yaw_rate_deg_s", kDegToRad, [](MissionLeg& l, double v) { l.yaw_rate = v; }},
    {"yaw_accel_deg_s2", kDegToRad, [](MissionLeg& l, double v) { l.yaw_accel = v; }}};
constexpr MissionLegNumber kCruiseNumbers[] = {kAirspeed, kBankMax, kAccel, kAltitude, kClimbRate, kVerticalAccel};
constexpr MissionLegNumber kBackTransitionNumbers[] = {
    {"heading", 1, [](MissionLeg& l, double v) { l.approach_heading = v; }},
    {"heading_deg", kDegToRad, [](MissionLeg& l, double v) { l.approach_heading = v; }},
    {"decel_m_s2", 1, [](MissionLeg& l, double v) { l.accel = v; }},
    kBankMax};
constexpr MissionLegNumber kLandNumbers[] = {
    kAltitude,
    {"descent_rate_m_s", 1, [](MissionLeg& l, double v) { l.descent_speed = v; }},
    kVerticalAccel,
    {"descend_within_m", 1, [](MissionLeg& l, double v) { l.descend_within = v; }}};
}  // namespace

std::span<const MissionLegNumber> MissionLegNumbers(MissionLeg::Type type) {
  switch (type) {
    case LegType::kTakeoff: return kTakeoffNumbers;
    case LegType::kHover: return kHoverNumbers;
    case LegType::kTransition: return kTransitionNumbers;
    case LegType::kCruise: return kCruiseNumbers;
    case LegType::kBackTransition: return kBackTransitionNumbers;
    case LegType::kLand: return kLandNumbers;
  }
  return {};
}

struct MissionReference::Impl {
  MissionStart start;
  std::vector<MissionLeg> spec;  ///< the legs as given
  double t_start = 0;
  std::vector<LegMotion> legs;
  std::vector<Span> spans;

  ReferenceSample Evaluate(const LegMotion& L, double t) const {
    ReferenceSample r;
    r.p_N = L.p0;
    r.psi = L.psi0;
    const double tau = t - L.t0;
    if (L.dpsi != 0) {
      const Eigen::Vector4d y = L.yaw.At(tau);
      const double sgn = L.dpsi > 0 ? 1 : -1;
      r.psi = L.psi0 + sgn * y[0];
      r.psi_rate = sgn * y[1];
    }
    if (!L.path.Empty()) {
      const Eigen::Vector4d s = L.track ? L.track->At(tau - L.t_path, L.path) : L.speed.At(tau - L.t_path);
      double local = 0;
      const Segment& g = L.path.Find(s[0], &local);
      const auto P = g.At(local);
      r.p_N = P[0];
      r.v_N = P[1] * s[1];
      r.a_N = P[2] * s[1] * s[1] + P[1] * s[2];
      r.j_N = P[3] * s[1] * s[1] * s[1] + 3 * P[2] * s[1] * s[2] + P[1] * s[3];
      if (L.track_heading && tau >= L.t_path) {
        r.psi = g.Heading(local);
        r.psi_rate = g.HeadingRate() * s[1];
      }
    }
    if (L.dz != 0) {
      const Eigen::Vector4d z = L.vertical.At(tau);
      const double sgn = L.dz > 0 ? 1 : -1;  // dz: change of the NED z
      r.p_N.z() += sgn * z[0];
      r.v_N.z() += sgn * z[1];
      r.a_N.z() += sgn * z[2];
      r.j_N.z() += sgn * z[3];
    }
    return r;
  }
};

namespace {

/// Builds the legs one after another, carrying the state at the end of the previous one.
class Builder {
 public:
  Builder(const MissionStart& start, MissionReference::Impl* m) : m_(m), g_(start.gravity), wind_(start.wind) {
    p_ = start.p_N;
    psi_ = start.psi;
    t_ = start.t_start;
  }

  void Add(const MissionLeg& leg, std::size_t k) {
    const std::string at = fmt::format("legs[{}]", k);
    const auto fail = [&](const std::string& field, const std::string& message) {
      return ParameterError(field.empty() ? at : at + "." + field, message);
    };
    const auto positive = [&](const char* field, double v) {
      if (!(std::isfinite(v) && v > 0)) throw fail(field, "must be > 0");
    };
    const char* name = ToString(leg.type);
    const bool forward = leg.type == MissionLeg::Type::kCruise || leg.type == MissionLeg::Type::kBackTransition;
    if (forward && speed_ == 0)
      throw fail("type", fmt::format("a {} leg needs forward flight, but the vehicle is hovering here ({}): put a "
                                     "transition before it",
                                     name, k == 0 ? "the mission starts in hover" : "after the previous leg"));
    if (!forward && speed_ > 0)
      throw fail("type", fmt::format("a {} leg starts in hover, but the vehicle flies at {:.3g} m/s here: put a "
                                     "back-transition before it",
                                     name, speed_));
    LegMotion L;
    L.type = leg.type;
    L.t0 = t_;
    L.p0 = p_;
    L.psi0 = psi_;
    double duration = 0;
    switch (leg.type) {
      case MissionLeg::Type::kTakeoff:
      case MissionLeg::Type::kLand: {
        const bool up = leg.type == MissionLeg::Type::kTakeoff;
        const double rate = up ? leg.vertical_speed : leg.descent_speed;
        positive(up ? "vertical_speed" : "descent_speed", rate);
        positive("vertical_accel", leg.vertical_accel);
        const double target = leg.altitude.value_or(0.0);
        const double h = -p_.z();
        if (!leg.altitude && up) throw fail("altitude", "a take-off needs the altitude to climb to");
        if (!std::isfinite(target)) throw fail("altitude", "must be a finite altitude in m");
        if (up ? !(target > h) : !(target < h))
          throw fail("altitude", fmt::format("{:.4g} m is not {} the vehicle's {:.4g} m here: a {} goes {}", target,
                                             up ? "above" : "below", h, name, up ? "up" : "down"));
        const Eigen::Vector3d p1(p_.x(), p_.y(), -target);
        L.path.Line(p_, p1, psi_);
        L.speed = SpeedPlan::RestToRest(std::abs(target - h), rate, leg.vertical_accel);
        duration = L.speed.Duration();
        p_ = p1;
        if (!up) {
          if (!(std::isfinite(leg.descend_within) && leg.descend_within >= 0))
            throw fail("descend_within", "must be >= 0 m (0: the descent never waits)");
          L.wait_within = leg.descend_within;
        }
        break;
      }
      case MissionLeg::Type::kHover:
        if (!(std::isfinite(leg.duration) && leg.duration >= 0))
          throw fail("duration", "must be >= 0 s");
        duration = leg.duration;
        break;
      case MissionLeg::Type::kTransition: {
        positive("airspeed", leg.airspeed);
        positive("accel", leg.accel);
        positive("yaw_rate", leg.yaw_rate);
        positive("yaw_accel", leg.yaw_accel);
        const double heading = references::NearestBranch(leg.heading, psi_);
        L.dpsi = heading - psi_;
        double t_yaw = 0;
        if (std::abs(L.dpsi) > 1e-12) {
          L.yaw = SpeedPlan::RestToRest(std::abs(L.dpsi), leg.yaw_rate, leg.yaw_accel);
          t_yaw = L.yaw.Duration();
        }
        L.t_path = t_yaw;
        // From hover (ground speed 0: an airspeed −W along the track) to the airspeed V, i.e. the
        // ground speed V + W, W the planned wind along the heading (still air: W = 0).
        TrackMotion track(wind_);
        const double v_ground = leg.airspeed + track.Along(heading);
        if (!(v_ground > 0))
          throw fail("airspeed", fmt::format("{:.3g} m/s heading {:.4g} deg: the planned headwind, {:.3g} m/s, leaves "
                                             "no speed over the ground; fly another heading or faster",
                                             leg.airspeed, leg.heading * 180 / kPi, -track.Along(heading)));
        const double ramp = RampTime(v_ground, leg.accel);
        track.Add(ramp, leg.airspeed - v_ground, leg.airspeed);
        const Eigen::Vector3d dir(std::cos(heading), std::sin(heading), 0);
        const Eigen::Vector3d p1 = p_ + dir * (0.5 * v_ground * ramp);
        L.path.Line(p_, p1, heading);
        track.Finish(L.path);
        L.track = std::move(track);
        L.track_heading = true;
        duration = t_yaw + ramp;
        p_ = p1;
        psi_ = heading;
        speed_ = leg.airspeed;
        break;
      }
      case MissionLeg::Type::kCruise:
      case MissionLeg::Type::kBackTransition: {
        positive("accel", leg.accel);
        if (!(std::isfinite(leg.bank_max) && leg.bank_max > 0 && leg.bank_max < kPi / 2))
          throw fail("bank_max", "must be in (0, 90) deg");
        const bool cruise = leg.type == MissionLeg::Type::kCruise;
        const double v1 = cruise && leg.airspeed > 0 ? leg.airspeed : speed_;
        if (!std::isfinite(v1) || v1 < 0) throw fail("airspeed", "must be >= 0 m/s");
        // The turns' radius is that of the fastest ground speed: the airspeed and the whole planned wind.
        const double v_max = std::max(speed_, v1) + wind_.norm();
        const double R = v_max * v_max / (g_ * std::tan(leg.bank_max));
        TrackMotion track(wind_);
        // HoldTime integrates from the leg's start: NaN if the ground speed reaches 0 before the hold ends.
        const auto no_headway = [&](const char* field) {
          return fail(field, fmt::format("the planned wind, {:.3g} m/s, is as strong as the airspeed {:.3g} m/s: the "
                                         "vehicle would stop over the ground; fly faster or another track",
                                         wind_.norm(), v1));
        };
        if (cruise) {
          const bool loiter = leg.loiter_turns > 0;
          if (loiter == !leg.waypoints.empty())
            throw fail("waypoints", "a cruise leg flies either waypoints or a loiter circle: give one of them");
          if (loiter) {
            const double r = leg.loiter_radius > 0 ? leg.loiter_radius : R;
            const double sigma = leg.loiter_clockwise ? 1 : -1;
            const Eigen::Vector2d right(-std::sin(psi_), std::cos(psi_));
            const Eigen::Vector2d c = p_.head<2>() + sigma * r * right;
            const Eigen::Vector2d r0 = p_.head<2>() - c;
            L.path.Arc(Eigen::Vector3d(c.x(), c.y(), p_.z()), r, std::atan2(r0.y(), r0.x()),
                       sigma * 2 * kPi * leg.loiter_turns, psi_);
          } else {
            FlyTo(L.path, leg.waypoints, R, fail, "waypoints");
          }
          const double ramp = RampTime(v1 - speed_, leg.accel);
          track.Add(ramp, speed_, v1);
          const double hold = track.HoldTime(v1, L.path.Length(), L.path);
          if (std::isnan(hold)) throw no_headway("airspeed");
          if (hold < 0)
            throw fail("airspeed", fmt::format("the speed change from {:.3g} to {:.3g} m/s at {:.3g} m/s² does not fit in "
                                               "the leg's {:.4g} m of path",
                                               speed_, v1, leg.accel, L.path.Length()));
          track.Add(hold, v1, v1);
        } else {
          if (leg.waypoints.size() > 1) throw fail("to", "a back-transition stops over one point at most");
          if (leg.approach_heading && leg.waypoints.empty())
            throw fail("heading", "an approach heading needs the point to stop over (to_m)");
          // The stop is a quintic change of the ground speed v, the airspeed v1 plus the planned wind
          // along the final track, down to 0 (the airspeed to −W, hovering in that wind).
          double v_ground = 0, stop = 0;
          const auto plan_stop = [&](double chi) {
            v_ground = v1 + track.Along(chi);
            if (!(v_ground > 0)) throw no_headway("to");
            stop = v_ground * RampTime(v_ground, leg.accel) / 2;
          };
          if (leg.waypoints.empty()) {
            plan_stop(psi_);
            const Eigen::Vector3d dir(std::cos(psi_), std::sin(psi_), 0);
            L.path.Line(p_, p_ + dir * stop, psi_);
          } else if (leg.approach_heading) {
            // Turn, straight, turn onto the approach track, which then runs one turn radius at speed
            // before the stop begins.
            const double chi = *leg.approach_heading;
            if (!leg.waypoints[0].allFinite()) throw fail("to", "must be two finite numbers [north, east] in m");
            plan_stop(chi);
            const Eigen::Vector2d dir(std::cos(chi), std::sin(chi)), a = leg.waypoints[0] - (stop + R) * dir;
            ApproachAlong(L.path, p_, psi_, a, chi, R);
            L.path.Line(Eigen::Vector3d(a.x(), a.y(), p_.z()),
                        Eigen::Vector3d(leg.waypoints[0].x(), leg.waypoints[0].y(), p_.z()),
                        L.path.Empty() ? psi_ : L.path.EndHeading());
          } else {
            FlyTo(L.path, leg.waypoints, R, fail, "to");
            plan_stop(L.path.EndHeading());
          }
          const double rest = L.path.Length() - stop;
          if (rest < -1e-9)
            throw fail("to", fmt::format("the stop point is {:.4g} m along the track; decelerating from {:.3g} m/s at "
                                         "{:.3g} m/s² takes {:.4g} m",
                                         L.path.Length(), v_ground, leg.accel, stop));
          if (!track.still() && L.path.Last().length < stop - 1e-9)
            throw fail("to", fmt::format("in the planned wind the stop must lie on the final straight (the wind along "
                                         "it constant), which is {:.4g} m long; decelerating from {:.3g} m/s over the "
                                         "ground takes {:.4g} m: give an approach heading (heading_deg) or move the "
                                         "point",
                                         L.path.Last().length, v_ground, stop));
          const double hold = track.HoldTime(v1, std::max(rest, 0.0), L.path);
          if (std::isnan(hold)) throw no_headway("to");
          track.Add(hold, v1, v1);
          track.Add(RampTime(v_ground, leg.accel), v1, v1 - v_ground);
        }
        track.Finish(L.path);
        L.track = std::move(track);
        L.track_heading = true;
        duration = L.track->Duration();
        if (cruise && leg.altitude) {
          positive("vertical_speed", leg.vertical_speed);
          positive("vertical_accel", leg.vertical_accel);
          if (!std::isfinite(*leg.altitude)) throw fail("altitude", "must be a finite altitude in m");
          L.dz = -(*leg.altitude - (-p_.z()));
          if (std::abs(L.dz) > 0) {
            L.vertical = SpeedPlan::RestToRest(std::abs(L.dz), leg.vertical_speed, leg.vertical_accel);
            if (L.vertical.Duration() > duration)
              throw fail("altitude", fmt::format("the climb to {:.4g} m takes {:.4g} s at {:.3g} m/s; the leg lasts "
                                                 "{:.4g} s: lengthen it or climb faster",
                                                 *leg.altitude, L.vertical.Duration(), leg.vertical_speed, duration));
          }
        }
        p_ = L.path.End();
        p_.z() += L.dz;
        psi_ = L.path.EndHeading();
        speed_ = cruise ? v1 : 0;
        break;
      }
    }
    L.t1 = t_ + duration;
    t_ = L.t1;
    m_->spans.push_back({leg.type, L.t0, L.t1});
    m_->legs.push_back(std::move(L));
  }

  void Finish() const {
    if (speed_ > 0)
      throw ParameterError("legs", fmt::format("the mission ends in forward flight at {:.3g} m/s: end it with a "
                                               "back-transition (and a landing)",
                                               speed_));
  }

 private:
  /// A turn toward `w[0]` (if it is not ahead), then lines through the waypoints with their corners
  /// cut by turns of radius R (Polyline): the track passes over w[0] and the last waypoint.
  template <typename Fail>
  void FlyTo(Path& path, const std::vector<Eigen::Vector2d>& w, double R, const Fail& fail, const char* key) const {
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!w[i].allFinite()) throw fail(fmt::format("{}[{}]", key, i), "must be two finite numbers [north, east] in m");
      const Eigen::Vector2d before = i == 0 ? p_.head<2>() : w[i - 1];
      if ((w[i] - before).norm() < 1e-6)
        throw fail(fmt::format("{}[{}]", key, i), i == 0 ? "is where the vehicle already is" : "repeats the one before it");
    }
    Eigen::Vector2d tangent;
    if (!TurnToward(path, p_, psi_, w[0], R, &tangent))
      throw fail(fmt::format("{}[0]", key), fmt::format("is inside the turn circle (radius {:.4g} m at this speed and "
                                                        "bank): move it further out or allow more bank",
                                                        R));
    std::vector<Eigen::Vector2d> pts{tangent};
    pts.insert(pts.end(), w.begin(), w.end());
    if ((pts[1] - pts[0]).norm() < 1e-9) pts.erase(pts.begin());  // w[0] straight ahead at no distance
    const double psi = path.Empty() ? psi_ : path.EndHeading();
    if (pts.size() < 2) return;
    if (const std::size_t bad = Polyline(path, pts, p_.z(), R, psi))
      throw fail(fmt::format("{}[{}]", key, bad - (pts.size() - w.size())),
                 fmt::format("is too close to the point before it for the turns of radius {:.4g} m (at this speed "
                             "and bank) that cut the corners",
                             R));
  }

  MissionReference::Impl* m_;
  double g_;
  Eigen::Vector2d wind_;  ///< the planned wind [north, east] [m/s]
  Eigen::Vector3d p_;
  double psi_ = 0, t_ = 0, speed_ = 0;
};

}  // namespace

MissionReference::MissionReference(const MissionStart& start, std::vector<MissionLeg> legs)
    : impl_(std::make_unique<Impl>()) {
  if (legs.empty()) throw ParameterError("legs", "a mission needs at least one leg");
  if (!start.p_N.allFinite() || !std::isfinite(start.psi) || !std::isfinite(start.t_start))
    throw ParameterError("start", "the start position, heading and time must be finite");
  if (!start.wind.allFinite()) throw ParameterError("planned_wind", "the planned wind must be finite");
  impl_->start = start;
  impl_->spec = legs;
  impl_->t_start = start.t_start;
  Builder b(start, impl_.get());
  for (std::size_t k = 0; k < legs.size(); ++k) b.Add(legs[k], k);
  b.Finish();
  // The heading is free in the multicopter legs and the back-transition after the last transition:
  // before a transition it is the one the transition leaves on (PX4 aligns its take-off with it).
  using T = MissionLeg::Type;
  for (auto L = impl_->legs.rbegin(); L != impl_->legs.rend() && L->type != T::kTransition; ++L)
    L->heading_free = L->type != T::kCruise;
}

MissionReference::~MissionReference() = default;

namespace {
FlightPhase PhaseOf(MissionLeg::Type type) {
  switch (type) {
    case MissionLeg::Type::kTransition: return FlightPhase::kForwardTransition;
    case MissionLeg::Type::kCruise: return FlightPhase::kForward;
    case MissionLeg::Type::kBackTransition: return FlightPhase::kBackTransition;
    case MissionLeg::Type::kLand: return FlightPhase::kLand;
    default: return FlightPhase::kHover;
  }
}
}  // namespace

ReferenceSample MissionReference::At(double t) const {
  const auto& legs = impl_->legs;
  const auto at = [&](const LegMotion& L, double time) {
    ReferenceSample r = impl_->Evaluate(L, time);
    r.phase = PhaseOf(L.type);
    r.heading_free = L.heading_free;
    r.wait_within = L.wait_within;
    return r;
  };
  if (t <= legs.front().t0) return at(legs.front(), legs.front().t0);
  for (const LegMotion& L : legs)
    if (t < L.t1) return at(L, t);
  return at(legs.back(), legs.back().t1);
}

double MissionReference::StartTime() const { return impl_->t_start; }
double MissionReference::EndTime() const { return impl_->legs.back().t1; }
const std::vector<MissionReference::Span>& MissionReference::spans() const { return impl_->spans; }
const MissionStart& MissionReference::start() const { return impl_->start; }
const std::vector<MissionLeg>& MissionReference::legs() const { return impl_->spec; }

}  // namespace tiltrotor
