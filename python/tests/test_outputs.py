# SPDX-License-Identifier: GPL-3.0-or-later
# `tiltrotor simulate` outputs as users read them: trajectory.mat with scipy.io.loadmat, and
# trajectory.csv with pandas and numpy.genfromtxt; `tiltrotor evaluate`'s evaluation.mat with
# scipy.io.loadmat. (Octave reads them in tests/unit/io and tests/unit/cli/test_cli_evaluate.cpp.)
import json

import numpy as np
import pytest

from conftest import SCENARIO, SOURCE_DIR, run_cli


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    p = run_cli("simulate", SCENARIO, "-o", d)
    assert "trajectory.mat" in p.stdout
    return d


def test_mat_loads_with_scipy_and_equals_csv(run):
    loadmat = pytest.importorskip("scipy.io").loadmat
    m = loadmat(run / "trajectory.mat")
    table = np.genfromtxt(run / "trajectory.csv", delimiter=",", names=True)
    names = list(table.dtype.names)
    columns = [str(c[0]) for c in m["columns"].ravel()]
    assert columns == names
    data = m["data"]
    assert data.shape == (len(table), len(names))
    for i, name in enumerate(names):
        # The CSV holds shortest round-trip decimals of the same doubles: exact equality.
        np.testing.assert_array_equal(m[name].ravel(), table[name], err_msg=name)
        np.testing.assert_array_equal(data[:, i], table[name], err_msg=name)
        assert m[name].shape == (len(table), 1)
    summary = json.loads((run / "summary.json").read_text())
    assert len(table) == summary["samples"]


def test_csv_reads_with_pandas(run):
    pd = pytest.importorskip("pandas")
    df = pd.read_csv(run / "trajectory.csv")
    assert list(df.columns[:13]) == ["t", "x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r"]
    # Every column is numeric (columns that stay exactly 0 are written as "0" and read as integers).
    assert all(pd.api.types.is_numeric_dtype(t) for t in df.dtypes)
    assert df["t"].iloc[0] == 0.0 and df["t"].iloc[-1] == pytest.approx(6.0)
    # 100 Hz output over 6 s: 601 samples.
    assert len(df) == 601
    assert not df.isna().any().any()


def test_csv_reads_with_numpy_genfromtxt(run):
    a = np.genfromtxt(run / "trajectory.csv", delimiter=",", names=True)
    assert a["z"][0] == -30.0  # the scenario's initial_state z
    assert np.all(np.isfinite(a["omega_l"]))


def test_evaluation_mat_loads_with_scipy_and_equals_csv(tmp_path):
    # `tiltrotor evaluate` writes evaluation.mat beside evaluation.csv: the same table, one n×1 variable
    # per column (docs/matlab.md). lqr never settles in the turbulent wind (docs/CONTROL.md): a NaN in both.
    loadmat = pytest.importorskip("scipy.io").loadmat
    import csv
    run_cli("evaluate", "-q", "--controllers", "lqr,ndi", "--scenarios", "wind-5ms-turbulence,hover-recovery-yaw90",
            "--controllers-dir", SOURCE_DIR / "configs" / "controllers", "--scenarios-dir", SOURCE_DIR / "configs" / "scenarios",
            "-o", tmp_path)
    with open(tmp_path / "evaluation.csv") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    assert len(rows) == 4
    m = loadmat(tmp_path / "evaluation.mat")
    text = lambda c: str(c[0]) if c.size else ""  # a cell element: a 1×k char array (empty for '')
    assert [text(c) for c in m["columns"].ravel()] == header
    for j, name in enumerate(header):
        assert m[name].shape == (4, 1), name
        column = [r[j] for r in rows]
        if name in ("controller", "scenario", "status", "reason"):
            assert m[name].dtype == object, name               # a cell array
            assert [text(c) for c in m[name][:, 0]] == column, name
        elif name == "stable":
            np.testing.assert_array_equal(m[name][:, 0], [1.0 if v == "true" else 0.0 for v in column])
        else:
            # The CSV holds shortest round-trip decimals of the same doubles: exact, NaN where it says nan.
            np.testing.assert_array_equal(m[name][:, 0], [float(v) for v in column], err_msg=name)
    assert (text(m["controller"][0, 0]), text(m["scenario"][0, 0])) == ("lqr", "wind-5ms-turbulence")
    assert np.isnan(m["settle_time_s"][0, 0]) and m["stable"][0, 0] == 1.0
