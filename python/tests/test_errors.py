"""Bad input raises fvk_sce.InvalidArgument, a ValueError whose .param (the keyword), .value
(the offending value as the message writes it) and .valid (what would have been valid) are the
three parts of its message, for checks made in Rust (structured fields of the library's error)
and in the bindings alike."""

import re

import pytest

import fvk_sce


def raised(f, *args, **kwargs):
    with pytest.raises(fvk_sce.InvalidArgument) as e:
        f(*args, **kwargs)
    err = e.value
    assert isinstance(err, ValueError)
    # The attributes are the message's parts, not a second wording of it.
    assert str(err) == f"invalid {err.param} = {err.value}: {err.valid}"
    return err


def test_library_checks_carry_the_keyword_value_and_range():
    e = raised(fvk_sce.continuum, 0.1, q_min=2.0)
    assert (e.param, e.value, e.valid) == ("q_min", "2", "must satisfy 0 < q_min < cutoff = 1")
    e = raised(fvk_sce.lattice, -0.5, 4)
    assert (e.param, e.value, e.valid) == ("g", "-0.5", "must be a finite number >= 0")
    e = raised(fvk_sce.simulate, 0.1, 2, 1e-3, 100, burn_in=100, progress=False)
    assert (e.param, e.value, e.valid) == ("burn_in", "100", "must be < steps = 100")


def test_the_branch_end_is_a_range_too():
    e = raised(fvk_sce.ab, 5.0)
    assert e.param == "g" and e.value == "5"
    assert e.valid.endswith("valid range -0.5593055140119653 <= g <= 0.9119693725168053")


def test_a_library_name_that_is_another_keyword_here_is_renamed():
    # The library checks a series "order"; continuum's keyword is series_order.
    e = raised(fvk_sce.continuum, 0.1, series_order=0)
    assert e.param == "series_order" and e.value == "0"
    assert e.valid == "must satisfy 1 <= series_order <= 1000"
    assert raised(fvk_sce.series, 0).param == "order"


def test_checks_made_in_the_bindings_carry_the_same_attributes():
    e = raised(fvk_sce.lattice, 0.1, -1)
    assert (e.param, e.value, e.valid) == ("n", "-1", "must be a non-negative integer")
    e = raised(fvk_sce.lattice, 0.1, 4, modes="cube")
    assert (e.param, e.value, e.valid) == ("modes", '"cube"', "must be one of square, disk")
    e = raised(fvk_sce.gamma_exact, 2.0, 0.1)
    assert (e.param, e.value) == ("q", "2")
    e = raised(fvk_sce.coupling, thickness=1e-3, young=2e11, noise=1e-3)
    assert e.param == "friction" and e.value == "(missing)"


def test_values_are_written_in_their_shortest_form():
    assert raised(fvk_sce.ab, 1e300).value == "1e300"
    e = raised(fvk_sce.continuum, 0.1, cutoff=1e-300, q_min=1e-7)
    assert e.value == "1e-7" and e.valid.endswith("cutoff = 1e-300")


def test_an_instance_made_in_python_has_the_attributes_as_none():
    e = fvk_sce.InvalidArgument("made by hand")
    assert (e.param, e.value, e.valid) == (None, None, None)
    c = fvk_sce.ConvergenceError("made by hand")
    assert (c.message, c.method, c.reached, c.exit_code) == (None, None, None, None)


def test_a_numerical_failure_ends_with_the_clis_advice_in_keywords():
    with pytest.raises(fvk_sce.ConvergenceError) as e:
        fvk_sce.lattice(0.1, 8, tol=1e-300)
    assert re.search(r"; tol = 1e-300 is below what rounding allows here; use tol >= [0-9.e-]+$",
                     str(e.value)), str(e.value)
    assert "--" not in str(e.value)
    with pytest.raises(fvk_sce.ConvergenceError) as e:
        fvk_sce.simulate(0.1, 8, 1e-2, 100, runs=1, integrator="euler", progress=False)
    msg = str(e.value)
    assert "blow-up" in msg and re.search(r"try dt=[0-9.e-]+", msg) and "--" not in msg, msg
    suggested = float(re.search(r"try dt=([0-9.e-]+)", msg)[1])
    # The advice holds: the suggested step runs.
    fvk_sce.simulate(0.1, 8, suggested, 100, runs=1, integrator="euler", progress=False)


def test_a_tolerance_below_the_documented_range_is_refused():
    e = raised(fvk_sce.continuum, 0.1, tol=1e-15)
    assert (e.param, e.valid) == ("tol", "must satisfy 1e-14 <= tol < 1")


def test_a_negative_whole_number_is_an_invalid_argument_not_an_overflow():
    for f, kw in [(fvk_sce.series, dict(order=-1)), (fvk_sce.zero_d, dict(points=-5)),
                  (fvk_sce.simulate, dict(g=0.1, n=4, dt=1e-3, steps=10, seed=-1))]:
        e = raised(f, **kw)
        assert e.valid == "must be a non-negative integer", e
