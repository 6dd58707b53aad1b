"""The cases of test_walker.py: every public function of fvk_sce, every argument, probed with
wrong types (str, bool, None, complex, bytes, a list where a scalar is expected and the reverse),
NaN, ±inf, negatives, zero, huge values and numpy scalar types, each with what must happen.

Run as a script (``python walker.py FIRST TMPDIR``) it calls the cases from index FIRST on and
prints one JSON line per case (what was raised, its .param, its message, a fingerprint of a
result), so that the test can run it in a subprocess and an abort ends only that case.

What must happen (``want``):
    "same"          returns, with the base call's result (a numpy or other spelling of the same
                    value gives the same answer)
    "ok"            returns
    "type"          TypeError whose message starts with the argument's name
    ("invalid", p)  InvalidArgument with .param == p and a message "invalid p = …: range"
    ("size", p)     the size guard's InvalidArgument: .param == p, the memory it needs and what
                    fits
    "converge"      ConvergenceError
"""

import json
import math
import os
import pathlib
import sys

import numpy as np

import fvk_sce

NAN, INF = math.nan, math.inf
F = 0.125  # a base value exact in float32 too, so np.float32(F) must give the same result


def case(fn, base, param, value, want, note=""):
    return dict(fn=fn, base=base, param=param, value=value, want=want, note=note)


def real_param(fn, base, param, values, none="type", numpy=True, array=False):
    """The probes of a real-number argument (of an array of them, if `array`): wrong types,
    numpy spellings of its base value, and `values` {value: want}."""
    wrong = ["0.5", True, np.bool_(True), 0.5 + 0j, np.complex128(0.5), b"0.5"]
    out = [case(fn, base, param, v, "type", repr(v)) for v in wrong + ([] if array else [[F]])]
    out.append(case(fn, base, param, None, none, "None"))
    if numpy:
        b = base[1][param]
        spellings = [np.float64(b), np.array(b), float(b)]
        if float(np.float32(b)) == b:
            spellings.append(np.float32(b))
        for v in spellings:
            out.append(case(fn, base, param, v, "same", f"{type(v).__name__}"))
        if float(b).is_integer():
            out += [case(fn, base, param, v, "same", type(v).__name__)
                    for v in [int(b), np.int64(int(b))]]
    out += [case(fn, base, param, v, w, repr(v)) for v, w in values.items()]
    return out


def count_param(fn, base, param, values, none="type"):
    """The probes of a whole-number argument: wrong types, fractional and non-finite floats,
    numpy and float spellings of its base value, and `values` {value: want}."""
    b = base[1][param]
    out = [case(fn, base, param, v, "type", repr(v))
           for v in [str(b), True, np.bool_(True), b + 0j, [b], b"1"]]
    out.append(case(fn, base, param, None, none, "None"))
    out += [case(fn, base, param, v, ("invalid", param), repr(v))
            for v in [2.5, NAN, INF, -INF, -1, -1.0, 10**30, np.float64(-3.0)]]
    out += [case(fn, base, param, v, "same", type(v).__name__)
            for v in [np.int64(b), np.int32(b), np.uint16(b), float(b), np.float64(b)]]
    out += [case(fn, base, param, v, w, repr(v)) for v, w in values.items()]
    return out


def flag_param(fn, base, param, other="ok"):
    """A flag: only True and False (and numpy.bool_); None is its default."""
    b = base[1].get(param, False)
    out = [case(fn, base, param, v, "type", repr(v))
           for v in ["False", "True", "", 1, 0, 1.0, np.int64(1), [True]]]
    out += [case(fn, base, param, v, "same", repr(v)) for v in [np.bool_(b), b]]
    out.append(case(fn, base, param, not b, other, "the other value"))
    return out


def choice_param(fn, base, param, names, none="ok", others="ok"):
    """A name: a str among `names`; anything else by type; None its default."""
    out = [case(fn, base, param, v, "type", repr(v)) for v in [1, True, 1.5, [names[0]], b"x"]]
    out.append(case(fn, base, param, "bogus", ("invalid", param), "'bogus'"))
    out.append(case(fn, base, param, None, none, "None"))
    out += [case(fn, base, param, v, others, repr(v)) for v in names]
    return out


def path_param(fn, base, param, tmp):
    return [case(fn, base, param, v, "type", repr(v)) for v in [1, True, 1.5, [tmp]]] + [
        case(fn, base, param, pathlib.Path(tmp) / f"{fn}-{param}", "ok", "pathlib.Path")]


def cases(tmp):
    tmp = str(tmp)
    out = []
    sizes = lambda p: {10**15: ("size", p)}

    # ab: g is a real or an array of them.
    b = ("ab", dict(g=F))
    out += real_param("ab", b, "g", {NAN: ("invalid", "g"), INF: ("invalid", "g"),
                                     -INF: ("invalid", "g"), -1.0: ("invalid", "g"),
                                     0.0: "ok", 1e300: ("invalid", "g")}, array=True)
    out += [case("ab", b, "g", v, "ok", repr(v)) for v in
            [[F, F], (F, 0.0), np.array([F, F]), np.array([[F]]), [], np.arange(3) / 10]]
    out += [case("ab", b, "g", v, "type", repr(v)) for v in
            [np.array([F + 1j]), np.array(["0.1"]), np.array([True]), [F, None], [[F], [F, F]],
             ["0.1"], {"g": F}]]
    out += choice_param("ab", b, "closure", ["first"])
    out.append(case("ab", b, "closure", "screened", "ok", "the screened closure"))
    out.append(case("ab", ("ab", dict(g=0.95, closure="screened")), "g", 0.95, ("invalid", "g"),
                    "past the first order's fold: refused before any solve"))
    out += real_param("ab", b, "components", {2.0: ("invalid", "components")}, none="same",
                      numpy=False)

    out.append(case("fold", ("fold", {}), None, None, "ok", "no arguments"))

    b = ("series", dict(order=4))
    out += count_param("series", b, "order", {0: ("invalid", "order"), 1000: "ok",
                                              1001: ("invalid", "order"),
                                              10**15: ("invalid", "order")}, none="same")

    steel = dict(thickness=5e-4, young=2e11, noise=5e-3, friction=20.0)
    b = ("coupling", steel)
    for p in ["thickness", "young", "noise", "friction"]:
        bad = {v: ("invalid", p) for v in [NAN, INF, -INF, -1.0, 0.0]}
        bad[1e300] = ("invalid", "thickness") if p == "thickness" else "ok"
        out += real_param("coupling", b, p, bad, none="type" if p != "friction" else
                          ("invalid", "friction"))
    out += real_param("coupling", ("coupling", dict(steel, poisson=0.25)), "poisson",
                      {NAN: ("invalid", "poisson"), INF: ("invalid", "poisson"),
                       -1.0: ("invalid", "poisson"), 0.0: "ok", 0.5: "ok",
                       1e300: ("invalid", "poisson")}, none="ok")
    for p in ["density", "damping_rate"]:
        out.append(case("coupling", b, p, 8e3, ("invalid", "friction"),
                        "with friction: not both"))
    out += real_param("coupling", ("coupling", dict(thickness=5e-4, young=2e11, noise=5e-3,
                                                    density=8e3, damping_rate=4.0)),
                      "damping_rate", {NAN: ("invalid", "damping_rate"),
                                       -1.0: ("invalid", "damping_rate"),
                                       0.0: ("invalid", "damping_rate"), 1e300: "ok"},
                      none=("invalid", "damping_rate"))

    b = ("gamma_exact", dict(q=0.5, g=F))
    out += real_param("gamma_exact", b, "q", {NAN: ("invalid", "q"), INF: ("invalid", "q"),
                                              -1.0: ("invalid", "q"), 0.0: "ok",
                                              1e300: ("invalid", "q")}, array=True)
    out += [case("gamma_exact", b, "q", v, "ok", repr(v)) for v in
            [[0.5, 0.25], np.ones((2, 2)), [0.5]]]
    out += [case("gamma_exact", b, "q", v, "type", repr(v)) for v in
            [np.array([0.5 + 0j]), np.array(["0.5"]), [0.5, "x"]]]
    out += real_param("gamma_exact", b, "g", {NAN: ("invalid", "g"), INF: ("invalid", "g"),
                                              -1.0: ("invalid", "g"), 0.0: "ok",
                                              1e300: "ok"})
    out += real_param("gamma_exact", ("gamma_exact", dict(q=0.5, g=F, cutoff=1.0)), "cutoff", {NAN: ("invalid", "cutoff"), INF: ("invalid", "cutoff"),
                                 -1.0: ("invalid", "cutoff"), 0.0: ("invalid", "cutoff"),
                                 1e300: "ok"}, none="same")

    b = ("continuum", dict(g=F, points=5, method="exact", q_min=2.0**-10, tol=2.0**-20,
                           series_order=4, cutoff=1.0))
    out += real_param("continuum", b, "g", {NAN: ("invalid", "g"), INF: ("invalid", "g"),
                                            -1.0: ("invalid", "g"), 0.0: "ok", 1e300: "ok"})
    out += real_param("continuum", b, "cutoff", {NAN: ("invalid", "cutoff"),
                                                 -1.0: ("invalid", "cutoff"),
                                                 0.0: ("invalid", "cutoff"), 1e300: "ok"},
                      none="same")
    out += count_param("continuum", b, "points", {0: ("invalid", "points"),
                                                  1: ("invalid", "points"), 2: "ok",
                                                  **sizes("points")}, none="ok")
    out += real_param("continuum", b, "q_min", {NAN: ("invalid", "q_min"),
                                                -1.0: ("invalid", "q_min"),
                                                0.0: ("invalid", "q_min"),
                                                1e300: ("invalid", "q_min")}, none="ok")
    out += choice_param("continuum", b, "method", ["exact", "shoot-q", "shoot-log", "all"])
    out += real_param("continuum", b, "tol", {NAN: ("invalid", "tol"), 1e-15: ("invalid", "tol"),
                                              0.0: ("invalid", "tol"), 1.0: ("invalid", "tol"),
                                              1e-14: "ok", 1e300: ("invalid", "tol")},
                      none="same")
    out += count_param("continuum", b, "series_order", {0: ("invalid", "series_order"),
                                                        1001: ("invalid", "series_order")},
                       none="same")
    out += choice_param("continuum", b, "closure", ["first"], none="same")
    out.append(case("continuum", b, "closure", "screened", ("invalid", "method"),
                    "method given with the screened closure"))
    scr = ("continuum", dict(g=F, points=5, q_min=2.0**-10, closure="screened"))
    for p, v in [("method", "exact"), ("tol", 1e-8), ("series_order", 4),
                 ("method", "bogus")]:
        out.append(case("continuum", scr, p, v, ("invalid", p), "refused by the CLI too"))
    out += choice_param("continuum", scr, "noise", ["conserved", "white"], none="same")
    out += real_param("continuum", scr, "components", {NAN: ("invalid", "components"),
                                                       0.5: ("invalid", "components"),
                                                       2.0: "ok"}, none="same", numpy=False)
    out += [case("continuum", b, p, v, ("invalid", p), "screened closure only")
            for p, v in [("noise", "white"), ("components", 2.0)]]

    b = ("lattice", dict(g=F, n=2))
    out += real_param("lattice", b, "g", {NAN: ("invalid", "g"), INF: ("invalid", "g"),
                                          -1.0: ("invalid", "g"), 0.0: "ok",
                                          1e300: ("invalid", "g")})
    out += count_param("lattice", b, "n", {0: ("invalid", "n"), 10**15: ("invalid", "n"),
                                           12000: ("size", "n")})
    out += choice_param("lattice", b, "modes", ["square", "disk"])
    out += real_param("lattice", ("lattice", dict(g=F, n=2, tol=2.0**-20)), "tol",
                      {NAN: ("invalid", "tol"), 0.0: ("invalid", "tol"),
                       -1.0: ("invalid", "tol"), 1e300: ("invalid", "tol"),
                       1e-300: "converge"}, none="ok")
    out += choice_param("lattice", b, "iteration", ["anderson", "baseline"])
    out += choice_param("lattice", b, "closure", ["first", "screened", "dynamic"])
    out += choice_param("lattice", b, "noise", ["conserved", "white"])
    out += real_param("lattice", ("lattice", dict(g=F, n=2, closure="screened",
                                                  components=2.0)), "components",
                      {NAN: ("invalid", "components"), 0.5: ("invalid", "components")},
                      none="ok")
    out.append(case("lattice", b, "components", 2.0, ("invalid", "components"),
                    "screened closure only"))
    bd = ("lattice", dict(g=F, n=2, closure="dynamic", trace=(1, 0)))
    out += [case("lattice", bd, "trace", v, "type", repr(v))
            for v in ["1,0", True, 1.5, ("1", 0), (True, 0), [(1, 0), 1], b"x"]]
    out += [case("lattice", bd, "trace", v, "same", repr(v))
            for v in [[(1, 0)], np.array([1, 0]), (np.int64(1), 0), (1.0, 0.0)]]
    out += [case("lattice", bd, "trace", v, "ok", repr(v))
            for v in [None, [], [(1, 0), (-2, 1)], np.array([[1, 0], [0, 2]])]]
    out += [case("lattice", bd, "trace", v, ("invalid", "trace"), repr(v))
            for v in [(3, 0), (0, 0), (2**70, 0), (1.5, 0)]]
    out.append(case("lattice", b, "trace", (1, 0), ("invalid", "trace"),
                    "dynamic closure only"))

    dt = 2.0**-10
    sim = dict(g=F, n=2, dt=dt, steps=20, runs=2, progress=False)
    b = ("simulate", sim)
    out += real_param("simulate", b, "g", {NAN: ("invalid", "g"), INF: ("invalid", "g"),
                                           -1.0: ("invalid", "g"), 0.0: "ok",
                                           1e300: ("invalid", "g")})
    out += count_param("simulate", b, "n", {0: ("invalid", "n"), 10**15: ("invalid", "n"),
                                            16000: ("size", "n")})
    dts = [case("simulate", b, "dt", v, w, repr(v)) for v, w in
           {"auto": "ok", "bogus": ("invalid", "dt"), NAN: ("invalid", "dt"),
            INF: ("invalid", "dt"), -1.0: ("invalid", "dt"), 0.0: ("invalid", "dt"),
            1e300: "converge"}.items()]
    out += dts + [case("simulate", b, "dt", v, "type", repr(v))
                  for v in [True, None, 0.5 + 0j, [dt], b"auto"]]
    out += [case("simulate", b, "dt", v, "same", type(v).__name__)
            for v in [np.float32(dt), np.float64(dt), np.array(dt)]]
    out += count_param("simulate", b, "steps", {0: ("invalid", "steps"), 1: "ok"})
    out += count_param("simulate", b, "runs", {0: ("invalid", "runs"), 1: "ok",
                                               **sizes("runs")}, none="ok")
    out += choice_param("simulate", b, "integrator",
                        ["exp-lm", "exp", "lm", "euler", "rock", "exp-rock"])
    out += choice_param("simulate", b, "modes", ["square", "disk"])
    out += count_param("simulate", ("simulate", dict(sim, burn_in=10)), "burn_in",
                       {0: "ok", 20: ("invalid", "burn_in"), 10**15: ("invalid", "burn_in")},
                       none="same")
    out += count_param("simulate", ("simulate", dict(sim, seed=1)), "seed",
                       {0: "ok", 10**15: "ok", 2**64 - 1: "ok"}, none="same")
    for p in ["linear", "sce_start", "correlations", "checkpoint"]:
        out += flag_param("simulate", b, p)
    out += flag_param("simulate", ("simulate", dict(sim, progress=False)), "progress")
    out += count_param("simulate", ("simulate", dict(sim, first_run=0)), "first_run",
                       {10**15: "ok", 2**64 - 1: ("invalid", "first_run")}, none="same")
    out += count_param("simulate", ("simulate", dict(sim, corr_lags=16)), "corr_lags",
                       {0: ("invalid", "corr_lags"), 5: ("invalid", "corr_lags"),
                        10**15: ("invalid", "corr_lags")}, none="ok")
    out += choice_param("simulate", b, "precision", ["f64", "f32"])
    out += choice_param("simulate", b, "noise", ["conserved", "white"])
    out += [case("simulate", b, "resume", v, w, n) for v, w, n in [
        (b"garbage", ("invalid", "resume"), "not JSON"),
        (b"{}", ("invalid", "resume"), "not a checkpoint"),
        (1, "type", "an int"), (2.5, "type", "a float"),
        (os.path.join(tmp, "missing.json"), ("invalid", "resume"), "no such file"),
        ({"S": 1}, ("invalid", "resume"), "a dict without a checkpoint")]]
    out.append(case("simulate", b, "resume", "CHECKPOINT_OTHER", ("invalid", "resume"),
                    "a checkpoint of another configuration"))
    out.append(case("simulate", b, "resume", "CHECKPOINT_SAME", "ok",
                    "its own finished checkpoint"))
    out += path_param("simulate", b, "out", tmp)
    out += count_param("simulate", ("simulate", dict(sim, checkpoint_every=5)),
                       "checkpoint_every", {0: "ok", 10**15: "ok"}, none="same")

    smp = dict(g=F, n=2, steps=20, runs=2, progress=False)
    b = ("sample", smp)
    out += real_param("sample", b, "g", {NAN: ("invalid", "g"), -1.0: ("invalid", "g"),
                                         0.0: "ok", 1e300: ("invalid", "g")})
    out += count_param("sample", b, "n", {0: ("invalid", "n"), 16000: ("size", "n")})
    out += count_param("sample", b, "steps", {0: ("invalid", "steps")})
    out += count_param("sample", b, "runs", {0: ("invalid", "runs"), **sizes("runs")},
                       none="ok")
    out += real_param("sample", ("sample", dict(smp, step=0.25)), "step",
                      {NAN: ("invalid", "step"), INF: ("invalid", "step"),
                       -1.0: ("invalid", "step"), 0.0: ("invalid", "step"), 1e300: "ok"},
                      none="ok")
    out.append(case("sample", ("sample", dict(smp, proposal="euler")), "step", 2.5,
                    ("invalid", "step"), "the Euler proposal needs step < 2"))
    out += choice_param("sample", b, "proposal", ["exp", "euler"])
    out += choice_param("sample", b, "modes", ["square", "disk"])
    out += count_param("sample", ("sample", dict(smp, lags=16)), "lags",
                       {0: ("invalid", "lags"), 5: ("invalid", "lags"),
                        10**15: ("invalid", "lags")}, none="same")
    for p in ["linear", "sce_start", "checkpoint"]:
        out += flag_param("sample", b, p)
    out += count_param("sample", ("sample", dict(smp, seed=1)), "seed", {0: "ok"}, none="same")
    out += count_param("sample", ("sample", dict(smp, first_run=0)), "first_run",
                       {10**15: "ok"}, none="same")
    out += path_param("sample", b, "out", tmp)
    out += flag_param("sample", ("sample", dict(smp, progress=False)), "progress")
    out += count_param("sample", ("sample", dict(smp, burn_in=10)), "burn_in",
                       {0: "ok", 20: ("invalid", "burn_in")}, none="same")
    out += count_param("sample", ("sample", dict(smp, checkpoint_every=5)), "checkpoint_every",
                       {0: "ok"}, none="same")
    out += [case("sample", b, "resume", v, w, n) for v, w, n in [
        (b"garbage", ("invalid", "resume"), "not JSON"), (1, "type", "an int"),
        ("CHECKPOINT_SAME", ("invalid", "resume"), "a simulation's checkpoint")]]

    b = ("merge", dict(checkpoints="CHECKPOINTS"))
    out += [case("merge", b, "checkpoints", v, w, n) for v, w, n in [
        (None, "type", "None"), (1, "type", "an int"), (2.5, "type", "a float"),
        ([1], "type", "a list of an int"), ([], ("invalid", "checkpoints"), "empty"),
        ([b"garbage"], ("invalid", "checkpoints"), "not JSON"),
        (b"{}", ("invalid", "checkpoints"), "not a checkpoint"),
        (os.path.join(tmp, "missing.json"), ("invalid", "checkpoints"), "no such file"),
        ("CHECKPOINT", "same", "one checkpoint, not in a list"),
        ("CHECKPOINT_DICT", "same", "simulate's dict"),
        ("CHECKPOINT_PATH", "same", "a file"),
        ("CHECKPOINT_TWICE", ("invalid", "checkpoints"), "overlapping runs")]]
    # A checkpoint edited or cut short: every field is checked (src/langevin/validate.rs).
    out += [case("merge", b, "checkpoints", ("CORRUPT", k), ("invalid", "checkpoints"), k)
            for k in CORRUPTIONS]

    b = ("zero_d", dict(field="real", points=3))
    out += choice_param("zero_d", b, "field", ["real", "complex"], none="same")
    out += count_param("zero_d", b, "points", {0: ("invalid", "points"),
                                               1: ("invalid", "points"), **sizes("points")},
                       none="ok")

    cache = os.path.join(tmp, "validity")
    val = dict(g=[F], n=[2], modes=["square"], budget=0.01, runs=2, out=cache, progress=False)
    b = ("validity", val)
    out += [case("validity", b, "g", v, w, repr(v)) for v, w in [
        (F, "same"), ((F,), "same"), (np.array([F]), "same"), (np.float32(F), "same"),
        ([NAN], ("invalid", "g")), ([-1.0], ("invalid", "g")), ([INF], ("invalid", "g")),
        ([F, F], ("invalid", "g")), ([], ("invalid", "g")), ([1e300], ("invalid", "g")),
        ("0.125", "type"), (["0.125"], "type"), (True, "type"), ([True], "type"),
        ([F + 0j], "type"), (b"x", "type"), (1 + 0j, "type")]]
    out += [case("validity", b, "n", v, w, repr(v)) for v, w in [
        (2, "same"), (np.int64(2), "same"), ([2.0], "same"), (np.array([2]), "same"),
        ([1], ("invalid", "n")), ([65], ("invalid", "n")), ([2.5], ("invalid", "n")),
        ([-2], ("invalid", "n")), ([], ("invalid", "n")), ([10**15], ("invalid", "n")),
        ("2", "type"), (["2"], "type"), (True, "type"), ([None], "type")]]
    out += [case("validity", b, "modes", v, w, repr(v)) for v, w in [
        ("square", "same"), (("square",), "same"), (["bogus"], ("invalid", "modes")),
        ([], ("invalid", "modes")), ([1], "type"), (1, "type"), ([None], "type")]]
    out += real_param("validity", b, "budget", {NAN: ("invalid", "budget"),
                                                INF: ("invalid", "budget"),
                                                -1.0: ("invalid", "budget"),
                                                0.0: ("invalid", "budget"),
                                                1e300: ("invalid", "budget")}, none="skip",
                      numpy=False)
    out += [case("validity", b, "budget", v, "same", type(v).__name__)
            for v in [np.float64(0.01), np.array(0.01)]]
    out += count_param("validity", b, "runs", {0: ("invalid", "runs"), 1: ("invalid", "runs"),
                                               **sizes("runs")}, none="skip")
    out += count_param("validity", ("validity", dict(val, seed=1)), "seed", {},
                       none="same")
    out += path_param("validity", b, "out", tmp)
    out.append(case("validity", ("validity", dict(val, status=True)), "out", None,
                    "ok", "None: the default directory, its status only"))
    for p in ["progress", "retry_failed", "status"]:
        out += flag_param("validity", b, p)
    out += choice_param("validity", b, "noise", ["conserved"], none="same")
    out += choice_param("validity", b, "step", ["sweep"], none="same")
    out += [case("validity", b, "shard", v, w, repr(v)) for v, w in [
        ("0/1", "ok"), ("1/1", ("invalid", "shard")), ("x", ("invalid", "shard")),
        (1, "type"), (True, "type"), (["0/1"], "type")]]
    out += path_param("validity", b, "csv", tmp)
    return out


# Corruptions of a checkpoint of simulate(g, 4, …) (one run of 40 modes), each a path in its
# JSON and what is put there.
CORRUPTIONS = {
    "sums[0] cut short": ("runs/0/sums/0", "cut"),
    "counts cut short": ("runs/0/counts", "cut"),
    "sums with 3 rows": ("runs/0/sums", "three"),
    "config.n 4 -> 8": ("config/n", 8),
    "config.n 4 -> 1": ("config/n", 1),
    "config.n 4 -> 16000": ("config/n", 16000),
    "counts all 0": ("runs/0/counts", "zeros"),
    "modes -> disk": ("config/modes", "disk"),
    "dt -> -1": ("config/dt", -1.0),
    "burn_in > steps": ("config/burn_in", 10**6),
    "xi cut short": ("runs/0/xi", "cut"),
    "first_run = 2^64 - 1": ("config/first_run", 2**64 - 1),
    "a field that is not a list": ("runs/0/xi", 7),
}


def corrupt(ck_bytes, what):
    path, new = CORRUPTIONS[what]
    doc = json.loads(ck_bytes)
    keys = path.split("/")
    parent = doc
    for k in keys[:-1]:
        parent = parent[int(k)] if isinstance(parent, list) else parent[k]
    last = int(keys[-1]) if isinstance(parent, list) else keys[-1]
    old = parent[last]
    if new == "cut":
        new = old[: len(old) // 2]
    elif new == "three":
        new = old[:3]
    elif new == "zeros":
        new = [0] * len(old)
    parent[last] = new
    return json.dumps(doc).encode()


def fingerprint(x):
    """A text of every number and string in a result, timings left out (they differ run to
    run)."""
    if isinstance(x, dict):
        return "{" + ",".join(f"{k}:{fingerprint(v)}" for k, v in sorted(x.items())
                              if "second" not in k) + "}"
    if isinstance(x, (list, tuple)):
        return "[" + ",".join(fingerprint(v) for v in x) + "]"
    if isinstance(x, np.ndarray):
        return fingerprint(x.tolist())
    if isinstance(x, bytes):
        return "bytes"  # the checkpoint: its numbers are in the statistics
    if isinstance(x, float):
        return repr(x) if not math.isnan(x) else "nan"
    return repr(x)


class Fixtures:
    """Checkpoints the merge and resume cases use, made once."""

    def __init__(self, tmp):
        sim = dict(g=F, n=4, dt=2.0**-10, steps=20, runs=1, progress=False, checkpoint=True)
        self.result = fvk_sce.simulate(**sim)
        self.ck = self.result["checkpoint"]
        self.path = os.path.join(tmp, "ck.json")
        with open(self.path, "wb") as f:
            f.write(self.ck)
        small = dict(g=F, n=2, dt=2.0**-10, steps=20, runs=2, progress=False, checkpoint=True)
        self.same = fvk_sce.simulate(**small)["checkpoint"]
        self.other = fvk_sce.simulate(**dict(small, seed=7))["checkpoint"]

    def value(self, v):
        """The case's value, with the fixtures' names replaced."""
        if isinstance(v, tuple) and v and v[0] == "CORRUPT":
            return [corrupt(self.ck, v[1])]
        return {"CHECKPOINTS": [self.ck], "CHECKPOINT": self.ck,
                "CHECKPOINT_DICT": self.result, "CHECKPOINT_PATH": self.path,
                "CHECKPOINT_TWICE": [self.ck, self.ck], "CHECKPOINT_SAME": self.same,
                "CHECKPOINT_OTHER": self.other}.get(v, v) if isinstance(v, (str, tuple)) else v


def call(fn, kwargs, fx):
    kwargs = {k: fx.value(v) for k, v in kwargs.items()}
    f = getattr(fvk_sce, fn)
    if fn == "ab":
        g = kwargs.pop("g")
        return f(g, **kwargs)
    return f(**kwargs)


def run(first, tmp):
    fx = Fixtures(tmp)
    all_cases = cases(tmp)
    bases = {}
    for i, c in enumerate(all_cases):
        if i < first:
            continue
        fn, base = c["base"]
        rec = {"i": i}
        if c["want"] == "skip":
            rec["got"] = "skip"
            print(json.dumps(rec), flush=True)
            continue
        kwargs = dict(base)
        if c["param"] is not None:
            kwargs[c["param"]] = c["value"]
        try:
            key = repr(sorted((k, repr(v)) for k, v in base.items())) + fn
            if c["want"] == "same" and key not in bases:
                bases[key] = fingerprint(call(fn, dict(base), fx))
            r = call(fn, kwargs, fx)
            rec["got"] = "ok"
            if c["want"] == "same":
                rec["same"] = fingerprint(r) == bases[key]
        except fvk_sce.InvalidArgument as e:
            rec.update(got="InvalidArgument", param=e.param, valid=e.valid, msg=str(e))
        except Exception as e:  # every other exception is recorded; the test judges it
            rec.update(got=type(e).__name__, msg=str(e))
        print(json.dumps(rec), flush=True)


if __name__ == "__main__":
    run(int(sys.argv[1]), sys.argv[2])
