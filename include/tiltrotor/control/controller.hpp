// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The controller interface (one file per controller under control/controllers/) and the closed
/// loop: a CommandSource that runs a controller at the simulator's input (ZOH) rate, from a
/// measured state (true state, optionally with noise and delay) and a reference.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tiltrotor/control/options.hpp"
#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/model/actuator_layout.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/input_schedule.hpp"

namespace tiltrotor {

/// What a controller is designed from: its own model of the vehicle (it may differ from the
/// plant's, for robustness studies) and the control period.
struct ControllerSetup {
  VehicleParams vehicle;           ///< the controller's vehicle model
  EnvironmentParams environment;   ///< the controller's environment model (g, air)
  double rate = 250;               ///< control rate [Hz]; the command is held for 1/rate
};

/// A mode machine's switch (px4-style): from time t [s] on, the controller flies in `mode`.
struct ModeChange {
  double t = 0;
  std::string mode;
};

/// Counters a controller reports after a run (for metrics).
struct ControllerStats {
  long updates = 0;
  long saturated_updates = 0;   ///< updates in which the allocation hit an actuator limit
  double max_saturation = 0;    ///< largest fraction of the demanded wrench that had to be dropped
  std::vector<ModeChange> modes;  ///< a mode machine's timeline, the first at Reset (empty: one law)
};

/// Base class of controllers (NVI: public checks, private virtual computes).
class Controller {
 public:
  explicit Controller(std::string name) : name_(std::move(name)) {}
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// The controller's registry name (e.g. "lqr").
  const std::string& name() const { return name_; }
  /// Prepare a run starting at t0 from the measured state x0 and airspeed; clears integrators and filters.
  void Reset(double t0, const Vector12<double>& x0, const ReferenceSample& r0, double airspeed);
  /// One control step: measured 12-state x, measured airspeed (a forward pitot's, [m/s]: SensorParams)
  /// and reference r → actuator command, one value per channel of the vehicle's actuator layout
  /// (rad/s, rad). Throws std::runtime_error if the controller produced a non-finite command.
  InputVector<double> Update(double t, const Vector12<double>& x, const ReferenceSample& r, double airspeed);
  const ControllerStats& stats() const { return stats_; }
  /// The rate at which the closed loop is to advance the reference's clock from this update on, in
  /// [kMinReferenceRate, kMaxReferenceRate]: 1 (the default) follows the reference in time; less slows
  /// it, a reference governor (lqr-scheduled's airspeed limit); more runs it ahead, a path follower's
  /// virtual target keeping up with a vehicle faster than the plan (px4-style). Reset sets it to 1.
  double reference_rate() const { return reference_rate_; }

 protected:
  /// For derived classes: the airspeed measured with the state of this Reset or Update [m/s].
  double airspeed() const { return airspeed_; }
  /// For derived classes: record one allocation outcome.
  void RecordSaturation(bool saturated, double amount);
  /// For derived classes that govern the reference's clock: the rate from this update on (clamped to
  /// [kMinReferenceRate, kMaxReferenceRate]).
  void SetReferenceRate(double rate);
  /// For derived classes with modes: from time t on the controller flies in `mode`.
  void RecordMode(double t, std::string mode) { stats_.modes.push_back({t, std::move(mode)}); }
  /// For derived classes that compute the command directly (e.g. u = u* − K Δx): clamp it to the
  /// actuator ranges (ActuatorLayout::Saturate) and record whether, and by how much (‖Δ‖/‖u‖), it was cut.
  InputVector<double> Saturate(const ActuatorLayout& layout, const InputVector<double>& u);

 private:
  virtual void DoReset(double t0, const Vector12<double>& x0, const ReferenceSample& r0) = 0;
  virtual InputVector<double> DoUpdate(double t, const Vector12<double>& x, const ReferenceSample& r) = 0;
  std::string name_;
  ControllerStats stats_;
  double airspeed_ = 0;
  double reference_rate_ = 1;
};

/// The slowest a controller may run the reference's clock (Controller::SetReferenceRate).
inline constexpr double kMinReferenceRate = 0.1;
/// The fastest: τ ten times as fast as the flight time, for a path follower whose vehicle accelerates faster than
/// the plan (px4-style's front transition: the tilt alone accelerates it at several m/s² where the
/// mission's speed plan starts from rest at 1.5 m/s² at most).
inline constexpr double kMaxReferenceRate = 10;

/// The reference's clock of a closed loop: the reference time τ(t) at which the controller is given
/// the reference at flight time t, with dτ/dt the rate the controller asked for (piecewise constant
/// between control updates, τ continuous). τ = t while the rate is 1; a slower rate holds the
/// reference back (a reference governor), a faster one runs it ahead (a path follower's virtual
/// target), and the sample the controller is given is that of the
/// reference flown on this clock: r(τ(t)) with its derivatives by the chain rule (v λ, a λ² + v λ̇,
/// j λ³ + 3 a λ λ̇, ψ̇ λ, with λ = dτ/dt and λ̇ its change over the last control period).
class ReferenceClock {
 public:
  /// From flight time t0 on, τ = t at rate 1.
  void Start(double t0);
  /// From flight time t (≥ the last change) on, dτ/dt = rate.
  void SetRate(double t, double rate);
  double Tau(double t) const;
  double Rate(double t) const;
  /// The earliest flight time at which τ reaches `tau` (before the start: tau itself).
  double FlightTime(double tau) const;
  /// t − τ(t): how far the reference has been held back by flight time t [s] (negative: run ahead).
  double Delay(double t) const { return t - Tau(t); }
  /// The reference flown on this clock at flight time t.
  ReferenceSample Sample(const Reference& reference, double t) const;

 private:
  struct Segment {
    double t;         ///< from this flight time on [s]
    double delay;     ///< t − τ at t [s]
    double rate;      ///< dτ/dt
    double rate_dot;  ///< the rate's change per second at its last change [1/s]
  };
  const Segment& At(double t) const;
  std::vector<Segment> segments_{Segment{0, 0, 1, 0}};
};

/// A controller type: builds a controller from its setup and its options (configs/controllers/*.yaml).
struct ControllerType {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Controller>(const ControllerSetup&, const ControllerOptions&)> make;
  /// It flies a vehicle with a wing and elevons only (a fixed-wing mode): `make` refuses another, and
  /// `tiltrotor evaluate`'s default selection does not pair it with one.
  bool needs_wing = false;
};
/// Whether `vehicle` has what a controller type with needs_wing needs: a wing (component on) and elevons.
bool HasWingAndElevons(const VehicleParams& vehicle);
/// All registered controller types (src/control/registry.cpp).
const std::vector<ControllerType>& ControllerTypes();
/// Build a controller by type name; throws ParameterError listing the valid names if unknown, and
/// if an option is unknown or out of range.
std::unique_ptr<Controller> MakeController(const std::string& type, const ControllerSetup& setup,
                                           const ControllerOptions& options);

/// How the controller sees the state: the true state plus optional white noise (standard deviation
/// per state, SI) and a delay of whole control periods. The airspeed is what a forward pitot reads,
/// max(0, x_B of the air-relative velocity v − w(t)), with its own white noise and the same delay.
/// Most control periods of sensor delay: 1e6, one stored 12-state (96 bytes) each, 96 MB at the
/// bound (1000 s of delay at 1 kHz); docs/limits.md.
inline constexpr int kMaxSensorDelaySteps = 1'000'000;

struct SensorParams {
  Vector12<double> noise_std = Vector12<double>::Zero();
  double airspeed_noise_std = 0;  ///< [m/s], ≥ 0
  int delay_steps = 0;  ///< in [0, kMaxSensorDelaySteps]
  std::uint64_t seed = 1;
};

/// What a forward pitot on the body x axis reads: max(0, (R_BN (v_NB_N − w_N)).x) for the 12-state x
/// (velocity in B) and the wind w_N at the vehicle [m/s].
double PitotAirspeed(const Vector12<double>& x, const Eigen::Vector3d& w_N);

/// The land detector's thresholds (after PX4's land detector, on whose "landed" the autopilot
/// disarms): in a land leg whose reference has come to rest, the measured altitude at most
/// kLandedHeight above the reference's and the measured vertical speed at most kLandedSpeed, for
/// kLandedTime without a break.
inline constexpr double kLandedHeight = 0.1;  ///< [m]
inline constexpr double kLandedSpeed = 0.1;   ///< [m/s]
inline constexpr double kLandedTime = 1.0;    ///< [s]
/// The reference's speed at or below which it is at rest [m/s] (far above a rounding residue).
inline constexpr double kRestSpeed = 1e-9;

/// The closed loop as a CommandSource: measurement → controller → command, at the input rate.
/// With the vehicle's actuator layout it has a land detector: once a mission's land leg has come to
/// rest (FlightPhase::kLand, zero reference velocity) and the measurement says landed (kLandedHeight,
/// kLandedSpeed, kLandedTime), it disarms: every rotor's speed command goes to the low end of its
/// range and the servos hold their last command, to the end of the run (docs/CONTROL.md).
class ClosedLoop final : public CommandSource {
 public:
  /// `wind` (the plant's, for the airspeed; null: calm air) must outlive the loop; so must `layout`
  /// (the vehicle's channels; null: no land detector).
  ClosedLoop(Controller& controller, const Reference& reference, const SensorParams& sensor = {},
             const WindField* wind = nullptr, const ActuatorLayout* layout = nullptr);
  InputVector<double> Command(double t, const Vector12<double>& x) override;
  /// When the land detector disarmed the loop [s]; none while armed.
  std::optional<double> disarm_time() const { return disarm_time_; }
  /// The reference's clock as the controller ran it (identity unless it governed the reference).
  const ReferenceClock& clock() const { return clock_; }

 private:
  struct Measurement {
    Vector12<double> x;
    double airspeed = 0;
  };
  Measurement Measure(double t, const Vector12<double>& x);
  Controller& controller_;
  const Reference& reference_;
  SensorParams sensor_;
  const WindField* wind_;
  std::mt19937_64 rng_;
  std::vector<Measurement> pipeline_;  ///< ring of the last delay_steps + 1 measurements
  long measured_ = 0;                        ///< measurements taken so far
  bool started_ = false;
  /// The land detector: true once the measurement x has said landed (in r's land leg at rest) for
  /// kLandedTime without a break.
  bool Landed(double t, const Vector12<double>& x, const ReferenceSample& r);
  /// r.wait_within's gate: true while the reference's clock waits for the measurement x to come
  /// within it horizontally (from farther than r.wait_within until within half of it).
  bool Waiting(const Vector12<double>& x, const ReferenceSample& r);
  bool waiting_ = false;
  const ActuatorLayout* layout_;
  bool landed_ = false;      ///< the last measurement said landed ...
  double landed_since_ = 0;  ///< ... without a break since this time [s]
  std::optional<double> disarm_time_;
  InputVector<double> last_;  ///< the last command while armed
  ReferenceClock clock_;
};

}  // namespace tiltrotor
