# SPDX-License-Identifier: GPL-3.0-or-later
# `tiltrotor schema`: the config files' JSON Schemas (docs/editors.md), checked with an independent
# validator (python3-jsonschema, draft 2020-12): they are valid schemas, every shipped config file
# validates, and they refuse what the loader refuses — every key of every shipped file, mistyped,
# fails the schema, and for the vehicle files and some scenarios the loader too.
import copy
import json
from pathlib import Path

import pytest
import yaml
from jsonschema import Draft202012Validator

from conftest import SOURCE_DIR, run_cli

CONFIGS = SOURCE_DIR / "configs"
KINDS = {"vehicle": "vehicles", "scenario": "scenarios", "controller": "controllers", "campaign": "campaigns"}


@pytest.fixture(scope="module")
def schemas(tmp_path_factory):
    out = tmp_path_factory.mktemp("schema")
    p = run_cli("schema", "--vehicles", CONFIGS / "vehicles", "-o", out)
    assert p.stdout.splitlines() == [f"wrote {out / k}.schema.json" for k in KINDS]
    return {k: json.loads((out / f"{k}.schema.json").read_text()) for k in KINDS}


def shipped(kind):
    """(path, kind) of every shipped file of a kind; a campaign's bases/ are scenarios."""
    files = sorted((CONFIGS / KINDS[kind]).rglob("*.yaml"))
    return [(f, "scenario" if f.parent.name == "bases" else kind) for f in files]


ALL_FILES = [fk for kind in KINDS for fk in shipped(kind)]


def errors(schema, doc):
    return list(Draft202012Validator(schema).iter_errors(doc))


def test_they_are_valid_draft_2020_12_schemas(schemas):
    for kind, s in schemas.items():
        Draft202012Validator.check_schema(s)
        assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
        assert s["title"] == f"tiltrotor {kind}"


def test_stdout_takes_one_kind_and_the_same_schema(schemas):
    assert json.loads(run_cli("schema", "vehicle", "--vehicles", CONFIGS / "vehicles").stdout) == schemas["vehicle"]
    p = run_cli("schema", check=False)
    assert p.returncode == 2 and "4 kinds to stdout; name one (vehicle, scenario, controller, campaign)" in p.stderr
    p = run_cli("schema", "vehicel", check=False)
    assert p.returncode == 2 and "vehicel" in p.stderr


@pytest.mark.parametrize("path,kind", ALL_FILES, ids=[str(f.relative_to(CONFIGS)) for f, _ in ALL_FILES])
def test_every_shipped_file_validates(schemas, path, kind):
    doc = yaml.safe_load(path.read_text())
    assert [e.message for e in errors(schemas[kind], doc)] == []


def keys(node, at=()):
    """Every mapping key of a YAML document as a path, except under a controller's `options:` (the
    schema lists what each type reads but leaves other names to the loader, docs/editors.md)."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield at + (k,)
            if k != "options":
                yield from keys(v, at + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from keys(v, at + (i,))


def mistyped(doc, path):
    """`doc` with the key at `path` renamed KEY_x (its value kept, in place)."""
    d = copy.deepcopy(doc)
    parent = d
    for p in path[:-1]:
        parent = parent[p]
    parent[f"{path[-1]}_x"] = parent.pop(path[-1])
    return d


@pytest.mark.parametrize("path,kind", ALL_FILES, ids=[str(f.relative_to(CONFIGS)) for f, _ in ALL_FILES])
def test_every_key_mistyped_fails_the_schema(schemas, path, kind):
    doc = yaml.safe_load(path.read_text())
    paths = list(keys(doc))
    assert len(paths) >= 3
    passed = [".".join(map(str, p)) for p in paths if not errors(schemas[kind], mistyped(doc, p))]
    assert passed == [], f"{path.name}: mistyped keys the schema accepts"


def refused(key):
    """The loader's message for a mistyped `key`: unknown, or (`type:`, read first) missing."""
    return f"unknown key '{key}_x'|required key '{key}' is missing"


def test_the_loader_refuses_the_same_mistyped_keys():
    # The loader is the reference the schema is generated from: each key mistyped fails both.
    import tiltrotor
    checked = 0
    for f in sorted((CONFIGS / "vehicles").glob("*.yaml")):
        doc = yaml.safe_load(f.read_text())
        tiltrotor.load_vehicle(doc)
        for p in keys(doc):
            with pytest.raises(tiltrotor.ConfigError, match=refused(p[-1])):
                tiltrotor.load_vehicle(mistyped(doc, p))
            checked += 1
    for name in ("tt1-open-loop", "hover-recovery-roll30", "figure8-3ms"):
        doc = yaml.safe_load((CONFIGS / "scenarios" / f"{name}.yaml").read_text())
        for p in keys(doc):
            with pytest.raises(tiltrotor.ConfigError, match=refused(p[-1])):
                tiltrotor.load_scenario(mistyped(doc, p), base_dir=str(CONFIGS / "scenarios"))
            checked += 1
    assert checked > 100


def test_choices_and_shapes_come_from_the_loader(schemas):
    scenario = yaml.safe_load((CONFIGS / "scenarios" / "figure8-3ms.yaml").read_text())
    assert not errors(schemas["scenario"], scenario)
    for change, why in [
        (lambda d: d["control"]["reference"].update(type="figure-8"), "an unknown reference type"),
        (lambda d: d.update(integrator={"type": "euler"}), "an unknown integrator"),
        (lambda d: d.update(initial_state=[0, 0, -1]), "a list for a mapping"),
        (lambda d: d["control"].pop("reference"), "a required key missing"),
        (lambda d: d.update(wind={"constant_m_s": [1, 2]}), "two numbers for a vector"),
        (lambda d: d.update(wind={"turbulence": {"intensity": "strong"}}), "an unknown intensity"),
        (lambda d: d.update(wind={"turbulence": {"w20_m_s": "moderate"}}), "a word for the wind at 20 ft"),
    ]:
        d = copy.deepcopy(scenario)
        change(d)
        assert errors(schemas["scenario"], d), why
    vehicle = yaml.safe_load((CONFIGS / "vehicles" / "tt1.yaml").read_text())
    vehicle["rotors"]["left"]["spin"] = "up"
    assert errors(schemas["vehicle"], vehicle)
    campaign = yaml.safe_load((CONFIGS / "campaigns" / "lqr-hover-robustness.yaml").read_text())
    campaign["parameters"]["vehicle.mass_scal"] = 1.0
    assert errors(schemas["campaign"], campaign)
    campaign = yaml.safe_load((CONFIGS / "campaigns" / "lqr-hover-robustness.yaml").read_text())
    campaign["metrics"].append("settle_tme_s")
    assert errors(schemas["campaign"], campaign)
    # A mission leg's key: any leg type's numeric key after an index (the loader checks the leg's type).
    campaign = yaml.safe_load((CONFIGS / "campaigns" / "vtol-mission-plan.yaml").read_text())
    assert not errors(schemas["campaign"], campaign)
    for bad in ["control.reference.legs[4].decel_m_s", "control.reference.legs[x].decel_m_s2",
                "control.reference.legs.4.decel_m_s2", "control.reference.legs[4].waypoints_m"]:
        c = copy.deepcopy(campaign)
        c["parameters"][bad] = 1.0
        assert errors(schemas["campaign"], c), bad


def test_controller_options_list_what_each_type_reads_with_its_default(schemas, tmp_path):
    variants = {c["if"]["properties"]["type"]["const"]: c["then"] for c in schemas["controller"]["allOf"]}
    assert set(variants) == set(schemas["controller"]["properties"]["type"]["enum"])
    assert {"pid", "lqr", "lqi", "dlqr", "place", "lqr-scheduled", "ndi", "smc", "px4-style"} <= set(variants)
    # configs/controllers/lqr.yaml gives no option: on tt1 it ran with the defaults the schema lists, all
    # but the one it reads only for a vehicle with elevons (the schema's come from tt1-vtol's design too).
    opts = {k: v["default"] for k, v in variants["lqr"]["properties"]["options"]["properties"].items()}
    run_cli("simulate", CONFIGS / "scenarios" / "hover-recovery-roll30.yaml", "-q", "--duration", 0.01, "-o", tmp_path)
    summary = json.loads((tmp_path / "summary.json").read_text())
    ran = summary["provenance"]["configuration"]["control"]["controller"]["options"]
    assert len(ran) >= 5 and ran == {k: opts[k] for k in ran}
    assert set(opts) - set(ran) == {"max_elevon_change_deg"}
    # px4-style flies only a vehicle with a wing: its options come from the design for tt1-vtol.
    assert variants["px4-style"]["properties"]["options"]["properties"]["vt_f_trans_dur_s"]["default"] > 0
