# SPDX-License-Identifier: GPL-3.0-or-later
# Importing tiltrotor registers "tiltrotor/Scenario-v0" when gymnasium is importable, and does nothing
# without it. Gymnasium is not packaged for Debian 12 (and PyPI is out of reach here), so unless a real
# gymnasium is installed the registration runs against a stand-in written below: the part of
# gymnasium's documented API it uses (gymnasium.Env with reset(seed=...) seeding np_random,
# gymnasium.register(id=..., entry_point=...), gymnasium.registry, gymnasium.make(id, **kwargs),
# gymnasium.spaces.Box(low=, high=, dtype=)). With a real gymnasium the same script runs against it,
# with its wrappers and passive checker.
import importlib.util
import os
import subprocess
import sys
import textwrap

from conftest import SOURCE_DIR

STAND_IN = {
    "__init__.py": '''
        import numpy as np
        from . import spaces

        registry = {}

        class Env:
            def reset(self, *, seed=None, options=None):
                self.np_random = np.random.default_rng(seed)

        def register(id, entry_point, **kwargs):
            registry[id] = entry_point

        def make(id, **kwargs):
            env = registry[id](**kwargs)
            if not isinstance(env, Env):
                raise TypeError("an environment must inherit from gymnasium.Env")
            return env
    ''',
    "spaces.py": '''
        import numpy as np

        class Box:
            def __init__(self, low, high, dtype):
                self.low, self.high, self.dtype = np.asarray(low, dtype), np.asarray(high, dtype), dtype
                self.shape = self.low.shape

            def contains(self, x):
                x = np.asarray(x)
                return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))
    ''',
}

SCRIPT = f'''
import gymnasium, numpy as np, tiltrotor
env = gymnasium.make("tiltrotor/Scenario-v0", scenario="{SOURCE_DIR}/configs/scenarios/hover-recovery-roll30.yaml")
inner = env.unwrapped if hasattr(env, "unwrapped") else env
assert isinstance(inner, gymnasium.Env) and isinstance(inner, tiltrotor.ScenarioEnv)
assert isinstance(env.action_space, gymnasium.spaces.Box) and env.action_space.shape == (5,)
obs, info = env.reset(seed=3)
assert env.observation_space.contains(obs) and info["status"] == "running"
u = env.action_space.low + 0.5 * (env.action_space.high - env.action_space.low)
obs, reward, terminated, truncated, info = env.step(u)
assert isinstance(reward, float) and reward < 0 and not terminated and not truncated
print("stepped", obs.shape, round(info["t"], 6))
w = gymnasium.make("tiltrotor/Scenario-v0", scenario=tiltrotor.load_scenario(
    "{SOURCE_DIR}/configs/scenarios/hover-recovery-roll30.yaml"), action="wrench")
print("wrench", w.action_space.shape)
'''


def run(script, extra_path=None):
    path = [str(p) for p in (extra_path, os.environ.get("PYTHONPATH")) if p]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(path)}
    return subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)


def test_gymnasium_make_builds_a_scenario_env(tmp_path):
    stand_in = None
    if importlib.util.find_spec("gymnasium") is None:
        stand_in = tmp_path / "stand-in"
        (stand_in / "gymnasium").mkdir(parents=True)
        for name, text in STAND_IN.items():
            (stand_in / "gymnasium" / name).write_text(textwrap.dedent(text))
    p = run(SCRIPT, stand_in)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines() == ["stepped (12,) 0.002", "wrench (5,)"]


def test_without_gymnasium_nothing_is_registered():
    if importlib.util.find_spec("gymnasium") is not None:
        return  # a real gymnasium is installed: the test above used it
    p = run("import tiltrotor; print(hasattr(tiltrotor, 'ScenarioEnv'), hasattr(tiltrotor, 'Env'))")
    assert p.returncode == 0 and p.stdout.split() == ["False", "True"], p.stderr
