// SPDX-License-Identifier: GPL-3.0-or-later
// The conversion corridor (VTOL_SPEC §6): per airspeed, the min-power trim, then the corridor(δ_c)
// trims traced outwards from its tilt, each warm-started from its neighbour with a secant predictor.
#include "tiltrotor/analysis/corridor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tiltrotor/math/units.hpp"

namespace tiltrotor {
namespace {

/// A starting point for the trim after `b`: the secant extrapolation from `a` through `b`
/// (θ, φ and the inputs; b's multipliers).
ForwardTrim Predict(const ForwardTrim& a, const ForwardTrim& b) {
  ForwardTrim p = b;
  p.x = 2 * b.x - a.x;
  p.u = 2 * b.u - a.u;
  return p;
}

/// The smallest margin of a trim to the upper limit of any channel (ω_max binds the top speed).
double MaxMargin(const ForwardTrim& t) {
  double margin = std::numeric_limits<double>::infinity();
  for (const ActuatorMargin& m : t.margins) margin = std::min(margin, m.to_max);
  return margin;
}

void RequireAscending(const char* what, const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument(fmt::format("corridor: {} is empty", what));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) throw std::invalid_argument(fmt::format("corridor: {}[{}] = {} is not finite", what, i, v[i]));
    if (i > 0 && !(v[i] > v[i - 1]))
      throw std::invalid_argument(fmt::format("corridor: {} must be strictly ascending ({} after {})", what, v[i], v[i - 1]));
  }
}

/// Bisection on the airspeed of the airplane trim for the sign change of `g` (g(v_lo), g(v_hi) of
/// opposite signs), to 1e-9 m/s.
template <typename G>
std::optional<double> Bisect(ForwardTrimSolver& solver, const ForwardTrimSpec& base, double v_lo, double v_hi,
                             const G& g) {
  ForwardTrimSpec s = base;
  s.mode = ForwardTrimMode::kAirplane;
  const auto value = [&](double v) -> std::optional<double> {
    s.airspeed = v;
    const ForwardTrim t = solver.Solve(s);
    if (!t.converged) return std::nullopt;
    return g(t);
  };
  std::optional<double> lo = value(v_lo), hi = value(v_hi);
  if (!lo || !hi || (*lo > 0) == (*hi > 0)) return std::nullopt;
  while (v_hi - v_lo > 1e-9) {
    const double mid = 0.5 * (v_lo + v_hi);
    const std::optional<double> m = value(mid);
    if (!m) return std::nullopt;
    if ((*m > 0) == (*lo > 0)) {
      v_lo = mid;
      lo = m;
    } else {
      v_hi = mid;
    }
  }
  return 0.5 * (v_lo + v_hi);
}

}  // namespace

CorridorSpec CorridorSpec::Default() {
  CorridorSpec s;
  for (int v = 0; v <= 25; ++v) s.airspeeds.push_back(v);
  for (int d = 0; d <= 95; ++d) s.tilts.push_back(d * kDegToRad);
  return s;
}

void CorridorSpec::Validate() const {
  RequireAscending("airspeeds", airspeeds);
  RequireAscending("tilts", tilts);
  if (airspeeds.front() < 0)
    throw std::invalid_argument(fmt::format("corridor: airspeeds must be >= 0 m/s (got {})", airspeeds.front()));
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p_NB_N[i])) throw std::invalid_argument("corridor: p_NB_N must be finite");
  rules.Validate();
}

std::optional<double> AirplaneStallSpeed(ForwardTrimSolver& solver, const ForwardTrimSpec& base, double v_lo,
                                         double v_hi) {
  return Bisect(solver, base, v_lo, v_hi, [](const ForwardTrim& t) { return t.stall_margin; });
}

std::optional<double> AirplaneTopSpeed(ForwardTrimSolver& solver, const ForwardTrimSpec& base, double v_lo,
                                       double v_hi) {
  return Bisect(solver, base, v_lo, v_hi, MaxMargin);
}

Corridor ComputeCorridor(const Model<double>& model, const CorridorSpec& spec) {
  spec.Validate();
  const auto wall0 = std::chrono::steady_clock::now();
  ForwardTrimSolver solver(model);
  Corridor c;
  c.vehicle = model.vehicle().name;
  c.spec = spec;
  const int nv = static_cast<int>(spec.airspeeds.size()), nt = static_cast<int>(spec.tilts.size());
  c.points.resize(static_cast<std::size_t>(nv * nt));
  const auto point = [&](int i, int j) -> CorridorPoint& { return c.points[static_cast<std::size_t>(i * nt + j)]; };
  std::optional<ForwardTrim> previous;  // the previous airspeed's min-power trim
  for (int i = 0; i < nv; ++i) {
    const double V = spec.airspeeds[static_cast<std::size_t>(i)];
    CorridorSpeed& row = c.speeds.emplace_back();
    row.airspeed = V;
    for (int j = 0; j < nt; ++j) {
      point(i, j).airspeed = V;
      point(i, j).tilt = spec.tilts[static_cast<std::size_t>(j)];
    }
    ForwardTrimSpec s;
    s.airspeed = V;
    s.p_NB_N = spec.p_NB_N;
    s.rules = spec.rules;
    s.mode = ForwardTrimMode::kMinPower;
    ForwardTrim mp = solver.Solve(s, previous ? &*previous : nullptr);
    ++c.trims;
    c.iterations += mp.iterations;
    if (!mp.feasible && previous) {  // a cold start, in case the neighbour led astray
      mp = solver.Solve(s);
      ++c.trims;
    }
    if (mp.feasible) {
      row.min_power = mp;
      previous = mp;
    }
    s.mode = ForwardTrimMode::kCorridor;
    const auto solve = [&](int j, const ForwardTrim* warm) {
      s.collective_tilt = spec.tilts[static_cast<std::size_t>(j)];
      ForwardTrim t = solver.Solve(s, warm);
      ++c.trims;
      c.iterations += t.iterations;
      CorridorPoint& p = point(i, j);
      p.solved = true;
      p.feasible = t.feasible;
      p.theta = t.x[7];
      p.alpha = t.alpha;
      p.shaft_power = t.shaft_power;
      if (!t.feasible && !t.violations.empty()) {
        // The rule that binds: the first broken rule other than the solver's own failure, if any.
        std::size_t k = 0;
        while (k + 1 < t.broken_rules.size() && t.broken_rules[k] == "solver") ++k;
        p.limit = t.broken_rules[k];
        p.reason = t.violations[k];
      }
      return t;
    };
    // The start: the grid tilt nearest the min-power tilt (or the previous speed's), warm from it.
    const ForwardTrim* seed = mp.feasible ? &mp : previous ? &*previous : nullptr;
    const double tilt0 = seed ? 0.5 * (seed->u[model.layout().tilt(kLeft)] + seed->u[model.layout().tilt(kRight)]) : 0.0;
    int j0 = 0;
    for (int j = 1; j < nt; ++j)
      if (std::abs(spec.tilts[static_cast<std::size_t>(j)] - tilt0) < std::abs(spec.tilts[static_cast<std::size_t>(j0)] - tilt0)) j0 = j;
    std::optional<ForwardTrim> start = solve(j0, seed);
    if (!start->feasible && j0 + 1 < nt) {  // the other side of the rounding
      const int j1 = spec.tilts[static_cast<std::size_t>(j0)] < tilt0 ? j0 + 1 : std::max(j0 - 1, 0);
      if (j1 != j0) {
        const ForwardTrim t = solve(j1, seed);
        if (t.feasible) {
          start = t;
          j0 = j1;
        }
      }
    }
    if (start->feasible || spec.scan_all) {
      for (int dir : {+1, -1}) {  // trace outwards; a secant predictor from the last two feasible trims
        std::optional<ForwardTrim> a, b;
        if (start->feasible) b = start;
        for (int j = j0 + dir; j >= 0 && j < nt; j += dir) {
          const ForwardTrim warm = a && b ? Predict(*a, *b) : b ? *b : mp;
          const ForwardTrim t = solve(j, &warm);
          if (t.feasible) {
            a = b;
            b = t;
          } else if (!spec.scan_all) {
            break;
          }
        }
      }
    }
    for (int j = 0; j < nt;) {  // the feasible intervals of this row
      if (!point(i, j).feasible) {
        ++j;
        continue;
      }
      int k = j;
      while (k + 1 < nt && point(i, k + 1).feasible) ++k;
      row.intervals.emplace_back(spec.tilts[static_cast<std::size_t>(j)], spec.tilts[static_cast<std::size_t>(k)]);
      j = k + 1;
    }
    if (spec.progress) spec.progress(i + 1, nv);
  }
  // The airplane trim's limits: between the first pair of grid speeds (with converged airplane trims)
  // where the stall margin, resp. the margin to ω_max, changes sign.
  ForwardTrimSpec base;
  base.p_NB_N = spec.p_NB_N;
  base.rules = spec.rules;
  base.mode = ForwardTrimMode::kAirplane;
  std::optional<ForwardTrim> last;
  double unconverged = -1;  // the fastest grid speed below `last` without an airplane trim
  for (double V : spec.airspeeds) {
    base.airspeed = V;
    const ForwardTrim t = solver.Solve(base, last ? &*last : nullptr);
    ++c.trims;
    if (!t.converged) {
      if (!last) unconverged = V;
      continue;
    }
    if (!last && unconverged >= 0 && t.stall_margin > 0) {
      // The slowest airplane trim is already below the stall rule: the rule binds between the speed
      // where the trim stops existing and V. Find a slower converged trim past the rule by bisection.
      double lo = unconverged, hi = V;
      for (int k = 0; k < 40 && !last; ++k) {
        base.airspeed = 0.5 * (lo + hi);
        const ForwardTrim m = solver.Solve(base, &t);
        ++c.trims;
        if (!m.converged) lo = base.airspeed;
        else if (m.stall_margin > 0) hi = base.airspeed;
        else last = m;
      }
      base.airspeed = V;
    }
    if (last && !c.stall_speed && (last->stall_margin > 0) != (t.stall_margin > 0))
      c.stall_speed = AirplaneStallSpeed(solver, base, last->airspeed, V);
    if (last && !c.top_speed && (MaxMargin(*last) > 0) != (MaxMargin(t) > 0))
      c.top_speed = AirplaneTopSpeed(solver, base, last->airspeed, V);
    last = t;
  }
  c.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return c;
}

}  // namespace tiltrotor
