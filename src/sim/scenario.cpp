// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/sim/scenario.hpp"

#include <fmt/format.h>

#include <exception>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/util/errors.hpp"

namespace tiltrotor {

InputSchedule ResolvedInputs(const PlantScenario& scenario) {
  std::vector<std::vector<ScheduleTerm>> channels = scenario.inputs.channels();
  std::optional<HoverTrim> trim;
  for (std::size_t i = 0; i < channels.size(); ++i)
    for (ScheduleTerm& term : channels[i]) {
      if (term.type != ScheduleTerm::Type::kTrim) continue;
      const Vector12<double>& x0 = scenario.initial.x0;
      if (!trim) {
        try {
          trim = SolveHoverTrim(Model<double>(scenario.Nominal(), scenario.environment), x0[8], x0.head<3>());
        } catch (const std::exception& e) {  // TrimError (or ParameterError from the model)
          const SourceLocation& at = term.where;
          throw ConfigError(at.file, at.line, at.column, at.key,
                            fmt::format("value {{type: trim}} cannot be resolved: no level hover trim at psi = "
                                        "{:g} deg for this vehicle: {}",
                                        x0[8] / kDegToRad, e.what()));
        }
      }
      term = ScheduleTerm{};  // a constant
      term.value = trim->u[static_cast<Eigen::Index>(i)];
    }
  return InputSchedule(std::move(channels));
}

SimulationResult RunOpenLoop(const PlantScenario& scenario) {
  const Model<double> model(scenario.vehicle, scenario.environment);
  const WindField wind(scenario.wind, scenario.options.duration);
  InputSchedule inputs = ResolvedInputs(scenario);
  return Simulate(model, scenario.initial, inputs, wind, scenario.options);
}

}  // namespace tiltrotor
