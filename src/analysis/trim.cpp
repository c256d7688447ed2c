// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/trim.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor {
namespace {

/// The default objective searches the pitch in [−kPitchSearch, kPitchSearch] in kPitchStep steps,
/// then bisects the feasibility boundary to kPitchBisectTol.
constexpr double kPitchSearch = 60 / kRadToDeg, kPitchStep = 1 / kRadToDeg, kPitchBisectTol = 1e-9;
/// Relative pivot threshold of the column-pivoted QR rank test of the scaled Jacobian: below it the
/// fixes are taken to leave a free direction.
constexpr double kRankTolerance = 1e-9;

/// Trim variables z = [φ, θ, u (m channels)]; the indices of z.
constexpr int kZPhi = 0, kZTheta = 1, kZInput = 2, kMaxTrimVariables = 2 + kMaxInputs;
/// The dynamic rows of the 12-state derivative that the solver drives to zero: V̇ and Ω̇.
constexpr std::array<int, 6> kDynamicRows{3, 4, 5, 9, 10, 11};
/// Units of the 12 rows of ẋ, for messages.
constexpr std::array<const char*, 12> kRowUnits{"m/s", "m/s", "m/s", "m/s^2", "m/s^2", "m/s^2",
                                                "rad/s", "rad/s", "rad/s", "rad/s^2", "rad/s^2", "rad/s^2"};

using TrimVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTrimVariables, 1>;

/// Every violated actuator limit of u, joined by "; " (empty if u is within all limits). Rotor limits
/// are stated with the thrust at the trim's inflow (`loads`).
std::string LimitViolations(const Model<double>& model, const InputVector<double>& u,
                            const std::array<RotorLoads<double>, 3>& loads, double rho) {
  const ActuatorLayout& layout = model.layout();
  const std::vector<ActuatorMargin> m = ActuatorMargins(layout, u);
  std::vector<std::string> out;
  for (int i = 0; i < layout.size(); ++i) {
    const ActuatorChannel& c = layout[i];
    if (m[i].to_min >= 0 && m[i].to_max >= 0) continue;
    if (c.kind == ActuatorKind::kRotorSpeed) {
      const RotorModel& r = model.rotor(c.target);
      const auto thrust = [&r, rho](double w) { return r.Thrust(w, 0.0, rho); };
      const double T = loads[static_cast<std::size_t>(c.target)].thrust;
      if (m[i].to_max < 0)
        out.push_back(fmt::format("{} rotor: thrust needed {:.4g} N exceeds the rotor limit {:.4g} N "
                                  "(omega {:.1f} > omega_max {:.1f} rad/s)",
                                  kRotorNames[c.target], T, thrust(c.max), u[i], c.max));
      else
        out.push_back(fmt::format("{} rotor: omega {:.1f} rad/s is below omega_min {:.1f} rad/s (thrust needed "
                                  "{:.4g} N, the minimum is {:.4g} N)",
                                  kRotorNames[c.target], u[i], c.min, u[i] < 0 ? 0.0 : T, thrust(c.min)));
    } else {
      const char* what = c.kind == ActuatorKind::kTilt ? "tilt" : "elevon";
      const char* side = c.kind == ActuatorKind::kTilt ? kRotorNames[c.target] : (c.target == kElevonLeft ? "left" : "right");
      out.push_back(fmt::format("{} {} {:.4g} deg is outside the servo range [{:.4g}, {:.4g}] deg", side, what,
                                u[i] * kRadToDeg, c.min * kRadToDeg, c.max * kRadToDeg));
    }
  }
  std::string s;
  for (const std::string& o : out) s += (s.empty() ? "" : "; ") + o;
  return s;
}

/// Preconditions of every trim: thrust modelled, every k_T > 0, and (with weight) the CoM strictly
/// between the tail rotor and the front tilt axes along x_B (MODEL_SPEC §5: a > 0, c > 0).
void RequireTrimmable(const Model<double>& model) {
  const VehicleParams& veh = model.vehicle();
  if (!veh.components.On("rotor_thrust")) throw TrimError("the rotor_thrust component is disabled: no hover trim exists");
  for (int i = 0; i < 3; ++i)
    if (!(model.rotor(i).StaticThrustCoefficient(1.0) > 0))
      throw TrimError(fmt::format("rotor {} has k_T = 0: no hover trim exists", kRotorNames[i]));
  if (!veh.components.On("gravity") || model.environment().gravity == 0) return;
  const double x_b = veh.rotors[kBack].position_B.x();
  if (x_b >= 0)
    throw TrimError(fmt::format("CoM behind the tail rotor (tail rotor at x_B = {:+.4g} m, it must be behind the "
                                "CoM, x_B < 0): the front rotors would need downward thrust, so no hover trim exists",
                                x_b));
  for (int j = 0; j < 2; ++j) {
    const double x_j = veh.rotors[j].position_B.x();
    if (x_j <= 0)
      throw TrimError(fmt::format("CoM ahead of the {} front rotor (tilt axis at x_B = {:+.4g} m, it must be ahead "
                                  "of the CoM, x_B > 0): the tail would need reverse thrust, so no hover trim exists",
                                  kRotorNames[j], x_j));
  }
}

void ValidateSpec(const TrimSpec& s, const ActuatorLayout& layout) {
  const auto finite = [](const char* name, double v) {
    if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("trim spec: {} = {} is not finite", name, v));
  };
  finite("speed", s.speed);
  finite("climb_rate", s.climb_rate);
  finite("psi", s.psi);
  finite("turn_rate", s.turn_rate);
  for (int i = 0; i < 3; ++i) {
    finite("p_NB_N", s.p_NB_N[i]);
    finite("wind_N", s.wind_N[i]);
  }
  if (s.turn_rate != 0 && !s.wind_N.isZero())
    throw std::invalid_argument(fmt::format(
        "trim spec: turn_rate = {} rad/s with wind_N = [{}, {}, {}] m/s: a steady turn exists only in still air "
        "(set the wind to 0 or the turn rate to 0)",
        s.turn_rate, s.wind_N.x(), s.wind_N.y(), s.wind_N.z()));
  if (!(s.tolerance > 0)) throw std::invalid_argument(fmt::format("trim spec: tolerance = {} must be > 0", s.tolerance));
  if (s.max_evaluations <= 0)
    throw std::invalid_argument(fmt::format("trim spec: max_evaluations = {} must be > 0", s.max_evaluations));
  const std::vector<std::string> names = TrimVariableNames(layout);
  for (const auto& [name, value] : s.fixed) {
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw std::invalid_argument(
          fmt::format("trim spec: cannot fix unknown variable '{}' (valid: {})", name, fmt::join(names, ", ")));
    if (!std::isfinite(value))
      throw std::invalid_argument(fmt::format("trim spec: fixed {} = {} is not finite", name, value));
  }
}

/// One solve with a given set of fixes: the result, or why it is not a valid trim.
struct Attempt {
  TrimVector z{};
  Vector12<double> r = Vector12<double>::Zero();  ///< f − ẋ*
  double residual = 0;
  int iterations = 0;
  std::string failure;  ///< empty: converged, unique and within the actuator limits
};

/// The virtual input [X_l, Z_l, X_r, Z_r, T_b] of the rotor thrusts `loads` at the tilts of u.
VirtualVector VirtualFromLoads(const Model<double>& model, const InputVector<double>& u,
                               const std::array<RotorLoads<double>, 3>& loads) {
  VirtualVector v = VirtualVector::Zero();
  for (int j = 0; j < 2; ++j) {
    const double T = loads[static_cast<std::size_t>(j)].thrust, delta = u[model.layout().tilt(j)];
    v[2 * j] = T * std::sin(delta);
    v[2 * j + 1] = T * std::cos(delta);
  }
  v[4] = loads[kBack].thrust;
  return v;
}

/// The trim equations for one flight condition and one set of fixed variables.
class TrimProblem {
 public:
  TrimProblem(const Model<double>& model, const Model<AutoDiff16>& ad, const TrimSpec& spec,
              const std::map<std::string, double>& fixed)
      : model_(model), ad_(ad), spec_(spec), fixed_(fixed) {
    v_NB_N_ << spec.speed * std::cos(spec.psi), spec.speed * std::sin(spec.psi), -spec.climb_rate;
    x_dot_.setZero();
    x_dot_.head<3>() = v_NB_N_;
    x_dot_[8] = spec.turn_rate;
    const ActuatorLayout& layout = model.layout();
    n_ = kZInput + layout.size();
    rho_ = model.environment().AirDensity(spec.p_NB_N.z());
    const std::vector<std::string> names = TrimVariableNames(layout);
    for (int k = 0; k < n_; ++k) {
      const auto it = fixed.find(names[static_cast<std::size_t>(k)]);
      is_fixed_[k] = it != fixed.end();
      if (is_fixed_[k]) fixed_value_[k] = it->second;
      else free_.push_back(k);
      // ω in units of ω_max so that every scaled unknown is O(1) (angles stay in rad).
      const bool speed = k >= kZInput && layout[k - kZInput].kind == ActuatorKind::kRotorSpeed;
      scale_[k] = speed ? layout[k - kZInput].max : 1.0;
    }
  }

  int num_variables() const { return n_; }

  int num_free() const { return static_cast<int>(free_.size()); }

  /// The trim state x(z): V = R(Φ)ᵀ v_NB_N and Ω = ψ̇ [−sθ, sφcθ, cφcθ], so that (K1) and (K2)
  /// give exactly ṗ = v_NB_N and Φ̇ = [0, 0, ψ̇].
  template <typename T> Vector12<T> State(const T& phi, const T& theta) const {
    using std::cos;
    using std::sin;
    const T psi(spec_.psi);
    const Matrix3<T> R = RotationFromEuler(phi, theta, psi);
    Vector12<T> x;
    for (int i = 0; i < 3; ++i) x[i] = T(spec_.p_NB_N[i]);
    x.template segment<3>(StateIndex::kVel) = R.transpose() * v_NB_N_.cast<T>();
    x[6] = phi;
    x[7] = theta;
    x[8] = psi;
    const T rate(spec_.turn_rate);
    x[9] = -sin(theta) * rate;
    x[10] = sin(phi) * cos(theta) * rate;
    x[11] = cos(phi) * cos(theta) * rate;
    return x;
  }

  /// f(x(z), u(z)) − ẋ* with the double model.
  Vector12<double> Residual(const TrimVector& z) const {
    const InputVector<double> u = Input(z);
    return model_.EulerDerivative(State(z[kZPhi], z[kZTheta]), u, InputVector<double>::Zero(u.size()), spec_.wind_N) -
           x_dot_;
  }

  /// Scaled free unknowns y ↔ trim variables z (fixed entries from the fixes).
  Eigen::VectorXd Free(const TrimVector& z) const {
    Eigen::VectorXd y(num_free());
    for (int i = 0; i < num_free(); ++i) y[i] = z[Index(i)] / scale_[Index(i)];
    return y;
  }
  TrimVector Full(const Eigen::VectorXd& y) const {
    TrimVector z(n_);
    for (int k = 0; k < n_; ++k) z[k] = is_fixed_[k] ? fixed_value_[k] : 0.0;
    for (int i = 0; i < num_free(); ++i) z[Index(i)] = y[i] * scale_[Index(i)];
    return z;
  }

  /// The 6 dynamic residuals (V̇, Ω̇) at the scaled free unknowns y, from the double model.
  void Evaluate(const Eigen::VectorXd& y, Eigen::VectorXd* r) const {
    const Vector12<double> f = Residual(Full(y));
    for (int k = 0; k < 6; ++k) (*r)[k] = f[kDynamicRows[k]];
  }
  /// Their exact Jacobian with respect to y: forward-mode AutoDiff through the same model, one
  /// derivative direction per free unknown (the chain rule through x(z) included).
  void Jacobian(const Eigen::VectorXd& y, Eigen::MatrixXd* J) const {
    using D = AutoDiff16::DerType;
    const TrimVector z = Full(y);
    std::array<AutoDiff16, kMaxTrimVariables> za;
    for (int k = 0; k < n_; ++k) za[k] = AutoDiff16(z[k], D::Zero());
    for (int i = 0; i < num_free(); ++i) za[Index(i)].derivatives()[i] = scale_[Index(i)];
    const int m = n_ - kZInput;
    InputVector<AutoDiff16> u(m);
    for (int j = 0; j < m; ++j) u[j] = za[kZInput + j];
    const InputVector<AutoDiff16> ud = InputVector<AutoDiff16>::Constant(m, AutoDiff16(0.0, D::Zero()));
    const Vector12<AutoDiff16> f =
        ad_.EulerDerivative(State(za[kZPhi], za[kZTheta]), u, ud, spec_.wind_N.cast<AutoDiff16>());
    for (int k = 0; k < 6; ++k) J->row(k) = f[kDynamicRows[k]].derivatives().head(num_free()).transpose();
  }

  /// Starting point at attitude (φ, θ): the virtual input v = B5⁻¹ W that supplies the rotor
  /// wrench W = [−m V̇₀, −J Ω̇₀] (rows Fx, Fz, Mx, My, Mz), where V̇₀, Ω̇₀ are the accelerations with
  /// the rotors stopped (gravity, drag, −Ω×V, −Ω×JΩ); fixed variables keep their values. Also
  /// returns the tail thrust that balance needs (negative: reverse thrust).
  TrimVector Guess(double phi, double theta, double* tail_thrust) const {
    const VehicleParams& veh = model_.vehicle();
    TrimVector z = TrimVector::Zero(n_);
    z[kZPhi] = phi;
    z[kZTheta] = theta;
    for (int k = 0; k < 2; ++k)
      if (is_fixed_[k]) z[k] = fixed_value_[k];
    const InputVector<double> stopped = model_.layout().Zero();
    const Vector12<double> f0 = model_.EulerDerivative(State(z[kZPhi], z[kZTheta]), stopped, stopped, spec_.wind_N);
    const Eigen::Vector3d M = -(veh.inertia * f0.segment<3>(StateIndex::kRate));
    VirtualVector W;
    W << -veh.mass * f0[3], -veh.mass * f0[5], M;
    const VirtualVector v = VirtualInputMatrix(veh).fullPivLu().solve(W);
    *tail_thrust = v[4];
    const InputVector<double> u = InputsFromVirtual(veh, model_.layout(), v, rho_);
    for (int j = 0; j < u.size(); ++j) z[kZInput + j] = is_fixed_[kZInput + j] ? fixed_value_[kZInput + j] : u[j];
    return z;
  }

  /// The trim variables of a guess (fixed variables at their values).
  TrimVector FromGuess(const TrimGuess& g) const {
    if (g.u.size() != n_ - kZInput)
      throw std::invalid_argument(fmt::format("trim spec: the guess has {} inputs, the vehicle {}", g.u.size(), n_ - kZInput));
    TrimVector z(n_);
    z[kZPhi] = g.phi;
    z[kZTheta] = g.theta;
    z.tail(n_ - kZInput) = g.u;
    for (int k = 0; k < n_; ++k)
      if (is_fixed_[k]) z[k] = fixed_value_[k];
    return z;
  }

  /// Levenberg–Marquardt from z0; classifies the outcome.
  Attempt Solve(const TrimVector& z0) const {
    Attempt a;
    struct Functor {
      const TrimProblem* p;
      int values() const { return 6; }
      int operator()(const Eigen::VectorXd& y, Eigen::VectorXd& r) const {
        p->Evaluate(y, &r);
        return 0;
      }
      int df(const Eigen::VectorXd& y, Eigen::MatrixXd& J) const {
        p->Jacobian(y, &J);
        return 0;
      }
    } functor{this};
    Eigen::VectorXd y = Free(z0);
    if (num_free() > 0) {
      Eigen::LevenbergMarquardt<Functor> lm(functor);
      lm.parameters.maxfev = spec_.max_evaluations;
      lm.minimize(y);
      a.iterations = static_cast<int>(lm.njev);
    }
    a.z = Full(y);
    a.r = Residual(a.z);
    a.residual = a.r.lpNorm<Eigen::Infinity>();
    if (!(a.residual <= spec_.tolerance)) {
      int worst = 0;
      a.r.cwiseAbs().maxCoeff(&worst);
      a.failure = fmt::format(
          "no trim found{}: after {} iterations the largest residual left is {}_dot = {:.3g} {} (tolerance {:.3g})",
          FixesText(), a.iterations, StateNames()[worst], a.r[worst], kRowUnits[worst], spec_.tolerance);
      if (num_free() < 6)
        a.failure += fmt::format("; {} fixes for the {} over-determine the trim", n_ - num_free(),
                                 n_ - 6 == 1 ? std::string("one free direction")
                                             : fmt::format("{} free directions", n_ - 6));
      return a;
    }
    if (num_free() > 0) {
      Eigen::MatrixXd J(6, num_free());
      Jacobian(Free(a.z), &J);
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
      qr.setThreshold(kRankTolerance);
      if (qr.rank() < num_free())
        a.failure = fmt::format("the trim is not unique{}: the equations leave a free direction (the Jacobian "
                                "has rank {} for {} unknowns); fix theta or a tilt angle",
                                FixesText(), qr.rank(), num_free());
    }
    if (a.failure.empty() && spec_.enforce_limits) {
      const InputVector<double> u = Input(a.z);
      const Vector12<double> x = State(a.z[kZPhi], a.z[kZTheta]);
      a.failure = LimitViolations(model_, u, model_.RotorLoadsAt(x, u, spec_.wind_N), rho_);
    }
    return a;
  }

  TrimResult Result(const Attempt& a, std::string objective) const {
    TrimResult t;
    t.x = State(a.z[kZPhi], a.z[kZTheta]);
    t.u = Input(a.z);
    t.v = VirtualFromLoads(model_, t.u, model_.RotorLoadsAt(t.x, t.u, spec_.wind_N));
    t.x_dot = x_dot_;
    t.residual = a.residual;
    t.margins = ActuatorMargins(model_.layout(), t.u);
    t.input_names = model_.layout().names();
    t.fixed = fixed_;
    t.objective = std::move(objective);
    t.iterations = a.iterations;
    return t;
  }

  std::string FixesText() const {
    std::string s;
    for (const auto& [name, value] : fixed_) s += fmt::format("{}{} = {:.6g}", s.empty() ? "" : ", ", name, value);
    return s.empty() ? s : " with " + s;
  }

 private:
  /// Trim-variable index of free unknown i.
  int Index(int i) const { return free_[static_cast<std::size_t>(i)]; }
  InputVector<double> Input(const TrimVector& z) const { return z.tail(n_ - kZInput); }

  const Model<double>& model_;
  const Model<AutoDiff16>& ad_;
  const TrimSpec& spec_;
  std::map<std::string, double> fixed_;
  Eigen::Vector3d v_NB_N_;
  Vector12<double> x_dot_;
  int n_ = 0;         ///< number of trim variables, 2 + m
  double rho_ = 0;    ///< ISA density at the trim position [kg/m³]
  std::array<bool, kMaxTrimVariables> is_fixed_{};
  std::array<double, kMaxTrimVariables> fixed_value_{}, scale_{};
  std::vector<int> free_;
};

/// Bank angle of a steady level turn without side force, tan φ = V ψ̇ / g: the starting roll.
double TurnBank(const Model<double>& model, const TrimSpec& spec) {
  const double g = model.environment().gravity;
  return g > 0 ? std::atan(spec.speed * spec.turn_rate / g) : 0.0;
}

/// Solve with the user's fixes (no search).
Attempt SolveFixed(const TrimProblem& p, const Model<double>& model, const TrimSpec& spec, double theta0) {
  double tail = 0;
  const TrimVector z0 = spec.guess ? p.FromGuess(*spec.guess) : p.Guess(TurnBank(model, spec), theta0, &tail);
  Attempt a = p.Solve(z0);
  if (!a.failure.empty() && tail < 0)
    a.failure = fmt::format("the flight condition needs tail thrust {:.4g} N < 0 (reverse thrust) at the start "
                            "attitude; {}", tail, a.failure);
  return a;
}

}  // namespace

Matrix5d VirtualInputMatrix(const VehicleParams& v) {
  Matrix5d B = Matrix5d::Zero();  // rows Fx, Fz, Mx, My, Mz
  const bool react = v.components.On("rotor_reaction");
  for (int j = 0; j < 2; ++j) {
    const RotorParams& r = v.rotors[j];
    const double sk = react ? r.sigma * RotorModel(r).TorqueToThrust() : 0.0;
    const Eigen::Vector3d& p = r.position_B;
    B.col(2 * j) << 1, 0, -sk, p.z(), -p.y();        // X_j
    B.col(2 * j + 1) << 0, -1, -p.y(), p.x(), sk;    // Z_j
  }
  const RotorParams& b = v.rotors[kBack];
  B.col(4) << 0, -1, -b.position_B.y(), b.position_B.x(), react ? b.sigma * RotorModel(b).TorqueToThrust() : 0.0;
  return B;
}

InputVector<double> InputsFromVirtual(const VehicleParams& vehicle, const ActuatorLayout& layout,
                                      const VirtualVector& v, double rho) {
  InputVector<double> u = layout.Zero();
  for (int j = 0; j < 2; ++j) {
    const double T = std::hypot(v[2 * j], v[2 * j + 1]);
    u[layout.omega(j)] = RotorModel(vehicle.rotors[j]).SpeedForThrust(T, 0.0, rho);
    u[layout.tilt(j)] = std::atan2(v[2 * j], v[2 * j + 1]);
  }
  u[layout.omega(kBack)] = RotorModel(vehicle.rotors[kBack]).SpeedForThrust(std::max(v[4], 0.0), 0.0, rho);
  return u;
}

HoverTrim SolveHoverTrim(const Model<double>& model, double psi, const Eigen::Vector3d& p_N, double theta) {
  const VehicleParams& veh = model.vehicle();
  RequireTrimmable(model);
  const double mg = veh.mass * (veh.components.On("gravity") ? model.environment().gravity : 0.0);
  const Matrix5d B5 = VirtualInputMatrix(veh);
  VirtualVector w;
  w << mg * std::sin(theta), -mg * std::cos(theta), 0, 0, 0;
  const Eigen::FullPivLU<Matrix5d> lu(B5);
  if (!lu.isInvertible()) throw TrimError("the virtual-input matrix B5 is singular for this rotor layout");
  HoverTrim trim;
  trim.v = lu.solve(w);
  const double Tb = trim.v[4];
  if (Tb < 0)
    throw TrimError(fmt::format("hover needs tail thrust {:.4g} N < 0: the CoM is not between the front-rotor "
                                "station and the tail rotor, so no hover trim exists", Tb));
  const double rho = model.environment().AirDensity(p_N.z());
  trim.u = InputsFromVirtual(veh, model.layout(), trim.v, rho);
  for (int j = 0; j < 2; ++j)
    if (trim.v[2 * j + 1] <= 0)
      throw TrimError(fmt::format("hover needs a downward thrust component on the {} rotor: no hover trim exists",
                                  kRotorNames[j]));
  trim.x.setZero();
  trim.x.segment<3>(StateIndex::kPos) = p_N;
  trim.x[7] = theta;
  trim.x[8] = psi;
  const Eigen::Vector3d no_wind = Eigen::Vector3d::Zero();
  if (const std::string violated = LimitViolations(model, trim.u, model.RotorLoadsAt(trim.x, trim.u, no_wind), rho);
      !violated.empty())
    throw TrimError(violated);
  const Vector12<double> f = model.EulerDerivative(trim.x, trim.u, model.layout().Zero(), no_wind);
  trim.residual = f.lpNorm<Eigen::Infinity>();
  return trim;
}

std::vector<std::string> TrimVariableNames(const ActuatorLayout& layout) {
  std::vector<std::string> n{"phi", "theta"};
  n.insert(n.end(), layout.names().begin(), layout.names().end());
  return n;
}

std::vector<ActuatorMargin> ActuatorMargins(const ActuatorLayout& layout, const InputVector<double>& u) {
  std::vector<ActuatorMargin> m;
  for (int i = 0; i < layout.size(); ++i) m.push_back({u[i] - layout[i].min, layout[i].max - u[i]});
  return m;
}

TrimResult SolveTrim(const Model<double>& model, const TrimSpec& spec) {
  ValidateSpec(spec, model.layout());
  RequireTrimmable(model);
  const Model<AutoDiff16> ad(model.vehicle(), model.environment());
  if (!spec.fixed.empty()) {
    const TrimProblem p(model, ad, spec, spec.fixed);
    const Attempt a = SolveFixed(p, model, spec, 0.0);
    if (!a.failure.empty()) throw TrimError(a.failure);
    return p.Result(a, "user fixes");
  }
  // Default objective: level fuselage θ = 0 if feasible; else the feasible pitch nearest to 0. Control
  // surfaces are held at 0 (the forward-flight trims of VTOL_SPEC §5 use them: SolveForwardTrim).
  const auto fixes = [&model](double theta) {
    std::map<std::string, double> f{{"theta", theta}};
    for (int k = 0; k < model.layout().num_surfaces(); ++k) f[model.layout()[model.layout().surface(k)].name] = 0.0;
    return f;
  };
  const auto at_pitch = [&](double theta, const std::optional<TrimVector>& warm, int* iterations) {
    const TrimProblem p(model, ad, spec, fixes(theta));
    Attempt a;
    if (warm) {
      TrimVector z = *warm;
      z[kZTheta] = theta;
      a = p.Solve(z);
    } else {
      a = SolveFixed(p, model, spec, theta);
    }
    *iterations += a.iterations;
    return a;
  };
  int iterations = 0;
  const Attempt level = at_pitch(0.0, std::nullopt, &iterations);
  const auto finish = [&](Attempt a, double theta, std::string objective) {
    a.iterations = iterations;
    return TrimProblem(model, ad, spec, fixes(theta)).Result(a, std::move(objective));
  };
  if (level.failure.empty()) return finish(level, 0.0, "level fuselage (theta = 0)");
  // Last converged point (warm start) and last infeasible pitch, nose down / nose up.
  const std::optional<TrimVector> level_z =
      level.residual <= spec.tolerance ? std::optional<TrimVector>(level.z) : std::nullopt;
  std::array<std::optional<TrimVector>, 2> last{level_z, level_z};
  std::array<double, 2> last_theta{0.0, 0.0};
  for (double step = kPitchStep; step <= kPitchSearch + 1e-12; step += kPitchStep) {
    for (int side = 0; side < 2; ++side) {  // nose down first: the usual attitude in forward flight
      const double theta = side == 0 ? -step : step;
      const Attempt a = at_pitch(theta, last[side], &iterations);
      if (!a.failure.empty()) {
        if (a.residual <= spec.tolerance) {  // converged but infeasible: continue from it
          last[side] = a.z;
          last_theta[side] = theta;
        }
        continue;
      }
      // Bisect between the infeasible pitch nearer to 0 and this feasible one; keep the feasible end.
      double bad = last_theta[side], good = theta;
      Attempt best = a;
      while (std::abs(good - bad) > kPitchBisectTol) {
        const double mid = 0.5 * (bad + good);
        const Attempt m = at_pitch(mid, best.z, &iterations);
        if (m.failure.empty()) {
          good = mid;
          best = m;
        } else {
          bad = mid;
        }
      }
      return finish(best, good,
                    fmt::format("nearest feasible pitch to level: theta = 0 fails ({}), theta = {:.4g} deg is the "
                                "closest pitch within the actuator limits",
                                level.failure, good * kRadToDeg));
    }
  }
  throw TrimError(fmt::format("{} (at level pitch theta = 0; no pitch within +-{:.0f} deg is feasible either)",
                              level.failure, kPitchSearch * kRadToDeg));
}

}  // namespace tiltrotor
