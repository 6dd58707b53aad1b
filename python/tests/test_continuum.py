import math

import numpy as np
import pytest

import fvk_sce
from conftest import cli_json, nan_none

COLUMNS = ["q", "exact", "shoot_q", "shoot_log", "two_point", "two_point_series", "small_q"]


def test_gamma_exact_reference_values():
    # tests/continuum.rs: Γ(1) = √3/4 at g = 0 (to 1e-16 relative).
    assert abs(fvk_sce.gamma_exact(1.0, 0.0) / (math.sqrt(3) / 4) - 1) < 1e-16
    assert fvk_sce.gamma_exact(1, 0) == fvk_sce.gamma_exact(1.0, 0.0)
    # Γ underflows cleanly to 0 far below the cut-off, and Γ(0) = 0.
    assert fvk_sce.gamma_exact(1e-300, 0.1) == 0.0 and fvk_sce.gamma_exact(0.0, 0.1) == 0.0
    # Γ(Λ) at the cut-off equals the continuum result's gamma_at_cutoff.
    c = fvk_sce.continuum(0.3, cutoff=2.0, points=3, method="exact")
    assert fvk_sce.gamma_exact(2.0, 0.3, cutoff=2.0) == c["gamma_at_cutoff"]


def test_gamma_exact_vectorised_equals_scalar_loop():
    q = np.geomspace(1e-8, 1.0, 300).reshape(3, 100)
    out = fvk_sce.gamma_exact(q, 0.2)
    assert out.shape == q.shape
    for idx in np.ndindex(q.shape):
        assert out[idx] == fvk_sce.gamma_exact(float(q[idx]), 0.2)
    assert np.array_equal(fvk_sce.gamma_exact(list(q[0]), 0.2), out[0])


def test_gamma_exact_matches_cli():
    doc = cli_json("continuum", "--g", 0.4, "--cutoff", 1.5, "--points", 50, "--method", "exact")
    q = np.array([p["q"] for p in doc["points"]])
    assert list(fvk_sce.gamma_exact(q, 0.4, cutoff=1.5)) == [p["exact"] for p in doc["points"]]


@pytest.mark.parametrize("kw,args", [
    ("q", dict(q=-1e-3, g=0.1)), ("q", dict(q=1.5, g=0.1)), ("q", dict(q=math.nan, g=0.1)),
    ("q", dict(q=np.array([0.5, 2.0]), g=0.1)),
    ("g", dict(q=0.5, g=-0.1)), ("g", dict(q=0.5, g=math.inf)),
    ("cutoff", dict(q=0.5, g=0.1, cutoff=0.0)), ("cutoff", dict(q=0.5, g=0.1, cutoff=-1.0)),
])
def test_gamma_exact_bad_input(kw, args):
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.gamma_exact(**args)


@pytest.mark.parametrize("kw,args", [
    ("q", dict(q="0.5", g=0.1)), ("q", dict(q=np.array(["0.5"]), g=0.1)),
    ("q", dict(q=np.array([0.5 + 1j]), g=0.1)), ("g", dict(q=0.5, g="0.5")),
])
def test_gamma_exact_refuses_strings_and_complex_by_type(kw, args):
    with pytest.raises(TypeError, match=rf"^{kw} must be "):
        fvk_sce.gamma_exact(**args)


@pytest.mark.parametrize("g,kw", [
    (0.1, {}),
    (0.95, dict(cutoff=2.0, points=40, q_min=1e-4, series_order=8)),
    (0.0, dict(method="shoot-log", tol=1e-12, points=30)),
])
def test_continuum_matches_cli(g, kw):
    c = fvk_sce.continuum(g, **kw)
    args = ["continuum", "--g", g]
    for k, v in kw.items():
        args += ["--" + k.replace("_", "-"), v]
    doc = cli_json(*args)
    n = len(doc["points"])
    for col in COLUMNS:
        cli = [p.get(col) for p in doc["points"]]
        if all(v is None for v in cli):
            assert col not in c or np.all(np.isnan(c[col]))
            continue
        assert len(c[col]) == n
        np.testing.assert_array_equal(c[col], np.array([nan_none(v) for v in cli], dtype=float))
    for k in ["g", "cutoff", "gamma_at_cutoff", "series_order", "A_alone"]:
        assert c[k] == doc[k]
    assert (None if c["AB_roots"] is None else list(c["AB_roots"])) == doc["AB_roots"]
    assert list(c["AB_series"]) == doc["AB_series"]
    # Shooting is deterministic: its Γ(Λ) matches too; the run times do not.
    assert c["shooting_gamma_at_cutoff"] == doc["shooting_gamma_at_cutoff"]
    assert c["max_rel_err"] == {k: v for k, v in doc["max_rel_err"].items()}


@pytest.mark.parametrize("kw,value", [
    ("g", -1.0), ("cutoff", 0.0), ("points", 1), ("points", -5), ("q_min", 0.0), ("q_min", 2.0),
    ("method", "newton"), ("tol", 0.0), ("tol", 1.0), ("series_order", 0),
])
def test_continuum_bad_input(kw, value):
    args = dict(g=0.1, points=10)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = ") as e:
        fvk_sce.continuum(**args)
    assert "--" not in str(e.value)
    if kw == "series_order":
        assert "1 <= series_order <= 1000" in str(e.value)


def test_the_screened_closure_sits_beside_the_exact_first_order_and_equals_the_cli():
    c = fvk_sce.continuum(0.1, points=8, closure="screened")
    assert c["closure"] == "screened"
    # The exact column is the first order's closed form; screening lowers Γ everywhere.
    for q, e, s in zip(c["q"], c["exact"], c["screened"]):
        assert abs(e / fvk_sce.gamma_exact(q, 0.1) - 1) < 1e-14
        assert 0 < s < e
    v = cli_json("continuum", "--g", "0.1", "--points", "8", "--closure", "screened")
    assert [p["screened"] for p in v["points"]] == list(c["screened"])


def test_the_white_screened_continuum_has_the_scsa_exponent():
    # η(2) = 4/(2 + √16) = 2/3 (Le Doussal & Radzihovsky's closed form).
    c = fvk_sce.continuum(0.1, points=4, closure="screened", noise="white", components=2)
    assert abs(c["exponent_at_q_min"] - (4 - 2 / 3)) < 0.005


def test_options_of_the_screened_closure_are_refused_with_the_first_order():
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.continuum(0.1, noise="white")
    assert e.value.param == "noise"
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.continuum(0.1, components=2)
    assert e.value.param == "components"
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.continuum(0.1, closure="third")
    assert e.value.param == "closure"


@pytest.mark.parametrize("q", [0.5, np.float32(0.5), np.int64(0), np.array(0.5)])
def test_gamma_exact_of_a_scalar_of_any_numeric_type_is_a_float(q):
    x = fvk_sce.gamma_exact(q, 0.1)
    assert type(x) is float and x == fvk_sce.gamma_exact(float(q), 0.1)


def test_gamma_exact_at_a_huge_coupling_is_finite_where_g_q4_is():
    # Γ ≈ g q⁴ (1 + O(1/g)) for g ≫ 1: finite although intermediate products overflow.
    x = fvk_sce.gamma_exact(0.5, 1e308)
    assert math.isfinite(x) and abs(x / (1e308 * 0.5**4) - 1) < 1e-6
