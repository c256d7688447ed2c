// SPDX-License-Identifier: GPL-3.0-or-later
// Forward-flight trims (VTOL_SPEC §5): the airplane trim by Levenberg–Marquardt (SolveTrim with the
// tilts and the tail fixed), the min-power and corridor trims by Ipopt (analysis/nlp.hpp) on exact
// AutoDiff derivatives of the model, and the feasibility rules they are judged by.
#include "tiltrotor/analysis/forward_trim.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include "tiltrotor/analysis/nlp.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/wing.hpp"

namespace tiltrotor {
namespace {

/// The dynamic rows of the 12-state derivative that a trim drives to zero: V̇ and Ω̇.
constexpr std::array<int, 6> kDynamicRows{3, 4, 5, 9, 10, 11};

/// The range a trim may use of channel c: its range, a control surface's less rules.surface_margin
/// at either end (at most to its middle).
std::pair<double, double> TrimRange(const ActuatorChannel& c, const TrimRules& rules) {
  if (c.kind != ActuatorKind::kSurface) return {c.min, c.max};
  const double mid = 0.5 * (c.min + c.max);
  return {std::min(c.min + rules.surface_margin, mid), std::max(c.max - rules.surface_margin, mid)};
}

/// The trim state of a level (or climbing) straight flight at attitude (φ, θ): V = R(Φ)ᵀ v_NB_N, Ω = 0.
template <typename T> Vector12<T> TrimState(const ForwardTrimSpec& spec, const T& phi, const T& theta) {
  const Eigen::Vector3d v_N(spec.airspeed * std::cos(spec.psi), spec.airspeed * std::sin(spec.psi), -spec.climb_rate);
  const Matrix3<T> R = RotationFromEuler(phi, theta, T(spec.psi));
  Vector12<T> x = Vector12<T>::Zero();
  for (int i = 0; i < 3; ++i) x[i] = T(spec.p_NB_N[i]);
  x.template segment<3>(StateIndex::kVel) = R.transpose() * v_N.cast<T>();
  x[6] = phi;
  x[7] = theta;
  x[8] = T(spec.psi);
  return x;
}

/// The level trim (analysis/trim.hpp) of the same flight condition, limits not enforced.
TrimSpec LevelTrimSpec(const ForwardTrimSpec& spec) {
  TrimSpec ts;
  ts.speed = spec.airspeed;
  ts.climb_rate = spec.climb_rate;
  ts.psi = spec.psi;
  ts.p_NB_N = spec.p_NB_N;
  ts.enforce_limits = false;
  return ts;
}

void ValidateSpec(const ForwardTrimSpec& s) {
  const auto finite = [](const char* name, double v) {
    if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("forward trim: {} = {} is not finite", name, v));
  };
  finite("airspeed", s.airspeed);
  finite("climb_rate", s.climb_rate);
  finite("psi", s.psi);
  finite("collective_tilt", s.collective_tilt);
  for (int i = 0; i < 3; ++i) finite("p_NB_N", s.p_NB_N[i]);
  if (s.airspeed < 0)
    throw std::invalid_argument(fmt::format("forward trim: airspeed = {} m/s must be >= 0", s.airspeed));
  s.rules.Validate();
}

}  // namespace

void TrimRules::Validate() const {
  const auto positive = [](const char* name, double v) {
    if (!(std::isfinite(v) && v > 0))
      throw std::invalid_argument(fmt::format("trim rules: {} = {} must be a finite number > 0", name, v));
  };
  positive("residual_max", residual_max);
  positive("theta_max", theta_max);
  positive("phi_max", phi_max);
  positive("wing_weight_fraction", wing_weight_fraction);
  if (!(std::isfinite(surface_margin) && surface_margin >= 0))
    throw std::invalid_argument(fmt::format("trim rules: surface_margin = {} must be >= 0", surface_margin));
  if (!(std::isfinite(stall_margin) && stall_margin >= 0))
    throw std::invalid_argument(fmt::format("trim rules: stall_margin = {} must be >= 0", stall_margin));
}

const char* ToString(ForwardTrimMode mode) {
  switch (mode) {
    case ForwardTrimMode::kAirplane: return "airplane";
    case ForwardTrimMode::kMinPower: return "min-power";
    case ForwardTrimMode::kCorridor: return "corridor";
  }
  return "unknown";
}

ForwardTrimMode ForwardTrimModeFromName(const std::string& name) {
  for (ForwardTrimMode m : {ForwardTrimMode::kAirplane, ForwardTrimMode::kMinPower, ForwardTrimMode::kCorridor})
    if (name == ToString(m)) return m;
  throw std::invalid_argument(
      fmt::format("trim mode: '{}' is not one of airplane, min-power, corridor", name));
}

// ---- the min-power NLP ------------------------------------------------------------------------------

/// Variables z = [θ, φ, then one per actuator channel: s = (ω/ω_max)² for a rotor speed (in ω² a stopped
/// rotor keeps its thrust column, VTOL_SPEC §5; scaled by ω_max² so that every variable is O(1)), the
/// angle for a tilt or surface]. Constraints: the six dynamic
/// rows (= 0), α (≤ α₀ − margin, where the wing matters) and, for the corridor, (δ_l + δ_r)/2 = δ_c and
/// η_l − η_r = 0. Objective: the shaft power. Derivatives: one AutoDiff16 pass per point (≤ 16
/// variables); the Hessian of the Lagrangian by central differences of its exact gradient.
struct ForwardTrimSolver::Nlp final : NlpProblem {
  Nlp(const Model<double>& model, const Model<AutoDiff16>& ad) : model_(model), ad_(ad), solver_(Options()) {
    const ActuatorLayout& layout = model.layout();
    n_ = 2 + layout.size();
    if (n_ > kAdWidth) throw ParameterError("actuators", "too many channels for the min-power trim");
  }

  static NlpOptions Options() {
    NlpOptions o;
    o.constraint_tolerance = 1e-10;
    o.tolerance = 1e-7;
    o.dual_tolerance = 1e-5;
    o.complementarity_tolerance = 1e-6;
    o.max_iterations = kColdIterations;
    o.hessian = NlpHessian::kExact;
    return o;
  }

  /// Set up for one trim.
  void Configure(const ForwardTrimSpec& spec, bool wing_matters, double alpha_max) {
    spec_ = spec;
    alpha_row_ = wing_matters;
    alpha_max_ = alpha_max;
    corridor_ = spec.mode == ForwardTrimMode::kCorridor;
    m_ = 6 + (alpha_row_ ? 1 : 0) + (corridor_ ? 2 : 0);
    cache_valid_ = false;
  }

  int NumVariables() const override { return n_; }
  int NumConstraints() const override { return m_; }

  /// The trim input of variables z (s → ω).
  InputVector<double> Input(const Eigen::Ref<const Eigen::VectorXd>& z) const {
    const ActuatorLayout& layout = model_.layout();
    InputVector<double> u(layout.size());
    for (int i = 0; i < layout.size(); ++i)
      u[i] = layout[i].kind == ActuatorKind::kRotorSpeed ? layout[i].max * std::sqrt(std::max(z[2 + i], 0.0)) : z[2 + i];
    return u;
  }
  /// Variables of (θ, φ, u).
  Eigen::VectorXd Variables(double theta, double phi, const InputVector<double>& u) const {
    const ActuatorLayout& layout = model_.layout();
    Eigen::VectorXd z(n_);
    z[0] = theta;
    z[1] = phi;
    for (int i = 0; i < layout.size(); ++i) {
      const double w = u[i] / layout[i].max;
      z[2 + i] = layout[i].kind == ActuatorKind::kRotorSpeed ? w * w : u[i];
    }
    return z;
  }
  /// `stopped`: rotors held at ω = 0 (a fixed variable).
  NlpBounds Bounds(const TrimRules& rules, const std::array<bool, 3>& stopped) const {
    const ActuatorLayout& layout = model_.layout();
    NlpBounds b = NlpBounds::Unbounded(n_, m_);
    b.x_lower[0] = -rules.theta_max;
    b.x_upper[0] = rules.theta_max;
    b.x_lower[1] = -rules.phi_max;
    b.x_upper[1] = rules.phi_max;
    for (int i = 0; i < layout.size(); ++i) {
      const ActuatorChannel& c = layout[i];
      const bool speed = c.kind == ActuatorKind::kRotorSpeed;
      const auto [lo, hi] = TrimRange(c, rules);
      b.x_lower[2 + i] = speed ? (c.min / c.max) * (c.min / c.max) : lo;
      b.x_upper[2 + i] = speed ? 1.0 : hi;
      if (speed && stopped[static_cast<std::size_t>(c.target)]) b.x_upper[2 + i] = b.x_lower[2 + i] = 0;
    }
    for (int k = 0; k < 6; ++k) b.g_lower[k] = b.g_upper[k] = 0;
    int row = 6;
    if (alpha_row_) b.g_upper[row++] = alpha_max_;
    if (corridor_) {
      b.g_lower[row] = b.g_upper[row] = spec_.collective_tilt;
      b.g_lower[row + 1] = b.g_upper[row + 1] = 0;
    }
    return b;
  }

  /// Objective (power) and constraints with their derivatives at z, one AD pass, cached on z.
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& z) {
    if (cache_valid_ && z == cache_z_) return;
    const ActuatorLayout& layout = model_.layout();
    std::array<AutoDiff16, 2 + kMaxInputs> za;
    for (int k = 0; k < n_; ++k) za[k] = SeedDirection(z[k], k, 0);
    InputVector<AutoDiff16> u(layout.size());
    for (int i = 0; i < layout.size(); ++i) {
      const AutoDiff16& v = za[2 + i];
      if (layout[i].kind != ActuatorKind::kRotorSpeed) {
        u[i] = v;
      } else {
        using std::sqrt;
        u[i] = v.value() > 0 ? layout[i].max * sqrt(v) : AutoDiff16(0.0, AutoDiff16::DerType::Zero());
      }
    }
    const Vector12<AutoDiff16> x = TrimState<AutoDiff16>(spec_, za[1], za[0]);
    const Vector3<AutoDiff16> no_wind = Vector3<AutoDiff16>::Zero();
    const Vector12<AutoDiff16> f = ad_.EulerDerivative(x, u, InputVector<AutoDiff16>::Zero(layout.size()), no_wind);
    g_.resize(m_);
    jac_.setZero(m_, n_);
    const auto put = [this](int row, const AutoDiff16& v) {
      g_[row] = v.value();
      jac_.row(row) = v.derivatives().head(n_).transpose();
    };
    for (int k = 0; k < 6; ++k) put(k, f[kDynamicRows[k]]);
    int row = 6;
    if (alpha_row_) put(row++, CalcAirAngles<AutoDiff16>(x.template segment<3>(StateIndex::kVel)).alpha);
    if (corridor_) {
      put(row, 0.5 * (u[layout.tilt(kLeft)] + u[layout.tilt(kRight)]));
      put(row + 1, u[layout.surface(kElevonLeft)] - u[layout.surface(kElevonRight)]);
    }
    AutoDiff16 power(0.0, AutoDiff16::DerType::Zero());
    for (const RotorOperatingPoint<AutoDiff16>& op : ad_.RotorOperatingPoints(x, u, no_wind))
      power += op.loads.torque * op.omega;

    p_ = power.value();
    grad_ = power.derivatives().head(n_);
    cache_z_ = z;
    cache_valid_ = true;
  }

  double Objective(const Eigen::Ref<const Eigen::VectorXd>& z) override {
    Evaluate(z);
    return p_;
  }
  void Gradient(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> grad) override {
    Evaluate(z);
    grad = grad_;
  }
  void Constraints(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> g) override {
    Evaluate(z);
    g = g_;
  }
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::MatrixXd> jac) override {
    Evaluate(z);
    jac = jac_;
  }
  bool HasHessian() const override { return true; }
  /// ∇²(σ P + λᵀ g) by central differences of the exact gradient (steps of ~1e-6 relative).
  void Hessian(const Eigen::Ref<const Eigen::VectorXd>& z, double sigma, const Eigen::Ref<const Eigen::VectorXd>& lambda,
               Eigen::Ref<Eigen::MatrixXd> hess) override {
    const auto gradient_of_lagrangian = [&](const Eigen::VectorXd& zz) {
      Evaluate(zz);
      return Eigen::VectorXd(sigma * grad_ + jac_.transpose() * lambda);
    };
    Eigen::MatrixXd H(n_, n_);
    Eigen::VectorXd zz = z;
    for (int k = 0; k < n_; ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(z[k]));
      zz[k] = z[k] + h;
      const Eigen::VectorXd gp = gradient_of_lagrangian(zz);
      zz[k] = z[k] - h;
      const Eigen::VectorXd gm = gradient_of_lagrangian(zz);
      zz[k] = z[k];
      H.col(k) = (gp - gm) / (2 * h);
    }
    hess = 0.5 * (H + H.transpose());
  }

  NlpResult Solve(const Eigen::VectorXd& z0, const NlpMultipliers* warm, const std::array<bool, 3>& stopped,
                  int max_iterations) {
    const NlpBounds b = Bounds(spec_.rules, stopped);
    solver_.set_max_iterations(max_iterations);
    Eigen::VectorXd start = z0.cwiseMax(b.x_lower).cwiseMin(b.x_upper);
    if (warm && warm->lambda.size() == m_) return solver_.Solve(*this, b, start, *warm);
    return solver_.Solve(*this, b, start);
  }

  static constexpr int kWarmIterations = 40, kColdIterations = 200;
  const Model<double>& model_;
  const Model<AutoDiff16>& ad_;
  NlpSolver solver_;
  ForwardTrimSpec spec_;
  int n_ = 0, m_ = 6;
  bool alpha_row_ = false, corridor_ = false;
  double alpha_max_ = 0;
  // cache of the last evaluation
  bool cache_valid_ = false;
  Eigen::VectorXd cache_z_, g_, grad_;
  Eigen::MatrixXd jac_;
  double p_ = 0;
};

// ---- the solver ---------------------------------------------------------------------------------------

ForwardTrimSolver::ForwardTrimSolver(const Model<double>& model)
    : model_(model), ad_(model.vehicle(), model.environment()) {
  const VehicleParams& v = model.vehicle();
  if (!v.wing || !v.components.On("wing"))
    throw ParameterError("wing", fmt::format("vehicle '{}' has no wing (a `wing:` block with components.wing on): "
                                             "forward-flight trims need one",
                                             v.name));
  if (model.layout().num_surfaces() != 2)
    throw ParameterError("elevons", fmt::format("vehicle '{}' has no elevons: forward-flight trims need the seven "
                                                "channels omega_l, omega_r, omega_b, delta_l, delta_r, eta_l, eta_r",
                                                v.name));
  const MaxLiftCoefficient cl = CalcMaxLiftCoefficient(*v.wing);
  cl_max_ = cl.C_L_max;
  alpha_cl_max_ = cl.alpha;
}

ForwardTrimSolver::~ForwardTrimSolver() = default;

TrimGuess ForwardTrimSolver::AirplaneGuess(const ForwardTrimSpec& spec) const {
  // Lift carries the weight at α from the linear lift curve (below C_L,max), the front rotors' thrust
  // (axis along x_B at δ = 90°) balances the drag; θ = α in level flight, controls 0.
  const VehicleParams& veh = model_.vehicle();
  const WingParams& w = *veh.wing;
  const ActuatorLayout& layout = model_.layout();
  const double rho = model_.environment().AirDensity(spec.p_NB_N.z()), V = std::max(spec.airspeed, 1.0);
  const double q = 0.5 * rho * V * V;
  const double C_L = std::min(veh.mass * model_.environment().gravity / (q * w.area), 0.95 * cl_max_);
  const double alpha = std::min((C_L - w.C_L_0) / w.C_L_alpha, alpha_cl_max_);
  const double drag = q * (w.area * (w.C_D_p + C_L * C_L / (std::numbers::pi * w.efficiency * w.aspect_ratio())) +
                           veh.aero.cd.x() * veh.aero.area.x());
  TrimGuess g{0.0, alpha, layout.Zero()};
  for (int j = 0; j < 2; ++j) {
    g.u[layout.tilt(j)] = std::numbers::pi / 2;
    g.u[layout.omega(j)] = model_.rotor(j).SpeedForThrust(0.5 * drag, V * std::cos(alpha), rho);
  }
  return g;
}

double ForwardTrimSolver::WingCapacity(double airspeed, const Eigen::Vector3d& p_NB_N) const {
  const VehicleParams& veh = model_.vehicle();
  return 0.5 * model_.environment().AirDensity(p_NB_N.z()) * airspeed * airspeed * veh.wing->area * cl_max_ /
         (veh.mass * model_.environment().gravity);
}

ForwardTrim ForwardTrimSolver::Evaluate(const ForwardTrimSpec& spec, const Vector12<double>& x,
                                        const InputVector<double>& u) const {
  const VehicleParams& veh = model_.vehicle();
  const ActuatorLayout& layout = model_.layout();
  const TrimRules& rules = spec.rules;
  ForwardTrim t;
  t.mode = spec.mode;
  t.x = x;
  t.u = u;
  t.input_names = layout.names();
  const Eigen::Vector3d no_wind = Eigen::Vector3d::Zero();
  const Vector12<double> f = model_.EulerDerivative(x, u, layout.Zero(), no_wind);
  for (int k : kDynamicRows) t.residual = std::max(t.residual, std::abs(f[k]));
  const AirAngles<double> air = CalcAirAngles<double>(x.segment<3>(StateIndex::kVel));
  t.alpha = air.alpha;
  t.beta = air.beta;
  t.airspeed = air.V_a;
  const auto ops = model_.RotorOperatingPoints(x, u, no_wind);
  for (int i = 0; i < 3; ++i) {
    t.thrust[static_cast<std::size_t>(i)] = ops[i].loads.thrust;
    t.shaft_power += model_.rotor(i).ShaftPower(ops[i].omega, ops[i].inflow, ops[i].density);
  }
  t.margins = ActuatorMargins(layout, u);
  t.theta_margin = rules.theta_max - std::abs(x[7]);
  t.phi_margin = rules.phi_max - std::abs(x[6]);
  t.wing_matters = WingCapacity(t.airspeed, spec.p_NB_N) >= rules.wing_weight_fraction;
  t.stall_margin = veh.wing->stall_angle - rules.stall_margin - t.alpha;
  t.converged = t.residual <= rules.residual_max;
  const auto broken = [&t](std::string rule, std::string message) {
    t.broken_rules.push_back(std::move(rule));
    t.violations.push_back(std::move(message));
  };
  if (!t.converged)
    broken("residual", fmt::format("residual {:.3g} > {:.3g} (not a trim)", t.residual, rules.residual_max));
  for (int i = 0; i < layout.size(); ++i) {
    const ActuatorChannel& c = layout[i];
    const double scale = c.kind == ActuatorKind::kRotorSpeed ? 1.0 : kRadToDeg;
    const char* unit = c.kind == ActuatorKind::kRotorSpeed ? "rad/s" : "deg";
    const auto [lo, hi] = TrimRange(c, rules);
    if (u[i] < lo - 1e-9 || u[i] > hi + 1e-9)
      broken(c.name + (u[i] < lo ? "_min" : "_max"),
             fmt::format("{} = {:.6g} {} outside [{:.6g}, {:.6g}] {}", c.name, u[i] * scale, unit, lo * scale,
                         hi * scale, unit));
  }
  if (t.theta_margin < -1e-9)
    broken("theta", fmt::format("|theta| = {:.4g} deg > {:.4g} deg", std::abs(x[7]) * kRadToDeg,
                                rules.theta_max * kRadToDeg));
  if (t.phi_margin < -1e-9)
    broken("phi", fmt::format("|phi| = {:.4g} deg > {:.4g} deg", std::abs(x[6]) * kRadToDeg, rules.phi_max * kRadToDeg));
  if (t.wing_matters && t.stall_margin < -1e-9)
    broken("stall", fmt::format("alpha = {:.4g} deg > {:.4g} deg ({:.3g} deg below the stall angle, a rule "
                                       "where the wing can carry {:.0f} % of the weight)",
                                       t.alpha * kRadToDeg, (veh.wing->stall_angle - rules.stall_margin) * kRadToDeg,
                                       rules.stall_margin * kRadToDeg, 100 * rules.wing_weight_fraction));
  t.feasible = t.violations.empty();
  return t;
}

ForwardTrim ForwardTrimSolver::Solve(const ForwardTrimSpec& spec, const ForwardTrim* warm) {
  ValidateSpec(spec);
  const ActuatorLayout& layout = model_.layout();
  if (spec.mode == ForwardTrimMode::kAirplane) {
    TrimSpec ts = LevelTrimSpec(spec);
    ts.tolerance = std::min(1e-10, spec.rules.residual_max);
    ts.fixed = {{layout[layout.tilt(kLeft)].name, std::numbers::pi / 2},
                {layout[layout.tilt(kRight)].name, std::numbers::pi / 2},
                {layout[layout.omega(kBack)].name, 0.0}};
    // From the neighbour if one is given (a speed sweep), else (or if that fails: a far neighbour's
    // rotor speed can lie beyond the propeller's windmill point, where ∂T/∂ω = 0) from the lift/drag
    // balance.
    std::string failure;
    int iterations = 0;
    for (const bool from_warm : {true, false}) {
      if (from_warm && !(warm && warm->converged && warm->u.size() == layout.size())) continue;
      ts.guess = from_warm ? TrimGuess{warm->x[6], warm->x[7], warm->u} : AirplaneGuess(spec);
      try {
        const TrimResult r = SolveTrim(model_, ts);
        ForwardTrim t = Evaluate(spec, r.x, r.u);
        t.solver = "levenberg-marquardt";
        t.iterations = iterations + r.iterations;
        return t;
      } catch (const TrimError& e) {
        failure = e.what();
      }
    }
    // No solution: the result is evaluated at rest and marked as not a trim.
    ForwardTrim t = Evaluate(spec, TrimState<double>(spec, 0.0, 0.0), layout.Zero());
    t.solver = "levenberg-marquardt";
    t.message = failure;
    t.violations.insert(t.violations.begin(), failure);
    t.broken_rules.insert(t.broken_rules.begin(), "solver");
    return t;
  }
  // min-power and corridor: Ipopt. A min-power trim whose start from the neighbour does not converge
  // (its optimum too far for a warm start's iterations) is solved again from no neighbour, as the
  // airplane trim is: the failure says nothing of this speed. A cold corridor trim that the direct
  // start misses is continued in the collective tilt from this speed's min-power trim.
  if (spec.mode == ForwardTrimMode::kMinPower && warm) {
    ForwardTrim t = SolveByIpopt(spec, warm);
    if (!SolverFailed(t)) return t;
    ForwardTrim cold = SolveByIpopt(spec, nullptr);
    cold.iterations += t.iterations;
    return SolverFailed(cold) ? t : cold;
  }
  if (spec.mode != ForwardTrimMode::kCorridor || warm) return SolveByIpopt(spec, warm);
  ForwardTrim direct = SolveByIpopt(spec, nullptr);
  return SolverFailed(direct) ? CorridorByContinuation(spec, std::move(direct)) : direct;
}

bool ForwardTrimSolver::SolverFailed(const ForwardTrim& t) {
  return !t.converged || (!t.broken_rules.empty() && t.broken_rules.front() == "solver");
}

ForwardTrim ForwardTrimSolver::CorridorByContinuation(const ForwardTrimSpec& spec, ForwardTrim direct) {
  // The path of the corridor's own trace (VTOL_SPEC §6): from the min-power trim at this airspeed,
  // warm-started steps in δ_c of at most kStep towards the requested tilt, halved where a step fails.
  constexpr double kStep = 2 * kDegToRad, kMinStep = 0.05 * kDegToRad;
  const ActuatorLayout& layout = model_.layout();
  ForwardTrimSpec s = spec;
  s.mode = ForwardTrimMode::kMinPower;
  ForwardTrim at = SolveByIpopt(s, nullptr);
  int iterations = direct.iterations + at.iterations;
  direct.iterations = iterations;
  if (SolverFailed(at)) return direct;
  s.mode = ForwardTrimMode::kCorridor;
  double tilt = 0.5 * (at.u[layout.tilt(kLeft)] + at.u[layout.tilt(kRight)]);
  double step = kStep;
  while (true) {
    const double remaining = spec.collective_tilt - tilt;
    s.collective_tilt = std::abs(remaining) <= step ? spec.collective_tilt : tilt + std::copysign(step, remaining);
    ForwardTrim t = SolveByIpopt(s, &at);
    iterations += t.iterations;
    if (SolverFailed(t)) {
      step *= 0.5;
      if (step < kMinStep) {
        direct.iterations = iterations;
        return direct;
      }
      continue;
    }
    at = std::move(t);
    tilt = s.collective_tilt;
    if (tilt == spec.collective_tilt) {
      at.iterations = iterations;
      return at;
    }
    step = std::min(2 * step, kStep);
  }
}

ForwardTrim ForwardTrimSolver::SolveByIpopt(const ForwardTrimSpec& spec, const ForwardTrim* warm) {
  const ActuatorLayout& layout = model_.layout();
  if (!nlp_) nlp_ = std::make_unique<Nlp>(model_, ad_);
  const VehicleParams& veh = model_.vehicle();
  const bool wing_matters = WingCapacity(spec.airspeed, spec.p_NB_N) >= spec.rules.wing_weight_fraction;
  nlp_->Configure(spec, wing_matters, veh.wing->stall_angle - spec.rules.stall_margin);
  Eigen::VectorXd z0;
  std::optional<NlpMultipliers> warm_mult;
  std::array<bool, 3> start_stopped = warm ? warm->stopped : std::array<bool, 3>{};
  if (warm && warm->u.size() == layout.size()) {
    z0 = nlp_->Variables(warm->x[7], warm->x[6], warm->u);
    const int n = nlp_->NumVariables(), m = nlp_->NumConstraints();
    if (warm->mode == spec.mode && warm->multipliers.size() == m + 2 * n)
      warm_mult = NlpMultipliers{warm->multipliers.head(m), warm->multipliers.segment(m, n), warm->multipliers.tail(n)};
  } else if (std::optional<ForwardTrim> air = AirplaneStart(spec, wing_matters)) {
    z0 = nlp_->Variables(air->x[7], air->x[6], air->u);
    start_stopped = air->stopped;
  } else {
    // Cold start: the level-fuselage multicopter trim (controls held at 0, limits not enforced),
    // with the tilts moved to the requested collective tilt for a corridor point.
    const TrimSpec ts = LevelTrimSpec(spec);
    InputVector<double> u = layout.Zero();
    double theta = 0;
    try {
      const TrimResult r = SolveTrim(model_, ts);
      u = r.u;
      theta = r.x[7];
    } catch (const TrimError&) {
      for (int i = 0; i < 3; ++i) u[layout.omega(i)] = 0.8 * layout[layout.omega(i)].max;
    }
    if (spec.mode == ForwardTrimMode::kCorridor)
      for (int j = 0; j < 2; ++j) u[layout.tilt(j)] = spec.collective_tilt;
    z0 = nlp_->Variables(theta, 0.0, u);
  }
  // A propeller in descent-like inflow gives T = Q = 0 over a range of slow speeds (the max(0, ·)
  // clips of VTOL_SPEC §4): a tail rotor with no work to do in cruise then has no unique optimal
  // speed, and the barrier method stalls at the clip's kink. Such a rotor is stopped instead (a fixed
  // variable, ω = 0: the same forces, a smooth problem). The neighbour's choice comes first; a rotor
  // that ends with less than kIdleThrust of the hover thrust is tried stopped too, and the feasible
  // trim of least power is kept.
  constexpr double kIdleThrust = 0.1;
  const double hover_thrust = veh.mass * model_.environment().gravity / 3;
  std::array<bool, 3> stopped = start_stopped;
  // A start from a neighbour (or from a converged trim, below) converges in a few iterations or not
  // at all (then another start is tried); a cold start may need many.
  ForwardTrim best = Attempt(spec, z0, warm_mult ? &*warm_mult : nullptr, stopped,
                             warm_mult ? Nlp::kWarmIterations : Nlp::kColdIterations);
  int iterations = best.iterations;
  // The neighbour's stopped rotor may be needed here (infeasible without it), or may cost power here
  // (the min-power schedule: compare).
  if (stopped != std::array<bool, 3>{} && (!best.feasible || spec.mode == ForwardTrimMode::kMinPower)) {
    stopped = {};
    // (a rescue gets the full budget; a comparison with a feasible trim only a warm start's)
    const ForwardTrim t =
        Attempt(spec, z0, nullptr, stopped, best.feasible ? Nlp::kWarmIterations : Nlp::kColdIterations);
    iterations += t.iterations;
    if (t.feasible && (!best.feasible || t.shaft_power < best.shaft_power)) best = t;
  }
  for (int i = 0; i < 3; ++i) {
    if (best.stopped[static_cast<std::size_t>(i)] ||
        !(best.thrust[static_cast<std::size_t>(i)] < kIdleThrust * hover_thrust))
      continue;
    std::array<bool, 3> more = best.stopped;
    more[static_cast<std::size_t>(i)] = true;
    const ForwardTrim t = Attempt(spec, nlp_->Variables(best.x[7], best.x[6], best.u), nullptr, more, Nlp::kWarmIterations);
    iterations += t.iterations;
    if (t.feasible && (!best.feasible || t.shaft_power < best.shaft_power)) best = t;
  }
  best.iterations = iterations;
  return best;
}

std::optional<ForwardTrim> ForwardTrimSolver::AirplaneStart(const ForwardTrimSpec& spec, bool wing_matters) {
  // A cold min-power trim where the wing carries the weight starts from the airplane trim (rotors
  // at 90°, tail stopped), which lies near the cruise optimum; the multicopter trim lies far from it.
  if (spec.mode != ForwardTrimMode::kMinPower || !wing_matters) return std::nullopt;
  ForwardTrimSpec a = spec;
  a.mode = ForwardTrimMode::kAirplane;
  ForwardTrim t = Solve(a);
  if (!t.converged) return std::nullopt;
  t.stopped[kBack] = true;
  return t;
}

ForwardTrim ForwardTrimSolver::Attempt(const ForwardTrimSpec& spec, const Eigen::VectorXd& z0,
                                       const NlpMultipliers* warm, const std::array<bool, 3>& stopped,
                                       int max_iterations) {
  Eigen::VectorXd start = z0;
  for (int i = 0; i < 3; ++i)
    if (stopped[static_cast<std::size_t>(i)]) start[2 + model_.layout().omega(i)] = 0;
  const NlpResult r = nlp_->Solve(start, warm, stopped, max_iterations);
  const Eigen::VectorXd& z = r.x;
  ForwardTrim t = Evaluate(spec, TrimState<double>(spec, z[1], z[0]), nlp_->Input(z));
  t.solver = "ipopt";
  t.iterations = r.iterations;
  t.stopped = stopped;
  t.multipliers.resize(r.multipliers.lambda.size() + 2 * z.size());
  t.multipliers << r.multipliers.lambda, r.multipliers.z_lower, r.multipliers.z_upper;
  if (!r.converged()) {
    t.message = r.message;
    t.feasible = false;
    t.violations.insert(t.violations.begin(), fmt::format("Ipopt: {}", r.message));
    t.broken_rules.insert(t.broken_rules.begin(), "solver");
  }
  return t;
}

ForwardTrim SolveForwardTrim(const Model<double>& model, const ForwardTrimSpec& spec) {
  return ForwardTrimSolver(model).Solve(spec);
}

}  // namespace tiltrotor
