"""Ctrl-C ends every call that can run long: a child process starts the call, receives SIGINT
a second later and must raise KeyboardInterrupt within a generous bound (a functional check,
not a timing: the bound is tens of times what it takes). A simulation stopped so keeps its
finished steps in its checkpoint file, and continuing it gives the uninterrupted result."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import fvk_sce

# From SIGINT to KeyboardInterrupt, at most (it takes well under a second).
BOUND = 30.0

# The child restores Python's Ctrl-C handler first: a process started in the background by a
# non-interactive shell (nohup, `&` in a CI script) inherits SIGINT ignored, and Python then
# installs no handler of its own, so the signal would never arrive.
CHILD = """
import os, signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)
import numpy as np
import fvk_sce
print("ready", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print("interrupted", flush=True)
    os._exit(0)
print("finished", flush=True)
os._exit(0)
"""


def interrupt(call, tmp_path, wait_for=None):
    """Run `call` in a child, SIGINT it once it runs (a second after it starts, or as soon as the
    file `wait_for` exists), and return what the child printed then and the seconds it took."""
    p = subprocess.Popen([sys.executable, "-c", CHILD.format(call=call)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         cwd=tmp_path)
    try:
        assert p.stdout.readline().strip() == "ready", p.stderr.read()
        if wait_for is None:
            time.sleep(1.0)
        # Signalled as soon as the first checkpoint is there: on a fast CPU a short run could
        # otherwise finish before the signal.
        deadline = time.time() + 120
        while wait_for is not None and not os.path.exists(wait_for):
            assert time.time() < deadline and p.poll() is None, p.stderr.read()
            time.sleep(0.01)
        t = time.time()
        p.send_signal(signal.SIGINT)
        try:
            out, err = p.communicate(timeout=BOUND)
        except subprocess.TimeoutExpired:
            pytest.fail(f"{call}: no KeyboardInterrupt {BOUND} s after SIGINT")
        return out.strip(), err, time.time() - t
    finally:
        if p.poll() is None:
            p.kill()


LONG_CALLS = {
    "simulate": "fvk_sce.simulate(0.1, 8, 5e-5, 10**9, runs=2, progress=False)",
    "sample": "fvk_sce.sample(0.1, 8, 10**9, runs=2, progress=False)",
    "validity": "fvk_sce.validity(g=[0.1], n=[8], modes=['square'], budget=1e5, runs=2, "
                "out='cache', progress=False)",
    "lattice": "fvk_sce.lattice(0.1, 600)",
    "continuum": "fvk_sce.continuum(0.1, points=10**6)",
    "continuum screened": "fvk_sce.continuum(0.1, points=10**6, closure='screened')",
    "zero_d": "fvk_sce.zero_d(points=10**6)",
    "ab array": "fvk_sce.ab(np.linspace(0, 0.9, 10**7))",
    "ab screened": "fvk_sce.ab(np.linspace(0, 0.8, 60), 'screened')",
    "gamma_exact array": "fvk_sce.gamma_exact(np.linspace(0, 1, 3 * 10**7), 0.1)",
}


@pytest.mark.parametrize("name", list(LONG_CALLS))
def test_ctrl_c_raises_keyboard_interrupt(name, tmp_path):
    out, err, _ = interrupt(LONG_CALLS[name], tmp_path)
    assert out.splitlines() == ["interrupted"], err


def test_a_stopped_simulation_keeps_its_steps_and_resumes_to_the_uninterrupted_result(tmp_path):
    kw = dict(g=0.1, n=2, dt=2e-3, steps=2_000_000, runs=2, seed=5, progress=False)
    ck = tmp_path / "run.json"
    call = f"fvk_sce.simulate(**{kw!r}, out={str(ck)!r}, checkpoint_every=1000)"
    out, err, _ = interrupt(call, tmp_path, wait_for=ck)
    assert out.splitlines() == ["interrupted"], err
    saved = json.loads(ck.read_text())
    steps = [r["step"] for r in saved["runs"]]
    assert all(0 < s < kw["steps"] for s in steps), steps
    resumed = fvk_sce.simulate(**kw, resume=str(ck))
    whole = fvk_sce.simulate(**kw)
    for key in ["S", "S_err", "S_mode", "S_mode_err", "stationarity_z"]:
        assert np.array_equal(resumed[key], whole[key]), key


def test_a_finished_checkpoint_resumes_to_itself():
    kw = dict(g=0.1, n=2, dt=2e-3, steps=500, runs=2, progress=False)
    a = fvk_sce.simulate(**kw, checkpoint=True)
    for resume in [a, a["checkpoint"]]:
        b = fvk_sce.simulate(**kw, resume=resume, checkpoint=True)
        assert np.array_equal(a["S"], b["S"]) and a["checkpoint"] == b["checkpoint"]
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.simulate(**dict(kw, seed=2), resume=a)
    assert e.value.param == "resume"
