# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module against the CLI (same library, same inputs: results must agree to the last bit,
# since both print doubles in a round-trip form) and its error handling.
import copy
import csv
import json
import math
import re

import numpy as np
import pytest

import tiltrotor
from conftest import SCENARIO, SOURCE_DIR, SPEC, TT1, cli_json, run_cli


def csv_list(v):
    return ",".join(repr(float(a)) for a in v)


def test_names_and_docstrings():
    assert tiltrotor.STATE_NAMES == ["x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r"]
    assert tiltrotor.load_vehicle(TT1).input_names == [
        "omega_l", "omega_r", "omega_b", "delta_l", "delta_r"]
    assert "commands(t, x)" in tiltrotor.simulate.__doc__
    assert "hover trim" in tiltrotor.linearize.__doc__
    assert issubclass(tiltrotor.ConfigError, ValueError)
    assert issubclass(tiltrotor.ParameterError, ValueError)
    assert issubclass(tiltrotor.TrimError, RuntimeError)


def test_hover_trim_matches_cli(tt1):
    j = cli_json("trim", "--vehicle", TT1)
    t = tiltrotor.trim(tt1)
    # Same solver, same inputs: bit-identical (JSON doubles round-trip exactly).
    np.testing.assert_array_equal(t.x, j["state"])
    np.testing.assert_array_equal(t.u, j["input"])
    np.testing.assert_array_equal(t.v, j["virtual_input_N"])
    assert t.residual == j["residual"]
    assert t.objective == j["objective"]
    assert t.fixed == j["fixed"]
    assert set(t.margins) == set(j["margins"])
    assert t.margins["omega_b"] == (j["margins"]["omega_b"]["to_min_rad_s"], j["margins"]["omega_b"]["to_max_rad_s"])
    # The virtual-input hover trim (MODEL_SPEC §5) is the same trim to solver precision.
    h = tiltrotor.hover_trim(tt1)
    np.testing.assert_allclose(h.u, t.u, rtol=1e-9)


def test_forward_flight_trim_matches_cli(tt1):
    j = cli_json("trim", "--vehicle", TT1, "--airspeed", 5, "--climb-rate", 1, "--yaw-deg", 30)
    t = tiltrotor.trim(tt1, airspeed=5, climb_rate=1, yaw=math.radians(30))
    np.testing.assert_array_equal(t.x, j["state"])
    np.testing.assert_array_equal(t.u, j["input"])
    np.testing.assert_array_equal(t.x_dot, j["xdot"])


def test_trim_error_message():
    v = tiltrotor.load_vehicle(TT1)
    with pytest.raises(tiltrotor.TrimError) as e:
        tiltrotor.trim(v, airspeed=200)
    p = run_cli("trim", "--vehicle", TT1, "--airspeed", 200, check=False)
    assert p.returncode == 1
    assert str(e.value) in p.stderr


def test_linearize_matches_cli(tt1):
    j = cli_json("linearize", "--vehicle", TT1)
    lm = tiltrotor.linearize(tt1)
    A, B, C, D = lm
    np.testing.assert_array_equal(A, j["A"])
    np.testing.assert_array_equal(B, j["B"])
    np.testing.assert_array_equal(C, j["C"])
    np.testing.assert_array_equal(D, j["D"])
    np.testing.assert_array_equal(lm.f0, j["f0"])
    assert lm.state_names == j["state_names"] and lm.input_names == j["input_names"]
    assert lm.output_names == j["output_names"]
    assert lm.state_units == j["units"]["state"]
    assert A.shape == (12, 12) and B.shape == (12, 5)


def test_linearize_actuator_form_and_outputs_match_cli(tt1):
    x = [0, 0, -5, 1, 0.2, -0.1, 0.05, -0.02, 0.3, 0.01, 0.02, -0.03]
    u = [700, 710, 650, 0.05, -0.03]
    j = cli_json("linearize", "--vehicle", TT1, "--form", "actuator", "--outputs", "altitude,velocity_N",
                 f"--state={csv_list(x)}", f"--input={csv_list(u)}")
    lm = tiltrotor.linearize(tt1, x=x, u=u, form="actuator", outputs=["altitude", "velocity_N"])
    assert lm.form == "actuator" and lm.A.shape == (17, 17)
    for k in "ABCD":
        np.testing.assert_array_equal(getattr(lm, k), j[k])
    assert lm.output_names == j["output_names"]


def test_analyze_matches_cli(tt1):
    j = cli_json("analyze", "--vehicle", TT1)
    a = tiltrotor.analyze(tt1)
    for key in ("controllable_dim", "controllability_indices", "eigenvalues", "uncontrollable_modes",
                "kalman_rank", "observable_dim", "gramian_condition", "notes"):
        assert a[key] == j[key], key
    assert [m["kind"] for m in a["modes"]] == [m["kind"] for m in j["modes"]]
    np.testing.assert_array_equal(a["state"], j["state"])
    j2 = cli_json("analyze", "--vehicle", TT1, "--outputs", "x,y,z,psi")
    a2 = tiltrotor.analyze(tt1, outputs=["x", "y", "z", "psi"])
    assert a2["observable_dim"] == j2["observable_dim"] and a2["outputs"] == ["x", "y", "z", "psi"]


def test_rhs_and_wrenches_match_cli(tt1):
    x = [1, 2, -3, 4, -0.5, 0.3, 0.1, -0.2, 0.7, 0.05, -0.04, 0.03]
    u = [600, 650, 700, 0.1, -0.05]
    ud = [10, -20, 5, 0.3, -0.1]
    w = [2, -1, 0.5]
    j = cli_json("rhs", "--vehicle", TT1, f"--state={csv_list(x)}", f"--input={csv_list(u)}",
                 f"--input-rate={csv_list(ud)}", f"--wind={csv_list(w)}")
    np.testing.assert_array_equal(tiltrotor.rhs(tt1, x, u, u_dot=ud, wind=w), j["xdot"])
    ws = tiltrotor.wrenches(tt1, np.array(x), np.array(u), u_dot=ud, wind=w)
    assert set(ws) == set(j["wrenches"])
    for name, (F, M) in ws.items():
        np.testing.assert_array_equal(F, j["wrenches"][name]["force_B"])
        np.testing.assert_array_equal(M, j["wrenches"][name]["moment_B"])


def test_simulate_scenario_matches_cli_csv(tmp_path):
    run_cli("simulate", SCENARIO, "-o", tmp_path, "-q")
    with open(tmp_path / "trajectory.csv") as f:
        header = next(csv.reader(f))
    table = np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1)
    r = tiltrotor.simulate(tiltrotor.load_scenario(SCENARIO))
    assert r.status == "completed"
    assert r.columns == header
    # Same integrator and inputs: identical numbers (the CSV's shortest round-trip form parses back exactly).
    np.testing.assert_array_equal(r.to_numpy(), table)
    np.testing.assert_array_equal(r.t, table[:, 0])
    np.testing.assert_array_equal(r.x, table[:, 1:13])
    np.testing.assert_array_equal(r.u_actual, table[:, 13:18])
    np.testing.assert_array_equal(r.u_cmd, table[:, 18:23])
    np.testing.assert_array_equal(r["rotor_thrust_Mz_B"], table[:, header.index("rotor_thrust_Mz_B")])
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert r.summary["samples"] == summary["samples"] == len(r)
    np.testing.assert_array_equal(r.final_state, summary["final_state"])


def test_simulate_vehicle_with_callback_equals_constant_input(tt1):
    t = tiltrotor.trim(tt1)
    x0 = t.x.copy()
    x0[2] = -20
    u = t.u + np.array([5, -5, 0, 0.01, 0.0])
    r1 = tiltrotor.simulate(tt1, x0, u=u, duration=0.5)
    calls = []

    def commands(time, x):
        calls.append(time)
        assert x.shape == (12,)
        return u

    r2 = tiltrotor.simulate(tt1, x0, commands=commands, duration=0.5)
    # A callable returning the constant gives the same run as the constant schedule, bit for bit.
    np.testing.assert_array_equal(r1.to_numpy(), r2.to_numpy())
    # Polled at the input rate (500 Hz) over 0.5 s: t = 0, 0.002, ..., 0.498.
    assert len(calls) == 250 and calls[1] == pytest.approx(0.002)
    np.testing.assert_array_equal(r2.u_cmd[-1], u)


@pytest.mark.parametrize("integrator", ["dopri5", "heun"])
def test_simulate_vehicle_matches_cli(tt1, tmp_path, integrator):
    x0 = [0, 0, -10, 1, 0, 0, 0, 0, 0, 0, 0, 0]
    u = [690, 690, 650, 0.02, -0.02]
    run_cli("simulate", "--vehicle", TT1, f"--state={csv_list(x0)}", f"--input={csv_list(u)}", "--duration", 0.3,
            "--integrator", integrator, "-o", tmp_path, "-q")
    table = np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1)
    r = tiltrotor.simulate(tt1, x0, u=u, duration=0.3, integrator=integrator)
    np.testing.assert_array_equal(r.to_numpy(), table)
    assert r.summary["integrator"] == json.loads((tmp_path / "summary.json").read_text())["integrator"] == integrator


def test_to_dataframe(tt1):
    pd = pytest.importorskip("pandas")
    r = tiltrotor.simulate(tt1, tiltrotor.trim(tt1).x, u=tiltrotor.trim(tt1).u, duration=0.1)
    df = r.to_dataframe()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == r.columns
    np.testing.assert_array_equal(df["theta"].to_numpy(), r["theta"])


def test_simulate_errors(tt1):
    x0 = np.zeros(12)
    with pytest.raises(ValueError, match="either a constant input u or a commands"):
        tiltrotor.simulate(tt1, x0, duration=0.1)
    with pytest.raises(ValueError, match="x0 must have 12 elements"):
        tiltrotor.simulate(tt1, np.zeros(3), u=np.zeros(5), duration=0.1)
    with pytest.raises(ValueError, match="must return 5 numbers"):
        tiltrotor.simulate(tt1, x0, commands=lambda t, x: [1, 2], duration=0.1)
    with pytest.raises(ZeroDivisionError):  # a Python exception in the callback propagates as itself
        tiltrotor.simulate(tt1, x0, commands=lambda t, x: 1 / 0, duration=0.1)
    with pytest.raises(ValueError, match="rk5"):
        tiltrotor.simulate(tt1, x0, u=np.zeros(5), duration=0.1, integrator="rk5")


def test_bad_yaml_error_has_file_line_and_same_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(TT1).read().replace("mass_kg: ", "mass_kg: -", 1)
    bad.write_text(text)
    with pytest.raises(tiltrotor.ConfigError) as e:
        tiltrotor.load_vehicle(bad)
    line = next(i for i, s in enumerate(text.splitlines(), 1) if s.startswith("mass_kg:"))
    assert str(e.value).startswith(f"{bad}:{line}:")
    assert "key 'mass_kg'" in str(e.value)
    assert (e.value.file, e.value.line, e.value.key) == (str(bad), line, "mass_kg")
    p = run_cli("trim", "--vehicle", bad, check=False)
    assert p.returncode == 2 and p.stderr.strip() == f"tiltrotor: error: {e.value}"
    with pytest.raises(tiltrotor.ConfigError, match="the file does not exist"):
        tiltrotor.load_vehicle(tmp_path / "missing.yaml")


def test_vehicle_from_dict_equals_file(tmp_path):
    yaml = pytest.importorskip("yaml")
    d = yaml.safe_load(open(SPEC))
    v_dict, v_file = tiltrotor.load_vehicle(d), tiltrotor.load_vehicle(SPEC)
    x = [0, 0, -1, 1, 0.1, 0, 0.1, 0.05, 0.2, 0.01, 0.02, 0.03]
    u = [500, 520, 480, 0.1, -0.1]
    np.testing.assert_array_equal(tiltrotor.rhs(v_dict, x, u), tiltrotor.rhs(v_file, x, u))
    assert v_dict.name == v_file.name and v_dict.mass == v_file.mass
    # numpy values and nested lists are accepted.
    d["mass_kg"] = np.float64(d["mass_kg"])
    assert tiltrotor.load_vehicle(d).mass == v_file.mass
    d["mass_kg"] = -1.0
    with pytest.raises(tiltrotor.ConfigError, match=r"^<dict>:\d+:\d+: key 'mass_kg': value -1\.0"):
        tiltrotor.load_vehicle(d)
    d["mass_kg"] = 1.0
    d["masss"] = 2
    with pytest.raises(tiltrotor.ConfigError, match="unknown key 'masss'"):
        tiltrotor.load_vehicle(d)
    with pytest.raises(TypeError):
        tiltrotor.load_vehicle(42)


def test_scenario_from_dict():
    d = {"vehicle": TT1, "duration_s": 0.2, "initial_state": {"z": -5},
         "inputs": {"omega_l": {"type": "trim"}, "omega_r": {"type": "trim"}, "omega_b": {"type": "trim"},
                    "delta_l": {"type": "trim"}, "delta_r": {"type": "trim"}}}
    sc = tiltrotor.load_scenario(d)
    assert sc.duration == 0.2 and sc.vehicle.name == tiltrotor.load_vehicle(TT1).name
    r = tiltrotor.simulate(sc)
    # Started in the exact hover trim: it stays put (drift from the trim residual only).
    assert r.status == "completed"
    assert np.max(np.abs(r.x[:, :3] - [0, 0, -5])) < 1e-9
    sc2 = copy.copy(sc)
    sc2.duration = 0.1
    assert sc.duration == 0.2 and tiltrotor.simulate(sc2).t_final == pytest.approx(0.1)
    with pytest.raises(tiltrotor.ConfigError, match="duration_s"):
        tiltrotor.load_scenario({"vehicle": TT1, "duration_s": -1})


def test_parameter_error_and_components(tt1):
    v = copy.copy(tt1)
    v.set_component("rotor_gyroscopic", False)
    assert v.components["rotor_gyroscopic"] is False and tt1.components["rotor_gyroscopic"] is True
    with pytest.raises(tiltrotor.ParameterError, match="gyro"):
        v.set_component("gyro", True)


def test_zoh_matches_scipy(tt1):
    scipy_signal = pytest.importorskip("scipy.signal")
    A, B, C, D = tiltrotor.linearize(tt1)
    Ad, Bd = tiltrotor.zoh(A, B, 0.01)
    Ad2, Bd2, *_ = scipy_signal.cont2discrete((A, B, C, D), 0.01, method="zoh")
    # Two implementations of the same matrix exponential: agree to rounding.
    np.testing.assert_allclose(Ad, Ad2, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(Bd, Bd2, rtol=1e-12, atol=1e-14)


def test_lqr_and_dlqr_match_scipy_on_the_hover_model(tt1):
    # (K, S, E) like python-control: S from scipy's independent Riccati solvers, K = R^-1 B'S
    # (continuous) and (R + B'SB)^-1 B'SA (discrete); E = eig(A - BK). Tolerances: both solve
    # well-conditioned 12x12 Riccati equations to ~1e-12 relative; 1e-7 leaves room for scipy's
    # different algorithm.
    import scipy.linalg as sl
    A, B, _, _ = tiltrotor.linearize(tt1)
    Q = np.diag([1, 1, 4, 1, 1, 4, 30, 30, 8, 1, 1, 1.0])
    R = np.diag([4e-5, 4e-5, 4e-5, 15.0, 15.0])
    K, S, E = tiltrotor.lqr(A, B, Q, R)
    S_ref = sl.solve_continuous_are(A, B, Q, R)
    assert np.allclose(S, S_ref, rtol=1e-7, atol=1e-9 * np.abs(S_ref).max())
    assert np.allclose(K, np.linalg.solve(R, B.T @ S_ref), rtol=1e-7, atol=1e-9 * np.abs(K).max())
    assert np.allclose(np.sort_complex(E), np.sort_complex(np.linalg.eigvals(A - B @ K)), atol=1e-8)
    assert np.all(np.real(E) < 0)
    Ad, Bd = tiltrotor.zoh(A, B, 0.004)
    Kd, Sd, Ed = tiltrotor.dlqr(Ad, Bd, Q * 0.004, R * 0.004)
    Sd_ref = sl.solve_discrete_are(Ad, Bd, Q * 0.004, R * 0.004)
    assert np.allclose(Sd, Sd_ref, rtol=1e-7, atol=1e-9 * np.abs(Sd_ref).max())
    Rd = R * 0.004
    assert np.allclose(Kd, np.linalg.solve(Rd + Bd.T @ Sd_ref @ Bd, Bd.T @ Sd_ref @ Ad), rtol=1e-6,
                       atol=1e-9 * np.abs(Kd).max())
    assert np.all(np.abs(Ed) < 1)
    with pytest.raises(RuntimeError, match="not positive definite"):
        tiltrotor.lqr(A, B, Q, -R)


ROLL30 = str(SOURCE_DIR / "configs" / "scenarios" / "hover-recovery-roll30.yaml")
REF_POSITION = ["ref_x_N", "ref_y_N", "ref_z_N"]


def test_closed_loop_scenario_file_flies_like_the_cli(tmp_path):
    # hover-recovery-roll30: the LQR of configs/controllers/lqr.yaml rights the TT-1 from a 30° roll
    # at 30 m and holds the set point [0, 0, -30] (docs/CONTROL.md).
    sc = tiltrotor.load_scenario(ROLL30)
    assert sc.controller == "lqr"
    r = tiltrotor.simulate(sc)
    assert r.status == "completed"
    m = r.summary["metrics"]
    assert m["stable"] is True
    # The position error leaves the 0.1 m band while the roll is corrected and re-enters it within
    # a few seconds (2.7 s in docs/CONTROL.md's table); 5 s leaves half the 10 s run to stay inside.
    assert 0.5 < m["settle_time_s"] < 5.0
    # The max attitude is the initial roll, 30° (it only decreases).
    assert m["max_attitude_deg"] == pytest.approx(30.0, abs=1e-9)
    # State columns against the reference columns: the set point throughout, and the metrics are
    # the norms of their difference (final: the last sample; max: over all samples).
    ref = np.column_stack([r[c] for c in REF_POSITION])
    np.testing.assert_array_equal(ref, np.tile([0.0, 0.0, -30.0], (len(r), 1)))
    error = np.linalg.norm(r.x[:, :3] - ref, axis=1)
    assert error[-1] == pytest.approx(m["final_position_error_m"], rel=1e-12)
    assert error.max() == pytest.approx(m["max_position_error_m"], rel=1e-12)
    # Settled: well inside the settle band (0.1 m) at the end, level, at rest.
    assert error[-1] < 0.02
    assert np.abs(r.x[0, 6]) == pytest.approx(math.radians(30), abs=1e-12)
    assert np.abs(r.x[-1, 6:9]).max() < math.radians(0.5) and np.abs(r.x[-1, 3:6]).max() < 0.05
    # The same scenario through the CLI: the same controller, the same numbers, bit for bit.
    run_cli("simulate", ROLL30, "-o", tmp_path, "-q")
    np.testing.assert_array_equal(r.to_numpy(), np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1))
    assert json.loads((tmp_path / "summary.json").read_text())["metrics"] == m


def roll30_dict(controller):
    return {"vehicle": TT1, "duration_s": 10, "initial_state": {"z": -30, "phi_deg": 30},
            "control": {"controller": controller, "reference": {"type": "setpoint", "position_m": [0, 0, -30]}},
            "integrator": {"type": "rk4", "dt_s": 0.001}, "output": {"rate_hz": 100},
            "termination": {"ground_altitude_m": 0}}


def test_closed_loop_scenario_from_a_dict_with_an_inline_controller():
    # The scenario file's keys as a dict, with configs/controllers/lqr.yaml's content inline: the same run.
    same = tiltrotor.simulate(tiltrotor.load_scenario(roll30_dict({"type": "lqr", "rate_hz": 500})))
    np.testing.assert_array_equal(same.to_numpy(), tiltrotor.simulate(tiltrotor.load_scenario(ROLL30)).to_numpy())
    # Tighter attitude weights at a lower rate: a different controller that still recovers.
    tight = tiltrotor.load_scenario(
        roll30_dict({"type": "lqr", "rate_hz": 250, "options": {"max_attitude_error_deg": [5, 5, 20]}}))
    assert tight.controller == "inline"   # an inline controller has no file stem to be named after
    r = tiltrotor.simulate(tight)
    m = r.summary["metrics"]
    assert r.status == "completed" and m["stable"] is True
    assert 0.5 < m["settle_time_s"] < 5.0   # as for the file above
    assert not np.array_equal(r.x, same.x)
    error = np.linalg.norm(r.x[:, :3] - np.column_stack([r[c] for c in REF_POSITION]), axis=1)
    assert error[-1] == pytest.approx(m["final_position_error_m"], rel=1e-12) and error[-1] < 0.02


def test_bad_inline_controller_option_raises_config_error_at_its_key():
    d = roll30_dict({"type": "lqr", "rate_hz": 500, "options": {"max_attitude_eror_deg": [5, 5, 20]}})
    with pytest.raises(tiltrotor.ConfigError) as e:
        tiltrotor.load_scenario(d)
    key = "options.max_attitude_eror_deg"   # the key path within the controller's mapping
    assert e.value.file == "<dict>" and e.value.key == key
    assert re.match(rf"^<dict>:{e.value.line}:{e.value.column}: key '{key}': ", str(e.value)), str(e.value)
    assert "unknown option" in str(e.value) and "max_attitude_error_deg" in str(e.value)  # the valid keys
    # A value out of range is reported at its key (and element) too.
    d["control"]["controller"] = {"type": "lqr", "rate_hz": 500, "options": {"max_attitude_error_deg": [5, 5, -1]}}
    with pytest.raises(tiltrotor.ConfigError, match=r"^<dict>:\d+:\d+: key 'options\.max_attitude_error_deg\[2\]': .*value -1 is out of range"):
        tiltrotor.load_scenario(d)
