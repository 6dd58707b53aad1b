"""fvk_sce.sample is `fvk-sce sample` in-process: the same arguments, the same result bit for
bit; its checkpoints merge as the CLI merges them; the linear sheet's S_n is 1/(2g|n|⁴)
exactly (the Metropolis-Hastings chain has no step bias)."""

import numpy as np
import pytest

import fvk_sce
from conftest import cli_json

SHORT = dict(g=0.1, n=4, steps=4000, runs=2, seed=3)


def test_sample_matches_cli_bit_for_bit():
    r = fvk_sce.sample(**SHORT, sce_start=True, progress=False)
    doc = cli_json("sample", "--g", 0.1, "--n", 4, "--steps", 4000, "--runs", 2, "--seed", 3,
                   "--sce-start")
    for k in ["S", "S_err", "S_mode", "S_mode_err"]:
        np.testing.assert_array_equal(r[k], np.array(doc[k]), err_msg=k)
    for k in ["acceptance", "acceptance_err", "step", "burn_in", "integrator", "noise"]:
        assert r[k] == doc[k], k
    taus = [(o["mode"], o["tau"]) for o in r["autocorrelation"]]
    assert taus == [(tuple(o["mode"]), o["tau"]) for o in doc["autocorrelation"]]
    for b, c in zip(r["bands"], doc["bands"]):
        assert b["excess"] == c["excess"] and b["excess_screened"] == c["excess_screened"]


def test_the_euler_proposal_and_its_step_are_the_clis():
    r = fvk_sce.sample(**SHORT, proposal="euler", step=0.5, progress=False)
    doc = cli_json("sample", "--g", 0.1, "--n", 4, "--steps", 4000, "--runs", 2, "--seed", 3,
                   "--proposal", "euler", "--step", 0.5)
    np.testing.assert_array_equal(r["S"], np.array(doc["S"]))
    assert r["integrator"] == "mala" and r["step"] == 0.5


def test_sampler_jobs_merge_into_one_sampler():
    a = fvk_sce.sample(**dict(SHORT, runs=1), checkpoint=True, progress=False)
    b = fvk_sce.sample(**dict(SHORT, runs=1), first_run=1, checkpoint=True, progress=False)
    whole = fvk_sce.sample(**SHORT, progress=False)
    m = fvk_sce.merge([b, a])
    np.testing.assert_array_equal(m["S"], whole["S"])
    assert m["acceptance"] == whole["acceptance"]
    assert "autocorrelation" in m


def test_the_linear_sheet_is_sampled_without_bias():
    g, n = 0.5, 3
    r = fvk_sce.sample(g, n, 20_000, runs=4, linear=True, step=1.0, progress=False)
    nx, ny = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    n2 = (nx**2 + ny**2).astype(float)
    on = r["S_err"] > 0
    exact = 1 / (2 * g * n2[on] ** 2)
    # One pull per symmetry orbit (its modes share one estimate): within 5 standard errors
    # each, and without a common sign (their mean within 3 of its own standard errors).
    pull = np.unique(np.round((r["S"][on] - exact) / r["S_err"][on], 12))
    assert pull.size >= 5 and np.all(np.abs(pull) < 5), pull
    assert abs(np.mean(pull)) < 3 / np.sqrt(pull.size), pull
