# SPDX-License-Identifier: GPL-3.0-or-later
# tiltrotor.Controller: a shipped controller called step by step from Python. Checked: the scenario's
# controller stepped through Env is simulate(scenario) to the last bit (the closed loop does exactly
# this: reset at the first update, one update per period, the pitot's airspeed); the first command
# at the hover trim is the trim; bad references, states, rates and options are refused with their
# reason; lqr/dlqr take a system object; Ctrl-C stops a running simulate.
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import tiltrotor
from conftest import SOURCE_DIR, TT1

SCENARIOS = SOURCE_DIR / "configs" / "scenarios"


def pitot(x):
    """What the closed loop's forward pitot reads in calm air: max(0, u) (body x velocity)."""
    return max(0.0, float(x[3]))


@pytest.mark.parametrize("name", ["hover-recovery-roll30", "figure8-3ms"])  # lqr; ndi on a moving reference
def test_the_scenarios_controller_through_env_is_simulate_to_the_last_bit(name):
    sc = tiltrotor.load_scenario(SCENARIOS / f"{name}.yaml")
    sc.duration = 4.0
    ref = tiltrotor.simulate(sc)
    ctrl = tiltrotor.Controller.for_scenario(sc)
    assert ctrl.name == sc.controller and ctrl.action_names == sc.vehicle.input_names
    env = tiltrotor.Env(sc)
    assert env.dt == ctrl.dt
    obs, _ = env.reset()
    done = False
    while not done:
        u = ctrl.update(env.t, obs, sc.reference(env.t), pitot(obs))
        obs, _, terminated, truncated, _ = env.step(u)
        done = terminated or truncated
    assert truncated and not terminated
    got = env.result()
    common = [c for c in got.columns if c in ref.columns]
    assert len(common) == len(got.columns)  # ref lacks nothing of Env's; it adds the ref_* columns
    for c in common:
        np.testing.assert_array_equal(got[c], ref[c], err_msg=c)
    assert ctrl.stats["updates"] == round(4.0 * ctrl.rate_hz)


def test_first_command_at_the_hover_trim_is_the_trim():
    v = tiltrotor.load_vehicle(TT1)
    trim = tiltrotor.trim(v)
    ctrl = tiltrotor.Controller(SOURCE_DIR / "configs" / "controllers" / "lqr.yaml", v, rate_hz=250)
    assert ctrl.type == "lqr" and ctrl.rate_hz == 250 and ctrl.dt == 1 / 250
    x = np.zeros(12)
    x[2] = -10.0
    u = ctrl.update(0.0, x, {"position": [0, 0, -10], "yaw": 0.0})
    # Rotor speeds to 1e-9 relative, tilts to 1e-10 rad (as the C++ EveryController test).
    np.testing.assert_allclose(u[:3], trim.u[:3], rtol=1e-9)
    np.testing.assert_allclose(u[3:], trim.u[3:], atol=1e-10)
    # The same from a position alone, after an explicit reset.
    ctrl.reset(0.0, x, [0, 0, -10])
    np.testing.assert_array_equal(ctrl.update(0.0, x, [0, 0, -10]), u)


def test_lqr_corridors_governor_asks_for_the_rate_that_holds_its_airspeed():
    # A reference 30 m/s along the heading in calm air (the pitot reads the 20 m/s flown): more than
    # the governor's 90 % of the fastest trim (24 m/s on tt1-vtol), so the controller asks for the
    # clock rate λ with λ · 30 = 21.6 m/s, through its 2-s filter; the caller passes the reference as
    # flown on that clock (velocity × λ), as simulate()'s closed loop does.
    v = tiltrotor.load_vehicle(SOURCE_DIR / "configs" / "vehicles" / "tt1-vtol.yaml")
    ctrl = tiltrotor.Controller(SOURCE_DIR / "configs" / "controllers" / "lqr-corridor.yaml", v, rate_hz=500)
    x = np.zeros(12)
    x[2], x[3] = -20.0, 20.0
    rates = []
    for k in range(10000):  # 20 s, ten filter time constants
        lam = ctrl.reference_rate
        ctrl.update(k / 500, x, {"position": [20.0 * k / 500, 0, -20], "velocity": [30.0 * lam, 0, 0], "yaw": 0.0},
                    20.0)
        rates.append(ctrl.reference_rate)
    assert rates[0] < 1.0 and all(b <= a + 1e-12 for a, b in zip(rates, rates[1:]))
    assert rates[-1] == pytest.approx(0.9 * 24 / 30, abs=1e-3)
    ctrl.reset(0.0, x, {"position": [0, 0, -20]})
    assert ctrl.reference_rate == 1.0


def test_bad_input_is_refused_with_its_reason(tmp_path):
    v = tiltrotor.load_vehicle(TT1)
    lqr = SOURCE_DIR / "configs" / "controllers" / "lqr.yaml"
    ctrl = tiltrotor.Controller(lqr, v)
    x = np.zeros(12)
    with pytest.raises(ValueError, match="unknown key 'positon'"):
        ctrl.update(0.0, x, {"positon": [0, 0, 0]})
    with pytest.raises(ValueError, match="phase 'cruise' is not one of hover"):
        ctrl.update(0.0, x, {"phase": "cruise"})
    with pytest.raises(ValueError, match="'velocity' must have 3 elements"):
        ctrl.update(0.0, x, {"velocity": [1, 2]})
    with pytest.raises(ValueError, match="x must have 12 elements"):
        ctrl.update(0.0, np.zeros(11), [0, 0, 0])
    with pytest.raises(ValueError, match="rate_hz must be a finite rate > 0 Hz"):
        tiltrotor.Controller(lqr, v, rate_hz=0)
    bad = tmp_path / "bad.yaml"
    bad.write_text("type: lqr\noptions:\n  max_position_eror_m: [1, 1, 1]\n")
    with pytest.raises(tiltrotor.ConfigError, match="did you mean 'max_position_error_m'") as e:
        tiltrotor.Controller(bad, v)
    assert e.value.file == str(bad) and e.value.line == 3
    with pytest.raises(ValueError, match="has no control: section"):
        tiltrotor.Controller.for_scenario(tiltrotor.load_scenario(SCENARIOS / "tt1-open-loop.yaml"))


def test_lqr_and_dlqr_take_a_system_object():
    v = tiltrotor.load_vehicle(TT1)
    lin = tiltrotor.linearize(v)  # a LinearModel: attributes A and B
    Q, R = np.eye(12), np.eye(5)
    K, S, E = tiltrotor.lqr(lin.A, lin.B, Q, R)
    for sys_ in (lin, pytest.importorskip("scipy.signal").StateSpace(lin.A, lin.B, np.eye(12), np.zeros((12, 5)))):
        K2, S2, E2 = tiltrotor.lqr(sys_, Q, R)
        np.testing.assert_array_equal(K2, K)
        np.testing.assert_array_equal(S2, S)
    Ad, Bd = tiltrotor.zoh(lin.A, lin.B, 0.002)

    class Discrete:
        A, B = Ad, Bd

    np.testing.assert_array_equal(tiltrotor.dlqr(Discrete(), Q, R)[0], tiltrotor.dlqr(Ad, Bd, Q, R)[0])
    with pytest.raises(TypeError, match="sys must have attributes A and B"):
        tiltrotor.lqr(object(), Q, R)


def test_ctrl_c_stops_a_running_simulate():
    # An hour's flight at a 0.1-ms RK4 step in a child Python (≈ 25 s of CPU; a 10-minute flight at
    # the scenario's 1 ms took 0.5 s on an idle machine and finished before the signal), logged at
    # 1 Hz; SIGINT once it runs. It must end with KeyboardInterrupt long before the flight could
    # finish (the check runs every 50 ms of wall time; the bound here is generous for a loaded machine).
    script = textwrap.dedent(f"""
        import sys, time, tiltrotor
        sc = tiltrotor.load_scenario({str(SCENARIOS / "hover-recovery-roll30.yaml")!r})
        sc.duration = 3600.0
        sc.dt = 1e-4
        sc.output_rate = 1.0
        print("start", flush=True)
        try:
            tiltrotor.simulate(sc)
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
            sys.exit(3)
        print("finished", flush=True)
    """)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "start"
    time.sleep(0.5)  # inside the run
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 3, out
    word, at = out.split()
    assert word == "interrupted" and float(at) - sent < 2.0


def test_a_land_legs_descent_gate_is_in_its_reference_samples(tmp_path):
    # docs/references.md: a land leg's descend_within_m is the closed loop's wait over the point;
    # the reference dict carries it (wait_within, m) in that leg only, and a controller ignores it.
    text = (SCENARIOS / "vtol-mission.yaml").read_text()
    assert tiltrotor.load_scenario(SCENARIOS / "vtol-mission.yaml").reference(1e6)["wait_within"] == 0.0
    land = "{type: land, altitude_m: 0.08}"
    assert land in text
    text = text.replace(land, "{type: land, altitude_m: 0.08, descend_within_m: 1.5}")
    text = text.replace("../vehicles/", f"{SOURCE_DIR}/configs/vehicles/").replace(
        "../controllers/", f"{SOURCE_DIR}/configs/controllers/")
    (tmp_path / "gated.yaml").write_text(text)
    sc = tiltrotor.load_scenario(tmp_path / "gated.yaml")
    assert sc.reference(1e6)["wait_within"] == 1.5  # after the end: the land leg's
    assert sc.reference(30.0)["wait_within"] == 0.0  # the transition
    ctrl = tiltrotor.Controller.for_scenario(sc)
    x = np.zeros(12)
    x[2] = -20.0
    r = sc.reference(1e6)
    assert np.array_equal(ctrl.update(0.0, x, r, 0.0), tiltrotor.Controller.for_scenario(sc).update(
        0.0, x, dict(r, wait_within=0.0), 0.0))
