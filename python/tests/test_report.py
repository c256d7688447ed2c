# SPDX-License-Identifier: GPL-3.0-or-later
# `tiltrotor report DIR`: one self-contained HTML file; the data it embeds; bad input; and the page itself
# opened from file:// in real headless Chromium (Debian's /usr/bin/chromium via playwright-core from
# build/web/node_modules, web/test/check_report.mjs): no errors, every plot drawn, a non-blank WebGL
# scene, and a replay that advances.
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import CLI, SOURCE_DIR, SPEC, TT1, run_cli

SCENARIO = SOURCE_DIR / "configs" / "scenarios" / "position-step-10m.yaml"  # closed loop (LQR), 100 Hz log
DURATION_S = 4
SAMPLES = 401  # 4 s at 100 Hz, both ends
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
WEB_BUILD = Path(CLI).resolve().parents[1] / "web"  # build/web: the bundle and npm ci's node_modules
# North, east, altitude, velocity, attitude, rates, rotor speeds, tilts, Mx, My, Mz; a closed-loop run
# also the position error.
PLOT_IDS_OPEN = ["north", "east", "altitude", "velocity", "attitude", "rates", "rotor_speeds", "tilts",
                 "moment_x", "moment_y", "moment_z"]
PLOT_IDS = PLOT_IDS_OPEN[:3] + ["position_error"] + PLOT_IDS_OPEN[3:]
PLOTS = len(PLOT_IDS)


def run_data(html):
    m = re.search(r'<script type="application/json" id="run-data">(.*?)</script>', html, re.S)
    assert m, "no run data in the page"
    return json.loads(m.group(1))


def csv_columns(path):
    lines = path.read_text().splitlines()
    names = lines[0].split(",")
    rows = [[float(v) for v in line.split(",")] for line in lines[1:] if line]
    return {n: [r[i] for r in rows] for i, n in enumerate(names)}


def open_in_chromium(html, out_dir, **env):
    """check_report.mjs on `html` in headless Chromium (skips without it): its JSON, after checking that
    it ran and the page had no errors. `env`: HOVER=..., REPORT_HASH=..."""
    if not os.access(CHROMIUM, os.X_OK):
        pytest.skip(f"no Chromium at {CHROMIUM} (scripts/setup.sh installs Debian's chromium)")
    node_modules = WEB_BUILD / "node_modules"
    assert (node_modules / "playwright-core").is_dir(), f"{node_modules}: npm ci did not install playwright-core"
    p = subprocess.run(["node", str(SOURCE_DIR / "web" / "test" / "check_report.mjs"), str(html), str(out_dir)],
                       capture_output=True, text=True, timeout=300,
                       env={**os.environ, "NODE_PATH": str(node_modules), "CHROMIUM": CHROMIUM, **env})
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert r["pageErrors"] == [] and r["consoleErrors"] == [], r
    return r


def simulate_and_report(scenario, d):
    """`tiltrotor simulate` then `tiltrotor report` into d (skips if the CLI has no report)."""
    run_cli("simulate", scenario, "-o", d, "-q")
    p = run_cli("report", d, "-q", check=False)
    if p.returncode != 0 and "built without the report" in p.stderr:
        pytest.skip("this tiltrotor was built with TILTROTOR_BUILD_REPORT=OFF")
    assert p.returncode == 0, p.stderr
    return d


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("report") / "step"
    run_cli("simulate", SCENARIO, "--duration", DURATION_S, "-o", d, "-q")
    p = run_cli("report", d, "-q", check=False)
    if p.returncode != 0 and "built without the report" in p.stderr:
        pytest.skip("this tiltrotor was built with TILTROTOR_BUILD_REPORT=OFF")
    assert p.returncode == 0, p.stderr
    return d


def test_report_is_one_self_contained_file(run):
    p = run_cli("report", run)
    out = run / "report.html"
    size = out.stat().st_size
    assert p.stdout.startswith(f"wrote {out} (") and f"; {SAMPLES} of {SAMPLES} samples)" in p.stdout, p.stdout
    # The bundle (three.js + uPlot) is ~650 kB; 401 samples of ~50 columns add a few hundred kB.
    assert 600_000 < size < 2_000_000, size
    html = out.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>") and html.rstrip().endswith("</html>")
    # Nothing is loaded from elsewhere: no external script, stylesheet, image or frame, no <link> at all.
    assert not re.search(r"<(script|img|iframe|link|source)\b[^>]*\b(src|href)\s*=", html, re.I)
    assert "<link" not in html.lower()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html, re.I)
    assert not re.search(r"@import|url\(\s*['\"]?https?:", html, re.I)
    # The libraries' licence comments are kept (three.js and uPlot are MIT).
    assert "Three.js Authors" in html and "SPDX-License-Identifier: MIT" in html
    assert "uPlot" in html and "MIT License" in html
    assert html.count("</script>") == 3  # bootstrap, run data, bundle: nothing ends an element early
    assert not [f for f in run.iterdir() if f.name.startswith(".")]  # no temporary left behind


def test_report_embeds_the_run(run):
    data = run_data((run / "report.html").read_text(encoding="utf-8"))
    summary = json.loads((run / "summary.json").read_text())
    assert data["meta"]["scenario"] == "position-step-10m"
    assert data["meta"]["controller"] == summary["controller"] == "lqr"
    assert data["meta"]["samples"] == SAMPLES
    assert data["metrics"] == summary["metrics"]
    # The vehicle layout comes from summary.json, which `simulate` writes from TT-1 (configs/vehicles/tt1.yaml).
    g = data["geometry"]
    assert g["source"] == "summary.json"
    assert [r["name"] for r in g["rotors"]] == ["left", "right", "back"]
    assert g["rotors"][0]["position_m"] == [0.12, -0.2, 0.0] and g["rotors"][0]["spin"] == "cw"
    assert g["rotors"][2]["position_m"] == [-0.24, 0.0, 0.0] and g["rotors"][2]["spin"] == "ccw"
    cols = data["columns"]
    csv = csv_columns(run / "trajectory.csv")
    for name in ("t", "x", "z", "phi", "omega_l", "cmd_delta_r", "ref_x_N", "rotor_thrust_My_B"):
        assert name in cols, name
    for name in ("qw", "wind_x_N", "rotor_thrust_Fz_B"):  # not shown by the page
        assert name not in cols, name
    assert len(cols["t"]) == SAMPLES
    # Values at 6 significant digits: relative error <= 5e-6, plus a tiny absolute floor for values near 0.
    for name in ("x", "theta", "omega_b", "delta_l"):
        for a, b in zip(cols[name], csv[name]):
            assert abs(a - b) <= 5e-6 * abs(b) + 1e-12, name
    # A constant column is stored once (the setpoint reference: 10 m north).
    assert cols["ref_x_N"] == 10
    # The position error, computed by the report from the CSV: p − p_ref per axis and its distance.
    for axis in "xyz":
        for a, p, r in zip(cols[f"pos_err_{axis}_N"], csv[axis], csv[f"ref_{axis}_N"]):
            assert abs(a - (p - r)) <= 5e-6 * abs(p - r) + 1e-12, axis
    distance = [math.dist((x, y, z), (rx, ry, rz)) for x, y, z, rx, ry, rz in
                zip(csv["x"], csv["y"], csv["z"], csv["ref_x_N"], csv["ref_y_N"], csv["ref_z_N"])]
    assert cols["pos_err_m"] == pytest.approx(distance, rel=5e-6)
    # The largest is the one the flight metrics report (computed by the simulator, not the page).
    assert max(cols["pos_err_m"]) == pytest.approx(summary["metrics"]["max_position_error_m"], rel=5e-6)
    # The actuator limits the plots draw: the vehicle the run flew, as summary.json's provenance records it
    # (TT-1, configs/vehicles/tt1.yaml: 0..1171 rad/s, tilt −10°..100°), in SI.
    import yaml

    tt1 = yaml.safe_load(Path(TT1).read_text())
    limits = data["limits"]
    assert limits["source"] == "summary.json"
    assert limits["channels"] == pytest.approx({
        **{f"omega_{n[0]}": [tt1["rotors"][n]["omega_min_rad_s"], tt1["rotors"][n]["omega_max_rad_s"]]
           for n in ("left", "right", "back")},
        **{f"delta_{s}": [math.radians(tt1["tilt"]["min_deg"]), math.radians(tt1["tilt"]["max_deg"])] for s in "lr"}},
        rel=1e-12)


def shown_columns(cols):
    """The non-constant columns of the page but the time."""
    return [n for n, v in cols.items() if isinstance(v, list) and n != "t"]


def test_max_points_keeps_every_buckets_extremes(run, tmp_path):
    out = tmp_path / "small.html"
    p = run_cli("report", run, "-o", out, "--max-points", 50)
    data = run_data(out.read_text(encoding="utf-8"))
    cols, decimation = data["columns"], data["meta"]["decimation"]
    t = cols["t"]
    assert f"{len(t)} of {SAMPLES} samples, --max-points 50: each column's min and max in {decimation['buckets']} time " \
           "bucket" in p.stdout, p.stdout
    csv = csv_columns(run / "trajectory.csv")
    # A subset of the rows, in time order, with the first and the last sample, at most 50.
    assert 2 < len(t) <= 50 and decimation == {"max_points": 50, "buckets": decimation["buckets"]}
    assert t[0] == 0 and t[-1] == DURATION_S and all(a < b for a, b in zip(t, t[1:]))
    rows = [csv["t"].index(x) for x in t]
    for axis in "xyz":  # (the position error the report derives, from every row)
        csv[f"pos_err_{axis}_N"] = [p - r for p, r in zip(csv[axis], csv[f"ref_{axis}_N"])]
    csv["pos_err_m"] = [math.hypot(*e) for e in zip(*(csv[f"pos_err_{axis}_N"] for axis in "xyz"))]
    # Each bucket (equal runs of rows) keeps its first and last row and every column's least and greatest
    # value in it.
    n, buckets = SAMPLES, decimation["buckets"]
    for b in range(buckets):
        lo, hi = b * n // buckets, (b + 1) * n // buckets
        kept = [k for k, r in enumerate(rows) if lo <= r < hi]
        assert rows[kept[0]] == lo and rows[kept[-1]] == hi - 1
        for name in shown_columns(cols):
            values = [cols[name][k] for k in kept]
            assert min(values) == pytest.approx(min(csv[name][lo:hi]), rel=5e-6, abs=1e-12), (b, name)
            assert max(values) == pytest.approx(max(csv[name][lo:hi]), rel=5e-6, abs=1e-12), (b, name)
    assert run_cli("report", run, "--max-points", 1, check=False).returncode == 2
    # Fewer than one bucket's first, last, minima and maxima: refused, with the number it would need.
    p = run_cli("report", run, "-o", tmp_path / "tiny.html", "--max-points", 5, check=False)
    assert p.returncode == 2 and "--max-points 5 is too few for this run" in p.stderr, p.stderr
    assert not (tmp_path / "tiny.html").exists()


def test_a_one_sample_spike_survives_decimation(run, tmp_path):
    """A long run's single-sample spike (a rotor speed glitch, a position jump) is in the page however few
    samples it keeps: an evenly spread subset would step over it."""
    lines = (run / "trajectory.csv").read_text().splitlines()
    names = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    # The run repeated 25 times end to end (10025 rows, t continuing), with one spike in omega_b at row 7321.
    long_rows = []
    for k in range(25):
        for r in rows:
            long_rows.append([repr(float(r[0]) + k * (DURATION_S + 0.01))] + r[1:])
    spike_row, spike = 7321, 1150.0
    col = names.index("omega_b")
    assert float(long_rows[spike_row][col]) < 1100  # a spike above everything else in the column
    long_rows[spike_row][col] = repr(spike)
    d = tmp_path / "long"
    d.mkdir()
    (d / "trajectory.csv").write_text("\n".join([lines[0]] + [",".join(r) for r in long_rows]) + "\n")
    (d / "summary.json").write_text((run / "summary.json").read_text())
    run_cli("report", d, "--max-points", 500, "-q")
    cols = run_data((d / "report.html").read_text(encoding="utf-8"))["columns"]
    t = cols["t"]
    n = len(long_rows)
    assert len(t) <= 500
    spike_t = float(long_rows[spike_row][0])
    assert max(cols["omega_b"]) == spike and t[cols["omega_b"].index(spike)] == pytest.approx(spike_t, abs=1e-6)
    assert spike_row not in {round(k * (n - 1) / (len(t) - 1)) for k in range(len(t))}  # (even spread: lost)


def test_vehicle_option_and_missing_geometry(run, tmp_path):
    out = tmp_path / "spec.html"
    run_cli("report", run, "-o", out, "--vehicle", SPEC, "-q")
    g = run_data(out.read_text(encoding="utf-8"))["geometry"]
    assert g["source"] == f"--vehicle {SPEC}"
    import yaml  # the spec vehicle's own hub positions

    spec = yaml.safe_load(Path(SPEC).read_text())
    assert g["rotors"][1]["position_m"] == pytest.approx(spec["rotors"]["right"]["position_m"])
    # A run directory without geometry in summary.json: the page draws its default layout (geometry null).
    d = tmp_path / "old"
    d.mkdir()
    (d / "trajectory.csv").write_text((run / "trajectory.csv").read_text())
    summary = json.loads((run / "summary.json").read_text())
    del summary["geometry"]
    (d / "summary.json").write_text(json.dumps(summary))
    run_cli("report", d, "-q")
    assert run_data((d / "report.html").read_text(encoding="utf-8"))["geometry"] is None


def test_python_written_run_records_what_the_cli_does(run, tmp_path):
    # Result.write from Python: the same trajectory and the same scenario description (names,
    # geometry, integrator) in summary.json as `tiltrotor simulate`, so the report draws the vehicle.
    import tiltrotor

    sc = tiltrotor.load_scenario(str(SCENARIO))
    sc.duration = DURATION_S
    d = tmp_path / "py"
    tiltrotor.simulate(sc).write(str(d), {"note": "from python"})
    cli, py = (json.loads((x / "summary.json").read_text()) for x in (run, d))
    for key in ("scenario", "vehicle", "geometry", "integrator", "metrics"):
        assert py[key] == cli[key], key
    assert py["note"] == "from python"
    # Provenance: this interpreter's command line; the same build, configuration and files as the CLI's.
    pp, cp = py["provenance"], cli["provenance"]
    assert pp["command_line"][0] == sys.executable and pp["command_line"][1:] == sys.argv
    assert pp["tiltrotor"] == cp["tiltrotor"] and pp["tiltrotor"]["version"] == tiltrotor.__version__
    assert pp["configuration"] == cp["configuration"]
    assert (d / "trajectory.csv").read_text() == (run / "trajectory.csv").read_text()
    run_cli("report", d, "-q")
    g = run_data((d / "report.html").read_text(encoding="utf-8"))["geometry"]
    assert g["source"] == "summary.json" and g["rotors"] == cli["geometry"]["rotors"]


def test_bad_input(run, tmp_path):
    p = run_cli("report", tmp_path / "nope", check=False)
    assert p.returncode == 2 and "is not a directory" in p.stderr and "nope" in p.stderr
    p = run_cli("report", tmp_path, check=False)
    assert p.returncode == 2 and "has no trajectory.csv" in p.stderr
    (tmp_path / "trajectory.csv").write_text("t,a,b\n0,1,2\n")
    p = run_cli("report", tmp_path, check=False)
    assert p.returncode == 2 and "missing column(s) x, y, z" in p.stderr
    header = (run / "trajectory.csv").read_text().splitlines()[0]
    n = len(header.split(","))
    (tmp_path / "trajectory.csv").write_text(header + "\n" + ",".join(["0"] * (n - 1)) + ",oops\n")
    p = run_cli("report", tmp_path, check=False)
    assert p.returncode == 2 and "trajectory.csv:2: value" in p.stderr and "'oops' is not a number" in p.stderr
    assert not (tmp_path / "report.html").exists()  # nothing written for bad input
    p = run_cli("report", run, "-o", tmp_path / "no" / "such" / "dir.html", check=False)
    assert p.returncode == 2 and "does not exist" in p.stderr


def test_failed_report_leaves_the_old_file(run, tmp_path):
    d = tmp_path / "copy"
    d.mkdir()
    for f in ("trajectory.csv", "summary.json"):
        (d / f).write_text((run / f).read_text())
    run_cli("report", d, "-q")
    before = (d / "report.html").read_bytes()
    (d / "summary.json").write_text("{ not json")
    p = run_cli("report", d, check=False)
    assert p.returncode == 2 and "summary.json: not valid JSON" in p.stderr
    assert (d / "report.html").read_bytes() == before
    assert sorted(f.name for f in d.iterdir()) == ["report.html", "summary.json", "trajectory.csv"]


def assert_demand_under_actual(demand, actual):
    """A reference or command series as the page draws it, against its actual value's: under it (the
    caller gives them in drawing order), at least three times as wide, and the actual's colour at 30 %."""
    assert demand["width"] >= 3 * actual["width"] and not demand["dash"] and not actual["dash"], (demand, actual)
    hexcolor = actual["stroke"].lstrip("#")
    rgb = ", ".join(str(int(hexcolor[i:i + 2], 16)) for i in (0, 2, 4))
    assert demand["stroke"] == f"rgba({rgb}, 0.3)", (demand, actual)


def test_page_in_headless_chromium(run, tmp_path):
    r = open_in_chromium(run / "report.html", tmp_path, HOVER="altitude@0.25")
    assert r["externalRequests"] == []  # opened from file:// and asked for nothing else
    first, second = r["first"], r["second"]
    assert first["status"] == "ok", first
    assert first["errors"] == "0" and first["errorList"] == []
    assert int(first["plots"]) == PLOTS and first["plotsInDom"] == PLOTS
    assert [p["id"] for p in r["plotList"]] == PLOT_IDS
    assert r["title"] == "position-step-10m – tiltrotor report"
    plots = {p["id"]: p for p in r["plotList"]}
    # North, east and altitude on charts of their own, each the reference under the flown value: drawn
    # first (uPlot draws in order), wider, and lighter (the same hue at 30 %).
    for pid, label in (("north", "north x"), ("east", "east y"), ("altitude", "altitude −z")):
        ref, flown = plots[pid]["series"]
        assert (ref["label"], flown["label"]) == (f"reference {label}", label)
        assert_demand_under_actual(ref, flown)
    assert plots["altitude"]["series"][0]["min"] == 30  # altitude up: 30 m (z = −30)
    # The position error: its distance reaches the flight metrics' max position error (the 10 m step).
    summary = json.loads((run / "summary.json").read_text())
    err = {s["label"]: s for s in plots["position_error"]["series"]}
    assert err["|p − p_ref|"]["max"] == pytest.approx(summary["metrics"]["max_position_error_m"], rel=1e-5)
    assert err["x − x_ref"]["min"] == pytest.approx(-10, abs=1e-6)
    # Rotor speeds: TT-1's limits (configs/vehicles/tt1.yaml) first, then the commands, then the actual speeds.
    series = plots["rotor_speeds"]["series"]
    assert [s["label"] for s in series] == ["limit min 0", "limit max 1171", "ω left commanded", "ω right commanded",
                                            "ω back commanded", "ω left", "ω right", "ω back"]
    assert (series[0]["min"], series[1]["max"]) == (0, 1171)
    assert all(s["dash"] and s["width"] <= 1 for s in series[:2])  # thin, dashed
    for cmd, actual in zip(series[2:5], series[5:]):
        assert_demand_under_actual(cmd, actual)
    tilts = plots["tilts"]["series"]
    assert [s["label"] for s in tilts[:2]] == ["limit min -10", "limit max 100"]
    # The first WebGL frame read back with gl.readPixels: sky, grid, path and vehicle give many colours.
    assert first["webgl"] == "rendered"
    assert int(first["webglColors"]) >= 20 and float(first["webglStddev"]) > 2, first
    # #autoplay: the replay runs at 1×; the two reads are ≥ 1.5 s of wall time apart (more on a loaded
    # machine: the plots are read between them). Headless frames may be throttled, so only ask for
    # 0.3 s of progress, and no more than the wall time from before the first read to after the second
    # (plus a frame's rounding).
    assert second["replayPlaying"] == "true"
    wall_s = (r["secondAtMs"] - r["firstAtMs"]) / 1000
    assert 0.3 < float(second["replayTime"]) - float(first["replayTime"]) <= wall_s + 0.05, (first, second, wall_s)
    # Pause stops the replay; the slider at 500/1000 is the middle of the run exactly.
    assert r["afterPause"]["replayPlaying"] == "false"
    assert float(r["afterScrub"]["replayTime"]) == pytest.approx(DURATION_S / 2, abs=1e-3)
    # Hovering the north position plot at 1/4 of its width shows the values there in its legend: t ≈ 1 s
    # (± a few pixels), the 10 m setpoint and north x between 0 and it; the altitude plot: 30 m.
    legend = r["hoverLegend"]
    assert abs(float(legend[0]) - DURATION_S / 4) < 0.05, legend
    assert float(legend[1]) == 10 and 0 < float(legend[2]) < 10, legend
    t, ref, altitude = (float(v) for v in r["hover"]["altitude"])
    assert abs(t - DURATION_S / 4) < 0.05 and ref == 30 and abs(altitude - 30) < 0.5, r["hover"]
    # Screenshot of the canvas alone: not blank (a blank canvas has one colour, stddev 0).
    from PIL import Image, ImageStat

    img = Image.open(tmp_path / "scene.png").convert("RGB")
    assert img.width > 400 and img.height > 300
    assert len(img.getcolors(maxcolors=1 << 20) or []) > 100
    assert max(ImageStat.Stat(img).stddev) > 5
    page = Image.open(tmp_path / "page.png")
    assert page.height > 1500  # header, summary, replay and nine plots


# --- A seven-input, winged run (VTOL_SPEC): elevons, air data and the wing in the 3D replay ------------
VTOL = SOURCE_DIR / "configs" / "vehicles" / "tt1-vtol.yaml"
VTOL_DURATION_S = 4  # (longer than the replay plays in check_report.mjs before it pauses and scrubs)
DOUBLET_DEG = 6  # aileron doublet on top of the trim: η_l = trim ± 6°, η_r = trim ∓ 6°
PLOTS_VTOL = len(PLOT_IDS_OPEN) + 2  # an open-loop run (no position error), with the elevons and the air data
VTOL_WIND = (-3.0, 2.0, 0.5)  # NED [m/s]: the air data are not the body velocity


@pytest.fixture(scope="module")
def vtol(tmp_path_factory):
    """tt1-vtol from its 16 m/s airplane trim (from `tiltrotor trim`) into a wind, with an aileron doublet, 4 s; the report
    with the vehicle's geometry (--vehicle, which records the wing) and the one from summary.json alone."""
    root = tmp_path_factory.mktemp("vtol")
    trim = json.loads(run_cli("trim", "--vehicle", VTOL, "--mode", "airplane", "--airspeed", 16,
                              "--position=0,0,-50").stdout)
    u = dict(zip(trim["input_names"], trim["input"]))
    x = dict(zip(["x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r"], trim["state"]))
    def elevon(name, sign):  # the trim (in degrees, the channel's unit) plus the doublet, at its peak mid-run
        a, m = sign * DOUBLET_DEG, VTOL_DURATION_S / 2
        times = ", ".join(f"{m + dt:g}" for dt in (-0.5, -0.45, 0.1, 0.2, 0.6, 0.65))
        table = f"{{type: table, t_s: [{times}], value: [0, {a}, {a}, {-a}, {-a}, 0]}}"
        return f"[{math.degrees(u[name])!r}, {table}]"

    scenario = root / "doublet.yaml"
    scenario.write_text(f"""name: vtol-aileron-doublet
vehicle: {VTOL}
duration_s: {VTOL_DURATION_S}
initial_state: {{{', '.join(f'{k}: {v!r}' for k, v in x.items())}}}
initial_actuators: commanded
wind: {{constant_m_s: [{", ".join(map(repr, VTOL_WIND))}]}}
inputs:
  omega_l: {u['omega_l']!r}
  omega_r: {u['omega_r']!r}
  omega_b: {u['omega_b']!r}
  delta_l: {u['delta_l']!r}
  delta_r: {u['delta_r']!r}
  eta_l_deg: {elevon("eta_l", 1)}
  eta_r_deg: {elevon("eta_r", -1)}
output: {{rate_hz: 100}}
""")
    d = root / "run"
    run_cli("simulate", scenario, "-o", d, "-q")
    p = run_cli("report", d, "--vehicle", VTOL, "-q", check=False)
    if p.returncode != 0 and "built without the report" in p.stderr:
        pytest.skip("this tiltrotor was built with TILTROTOR_BUILD_REPORT=OFF")
    assert p.returncode == 0, p.stderr
    run_cli("report", d, "-o", root / "plain.html", "-q")
    return d, root / "plain.html"


def test_seven_input_report_data(vtol):
    import yaml

    d, plain = vtol
    data = run_data((d / "report.html").read_text(encoding="utf-8"))
    cols, csv = data["columns"], csv_columns(d / "trajectory.csv")
    for name in ("eta_l", "eta_r", "cmd_eta_l", "cmd_eta_r", "wing_Mx_B", "wind_x_N", "wind_y_N", "wind_z_N"):
        assert name in cols, name
    for a, b in zip(cols["eta_l"], csv["eta_l"]):
        assert abs(a - b) <= 5e-6 * abs(b) + 1e-12
    assert max(csv["cmd_eta_l"]) - min(csv["cmd_eta_l"]) == pytest.approx(math.radians(2 * DOUBLET_DEG), rel=1e-9)
    # --vehicle: the wing and elevons of the vehicle file, for the 3D model.
    v = yaml.safe_load(VTOL.read_text())
    g = data["geometry"]
    assert g["wing"]["span_m"] == v["wing"]["span_m"] and g["wing"]["area_m2"] == v["wing"]["area_m2"]
    assert g["wing"]["chord_m"] == pytest.approx(v["wing"]["area_m2"] / v["wing"]["span_m"], rel=1e-15)
    assert g["elevons"]["max_deg"] == pytest.approx(v["elevons"]["max_deg"], rel=1e-12)
    # Without --vehicle the page has what summary.json records (the wing once `simulate` writes it).
    summary = json.loads((d / "summary.json").read_text())
    g = run_data(plain.read_text(encoding="utf-8"))["geometry"]
    assert g["source"] == "summary.json" and ("wing" in g) == ("wing" in summary["geometry"])


def test_five_input_report_keeps_its_columns(run):
    # No wing: the wind stays out of the page and no elevon or air-data column appears.
    cols = run_data((run / "report.html").read_text(encoding="utf-8"))["columns"]
    assert not [n for n in cols if n.startswith(("wind_", "eta_", "cmd_eta_", "air_"))]


def test_seven_input_page_in_chromium(vtol, tmp_path):
    d, _ = vtol
    r = open_in_chromium(d / "report.html", tmp_path, HOVER="air_data@0.6")
    assert r["externalRequests"] == [], r
    first = r["first"]
    assert first["status"] == "ok" and first["errors"] == "0", first
    assert int(first["plots"]) == PLOTS_VTOL and first["plotsInDom"] == PLOTS_VTOL
    plots = {x["id"]: x["labels"] for x in r["plotList"]}
    assert "position_error" not in plots  # open loop: no reference, no error
    # The elevons: ±30° (configs/vehicles/tt1-vtol.yaml), then the commands, then the deflections.
    assert plots["elevons"] == ["t [s]", "limit min -30", "limit max 30", "η left commanded", "η right commanded",
                                "η left", "η right"]
    elevons = next(p["series"] for p in r["plotList"] if p["id"] == "elevons")
    assert (elevons[0]["min"], elevons[1]["max"]) == pytest.approx((-30, 30), rel=1e-12)
    for cmd, actual in zip(elevons[2:4], elevons[4:]):
        assert_demand_under_actual(cmd, actual)
    assert plots["air_data"] == ["t [s]", "V_a [m/s]", "α [deg]", "β [deg]"]
    assert "wing" in plots["moment_x"]
    # The wing is drawn, and its elevons show the run's deflection: after the scrub to the middle of the
    # run (t = 2 s, a logged sample, in the doublet) the hinges' angles are η_l, η_r there.
    assert first["wing"] == "drawn" and "Wing of span 0.76 m" in r["replayNote"], r["replayNote"]
    scrub = r["afterScrub"]
    assert float(scrub["replayTime"]) == pytest.approx(VTOL_DURATION_S / 2, abs=1e-3)
    csv = csv_columns(d / "trajectory.csv")
    k = csv["t"].index(min(csv["t"], key=lambda t: abs(t - VTOL_DURATION_S / 2)))
    shown = [float(a) for a in scrub["elevonsDeg"].split(",")]
    assert shown == pytest.approx([math.degrees(csv["eta_l"][k]), math.degrees(csv["eta_r"][k])], abs=2e-4)
    assert abs(shown[0] - shown[1]) > DOUBLET_DEG  # mid-doublet: the two elevons deflect apart
    # Drawn with the model's sign: trailing edge down (body +z) for η > 0, up for η < 0.
    drop = [float(z) for z in scrub["elevonsTeDrop"].split(",")]
    assert [math.copysign(1, z) for z in drop] == [math.copysign(1, a) for a in shown], (drop, shown)
    assert first["webgl"] == "rendered" and int(first["webglColors"]) >= 20
    # The air data the page computes (from u v w, φ θ ψ and the wind) are those of VTOL_SPEC §2, here
    # recomputed from the CSV's quaternion at the hovered sample (the legend shows 4 significant digits).
    t, V_a, alpha, beta = (float(v) for v in r["hover"]["air_data"])
    k = min(range(len(csv["t"])), key=lambda i: abs(csv["t"][i] - t))
    assert abs(csv["t"][k] - t) < 1e-3 and 1.5 < t < 3.5, t  # a sample during the doublet's response
    qw, qx, qy, qz = (csv[n][k] for n in ("qw", "qx", "qy", "qz"))
    R = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy)],
         [2 * (qx * qy + qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qw * qx)],
         [2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy)]]
    wind = [csv[f"wind_{a}_N"][k] for a in "xyz"]
    assert wind == list(VTOL_WIND)
    ua, va, wa = (csv[n][k] - sum(R[j][i] * wind[j] for j in range(3)) for i, n in enumerate("uvw"))
    assert V_a == pytest.approx(math.sqrt(ua * ua + va * va + wa * wa), rel=1e-3)
    assert alpha == pytest.approx(math.degrees(math.atan2(wa, ua)), rel=1e-3)
    assert beta == pytest.approx(math.degrees(math.atan2(va, math.hypot(ua, wa))), rel=2e-3, abs=1e-3)


def test_mission_page_has_the_leg_timeline(tmp_path):
    """The VTOL mission's report: summary.json's mission in the page, its legs on a timeline under the
    plots at their times (CSS left/width as shares of the run), the mission section in the summary."""
    d = simulate_and_report(SOURCE_DIR / "configs" / "scenarios" / "vtol-mission.yaml", tmp_path / "mission")
    data = run_data((d / "report.html").read_text(encoding="utf-8"))
    summary = json.loads((d / "summary.json").read_text())
    assert data["mission"] == summary["mission"]
    r = open_in_chromium(d / "report.html", tmp_path)
    assert r["first"]["status"] == "ok" and r["first"]["missionLegs"] == "6", r["first"]
    legs = summary["mission"]["legs"]
    assert [x["leg"] for x in r["timeline"]] == [l["type"] for l in legs]
    span = summary["t_final"]  # the run starts at 0
    for shown, leg in zip(r["timeline"], legs):
        assert float(shown["left"].rstrip("%")) == pytest.approx(100 * leg["t_start_s"] / span, abs=1e-3)
        assert float(shown["width"].rstrip("%")) == pytest.approx(100 * (leg["t_end_s"] - leg["t_start_s"]) / span, abs=2e-3)
        assert shown["title"].startswith(f'{leg["type"]} {leg["t_start_s"]:.1f}–{leg["t_end_s"]:.1f} s')
    transition = next(x for x in r["timeline"] if x["leg"] == "transition")
    loss = next(l for l in legs if l["type"] == "transition")["altitude_loss_m"]
    assert f"lost {loss:.2f} m" in transition["title"], transition
    # The summary table names when the land detector disarmed; no governor row in calm air (no delay).
    rows = {row[0]: row[1] for row in r["summaryRows"] if len(row) == 2}
    assert rows["disarmed at"].startswith(f'{summary["mission"]["disarmed_at_s"]:.4g}'), rows
    assert summary["controller_stats"]["reference_delay_s"] == 0
    assert "reference held back (its governor)" not in rows


def test_governed_mission_page_says_how_far_the_reference_was_held_back(tmp_path):
    """lqr-corridor's airspeed governor on the still-air plan in an 8 m/s north wind: the summary table
    has summary.json's reference_delay_s (3.2 s), and the legs on the timeline are at their flight times."""
    d = simulate_and_report(SOURCE_DIR / "configs" / "scenarios" / "vtol-mission-wind8-unplanned.yaml", tmp_path / "w8")
    summary = json.loads((d / "summary.json").read_text())
    delay = summary["controller_stats"]["reference_delay_s"]
    assert 1.0 < delay < 10.0, delay
    r = open_in_chromium(d / "report.html", tmp_path)
    rows = {row[0]: row[1] for row in r["summaryRows"] if len(row) == 2}
    assert rows["reference held back (its governor)"].startswith(f"{delay:.3g}"), rows
    land = next(x for x in r["timeline"] if x["leg"] == "land")
    leg = summary["mission"]["legs"][-1]
    assert float(land["left"].rstrip("%")) == pytest.approx(100 * leg["t_start_s"] / summary["t_final"], abs=1e-3)


def test_px4_style_page_has_its_modes_under_the_legs(tmp_path):
    """px4-style's mode machine in the report: summary.json's mode_timeline drawn as a second strip,
    each mode from its switch to the next."""
    scenario = tmp_path / "px4.yaml"
    text = (SOURCE_DIR / "configs" / "scenarios" / "vtol-mission-headwind12.yaml").read_text()
    scenario.write_text(text.replace("../controllers/lqr-corridor.yaml", str(SOURCE_DIR / "configs" / "controllers" / "px4-style.yaml"))
                            .replace("../vehicles/", str(SOURCE_DIR / "configs" / "vehicles") + "/"))
    d = simulate_and_report(scenario, tmp_path / "px4")
    summary = json.loads((d / "summary.json").read_text())
    modes = summary["mode_timeline"]
    assert [m["mode"] for m in modes] == ["MC", "FRONT_P1", "FRONT_P2", "FW", "BACK", "MC"]
    r = open_in_chromium(d / "report.html", tmp_path)
    assert r["first"]["modes"] == "6", r["first"]
    span = summary["t_final"]
    ends = [m["t_s"] for m in modes[1:]] + [span]
    for shown, m, end in zip(r["modes"], modes, ends):
        assert shown["mode"] == m["mode"]
        assert float(shown["left"].rstrip("%")) == pytest.approx(100 * m["t_s"] / span, abs=1e-3)
        assert float(shown["width"].rstrip("%")) == pytest.approx(100 * (end - m["t_s"]) / span, abs=2e-3)
