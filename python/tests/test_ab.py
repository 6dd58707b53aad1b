import math

import numpy as np
import pytest

import fvk_sce
from conftest import cli_json

# tests/ab.rs: the g = 0 root and the folds to 20 digits.
A0, B0 = 0.13741176714709582881, -0.26540883991488907129
G_FOLD, G_END = 0.91196937251680534494, -0.5593055140119653


def rel(x, y):
    return abs(x / y - 1.0)


def test_ab_at_zero_matches_reference():
    a, b = fvk_sce.ab(0.0)
    assert rel(a, A0) < 1e-15 and rel(b, B0) < 1e-15
    # THEORY.md §4: A ≈ 0.1374, B ≈ −0.2654; an int is accepted.
    a, b = fvk_sce.ab(0)
    assert abs(a - 0.1374) < 5e-5 and abs(b + 0.2654) < 5e-5


def test_paper_series_values():
    # src/lib.rs doc test: A ≈ 0.1736, B ≈ −0.2329 at g = 0.1.
    a, b = fvk_sce.ab(0.1)
    assert abs(a - 0.1736) < 1e-3 and abs(b + 0.2329) < 1e-3


def test_fold_matches_reference_and_cli():
    f = fvk_sce.fold()
    assert rel(f["g_fold"], G_FOLD) < 1e-12
    assert rel(f["g_end_negative"], G_END) < 1e-12
    assert f == cli_json("fold")


def test_ab_matches_cli_bit_for_bit():
    gs = [0.0, 0.1, 0.5, 0.9, -0.3, -0.55, 0.9119693725168053]
    doc = cli_json("ab", "--g", *gs)
    for row in doc["points"]:
        assert fvk_sce.ab(row["g"]) == (row["A"], row["B"])
    a, b = fvk_sce.ab(np.array(gs))
    assert list(a) == [r["A"] for r in doc["points"]]
    assert list(b) == [r["B"] for r in doc["points"]]


def test_ab_vectorised_equals_scalar_loop():
    g = np.linspace(-0.55, 0.91, 24).reshape(4, 6)
    a, b = fvk_sce.ab(g)
    assert a.shape == g.shape and b.shape == g.shape
    for idx in np.ndindex(g.shape):
        assert (a[idx], b[idx]) == fvk_sce.ab(float(g[idx]))
    # lists, float32 and non-contiguous arrays go through numpy.
    a2, _ = fvk_sce.ab(list(g.ravel()))
    assert np.array_equal(a2, a.ravel())
    a3, _ = fvk_sce.ab(g[:, ::2])
    assert np.array_equal(a3, a[:, ::2])
    a4, _ = fvk_sce.ab(np.float32(0.25))
    assert a4 == fvk_sce.ab(float(np.float32(0.25)))[0]
    a0, _ = fvk_sce.ab(np.array([]))
    assert a0.shape == (0,)


@pytest.mark.parametrize("g", [2.0, -1.0, math.nan, math.inf])
def test_ab_bad_g(g):
    with pytest.raises(ValueError, match=r"^invalid g = "):
        fvk_sce.ab(g)
    with pytest.raises(ValueError, match=r"^invalid g = "):
        fvk_sce.ab(np.array([0.0, g]))


def test_ab_bad_type():
    # A string is not parsed as a number: a TypeError naming the argument.
    with pytest.raises(TypeError, match="^g must be a real number"):
        fvk_sce.ab("zero")


def test_series_matches_cli():
    for order in [1, 4, 12]:
        a, b, radius = fvk_sce.series(order)
        doc = cli_json("series", "--order", order)
        assert list(a) == doc["A"] and list(b) == doc["B"]
        assert radius == doc["radius"]
        assert len(a) == order + 1
    a, b, _ = fvk_sce.series()
    assert rel(a[0], A0) < 1e-15 and rel(b[0], B0) < 1e-15 and len(a) == 5
    # The paper's series: A ≈ 0.137 + 0.336g + 0.243g², B ≈ −0.265 + 0.360g − 0.395g².
    assert np.allclose(a[:3], [0.137, 0.336, 0.243], atol=1e-3)
    assert np.allclose(b[:3], [-0.265, 0.360, -0.395], atol=1e-3)


@pytest.mark.parametrize("order", [0, -1, 1001, 2.5])
def test_series_bad_order(order):
    with pytest.raises(ValueError, match=r"^invalid order = "):
        fvk_sce.series(order)


@pytest.mark.parametrize("order", ["four", "4", True])
def test_series_order_of_another_type(order):
    with pytest.raises(TypeError, match=r"^order must be an integer"):
        fvk_sce.series(order)


def test_docstrings():
    for name in fvk_sce.__all__:
        doc = getattr(fvk_sce, name).__doc__
        assert doc and len(doc) > 100, name
    assert "eq:A,B 1" in fvk_sce.ab.__doc__
    assert "eq:disc integ equ" in fvk_sce.lattice.__doc__


def test_screened_constants_match_cli_and_approximate_the_screened_continuum():
    gs = [0.0, 0.3]
    doc = cli_json("ab", "--closure", "screened", "--g", *gs)
    c, a, b = fvk_sce.ab(np.array(gs), closure="screened")
    assert list(c) == [r["C"] for r in doc["points"]]
    assert list(a) == [r["A"] for r in doc["points"]]
    assert list(b) == [r["B"] for r in doc["points"]]
    # The approximation they define, against the screened continuum solved on its own grid.
    cont = fvk_sce.continuum(0.3, closure="screened", points=30)
    q = cont["q"]
    beta = 2.0 / 5.0
    approx = q**4 * np.sqrt(c[1]) * (a[1] - np.log(q)) ** beta * (1.0 + b[1] * q)
    assert np.max(np.abs(approx / cont["screened"] - 1.0)) < 0.06
    assert np.allclose(approx, cont["screened_two_point"], rtol=1e-12)


def test_screened_ab_refuses_what_it_lacks():
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.ab(0.1, components=2.0)
    assert e.value.param == "components"
    with pytest.raises(ValueError, match="fold"):
        fvk_sce.ab(2.0, closure="screened")
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        fvk_sce.ab(0.1, closure="third")
    assert e.value.param == "closure"


@pytest.mark.parametrize("g", [0.5, np.float64(0.5), np.float32(0.5), np.float16(0.5),
                               np.int64(0), np.uint8(0), np.array(0.5), 0])
def test_a_scalar_of_any_numeric_type_gives_floats(g):
    a, b = fvk_sce.ab(g)
    assert type(a) is float and type(b) is float
    assert (a, b) == fvk_sce.ab(float(g))
