#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Figures of a tiltrotor run directory or conversion corridor (what `tiltrotor plot DIR` runs; docs/simulate.md).

DIR/trajectory.csv (the columns of `tiltrotor simulate`): position north, east and altitude on three axes
(with the reference ref_x_N, ref_y_N, ref_z_N, ref_psi of a closed-loop run, and its position error),
velocity, attitude, body rates, rotor speeds and tilt angles (commanded vs actual, with the vehicle's
limits), the elevons eta_l, eta_r of a seven-input vehicle (VTOL_SPEC §1), the air data V_a, alpha, beta
of a run with a `wing` component (§2, from u v w, the quaternion and the wind), per-component forces and
moments, and the 3D trajectory with its ground track. Every sample is drawn (nothing is decimated).
DIR/summary.json, if there is one: the titles (the scenario's name; else the directory's) and the actuator
limits (the vehicle `simulate` recorded in its provenance).
DIR/corridor.json (`tiltrotor corridor -o DIR`, VTOL_SPEC §6): the conversion corridor, airspeed V against
collective tilt delta_c with the feasible grid cells shaded, the min-power schedule, the airplane trim's
stall and top speeds, and the min-power shaft power against V.
Each figure is written as PNG and SVG, atomically, after every input has been read and checked.
Exit codes: 0 success, 2 bad input (no such directory, no CSV or corridor.json, missing columns, a
malformed corridor.json), 1 any other failure.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np

plt = None  # matplotlib.pyplot, imported by load_matplotlib() once the input has been checked (it takes ~1 s)


def load_matplotlib():
    global plt
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot

    plt = matplotlib.pyplot
    plt.rcParams.update({"font.size": 10, "axes.titlesize": 11, "lines.linewidth": 1.5, "svg.fonttype": "none"})

RAD2DEG = 180.0 / math.pi
FORMATS = ("png", "svg")
# One colour per axis / channel, the same in every figure.
COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"]
# What was asked for (a reference, a command) is a wide, light line of the channel's colour drawn under
# what happened (the state, the actuator), a narrow line in the full colour on top: the two differ in
# width and shade, and where they coincide the narrow line shows inside the wide one instead of hiding it.
DEMANDED = {"lw": 5.0, "alpha": 0.3, "solid_capstyle": "butt", "zorder": 2}
ACTUAL = {"lw": 1.5, "zorder": 3}
# The vehicle's actuator limits: thin dashed lines behind the data.
LIMIT = {"color": "#7f0000", "ls": (0, (5, 3)), "lw": 1.0, "alpha": 0.8, "zorder": 1}


UMASK = os.umask(0)
os.umask(UMASK)


class BadInput(Exception):
    pass


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def read_csv(path):
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip()
    if not header:
        raise BadInput(f"{path}: empty file (expected a trajectory.csv header)")
    names = header.split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] == 0:
        raise BadInput(f"{path}: no samples")
    if data.shape[1] != len(names):
        raise BadInput(f"{path}: {data.shape[1]} values per row but {len(names)} column names")
    return {n: data[:, i] for i, n in enumerate(names)}


def need(cols, names, path):
    missing = [n for n in names if n not in cols]
    if missing:
        raise BadInput(f"{path}: missing column(s) {', '.join(missing)} (is this a `tiltrotor simulate` trajectory.csv?)")


def read_summary(path):
    """DIR/summary.json as a dict ({} if the run has none, e.g. one written by another tool)."""
    if not os.path.isfile(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise BadInput(f"{path}: not valid JSON ({e})") from None
    if not isinstance(summary, dict):
        raise BadInput(f"{path}: expected a JSON object")
    return summary


def run_title(summary, directory):
    """The scenario's name from summary.json, else the run directory's name."""
    name = summary.get("scenario")
    return name if isinstance(name, str) and name else os.path.basename(os.path.normpath(directory))


ROTORS = ("l", "r", "b")  # the order of the vehicle's rotors: left, right, back


def actuator_limits(summary):
    """{column: (min, max)} in SI (rad/s, rad) for the actuators of the vehicle the run flew, from
    summary.json's provenance.configuration.vehicle (the C++ field names, docs/simulate.md): each rotor's
    omega_min..omega_max, the tilt's delta_min..delta_max and the elevons' ±eta_max. Whatever the run does
    not record (an older run, a vehicle without elevons) is left out."""
    provenance = summary.get("provenance")
    config = provenance.get("configuration") if isinstance(provenance, dict) else None
    vehicle = config.get("vehicle") if isinstance(config, dict) else None
    if not isinstance(vehicle, dict):
        return {}

    def pair(d, lo, hi):
        if isinstance(d, dict) and _is_number(d.get(lo)) and _is_number(d.get(hi)):
            return float(d[lo]), float(d[hi])
        return None

    limits = {}
    rotors = vehicle.get("rotors")
    if isinstance(rotors, list) and len(rotors) == len(ROTORS):
        for suffix, rotor in zip(ROTORS, rotors):
            limits[f"omega_{suffix}"] = pair(rotor, "omega_min", "omega_max")
    tilt = pair(vehicle.get("tilt"), "delta_min", "delta_max")
    elevons = vehicle.get("elevons")
    eta = (-float(elevons["eta_max"]), float(elevons["eta_max"])) \
        if isinstance(elevons, dict) and _is_number(elevons.get("eta_max")) else None
    limits.update(delta_l=tilt, delta_r=tilt, eta_l=eta, eta_r=eta)
    return {k: v for k, v in limits.items() if v is not None}


def save(fig, outdir, stem, written):
    for ext in FORMATS:
        final = os.path.join(outdir, f"{stem}.{ext}")
        fd, tmp = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".{ext}", dir=outdir)
        os.close(fd)
        try:
            fig.savefig(tmp, format=ext, dpi=120)
            os.chmod(tmp, 0o666 & ~UMASK)  # mkstemp makes 0600; give the figure the usual permissions
            os.replace(tmp, final)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise
        written.append(final)
    plt.close(fig)


def stacked(title, n, t, ylabels):
    fig, axes = plt.subplots(n, 1, sharex=True, figsize=(9, 2.3 * n + 0.8), constrained_layout=True)
    axes = np.atleast_1d(axes)
    fig.suptitle(title, fontsize=13)
    for ax, lab in zip(axes, ylabels):
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.35)
        ax.set_xlim(t[0], t[-1] if t[-1] > t[0] else t[0] + 1)
    axes[-1].set_xlabel("time t [s]")
    return fig, axes


def legend(ax):
    """The legend beside the panel, right of it, so that it covers no data."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0, fontsize=8, framealpha=0.9)


def demanded_and_actual(ax, t, actual, demanded, color, labels):
    """`actual` over `demanded` (None: the run has no such column), styled ACTUAL over DEMANDED;
    labels = (the actual's, the demand's) legend entries."""
    if demanded is not None:
        ax.plot(t, demanded, color=color, label=labels[1], **DEMANDED)
    ax.plot(t, actual, color=color, label=labels[0], **ACTUAL)


def draw_limits(ax, limits, scale, unit):
    """The actuator's range (min, max), times `scale` to the axis' unit, as two lines behind the data;
    the axis takes them in, so the margin to saturation is visible."""
    lo, hi = (scale * v for v in limits)
    ax.axhline(lo, label=f"limits {lo:.4g} / {hi:.4g} {unit}", **LIMIT)
    ax.axhline(hi, **LIMIT)


def plot_states(cols, t, title):
    # Position: NED x (north), y (east) and the altitude −z, each on its own axis; the reference and,
    # on a closed-loop run, the position error on a fourth.
    closed_loop = all(f"ref_{n}_N" in cols for n in ("x", "y", "z"))
    labels = ["north x [m]", "east y [m]", "altitude −z [m]"] + (["position error [m]"] if closed_loop else [])
    fig, axes = stacked(f"{title}: position (NED)", len(labels), t, labels)
    for ax, name, sign, c in zip(axes, ("x", "y", "z"), (1, 1, -1), COLORS):
        ref = cols.get(f"ref_{name}_N")
        demanded_and_actual(ax, t, sign * cols[name], None if ref is None else sign * ref, c,
                            ("flown", "reference"))
        legend(ax)
    if closed_loop:
        # Per axis (north, east, altitude: + is beyond the reference) and the distance |p − p_ref|.
        errors = [cols[n] - cols[f"ref_{n}_N"] for n in ("x", "y", "z")]
        errors[2] = -errors[2]
        ax = axes[3]
        for e, name, c in zip(errors, ("x − x_ref", "y − y_ref", "altitude − ref"), COLORS):
            ax.plot(t, e, color=c, lw=1.0, zorder=2, label=name)
        ax.plot(t, np.sqrt(sum(e**2 for e in errors)), color="k", lw=1.8, zorder=3, label="|p − p_ref|")
        legend(ax)
    yield "position", fig

    fig, axes = stacked(f"{title}: body velocity v_NB_B (FRD)", 3, t, ["u [m/s]", "v [m/s]", "w [m/s]"])
    for ax, name, c in zip(axes, ("u", "v", "w"), COLORS):
        ax.plot(t, cols[name], color=c, **ACTUAL)  # (the reference velocity ref_v*_N is in NED, not body axes)
    yield "velocity", fig

    # ψ is logged wrapped to (−180°, 180°]; unwrapped here so a turn is a line, not a saw-tooth.
    angle = {"phi": lambda a: a, "theta": lambda a: a, "psi": np.unwrap}
    fig, axes = stacked(f"{title}: attitude (Z-Y-X Euler)", 3, t,
                        ["roll φ [deg]", "pitch θ [deg]", "yaw ψ [deg] (unwrapped)"])
    for ax, name, c in zip(axes, ("phi", "theta", "psi"), COLORS):
        ref = cols.get("ref_" + name)  # the reference has a heading ref_psi only
        demanded_and_actual(ax, t, RAD2DEG * angle[name](cols[name]), None if ref is None else RAD2DEG * angle[name](ref),
                            c, ("flown", "reference"))
        if ref is not None:
            legend(ax)
    yield "attitude", fig

    fig, axes = stacked(f"{title}: body rates w_NB_B", 3, t, ["p [deg/s]", "q [deg/s]", "r [deg/s]"])
    for ax, name, c in zip(axes, ("p", "q", "r"), COLORS):
        ax.plot(t, RAD2DEG * cols[name], color=c, **ACTUAL)
    yield "rates", fig


def actuator_panel(ax, cols, t, name, scale, unit, limits, color):
    """One actuator: the actual over the commanded cmd_<name> (if logged), and its limits (if known)."""
    cmd = cols.get("cmd_" + name)
    demanded_and_actual(ax, t, scale * cols[name], None if cmd is None else scale * cmd, color, ("actual", "commanded"))
    if name in limits:
        draw_limits(ax, limits[name], scale, unit)
    legend(ax)


def plot_actuators(cols, t, title, limits):
    for stem, what, channels, scale, unit in (
            ("rotor_speeds", "rotor speeds", [("omega_l", "ω left"), ("omega_r", "ω right"), ("omega_b", "ω back")],
             1.0, "rad/s"),
            ("tilts", "tilt angles", [("delta_l", "δ left"), ("delta_r", "δ right")], RAD2DEG, "deg")):
        fig, axes = stacked(f"{title}: {what}", len(channels), t, [f"{side} [{unit}]" for _, side in channels])
        for ax, (name, _), c in zip(axes, channels, COLORS):
            actuator_panel(ax, cols, t, name, scale, unit, limits, c)
        yield stem, fig
    if "eta_l" in cols and "eta_r" in cols:
        yield "elevons", plot_elevons(cols, t, title, limits)


def plot_elevons(cols, t, title, limits):
    # Elevons (VTOL_SPEC §1): deflection, trailing edge down positive; and the mixed surfaces
    # η_e = (η_l + η_r)/2 (elevator, + nose down) and η_a = (η_l − η_r)/2 (aileron, + roll right).
    fig, axes = stacked(f"{title}: elevons, trailing edge down +", 3, t, ["η left [deg]", "η right [deg]", "mixed [deg]"])
    for ax, name, c in zip(axes, ("eta_l", "eta_r"), COLORS):
        actuator_panel(ax, cols, t, name, RAD2DEG, "deg", limits, c)
    eta_l, eta_r = RAD2DEG * cols["eta_l"], RAD2DEG * cols["eta_r"]
    axes[2].plot(t, (eta_l + eta_r) / 2, color=COLORS[2], label="elevator η_e = (η_l + η_r)/2", **ACTUAL)
    axes[2].plot(t, (eta_l - eta_r) / 2, color=COLORS[3], label="aileron η_a = (η_l − η_r)/2", **ACTUAL)
    legend(axes[2])
    return fig


def air_data(cols):
    """Airspeed V_a, angle of attack α and sideslip β (VTOL_SPEC §2) from the body velocity u v w, the
    attitude quaternion qw qx qy qz (body to NED) and the wind wind_{x,y,z}_N (NED): v_a = V − Rᵀ w_N.
    α is NaN where it is undefined (V_xz = 0), β where V_a = 0."""
    qw, qx, qy, qz = (cols[n] for n in ("qw", "qx", "qy", "qz"))
    norm = np.sqrt(qw**2 + qx**2 + qy**2 + qz**2)
    qw, qx, qy, qz = qw / norm, qx / norm, qy / norm, qz / norm
    # R_NB (body → NED) of a unit quaternion; the wind in body axes is R_NBᵀ w_N.
    R = np.array([
        [1 - 2 * (qy**2 + qz**2), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy)],
        [2 * (qx * qy + qw * qz), 1 - 2 * (qx**2 + qz**2), 2 * (qy * qz - qw * qx)],
        [2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx**2 + qy**2)],
    ])  # shape (3, 3, n)
    wind = np.array([cols["wind_x_N"], cols["wind_y_N"], cols["wind_z_N"]])
    wind_B = np.einsum("jin,jn->in", R, wind)
    ua, va, wa = cols["u"] - wind_B[0], cols["v"] - wind_B[1], cols["w"] - wind_B[2]
    v_xz = np.hypot(ua, wa)
    v_a = np.sqrt(ua**2 + va**2 + wa**2)
    alpha = np.where(v_xz > 0, np.arctan2(wa, ua), np.nan)
    beta = np.where(v_a > 0, np.arctan2(va, v_xz), np.nan)
    return v_a, alpha, beta


AIR_DATA_COLUMNS = ["u", "v", "w", "qw", "qx", "qy", "qz", "wind_x_N", "wind_y_N", "wind_z_N"]


def has_wing(cols):
    return "wing_Mx_B" in cols


def plot_air_data(cols, t, title):
    v_a, alpha, beta = air_data(cols)
    fig, axes = stacked(f"{title}: air data, air-relative velocity of the CoM (VTOL_SPEC §2)", 3, t,
                        ["airspeed V_a [m/s]", "angle of attack α [deg]", "sideslip β [deg]"])
    axes[0].plot(t, v_a, color=COLORS[0], **ACTUAL)
    axes[1].plot(t, RAD2DEG * alpha, color=COLORS[1], **ACTUAL)
    axes[2].plot(t, RAD2DEG * beta, color=COLORS[2], **ACTUAL)
    return fig


def components(cols):
    return [n[: -len("_Mx_B")] for n in cols if n.endswith("_Mx_B")]


def plot_wrenches(cols, t, title):
    comps = components(cols)
    if not comps:
        return
    for kind, unit, axes_names, stem in (("M", "N m", ("x", "y", "z"), "moments"), ("F", "N", ("x", "y", "z"), "forces")):
        label = "moment" if kind == "M" else "force"
        fig, axes = stacked(f"{title}: {label}s per component (body FRD)", 3, t,
                            [f"{kind}{a} [{unit}]" for a in axes_names])
        for ax, a in zip(axes, axes_names):
            for i, comp in enumerate(comps):
                ax.plot(t, cols[f"{comp}_{kind}{a}_B"], color=COLORS[i % len(COLORS)], label=comp.replace("_", " "),
                        **ACTUAL)
        legend(axes[0])
        yield stem, fig


def plot_3d(cols, title):
    x, y, h = cols["x"], cols["y"], -cols["z"]
    # The legend gets the figure's right-hand strip, so it never covers the box (constrained layout does not
    # place the legend of a 3D axes).
    fig = plt.figure(figsize=(9.5, 7))
    ax = fig.add_axes((0.0, 0.0, 0.77, 0.95), projection="3d")
    # Drawn in the order given (not sorted by depth): the ground track, then the reference, then the flight
    # on top of both, then the start and end markers.
    ax.computed_zorder = False
    # The floor of the box is the ground (z = 0) when the flight is low compared with its horizontal extent
    # (at least 4 m), the rule of the report's 3D scene; a flight high above a small area (a hover at 30 m)
    # would be a dot in a box reaching down to the ground, so its floor is just below the path instead, and
    # the track's label says where it is drawn.
    horizontal = max(np.ptp(x), np.ptp(y), 4.0)
    ground = min(0.0, h.min())  # (below 0 only if the run went below the ground)
    if h.min() - ground <= horizontal:
        floor, track_h, track_label = ground, 0.0, "ground track (z = 0)"
    else:
        floor = track_h = h.min() - 0.25 * horizontal
        track_label = f"ground track, drawn\nat altitude {floor:.1f} m\n(z = 0 out of frame)"
    # Plot east on the horizontal axis and north into the page, altitude up (a map seen from the south-west).
    # The ground track: the path's projection on the ground, muted.
    ax.plot(y, x, np.full_like(h, track_h), color="0.65", lw=1.0, zorder=1, label=track_label)
    if all(f"ref_{n}_N" in cols for n in ("x", "y", "z")):
        ax.plot(cols["ref_y_N"], cols["ref_x_N"], -cols["ref_z_N"], color=COLORS[0], label="reference", **DEMANDED)
    ax.plot(y, x, h, color=COLORS[0], label="flown", **ACTUAL)
    ax.scatter([y[0]], [x[0]], [h[0]], color="#2ca02c", s=14, zorder=4, label="start", depthshade=False)
    ax.scatter([y[-1]], [x[-1]], [h[-1]], color="#d62728", s=14, zorder=4, label="end", depthshade=False)
    # Equal scale on the three axes (a span of at least 1 m), so the path is not distorted.
    half = max(np.ptp(y), np.ptp(x), h.max() - floor, 1.0) / 2 * 1.05
    mid_y, mid_x = (y.max() + y.min()) / 2, (x.max() + x.min()) / 2
    ax.set_xlim(mid_y - half, mid_y + half)
    ax.set_ylim(mid_x - half, mid_x + half)
    ax.set_zlim(floor, floor + 2 * half)
    ax.set_xlabel("east y [m]")
    ax.set_ylabel("north x [m]")
    ax.set_zlabel("altitude −z [m]")
    ax.set_title(f"{title}: 3D trajectory")
    ax.legend(loc="upper left", bbox_to_anchor=(0.78, 0.95), bbox_transform=fig.transFigure, borderaxespad=0,
              fontsize=8, framealpha=0.9)
    return fig


def run_figures(cols, title, limits):
    """Every figure of a trajectory, as (file stem, matplotlib figure), one at a time: the caller saves
    (or inspects) and closes each."""
    t = cols["t"]
    yield from plot_states(cols, t, title)
    yield from plot_actuators(cols, t, title, limits)
    if has_wing(cols):
        yield "air_data", plot_air_data(cols, t, title)
    yield from plot_wrenches(cols, t, title)
    yield "trajectory_3d", plot_3d(cols, title)


# ---------------------------------------------------------------------------------------------------
# The conversion corridor (VTOL_SPEC §6): DIR/corridor.json from `tiltrotor corridor -o DIR`.

# Okabe-Ito colours (distinguishable with every common colour-vision deficiency, and in grey).
OI = {"blue": "#0072B2", "sky": "#56B4E9", "vermillion": "#D55E00", "green": "#009E73", "orange": "#E69F00",
      "purple": "#CC79A7", "yellow": "#F0E442", "black": "#000000"}


def load_corridor(path):
    """corridor.json, checked completely before anything is drawn: BadInput names the key and the problem."""
    try:
        with open(path, encoding="utf-8") as f:
            c = json.load(f)
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}: not valid JSON ({e})") from None
    except UnicodeDecodeError as e:
        raise BadInput(f"{path}: not UTF-8 text ({e})") from None
    hint = "(is this a `tiltrotor corridor` corridor.json?)"
    if not isinstance(c, dict):
        raise BadInput(f"{path}: expected a JSON object {hint}")

    def get(key):
        if key not in c:
            raise BadInput(f"{path}: missing key '{key}' {hint}")
        return c[key]

    def numbers(key):
        v = get(key)
        if not isinstance(v, list) or not v:
            raise BadInput(f"{path}: key '{key}': expected a non-empty list of numbers")
        for i, x in enumerate(v):
            if not _is_number(x):
                raise BadInput(f"{path}: key '{key}': value {i + 1} ({json.dumps(x)}) is not a finite number")
        if any(b <= a for a, b in zip(v, v[1:])):
            raise BadInput(f"{path}: key '{key}': the values must be strictly ascending")
        return np.array(v, dtype=float)

    vehicle = get("vehicle")
    if not isinstance(vehicle, str):
        raise BadInput(f"{path}: key 'vehicle': expected a string")
    V = numbers("airspeeds_m_s")
    T = numbers("tilts_deg")
    feas = get("feasible")
    if not isinstance(feas, list) or len(feas) != len(V):
        n = len(feas) if isinstance(feas, list) else "no list of"
        raise BadInput(f"{path}: key 'feasible': {n} rows, expected {len(V)} (one per airspeeds_m_s)")
    F = np.zeros((len(V), len(T)), dtype=bool)
    for i, row in enumerate(feas):
        if not isinstance(row, list) or len(row) != len(T):
            n = len(row) if isinstance(row, list) else "no list of"
            raise BadInput(f"{path}: key 'feasible': row {i + 1} (V = {V[i]:g} m/s) has {n} values, "
                           f"expected {len(T)} (one per tilts_deg)")
        for j, x in enumerate(row):
            if x not in (0, 1) or isinstance(x, float) and not x.is_integer():
                raise BadInput(f"{path}: key 'feasible': row {i + 1} value {j + 1} is {json.dumps(x)}, expected 0 or 1")
            F[i, j] = bool(x)
    speeds = get("speeds")
    if not isinstance(speeds, list) or len(speeds) != len(V):
        n = len(speeds) if isinstance(speeds, list) else "no list of"
        raise BadInput(f"{path}: key 'speeds': {n} entries, expected {len(V)} (one per airspeeds_m_s)")
    sched = []  # (V, δ_c, P, θ, α) of each airspeed's min-power trim
    for i, s in enumerate(speeds):
        where = f"{path}: key 'speeds[{i}]'"
        if not isinstance(s, dict) or not _is_number(s.get("airspeed_m_s")):
            raise BadInput(f"{where}: expected an object with a number 'airspeed_m_s'")
        if not math.isclose(s["airspeed_m_s"], V[i], rel_tol=1e-9, abs_tol=1e-12):
            raise BadInput(f"{where}: airspeed_m_s {s['airspeed_m_s']:g} is not airspeeds_m_s[{i}] = {V[i]:g}")
        mp = s.get("min_power", None)
        if mp is None:
            continue
        where = f"{path}: key 'speeds[{i}].min_power'"
        if not isinstance(mp, dict):
            raise BadInput(f"{where}: expected an object or null")
        for key in ("collective_tilt_deg", "shaft_power_W", "theta_deg", "alpha_deg"):
            if not _is_number(mp.get(key)):
                raise BadInput(f"{where}: '{key}' is {json.dumps(mp.get(key))}, expected a finite number")
        sched.append((V[i], mp["collective_tilt_deg"], mp["shaft_power_W"], mp["theta_deg"], mp["alpha_deg"]))
    limits = {}
    for key in ("stall_speed_m_s", "top_speed_m_s"):
        v = get(key)
        if v is not None and not _is_number(v):
            raise BadInput(f"{path}: key '{key}': expected a number or null, got {json.dumps(v)}")
        limits[key] = v
    rules = c.get("rules") if isinstance(c.get("rules"), dict) else {}
    scan_all = c.get("scan_all", False) is True
    return {"vehicle": vehicle, "V": V, "T": T, "F": F, "schedule": np.array(sched, dtype=float).reshape(-1, 5),
            "scan_all": scan_all,
            "stall": limits["stall_speed_m_s"], "top": limits["top_speed_m_s"], "rules": rules}


def cell_edges(x):
    """Edges of the cells centred on the grid values x (midpoints; the end cells as wide as their neighbour)."""
    if len(x) == 1:
        return np.array([x[0] - 0.5, x[0] + 0.5])
    mid = (x[1:] + x[:-1]) / 2
    return np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])


def outline_segments(F, ve, te):
    """The boundary of the feasible cells: every cell side between a feasible and an infeasible cell (or
    the outside), as line segments in (V, δ). Exactly the grid's resolution: nothing is interpolated."""
    P = np.pad(F, 1)
    segs = []
    for i in range(F.shape[0]):
        for j in range(F.shape[1]):
            if not F[i, j]:
                continue
            if not P[i, j + 1]:      # the cell at the lower airspeed
                segs.append([(ve[i], te[j]), (ve[i], te[j + 1])])
            if not P[i + 2, j + 1]:  # the higher airspeed
                segs.append([(ve[i + 1], te[j]), (ve[i + 1], te[j + 1])])
            if not P[i + 1, j]:      # the lower tilt
                segs.append([(ve[i], te[j]), (ve[i + 1], te[j])])
            if not P[i + 1, j + 2]:  # the higher tilt
                segs.append([(ve[i], te[j + 1]), (ve[i + 1], te[j + 1])])
    return segs


def plot_corridor(c):
    from matplotlib.collections import LineCollection
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch
    from matplotlib.lines import Line2D

    V, T, F, sched = c["V"], c["T"], c["F"], c["schedule"]
    ve, te = cell_edges(V), cell_edges(T)
    fig, (ax, axp) = plt.subplots(2, 1, sharex=True, figsize=(8.4, 8.6), gridspec_kw={"height_ratios": [2.3, 1]},
                                  constrained_layout=True)
    fig.suptitle(f"{c['vehicle']}: conversion corridor", fontsize=14, fontweight="semibold")

    # Feasible grid points as filled cells (one cell per grid point), outlined along the cell sides.
    ax.pcolormesh(ve, te, np.ma.masked_where(~F.T, np.ones(F.T.shape)), cmap=ListedColormap([OI["sky"]]),
                  alpha=0.45, shading="flat", edgecolors="none", rasterized=False, zorder=1)
    ax.add_collection(LineCollection(outline_segments(F, ve, te), colors=OI["blue"], linewidths=1.3, zorder=2))
    if not F.any():
        ax.text(0.5, 0.5, "no feasible trim on this grid", transform=ax.transAxes, ha="center", va="center",
                fontsize=12, color="0.3")
    handles = [Patch(facecolor=OI["sky"], alpha=0.45, edgecolor=OI["blue"],
                     label=f"feasible trim ({_cells(V, T)})")]

    # δ = 90° (airplane mode: the rotors pull forward) dotted; the right axis names the two ends.
    ax.axhline(90, color="0.25", ls=(0, (1, 2)), lw=1.2, zorder=3)
    modes = ax.secondary_yaxis("right")
    modes.set_yticks([0, 90], ["hover\n(δ = 0°)", "airplane\n(δ = 90°)"], fontsize=9)
    modes.tick_params(length=0)

    # The min-power schedule δ_c*(V).
    if len(sched):
        ax.plot(sched[:, 0], sched[:, 1], "o-", color=OI["vermillion"], ms=4.5, lw=1.8, zorder=5)
        handles.append(Line2D([], [], marker="o", color=OI["vermillion"], ms=4.5, lw=1.8,
                              label="min-power schedule δ_c*(V)"))

    # The airplane trim's speed limits, on both panels.
    for key, name, style, color in (("stall", "stall speed", (0, (5, 3)), OI["purple"]),
                                    ("top", "top speed", (0, (6, 2, 1, 2)), OI["black"])):
        v = c[key]
        if v is None:
            continue
        for a in (ax, axp):
            a.axvline(v, color=color, ls=style, lw=1.4, zorder=4)
        # Centred above the line; right-aligned to it near the right edge, left-aligned near the left.
        frac = (v - ve[0]) / (ve[-1] - ve[0])
        ha, dx = ("right", -0.004) if frac > 0.85 else ("left", 0.004) if frac < 0.15 else ("center", 0)
        ax.text(v + dx * (ve[-1] - ve[0]), te[-1] + 0.025 * (te[-1] - te[0]), f"airplane {name}\n{v:.2f} m/s",
                color=color, fontsize=9, ha=ha, va="bottom", zorder=6,
                bbox={"boxstyle": "round,pad=0.2", "facecolor": "white", "edgecolor": "none", "alpha": 0.9})

    ax.set_xlim(ve[0], ve[-1])
    ax.set_ylim(te[0], te[-1] + 0.14 * (te[-1] - te[0]))
    ax.set_ylabel("collective tilt δ_c = (δ_l + δ_r)/2 [deg]")
    ax.set_yticks(np.arange(0, te[-1] + 1, 15) if te[0] >= -15 else ax.get_yticks())
    ax.grid(True, alpha=0.3, zorder=0)
    ax.set_axisbelow(True)
    ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=len(handles), fontsize=9.5,
              frameon=False)

    # The min-power shaft power P(V), and its ratio to hover's.
    if len(sched):
        axp.plot(sched[:, 0], sched[:, 2], "o-", color=OI["vermillion"], ms=4.5, lw=1.8, zorder=5)
        hover = sched[0, 2] if sched[0, 0] == 0 else None
        if hover:
            axp.axhline(hover, color="0.35", ls=(0, (1, 2)), lw=1.1)
            axp.text(ve[0] + 0.62 * (ve[-1] - ve[0]), hover, f"hover {hover:.1f} W", ha="center", va="bottom",
                     fontsize=9, color="0.25")
            sec = axp.secondary_yaxis("right", functions=(lambda p: p / hover, lambda r: r * hover))
            sec.set_ylabel("P / P_hover")
        k = int(np.argmin(sched[:, 2]))
        note = f"least {sched[k, 2]:.1f} W at {sched[k, 0]:g} m/s" + (f" ({sched[k, 2] / hover:.2f} × hover)" if hover else "")
        right = (sched[k, 0] - ve[0]) / (ve[-1] - ve[0]) > 0.6  # near the right edge: the note to the left
        axp.annotate(note, (sched[k, 0], sched[k, 2]), xytext=(-14 if right else 14, -10), textcoords="offset points",
                     ha="right" if right else "left", va="top", fontsize=9,
                     arrowprops={"arrowstyle": "-", "color": "0.4", "lw": 0.8})
        axp.set_ylim(0, max(sched[:, 2]) * 1.15)
    axp.set_ylabel("min-power shaft\npower P = Σ Q_i ω_i [W]")
    axp.set_xlabel("airspeed V [m/s]")
    axp.grid(True, alpha=0.3)
    r = c["rules"]
    if r:
        fig.get_layout_engine().set(rect=(0, 0.03, 1, 0.97))
        fig.text(0.01, 0.004, _rules_text(r, c["scan_all"]), fontsize=8, color="0.3", ha="left", va="bottom",
                 wrap=True)
    return fig


def _cells(V, T):
    """What a shaded cell is: "1 m/s × 1° grid cells" on a uniform grid."""
    dv, dt = np.diff(V), np.diff(T)
    if len(dv) and len(dt) and np.allclose(dv, dv[0]) and np.allclose(dt, dt[0]):
        return f"{dv[0]:g} m/s × {dt[0]:g}° grid cells"
    return "one cell per grid point"


def _rules_text(r, scan_all):
    parts = []
    if _is_number(r.get("residual_max")):
        parts.append(f"residual ≤ {r['residual_max']:g}")
    if _is_number(r.get("theta_max_deg")):
        parts.append(f"|θ| ≤ {r['theta_max_deg']:g}°")
    if _is_number(r.get("phi_max_deg")):
        parts.append(f"|φ| ≤ {r['phi_max_deg']:g}°")
    parts.append("inputs in range")
    if _is_number(r.get("stall_margin_deg")):
        frac = r.get("wing_weight_fraction")
        parts.append(f"α ≤ α₀ − {r['stall_margin_deg']:g}°"
                     + (f" where the wing could carry {frac:.0%} of the weight" if _is_number(frac) else ""))
    how = ("every grid point solved" if scan_all else
           "each airspeed solved outwards from its min-power tilt up to the first infeasible tilt on each side")
    return "Feasible (VTOL_SPEC §5): level trim, " + ", ".join(parts) + f"; {how}."


def main(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dir", help="run directory with trajectory.csv (from `tiltrotor simulate -o DIR`) and/or "
                               "corridor.json (from `tiltrotor corridor -o DIR`)")
    p.add_argument("-o", "--output", help="where to write the figures (default DIR/plots)")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")
    a = p.parse_args(argv)
    expected = "expected a run directory from `tiltrotor simulate -o DIR` or `tiltrotor corridor -o DIR`"
    if not os.path.isdir(a.dir):
        raise BadInput(f"'{a.dir}' is not a directory ({expected})")
    csv = os.path.join(a.dir, "trajectory.csv")
    corridor_json = os.path.join(a.dir, "corridor.json")
    have_csv, have_corridor = os.path.isfile(csv), os.path.isfile(corridor_json)
    if not have_csv and not have_corridor:
        raise BadInput(f"'{a.dir}' has no trajectory.csv and no corridor.json ({expected})")
    # Every input is read and checked before the first figure is written.
    cols = corridor = None
    if have_csv:
        cols = read_csv(csv)
        need(cols, ["t", "x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r",
                    "omega_l", "omega_r", "omega_b", "delta_l", "delta_r"], csv)
        if has_wing(cols):
            need(cols, AIR_DATA_COLUMNS, csv)
    summary = read_summary(os.path.join(a.dir, "summary.json")) if have_csv else {}
    if have_corridor:
        corridor = load_corridor(corridor_json)
    outdir = a.output or os.path.join(a.dir, "plots")
    os.makedirs(outdir, exist_ok=True)
    load_matplotlib()
    written = []
    if cols is not None:
        for stem, fig in run_figures(cols, run_title(summary, a.dir), actuator_limits(summary)):
            save(fig, outdir, stem, written)
    if corridor is not None:
        save(plot_corridor(corridor), outdir, "corridor", written)
    if not a.quiet:
        print(f"wrote {len(written)} figures to {outdir}: "
              + ", ".join(sorted({os.path.splitext(os.path.basename(w))[0] for w in written})) + " (.png, .svg)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BadInput as e:
        print(f"tiltrotor: error: {e}", file=sys.stderr)
        sys.exit(2)
    except Exception as e:  # noqa: BLE001 - report any failure with exit code 1 like the CLI
        print(f"tiltrotor: plot failed: {type(e).__name__}: {e}", file=sys.stderr)
        sys.exit(1)
