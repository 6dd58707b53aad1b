import _thread
import signal
import threading
import time

import numpy as np
import pytest

import fvk_sce
from conftest import cli_json

SHORT = dict(g=0.1, n=4, dt=1e-3, steps=3000, runs=3, seed=7)


def cli_sim(**kw):
    args = ["simulate"]
    for k, v in kw.items():
        if v is True:
            args.append("--" + k.replace("_", "-"))
        else:
            args += ["--" + k.replace("_", "-"), v]
    return cli_json(*args)


@pytest.mark.parametrize("integrator", ["exp-lm", "euler"])
def test_simulate_matches_cli_bit_for_bit(integrator):
    r = fvk_sce.simulate(**SHORT, integrator=integrator, progress=False)
    doc = cli_sim(**SHORT, integrator=integrator)
    side = 2 * SHORT["n"] + 1
    assert r["S"].shape == (side, side) and r["S_err"].shape == (side, side)
    for k in ["S", "S_err", "S_mode", "S_mode_err"]:
        np.testing.assert_array_equal(r[k], np.array(doc[k]), err_msg=k)
    for k in ["g", "n", "dt", "steps", "burn_in", "runs", "seed", "integrator", "linear",
              "modes", "stationarity_z"]:
        assert r[k] == doc[k], k
    assert len(r["angles"]) == 4
    for ray, cray in zip(r["angles"], doc["angles"]):
        for k in ["n", "S", "S_err", "S_sce"]:
            assert list(ray[k]) == cray[k], k
        assert ray["fit"] == cray["fit"]
    assert "correlations" not in r


@pytest.mark.parametrize("precision", ["f32", "f64"])
def test_simulate_precision_matches_cli_bit_for_bit(precision):
    r = fvk_sce.simulate(**SHORT, precision=precision, progress=False)
    doc = cli_sim(**SHORT, integrator="exp-lm", precision=precision)
    for k in ["S", "S_err", "S_mode", "S_mode_err"]:
        np.testing.assert_array_equal(r[k], np.array(doc[k]), err_msg=k)


def test_simulate_f32_differs_from_f64_only_within_errors():
    # Same seed: the f32 cubic term perturbs each trajectory by rounding, so S moves, but by far
    # less than its standard error.
    a = fvk_sce.simulate(**SHORT, precision="f64", progress=False)
    b = fvk_sce.simulate(**SHORT, precision="f32", progress=False)
    on = a["S_err"] > 0
    assert not np.array_equal(a["S"][on], b["S"][on])
    assert np.all(np.abs(a["S"][on] - b["S"][on]) < a["S_err"][on])


def test_simulate_correlations_match_cli():
    kw = dict(g=0.2, n=3, dt=2e-3, steps=4000, runs=2, seed=3, integrator="exp-lm")
    r = fvk_sce.simulate(**kw, correlations=True, progress=False)
    doc = cli_sim(**kw, correlations=True)
    c, cc = r["correlations"], doc["correlations"]
    assert list(c["lags"]) == cc["lags"] and list(c["lag_steps"]) == cc["lag_steps"]
    assert c["lags_per_level"] == 16 == cc["lags_per_level"]
    assert len(c["modes"]) == len(cc["modes"]) > 0
    for m, cm in zip(c["modes"], cc["modes"]):
        assert list(m["n"]) == cm["n"]
        np.testing.assert_array_equal(m["C"], np.array(cm["C"], dtype=float))
        assert m["gamma_sce"] == cm["gamma_sce"]
    np.testing.assert_array_equal(r["S"], np.array(doc["S"]))


def test_simulate_linear_limit():
    # Linear model: S_n = 1/(2 g |n|^2) exactly in expectation (src/langevin/ensemble.rs doc test).
    r = fvk_sce.simulate(0.5, 2, 0.05, 20000, runs=2, burn_in=1000, integrator="exp",
                         linear=True, progress=False)
    n = 2
    assert abs(r["S"][n + 1, n] - 1.0) < 6 * r["S_err"][n + 1, n]


def test_simulate_accepts_float_counts():
    r = fvk_sce.simulate(0.1, 2, 1e-3, 1e3, runs=1.0, progress=False)
    assert r["steps"] == 1000 and r["runs"] == 1


@pytest.mark.parametrize("kw,value", [
    ("g", -0.1), ("n", 0), ("dt", 0.0), ("dt", float("nan")), ("steps", 0), ("steps", 1.5),
    ("runs", 0), ("integrator", "rk4"), ("modes", "hexagon"), ("burn_in", 3000),
    ("seed", -1), ("first_run", -1), ("corr_lags", 3), ("corr_lags", 512),
    ("precision", "f16"),
])
def test_simulate_bad_input(kw, value):
    args = dict(SHORT, progress=False)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.simulate(**args)


def test_simulate_dt_auto_is_the_cli_advised_step_bit_for_bit():
    kw = dict(SHORT, dt="auto", integrator="exp-lm")
    r = fvk_sce.simulate(**kw, progress=False)
    doc = cli_sim(**kw)
    assert r["dt"] == doc["dt"] and 0 < r["dt"] < 1
    np.testing.assert_array_equal(r["S"], np.array(doc["S"]))


@pytest.mark.parametrize("kw", [dict(integrator="euler"), dict(linear=True), dict(dt="fast")])
def test_simulate_dt_auto_only_for_exp_lm_on_the_cubic_model(kw):
    args = dict(SHORT, dt="auto", integrator="exp-lm", progress=False)
    args.update(kw)
    with pytest.raises(ValueError, match=r"^invalid dt = .*auto with integrator exp-lm"):
        fvk_sce.simulate(**args)


def test_simulate_linear_needs_positive_g():
    with pytest.raises(ValueError, match=r"^invalid g = 0"):
        fvk_sce.simulate(0.0, 2, 1e-3, 100, linear=True, progress=False)


def test_blow_up_raises_convergence_error():
    with pytest.raises(fvk_sce.ConvergenceError) as e:
        fvk_sce.simulate(0.1, 6, 10.0, 2000, runs=2, integrator="euler", burn_in=0,
                         progress=False)
    assert isinstance(e.value, RuntimeError)
    assert "blow-up" in e.value.message and e.value.exit_code == 1
    assert e.value.method == "Langevin integration" and "blow-up" in e.value.reached


def test_keyboard_interrupt_stops_the_run():
    # A run of hours; an interrupt (what Ctrl-C delivers) after 0.5 s must stop it promptly.
    # Python's own SIGINT handler is installed for the test: a process started in the background
    # of a non-interactive shell inherits SIGINT ignored, and then interrupt_main does nothing.
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        threading.Timer(0.5, _thread.interrupt_main).start()
        t = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            fvk_sce.simulate(0.1, 16, 1e-6, 10**9, runs=2, burn_in=0, progress=False)
        assert time.perf_counter() - t < 5.0
    finally:
        signal.signal(signal.SIGINT, old)


def test_gil_released_while_running():
    ticks = []
    result = {}

    def work():
        result["r"] = fvk_sce.simulate(0.1, 8, 1e-4, 20000, runs=2, progress=False)

    th = threading.Thread(target=work)
    th.start()
    while th.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.01)
    th.join()
    assert "r" in result and len(ticks) > 5
