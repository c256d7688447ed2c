# SPDX-License-Identifier: GPL-3.0-or-later
# Pickling (issue 16): a Vehicle round-trips every field (its JSON is the provenance's), a Scenario
# reloads from its text with what Python changed kept, a Result keeps its table, summary and scalars;
# a multiprocessing pool flies scenarios in worker processes and returns the results equal to
# simulate() here.
import copy
import json
import multiprocessing
import pickle

import numpy as np
import pytest

import tiltrotor
from conftest import SOURCE_DIR, TT1

VTOL = str(SOURCE_DIR / "configs" / "vehicles" / "tt1-vtol.yaml")
SCENARIOS = SOURCE_DIR / "configs" / "scenarios"


def vehicle_json(v, path):
    """Every field, through a Result's summary provenance (independent of pickle's path)."""
    sc = tiltrotor.load_scenario({"vehicle": path, "duration_s": 0.01, "inputs": {"omega_l": 0}})
    sc.vehicle = v
    return tiltrotor.simulate(sc).summary["provenance"]["configuration"]["vehicle"]


@pytest.mark.parametrize("path", [TT1, VTOL])  # VTOL: wing, elevons, propellers, landing gear
def test_a_vehicle_round_trips_every_field(path):
    v = tiltrotor.load_vehicle(path)
    v.set_component("aero_drag", False)
    w = pickle.loads(pickle.dumps(v))
    assert vehicle_json(w, path) == vehicle_json(v, path)
    assert w.components == v.components and w.input_names == v.input_names
    np.testing.assert_array_equal(tiltrotor.trim(w).u, tiltrotor.trim(v).u)


def test_a_scenario_reloads_with_what_python_changed():
    sc = tiltrotor.load_scenario(SCENARIOS / "hover-recovery-roll30.yaml")
    sc.duration = 1.5
    sc.integrator = "heun"
    sc.initial_state = np.r_[0.5, 0, -30, np.zeros(9)]
    sc.name = "changed"
    back = pickle.loads(pickle.dumps(sc))
    assert (back.name, back.duration, back.integrator, back.controller) == ("changed", 1.5, "heun", "lqr")
    np.testing.assert_array_equal(back.initial_state, sc.initial_state)
    a, b = tiltrotor.simulate(sc), tiltrotor.simulate(back)
    np.testing.assert_array_equal(a.to_numpy(), b.to_numpy())
    d = tiltrotor.load_scenario({"vehicle": "configs/vehicles/tt1.yaml", "duration_s": 0.5, "inputs": {"omega_l": 900}},
                                base_dir=SOURCE_DIR)
    np.testing.assert_array_equal(tiltrotor.simulate(pickle.loads(pickle.dumps(d))).to_numpy(),
                                  tiltrotor.simulate(d).to_numpy())


def test_a_result_keeps_its_table_summary_and_scalars(tmp_path):
    r = tiltrotor.simulate(tiltrotor.load_scenario(SCENARIOS / "hover-recovery-yaw90.yaml"))
    back = pickle.loads(pickle.dumps(r))
    assert back.columns == r.columns and back.status == r.status and back.reason == r.reason
    np.testing.assert_array_equal(back.to_numpy(), r.to_numpy())
    np.testing.assert_array_equal(back.final_state, r.final_state)
    assert (back.t_final, back.steps, back.input_names, back.components) == (r.t_final, r.steps, r.input_names,
                                                                               r.components)
    assert back.summary == r.summary and back.summary["metrics"]["stable"]
    r.write(tmp_path / "a")
    back.write(tmp_path / "b")
    for f in ("trajectory.csv", "summary.json"):
        assert (tmp_path / "a" / f).read_text() == (tmp_path / "b" / f).read_text(), f
    assert copy.deepcopy(back).summary == r.summary


def fly(scenario):
    return tiltrotor.simulate(scenario)


def test_a_process_pool_flies_scenarios():
    scenarios = [tiltrotor.load_scenario(SCENARIOS / f"{n}.yaml") for n in ("hover-recovery-roll30", "position-step-10m")]
    for s in scenarios:
        s.duration = 2.0
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        results = pool.map(fly, scenarios)
    for s, r in zip(scenarios, results):
        np.testing.assert_array_equal(r.to_numpy(), tiltrotor.simulate(s).to_numpy())


def test_what_cannot_be_pickled_says_so():
    v = tiltrotor.Vehicle.__new__(tiltrotor.Vehicle)  # as pickle.loads does
    with pytest.raises(ValueError, match="not a vehicle's JSON.*key 'mass' not found"):
        v.__setstate__(json.dumps({"name": "x"}))
    built = tiltrotor.load_scenario({"vehicle": TT1, "duration_s": 1, "inputs": {"omega_l": 0}})
    r = tiltrotor.Env(built).result()
    assert pickle.loads(pickle.dumps(r)).status == r.status
