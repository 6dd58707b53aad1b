"""Every public function, every argument, every kind of wrong input (walker.py lists the cases
and what each must do): a wrong type raises TypeError naming the argument, a wrong value
InvalidArgument naming it and its range, a valid value (numpy scalars included) the right
result, a size that cannot fit the size guard's error. The cases run in a subprocess, which is
started again after the case where it died, so an abort or a hang fails that case instead of
ending pytest; a PanicException fails it too."""

import collections
import json
import os
import pathlib
import queue
import subprocess
import sys
import threading

import pytest

import walker

HERE = pathlib.Path(__file__).resolve().parent
# Generous: every case is a validation or a computation of milliseconds to a second.
CASE_TIMEOUT = 120


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    """Case index → the child's record of it; a case the child died or hung in is recorded as
    such, and the next child starts after it."""
    tmp = tmp_path_factory.mktemp("walker")
    n = len(walker.cases(tmp))
    got, first = {}, 0
    env = dict(os.environ, PYTHONPATH=str(HERE) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    while first < n:
        p = subprocess.Popen([sys.executable, str(HERE / "walker.py"), str(first), str(tmp)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        lines = queue.Queue()
        threading.Thread(target=lambda: [lines.put(l) for l in p.stdout] + [lines.put(None)],
                         daemon=True).start()
        last, fate = first - 1, None
        while True:
            try:
                line = lines.get(timeout=CASE_TIMEOUT)
            except queue.Empty:
                p.kill()
                fate = f"hung (no answer in {CASE_TIMEOUT} s)"
                break
            if line is None:
                break
            rec = json.loads(line)
            got[rec["i"]] = rec
            last = rec["i"]
        p.wait()
        if last + 1 >= n:
            break
        err = p.stderr.read().strip()
        got[last + 1] = {"i": last + 1, "got": fate or f"died (exit {p.returncode})",
                         "msg": err.splitlines()[-1] if err else ""}
        first = last + 2
    return walker.cases(tmp), got


def verdict(c, rec):
    """None if the record is what the case wants, else why not."""
    want, got, name = c["want"], rec["got"], c["param"]
    msg = rec.get("msg", "")
    if want == "skip":
        return None
    if want in ("ok", "same"):
        if got != "ok":
            return f"raised {got}: {msg}"
        if want == "same" and not rec.get("same"):
            return "returned another result than the base call"
        return None
    if want == "type":
        if got != "TypeError":
            return f"wanted TypeError, got {got}: {msg}"
        if not (msg.startswith(f"{name} ") or msg.startswith(f"{name}[")):
            return f"TypeError does not name {name}: {msg}"
        return None
    if want == "converge":
        return None if got == "ConvergenceError" else f"wanted ConvergenceError, got {got}: {msg}"
    kind, param = want
    if got != "InvalidArgument":
        return f"wanted InvalidArgument naming {param}, got {got}: {msg}"
    if rec.get("param") != param or not msg.startswith(f"invalid {param} = "):
        return f"InvalidArgument names {rec.get('param')}, not {param}: {msg}"
    if not rec.get("valid"):
        return f"no valid range: {msg}"
    if kind == "size" and not ("GiB" in rec["valid"] and "fits" in rec["valid"]):
        return f"not the size guard's error: {msg}"
    return None


FUNCTIONS = ["ab", "fold", "series", "coupling", "gamma_exact", "continuum", "lattice",
             "simulate", "sample", "merge", "zero_d", "validity"]


def test_every_public_function_is_walked():
    import fvk_sce
    walked = {c["fn"] for c in walker.cases("/tmp")}
    public = {n for n in fvk_sce.__all__ if callable(getattr(fvk_sce, n))
              and not isinstance(getattr(fvk_sce, n), type)}
    assert walked == public == set(FUNCTIONS)


def test_every_argument_of_every_function_is_walked():
    import inspect
    import fvk_sce
    cases = walker.cases("/tmp")
    for fn in FUNCTIONS:
        params = set(inspect.signature(getattr(fvk_sce, fn)).parameters)
        walked = {c["param"] for c in cases if c["fn"] == fn} - {None}
        assert walked == params, fn


@pytest.mark.parametrize("fn", FUNCTIONS)
def test_wrong_input_is_refused_by_name_and_right_input_gives_the_right_result(fn, outcomes):
    cases, got = outcomes
    bad = collections.defaultdict(list)
    for i, c in enumerate(cases):
        if c["fn"] != fn:
            continue
        rec = got.get(i, {"got": "not run"})
        why = verdict(c, rec)
        if why is not None:
            bad[c["param"]].append(f"{c['note'] or repr(c['value'])}: {why}")
    assert not bad, "\n".join(f"{p}: {w}" for p, ws in bad.items() for w in ws)
