"""The package's public face: its namespace is exactly __all__, the type stubs it ships
(__init__.pyi, _native.pyi, py.typed) name what the modules have with the same parameters and
defaults, and mypy reads them (mypy.stubtest, and a sample checked for what it must accept and
refuse; both skipped where mypy is not installed, which .ci/run installs)."""

import ast
import inspect
import pathlib
import subprocess
import sys
import textwrap

import pytest

import fvk_sce
from fvk_sce import _native

PKG = pathlib.Path(fvk_sce.__file__).resolve().parent


def stub_functions(name):
    """Top-level names of an installed stub file: {name: ast node}, re-exports included."""
    tree = ast.parse((PKG / name).read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            out.setdefault(node.name, node)
        elif isinstance(node, ast.ImportFrom) and node.module == "_native":
            for a in node.names:
                out[a.asname or a.name] = a
        elif isinstance(node, ast.AnnAssign):
            out[node.target.id] = node
        elif isinstance(node, ast.Assign):
            out[node.targets[0].id] = node
    return out


def test_the_public_namespace_is_all():
    public = {n for n in dir(fvk_sce) if not n.startswith("_")}
    assert public == set(fvk_sce.__all__)
    assert "np" not in dir(fvk_sce) and "functools" not in dir(fvk_sce)
    assert "InvalidArgument" in public and issubclass(fvk_sce.InvalidArgument, ValueError)


def test_the_stubs_and_the_marker_are_installed():
    for f in ("__init__.pyi", "_native.pyi", "py.typed"):
        assert (PKG / f).is_file(), f"{f} is not in the installed package"


def test_the_package_stub_names_what_the_package_exports():
    stub = stub_functions("__init__.pyi")
    assert {n for n in stub if not n.startswith("_")} == set(fvk_sce.__all__)
    assert ast.literal_eval(stub["__all__"].value) == fvk_sce.__all__


def test_the_native_stub_names_what_the_module_has():
    stub = stub_functions("_native.pyi")
    assert set(stub) - {"__all__"} == set(_native.__all__)
    assert sorted(ast.literal_eval(stub["__all__"].value)) == sorted(_native.__all__)


def stub_parameters(fn):
    """(name, kind, default as text) of a stub's function, kinds as inspect names them."""
    a = fn.args
    out = []
    positional = a.posonlyargs + a.args
    defaults = [None] * (len(positional) - len(a.defaults)) + list(a.defaults)
    for p, d in zip(positional, defaults):
        out.append((p.arg, "POSITIONAL_OR_KEYWORD", d and ast.unparse(d)))
    for p, d in zip(a.kwonlyargs, a.kw_defaults):
        out.append((p.arg, "KEYWORD_ONLY", d and ast.unparse(d)))
    return out


def runtime_parameters(f):
    out = []
    for p in inspect.signature(f).parameters.values():
        d = None if p.default is inspect.Parameter.empty else repr(p.default)
        out.append((p.name, p.kind.name, d))
    return out


@pytest.mark.parametrize("module,stub", [(fvk_sce, "__init__.pyi"), (_native, "_native.pyi")])
def test_every_stub_function_has_the_runtime_parameters_and_defaults(module, stub):
    checked = 0
    for name, node in stub_functions(stub).items():
        if not isinstance(node, ast.FunctionDef):
            continue
        got = stub_parameters(node)
        want = runtime_parameters(getattr(module, name))
        # Defaults compare as text: ast.unparse of the stub's against repr of the runtime's.
        assert got == want, f"{stub}: {name}"
        checked += 1
    assert checked >= 5


mypy = pytest.importorskip("mypy", reason="mypy is not installed (.ci/run installs it)")


def run_mypy(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", *args], capture_output=True, text=True, cwd=cwd, timeout=600
    )


def test_stubtest_finds_the_stubs_consistent_with_the_modules(tmp_path):
    r = run_mypy("mypy.stubtest", "fvk_sce", "--mypy-config-file", str(tmp_path / "none.ini"),
                 cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr


GOOD = """
    import numpy as np
    from typing_extensions import assert_type
    from numpy.typing import NDArray
    import fvk_sce

    assert_type(fvk_sce.ab(0.1), tuple[float, float])
    a, b = fvk_sce.ab(np.array([0.0, 0.5]))
    assert_type(a, NDArray[np.float64])
    g: float = fvk_sce.fold()["g_fold"]
    gamma, info = fvk_sce.lattice(0.1, 8, modes="disk")
    assert_type(gamma, NDArray[np.float64])
    r = fvk_sce.simulate(0.1, 8, 1e-4, 1_000_000, runs=4, precision="f64", out="ck.json")
    t = fvk_sce.sample(0.1, 4, 1000, proposal="euler", resume=r)
    v = fvk_sce.validity(g=[0.1], n=8, out="cache", shard="0/2")
    c = fvk_sce.continuum(0.1, closure="screened", components=2.0)
    try:
        fvk_sce.series(0)
    except fvk_sce.InvalidArgument as e:
        p: str | None = e.param
"""

BAD = """
    import fvk_sce

    fvk_sce.lattice(0.1, 8, modes="cube")
    fvk_sce.coupling(5e-4, 2e11, 5e-3)
    s: str = fvk_sce.fold()["g_fold"]
    fvk_sce.simulate(0.1, 8, 1e-4, 100, runz=2)
"""


def test_mypy_accepts_right_calls_and_refuses_wrong_ones(tmp_path):
    (tmp_path / "good.py").write_text(textwrap.dedent(GOOD))
    (tmp_path / "bad.py").write_text(textwrap.dedent(BAD))
    r = run_mypy("mypy", "--cache-dir", str(tmp_path / ".mypy_cache"), "--no-error-summary",
                 "--python-version", "3.10", "good.py", "bad.py", cwd=tmp_path)
    lines = [ln for ln in r.stdout.splitlines() if ": error:" in ln]
    assert not [ln for ln in lines if ln.startswith("good.py")], r.stdout
    # One error on each wrong line of bad.py (lines 4-7 after dedent and the leading newline).
    assert sorted({int(ln.split(":")[1]) for ln in lines if ln.startswith("bad.py")}) == [
        4, 5, 6, 7], r.stdout
