// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The steps reference (`reference: {type: steps}`, docs/references.md): setpoints that jump at their
/// times.
#include <vector>

#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// Piecewise-constant setpoints: setpoints[k] from setpoints[k].t until the next one (the first also
/// before its time). The derivatives are zero; p and ψ jump at the step times.
class StepsReference final : public Reference {
 public:
  /// At least one setpoint, strictly increasing times (ParameterError `setpoints[k].t` otherwise).
  explicit StepsReference(std::vector<Setpoint> setpoints);
  ReferenceSample At(double t) const override;
  double StartTime() const override { return setpoints_.front().t; }
  double EndTime() const override { return setpoints_.back().t; }

 private:
  std::vector<Setpoint> setpoints_;
};

}  // namespace tiltrotor
