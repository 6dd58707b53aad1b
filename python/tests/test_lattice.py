import numpy as np
import pytest

import fvk_sce
from conftest import cli_json


@pytest.mark.parametrize("g,n,kw", [
    (0.1, 8, {}),
    (0.5, 6, dict(modes="disk", tol=1e-10, iteration="baseline")),
])
def test_lattice_matches_cli(g, n, kw):
    gamma, info = fvk_sce.lattice(g, n, **kw)
    args = ["lattice", "--g", g, "--n", n]
    for k, v in kw.items():
        args += ["--" + k, v]
    doc = cli_json(*args)
    assert gamma.shape == (2 * n + 1, 2 * n + 1)
    np.testing.assert_array_equal(gamma, np.array(doc["gamma"]))
    for k in ["g", "n", "modes", "n_max", "sweeps", "residual", "max_rel_dev",
              "max_rel_dev_all_modes", "iteration"]:
        assert info[k] == doc[k], k
    assert "gamma" not in info
    for ray, cray in zip(info["angles"], doc["angles"]):
        assert ray["degrees"] == cray["degrees"]
        assert list(ray["S"]) == cray["S"] and list(ray["n"]) == cray["n"]
        assert ray["fit"] == cray["fit"]


def test_lattice_layout_and_continuum():
    n = 8
    gamma, info = fvk_sce.lattice(0.1, n, modes="disk")
    # gamma[N+nx, N+ny]: symmetric under n -> -n and the square's symmetries; 0 at n = 0.
    assert gamma[n, n] == 0.0
    g10 = gamma[n + 1, n]
    assert g10 > 0
    assert gamma[n - 1, n] == pytest.approx(g10, rel=1e-14)
    assert gamma[n, n + 1] == pytest.approx(g10, rel=1e-14)
    # Off the disk, 0.
    assert gamma[0, 0] == 0.0
    # src/lattice/mod.rs doc test: close to the continuum.
    assert info["residual"] <= 1e-12 and info["max_rel_dev_all_modes"] < 0.05


@pytest.mark.parametrize("kw,value", [
    ("g", -0.1), ("n", 0), ("n", -3), ("modes", "hexagon"), ("tol", 0.0), ("tol", 1.5),
    ("iteration", "newton"),
])
def test_lattice_bad_input(kw, value):
    args = dict(g=0.1, n=4)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.lattice(**args)


def test_lattice_closure_screened_raises_s_and_first_is_the_default():
    # closure="first" is the default call bit for bit; the screened closure (THEORY.md §9)
    # lowers every Γ at small g (Π > 0 screens the stress), so S = |n|²/(2Γ) is higher.
    n = 6
    g0, i0 = fvk_sce.lattice(0.01, n)
    g1, i1 = fvk_sce.lattice(0.01, n, closure="first")
    np.testing.assert_array_equal(g0, g1)
    assert i0["closure"] == i1["closure"] == "first"
    gs, info = fvk_sce.lattice(0.01, n, closure="screened")
    assert info["closure"] == "screened" and info["residual"] <= 1e-12
    on = g0 > 0
    assert np.array_equal(on, gs > 0)
    assert np.all(gs[on] < g0[on])
    # At small |n| the screening is largest (Π/|m|⁴ largest at small |m|): S up by > 10 %.
    assert g0[n + 1, n] / gs[n + 1, n] > 1.1
    # The same numbers as the CLI's.
    doc = cli_json("lattice", "--g", 0.01, "--n", n, "--closure", "screened")
    np.testing.assert_array_equal(gs, np.array(doc["gamma"]))


def test_lattice_bad_closure_names_the_argument():
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.lattice(0.1, 4, closure="second")
    assert e.value.param == "closure" and "first" in e.value.valid and "screened" in e.value.valid


def test_the_default_tolerance_gives_way_to_rounding_and_an_asked_one_does_not():
    # White noise at g = 0, N = 32: the transforms' rounding (~3e-12) is above 1e-12. The
    # default solve stops within it and says so; the same solve asked for 1e-13 exactly fails.
    gamma, info = fvk_sce.lattice(0.0, 32, noise="white", closure="screened")
    assert info["at_rounding"] and info["residual"] <= info["target"]
    assert info["target"] > 1e-12
    doc = cli_json("lattice", "--g", 0, "--n", 32, "--noise", "white", "--closure", "screened")
    np.testing.assert_array_equal(gamma, np.array(doc["gamma"]))
    with pytest.raises(fvk_sce.ConvergenceError):
        fvk_sce.lattice(0.0, 32, noise="white", closure="screened", tol=1e-13)


def test_lattice_dynamic_matches_cli_with_rates_and_traces():
    # The dynamic closure (THEORY.md §11) through Python is the CLI's solve, bit for bit, with
    # its rates and traces as arrays; the Itô identity C'(0+) = -D/2 and the rates' definition
    # (non_exponentiality = initial/inv_tau - 1) hold on what comes back.
    n = 3
    gamma, info = fvk_sce.lattice(0.1, n, modes="disk", closure="dynamic",
                                  trace=[(1, 0), (2, 1)])
    doc = cli_json("lattice", "--g", 0.1, "--n", n, "--modes", "disk", "--closure", "dynamic",
                   "--trace", "1,0", "--trace", "2,1")
    np.testing.assert_array_equal(gamma, np.array(doc["gamma"]))
    np.testing.assert_array_equal(info["S"], np.array(doc["S"]))
    for k in ["initial", "inv_tau", "half", "non_exponentiality"]:
        assert info["rates"][k].shape == gamma.shape
        np.testing.assert_array_equal(info["rates"][k], np.array(doc["rates"][k]))
    on = gamma > 0
    ne = info["rates"]["initial"][on] / info["rates"]["inv_tau"][on] - 1
    np.testing.assert_allclose(info["rates"]["non_exponentiality"][on], ne, rtol=1e-12,
                               atol=1e-14)
    # gamma is the initial rate D/(2S) with D = |n|^2 (conserved noise).
    x = np.arange(-n, n + 1)
    d = x[:, None] ** 2 + x[None, :] ** 2
    np.testing.assert_allclose(gamma[on], d[on] / (2 * info["S"][on]), rtol=1e-12)
    assert [tuple(t["n"]) for t in info["traces"]] == [(1, 0), (2, 1)]
    for t, ct in zip(info["traces"], doc["traces"]):
        np.testing.assert_array_equal(t["C"], np.array(ct["C"]))
        np.testing.assert_array_equal(t["R"], np.array(ct["R"]))
        nx, ny = t["n"]
        assert t["C"][0] == pytest.approx(info["S"][n + nx, n + ny], rel=1e-12)
        # The slope at t = 0 of the parabola through the first three nodes.
        slope = np.polyfit(t["t"][:3] - t["t"][0], t["C"][:3], 2)[1]
        assert slope == pytest.approx(-(nx**2 + ny**2) / 2, rel=5e-3)
