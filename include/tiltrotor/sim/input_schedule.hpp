// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Command sources: what the actuators are told to do. An open-loop InputSchedule is one; closed-loop
/// controllers implement the same interface.
#include <vector>

#include "tiltrotor/math/types.hpp"
#include "tiltrotor/util/errors.hpp"

namespace tiltrotor {

/// Produces the actuator command u_cmd (SI, one value per channel of the vehicle's actuator layout,
/// e.g. [ω_l ω_r ω_b δ_l δ_r] or with [η_l η_r]) at each input update.
class CommandSource {
 public:
  virtual ~CommandSource() = default;
  /// Called once per input period at time t with the current 12-state x; the command is held (ZOH)
  /// until the next call.
  virtual InputVector<double> Command(double t, const Vector12<double>& x) = 0;
};

/// One additive term of a channel's open-loop schedule. All values are SI (rad/s, rad, s).
struct ScheduleTerm {
  /// kTrim: the channel's input of the scenario's hover trim, a placeholder until ResolvedInputs
  /// (sim/scenario.hpp) makes it a constant; evaluating it throws std::logic_error.
  enum class Type { kConstant, kStep, kRamp, kTable, kSine, kTrim };
  Type type = Type::kConstant;
  double value = 0;      ///< constant: the value; step: the increment applied for t >= t_start
  double t_start = 0;    ///< step time; ramp start [s]
  double t_end = 0;      ///< ramp end [s]
  double from = 0, to = 0;           ///< ramp: value before t_start and after t_end (linear between)
  std::vector<double> table_t, table_value;  ///< table: piecewise linear, held beyond the ends
  double amplitude = 0, frequency = 0, phase = 0;  ///< sine: A sin(2π f t + phase) (f in Hz)
  SourceLocation where;  ///< trim: where it was written (its error names it)

  double Evaluate(double t) const;
};

/// Open-loop schedule: each channel (in actuator-layout order) is the sum of its terms.
class InputSchedule final : public CommandSource {
 public:
  InputSchedule() = default;
  /// One term list per channel; at most kMaxInputs channels (std::invalid_argument otherwise).
  explicit InputSchedule(std::vector<std::vector<ScheduleTerm>> channels);
  /// A constant command.
  static InputSchedule Constant(const InputVector<double>& u);

  InputVector<double> Evaluate(double t) const;
  InputVector<double> Command(double t, const Vector12<double>& /*x*/) override { return Evaluate(t); }
  const std::vector<std::vector<ScheduleTerm>>& channels() const { return channels_; }

 private:
  std::vector<std::vector<ScheduleTerm>> channels_;
};

}  // namespace tiltrotor
