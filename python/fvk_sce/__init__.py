"""fvk_sce: the numerics of the self-consistent expansion (SCE) of fluctuating thin sheets under
random forcing (overdamped dynamic Föppl-von Kármán), from Python.

The same Rust library as the ``fvk-sce`` command-line tool, called in-process: numpy arrays in
and out, no second implementation. Functions:

    ab(g, closure=)          (A, B) of the two-point approximation (eq:A,B 1, eq:A,B 2);
                             (C, A, B) of the screened one
    fold()                   the ends of the physical (A, B) branch (g = 0.91197, -0.55931)
    series(order)            Taylor coefficients of A(g), B(g) and their radius
    coupling(...)            g from a sheet's material constants (SI)
    gamma_exact(q, g)        the exact continuum Γ(q) (eq:cont integ equ, eq:ODE)
    continuum(g, ...)        Γ(q) from every route (exact, shooting, eq:ODE sol) with errors
    lattice(g, n, ...)       the discrete self-consistency equation (eq:disc integ equ)
    simulate(g, n, dt, ...)  Langevin simulation of eq:fvk fourier dmnless, S_n with errors
    sample(g, n, steps, ...) the thermal sheet's exp(-2E) sampled exactly (Metropolis-adjusted)
    merge(checkpoints)       combine simulations of disjoint run ranges exactly (Dask, arrays)
    zero_d(field, points)    the 0-D analogue of the SCE closure (THEORY.md §8)
    validity(g, n, ...)      where the first-order SCE holds: the validity map, cached

Arguments are read by one rule per kind, nothing coerced silently: a real number is an int, a
float or a numpy scalar of either; a whole number is an int, a numpy integer or an integral float
(8.0, 5e5); a flag is True or False; a name is a str; None means the default. An argument of the
wrong type raises TypeError naming it; a value outside its range raises InvalidArgument (a
ValueError) naming the keyword and its valid range, with ``.param``, ``.value`` and ``.valid``
(a size that would not fit in memory too, with the largest that does); a numerical failure
raises ConvergenceError (a RuntimeError) with ``.message`` (ending with what to change, in
keywords), ``.method`` and ``.reached``. Ctrl-C stops every long call with KeyboardInterrupt.
Type stubs ship beside the code (``__init__.pyi``, ``_native.pyi``, ``py.typed``).
"""

import functools as _functools
import os as _os

import numpy as _np

from . import _native
from ._native import (
    ConvergenceError,
    InvalidArgument,
    ab,
    coupling,
    fold,
    gamma_exact,
    series,
)

__version__ = _native.__version__

__all__ = [
    "ConvergenceError",
    "InvalidArgument",
    "ab",
    "continuum",
    "coupling",
    "fold",
    "gamma_exact",
    "lattice",
    "merge",
    "sample",
    "series",
    "simulate",
    "validity",
    "zero_d",
]


def _is_number(v):
    return v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))


def _arrays(x):
    """Nested lists of numbers → ndarrays (None → nan); dicts and other lists recursively."""
    if isinstance(x, dict):
        return {k: _arrays(v) for k, v in x.items()}
    if isinstance(x, list):
        if x and all(_is_number(v) for v in x) and any(v is not None for v in x):
            if all(isinstance(v, int) for v in x):
                return _np.array(x, dtype=_np.int64)
            return _np.array([_np.nan if v is None else v for v in x], dtype=_np.float64)
        items = [_arrays(v) for v in x]
        if (
            items
            and all(isinstance(v, _np.ndarray) and v.ndim == 1 for v in items)
            and len({(len(v), v.dtype) for v in items}) == 1
        ):
            return _np.stack(items)
        return items
    return x


def _columns(records):
    """A list of flat dicts with the same keys → one ndarray per key (None → nan)."""
    keys = []
    for r in records:
        for k in r:
            if k not in keys:
                keys.append(k)
    return {
        k: _np.array([_np.nan if r.get(k) is None else r[k] for r in records], dtype=_np.float64)
        for k in keys
    }


def _invalid(param, value, valid):
    """An InvalidArgument made here, with the attributes the native ones carry."""
    err = InvalidArgument(f"invalid {param} = {value}: {valid}")
    err.param, err.value, err.valid = param, value, valid
    return err


_ONE_CHECKPOINT = (bytes, bytearray, memoryview, str, _os.PathLike, dict)


def _checkpoint_bytes(name, item, c):
    """One checkpoint (bytes, the dict simulate or sample returned, or a file path) as JSON
    bytes, for the argument `name` (`item` its place in a list, "" for a single one)."""
    where = f"{name}{item}"
    if isinstance(c, dict):
        if "checkpoint" not in c:
            raise _invalid(name, item or "(dict)", "a result dict must hold \"checkpoint\": "
                           "run simulate or sample with checkpoint=True")
        c = c["checkpoint"]
    if isinstance(c, (bytes, bytearray, memoryview)):
        return bytes(c)
    if isinstance(c, (str, _os.PathLike)):
        try:
            with open(c, "rb") as f:
                return f.read()
        except OSError as e:
            raise _invalid(name, item or _os.fspath(c), f"cannot be read: {e}") from None
    raise TypeError(
        f"{where} must be checkpoint bytes (simulate(..., checkpoint=True)[\"checkpoint\"]), "
        f"the dict simulate or sample returned, or a file path, not {type(c).__name__}"
    )


@_functools.wraps(_native.lattice)
def lattice(g, n, **kwargs):
    gamma, info = _native.lattice(g, n, **kwargs)
    return gamma, _arrays(info)


def continuum(
    g,
    *,
    cutoff=1.0,
    points=200,
    q_min=1e-6,
    method=None,
    tol=None,
    series_order=None,
    closure="first",
    noise=None,
    components=None,
):
    """Γ(q) of the continuum self-consistency equation (eq:cont integ equ, eq:ODE) on a log grid
    of q from every route: the exact solution, the paper's shooting in q ("shoot-q"), the stable
    shooting in ln q ("shoot-log"), the two-point form eq:ODE sol with (A, B) from the roots and
    from the Taylor series, and the small-q form eq:Gamma small q expnsn with eq:A alone.

    Parameters
    ----------
    g : float
        Coupling, finite and >= 0.
    cutoff : float
        Cut-off Λ, finite and > 0; the grid ends at q = Λ.
    points : int
        Grid points, log-spaced from q_min to Λ, >= 2 (as many as fit in memory, about a KiB
        each: a larger number raises InvalidArgument with the largest that fits).
    q_min : float
        Smallest q, 0 < q_min < cutoff.
    method : {"all", "exact", "shoot-q", "shoot-log"}, optional
        Which shooting solvers to run beside the exact solution (default "all"; first order).
    tol : float, optional
        Relative tolerance of the shooting solvers, 1e-14 <= tol < 1 (default 1e-10; first
        order).
    series_order : int, optional
        Order of the (A, B) Taylor series of the two-point-series column, 1 <= order <= 1000
        (default 4; first order).
    closure : {"first", "screened"}
        The paper's first order, or the response-screened SCE.
    noise : {"conserved", "white"}, optional
        The screened closure's forcing (default conserved; white Γ in lattice units, only
        g·cutoff enters).
    components : float, optional
        The screened closure's out-of-plane components d_c >= 1 (default 1).

    Returns
    -------
    dict
        The keys of ``fvk-sce continuum --json`` with the grid as columns: ``q``, ``exact``,
        ``two_point`` (nan beyond the fold), ``two_point_series``, ``small_q`` and, when run,
        ``shoot_q`` (nan below its stop) and ``shoot_log``, each an ndarray of length
        ``points``; scalars ``g``, ``cutoff``, ``gamma_at_cutoff``, ``AB_roots`` (tuple or
        None), ``AB_series``, ``series_order``, ``A_alone``; dicts ``max_rel_err``,
        ``shooting_gamma_at_cutoff``, ``seconds``.

    With ``closure="screened"`` the response-screened SCE's continuum instead (``fvk-sce
    continuum --closure screened``): columns ``q``, ``exact`` (the first order's exact Γ),
    ``screened``, ``screening`` (P = Π/m⁴), scalars as ``fvk-sce continuum --closure screened
    --json``. As the CLI refuses their flags, ``method``, ``tol`` or ``series_order`` with the
    screened closure and ``noise`` or ``components`` with the first order raise
    InvalidArgument.
    """
    raw = _native._continuum(
        g, cutoff, points, q_min, method, tol, series_order, closure, noise, components
    )
    pts = raw.pop("points")
    out = dict(raw)
    out.update(_columns(pts))
    return out


def simulate(
    g,
    n,
    dt,
    steps,
    *,
    runs=10,
    integrator="exp-lm",
    modes="square",
    burn_in=None,
    seed=1,
    linear=False,
    sce_start=False,
    first_run=0,
    correlations=False,
    corr_lags=None,
    precision=None,
    checkpoint=False,
    progress=True,
    noise="conserved",
    resume=None,
    out=None,
    checkpoint_every=None,
):
    """Langevin simulation of the nondimensional overdamped FvK equation (eq:fvk fourier dmnless),
    dξ_n/dt = -g|n|⁴ξ_n - N_n(ξ) + η_n with conserved noise <η_n η_n'> = |n|² δ δ(t - t'),
    pseudo-spectrally on a mode set, `runs` independent runs in parallel on all cores; S_n with
    error bars, the first-order SCE |n|²/(2Γ_n) beside it and eq:S_n fitted per ray.

    The GIL is released while it runs; Ctrl-C stops it within a fraction of a second and raises
    KeyboardInterrupt (with ``out``, the checkpoint is written first, so ``resume`` continues
    it). The result equals ``fvk-sce simulate --json`` with the same arguments bit for bit (the
    CLI's default integrator is "euler", this function's "exp-lm").

    Parameters
    ----------
    g : float
        Coupling, finite and >= 0 (> 0 with linear=True).
    n : int
        Half-width N of the mode set, >= 1.
    dt : float or "auto"
        Time step, > 0 (dimensionless time). For N = 20, g = 0.1, exp-lm is stable below ~5e-6.
        "auto" (exp-lm only, not with ``linear``): the advised step 0.25/max(Γ_n − g|n|⁴), at most
        0.25/Γ_1, as ``fvk-sce simulate --dt auto`` and the validity sweep choose it.
    steps : int
        Steps per run, >= 1 (an integral float such as 1e6 is accepted).
    runs : int
        Independent runs, >= 1; run k uses the seed's stream jumped k times. As many as fit in
        memory (a larger number raises InvalidArgument with the largest that fits).
    integrator : {"exp-lm", "exp", "lm", "euler", "rock", "exp-rock"}
        Exponential integrator around the SCE Γ_n with Leimkuhler-Matthews noise (most accurate
        per step), exponential, Leimkuhler-Matthews, Euler-Maruyama (the paper's), or the
        stabilised Leimkuhler-Matthews step (SK-ROCK stages chosen from the measured stiffness)
        without or with the exact Ornstein-Uhlenbeck part around Γ_n.
    modes : {"square", "disk"}
        The square box [-N, N]² (the paper's) or the disk |n| <= N.
    burn_in : int, optional
        Steps discarded before S is accumulated, < steps. Default 20/(Γ_1 dt), at most steps/2.
    seed : int
        Seed, >= 0.
    linear : bool
        Drop the cubic term (then S_n = 1/(2g|n|²)).
    sce_start : bool
        Start from the SCE's stationary Gaussian field instead of ξ = 0.
    first_run : int
        Index of the first run among the seed's streams (for jobs merged later).
    correlations : bool
        Measure the time correlations C_n(t) (multiple-tau correlator, 16 lags per level).
    corr_lags : int, optional
        Correlator lags per level, even, 4 <= p <= 256; implies correlations=True.
    precision : {"f64", "f32"}, optional
        Precision of the cubic term's transforms and products (the field, noise and statistics
        are f64 either way). Default: the CLI's, "f32" (it reproduces f64's S_n and decay
        rates far within their errors, 1.4x faster; docs/benchmarks.md).
    checkpoint : bool
        Also return the finished checkpoint (every run's state) as ``"checkpoint"``: bytes, the
        JSON ``fvk-sce simulate --out`` writes. Small, picklable, and what ``merge`` takes, so
        a Dask task can return it (python/examples/dask_ensemble.py).
    progress : bool
        Print a progress line on stderr.
    noise : {"conserved", "white"}
        The forcing: variance |n|² per mode (the paper's) or 1 (the thermal sheet, stationary
        law exp(-2E), linear S_n = 1/(2g|n|⁴); its rays are not fitted).
    resume : bytes, dict or path, optional
        A checkpoint of this very configuration to continue (``simulate --resume``): the
        bytes of ``checkpoint=True``, that whole result dict, or a file written by ``out`` or
        ``fvk-sce simulate --out``. The result equals the uninterrupted run's.
    out : str or path, optional
        Rewrite the checkpoint to this file every ``checkpoint_every`` steps, at the end and
        when Ctrl-C stops the run (``simulate --out``).
    checkpoint_every : int, optional
        Steps between rewrites of ``out`` (default steps/20, at least 1000).

    Returns
    -------
    dict
        The keys of ``fvk-sce simulate --json``: ``S``, ``S_err``, ``S_mode``, ``S_mode_err``
        as (2N+1, 2N+1) ndarrays indexed [N+nx, N+ny] (0 off the mode set); ``angles``, a list
        of one dict per ray (``degrees``, ``n``, ``S``, ``S_err``, ``S_sce`` ndarrays, ``fit``
        with A, B, rms or None); ``stationarity_z``; the configuration (g, n, dt, steps,
        burn_in, runs, seed, integrator, linear, modes) and ``steps_per_second``; with
        correlations, ``correlations`` (``lags`` in time units, ``lag_steps``, and per ray mode
        ``c``, ``c_err`` and the SCE and measured decay rates); with checkpoint=True,
        ``checkpoint`` (bytes).
    """
    if resume is not None:
        resume = _checkpoint_bytes("resume", "", resume)
    raw = _native._simulate(
        g, n, dt, steps, runs, integrator, modes, burn_in, seed, linear, sce_start, first_run,
        correlations, corr_lags, precision, checkpoint, progress, noise, resume, out,
        checkpoint_every,
    )
    return _arrays(raw)


def sample(
    g,
    n,
    steps,
    *,
    modes="square",
    step=0.2,
    proposal="exp",
    burn_in=None,
    runs=4,
    seed=1,
    linear=False,
    sce_start=False,
    first_run=0,
    lags=16,
    checkpoint=False,
    progress=True,
    resume=None,
    out=None,
    checkpoint_every=None,
):
    """The thermal sheet's Boltzmann weight exp(-2E) sampled with no step bias (``fvk-sce
    sample``, the same arguments): the Metropolis-adjusted Langevin algorithm, each mode's move
    preconditioned by the white first-order SCE's Γ_n, ``runs`` independent chains in parallel.
    White noise only (its stationary law is exp(-2E)); the exact S_n against which the
    closures are read (docs/guide/thermal.md).

    Parameters
    ----------
    g : float
        Coupling, finite and >= 0 (> 0 with linear=True).
    n : int
        Half-width N of the mode set, >= 1.
    steps : int
        Proposals per run, >= 1.
    modes : {"square", "disk"}
        The mode set.
    step : float
        The dimensionless step ε > 0 (< 2 with proposal="euler"): mode n proposes a Langevin
        move of time ε/Γ_n.
    proposal : {"exp", "euler"}
        The exponential integrator's step (the SCE's Gaussian proposed exactly, so only what it
        misses is rejected) or the Euler step (MALA proper).
    burn_in : int, optional
        Proposals discarded before S is accumulated, < steps. Default 100/ε, at most steps/2.
    runs : int
        Independent chains, >= 1 (as many as fit in memory).
    seed : int
        Seed, >= 0; chain k uses the seed's stream jumped k times.
    linear : bool
        Drop the quartic energy (then S_n = 1/(2g|n|⁴) exactly).
    sce_start : bool
        Start from the SCE's Gaussian field instead of ξ = 0.
    first_run : int
        Index of the first chain among the seed's streams (for jobs merged later).
    lags : int
        Lags per level of the autocorrelation record, even, 4 <= lags <= 256.
    checkpoint, progress, resume, out, checkpoint_every
        As for ``simulate``.

    Returns
    -------
    dict
        The keys of ``fvk-sce sample --json``: those of ``simulate``'s result (``S``, ``S_err``
        on the (2N+1)² grid, ``angles``, ``bands`` against both closures, ...), ``acceptance``
        with ``acceptance_err``, ``autocorrelation`` (τ_int and effective samples per watched
        orbit), ``S1``, ``cpu_seconds``, ``steps_per_cpu_second``, ``S1_ess_per_cpu_second``.
    """
    if resume is not None:
        resume = _checkpoint_bytes("resume", "", resume)
    raw = _native._sample(
        g, n, steps, modes, step, proposal, burn_in, runs, seed, linear, sce_start, first_run,
        lags, checkpoint, progress, resume, out, checkpoint_every,
    )
    return _arrays(raw)


def merge(checkpoints):
    """Combine finished simulations (or samplers) of one configuration made as separate jobs
    (disjoint ``first_run`` ranges: Dask tasks, Slurm array tasks) into the statistics of one
    run over all of them. When the ranges tile 0..R the result equals ``simulate(runs=R)`` bit
    for bit (``steps_per_second`` aside, which a merge cannot measure: nan), and it equals
    ``fvk-sce merge --json`` on the same checkpoints.

    Parameters
    ----------
    checkpoints : sequence, or one checkpoint
        Each item the checkpoint of one job: bytes from ``simulate(..., checkpoint=True)``
        (``r["checkpoint"]``), that whole result dict, or the path of a file written by
        ``fvk-sce simulate --out`` (str or os.PathLike). Any order.

    Returns
    -------
    dict
        The keys of ``simulate``'s result for the merged runs (``sample``'s for sampler
        checkpoints), with ``checkpoint``: the merged checkpoint's bytes (``fvk-sce merge
        --out`` writes the same), which can be merged again or written to a file and continued
        with ``resume``.

    Raises
    ------
    TypeError
        ``checkpoints`` (or an item) of another type.
    InvalidArgument
        ``param == "checkpoints"``: an empty list, an unreadable or corrupt checkpoint,
        different configurations, overlapping run ranges or unfinished runs.
    """
    if isinstance(checkpoints, _ONE_CHECKPOINT):
        checkpoints = [checkpoints]
    try:
        items = list(checkpoints)
    except TypeError:
        raise TypeError(
            "checkpoints must be a sequence of checkpoints (bytes, the dict simulate returned, "
            f"or a file path), not {type(checkpoints).__name__}"
        ) from None
    parts = [_checkpoint_bytes("checkpoints", f"[{i}]", c) for i, c in enumerate(items)]
    return _arrays(_native._merge(parts))


def zero_d(field="real", points=101):
    """The 0-D analogue of the SCE closure (THEORY.md §8): one mode dx = -(a x + b x³) dt + dW
    (field="real") or its complex form (field="complex"), the exact stationary <x²> by
    Gauss-Legendre quadrature against the closure's 1/(2Γ), on ``points`` values of the
    closure's nonlinear fraction φ = 1 - a/Γ from 0 to 1 (b = 1), ``points`` >= 2 (as many as
    fit in memory). Ctrl-C stops a long curve.

    Returns
    -------
    dict of ndarrays ``a``, ``b``, ``phi``, ``exact``, ``closure``, ``excess`` (exact/closure - 1).
    """
    return _columns(_native._zero_d(field, points))


# The columns of validity's "table", one row per band (fvk-sce validity --csv's).
_TABLE_CELL = ("g", "n", "modes", "dt", "runs", "time_units")
_TABLE_BAND = ("n_lo", "n_hi", "excess", "excess_err", "dof", "phi", "orbits",
               "excess_screened", "excess_screened_err", "excess_dynamic", "excess_dynamic_err")


def _validity_table(cells):
    """One row per (cell, band) as columns, as ``fvk-sce validity --csv`` writes them; a cell
    without bands (a failed one) gives one row with nan in the band's columns."""
    rows = []
    for c in cells:
        for b in c.get("bands") or [{}]:
            rows.append([c.get(k) for k in _TABLE_CELL] + [b.get(k) for k in _TABLE_BAND])
    out = {}
    for j, k in enumerate(_TABLE_CELL + _TABLE_BAND):
        col = [r[j] for r in rows]
        if k == "modes":
            out[k] = _np.array([str(v) for v in col])
        elif k in ("n", "runs"):
            out[k] = _np.array(col, dtype=_np.int64)
        else:
            out[k] = _np.array([_np.nan if v is None else v for v in col], dtype=_np.float64)
    return out


def validity(
    g=(0.0, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0),
    n=(4, 8, 12),
    modes=("square", "disk"),
    *,
    budget=36.0,
    runs=4,
    seed=1,
    out="validity",
    progress=True,
    noise="conserved",
    retry_failed=False,
    step="sweep",
    shard=None,
    status=False,
    csv=None,
):
    """Where the first-order SCE holds: the validity map of ``fvk-sce validity``, the same Rust
    underneath (docs/usage.md, docs/benchmarks.md).

    For every cell (g, N, mode set) a simulation (exp-lm, SCE start, a step from the cell's own
    lattice SCE, ``runs`` runs for ``budget`` seconds at N = 12, other N scaled by cost), read by
    bands of |n| against the SCE of the same mode set: the excess S/S_SCE - 1 with its standard
    error and the band's nonlinear fraction φ = 1 - g|n|⁴/Γ_n; beside it the exact 0-D analogue
    of the same closure. Cells are cached under ``out``/cache, so a call interrupted with Ctrl-C
    (a KeyboardInterrupt, seen between saved chunks) resumes where it stopped when called again.

    Parameters
    ----------
    g : float or sequence of float, each >= 0.
    n : int or sequence of int, each 2 <= N <= 64.
    modes : "square", "disk", or a sequence of them.
    budget : float > 0, seconds per cell at N = 12 on two cores.
    runs : int >= 2.
    seed : int >= 0.
    out : str or path, the cache directory (None: "validity").
    noise : "conserved" (the paper's; the cache of earlier sweeps stays valid) or "white" (each
        cell against the white first-order SCE).
    retry_failed : bool, run again the cells the cache records as failed twice (by default they
        are returned with their recorded ``error`` and not rerun).
    step : "sweep" (the map's step, 0.25/max(Γ_n − g|n|⁴): cached cells keep their keys) or
        "advised" (``simulate(dt="auto")``'s: twice that where the linear part dominates, g ≳ 1).
    shard : str "K/M", optional: run only this task's share of the grid (the cells whose index
        is K mod M) into the cache, as ``fvk-sce validity --shard`` (docs/cluster.md); a call
        without it afterwards reads every cell from the cache.
    status : bool, return how far the cache is (cells and steps done, the time the rest takes;
        ``validity --status --json``) without running anything.
    csv : str or path, optional: also write the table's rows to this CSV file (``--csv``).

    Returns
    -------
    dict with ``cells`` (a list of dicts: g, n, modes, dt, runs, time_units, ``bands`` — a list of
    dicts n_lo, n_hi, excess, excess_err, phi, orbits — excess_all, excess_all_err, retried,
    error), ``table`` (the same bands as columns, one row per band: ndarrays g, n, modes, dt,
    runs, time_units, n_lo, n_hi, excess, excess_err, dof, phi, orbits, excess_screened,
    excess_screened_err, excess_dynamic, excess_dynamic_err, the rows of ``--csv``) and ``zero_d`` (``real`` and ``complex``: dicts
    of ndarrays a, b, phi, exact, closure, excess). With ``shard``: ``shard``, ``plan_cells`` and
    ``cells`` (each cell's dict with its ``index`` in the plan). With ``status``: the status's keys.
    """
    raw = _native._validity(
        g, n, modes, budget, runs, seed, out, progress, noise, retry_failed, step, shard,
        status, csv,
    )
    if "zero_d" in raw:
        raw["zero_d"] = {k: _columns(v) for k, v in raw["zero_d"].items()}
        raw["table"] = _validity_table(raw["cells"])
    return raw
