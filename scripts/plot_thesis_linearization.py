#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots of examples/thesis_linearization.cpp's CSVs (docs/successive-linearization.md).

    /usr/bin/python3 scripts/plot_thesis_linearization.py DIR

reads DIR/thesis_fig5_8.csv, DIR/errors.csv and DIR/drone_rate_study.csv and writes
DIR/thesis_fig5_8.{png,svg} (the thesis's figures 5-8: f(t) = e^t sin 5t and its tangent-line
approximation restarted every T) and DIR/drone_rate_study.{png,svg} (error of the
successive-linearization simulator versus its rate, log-log, with a slope -2 reference line).
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Columns of a CSV with a header line, as a dict of float arrays."""
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    return {name: data[name] for name in data.dtype.names}


def save(fig, stem):
    for ext in ("png", "svg"):
        fig.savefig(f"{stem}.{ext}", dpi=150)
    plt.close(fig)


def broken_at_restarts(t, y, T):
    """Insert NaN before every restart t_k = kT (k ≥ 1), so each tangent segment is drawn alone."""
    per = int(round(T / (t[1] - t[0])))
    idx = np.arange(per, len(t), per)
    return np.insert(t, idx, np.nan), np.insert(y, idx, np.nan)


def plot_thesis_figures(d):
    fig_data = read_csv(d / "thesis_fig5_8.csv")
    errors = read_csv(d / "errors.csv")
    t, f = fig_data["t_s"], fig_data["f"]
    periods = errors["period_s"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True, sharey=True, constrained_layout=True)
    labels = ["Fig. 5", "Fig. 6", "Fig. 7", "Fig. 8 (continuous limit)"]
    for ax, T, err, label in zip(axes.flat, periods, errors["tangent_max_error"], labels):
        ax.plot(t, f, color="black", lw=1.5, label=r"$f(t) = e^{t}\sin 5t$")
        ax.plot(*broken_at_restarts(t, fig_data[f"tangent_T{T:g}s"], T), color="tab:red", lw=1.0,
                label=r"tangent $f(t_k) + f'(t_k)\,(t - t_k)$")
        n = int(round(3 / T))
        if n <= 50:  # mark the linearization instants t_k = kT
            tk = np.arange(n + 1) * T
            ax.plot(tk, np.exp(tk) * np.sin(5 * tk), "o", ms=3, color="tab:red", label=r"linearization instants $t_k$")
        ax.set_title(f"{label}: T = {T:g} s, i.e. {1 / T:.2f} Hz\nmax |tangent − f| = {err:.3g}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    for ax in axes[:, 0]:
        ax.set_ylabel("f(t) (dimensionless)")
    fig.suptitle("Pessoa (2017) figs 5–8 redone: the tangent line restarted on the true curve every T.\n"
                 "The error is a Taylor remainder, ≤ ½ max|f''| T²: the period T must be small "
                 "(this is not aliasing).", fontsize=11)
    save(fig, d / "thesis_fig5_8")


def plot_drone_study(d):
    s = read_csv(d / "drone_rate_study.csv")
    rate = s["linearization_rate_hz"]
    fig, ax = plt.subplots(figsize=(7.5, 5.5), constrained_layout=True)
    ax.loglog(rate, s["max_error"], "o-", color="tab:blue", label="ideal actuators (12-state, u held)")
    ax.loglog(rate, s["max_error_actuators"], "s--", color="tab:orange",
              label="actuator dynamics (17-state, coupled)")
    # Slope −2 reference, drawn 3× above the ideal run's 100 Hz point so that it stays visible.
    i = int(np.argmin(np.abs(rate - 100)))
    ref = 3 * s["max_error"][i] * (rate / rate[i]) ** -2
    ax.loglog(rate, ref, ":", color="gray", lw=2, label=r"slope $-2$ reference (error $\propto T^2$)")
    orders = s["observed_order"][1:]
    ax.text(0.03, 0.05, f"observed order (ideal): {np.nanmin(orders):.2f} to {np.nanmax(orders):.2f}",
            transform=ax.transAxes)
    inverse = lambda v: 1 / np.maximum(v, 1e-12)  # rate <-> period; matplotlib also probes 0
    top = ax.secondary_xaxis("top", functions=(inverse, inverse))
    top.set_xlabel("linearization period T [s]")
    ax.set_xlabel("linearization rate 1/T [Hz]")
    ax.set_ylabel(r"max$_k$ $\|x(t_k) - x_{\mathrm{DOPRI}}(t_k)\|_\infty$ [SI: m, m/s, rad, rad/s]")
    ax.set_title("Successive linearization on the drone (MODEL_SPEC AT-11 manoeuvre, 1 s);\n"
                 "reference: Dormand–Prince 5(4), rtol = atol = 1e-12; error over the 10 Hz samples", fontsize=10)
    ax.grid(which="both", alpha=0.3)
    ax.legend()
    save(fig, d / "drone_rate_study")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_thesis_linearization.py DIR")
    d = Path(sys.argv[1])
    plot_thesis_figures(d)
    plot_drone_study(d)
    print(f"wrote {d}/thesis_fig5_8.png/.svg and {d}/drone_rate_study.png/.svg")


if __name__ == "__main__":
    main()
