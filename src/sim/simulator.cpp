// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/sim/simulator.hpp"

#include "tiltrotor/sim/steppers.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <atomic>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"

namespace tiltrotor {
namespace {

namespace odeint = boost::numeric::odeint;

/// Set by RequestInterrupt() (from a signal handler: a lock-free atomic), read after every step.
std::atomic<bool> g_interrupt{false};
static_assert(std::atomic<bool>::is_always_lock_free);

using SimState = IntegratorState;
using Rhs = IntegratorRhs;
using Rk4 = Rk4Stepper;
/// Heun's method (explicit trapezoidal rule, Simulink's ode2): Butcher tableau c = [0, 1], a21 = 1,
/// b = [½, ½]; second order, two RHS evaluations per step.
class Heun : public odeint::explicit_generic_rk<2, 2, SimState, double, SimState, double, odeint::vector_space_algebra> {
 public:
  Heun()
      : explicit_generic_rk(boost::fusion::make_vector(boost::array<double, 1>{{1.0}}), boost::array<double, 2>{{0.5, 0.5}},
                            boost::array<double, 2>{{0.0, 1.0}}) {}
};
using Dopri = odeint::runge_kutta_dopri5<SimState, double, SimState, double, odeint::vector_space_algebra>;

/// Successive linearization (IntegratorType::kSuccessiveLinearization, MODEL_SPEC §8): the local
/// affine model of the Euler model at one linearization instant t_k, and its exact solution.
///  * Ideal actuators: u is held, so this is the 12-state exponential Euler step of
///    analysis/discretize.hpp, x(t_k + τ) = x_k + Γ(A_k, τ) f(x_k, u_k) (one 13×13 exponential).
///  * Actuator dynamics: the 17-state form z = [x, u_act], ż = F(z) = [f(x, u_act, u̇_act), u̇_act],
///    u̇_act = ActuatorDynamics::Rates(u_act, u_cmd) (so the gyroscopic u̇ terms are linearized too), with
///    A_k = ∂F/∂z exact (AutoDiff16 over x and u_act; the command is a constant) and
///    z(t_k + τ) = z_k + [expm([[A_k, F_k], [0, 0]] τ)]_{0:17, 17} (one 18×18 exponential). The
///    actuator laws are piecewise (τ_up / τ_down, rate limit): A_k is the active branch's.
class SuccessiveLinearization {
 public:
  explicit SuccessiveLinearization(const Model<double>& model)
      : model_(model.vehicle(), model.environment()), m_(model.num_inputs()) {}

  /// Set the linearization point to the integrator state s, with the held command of `rhs` and its
  /// wind taken at t_wind [s] (held over the step).
  void Linearize(const SimState& s, const Rhs& rhs, double t_wind) {
    x_k_ = EulerStateFromQuaternionState(s.head<13>());
    u_k_ = rhs.Actuators(s);
    wind_k_ = rhs.wind.At(t_wind);
    ideal_ = rhs.ideal;
    if (ideal_) return;  // ExponentialEulerStep takes its own Jacobian
    const int n = 12 + m_;
    M_.setZero(n + 1, n + 1);  // [[A_k, F_k], [0, 0]]
    const Vector3<AutoDiff16> w = wind_k_.cast<AutoDiff16>();
    const int directions = EulerDirections(m_);
    for (int offset = 0; offset < directions; offset += kAdWidth) {  // one AD16 pass per 16 directions
      const EulerPointAd p = SeedEulerPoint(x_k_, u_k_, offset);
      const InputVector<AutoDiff16> ud = model_.actuators().Rates<AutoDiff16>(p.u, rhs.cmd);
      const Vector12<AutoDiff16> f = model_.EulerDerivative(p.x, p.u, ud, w);
      for (int r = 0; r < n; ++r) {
        const AutoDiff16& fr = r < 12 ? f[r] : ud[r - 12];
        M_(r, n) = fr.value();
        for (int c = 0; c < n; ++c) {
          const int d = c < 12 ? StateDirection(c) : InputDirection(c - 12);
          if (d >= offset && d < offset + kAdWidth) M_(r, c) = fr.derivatives()[d - offset];
        }
      }
    }
  }

  /// The local affine model's solution τ [s] after the linearization instant, as an integrator state.
  SimState At(double tau) const {
    SimState s = SimState::Zero();
    if (ideal_) {
      s.head<13>() = QuaternionStateFromEulerState(ExponentialEulerStep(model_, x_k_, u_k_, tau, wind_k_));
      s.segment(13, m_) = u_k_;
      return s;
    }
    const int n = 12 + m_;
    const Augmented E = (M_ * tau).exp();
    s.head<13>() = QuaternionStateFromEulerState(x_k_ + E.block<12, 1>(0, n));
    s.segment(13, m_) = u_k_ + E.block(12, n, m_, 1);
    return s;
  }

 private:
  /// [[A_k, F_k], [0, 0]]: (13 + m) × (13 + m), on the stack.
  using Augmented = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 13 + kMaxInputs,
                                  13 + kMaxInputs>;
  Model<AutoDiff16> model_;
  int m_;
  Vector12<double> x_k_;
  InputVector<double> u_k_;
  Eigen::Vector3d wind_k_;
  bool ideal_ = true;
  Augmented M_;  ///< [[A_k, F_k], [0, 0]] (actuator dynamics only)
};

/// The output instants j / rate, j = 0 … ⌊duration · rate⌋, then the duration if it is not one of
/// them: computed, not stored (a stepped run without samples may have millions).
class OutputTimes {
 public:
  OutputTimes(double duration, double rate)
      : rate_(rate), duration_(duration), grid_(static_cast<std::size_t>(std::floor(duration * rate + 1e-9)) + 1),
        size_(grid_ + (duration - static_cast<double>(grid_ - 1) / rate > 1e-12 ? 1 : 0)) {}
  std::size_t size() const { return size_; }
  double operator[](std::size_t j) const { return j < grid_ ? static_cast<double>(j) / rate_ : duration_; }

 private:
  double rate_, duration_;
  std::size_t grid_, size_;  ///< instants on the grid; all of them
};

/// The fewest equal steps no longer than h_max [s] that cover [a, b]. The count is bounded by
/// SimulationOptions::Validate() (kMaxSimulationSteps), so it fits a long.
struct EqualSteps {
  EqualSteps(double a_, double b_, double h_max)
      : a(a_), b(b_), n(std::max(1L, static_cast<long>(std::ceil((b_ - a_) / h_max - 1e-9)))),
        h((b_ - a_) / static_cast<double>(n)) {}
  /// End of step i (0-based) [s]; exactly b for the last one.
  double End(long i) const { return i + 1 == n ? b : a + static_cast<double>(i + 1) * h; }
  double a, b;  ///< the interval [s]
  long n;       ///< number of steps
  double h;     ///< step length [s]
};

/// A vehicle on landing gear (`v.landing_gear` set), and the farthest of its rotor hubs and gear
/// points from the CoM [m].
struct OnGear {
  explicit OnGear(const VehicleParams& v) : vehicle(&v) {
    for (const RotorParams& r : v.rotors) reach = std::max(reach, r.position_B.norm());
    for (const Eigen::Vector3d& r : v.landing_gear->points_B) reach = std::max(reach, r.norm());
  }
  const VehicleParams* vehicle;
  double reach = 0;
};

/// A touchdown that is a crash, for a vehicle with landing gear on the ground plane z_N = −ground:
/// a point that is not gear (the CoM, a rotor hub) at or below the ground, or a gear point that
/// meets the ground descending faster than touchdown_speed_max.
std::optional<std::string> CrashOnGear(const SimState& s, double t, const OnGear& gear, double ground,
                                       double touchdown_speed_max) {
  // Every point checked lies within reach of the CoM: higher than that above the ground, none touches.
  if (-s[2] - gear.reach > ground) return std::nullopt;
  const VehicleParams& v = *gear.vehicle;
  const Eigen::Matrix3d R = RotationFromQuaternion<double>(s.segment<4>(6).normalized());
  const Eigen::Vector3d V = s.segment<3>(3), W = s.segment<3>(10);
  const auto altitude = [&](const Eigen::Vector3d& r) { return -(s[2] + (R * r).z()); };
  if (altitude(Eigen::Vector3d::Zero()) <= ground)
    return fmt::format("ground impact at t = {:.6g} s: the CoM at altitude {:.4g} m reached the ground at {:.4g} m",
                       t, altitude(Eigen::Vector3d::Zero()), ground);
  for (int i = 0; i < 3; ++i)
    if (altitude(v.rotors[i].position_B) <= ground)
      return fmt::format("ground impact at t = {:.6g} s: the {} rotor's hub touched the ground at {:.4g} m", t,
                         kRotorNames[i], ground);
  for (std::size_t i = 0; i < v.landing_gear->points_B.size(); ++i) {
    const Eigen::Vector3d& r = v.landing_gear->points_B[i];
    const double descent = (R * (V + W.cross(r))).z();
    if (altitude(r) < ground && descent > touchdown_speed_max)
      return fmt::format("ground impact at t = {:.6g} s: hard landing, gear point {} met the ground at {:.4g} m/s "
                         "(touchdown_speed_max {:.4g} m/s)",
                         t, i, descent, touchdown_speed_max);
  }
  return std::nullopt;
}

/// Why a state (with m actuator channels) ends the run, or nullopt. `on_gear`: the vehicle if it
/// stands on landing gear (components.ground_contact on), else none.
std::optional<std::pair<SimStatus, std::string>> CheckTermination(const SimState& s, int m, double t,
                                                                  const TerminationOptions& term,
                                                                  const std::optional<OnGear>& on_gear) {
  if (!s.head(13 + m).allFinite())  // both parts: the non-finite value may be in either
    return std::pair{SimStatus::kNanDetected,
                     fmt::format("non-finite state at t = {:.6g} s: body [{:.6g}], actuators [{:.6g}]", t,
                                 fmt::join(s.head<13>(), ", "), fmt::join(s.segment(13, m), ", "))};
  const double altitude = -s[2];
  if (term.ground_altitude && on_gear) {
    if (auto crash = CrashOnGear(s, t, *on_gear, *term.ground_altitude, term.touchdown_speed_max))
      return std::pair{SimStatus::kGroundImpact, *std::move(crash)};
  } else if (term.ground_altitude && altitude < *term.ground_altitude) {
    return std::pair{SimStatus::kGroundImpact,
                     fmt::format("ground impact at t = {:.6g} s: altitude {:.4g} m below the ground at {:.4g} m, "
                                 "speed {:.4g} m/s",
                                 t, altitude, *term.ground_altitude, s.segment<3>(3).norm())};
  }
  // Squared norms against squared limits (checked after every step: no square roots unless one trips).
  const auto exceeds = [](const auto& v, double limit) { return v.squaredNorm() > limit * limit; };
  if (exceeds(s.segment<3>(3), term.max_speed))
    return std::pair{SimStatus::kStateLimitExceeded,
                     fmt::format("speed {:.4g} m/s exceeds max_speed {:.4g} m/s at t = {:.6g} s",
                                 s.segment<3>(3).norm(), term.max_speed, t)};
  if (exceeds(s.segment<3>(10), term.max_rate))
    return std::pair{SimStatus::kStateLimitExceeded,
                     fmt::format("body rate {:.4g} rad/s exceeds max_rate {:.4g} rad/s at t = {:.6g} s",
                                 s.segment<3>(10).norm(), term.max_rate, t)};
  if (exceeds(s.head<3>(), term.max_distance))
    return std::pair{SimStatus::kStateLimitExceeded,
                     fmt::format("distance {:.4g} m from the origin exceeds max_distance {:.4g} m at t = {:.6g} s",
                                 s.head<3>().norm(), term.max_distance, t)};
  return std::nullopt;
}

}  // namespace

class Simulation::Impl {
 public:
  Impl(const Model<double>& model, const WindField& wind, const SimulationOptions& opt, const InitialConditions& init)
      : model_(model), opt_(opt), init_actuators_(init.actuators), rhs_{model, wind, opt.ideal_actuators, {}},
        wall0_(std::chrono::steady_clock::now()) {
    if (opt.integrator.type == IntegratorType::kSuccessiveLinearization) sl_.emplace(model);
    const VehicleParams& v = model.vehicle();
    if (v.landing_gear && v.components.On("ground_contact")) on_gear_.emplace(v);  // once, not per step
    for (const auto& c : model.components()) result_.component_names.push_back(c->name());
    result_.input_names = model.layout().names();
    if (opt.keep_samples) result_.samples.reserve(out_times_.size() + 1);  // + a terminal sample between output times
    s_.head<13>() = QuaternionStateFromEulerState(init.x0);
  }

  bool Hold(const InputVector<double>& cmd, double t_end) {
    if (stopped_) return false;
    if (!(t_end <= opt_.duration + 1e-12))
      throw std::invalid_argument(fmt::format("Simulation::Hold: t_end = {:.6g} s is beyond the duration {:.6g} s",
                                              t_end, opt_.duration));
    const int m = model_.num_inputs();
    const SimState s_before = s_;
    cmd_ = cmd;
    if (cmd_.size() != m)
      throw std::invalid_argument(fmt::format("command source gave {} values at t = {:.6g} s; the vehicle has {} "
                                              "actuator channels ({})",
                                              cmd_.size(), t_, m, fmt::join(model_.layout().names(), ", ")));
    rhs_.cmd = model_.layout().Saturate(cmd_);
    if (first_hold_) {
      s_.segment(13, m) = init_actuators_ ? model_.layout().Saturate(*init_actuators_) : rhs_.cmd;
      first_hold_ = false;
    }
    if (opt_.ideal_actuators) {
      // Jump rule (MODEL_SPEC §2): rotor/airframe momentum exchange is internal, so H is conserved.
      const Vector3<double> dh = model_.RotorMomentum(rhs_.cmd) - model_.RotorMomentum(rhs_.Actuators(s_));
      s_.segment<3>(10) -= model_.inertia_inverse() * dh;
      s_.segment(13, m) = rhs_.cmd;
    }
    if (Stop(s_, t_)) {  // e.g. a non-finite command: keep the last finite state in the log
      if (s_before.allFinite()) Record(t_, s_before);
      stopped_ = true;
      return false;
    }
    RecordDue(t_, s_);  // a sample at an update instant shows the new command (and post-jump state)
    if (opt_.progress && (++holds_ & 63) == 0) ReportProgress();
    switch (opt_.integrator.type) {
      case IntegratorType::kRk4: stopped_ = IntegrateFixedStep(rk4_, s_, t_, t_end); break;
      case IntegratorType::kHeun: stopped_ = IntegrateFixedStep(heun_, s_, t_, t_end); break;
      case IntegratorType::kDopri5: stopped_ = IntegrateDopri(s_, t_, t_end); break;
      case IntegratorType::kSuccessiveLinearization: stopped_ = IntegrateSuccessiveLinearization(s_, t_, t_end); break;
    }
    return !stopped_;
  }

  SimulationResult Finish() {
    if (!stopped_) {
      result_.status = SimStatus::kCompleted;
      result_.reason = fmt::format("reached the end of the run at t = {:.6g} s", t_);
    }
    result_.t_final = t_;
    result_.final_state = EulerStateFromQuaternionState(s_.head<13>());
    if (result_.samples.empty() || result_.samples.back().t < t_) {
      if (s_.allFinite()) Record(t_, s_);
    }
    result_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    stopped_ = true;
    return std::move(result_);
  }

  double time() const { return t_; }
  bool stopped() const { return stopped_; }

  /// opt_.progress(t) every progress_interval_s of wall time (checked every 64 hold intervals: the
  /// clock costs ~20 ns, a hold interval ≥ 1 µs).
  void ReportProgress() {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_progress_).count() < opt_.progress_interval_s) return;
    last_progress_ = now;
    opt_.progress(t_);
  }
  const SimState& state() const { return s_; }
  const Model<double>& model() const { return model_; }
  InputVector<double> ActuatorRate() const { return rhs_.ActuatorRate(s_); }
  const WindField& wind() const { return rhs_.wind; }
  const std::vector<Sample>& samples() const { return result_.samples; }
  SimStatus status() const { return result_.status; }
  const std::string& reason() const { return result_.reason; }

 private:
  /// Returns true if the run must stop; s and t are then the terminal state and time.
  bool AfterStep(const SimState& s, double t) {
    ++result_.steps;
    if (g_interrupt.load(std::memory_order_relaxed)) {
      result_.status = SimStatus::kInterrupted;
      result_.reason = fmt::format("interrupted at t = {:.6g} s of {:.6g} s; the data up to then are kept", t,
                                   opt_.duration);
      return true;
    }
    return Stop(s, t);
  }
  bool Stop(const SimState& s, double t) {
    if (auto why = CheckTermination(s, model_.num_inputs(), t, opt_.termination, on_gear_)) {
      result_.status = why->first;
      result_.reason = why->second;
      return true;
    }
    return false;
  }

  /// A fixed-step method (RK4, Heun): equal steps no longer than dt up to each output time.
  template <typename Stepper> bool IntegrateFixedStep(Stepper& stepper, SimState& s, double& t, double t_end) {
    while (t < t_end - 1e-12) {
      // Sub-interval up to the next output time or the end of the hold interval.
      double b = t_end;
      if (next_out_ < out_times_.size() && out_times_[next_out_] < b - 1e-12) b = out_times_[next_out_];
      const EqualSteps steps(t, b, opt_.integrator.dt);
      for (long i = 0; i < steps.n; ++i) {
        stepper.do_step(std::ref(rhs_), s, t, steps.h);  // odeint copies a system passed by value
        t = steps.End(i);
        if (AfterStep(s, t)) return true;
      }
      if (b < t_end - 1e-12 || IsFinal(t_end)) RecordDue(t, s);
    }
    return false;
  }

  /// Output samples inside a step come from the step's local affine model and do not split steps,
  /// so the linearization instants depend only on the input updates and linearization_rate.
  bool IntegrateSuccessiveLinearization(SimState& s, double& t, double t_end) {
    const EqualSteps steps(t, t_end, 1.0 / opt_.integrator.linearization_rate);
    for (long i = 0; i < steps.n; ++i) {
      const double t0 = t;
      t = steps.End(i);
      sl_->Linearize(s, rhs_, 0.5 * (t0 + t));
      while (next_out_ < out_times_.size() && out_times_[next_out_] < t - 1e-12)
        Record(out_times_[next_out_], sl_->At(out_times_[next_out_] - t0));
      s = sl_->At(t - t0);
      if (AfterStep(s, t)) return true;
      if (t < t_end - 1e-12 || IsFinal(t_end)) RecordDue(t, s);
    }
    return false;
  }

  /// Samples at an interior update instant are taken after the update, by Run().
  bool IsFinal(double t_end) const { return t_end >= opt_.duration - 1e-12; }

  bool IntegrateDopri(SimState& s, double& t, double t_end) {
    // make_dense_output copies the fresh stepper, whose (fixed-size Eigen) work vectors are not yet
    // set: GCC 12 warns about the copy, depending on inlining; the values are written before use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
    auto stepper = odeint::make_dense_output(opt_.integrator.atol, opt_.integrator.rtol, t_end - t, Dopri());
#pragma GCC diagnostic pop
    stepper.initialize(s, t, std::min(dopri_dt_, t_end - t));
    try {
      while (stepper.current_time() < t_end - 1e-12) {
        const auto [t0, t1] = stepper.do_step(std::ref(rhs_));
        if (t1 - t0 < opt_.integrator.dt_min && t1 < t_end - 1e-12) {
          result_.status = SimStatus::kStepSizeUnderflow;
          result_.reason = fmt::format("step size {:.3g} s fell below dt_min {:.3g} s at t = {:.6g} s", t1 - t0,
                                       opt_.integrator.dt_min, t0);
          s = stepper.current_state();
          t = t1;
          return true;
        }
        dopri_dt_ = stepper.current_time_step();
        SimState probe;
        const double t_rec = IsFinal(t_end) ? t_end + 1e-12 : t_end - 1e-12;
        while (next_out_ < out_times_.size() && out_times_[next_out_] <= std::min(t1 + 1e-12, t_rec)) {
          stepper.calc_state(out_times_[next_out_], probe);
          Record(out_times_[next_out_], probe);
        }
        const double tc = std::min(t1, t_end);
        if (tc < t1) stepper.calc_state(tc, probe); else probe = stepper.current_state();
        if (AfterStep(probe, tc)) {
          s = probe;
          t = tc;
          return true;
        }
      }
    } catch (const std::exception& e) {  // odeint gives up after repeated step-size reductions
      result_.status = SimStatus::kStepSizeUnderflow;
      result_.reason = fmt::format("integrator made no progress at t = {:.6g} s: {}", stepper.current_time(), e.what());
      s = stepper.current_state();
      t = stepper.current_time();
      return true;
    }
    if (stepper.current_time() > t_end) stepper.calc_state(t_end, s); else s = stepper.current_state();
    t = t_end;
    return false;
  }

  void RecordDue(double t, const SimState& s) {
    if (next_out_ < out_times_.size() && std::abs(out_times_[next_out_] - t) <= 1e-12) Record(t, s);
  }

  void Record(double t, const SimState& s) {
    while (next_out_ < out_times_.size() && out_times_[next_out_] <= t + 1e-12) ++next_out_;
    if (!opt_.keep_samples) return;
    Sample smp;
    smp.t = t;
    smp.x = EulerStateFromQuaternionState(s.head<13>());
    smp.q_NB = s.segment<4>(6);
    smp.u_actual = rhs_.Actuators(s);
    smp.u_cmd = cmd_;
    smp.wind_N = rhs_.wind.At(t);
    smp.wrenches = model_.ComponentWrenches(smp.x, smp.u_actual, rhs_.ActuatorRate(s), smp.wind_N);
    result_.samples.push_back(std::move(smp));
  }

  const Model<double>& model_;
  const SimulationOptions opt_;
  const std::optional<InputVector<double>> init_actuators_;
  std::optional<OnGear> on_gear_;  ///< the vehicle if it stands on landing gear (CheckTermination)
  Rhs rhs_;
  std::chrono::steady_clock::time_point wall0_;
  SimState s_ = SimState::Zero();
  double t_ = 0;
  bool first_hold_ = true;
  bool stopped_ = false;
  long holds_ = 0;
  std::chrono::steady_clock::time_point last_progress_ = wall0_;
  Rk4 rk4_;
  Heun heun_;
  std::optional<SuccessiveLinearization> sl_;  ///< only for IntegratorType::kSuccessiveLinearization
  double dopri_dt_ = 1e-3;
  InputVector<double> cmd_;
  OutputTimes out_times_{opt_.duration, opt_.output_rate};
  std::size_t next_out_ = 0;
  SimulationResult result_;
};


const char* ToString(SimStatus s) {
  switch (s) {
    case SimStatus::kCompleted: return "completed";
    case SimStatus::kNanDetected: return "nan_detected";
    case SimStatus::kGroundImpact: return "ground_impact";
    case SimStatus::kStepSizeUnderflow: return "step_size_underflow";
    case SimStatus::kStateLimitExceeded: return "state_limit_exceeded";
    case SimStatus::kInterrupted: return "interrupted";
  }
  return "unknown";
}

void RequestInterrupt() noexcept { g_interrupt.store(true, std::memory_order_relaxed); }
void ClearInterrupt() noexcept { g_interrupt.store(false, std::memory_order_relaxed); }
bool InterruptRequested() noexcept { return g_interrupt.load(std::memory_order_relaxed); }

const std::vector<std::string_view>& IntegratorTypeNames() {
  static const std::vector<std::string_view> names{"rk4", "heun", "dopri5", "successive-linearization"};
  return names;
}

const char* ToString(IntegratorType type) { return IntegratorTypeNames().at(static_cast<std::size_t>(type)).data(); }

IntegratorType IntegratorTypeFromName(std::string_view name) {
  const std::vector<std::string_view>& names = IntegratorTypeNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return static_cast<IntegratorType>(i);
  throw std::invalid_argument(fmt::format("integrator type: '{}' is not one of {}", name, fmt::join(names, ", ")));
}

void SimulationOptions::Validate() const {
  auto positive = [](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0)) throw ParameterError(field, fmt::format("value {} must be > 0", v));
  };
  positive("duration", duration);
  positive("input_rate", input_rate);
  positive("output_rate", output_rate);
  positive("integrator.dt", integrator.dt);
  positive("integrator.rtol", integrator.rtol);
  positive("integrator.atol", integrator.atol);
  positive("integrator.dt_min", integrator.dt_min);
  positive("integrator.linearization_rate", integrator.linearization_rate);
  positive("termination.max_speed", termination.max_speed);
  positive("termination.max_rate", termination.max_rate);
  positive("termination.max_distance", termination.max_distance);
  positive("termination.touchdown_speed_max", termination.touchdown_speed_max);
  if (termination.ground_altitude && !std::isfinite(*termination.ground_altitude))
    throw ParameterError("termination.ground_altitude", "must be a finite number");
  // The counts the run derives from the duration, in floating point (an integer would overflow
  // first), against their bounds; the error is the field of the rate or step that sets the count.
  const auto bounded = [this](const char* field, std::string_view value, double count, std::string_view what,
                              double limit, std::string_view why) {
    if (!(count <= limit))
      throw ParameterError(field, fmt::format("{} gives {:.3g} {} over the duration {:g} s; the limit is {:g} ({}): "
                                              "shorten the duration or {}",
                                              value, count, what, duration, limit, why,
                                              field == std::string_view("integrator.dt") ? "take a larger step"
                                                                                          : "lower the rate"));
  };
  const std::string_view cpu = "about 15 minutes of CPU";
  bounded("input_rate", fmt::format("the command rate {:g} Hz", input_rate), std::ceil(duration * input_rate),
          "command updates", kMaxSimulationSteps, cpu);
  if (integrator.type == IntegratorType::kRk4 || integrator.type == IntegratorType::kHeun)
    bounded("integrator.dt", fmt::format("the step {:g} s", integrator.dt), std::ceil(duration / integrator.dt),
            "integrator steps", kMaxSimulationSteps, cpu);
  if (integrator.type == IntegratorType::kSuccessiveLinearization)
    bounded("integrator.linearization_rate", fmt::format("the linearization rate {:g} Hz", integrator.linearization_rate),
            std::ceil(duration * integrator.linearization_rate), "linearizations", kMaxSimulationSteps, cpu);
  // Stored samples take memory; without them (keep_samples false) the output instants still end
  // integrator sub-intervals, a matter of CPU.
  if (keep_samples)
    bounded("output_rate", fmt::format("the output rate {:g} Hz", output_rate), std::floor(duration * output_rate) + 2,
            "output samples", kMaxOutputSamples, "about 3 GB of memory");
  else
    bounded("output_rate", fmt::format("the output rate {:g} Hz", output_rate), std::floor(duration * output_rate) + 2,
            "output instants", kMaxSimulationSteps, cpu);
}

namespace {
void ValidateRun(const Model<double>& model, const InitialConditions& init, const SimulationOptions& options) {
  options.Validate();
  if (!init.x0.allFinite()) throw std::invalid_argument("initial state: all 12 values must be finite");
  if (init.actuators) model.layout().RequireSize(*init.actuators, "initial actuators");
  if (std::abs(std::cos(init.x0[7])) < 1e-12)
    throw std::invalid_argument("initial state: theta = ±90 deg is not representable in Z-Y-X Euler angles");
}
}  // namespace

Simulation::Simulation(const Model<double>& model, const WindField& wind, const SimulationOptions& options,
                       const InitialConditions& init) {
  ValidateRun(model, init, options);
  impl_ = std::make_unique<Impl>(model, wind, options, init);
}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

bool Simulation::Hold(const InputVector<double>& cmd, double t_end) { return impl_->Hold(cmd, t_end); }
SimulationResult Simulation::Finish() { return impl_->Finish(); }
double Simulation::time() const { return impl_->time(); }
bool Simulation::stopped() const { return impl_->stopped(); }
SimStatus Simulation::status() const { return impl_->status(); }
const std::string& Simulation::reason() const { return impl_->reason(); }
const IntegratorState& Simulation::state() const { return impl_->state(); }
Vector12<double> Simulation::EulerState() const { return EulerStateFromQuaternionState(impl_->state().head<13>()); }
InputVector<double> Simulation::actuators() const {
  return impl_->state().segment(13, impl_->model().num_inputs());
}
Eigen::Vector3d Simulation::wind_N() const { return impl_->wind().At(impl_->time()); }
const std::vector<Sample>& Simulation::samples() const { return impl_->samples(); }

Eigen::Vector3d Simulation::SpecificForce_B() const {
  const Model<double>& model = impl_->model();
  const std::vector<Wrench<double>> w =
      model.ComponentWrenches(EulerState(), actuators(), impl_->ActuatorRate(), wind_N());
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < w.size(); ++i)
    if (model.components()[i]->name() != std::string_view("gravity")) f += w[i].F_B;
  return f / model.vehicle().mass;
}

SimulationResult Simulate(const Model<double>& model, const InitialConditions& init, CommandSource& commands,
                          const WindField& wind, const SimulationOptions& options) {
  Simulation sim(model, wind, options, init);
  const long n_in = static_cast<long>(std::ceil(options.duration * options.input_rate - 1e-9));
  for (long k = 0; k < n_in; ++k) {
    const double t_end = std::min(static_cast<double>(k + 1) / options.input_rate, options.duration);
    if (!sim.Hold(commands.Command(sim.time(), sim.EulerState()), t_end)) break;
  }
  return sim.Finish();
}

}  // namespace tiltrotor
