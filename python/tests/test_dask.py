"""python/examples/dask_ensemble.py on a dask.distributed LocalCluster with 2 worker processes:
the merged ensemble equals one simulate(runs=R) bit for bit, whatever the split into tasks."""

import importlib.util
import pathlib

import numpy as np
import pytest

import fvk_sce

distributed = pytest.importorskip(
    "dask.distributed", reason="dask[distributed] is not installed (.ci/run installs it)")

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "dask_ensemble.py"


def load_example():
    spec = importlib.util.spec_from_file_location("dask_ensemble", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


def test_the_dask_ensemble_equals_one_simulation_bit_for_bit(client):
    ex = load_example()
    params = dict(g=0.1, n=3, dt=1e-3, steps=3000, integrator="exp-lm", seed=2,
                  correlations=True)
    want = fvk_sce.simulate(**params, runs=5, checkpoint=True, progress=False)
    for per_task in (1, 2, 5):
        got = ex.ensemble(client, params, runs=5, runs_per_task=per_task)
        assert got["checkpoint"] == want["checkpoint"], per_task
        for k in ["S", "S_err", "S_mode", "S_mode_err"]:
            np.testing.assert_array_equal(got[k], want[k], err_msg=k)
        assert got["stationarity_z"] == want["stationarity_z"]
        assert got["correlations"]["modes"][0]["gamma_half"] == \
            want["correlations"]["modes"][0]["gamma_half"]
