"""The size guard from Python: a size whose memory would not fit (grid points, curve points,
runs, N) raises InvalidArgument naming it, with the memory it needs and the largest value that
fits, before anything of that size is allocated (these calls used to abort the interpreter);
and the estimate behind it bounds the memory such a call really takes."""

import json
import re
import subprocess
import sys
import textwrap

import pytest

import fvk_sce


def refused(f, *args, param, **kwargs):
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        f(*args, **kwargs)
    err = e.value
    assert err.param == param, str(err)
    m = re.fullmatch(r"needs ([0-9.]+) GiB, more than 80% of this machine's ([0-9.]+) GiB; "
                     rf"{param} <= ([0-9]+) fits", err.valid)
    assert m, err.valid
    return float(m[1]) * 2**30, int(m[3])


def test_absurd_sizes_are_refused_with_what_fits():
    for closure in ["first", "screened"]:
        need, fits = refused(fvk_sce.continuum, 0.1, points=10**15, closure=closure,
                             param="points")
        assert 10**5 <= fits < 10**15
    refused(fvk_sce.zero_d, points=10**15, param="points")
    _, sim = refused(fvk_sce.simulate, 0.1, 4, 1e-3, 200, runs=10**12, param="runs")
    _, smp = refused(fvk_sce.sample, 0.1, 4, 200, runs=10**12, param="runs")
    assert 100 <= smp < sim < 10**12
    refused(fvk_sce.validity, g=[0.1], n=[4], runs=10**9, param="runs")
    _, n = refused(fvk_sce.lattice, 0.1, 12000, param="n")
    assert 64 <= n < 12000
    refused(fvk_sce.simulate, 0.1, 16000, 1e-3, 10, runs=1, param="n")


def test_a_checkpoint_edited_to_a_huge_n_is_refused_as_a_checkpoint():
    ck = fvk_sce.simulate(0.1, 4, 1e-3, 50, runs=1, checkpoint=True, progress=False)
    doc = json.loads(ck["checkpoint"])
    doc["config"]["n"] = 16000
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.merge([json.dumps(doc).encode()])
    assert e.value.param == "checkpoints"


PEAK = """
import resource, sys
import fvk_sce
{call}
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)
"""


def peak_bytes(call):
    """The peak resident memory of a fresh interpreter that makes `call`."""
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(PEAK.format(call=call))],
                         capture_output=True, text=True, check=True)
    return int(out.stdout.split()[-1])


def test_the_estimate_bounds_the_memory_a_grid_takes():
    # The guard's need for an absurd size, per point: what it assumes a point costs.
    need, _ = refused(fvk_sce.continuum, 0.1, points=10**13, param="points")
    per_point = need / 10**13
    points = 300_000
    used = (peak_bytes(f"fvk_sce.continuum(0.1, points={points})")
            - peak_bytes("fvk_sce.continuum(0.1, points=2)")) / points
    # An upper bound (0.88 KiB measured of the 1 KiB assumed), and not a loose one.
    assert per_point / 3 <= used <= per_point, (used, per_point)


def test_the_estimate_bounds_the_memory_runs_take():
    runs = 10**7
    need, _ = refused(fvk_sce.simulate, 0.1, 32, 1e-5, 2, runs=runs, param="runs")
    per_run = need / runs
    sim = "fvk_sce.simulate(0.1, 32, 1e-5, 2, burn_in=1, runs={}, checkpoint=True, progress=False)"
    used = (peak_bytes(sim.format(64)) - peak_bytes(sim.format(1))) / 63
    # An upper bound only. Resident memory counts just the pages a run has touched, and how many
    # of them the kernel reports for a run this short varies between machines (0.2 to 1.9 MB of
    # the 3.3 MB assumed here, nothing at all on one CI machine), so the estimate's tightness is
    # checked where it can be counted exactly: the bytes runs allocate, in
    # tests/memory_estimate.rs, within a factor 1.5.
    assert used <= per_run, (used, per_run)
