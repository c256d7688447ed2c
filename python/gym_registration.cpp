// SPDX-License-Identifier: GPL-3.0-or-later
// Gymnasium registration (docs/python.md "Gymnasium"): when gymnasium is importable, importing
// tiltrotor registers "tiltrotor/Scenario-v0", a gymnasium.Env subclass around tiltrotor.Env, so
// `gymnasium.make("tiltrotor/Scenario-v0", scenario="configs/scenarios/hover-recovery-roll30.yaml")`
// works with gymnasium's wrappers and checkers. Without gymnasium nothing happens: tiltrotor.Env has
// the same API on its own.
#include <pybind11/eval.h>

#include "bindings.hpp"

namespace py = pybind11;

namespace tiltrotor::python {
namespace {

// Python, because gymnasium's wrappers expect a subclass of its own Env (metadata, np_random, spec).
constexpr const char* kGymnasiumEnv = R"py(
import gymnasium as _gymnasium
import numpy as _np


class ScenarioEnv(_gymnasium.Env):
    """A tiltrotor scenario as a gymnasium.Env (tiltrotor.Env inside): scenario is a Scenario or a
    scenario file; action is 'actuators' or 'wrench'."""

    metadata = {"render_modes": []}

    def __init__(self, scenario, action="actuators"):
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario)
        self.env = Env(scenario, action)
        self.action_space = self.env.action_space
        self.observation_space = self.env.observation_space

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self.env.reset(seed)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(_np.asarray(action, dtype=_np.float64))
        return obs, float(reward), bool(terminated), bool(truncated), info


if "tiltrotor/Scenario-v0" not in _gymnasium.registry:
    _gymnasium.register(id="tiltrotor/Scenario-v0", entry_point=ScenarioEnv)
)py";

}  // namespace

void RegisterWithGymnasium(py::module_& m) {
  if (py::module_::import("importlib.util").attr("find_spec")("gymnasium").is_none()) return;
  py::exec(kGymnasiumEnv, m.attr("__dict__"));
}

}  // namespace tiltrotor::python
