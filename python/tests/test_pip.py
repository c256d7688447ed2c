# SPDX-License-Identifier: GPL-3.0-or-later
# `pip install .` (issue 16): offline, with Debian's pip and setuptools (--no-build-isolation), into a
# venv with --system-site-packages (numpy, scipy from Debian). Checked: the module imports from the
# venv, finds the installed configs/, the installed CLI runs evaluate from a directory without
# configs/, and docs/python.md runs as written with the venv's Python and CLI. The build reuses this
# test's build directory (TILTROTOR_BUILD_DIR), so it rebuilds nothing that is up to date.
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import CLI, SOURCE_DIR


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    d = tmp_path_factory.mktemp("pip") / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(d)], check=True)
    env = {**os.environ, "TILTROTOR_BUILD_DIR": str(Path(CLI).resolve().parents[1]), "PIP_NO_INDEX": "1"}
    env.pop("PYTHONPATH", None)
    p = subprocess.run([str(d / "bin" / "pip"), "install", "--no-build-isolation", "--no-deps", str(SOURCE_DIR)],
                       env=env, capture_output=True, text=True, timeout=1800)
    assert p.returncode == 0, p.stdout + p.stderr
    return d


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "TILTROTOR_CONFIG_DIR")}
    return {**env, **extra}


def test_the_module_and_the_cli_run_from_the_venv(venv, tmp_path):
    py = venv / "bin" / "python"
    p = subprocess.run([str(py), "-c", "import tiltrotor; print(tiltrotor.__file__); print(tiltrotor.config_dir()); "
                        "print(tiltrotor.__version__)"], cwd=tmp_path, env=clean_env(), capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    module, configs, version = p.stdout.split()
    assert Path(module).is_relative_to(venv) and Path(module).name.startswith("tiltrotor")
    assert (Path(module).parent / "tiltrotor.pyi").exists()  # the type stubs beside it
    assert Path(configs) == venv / "share" / "tiltrotor" / "configs"
    assert (Path(configs) / "vehicles" / "tt1.yaml").read_text() == (SOURCE_DIR / "configs/vehicles/tt1.yaml").read_text()
    assert version == "0.1.0"
    assert (venv / "share" / "tiltrotor" / "tiltrotor_plot.py").exists()
    cli = venv / "bin" / "tiltrotor"
    p = subprocess.run([str(cli), "evaluate", "--controllers", "lqr", "--scenarios", "hover-recovery-yaw90", "-o", "ev"],
                       cwd=tmp_path, env=clean_env(), capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    # The CLI finds its prefix from /proc/self/exe (symlinks resolved).
    assert f"using the installed controllers in {venv.resolve()}/share/tiltrotor/configs/controllers" in p.stderr, p.stderr
    assert (tmp_path / "ev" / "evaluation.csv").exists()


def test_docs_python_md_runs_in_the_venv(venv):
    # The docs test for docs/python.md, with the venv's python3 and tiltrotor and no PYTHONPATH.
    env = clean_env(TILTROTOR_DOCS_PYTHON=str(venv / "bin" / "python"), TILTROTOR_CLI=str(venv / "bin" / "tiltrotor"),
                    PYTHONPATH="")
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        str(Path(__file__).with_name("test_docs.py")), "-k", "python.md"],
                       env=env, capture_output=True, text=True, timeout=1800)
    assert p.returncode == 0, p.stdout[-5000:] + p.stderr[-2000:]
    assert "1 passed" in p.stdout, p.stdout[-2000:]
