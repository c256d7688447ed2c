# SPDX-License-Identifier: GPL-3.0-or-later
# tiltrotor.pyi (python/stubgen.py, written beside the module by the build): valid Python, and it
# declares every public name of the module and every public method and property of each class, with
# the overloads of lqr/dlqr/simulate/trim as @overload and pybind11's numpy types as numpy.typing.
import ast
import inspect
from pathlib import Path

import tiltrotor


def stub():
    return ast.parse((Path(tiltrotor.__file__).parent / "tiltrotor.pyi").read_text())


def test_every_public_name_is_declared():
    tree = stub()
    top = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    top |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {n for n in dir(tiltrotor) if not n.startswith("_")}
    assert public <= top, public - top
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    for name, cls in vars(tiltrotor).items():
        if not inspect.isclass(cls) or issubclass(cls, BaseException) or name.startswith("_"):
            continue
        declared = {f.name for f in classes[name].body if isinstance(f, ast.FunctionDef)}
        members = {m for m in vars(cls) if not m.startswith("_")}
        assert members <= declared, (name, members - declared)


def test_overloads_and_types():
    text = (Path(tiltrotor.__file__).parent / "tiltrotor.pyi").read_text()
    tree = stub()
    lqr = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "lqr"]
    assert len(lqr) == 2 and all(any(getattr(d, "id", "") == "overload" for d in f.decorator_list) for f in lqr)
    assert [a.arg for a in lqr[1].args.args] == ["sys", "Q", "R", "N"]
    assert "numpy.ndarray[" not in text and "tiltrotor." not in text.split('"""', 2)[2]
    assert "def step(self: VecEnv, actions: numpy.typing.NDArray[numpy.float64]) -> tuple: ..." in text
