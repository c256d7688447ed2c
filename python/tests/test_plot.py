# SPDX-License-Identifier: GPL-3.0-or-later
# `tiltrotor plot DIR`: every figure as PNG and SVG from a short run, and clear errors for bad input.
import struct

import pytest

from conftest import TT1, run_cli

FIGURES = ["position", "velocity", "attitude", "rates", "rotor_speeds", "tilts", "moments", "forces", "trajectory_3d"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("plotrun")
    run_cli("simulate", "--vehicle", TT1, "--state=0,0,-10,0,0,0,0,0,0,0,0,0", "--input=700,700,680,0.05,-0.05",
            "--duration", 0.5, "-o", d, "-q")
    return d


def test_plot_writes_every_figure(run):
    p = run_cli("plot", run)
    assert "wrote 18 figures" in p.stdout
    for name in FIGURES:
        png = (run / "plots" / f"{name}.png").read_bytes()
        # A valid PNG: the signature, then the IHDR chunk with a sensible size.
        assert png[:8] == b"\x89PNG\r\n\x1a\n", name
        assert png[12:16] == b"IHDR"
        width, height = struct.unpack(">II", png[16:24])
        assert 600 <= width <= 2000 and 400 <= height <= 2000, (name, width, height)
        assert len(png) > 10000, name  # a plot with lines and text, not a blank image
        svg = (run / "plots" / f"{name}.svg").read_text()
        assert svg.lstrip().startswith("<?xml") and "</svg>" in svg, name
    assert not [f for f in (run / "plots").iterdir() if f.name.startswith(".")]  # no temporaries left


def test_plot_output_dir_and_quiet(run, tmp_path):
    p = run_cli("plot", run, "-o", tmp_path / "figs", "-q")
    assert p.stdout == ""
    assert sorted(f.name for f in (tmp_path / "figs").iterdir()) == sorted(
        f"{n}.{e}" for n in FIGURES for e in ("png", "svg"))


def test_plot_bad_dir(tmp_path):
    p = run_cli("plot", tmp_path / "nope", check=False)
    assert p.returncode == 2
    assert "is not a directory" in p.stderr and "nope" in p.stderr
    p = run_cli("plot", tmp_path, check=False)
    assert p.returncode == 2 and "has no trajectory.csv" in p.stderr
    (tmp_path / "trajectory.csv").write_text("t,a,b\n0,1,2\n")
    p = run_cli("plot", tmp_path, check=False)
    assert p.returncode == 2 and "missing column(s) x, y, z" in p.stderr


def test_plot_with_reference_columns(run, tmp_path):
    # A closed-loop run's CSV ends with the reference ref_x_N ... ref_psi: plotted under the flown values, no error.
    import numpy as np

    header = (run / "trajectory.csv").read_text().splitlines()[0]
    data = np.loadtxt(run / "trajectory.csv", delimiter=",", skiprows=1)
    t = data[:, 0]
    ref = np.column_stack([0.5 * t, 0 * t, -10 - t, 0.5 + 0 * t, 0 * t, -1 + 0 * t, 0.1 * t])
    names = "ref_x_N,ref_y_N,ref_z_N,ref_vx_N,ref_vy_N,ref_vz_N,ref_psi"
    d = tmp_path / "closed"
    d.mkdir()
    np.savetxt(d / "trajectory.csv", np.hstack([data, ref]), delimiter=",", header=f"{header},{names}", comments="")
    run_cli("plot", d, "-q")
    for name in FIGURES:
        assert (d / "plots" / f"{name}.png").stat().st_size > 10000
    # The reference is drawn: position.svg has a path labelled "reference" in its legend.
    assert "reference" in (d / "plots" / "position.svg").read_text()


# --- Winged vehicle (VTOL_SPEC): the conversion corridor and seven-input runs -------------------------
import importlib.util
import json
import math
import shutil

import numpy as np

from conftest import SOURCE_DIR

VTOL = str(SOURCE_DIR / "configs" / "vehicles" / "tt1-vtol.yaml")
SEVEN = FIGURES[:6] + ["elevons", "air_data"] + FIGURES[6:]


def plot_module():
    """scripts/tiltrotor_plot.py as a module (its helpers are tested directly below)."""
    spec = importlib.util.spec_from_file_location("tiltrotor_plot", SOURCE_DIR / "scripts" / "tiltrotor_plot.py")
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def assert_png(path, min_bytes=10000):
    png = path.read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png[12:16] == b"IHDR", path
    width, height = struct.unpack(">II", png[16:24])
    assert 600 <= width <= 2000 and 400 <= height <= 2000, (path, width, height)
    assert len(png) > min_bytes, path


@pytest.fixture(scope="module")
def corridor(tmp_path_factory):
    """One real corridor run of tt1-vtol (≈ 3 s) for the whole module."""
    d = tmp_path_factory.mktemp("corridor")
    run_cli("corridor", "--vehicle", VTOL, "-o", d, "-q")
    return d


def copy_corridor(corridor, dest):
    dest.mkdir()
    for f in ("corridor.json", "corridor.csv"):
        shutil.copy(corridor / f, dest / f)
    return dest


def test_corridor_figure(corridor, tmp_path):
    d = copy_corridor(corridor, tmp_path / "c")
    p = run_cli("plot", d)
    assert "wrote 2 figures" in p.stdout and "corridor (.png, .svg)" in p.stdout, p.stdout
    assert sorted(f.name for f in (d / "plots").iterdir()) == ["corridor.png", "corridor.svg"]
    assert_png(d / "plots" / "corridor.png", 40000)
    c = json.loads((d / "corridor.json").read_text())
    svg = (d / "plots" / "corridor.svg").read_text()
    for text in (f"{c['vehicle']}: conversion corridor", "airspeed V [m/s]", "collective tilt δ_c", "[deg]",
                 "feasible trim", "min-power schedule", "P / P_hover", "(δ = 90°)", "[W]"):
        assert text in svg, text
    # The speed limits are labelled with the values corridor.json gives.
    for key in ("stall_speed_m_s", "top_speed_m_s"):
        assert c[key] is not None, key
        assert f"{c[key]:.2f} m/s" in svg, key
    # Hover power (the schedule's first point) is named on the power panel.
    assert f"hover {c['speeds'][0]['min_power']['shaft_power_W']:.1f} W" in svg


def test_corridor_shading_is_the_feasible_grid(corridor):
    # The outline drawn around the shaded cells encloses exactly the feasible grid points of corridor.json:
    # its signed area (shoelace over the cell sides, oriented) is the feasible cells' area, and every side
    # separates a feasible from an infeasible cell.
    m = plot_module()
    c = m.load_corridor(str(corridor / "corridor.json"))
    F = c["F"]
    assert F.any() and not F.all()
    ve, te = m.cell_edges(c["V"]), m.cell_edges(c["T"])
    segs = m.outline_segments(F, ve, te)
    dv, dt = np.diff(ve), np.diff(te)
    cells = sum(dv[i] * dt[j] for i, j in zip(*np.nonzero(F)))
    def feasible_at(x, y):
        i, j = np.searchsorted(ve, x) - 1, np.searchsorted(te, y) - 1
        return bool(0 <= i < len(dv) and 0 <= j < len(dt) and F[i, j])

    # Green's theorem, each side oriented with its feasible cell on the left.
    area = 0.0
    for (x0, y0), (x1, y1) in segs:
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        nx, ny = (y1 - y0) * 1e-6, -(x1 - x0) * 1e-6  # a short right-hand normal
        left, right = feasible_at(mx - nx, my - ny), feasible_at(mx + nx, my + ny)
        assert left != right, ((x0, y0), (x1, y1))  # a side between a feasible and an infeasible cell
        area += (1 if left else -1) * 0.5 * (x0 * y1 - x1 * y0)
    assert area == pytest.approx(cells, rel=1e-12)
    # A hand-made 3×3 grid with an L-shaped feasible set: 8 unit sides around 3 cells.
    L = np.array([[1, 1, 0], [1, 0, 0], [0, 0, 0]], dtype=bool)
    assert len(m.outline_segments(L, m.cell_edges(np.arange(3.0)), m.cell_edges(np.arange(3.0)))) == 8


def test_corridor_bad_input(corridor, tmp_path):
    good = json.loads((corridor / "corridor.json").read_text())
    nt = len(good["tilts_deg"])

    def bad(name, text):
        d = tmp_path / name
        d.mkdir()
        (d / "corridor.json").write_text(text)
        p = run_cli("plot", d, check=False)
        assert p.returncode == 2, (name, p.stderr)
        assert str(d / "corridor.json") in p.stderr, p.stderr
        assert not (d / "plots").exists()  # nothing written, not even the directory
        return p.stderr

    assert "not valid JSON" in bad("syntax", "{ not json")
    assert "expected a JSON object" in bad("array", "[1, 2]")
    c = dict(good)
    del c["speeds"]
    assert "missing key 'speeds'" in bad("nospeeds", json.dumps(c))
    c = json.loads(json.dumps(good))
    c["feasible"][3] = c["feasible"][3][:-1]
    err = bad("short-row", json.dumps(c))
    assert f"key 'feasible': row 4 (V = {good['airspeeds_m_s'][3]:g} m/s) has {nt - 1} values, expected {nt}" in err, err
    c = json.loads(json.dumps(good))
    c["feasible"][0][0] = 0.5
    assert "expected 0 or 1" in bad("fraction", json.dumps(c))
    c = json.loads(json.dumps(good))
    c["tilts_deg"][1] = c["tilts_deg"][0]
    assert "key 'tilts_deg': the values must be strictly ascending" in bad("order", json.dumps(c))
    c = json.loads(json.dumps(good))
    c["speeds"][2]["min_power"]["shaft_power_W"] = None
    assert "key 'speeds[2].min_power': 'shaft_power_W' is null, expected a finite number" in bad("mp", json.dumps(c))
    c = json.loads(json.dumps(good))
    c["stall_speed_m_s"] = "fast"
    assert "key 'stall_speed_m_s': expected a number or null" in bad("stall", json.dumps(c))
    # Neither a trajectory nor a corridor: the C++ front end says so.
    (tmp_path / "empty").mkdir()
    p = run_cli("plot", tmp_path / "empty", check=False)
    assert p.returncode == 2 and "has no trajectory.csv and no corridor.json" in p.stderr, p.stderr


WIND = (-3.0, 2.0, 0.5)  # NED [m/s]: a head- and crosswind with a little downdraft


def airplane_trim(airspeed, position):
    """The airplane trim (VTOL_SPEC §5) at `airspeed` from `tiltrotor trim`: its state, input and α."""
    return json.loads(run_cli("trim", "--vehicle", VTOL, "--mode", "airplane", "--airspeed", airspeed,
                              f"--position={position}").stdout)


@pytest.fixture(scope="module")
def seven(tmp_path_factory):
    """A seven-input run of tt1-vtol: its 16 m/s airplane trim flown for 0.5 s in a wind, so that the
    air data differ from the body velocity."""
    trim = airplane_trim(16, "0,0,-50")
    assert trim["input_names"][5:] == ["eta_l", "eta_r"]
    d = tmp_path_factory.mktemp("seven")
    run_cli("simulate", "--vehicle", VTOL, "--state=" + ",".join(map(repr, trim["state"])),
            "--input=" + ",".join(map(repr, trim["input"])), "--wind=" + ",".join(map(repr, WIND)),
            "--duration", 0.5, "-o", d, "-q")
    return d, trim


def test_seven_input_figures(seven):
    d, _ = seven
    p = run_cli("plot", d)
    assert f"wrote {2 * len(SEVEN)} figures" in p.stdout, p.stdout
    assert sorted(f.name for f in (d / "plots").iterdir()) == sorted(f"{n}.{e}" for n in SEVEN for e in ("png", "svg"))
    for name in SEVEN:
        assert_png(d / "plots" / f"{name}.png")
    svg = (d / "plots" / "elevons.svg").read_text()
    for text in ("elevons, trailing edge down +", "η left [deg]", "η right [deg]", "commanded",
                 "elevator η_e = (η_l + η_r)/2", "aileron η_a = (η_l − η_r)/2"):
        assert text in svg, text
    svg = (d / "plots" / "air_data.svg").read_text()
    for text in ("air data", "airspeed V_a [m/s]", "angle of attack α [deg]", "sideslip β [deg]"):
        assert text in svg, text
    assert ">wing<" in (d / "plots" / "moments.svg").read_text()  # the wing is one of the components


def euler_air_data(cols, wind):
    """V_a, α, β from the Euler angles φ θ ψ (not the quaternion the script uses): v_a = V − R_NBᵀ w."""
    out = []
    for k in range(len(cols["t"])):
        f, t, s = cols["phi"][k], cols["theta"][k], cols["psi"][k]
        Rx = np.array([[1, 0, 0], [0, math.cos(f), -math.sin(f)], [0, math.sin(f), math.cos(f)]])
        Ry = np.array([[math.cos(t), 0, math.sin(t)], [0, 1, 0], [-math.sin(t), 0, math.cos(t)]])
        Rz = np.array([[math.cos(s), -math.sin(s), 0], [math.sin(s), math.cos(s), 0], [0, 0, 1]])
        ua, va, wa = np.array([cols["u"][k], cols["v"][k], cols["w"][k]]) - (Rz @ Ry @ Rx).T @ np.array(wind)
        out.append((math.sqrt(ua * ua + va * va + wa * wa), math.atan2(wa, ua), math.atan2(va, math.hypot(ua, wa))))
    return np.array(out).T


def test_air_data(seven):
    d, trim = seven
    m = plot_module()
    cols = m.read_csv(str(d / "trajectory.csv"))
    assert np.allclose(np.column_stack([cols[f"wind_{a}_N"] for a in "xyz"]), WIND)
    V_a, alpha, beta = m.air_data(cols)
    ref = euler_air_data(cols, WIND)
    for got, want in zip((V_a, alpha, beta), ref):
        assert np.allclose(got, want, rtol=1e-9, atol=1e-12)
    # The wind matters: the airspeed is not the ground speed, and there is sideslip.
    assert abs(V_a[0] - 16) > 1 and abs(beta[0]) > 0.05
    # In still air the trim's own air data: V_a = 16 m/s and α as `tiltrotor trim` reports it.
    still = dict(cols, wind_x_N=0 * cols["t"], wind_y_N=0 * cols["t"], wind_z_N=0 * cols["t"])
    V0, a0, b0 = m.air_data(still)
    assert V0[0] == pytest.approx(trim["airspeed_m_s"], rel=1e-9)
    assert math.degrees(a0[0]) == pytest.approx(trim["alpha_deg"], abs=1e-9) and abs(b0[0]) < 1e-12
    # Undefined angles are gaps, not numbers: α at V_xz = 0 (pure crosswind), β and α at V_a = 0.
    zero = {k: v[:1] for k, v in cols.items()}
    zero.update(u=np.zeros(1), w=np.zeros(1), v=np.full(1, 5.0), qw=np.ones(1), qx=np.zeros(1), qy=np.zeros(1),
                qz=np.zeros(1), wind_x_N=np.zeros(1), wind_y_N=np.zeros(1), wind_z_N=np.zeros(1))
    V1, a1, b1 = m.air_data(zero)
    assert V1[0] == 5 and np.isnan(a1[0]) and b1[0] == pytest.approx(math.pi / 2)
    zero.update(v=np.zeros(1))
    V2, a2, b2 = m.air_data(zero)
    assert V2[0] == 0 and np.isnan(a2[0]) and np.isnan(b2[0])


def test_winged_run_without_wind_columns(seven, tmp_path):
    d, _ = seven
    lines = (d / "trajectory.csv").read_text().splitlines()
    names = lines[0].split(",")
    keep = [i for i, n in enumerate(names) if not n.startswith("wind_")]
    (tmp_path / "trajectory.csv").write_text(
        "\n".join(",".join(line.split(",")[i] for i in keep) for line in lines[:5]) + "\n")
    p = run_cli("plot", tmp_path, check=False)
    assert p.returncode == 2 and "missing column(s) wind_x_N, wind_y_N, wind_z_N" in p.stderr, p.stderr
    assert not (tmp_path / "plots").exists()


# --- What the figures show (issue 16 item 6): the matplotlib figures themselves, as `tiltrotor plot` draws them
from pathlib import Path

import yaml

CLOSED = SOURCE_DIR / "configs" / "scenarios" / "position-step-10m.yaml"  # closed loop (LQR)


def figures(m, d):
    """{stem: figure} of run directory d, built by the script's own run_figures() with d's summary.json."""
    m.load_matplotlib()
    summary = m.read_summary(str(d / "summary.json"))
    cols = m.read_csv(str(d / "trajectory.csv"))
    return dict(m.run_figures(cols, m.run_title(summary, str(d)), m.actuator_limits(summary))), cols


def lines(ax, label):
    return [ln for ln in ax.get_lines() if ln.get_label() == label]


def limit_lines(ax):
    """The horizontal lines of an axis: the constant ones, as {value: line}."""
    return {ln.get_ydata()[0]: ln for ln in ax.get_lines()
            if len(ln.get_ydata()) == 2 and ln.get_ydata()[0] == ln.get_ydata()[1] and list(ln.get_xdata()) == [0, 1]}


@pytest.fixture(scope="module")
def limited(tmp_path_factory):
    """An open-loop run of TT-1 with its limits changed (rotors 1100 / 1150 / 1171 rad/s at most, 50 rad/s at
    least on the back rotor, tilt −7°..95°), so that the limits drawn can only come from the run's vehicle."""
    root = tmp_path_factory.mktemp("limited")
    text = Path(TT1).read_text()
    for new in ("1100", "1150"):
        text = text.replace("omega_max_rad_s: 1171", f"omega_max_rad_s: {new}", 1)
    text = text.replace("omega_min_rad_s: 0\n    omega_max_rad_s: 1171", "omega_min_rad_s: 50\n    omega_max_rad_s: 1171")
    text = text.replace("min_deg: -10", "min_deg: -7").replace("max_deg: 100", "max_deg: 95")
    vehicle = root / "tt1-limited.yaml"
    vehicle.write_text(text)
    d = root / "run"
    run_cli("simulate", "--vehicle", vehicle, "--state=0,0,-10,0,0,0,0,0,0,0,0,0", "--input=700,700,680,0.05,-0.05",
            "--duration", 0.5, "-o", d, "-q")
    return d, yaml.safe_load(text)


@pytest.fixture(scope="module")
def closed(tmp_path_factory):
    d = tmp_path_factory.mktemp("closed") / "step"
    run_cli("simulate", CLOSED, "--duration", 1.5, "-o", d, "-q")
    return d


def test_commanded_vs_actual_and_the_vehicles_limits(limited):
    d, vehicle = limited
    m = plot_module()
    figs, cols = figures(m, d)
    rotors = vehicle["rotors"]
    expected = {"rotor_speeds": [(rotors[n]["omega_min_rad_s"], rotors[n]["omega_max_rad_s"]) for n in ("left", "right", "back")],
                "tilts": [(vehicle["tilt"]["min_deg"], vehicle["tilt"]["max_deg"])] * 2}
    assert expected["rotor_speeds"] == [(0, 1100), (0, 1150), (50, 1171)]  # the fixture's edit took
    for stem, ranges in expected.items():
        axes = figs[stem].axes
        assert len(axes) == len(ranges), stem
        for ax, (lo, hi) in zip(axes, ranges):
            actual, = lines(ax, "actual")
            commanded, = lines(ax, "commanded")
            # Distinguishable without the dash: wider, lighter (alpha), and drawn under the actual.
            assert commanded.get_linestyle() == actual.get_linestyle() == "-"
            assert commanded.get_linewidth() >= 2.5 * actual.get_linewidth(), stem
            assert commanded.get_alpha() < 0.5 and actual.get_alpha() in (None, 1)
            assert commanded.get_zorder() < actual.get_zorder()
            # Every sample is drawn (the script does not decimate).
            assert len(actual.get_xdata()) == len(cols["t"])
            # The limits: two horizontal lines at the vehicle's values, behind the data, inside the axis.
            limit = limit_lines(ax)
            assert sorted(limit) == pytest.approx([lo, hi], rel=1e-12), (stem, sorted(limit))
            assert all(ln.get_zorder() < commanded.get_zorder() for ln in limit.values())
            ylo, yhi = ax.get_ylim()
            assert ylo <= lo and hi <= yhi
            legend = [t.get_text() for t in ax.get_legend().get_texts()]
            assert legend == ["commanded", "actual", f"limits {lo:.4g} / {hi:.4g} {'rad/s' if stem == 'rotor_speeds' else 'deg'}"]
    # Without the vehicle (no summary.json, e.g. another tool's CSV) there are no limit lines, and the
    # title is the directory's name.
    bare = d.parent / "bare-run"
    bare.mkdir()
    shutil.copy(d / "trajectory.csv", bare / "trajectory.csv")
    figs, _ = figures(m, bare)
    assert not limit_lines(figs["rotor_speeds"].axes[0])
    assert figs["rotor_speeds"]._suptitle.get_text() == "bare-run: rotor speeds"
    for f in figs.values():
        m.plt.close(f)


def test_elevon_limits(seven):
    d, _ = seven
    m = plot_module()
    figs, _ = figures(m, d)
    eta_max = yaml.safe_load(Path(VTOL).read_text())["elevons"]["max_deg"]
    left, right, mixed = figs["elevons"].axes
    for ax in (left, right):
        assert sorted(limit_lines(ax)) == pytest.approx([-eta_max, eta_max], rel=1e-12)
    assert not limit_lines(mixed)  # (no single limit applies to the mixed surfaces)
    for f in figs.values():
        m.plt.close(f)


def test_position_panels_and_error_on_closed_loop(closed, run):
    m = plot_module()
    figs, cols = figures(m, closed)
    summary = json.loads((closed / "summary.json").read_text())
    # The title is the scenario's name (not the directory's, "step").
    assert summary["scenario"] == "position-step-10m"
    for stem, f in figs.items():
        title = f._suptitle.get_text() if f._suptitle else f.axes[0].get_title()
        assert title.startswith("position-step-10m: "), (stem, title)
    # North, east and altitude on three axes of their own, the position error on a fourth.
    axes = figs["position"].axes
    assert [a.get_ylabel() for a in axes] == ["north x [m]", "east y [m]", "altitude −z [m]", "position error [m]"]
    for ax, name, sign in zip(axes, "xyz", (1, 1, -1)):
        flown, = lines(ax, "flown")
        ref, = lines(ax, "reference")
        assert np.array_equal(flown.get_ydata(), sign * cols[name])
        assert np.array_equal(ref.get_ydata(), sign * cols[f"ref_{name}_N"])
        assert ref.get_zorder() < flown.get_zorder() and ref.get_linewidth() > 2 * flown.get_linewidth()
    err, = lines(axes[3], "|p − p_ref|")
    distance = np.sqrt(sum((cols[n] - cols[f"ref_{n}_N"]) ** 2 for n in "xyz"))
    assert np.allclose(err.get_ydata(), distance, rtol=0, atol=1e-12)
    assert err.get_ydata()[0] == pytest.approx(10, abs=1e-6)  # the 10 m step, at t = 0
    alt, = lines(axes[3], "altitude − ref")
    assert np.allclose(alt.get_ydata(), cols["ref_z_N"] - cols["z"], rtol=0, atol=1e-12)  # + above the reference
    # The attitude's heading reference: under the flown heading.
    flown, = lines(figs["attitude"].axes[2], "flown")
    ref, = lines(figs["attitude"].axes[2], "reference")
    assert ref.get_zorder() < flown.get_zorder()
    for f in figs.values():
        m.plt.close(f)
    # An open-loop run: three position axes, no error panel, no reference.
    figs, _ = figures(m, run)
    axes = figs["position"].axes
    assert [a.get_ylabel() for a in axes] == ["north x [m]", "east y [m]", "altitude −z [m]"]
    assert not any(lines(a, "reference") for a in axes)
    for f in figs.values():
        m.plt.close(f)


def test_ground_track_and_3d_order(closed):
    m = plot_module()
    figs, cols = figures(m, closed)
    ax = figs["trajectory_3d"].axes[0]
    # 1.5 s of the step at 30 m: high above a small area, so the box's floor is 1 m (a quarter of the
    # 4 m least horizontal extent) below the lowest point, and the track is drawn there, its label says so.
    h = -cols["z"]
    assert h.min() > 20 and max(np.ptp(cols["x"]), np.ptp(cols["y"])) < 4
    floor = h.min() - 1
    track, = lines(ax, f"ground track, drawn\nat altitude {floor:.1f} m\n(z = 0 out of frame)")
    flown, = lines(ax, "flown")
    ref, = lines(ax, "reference")
    ty, tx, tz = track.get_data_3d()
    assert np.array_equal(ty, cols["y"]) and np.array_equal(tx, cols["x"]) and np.allclose(tz, floor, rtol=0, atol=1e-12)
    assert np.array_equal(flown.get_data_3d()[2], h)
    assert ax.get_zlim()[0] == pytest.approx(floor, abs=1e-12)
    # Drawn in the order given, the track under the reference under the flight; the markers small.
    assert not ax.computed_zorder
    assert track.get_zorder() < ref.get_zorder() < flown.get_zorder()
    assert all(c.get_sizes()[0] <= 20 for c in ax.collections)
    assert track.get_color() == "0.65" and flown.get_color() == m.COLORS[0]  # the track muted
    # The same flight 2 m above the ground (less than its 4 m least extent): the floor is the ground, and
    # the track lies on it, at altitude 0.
    low = dict(cols, z=cols["z"] - cols["z"].max() - 2)
    fig = m.plot_3d(low, "low")
    ax = fig.axes[0]
    track, = lines(ax, "ground track (z = 0)")
    assert not track.get_data_3d()[2].any() and ax.get_zlim()[0] == 0
    for f in [fig, *figs.values()]:
        m.plt.close(f)


def test_legends_cover_no_data(closed, seven):
    # Every legend lies outside its axes (beside it, or in the 3D figure's own strip).
    m = plot_module()
    for d in (closed, seven[0]):
        figs, _ = figures(m, d)
        for stem, f in figs.items():
            f.canvas.draw()
            renderer = f.canvas.get_renderer()
            for ax in f.axes:
                leg = ax.get_legend()
                if leg is None:
                    continue
                box, panel = leg.get_window_extent(renderer), ax.get_window_extent(renderer)
                assert box.x0 >= panel.x1 - 1, (d.name, stem, ax.get_ylabel())
                assert box.x1 <= f.bbox.x1 + 1, (d.name, stem)  # and inside the figure
            m.plt.close(f)
