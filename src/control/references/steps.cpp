// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/references/steps.hpp"

#include <algorithm>
#include <iterator>
#include <utility>
#include <vector>

#include "common.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

using namespace references;

StepsReference::StepsReference(std::vector<Setpoint> setpoints) : setpoints_(std::move(setpoints)) {
  if (setpoints_.empty()) throw ParameterError("setpoints", "expected at least one setpoint");
  CheckTimes(setpoints_, "setpoints");
}

ReferenceSample StepsReference::At(double t) const {
  const auto it = std::upper_bound(setpoints_.begin(), setpoints_.end(), t,
                                   [](double x, const Setpoint& s) { return x < s.t; });
  const Setpoint& s = it == setpoints_.begin() ? setpoints_.front() : *std::prev(it);
  ReferenceSample r;
  r.p_N = s.p_N;
  r.psi = s.psi;
  return r;
}

}  // namespace tiltrotor
