"""noise= on lattice, simulate and validity (the thermal sheet): the default is the
paper's conserved noise bit for bit; white noise meets its exact linear limit
S_n = 1/(2g|n|⁴) (THEORY.md §10), computed here from the formula, not from the library; the
Python results equal the CLI's `--noise white`; a bad name is an InvalidArgument."""

import numpy as np
import pytest

import fvk_sce
from conftest import cli_json


def radius4(n):
    k = np.arange(-n, n + 1)
    kx, ky = np.meshgrid(k, k, indexing="ij")
    return (kx * kx + ky * ky).astype(float) ** 2


def test_lattice_default_is_conserved_bit_for_bit_and_white_differs():
    g0, info0 = fvk_sce.lattice(0.1, 6)
    g1, info1 = fvk_sce.lattice(0.1, 6, noise="conserved")
    np.testing.assert_array_equal(g0, g1)
    assert info0["noise"] == "conserved" and info0["angles"][0]["fit"] is not None
    gw, infow = fvk_sce.lattice(0.1, 6, noise="white")
    assert infow["noise"] == "white"
    on = g0 > 0
    assert np.all(gw[on] != g0[on])
    # White rays have no fit of eq:S_n (the conserved noise's form): the key is absent.
    assert all("fit" not in a and "f_theta" not in a for a in infow["angles"])


def test_white_lattice_at_large_g_is_the_linear_limit():
    # Γ_n = g|n|⁴ + Σ K/(2Γ) with the sum O(1/g): at g = 1e6 the relative correction is
    # O(1/g²) = 1e-12, so S = 1/(2Γ) is 1/(2g|n|⁴) to ~1e-11.
    g, n = 1e6, 5
    gamma, _ = fvk_sce.lattice(g, n, noise="white")
    r4 = radius4(n)
    on = gamma > 0
    s = 0.5 / gamma[on]
    s_lin = 1.0 / (2.0 * g * r4[on])
    assert np.max(np.abs(s / s_lin - 1.0)) < 1e-9


def test_white_linear_simulation_meets_s_equals_one_over_2g_n4_within_errors():
    # The exponential integrator is exact for the linear model (an OU process per mode), so the
    # only deviation is statistical: 8 runs, errors between them (t with 7 dof).
    g, n = 0.5, 3
    r = fvk_sce.simulate(g, n, 0.05, 40_000, runs=8, integrator="exp", linear=True,
                         sce_start=True, seed=11, noise="white", progress=False)
    assert r["noise"] == "white"
    r4 = radius4(n)
    on = r["S_err"] > 0
    s_lin = 1.0 / (2.0 * g * r4[on])
    z = (r["S"][on] - s_lin) / r["S_err"][on]
    assert np.max(np.abs(z)) < 7.0, np.max(np.abs(z))
    ratio = r["S"][on] / s_lin - 1.0
    assert abs(np.mean(ratio)) < 0.02, np.mean(ratio)
    # ... and far from the conserved noise's 1/(2g|n|²), which differs by |n|² (up to 18 here).
    s_cons = 1.0 / (2.0 * g * np.sqrt(r4[on]))
    assert np.mean(np.abs(r["S"][on] / s_cons - 1.0)) > 0.5
    # White rays are not fitted.
    assert all("fit" not in a for a in r["angles"])


def test_white_simulate_matches_cli_bit_for_bit():
    kw = dict(g=0.1, n=3, dt=1e-3, steps=2000, runs=2, seed=5)
    r = fvk_sce.simulate(**kw, integrator="exp-lm", noise="white", progress=False)
    doc = cli_json("simulate", "--g", 0.1, "--n", 3, "--dt", 1e-3, "--steps", 2000, "--runs", 2,
                   "--seed", 5, "--integrator", "exp-lm", "--noise", "white")
    assert doc["noise"] == "white" and r["noise"] == "white"
    for k in ["S", "S_err", "S_mode"]:
        np.testing.assert_array_equal(r[k], np.array(doc[k]), err_msg=k)
    assert r["burn_in"] == doc["burn_in"]


def test_simulate_default_is_conserved_bit_for_bit():
    kw = dict(g=0.1, n=3, dt=1e-3, steps=2000, runs=2, seed=5, progress=False)
    a = fvk_sce.simulate(**kw)
    b = fvk_sce.simulate(**kw, noise="conserved")
    assert a["noise"] == "conserved"
    for k in ["S", "S_err", "S_mode"]:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_validity_noise_plans_its_own_cells_and_keeps_the_conserved_cache(tmp_path):
    kw = dict(g=[1.0], n=[2], modes=["square"], budget=0.3, runs=2, seed=2, out=tmp_path,
              progress=False)
    c = fvk_sce.validity(**kw)
    cached = sorted(p.name for p in (tmp_path / "cache").iterdir())
    again = fvk_sce.validity(**kw, noise="conserved")
    # The same cell, read from the same cache file: nothing new was simulated.
    assert sorted(p.name for p in (tmp_path / "cache").iterdir()) == cached
    assert again["cells"] == c["cells"] and "noise" not in c["cells"][0]
    w = fvk_sce.validity(**kw, noise="white")
    assert w["cells"][0]["noise"] == "white"
    assert len(list((tmp_path / "cache").iterdir())) > len(cached)
    # At g = 1, N = 2 the white sheet is nearly linear: its excess over the white SCE is small.
    assert abs(w["cells"][0]["excess_all"]) < 0.2


@pytest.mark.parametrize("call", [
    lambda: fvk_sce.lattice(0.1, 4, noise="pink"),
    lambda: fvk_sce.simulate(0.1, 2, 1e-3, 10, noise="thermal", progress=False),
    lambda: fvk_sce.validity(g=[1.0], n=[2], modes=["square"], noise="red", progress=False),
])
def test_a_bad_noise_name_is_an_invalid_argument(call):
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        call()
    assert e.value.param == "noise"
    assert "conserved" in e.value.valid and "white" in e.value.valid
