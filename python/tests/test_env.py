# SPDX-License-Identifier: GPL-3.0-or-later
# tiltrotor.Env: a scenario stepped one command period at a time, Gymnasium's conventions. Checked:
# an episode driven by the scenario's own (constant) commands is simulate(scenario) to the last bit,
# the termination and truncation flags, the reward against a reference, bad actions, and a numpy LQR
# policy closing the loop through step().
import numpy as np
import pytest

import tiltrotor
from conftest import SOURCE_DIR, TT1


def hover_scenario(duration=1.0, z=-10.0, inputs=None, extra=None):
    trim = tiltrotor.trim(tiltrotor.load_vehicle(TT1))
    u = trim.u if inputs is None else inputs
    names = tiltrotor.load_vehicle(TT1).input_names
    d = {"vehicle": TT1, "duration_s": duration, "initial_state": {"z": z},
         "inputs": {"rate_hz": 250, **{n: float(v) for n, v in zip(names, u)}},
         "termination": {"ground_altitude_m": 0}}
    d.update(extra or {})
    return tiltrotor.load_scenario(d), np.asarray(u, dtype=float)


def test_an_episode_of_the_scenarios_commands_is_simulate_to_the_last_bit():
    sc, u = hover_scenario(inputs=tiltrotor.trim(tiltrotor.load_vehicle(TT1)).u * np.array([1.02, 1, 1, 1, 1]))
    ref = tiltrotor.simulate(sc)
    env = tiltrotor.Env(sc)
    obs, info = env.reset()
    np.testing.assert_array_equal(obs, sc.initial_state)
    assert info["status"] == "running" and info["t"] == 0
    steps, done = 0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(u)
        steps += 1
        done = terminated or truncated
    assert steps == 250 and truncated and not terminated and reward == 0  # no reference: reward 0
    assert env.t == 1.0
    r = env.result()
    assert r.columns == ref.columns
    np.testing.assert_array_equal(r.to_numpy(), ref.to_numpy())
    np.testing.assert_array_equal(r.final_state, ref.final_state)
    np.testing.assert_array_equal(obs, ref.final_state)
    with pytest.raises(ValueError, match="call reset"):
        env.step(u)


def test_termination_truncation_and_bad_actions():
    sc, u = hover_scenario(duration=5.0, z=-1.0)
    env = tiltrotor.Env(sc)
    assert env.action_names == ["omega_l", "omega_r", "omega_b", "delta_l", "delta_r"]
    assert env.dt == pytest.approx(1 / 250)
    space = env.action_space  # a gymnasium Box if gymnasium is installed, else a dict
    low, high = (space["low"], space["high"]) if isinstance(space, dict) else (space.low, space.high)
    np.testing.assert_allclose(low, [0, 0, 0, np.radians(-10), np.radians(-10)])  # tt1.yaml's ranges
    np.testing.assert_allclose(high, [1171, 1171, 1171, np.radians(100), np.radians(100)])
    with pytest.raises(ValueError, match=r"5 values \[omega_l, omega_r, omega_b, delta_l, delta_r\]"):
        env.step(np.zeros(4))
    # Motors off from 1 m: the vehicle falls, hits the ground (no gear on tt1): terminated, with the reason.
    terminated = False
    for _ in range(1000):
        obs, reward, terminated, truncated, info = env.step(np.zeros(5))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["status"] == "ground_impact" and "ground impact" in info["reason"]
    assert 0.4 < info["t"] < 0.5  # sqrt(2 * 1 m / g) = 0.45 s
    # reset starts over, from the scenario's initial state.
    obs, info = env.reset()
    np.testing.assert_array_equal(obs, sc.initial_state)


def test_reward_is_the_distance_to_the_reference():
    sc = tiltrotor.load_scenario(str(SOURCE_DIR / "configs" / "scenarios" / "position-step-10m.yaml"))
    env = tiltrotor.Env(sc)
    trim = tiltrotor.trim(sc.vehicle)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(trim.u)
    assert reward == pytest.approx(-np.linalg.norm(obs[:3] - info["reference_p_N"]), abs=1e-12)


def test_a_numpy_lqr_policy_closes_the_loop_through_step():
    # LQR at the hover trim (tiltrotor.linearize + tiltrotor.lqr), u = u* - K (x - x*): from 1 m off to
    # the east and 0.5 m low, the vehicle is back within 5 cm after 6 s.
    vehicle = tiltrotor.load_vehicle(TT1)
    trim = tiltrotor.trim(vehicle)
    lin = tiltrotor.linearize(vehicle)
    K, _, E = tiltrotor.lqr(lin.A, lin.B, np.diag([10, 10, 10, 1, 1, 1, 10, 10, 10, 1, 1, 1]), np.diag([1e-5] * 3 + [10] * 2))
    assert np.all(np.real(E) < 0)
    x_star = np.array(trim.x)
    x_star[2] = -10
    sc, _ = hover_scenario(duration=6.0, extra={"initial_state": {"z": -9.5, "y": 1.0}})
    env = tiltrotor.Env(sc)
    obs, _ = env.reset()
    done = False
    while not done:
        obs, _, terminated, truncated, _ = env.step(trim.u - K @ (obs - x_star))
        done = terminated or truncated
    assert truncated, "the loop must not crash"
    assert np.linalg.norm(obs[:3] - x_star[:3]) < 0.05


def model_wrench(vehicle, u):
    """[Fx, Fz, Mx, My, Mz] the full model produces with actuators at u, at rest and level (tiltrotor.rhs:
    there v_dot = F/m + g e_z and, with no rates, omega_dot = J^-1 M)."""
    x = np.zeros(12)
    x[2] = -10
    xd = tiltrotor.rhs(vehicle, x, u)
    F = vehicle.mass * (xd[3:6] - [0, 0, 9.80665])
    M = np.asarray(vehicle.inertia) @ xd[9:12]
    return np.array([F[0], F[2], *M]), F[1]


def test_a_wrench_action_is_allocated_and_the_model_produces_it():
    # action='wrench': [Fx, Fz, Mx, My, Mz] through the allocation. Checked against the full model
    # (tiltrotor.rhs), not the allocation's own matrix: at rest, the commands it gives produce the
    # wrench asked for, with no lateral force (the one the tilts cannot make).
    sc, _ = hover_scenario(duration=0.2)
    vehicle = tiltrotor.load_vehicle(TT1)
    env = tiltrotor.Env(sc, action="wrench")
    assert env.action_type == "wrench" and env.action_names == ["Fx_N", "Fz_N", "Mx_N_m", "My_N_m", "Mz_N_m"]
    space = env.action_space
    low = space.low if hasattr(space, "low") else space["low"]
    assert np.all(np.isinf(low)) and len(low) == 5
    env.reset()
    weight = vehicle.mass * 9.80665
    for W in ([0, -weight, 0, 0, 0], [1.5, -1.1 * weight, 0.2, -0.3, 0.1], [-0.3, -0.9 * weight, -0.05, 0.1, -0.05]):
        _, _, _, _, info = env.step(np.array(W, dtype=float))
        assert not info["saturated"]
        np.testing.assert_allclose(info["wrench_achieved"], W, rtol=1e-9, atol=1e-9)
        produced, Fy = model_wrench(vehicle, info["u_command"])
        # The allocation's thrust law is the model's static one: agreement to rounding (1e-9 of the weight).
        np.testing.assert_allclose(produced, W, rtol=0, atol=1e-9 * weight)
        assert abs(Fy) < 1e-9 * weight
    # Holding the weight from rest, the vehicle stays (the first command period starts from the
    # scenario's trim actuators, so it barely moves): within 1 mm after 0.2 s.
    env.reset()
    done = False
    while not done:
        obs, _, terminated, truncated, info = env.step(np.array([0, -weight, 0, 0, 0.0]))
        done = terminated or truncated
    assert truncated and np.linalg.norm(obs[:3] - [0, 0, -10]) < 1e-3


def test_a_wrench_beyond_the_actuators_is_reduced_in_priority_order():
    sc, _ = hover_scenario(duration=0.1)
    env = tiltrotor.Env(sc, action="wrench")
    env.reset()
    weight = tiltrotor.load_vehicle(TT1).mass * 9.80665
    W = np.array([50 * weight, -weight, 0, 0, 0])  # far more forward force than the tilts give
    _, _, _, _, info = env.step(W)
    achieved = info["wrench_achieved"]
    assert info["saturated"] and 0 < achieved[0] < W[0]
    np.testing.assert_allclose(achieved[1:], W[1:], atol=1e-6 * weight)  # thrust and attitude kept
    with pytest.raises(ValueError, match=r"the action must have 5 values \[Fx_N, Fz_N, Mx_N_m, My_N_m, Mz_N_m\]"):
        env.step(np.zeros(4))
    with pytest.raises(ValueError, match="action must be 'actuators'.*or 'wrench'.*got 'force'"):
        tiltrotor.Env(sc, action="force")
