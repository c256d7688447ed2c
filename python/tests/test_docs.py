# SPDX-License-Identifier: GPL-3.0-or-later
# The user-task pages of docs/ run as tests (issue 5 §6: "each page runs as a test, so the docs
# cannot rot"). The convention, for every page in PAGES:
#
# * every ```sh block is executed: each non-empty, non-comment line (with `\` continuations) is one
#   command, run by bash (`-o pipefail`) in a scratch directory that holds the symlinks `configs`,
#   `scripts` and `examples` to the source tree, with `tiltrotor` on PATH meaning the freshly built
#   CLI and `python3` meaning /usr/bin/python3, PYTHONPATH pointing at the built module. It must exit
#   0, or non-zero in a block fenced ```sh expect-fail;
# * a ```python block is run as one script by that python3, a ```matlab block as one script by
#   octave-cli (with `pkg load control`; `plot(` lines are left out, there is no display), in the
#   same directory and in page order, so they read what the commands before them wrote;
# * ```text, ```console and every other fence are not run (output examples, formulas, C++, YAML);
# * afterwards the page's check (CHECKS below) compares what the page states (files, numbers,
#   verdicts, messages) with what the commands wrote and printed.
#
# A page that does not exist yet (docs/report.md comes from another branch) is skipped with a
# message; a page with ```matlab blocks is skipped when octave-cli is not installed.
import csv
import json
import math
import os
import re
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from conftest import CLI, SOURCE_DIR

PAGES = ["simulate.md", "trim.md", "linearize.md", "CONTROL.md", "python.md", "matlab.md", "report.md",
         "airplane.md", "corridor.md", "ardupilot.md", "thesis-open-loop.md", "editors.md",
         "successive-linearization.md", "PERFORMANCE.md"]
# The other pages, and why this test does not run them: none has a block to run (checked below).
NOT_RUN = {
    "thesis-reproduction.md": "run by tests/unit/docs/test_thesis_reproduction.cpp (every command and value)",
    **{page: "reference: no command to run (synopses and examples are ```text or ```yaml)"
       for page in ("ARCHITECTURE.md", "analyze.md", "control-lqr.md", "control-nonlinear.md",
                    "control-px4-style.md", "limits.md", "model.md", "notation.md", "references.md", "sweep.md")},
}
# Debian's, with numpy and scipy (docs/python.md); test_pip.py runs the pages with a venv's instead.
PYTHON = os.environ.get("TILTROTOR_DOCS_PYTHON", "/usr/bin/python3")
TIMEOUT_S = 300              # per command; the slowest (the whole benchmark) takes a few seconds

FENCE = re.compile(r"^```(\S*)[ \t]*([^\n]*)\n(.*?)^```[ \t]*$", re.S | re.M)


@dataclass
class Block:
    lang: str    # sh, python, matlab, text, ...
    flags: str   # "expect-fail" or empty
    body: str
    line: int    # of the opening fence, 1-based


def blocks(text):
    return [Block(m.group(1), m.group(2).strip(), m.group(3), text.count("\n", 0, m.start()) + 1)
            for m in FENCE.finditer(text)]


def commands(body):
    """The commands of a ```sh block: one per non-empty, non-comment line, `\\` joining lines."""
    out, pending = [], ""
    for line in body.splitlines():
        if line.rstrip().endswith("\\"):
            pending += line.strip()[:-1].strip() + " "
            continue
        cmd, pending = (pending + line.strip()).strip(), ""
        if cmd and not cmd.startswith("#"):
            out.append(cmd)
    assert not pending, f"a `\\` continuation at the end of the block: {pending!r}"
    return out


def octave_available():
    return shutil.which("octave-cli") is not None


def bare(cmd):
    """A command without its trailing `# comment`."""
    return re.sub(r"\s+#\s.*$", "", cmd)


@dataclass
class Run:
    """One page, executed: where (dir), and what each command and script printed, in page order."""
    name: str
    text: str
    dir: Path
    outputs: list = field(default_factory=list)  # (label, Block, CompletedProcess); label: the command or LANG@LINE

    def proc(self, cmd):
        """The run of the command `cmd` (as on the page, without its trailing comment)."""
        found = [p for c, b, p in self.outputs if b.lang == "sh" and bare(c) == cmd]
        assert len(found) == 1, f"docs/{self.name}: {len(found)} commands `{cmd}`"
        return found[0]

    def out(self, cmd):
        return self.proc(cmd).stdout

    def script_out(self, lang, marker):
        """The stdout of the one ```python or ```matlab block whose text contains `marker`."""
        found = [p for c, b, p in self.outputs if b.lang == lang and marker in b.body]
        assert len(found) == 1, f"docs/{self.name}: {len(found)} {lang} blocks with {marker!r}"
        return found[0].stdout

    def stated(self, pattern, group=1):
        """A number the page states: the first match of `pattern` in the page text."""
        m = re.search(pattern, self.text, re.S)
        assert m, f"docs/{self.name} no longer states {pattern!r}"
        return float(m.group(group).replace("−", "-"))


def run_page(name, tmp_path):
    path = SOURCE_DIR / "docs" / name
    if not path.exists():
        pytest.skip(f"docs/{name} does not exist (yet): nothing to run")
    text = path.read_text()
    page = blocks(text)
    indented = re.findall(r"^[ \t]+```(?:sh|python|matlab)\b.*$", text, re.M)
    assert not indented, f"docs/{name}: indented fences are not run, write them at the line start: {indented}"
    if any(b.lang == "matlab" for b in page) and not octave_available():
        pytest.skip(f"docs/{name} has MATLAB blocks and octave-cli is not installed (scripts/setup.sh installs it)")
    work, bin_dir = tmp_path / "work", tmp_path / "bin"
    work.mkdir()
    bin_dir.mkdir()
    for d in ("configs", "scripts", "examples"):
        (work / d).symlink_to(SOURCE_DIR / d)
    (work / "build").symlink_to(Path(CLI).resolve().parents[1])  # the build tree under test (its bin/tiltrotor)
    (bin_dir / "tiltrotor").symlink_to(Path(CLI).resolve())
    # A wrapper, not a symlink: a venv's python finds its venv from the path it is started by.
    (bin_dir / "python3").write_text(f'#!/bin/sh\nexec "{PYTHON}" "$@"\n')
    (bin_dir / "python3").chmod(0o755)
    env = {**os.environ, "PATH": f"{bin_dir}:{os.environ.get('PATH', '/usr/bin:/bin')}",
           "PYTHONPATH": os.environ.get("PYTHONPATH", str(SOURCE_DIR / "build" / "python")),
           "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg", "PYTHONDONTWRITEBYTECODE": "1"}
    run = Run(name, text, work)

    def execute(label, block, argv, expect_fail=False, stdin=None):
        p = subprocess.run(argv, cwd=work, env=env, input=stdin, capture_output=True, text=True, timeout=TIMEOUT_S)
        failed = p.returncode != 0
        assert failed == expect_fail, (f"docs/{name}: `{label}` exited {p.returncode}"
                                       f"{' (expected to fail)' if expect_fail else ''}:\n{p.stdout}\n{p.stderr}")
        run.outputs.append((label, block, p))

    for b in page:
        where = f"docs/{name}:{b.line}"
        if b.lang == "sh":
            assert b.flags in ("", "expect-fail"), f"{where}: unknown sh flag {b.flags!r}"
            cmds = commands(b.body)
            assert cmds, f"{where}: an sh block without a command (fence it ```text)"
            for c in cmds:
                execute(c, b, ["bash", "-o", "pipefail", "-c", c], expect_fail=b.flags == "expect-fail")
        elif b.lang == "python":
            execute(f"python@{b.line}", b, [PYTHON, "-"], stdin=b.body)
        elif b.lang == "matlab":
            code = "\n".join(line for line in b.body.splitlines() if not line.lstrip().startswith("plot("))
            execute(f"matlab@{b.line}", b, ["octave-cli", "-q", "--no-history", "--no-init-file", "--eval",
                                         "pkg load control\n" + code])
    return run


def near(got, stated, digits, what):
    """`stated` is `got` printed with `digits` decimals: they agree to one unit of the last digit
    (half a unit for the rounding, and as much again for a last bit that may differ on another CPU
    and flip the rounding)."""
    assert abs(got - stated) <= 10.0 ** -digits, f"{what}: the page states {stated}, the command gives {got}"


def csv_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


# ---- the page-specific checks ------------------------------------------------------------------


def check_simulate(run):
    d = run.dir / "results" / "tt1-open-loop"
    for f in ("trajectory.csv", "trajectory.mat", "summary.json"):
        assert (d / f).exists(), f
    # The printed lines are the ones the page shows.
    assert run.out("tiltrotor simulate configs/scenarios/tt1-open-loop.yaml -o results/tt1-open-loop") in run.text
    s = json.loads((d / "summary.json").read_text())
    assert s["status"] == "completed"
    assert s["samples"] == run.stated(r"at 100 Hz, (\d+) samples")
    roll = run.dir / "results" / "roll30"
    m = json.loads((roll / "summary.json").read_text())["metrics"]
    assert m["stable"] is True
    near(m["settle_time_s"], run.stated(r"it settles after\s+([\d.]+) s"), 2, "settle time")
    near(m["final_position_error_m"] * 1e6, run.stated(r"ends ([\d.]+) µm from the set point"), 1, "final error")
    assert "ref_x_N" in (roll / "trajectory.csv").read_text().split("\n", 1)[0].split(",")
    # Provenance: the page's script prints the version and commit, the command, and the files read.
    version, commit, command = run.script_out("python", '["provenance"]').splitlines()[0].split(" ", 2)
    assert re.fullmatch(r"\d+\.\d+\.\d+", version) and re.fullmatch(r"[0-9a-f]{12}|no-git", commit)
    assert command == "simulate configs/scenarios/hover-recovery-roll30.yaml -o results/roll30"
    assert run.script_out("python", '["provenance"]').splitlines()[1] == str(
        ["configs/scenarios/hover-recovery-roll30.yaml", "configs/vehicles/tt1.yaml", "configs/controllers/lqr.yaml"])
    # Its figures: the printed line the page shows, the title it names, the error axis, TT-1's limits.
    assert run.out("tiltrotor plot results/roll30") in run.text
    svg = (roll / "plots" / "position.svg").read_text()
    assert "hover-recovery-roll30: position (NED)" in svg and "position error [m]" in svg
    assert "limits 0 / 1171 rad/s" in (roll / "plots" / "rotor_speeds.svg").read_text()
    # From a state and an input, 2 s at 100 Hz, rotors stopped: it drops, less than in vacuum.
    z = np.genfromtxt(run.dir / "results" / "drop" / "trajectory.csv", delimiter=",", names=True)["z"]
    assert len(z) == 201
    near(z[-1] - z[0], run.stated(r"it has dropped ([\d.]+) m"), 2, "drop")
    assert z[-1] - z[0] < run.stated(r"g t²/2 = ([\d.]+) m") == pytest.approx(9.80665 * 2**2 / 2, abs=0.005)
    # Integrators: the largest logged-position difference to 0.1-ms RK4 of 1-ms RK4 and 1-ms Heun.
    runs = {k: np.genfromtxt(run.dir / "results" / f"roll30-{k}" / "trajectory.csv", delimiter=",", names=True)
            for k in ("rk4", "heun", "fine")}
    def max_difference(k):
        return max(np.sqrt(sum((runs[k][c] - runs["fine"][c]) ** 2 for c in "xyz")))
    near(max_difference("rk4") * 1e9, run.stated(r"differ by at most\s+([\d.]+) nm"), 1, "rk4 difference")
    near(max_difference("heun") * 1e6, run.stated(r"Heun run by at most ([\d.]+) µm"), 1, "heun difference")
    summaries = {k: json.loads((run.dir / "results" / f"roll30-{k}" / "summary.json").read_text()) for k in runs}
    assert summaries["heun"]["integrator"] == "heun" and summaries["rk4"]["integrator"] == "rk4"
    assert summaries["heun"]["metrics"]["stable"] and summaries["rk4"]["metrics"]["stable"]
    for k in ("rk4", "heun"):
        near(summaries[k]["metrics"]["settle_time_s"], run.stated(r"both settle after the same ([\d.]+) s"), 2, k)
    p = run.proc("tiltrotor simulate configs/scenarios/does-not-exist.yaml -o results/nothing")
    assert p.returncode == 2 and "does not exist" in p.stderr
    assert not (run.dir / "results" / "nothing").exists()


def check_trim(run):
    hover = json.loads(run.out("tiltrotor trim --vehicle configs/vehicles/tt1.yaml"))
    assert hover["residual"] < 1e-12 and hover["objective"] == "level fuselage (theta = 0)"
    # The 8 m/s example: the page's JSON (full doubles) against the command. The solver stops at a
    # residual of ~1e-15, so another CPU (FMA, vector width) moves the values by ~1e-13 relative.
    stated = json.loads(re.search(r"```json\n(.*?)```", run.text, re.S).group(1))
    got = json.loads(run.out("tiltrotor trim --vehicle configs/vehicles/tt1.yaml --airspeed 8"))
    for key in ("input", "state", "thrust_N", "virtual_input_N", "xdot"):
        np.testing.assert_allclose(got[key], stated[key], rtol=1e-9, atol=1e-12, err_msg=key)
    assert (got["objective"], got["fixed"]) == (stated["objective"], stated["fixed"])
    # "the nacelles tilt forward by 5.1° (left) and 8.9° (right)", "X_l + X_r = 0.800 N"
    near(math.degrees(got["input"][3]), run.stated(r"tilt forward by ([\d.]+)° \(left\)"), 1, "left tilt")
    near(math.degrees(got["input"][4]), run.stated(r"and ([\d.]+)° \(right\)"), 1, "right tilt")
    v = got["virtual_input_N"]
    near(v[0] + v[2], run.stated(r"X_l \+ X_r = ([\d.]+) N"), 3, "forward thrust")
    # The spec-example hover: AT-5's v* and u*, stated in full.
    spec = json.loads(run.out("tiltrotor trim --vehicle configs/vehicles/spec-example.yaml"))
    for key in ("virtual_input_N", "input"):
        listed = re.search(rf"`{key}` = \[([^\]]*)\]", run.text).group(1)
        np.testing.assert_allclose(spec[key], [float(x.replace("−", "-")) for x in listed.split(",")],
                                   rtol=1e-9, atol=1e-12, err_msg=key)
    # Every failure the page runs prints the message the page shows, with the documented exit code.
    failed = [(c, p) for c, b, p in run.outputs if b.flags == "expect-fail"]
    assert len(failed) == 5
    for c, p in failed:
        assert p.stderr.strip() in run.text.split("\n"), f"`{c}` printed a message the page does not show:\n{p.stderr}"
        no_trim = p.stderr.startswith("tiltrotor: run failed: ")
        assert p.returncode == (1 if no_trim else 2), c       # 1: no trim exists; 2: bad input


def check_linearize(run):
    lm = json.loads((run.dir / "spec-hover.json").read_text())
    A = np.array(lm["A"])
    assert A.shape == (12, 12) and lm["point"] == "trim" and lm["form"] == "euler"
    # "The gyroscopic block has eigenvalues 0 and ±0.5414i": the rate block J^-1 [H_r]x of A.
    ev = np.linalg.eigvals(A[9:12, 9:12])
    stated = run.stated(r"eigenvalues 0 and ±([\d.]+)i")
    np.testing.assert_allclose(ev.real, 0, atol=1e-12)
    np.testing.assert_allclose(sorted(ev.imag), [-stated, 0, stated], atol=1e-4)  # printed to 4 decimals
    # The actuator form in hover.mat: A17[12:15, 12:15] = -1/tau_down, 25 ms by the page.
    m = pytest.importorskip("scipy.io").loadmat(run.dir / "hover.mat")
    assert m["A"].shape == (17, 17) and m["C"].shape == (18, 17)   # outputs: the 17 states and h
    tau_down = run.stated(r"\((\d+) ms against [\d.]+ ms for the shipped vehicles\)") / 1000
    np.testing.assert_allclose(np.diag(m["A"])[12:15], -1 / tau_down, rtol=1e-12)
    assert run.script_out("python", "loadmat").split() == ["(17,", "17)", "omega_l"]
    assert "ans = omega_l" in run.script_out("matlab", "state_names{13}")


def check_control(run):
    s = json.loads((run.dir / "results" / "roll30" / "summary.json").read_text())
    assert s["controller"] == "lqr" and s["metrics"]["stable"] is True
    # Two controllers compared in the wind: the RMS errors the page states.
    wind = {r["controller"]: r for r in csv_rows(run.dir / "results" / "wind" / "evaluation.csv")}
    rms = lambda c: float(wind[c]["rms_position_error_m"])
    near(rms("lqi"), run.stated(r"an RMS\s+position error of ([\d.]+) m"), 3, "lqi in wind")
    near(rms("lqr"), run.stated(r"an RMS\s+position error of [\d.]+ m against ([\d.]+) m"), 3, "lqr in wind")
    # The design of one's own against lqr on the 10 m step.
    mine = {r["controller"]: r for r in csv_rows(run.dir / "results" / "mine" / "evaluation.csv")}
    assert set(mine) == {"lqr", "lqr-tight"} and all(r["stable"] == "true" for r in mine.values())
    for i, c in enumerate(("lqr-tight", "lqr")):
        near(float(mine[c]["settle_time_s"]), run.stated(r"settles in ([\d.]+) s instead of ([\d.]+) s", 1 + i), 2, c)
        near(float(mine[c]["max_attitude_deg"]), run.stated(r"peak attitude of ([\d.]+)°\s+instead of ([\d.]+)°", 1 + i), 1, c)
    near(100 * float(mine["lqr-tight"]["saturation_fraction"]), run.stated(r"saturating ([\d.]+) % of the updates"), 1, "saturation")
    # The whole benchmark: every shipped controller on every closed-loop scenario (its table is
    # checked by CliEvaluate.TheBenchmarkMeetsItsAcceptanceAndMatchesDocsControl, not here).
    d = run.dir / "results" / "evaluation"
    for f in ("evaluation.csv", "evaluation.mat", "evaluation.md"):
        assert (d / f).exists(), f
    rows = csv_rows(d / "evaluation.csv")
    hover = [r for r in rows if not r["scenario"].startswith("vtol-")]
    multicopter = {r["controller"] for r in hover}  # px4-style needs a wing: not on TT-1
    assert multicopter == {p.stem for p in (SOURCE_DIR / "configs" / "controllers").glob("*.yaml")} - {"px4-style"}
    assert len(multicopter) == run.stated(r"the (\d+) controllers that fly a multicopter × \d+ hover")
    assert len(hover) == len(multicopter) * run.stated(r"fly a multicopter × (\d+) hover")
    missions = {r["scenario"] for r in rows if r["scenario"].startswith("vtol-")}
    assert len(missions) == run.stated(r"and the (\d+) VTOL\s+mission scenarios")
    assert len(rows) == run.stated(r"— (\d+) runs, ≈")
    printed = re.search(r"prints `(\d+ of \d+ runs stable)`", run.text).group(1)
    assert printed == f"{sum(r['stable'] == 'true' for r in rows)} of {len(rows)} runs stable"
    assert run.out("tiltrotor evaluate -o results/evaluation").startswith(printed)
    # The VTOL mission: the leg table's numbers are the run's.
    mission = json.loads((run.dir / "results" / "vtol-mission" / "summary.json").read_text())["mission"]
    legs = {l["type"]: l for l in mission["legs"]}
    near(legs["transition"]["altitude_loss_m"], run.stated(r"\| transition \(0 → 16 m/s\) \| \*\*([\d.]+) m"), 2, "loss")
    near(legs["back-transition"]["altitude_loss_m"], run.stated(r"\| back-transition [^|]*\| \*\*([\d.]+) m"), 2, "loss")
    near(legs["back-transition"]["max_alpha_deg"], run.stated(r"\| back-transition [^|]*\|[^|]*\| ([\d.]+)°"), 1, "alpha")
    near(legs["back-transition"]["stall_margin_deg"], run.stated(r"\| back-transition [^|]*\|[^|]*\| [\d.]+° \(\*\*([\d.]+)°"), 1, "margin")
    near(legs["cruise"]["mean_power_W"], run.stated(r"\| cruise [^|]*\|[^|]*\|[^|]*\| ([\d.]+) W"), 1, "cruise power")
    near(legs["hover"]["mean_power_W"], run.stated(r"\| hover \|[^|]*\|[^|]*\| ([\d.]+) W"), 1, "hover power")
    near(legs["cruise"]["energy_per_km_J"] / 1000, run.stated(r"\| cruise [^|]*\|[^|]*\|[^|]*\|[^|]*\| ([\d.]+) kJ"), 2, "per km")
    near(mission["landing_error_m"] * 1000, run.stated(r"The landing error is ([\d.]+) mm"), 1, "landing error")
    near(mission["touchdown_speed_m_s"], run.stated(r"the touchdown speed ([\d.]+) m/s"), 2, "touchdown")
    # The missions in wind, with a fault, by both mission controllers: each row of the page's table
    # is the benchmark's evaluation.csv row ("–" where the CSV has NaN).
    ev = {(r["controller"], r["scenario"]): r for r in rows}
    cells = [("transition_loss_m", 2, 1), ("back_transition_loss_m", 2, 1), ("stall_margin_deg", 1, 1),
             ("landing_error_m", 3, 1), ("touchdown_speed_m_s", 2, 1), ("cruise_energy_per_km_J", 2, 1e-3)]
    table = [[c.strip() for c in line.strip().strip("|").split("|")]
             for line in run.text.splitlines() if re.match(r"\| `vtol-mission[\w-]*` \| [\w-]+ \|", line)]
    assert {(t[1], t[0].strip("`")) for t in table} == {k for k in ev if k[1].startswith("vtol-mission")}, table
    for name, controller, *stated in table:
        for (col, digits, scale), text in zip(cells, stated):
            got = float(ev[(controller, name.strip("`"))][col]) * scale
            if text == "–":
                assert math.isnan(got), f"{controller} {name} {col}: the page has –, the CSV {got}"
            else:
                near(got, float(re.match(r"(−?[\d.]+)", text).group(1).replace("−", "-")), digits,
                     f"{controller} {name} {col}")
    ev = {r["scenario"]: r for r in rows if r["controller"] in ("lqr", "lqr-corridor")}
    # Cruise on the wing against the multicopter on the same track.
    mc, wing = (float(ev[s]["cruise_energy_per_km_J"]) / 1000 for s in ("vtol-multicopter-5ms", "vtol-mission"))
    near(mc, run.stated(r"its cruise takes ([\d.]+) kJ per km"), 1, "multicopter per km")
    near(wing, run.stated(r"kJ per km against\s+([\d.]+) kJ on the wing"), 2, "wing per km")
    near(mc / wing, run.stated(r"on the wing at 16 m/s, ([\d.]+) times"), 1, "ratio")
    near(legs["cruise"]["mean_power_W"], run.stated(r"cruise's mean shaft power, ([\d.]+) W"), 1, "cruise power")


def check_python(run):
    assert "simulate(scenario, commands=None)" in run.out('python3 -c "import tiltrotor; help(tiltrotor.simulate)"')
    # The LQR snippet prints "completed <final position error>", "< 0.05 m" by the page.
    status, err = run.script_out("python", "solve_continuous_are").split()
    assert status == "completed" and float(err) < run.stated(r"# completed, < ([\d.]+) m")
    assert (run.dir / "results" / "lqr" / "trajectory.mat").exists()
    assert (run.dir / "results" / "lqr-hover" / "trajectory.csv").exists()
    # The closed-loop snippet prints what its comments say.
    lines = run.script_out("python", "hover-recovery-roll30").splitlines()
    comments = re.findall(r"# (completed True [\d.]+(?: [\d.]+)?)\n", run.text)
    assert len(lines) == 3 and len(comments) == 2, (lines, comments)
    for line, comment in zip(lines, comments):
        got, stated = line.split(), comment.split()
        assert got[:2] == stated[:2] == ["completed", "True"]
        near(float(got[2]), float(stated[2]), 2, "settle time")
        if len(stated) > 3:
            near(float(got[3]), float(stated[3]), 4, "final position error")
    stated = re.search(r"# (<dict>:.*?); \.\.\.\n", run.text).group(1)
    assert lines[2].startswith(stated), lines[2]
    # VecEnv: the 64 randomised vehicles of the numpy-policy example all end within 1 m.
    m = re.fullmatch(r"64 vehicles, mass x([\d.]+) to x([\d.]+): worst final error ([\d.]+) m",
                     run.script_out("python", "tiltrotor.VecEnv(").strip())
    assert m and float(m.group(1)) < 1 < float(m.group(2)) and float(m.group(3)) < 1.0, m
    # The step-by-step controller: as many updates as the page says, and the same flight as simulate.
    out = run.script_out("python", "Controller.for_scenario").strip()
    updates = int(run.stated(r"# \.\.\. (\d+) updates; same as simulate"))
    assert out.endswith(f"{updates} updates; same as simulate: True"), out


def check_matlab(run):
    for f in ("results/tt1-open-loop/trajectory.mat", "hover.mat", "results/evaluation/evaluation.mat"):
        assert (run.dir / f).exists(), f
    out = run.script_out("matlab", "rotor_gyroscopic_My_B")
    assert re.search(r"ans = 1\b", out), out                  # isequal(data(:, j), rotor_gyroscopic_My_B)
    assert re.search(r"K =\n", run.script_out("matlab", "lqr(")), "the LQR gain is printed"
    # The evaluation block, against evaluation.csv: the best RMS tracker, the stable count and the
    # runs that never settled.
    out = run.script_out("matlab", "evaluation.mat")
    rows = csv_rows(run.dir / "results" / "evaluation" / "evaluation.csv")
    best = min(rows, key=lambda r: float(r["rms_position_error_m"]))
    m = re.search(r"best: (\S+) on (\S+), ([\d.]+) m RMS", out)
    assert m, out
    assert (m.group(1), m.group(2)) == (best["controller"], best["scenario"])
    near(float(m.group(3)), float(best["rms_position_error_m"]), 4, "best RMS")
    stated = re.search(r"% best: (\S+) on (\S+), ([\d.]+) m RMS", run.text)
    assert stated.group(1, 2) == m.group(1, 2)
    near(float(m.group(3)), float(stated.group(3)), 4, "best RMS (the page)")
    stable = f"stable runs: {sum(r['stable'] == 'true' for r in rows)} of {len(rows)}"
    assert stable in out and f"% {stable}\n" in run.text, out
    never = sorted(r["scenario"] for r in rows if r["settle_time_s"] == "nan")
    assert sorted(re.findall(r"\[\d+,\d+\] = (\S+)", out)) == never, out


def check_report(run):
    # docs/report.md comes from another branch: its commands ran (above); that it runs one is all
    # this runner knows about it.
    assert any(b.lang == "sh" for _, b, _ in run.outputs), "docs/report.md runs no command"


def check_airplane(run):
    cruise, mp, hover, lin = (json.loads((run.dir / f).read_text())
                              for f in ("cruise.json", "min-power.json", "hover.json", "cruise-lin.json"))
    assert cruise["feasible"] and mp["feasible"] and hover["feasible"]
    assert (cruise["mode"], mp["mode"], hover["mode"]) == ("airplane", "min-power", "min-power")
    names = cruise["input_names"]
    assert names == ["omega_l", "omega_r", "omega_b", "delta_l", "delta_r", "eta_l", "eta_r"]
    u = dict(zip(names, cruise["input"]))
    # "rotors at δ = 90°, tail stopped"
    assert u["omega_b"] == 0 and u["delta_l"] == u["delta_r"] == pytest.approx(math.pi / 2, abs=1e-15)
    near(cruise["alpha_deg"], run.stated(r"flies at α = ([\d.]+)°"), 2, "alpha")
    near(u["omega_l"], run.stated(r"front rotors at ω = ([\d.]+) rad/s"), 1, "omega")
    near(cruise["thrust_N"][0], run.stated(r"rad/s, ([\d.]+) N each"), 2, "thrust")
    near(cruise["shaft_power_W"], run.stated(r"needs \*\*([\d.]+) W\*\* of shaft power"), 1, "cruise power")
    near(hover["shaft_power_W"], run.stated(r"against \*\*([\d.]+) W\*\* in hover"), 1, "hover power")
    assert 0.3 < cruise["shaft_power_W"] / hover["shaft_power_W"] < 0.36, "a third of hover"
    m = dict(zip(mp["input_names"], mp["input"]))
    near(math.degrees(m["delta_l"] + m["delta_r"]) / 2, run.stated(r"keeps the rotors at δ_c = ([\d.]+)°"), 1, "tilt")
    near(mp["shaft_power_W"], run.stated(r"needs ([\d.]+) W \("), 2, "min power")
    assert round(100 * (1 - mp["shaft_power_W"] / cruise["shaft_power_W"])) == run.stated(r"\(([\d]+) % less")
    assert len(lin["A"]) == 12 and len(lin["A"][0]) + len(lin["B"][0]) == 19 and lin["input_names"] == names
    out = run.script_out("python", "cruise-lin.json")
    assert "B is 12 x 7 with inputs omega_l,omega_r,omega_b,delta_l,delta_r,eta_l,eta_r" in out, out


def check_corridor(run):
    c = json.loads((run.dir / "corridor" / "corridor.json").read_text())
    for f in ("corridor/corridor.csv", "corridor/plots/corridor.png", "corridor/plots/corridor.svg"):
        assert (run.dir / f).exists(), f
    near(c["stall_speed_m_s"], run.stated(r"stall speed \*\*([\d.]+) m/s\*\*"), 2, "stall speed")
    near(c["top_speed_m_s"], run.stated(r"top\s+speed \*\*([\d.]+) m/s\*\*"), 2, "top speed")
    speeds = {s["airspeed_m_s"]: s for s in c["speeds"]}
    def interval(V):
        iv = speeds[V]["feasible_tilt_intervals_deg"]
        assert len(iv) == 1, (V, iv)
        return iv[0]
    def stated_list(pattern):
        return [float(x) for x in re.findall(r"\d+", re.search(pattern, run.text, re.S).group(1))]
    # the upper edges: hover to 4 m/s, 5 m/s, 6-10 m/s, and every tilt from 11 m/s
    assert (interval(0)[1], interval(4)[1]) == tuple(stated_list(r"corridor reaches δ_c = (\d+°–\d+°)"))
    assert interval(5)[1] == run.stated(r"upper edge drops to (\d+)° at 5 m/s")
    assert [interval(V)[1] for V in range(6, 11)] == stated_list(r"\((\d+°, \d+°, \d+°, \d+°\s+and \d+°) at 6–10")
    eleven = int(run.stated(r"From (\d+) m/s every tilt up to 95°"))
    assert all(interval(V) == [0, 95] for V in range(eleven, 14)) and interval(eleven - 1)[1] < 95
    lower = stated_list(r"\((\d+° at 14 m/s, \d+° at 20 m/s, \d+° at 24) m/s\)")
    assert [interval(V)[0] for V in (14, 20, 24)] == lower[0::2] and lower[1::2] == [14, 20, 24]
    assert interval(25) == stated_list(r"still has a corridor \((\d+°–\d+°)")
    # the min-power schedule and its power
    mp = {V: s["min_power"] for V, s in speeds.items()}
    for V, pattern in ((4, r"tilts steeply: (\d+)° at 4"), (8, r"(\d+)° at 8 m/s"), (10, r"(\d+)° at 10 m/s, then")):
        assert round(mp[V]["collective_tilt_deg"]) == run.stated(pattern), V
    assert all(abs(mp[V]["collective_tilt_deg"] - 70) < 4 for V in range(11, 25)), "about 70° through cruise"
    near(mp[0]["shaft_power_W"], run.stated(r"falls from ([\d.]+) W in hover"), 1, "hover power")
    least = min(mp, key=lambda V: mp[V]["shaft_power_W"])
    assert least == run.stated(r"its least, [\d.]+ W at (\d+) m/s")
    near(mp[least]["shaft_power_W"], run.stated(r"its least, ([\d.]+) W"), 1, "least power")
    near(mp[least]["shaft_power_W"] / mp[0]["shaft_power_W"], run.stated(r"\(([\d.]+) of hover\)"), 2, "ratio")
    near(mp[12]["shaft_power_W"], run.stated(r"is ([\d.]+) W at\s+12 m/s"), 1, "12 m/s")
    near(mp[16]["shaft_power_W"], run.stated(r"and ([\d.]+) W at 16 m/s"), 1, "16 m/s")
    about = float(re.search(r"Cost: about ([\d ]+) trims", run.text).group(1).replace(" ", ""))
    assert abs(c["trims"] - about) <= 0.1 * about, f"{c['trims']} trims, the page says about {about:.0f}"
    # the Python block prints the page's numbers
    out = run.script_out("python", "corridor/corridor.json")
    assert f"stall speed {c['stall_speed_m_s']:.4f} m/s, top speed {c['top_speed_m_s']:.4f} m/s" in out, out
    assert len(out.strip().splitlines()) == len(c["speeds"]) + 1


def check_ardupilot(run):
    out = run.out("python3 examples/sitl_fake_autopilot.py results/sitl-demo")
    # at rest on the gear: exactly 1 s after 1200 frames, the accelerometer reads 1 g up (the page's claim)
    m = re.search(r"at rest on the gear: t = ([\d.]+) s, accel_body = \[([^\]]+)\]", out)
    assert m, out
    assert float(m.group(1)) == 1.0
    ax, ay, az = (float(v) for v in m.group(2).split(","))
    g = run.stated(r"\[0, 0, −(9\.80665)\] m/s² \(to 1e-3")
    assert abs(ax) < 1e-3 and abs(ay) < 1e-3 and abs(az + g) < 1e-3, (ax, ay, az)
    m = re.search(r"after 1\.5 s at 1900 us: t = ([\d.]+) s, altitude ([\d.]+) m, climbing at ([\d.-]+) m/s", out)
    assert m and float(m.group(1)) == 2.5 and float(m.group(2)) > 0.5 and float(m.group(3)) > 0.5, out
    summary = json.loads((run.dir / "results/sitl-demo/summary.json").read_text())
    assert summary["status"] == "completed", summary["reason"]
    stats = summary["sitl"]["stats"]
    assert stats["frames"] == 3000 and stats["bad_datagrams"] == 0 and stats["restarts"] == 0, stats
    assert f"server: completed, {stats['frames']} frames" in out
    rows = csv_rows(run.dir / "results/sitl-demo/trajectory.csv")
    assert [k for k in rows[0] if k.startswith("pwm_")] == [f"pwm_{i}" for i in range(1, 17)]
    assert rows[0]["pwm_5"] == "1000" and rows[-1]["pwm_5"] == "1900", (rows[0]["pwm_5"], rows[-1]["pwm_5"])
    assert (run.dir / "results/sitl-demo/plots/tilts.png").exists()
    # the table of outputs on the page is the shipped map's
    outputs = {o["servo"]: o["channel"] for o in summary["sitl"]["outputs"]}
    for servo, channel in re.findall(r"^\| (\d) \| \w+ \(\d+[^|]*\| `(\w+)` \|", run.text, re.M):
        assert outputs[int(servo)] == channel, (servo, channel)
    assert len(outputs) == 7


def check_thesis_open_loop(run):
    # The two rhs lines: the reaction torque's moment and p_dot, r_dot as stated; without it, xdot = 0.
    with_r, without = (json.loads(p.stdout) for label, b, p in run.outputs if label.startswith("tiltrotor rhs"))
    near(with_r["wrenches"]["rotor_reaction"]["moment_B"][2], run.stated(r"moment_B = \[0, 0, ([\d.]+)\]"), 6, "Mz")
    near(with_r["xdot"][9], run.stated(r"p_dot = ([\d.]+)"), 3, "p_dot")
    near(with_r["xdot"][11], run.stated(r"r_dot = ([\d.]+)"), 4, "r_dot")
    assert max(abs(v) for v in without["xdot"]) < 1e-12 and "rotor_reaction" not in without["wrenches"]
    # The table's rows against the run: r, phi, x, y and the altitude at t = 1, 2, 4, 6 s.
    t = np.genfromtxt(run.dir / "results" / "thesis-open-loop" / "trajectory.csv", delimiter=",", names=True)
    rows = re.findall(r"^\| (\d) \| ([\d.−-]+) \| [\d.−-]+ \| ([\d.−-]+) \| [\d.−-]+ \| ([\d.−-]+) \| "
                      r"([\d.−-]+) \| ([\d.]+) \|$", run.text, re.M)
    assert len(rows) == 4, rows
    for row in rows:
        k = int(np.argmin(abs(t["t"] - float(row[0]))))
        got = (t["r"][k], t["phi"][k], t["x"][k], t["y"][k], -t["z"][k])
        # Printed with 3 decimals, the altitude with 2.
        for value, stated, what, digits in zip(got, row[1:], ("r", "phi", "x", "y", "altitude"), (3, 3, 3, 3, 2)):
            near(value, float(stated.replace("−", "-")), digits, f"{what} at t = {row[0]} s")


def check_editors(run):
    # The four schemas, as the page lists them; the script's verdicts; the completion script; the
    # did-you-mean message, word for word.
    assert run.out("tiltrotor schema -o schemas") in run.text
    for kind in ("vehicle", "scenario", "controller", "campaign"):
        assert json.loads((run.dir / "schemas" / f"{kind}.schema.json").read_text())["title"] == f"tiltrotor {kind}"
    assert run.script_out("python", "Draft202012Validator") in run.text
    assert run.script_out("python", "Draft202012Validator").splitlines() == ["figure8-3ms: valid",
                                                                             "with type figure-8: invalid"]
    assert "complete -o filenames -F _tiltrotor tiltrotor" in (run.dir / "tiltrotor-completion.bash").read_text()
    message = run.proc("tiltrotor simulte configs/scenarios/tt1-open-loop.yaml").stderr
    assert message.startswith("tiltrotor: error: unknown command 'simulte' (did you mean 'simulate'?)")
    assert message in run.text


def check_successive_linearization(run):
    # The program's three CSVs and the script's two figures; the drone table is the CSV's, to the
    # three significant digits printed.
    d = run.dir / "results" / "thesis-linearization"
    for f in ("thesis_fig5_8.csv", "errors.csv", "drone_rate_study.csv"):
        assert (d / f).stat().st_size > 0, f
    for f in ("thesis_fig5_8", "drone_rate_study"):
        assert (d / f"{f}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and (d / f"{f}.svg").exists(), f
    rows = csv_rows(d / "drone_rate_study.csv")
    stated = re.findall(r"^\| (\d+) \| [\d.]+ \| ([\d.e-]+) \| [^|]+ \| ([\d.e-]+) \| [^|]+ \|$", run.text, re.M)
    assert [r[0] for r in stated] == [row["linearization_rate_hz"] for row in rows]
    for (rate, ideal, actuators), row in zip(stated, rows):
        for text, column in ((ideal, "max_error"), (actuators, "max_error_actuators")):
            got, value = float(row[column]), float(text)
            assert abs(got - value) <= 10 ** (math.floor(math.log10(value)) - 2), (rate, column, got, value)


def check_performance(run):
    # The quick run of one benchmark group reports it (the page's figures come from the full suite).
    out = run.out("build/bench/tiltrotor_bench --benchmark_filter='BM_Rk4Step/full$' --benchmark_min_time=0.05")
    assert re.search(r"^BM_Rk4Step/full\s+\d+(\.\d+)? ns", out, re.M), out


CHECKS = {"simulate.md": check_simulate, "trim.md": check_trim, "linearize.md": check_linearize,
          "CONTROL.md": check_control, "python.md": check_python, "matlab.md": check_matlab,
          "report.md": check_report, "airplane.md": check_airplane, "corridor.md": check_corridor,
          "ardupilot.md": check_ardupilot, "thesis-open-loop.md": check_thesis_open_loop,
          "editors.md": check_editors, "successive-linearization.md": check_successive_linearization,
          "PERFORMANCE.md": check_performance}


@pytest.mark.parametrize("name", PAGES)
def test_page_runs_and_states_the_truth(name, tmp_path):
    run = run_page(name, tmp_path)
    CHECKS[name](run)


def test_runner_reads_blocks_and_commands():
    # The runner itself, on a made-up page: fences, flags, continuations, comments.
    page = "x\n```sh\n# c\ntiltrotor a \\\n  --b\n\ntiltrotor c  # note\n```\n```sh expect-fail\nfalse\n```\n```text\n$ no\n```\n"
    bs = blocks(page)
    assert [(b.lang, b.flags, b.line) for b in bs] == [("sh", "", 2), ("sh", "expect-fail", 9), ("text", "", 12)]
    assert commands(bs[0].body) == ["tiltrotor a --b", "tiltrotor c  # note"]
    assert bare("tiltrotor c  # note") == "tiltrotor c"
    assert set(CHECKS) == set(PAGES)


def test_every_page_is_run_or_has_nothing_to_run():
    pages = {p.name for p in (SOURCE_DIR / "docs").glob("*.md")}
    assert pages == set(PAGES) | set(NOT_RUN), "a page is neither run (PAGES) nor listed in NOT_RUN"
    assert not set(PAGES) & set(NOT_RUN)
    for name in set(NOT_RUN) - {"thesis-reproduction.md"}:
        runnable = [b.line for b in blocks((SOURCE_DIR / "docs" / name).read_text()) if b.lang in ("sh", "python", "matlab")]
        assert not runnable, f"docs/{name} has blocks to run at lines {runnable}: add it to PAGES with a check"
