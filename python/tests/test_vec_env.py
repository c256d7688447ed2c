# SPDX-License-Identifier: GPL-3.0-or-later
# tiltrotor.VecEnv: n vehicles stepped together in C++. Checked: every vehicle of a scenario's VecEnv
# flies simulate(scenario) to the last bit (turbulence seeds aside); next-step autoreset; a campaign's
# episodes are its runs (the parameters `tiltrotor sweep` draws for the same indices); the same seed
# gives the same episodes on 1 or 2 threads; a numpy LQR policy holds 64 randomised vehicles; bad
# input is refused.
import csv

import numpy as np
import pytest

import tiltrotor
from conftest import SOURCE_DIR, TT1, run_cli

CAMPAIGN = SOURCE_DIR / "configs" / "campaigns" / "tt1-open-loop-sweep.yaml"


def hover(duration=0.5, rate=250, extra=None):
    v = tiltrotor.load_vehicle(TT1)
    trim = tiltrotor.trim(v)
    d = {"vehicle": TT1, "duration_s": duration, "initial_state": {"z": -10, "phi_deg": 5},
         "inputs": {"rate_hz": rate, **{n: float(u) for n, u in zip(v.input_names, trim.u)}},
         "termination": {"ground_altitude_m": 0}}
    d.update(extra or {})
    return tiltrotor.load_scenario(d), np.asarray(trim.u, dtype=float)


def run_to_end(venv, actions):
    steps, done = 0, np.zeros(venv.num_envs, dtype=bool)
    while not done.all():
        obs, reward, terminated, truncated, info = venv.step(actions)
        done |= terminated | truncated
        steps += 1
    return obs, reward, terminated, truncated, info, steps


def test_every_vehicle_flies_simulate_to_the_last_bit_and_autoresets_next_step():
    sc, u = hover()
    ref = tiltrotor.simulate(sc)
    venv = tiltrotor.VecEnv(sc, 5)
    assert venv.num_envs == len(venv) == 5 and venv.dt == 1 / 250 and venv.action_names == sc.vehicle.input_names
    obs, info = venv.reset()
    assert obs.shape == (5, 12) and obs.dtype == np.float64
    # The 12-state through the integrator's quaternion and back: equal to rounding (5° of roll).
    np.testing.assert_allclose(obs, np.tile(sc.initial_state, (5, 1)), rtol=0, atol=1e-15)
    assert list(info["episode"]) == [0] * 5 and info["reset"].all()
    obs, reward, terminated, truncated, info, steps = run_to_end(venv, np.tile(u, (5, 1)))
    assert steps == 125 and truncated.all() and not terminated.any() and (reward == 0).all()  # no reference
    np.testing.assert_array_equal(obs, np.tile(ref.final_state, (5, 1)))
    np.testing.assert_array_equal(info["t"], np.full(5, 0.5))
    assert all(venv.status(i) == "completed" and venv.reason(i) == "" for i in range(5))
    # Next-step autoreset: the following step starts episode 1 and ignores the actions.
    obs, reward, terminated, truncated, info = venv.step(np.full((5, 5), np.nan))
    np.testing.assert_allclose(obs, np.tile(sc.initial_state, (5, 1)), rtol=0, atol=1e-15)
    assert info["reset"].all() and list(info["episode"]) == [1] * 5 and (info["t"] == 0).all()
    assert not (terminated | truncated).any() and (reward == 0).all()


def test_a_crash_ends_one_episode_and_only_that_one():
    sc, u = hover(duration=2.0)
    venv = tiltrotor.VecEnv(sc, 3)  # no reset(): the first step starts the episodes (and ignores the actions)
    a = np.tile(u, (3, 1))
    a[1] = 0  # rotors stopped: it falls 10 m
    fell = False
    for _ in range(500):
        obs, reward, terminated, truncated, info = venv.step(a)
        if terminated[1]:
            fell = True
            break
    assert fell and not terminated[[0, 2]].any() and not truncated.any()
    assert venv.status(1) == "ground_impact" and "ground impact" in venv.reason(1)
    assert venv.status(0) == "running"
    obs, *_, info = venv.step(a)
    assert info["reset"][1] and not info["reset"][[0, 2]].any() and list(info["episode"]) == [0, 1, 0]


def test_a_campaigns_episodes_are_its_runs(tmp_path):
    n = 6
    venv = tiltrotor.VecEnv(CAMPAIGN, n)
    assert venv.parameters(0) == {} and venv.status(0) == "not started"
    venv.reset()
    out = tmp_path / "sweep"
    run_cli("sweep", CAMPAIGN, "--runs", 2 * n, "-o", out, "-q")
    with open(out / "runs.csv") as f:
        rows = {int(r["run"]): r for r in csv.DictReader(f)}
    names = [k for k in rows[0] if "." in k]
    assert names == list(venv.parameters(0))  # the campaign's parameters, in order

    def expect_run(i, run):
        for k in names:
            assert venv.parameters(i)[k] == float(rows[run][k]), (i, run, k)

    for i in range(n):
        expect_run(i, i)  # episode 0 of vehicle i: run i
    assert len({venv.parameters(i)["vehicle.mass_scale"] for i in range(n)}) == n
    trim = tiltrotor.trim(tiltrotor.load_vehicle(TT1)).u
    run_to_end(venv, np.tile(trim, (n, 1)))
    obs, *_, info = venv.step(np.tile(trim, (n, 1)))  # autoreset: episode 1 of vehicle i is run i + n
    assert (info["episode"] == 1).all()
    for i in range(n):
        expect_run(i, i + n)


def test_the_same_seed_gives_the_same_episodes_on_any_thread_count():
    sc, u = hover(extra={"wind": {"turbulence": {"intensity": "moderate"}, "constant_m_s": [3, 0, 0]}})
    runs = []
    for threads in (1, 2):
        venv = tiltrotor.VecEnv(sc, 40, seed=11, threads=threads)
        venv.reset()
        runs.append(run_to_end(venv, np.tile(u, (40, 1)))[0])
    np.testing.assert_array_equal(runs[0], runs[1])
    assert len({tuple(row) for row in runs[0]}) == 40  # each vehicle its own turbulence
    venv = tiltrotor.VecEnv(sc, 40)
    venv.reset(seed=12)
    other = run_to_end(venv, np.tile(u, (40, 1)))[0]
    assert not np.array_equal(other, runs[0])


def test_a_numpy_policy_holds_64_randomised_vehicles():
    # The LQR of the nominal vehicle as a numpy policy for a campaign's vehicles (mass, k_T, CoM, wind
    # perturbed): all of them stay within 1 m of the hover point (the open loop drifts up to 40 m).
    v = tiltrotor.load_vehicle(TT1)
    trim = tiltrotor.trim(v)
    lin = tiltrotor.linearize(v)
    K, _, _ = tiltrotor.lqr(lin, np.diag([10.0] * 3 + [1] * 3 + [10] * 3 + [1] * 3), np.diag([1e-5] * 3 + [10] * 2))
    venv = tiltrotor.VecEnv(CAMPAIGN, 64, seed=3)
    obs, _ = venv.reset()
    x_star = obs[0].copy()  # every episode starts at the trim at the same point
    x_star[3:] = trim.x[3:]
    done = np.zeros(64, dtype=bool)
    worst = 0.0
    while not done.all():
        obs, _, terminated, truncated, _ = venv.step(trim.u - (obs - x_star) @ K.T)
        live = ~done
        worst = max(worst, np.linalg.norm(obs[live, :3] - x_star[:3], axis=1).max())
        done |= terminated | truncated
    assert not terminated.any() and worst < 1.0, worst


def test_bad_input_is_refused():
    sc, u = hover()
    with pytest.raises(ValueError, match=r"num_envs must be in \[1, 1000000\]"):
        tiltrotor.VecEnv(sc, 0)
    with pytest.raises(ValueError, match="threads must be >= 0"):
        tiltrotor.VecEnv(sc, 2, threads=-1)
    venv = tiltrotor.VecEnv(sc, 2)
    venv.reset()
    with pytest.raises(ValueError, match=r"actions must be \(2, 5\)"):
        venv.step(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"actions must be \(2, 5\)"):
        venv.step(np.zeros((3, 5)))
    with pytest.raises(IndexError):
        venv.parameters(2)
    with pytest.raises(tiltrotor.ConfigError):
        tiltrotor.VecEnv(SOURCE_DIR / "configs" / "campaigns" / "no-such.yaml", 2)


def test_wrench_actions_are_allocated_as_envs_are():
    # action='wrench' in a VecEnv: each row through the same allocation as Env's, so each vehicle flies
    # exactly the Env episode of its wrench.
    sc = tiltrotor.load_scenario(SOURCE_DIR / "configs" / "scenarios" / "tt1-open-loop.yaml")
    weight = tiltrotor.load_vehicle(TT1).mass * 9.80665
    W = np.array([[0, -weight, 0, 0, 0], [1, -1.05 * weight, 0.1, 0, 0], [0, -0.95 * weight, 0, 0.2, -0.1]])
    venv = tiltrotor.VecEnv(sc, 3, action="wrench")
    assert venv.action_names == ["Fx_N", "Fz_N", "Mx_N_m", "My_N_m", "Mz_N_m"]
    venv.reset()
    envs = [tiltrotor.Env(sc, action="wrench") for _ in range(3)]
    for e in envs:
        e.reset()
    for _ in range(20):
        obs, *_ = venv.step(W)
        for i, e in enumerate(envs):
            o, *_ = e.step(W[i])
            np.testing.assert_array_equal(obs[i], o)
    with pytest.raises(ValueError, match=r"actions must be \(3, 5\)"):
        venv.step(np.zeros((3, 7)))
