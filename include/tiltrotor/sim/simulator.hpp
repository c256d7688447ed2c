// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Continuous-time simulation of the model with ZOH inputs (MODEL_SPEC §8 "recommended plant
/// integrator"): Boost.Odeint fixed-step RK4 or adaptive Dormand–Prince 5(4), restarted at every
/// input update. The integrator carries a unit quaternion; outputs use the 12-state Euler interface.
/// Also the thesis's discrete simulator, corrected: successive linearization (exponential Euler,
/// MODEL_SPEC §8) of the Euler-angle model; see docs/successive-linearization.md.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/input_schedule.hpp"
#include "tiltrotor/sim/integrator_rhs.hpp"

namespace tiltrotor {

/// The plant integrator.
///  * kRk4: classical Runge–Kutta 4 with a fixed step ≤ IntegratorOptions::dt (4 RHS per step).
///  * kHeun: Heun's method (explicit trapezoidal, Simulink's ode2), second order, the same fixed
///    steps with 2 RHS per step: half the cost of kRk4 for a larger truncation error
///    (docs/simulate.md "Integrators" measures both against a tight dopri5 reference).
///  * kDopri5: adaptive Dormand–Prince 5(4) with dense output.
///  * kSuccessiveLinearization: the thesis's discrete simulator ([72], corrected as MODEL_SPEC §8):
///    every period T = 1/linearization_rate the (12 + m)-state Euler model z = [x (12), u_act (m)],
///    ż = F(z) = [f(x, u_act, u̇_act), u̇_act] with u̇_act = ActuatorDynamics::Rates(u_act, u_cmd), is linearized
///    exactly (forward-mode AD) at z_k, and the local affine model ż ≈ F_k + A_k (z − z_k) is
///    integrated exactly: z_{k+1} = z_k + Γ_k F_k, Γ_k = ∫₀ᵀ e^{A_k τ} dτ, from one (13 + m)² exponential
///    expm([[A_k, F_k], [0, 0]] T). With ideal actuators u̇ = 0 and the actuator rows are zero: this
///    is exactly the 12-state exponential Euler step with u held, which is then what runs
///    (ExponentialEulerStep, analysis/discretize.hpp: one 13×13 exponential), with the jump rule at
///    input updates as for the other integrators. Exact for affine systems, second order otherwise.
///    Steps never cross an input update: each hold interval is divided into the fewest equal steps
///    no longer than T (exactly T when linearization_rate is a multiple of the input rate). Output
///    samples inside a step are the local affine model's solution; they do not split steps. The
///    wind is taken at the step's midpoint and held (keeps second order for a time-varying wind).
///    Euler angles: singular at θ = ±90° (MODEL_SPEC §3.1), as in the thesis's model.
enum class IntegratorType { kRk4, kHeun, kDopri5, kSuccessiveLinearization };

/// The integrators' names in IntegratorType order, as in scenario files (`integrator.type`), on the
/// CLI (`--integrator`) and in summary.json: "rk4", "heun", "dopri5", "successive-linearization".
const std::vector<std::string_view>& IntegratorTypeNames();
const char* ToString(IntegratorType type);
/// Inverse of ToString(IntegratorType); throws std::invalid_argument naming the value and the
/// valid names.
IntegratorType IntegratorTypeFromName(std::string_view name);

struct IntegratorOptions {
  IntegratorType type = IntegratorType::kRk4;
  double dt = 1e-3;      ///< RK4 and Heun step; DOPRI initial step [s]
  double rtol = 1e-8;    ///< DOPRI relative tolerance
  double atol = 1e-10;   ///< DOPRI absolute tolerance
  double dt_min = 1e-12; ///< DOPRI: a step shorter than this ends the run (step-size underflow) [s]
  /// Successive linearization: re-linearization rate 1/T [Hz] (the thesis's "linearization
  /// frequency", MODEL_SPEC §8), > 0. The default equals 1/dt.
  double linearization_rate = 1000;
};

/// Conditions that end a run early. Each limit is checked after every integrator step.
struct TerminationOptions {
  /// Ground height above the inertial origin [m] (up positive); impact when −z < ground. None: off.
  /// For a vehicle with landing gear (ground_contact on) the gear stands on this ground, and only a
  /// crash ends the run: the CoM or a rotor hub at the ground, or a gear point meeting it descending
  /// faster than touchdown_speed_max.
  std::optional<double> ground_altitude;
  double touchdown_speed_max = 2.0;  ///< gear descent speed at touchdown that is a crash [m/s]
  double max_speed = 500;       ///< |v_NB_B| limit [m/s]
  double max_rate = 200;        ///< |w_NB_B| limit [rad/s]
  double max_distance = 1e5;    ///< |p_NB_N| limit [m]
};

/// Bounds on the work of one run (docs/limits.md). SimulationOptions::Validate() computes every
/// count in floating point from the options and refuses one above its bound before anything is
/// allocated, so no count overflows an integer and no run asks for unbounded time or memory.
/// Most integrator steps (RK4/Heun: duration / dt), command updates (duration × input_rate) or
/// linearizations (successive linearization: duration × linearization_rate) of one run: 1e9, about
/// 15 minutes of CPU for the RK4 plant (≈ 0.9 µs a step) and 11.6 days of flight at dt = 1 ms.
inline constexpr double kMaxSimulationSteps = 1e9;
/// Most logged samples of one run (duration × output_rate + 2): 1e6, 2.8 hours at 100 Hz. A sample
/// takes about 3 KB of memory while the outputs are written (the log, the table and the .mat
/// columns; measured 3.0 KB), ≈ 3 GB at the bound, and about 1 KB of CSV.
inline constexpr double kMaxOutputSamples = 1e6;

struct SimulationOptions {
  double duration = 10;        ///< [s]
  double input_rate = 500;     ///< command update (ZOH) rate [Hz]
  double output_rate = 100;    ///< sample rate of the logged trajectory [Hz]
  bool ideal_actuators = false;  ///< actual = commanded (saturated), with the jump rule at updates
  /// false: the samples are not stored (a stepped environment: SimulationBatch). The output instants
  /// still end the fixed-step integrators' sub-intervals, so the steps are those of a logged run.
  bool keep_samples = true;
  IntegratorOptions integrator{};
  TerminationOptions termination{};
  /// Called with the simulated time t [s] every progress_interval_s of wall time while the run lasts
  /// (from the thread running it; checked every 64 command updates; none for a shorter run): for a
  /// progress display.
  std::function<void(double t)> progress;
  double progress_interval_s = 1.0;  ///< [s] of wall time

  /// Throws ParameterError naming the field (`duration`, `input_rate`, `output_rate`,
  /// `integrator.dt`, ..., as in this struct), the value and the constraint, including the bounds
  /// kMaxSimulationSteps and kMaxOutputSamples on the counts derived from the duration (the message
  /// names the derived count and the bound).
  void Validate() const;
};

enum class SimStatus { kCompleted, kNanDetected, kGroundImpact, kStepSizeUnderflow, kStateLimitExceeded, kInterrupted };
/// "completed", "nan_detected", "ground_impact", "step_size_underflow", "state_limit_exceeded",
/// "interrupted".
const char* ToString(SimStatus s);

/// Ask every running Simulate() to stop after its current integrator step with status
/// kInterrupted, keeping the samples computed so far (the CLI's SIGINT/SIGTERM handler calls it;
/// async-signal-safe). The request holds for later runs too, until ClearInterrupt().
void RequestInterrupt() noexcept;
void ClearInterrupt() noexcept;
/// Whether RequestInterrupt() was called (and not cleared): for loops outside Simulate() that wait,
/// such as the SITL server's.
bool InterruptRequested() noexcept;

/// One logged sample.
struct Sample {
  double t = 0;
  Vector12<double> x;          ///< 12-state interface (ψ wrapped to (−π, π])
  Vector4<double> q_NB;        ///< the integrator's attitude quaternion (as integrated, not renormalised)
  InputVector<double> u_actual;  ///< actual actuator positions (actuator-layout order)
  InputVector<double> u_cmd;     ///< held command (as given, before saturation)
  Eigen::Vector3d wind_N;      ///< wind at t [m/s]
  std::vector<Wrench<double>> wrenches;  ///< per component, in SimulationResult::component_names order
};

struct SimulationResult {
  SimStatus status = SimStatus::kCompleted;
  std::string reason;          ///< human-readable: what ended the run, when, and the state then
  double t_final = 0;
  Vector12<double> final_state;
  long steps = 0;              ///< accepted integrator steps
  double wall_time_s = 0;
  std::vector<std::string> component_names;
  std::vector<std::string> input_names;  ///< the actuator channels of u_actual, u_cmd (layout order)
  std::vector<Sample> samples;  ///< at the output rate, plus the final state
};

/// Initial conditions: the 12-state x0 and, optionally, the actual actuator positions at t = 0, one
/// per channel of the vehicle's layout (default: the first command, so there is no step at t = 0).
struct InitialConditions {
  Vector12<double> x0 = Vector12<double>::Zero();
  std::optional<InputVector<double>> actuators;
};

/// One run advanced one hold interval at a time: what Simulate() does in a loop, and what a lockstep
/// co-simulation drives from outside (`tiltrotor sitl`: one hold interval per autopilot frame).
/// The model and the wind must outlive the Simulation.
class Simulation {
 public:
  /// Validates as Simulate() does (ParameterError, std::invalid_argument); the run starts at t = 0.
  Simulation(const Model<double>& model, const WindField& wind, const SimulationOptions& options,
             const InitialConditions& init);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// Hold the command `cmd` (one value per channel, saturated here) from time() to t_end ≤ duration
  /// [s], logging the samples due. The first call also sets the actuators (InitialConditions). Returns
  /// false once the run has stopped (a termination condition or an interrupt: status(), reason());
  /// later calls do nothing. Throws std::invalid_argument for a command of the wrong size.
  bool Hold(const InputVector<double>& cmd, double t_end);
  /// End the run: the final sample, status (kCompleted unless it stopped), timings. Call once.
  SimulationResult Finish();

  double time() const;            ///< [s]
  bool stopped() const;
  SimStatus status() const;       ///< valid once stopped()
  const std::string& reason() const;
  /// The integrator state now: body [p_NB_N, v_NB_B, q_NB, w_NB_B] and the actual actuator positions.
  const IntegratorState& state() const;
  Vector12<double> EulerState() const;        ///< the 12-state interface now
  InputVector<double> actuators() const;      ///< the actual actuator positions now
  Eigen::Vector3d wind_N() const;             ///< the wind now [m/s]
  /// What an accelerometer at the CoM reads now: every force except gravity, over the mass, in B
  /// [m/s²] ([0, 0, −g] at rest, standing on the landing gear or in a hover).
  Eigen::Vector3d SpecificForce_B() const;
  /// The samples logged so far.
  const std::vector<Sample>& samples() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Run one simulation. `commands` is polled at the input rate; `wind` is evaluated at every stage.
SimulationResult Simulate(const Model<double>& model, const InitialConditions& init, CommandSource& commands,
                          const WindField& wind, const SimulationOptions& options);

}  // namespace tiltrotor
