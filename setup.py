# SPDX-License-Identifier: GPL-3.0-or-later
"""pip's build of tiltrotor: CMake builds the Python module and the CLI (no tests, benchmarks or
report front-end unless the build directory already has them), then setuptools installs the module,
`PREFIX/bin/tiltrotor`, and configs/ plus the plot script under `PREFIX/share/tiltrotor`.

TILTROTOR_BUILD_DIR=DIR builds in DIR (e.g. an existing `build/` from scripts/build.sh: then only
what changed is rebuilt); the default is a directory under setuptools' build_temp. The compiler
flags are CMake's defaults (portable, TILTROTOR_NATIVE=OFF) unless DIR says otherwise.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent
CLI = SOURCE / "build" / "pip" / "data" / "bin" / "tiltrotor"  # the built CLI, staged for data_files
(SOURCE / "build" / "pip").mkdir(parents=True, exist_ok=True)  # egg_base must exist


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(os.environ.get("TILTROTOR_BUILD_DIR") or Path(self.build_temp).resolve() / "cmake")
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DTILTROTOR_BUILD_TESTS=OFF", "-DTILTROTOR_BUILD_BENCHMARKS=OFF",
                            "-DTILTROTOR_BUILD_REPORT=OFF", f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "tiltrotor_python", "tiltrotor_cli"], check=True)
        built = sorted((build / "python").glob("tiltrotor*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one tiltrotor*.so in {build / 'python'}, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)
        shutil.copyfile(build / "python" / "tiltrotor.pyi", target.parent / "tiltrotor.pyi")  # the type stubs
        # The CLI, where data_files takes it from (bin/ of the prefix).
        CLI.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(build / "bin" / "tiltrotor", CLI)


def data_files():
    """configs/ and the plot script under share/tiltrotor, the CLI under bin (relative to the prefix)."""
    out = []
    for d in sorted(p for p in (SOURCE / "configs").rglob("*") if p.is_dir()) + [SOURCE / "configs"]:
        files = sorted(str(f.relative_to(SOURCE)) for f in d.iterdir() if f.is_file())
        if files:
            out.append((f"share/tiltrotor/{d.relative_to(SOURCE)}", files))
    out.append(("share/tiltrotor", ["scripts/tiltrotor_plot.py"]))
    out.append(("bin", [str(CLI.relative_to(SOURCE))]))
    return out


setup(
    # setuptools' own build and egg-info directories inside build/pip, not beside CMake's build files.
    options={"build": {"build_base": "build/pip"}, "egg_info": {"egg_base": "build/pip"}},
    packages=[],  # one extension module; src/ is C++, not a Python package
    py_modules=[],
    ext_modules=[CMakeExtension("tiltrotor")],
    cmdclass={"build_ext": CMakeBuild},
    data_files=data_files(),
)
