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
    merge(checkpoints)       combine simulations of disjoint run ranges exactly (Dask, arrays)
    zero_d(field, points)    the 0-D analogue of the SCE closure (THEORY.md §8)

Bad input raises InvalidArgument (a ValueError) naming the keyword and its valid range, with
``.param``, ``.value`` and ``.valid``; a numerical failure raises ConvergenceError (a
RuntimeError) with ``.message``, ``.method`` and ``.reached``. Type stubs ship beside the code
(``__init__.pyi``, ``_native.pyi``, ``py.typed``).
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
    method="all",
    tol=1e-10,
    series_order=4,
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
        Grid points, log-spaced from q_min to Λ, >= 2.
    q_min : float
        Smallest q, 0 < q_min < cutoff.
    method : {"all", "exact", "shoot-q", "shoot-log"}
        Which shooting solvers to run beside the exact solution.
    tol : float
        Relative tolerance of the shooting solvers, 1e-14 <= tol < 1.
    series_order : int
        Order of the (A, B) Taylor series of the two-point-series column, 1 <= order <= 1000.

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
    continuum --closure screened``): ``noise`` ("conserved" or "white"; white Γ in lattice
    units, only g·cutoff enters) and ``components`` (d_c >= 1) apply, ``method``, ``tol`` and
    ``series_order`` do not; columns ``q``, ``exact`` (the first order's exact Γ),
    ``screened``, ``screening`` (P = Π/m⁴), scalars as ``fvk-sce continuum --closure screened
    --json``. ``noise`` or ``components`` with the first order raise InvalidArgument.
    """
    if _native._continuum_closure(closure, noise, components):
        raw = _native._continuum_screened(g, cutoff, points, q_min, noise, components)
        pts = raw.pop("points")
        out = dict(raw)
        out.update(_columns(pts))
        return out
    raw = _native._continuum(g, cutoff, points, q_min, method, tol, series_order)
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
):
    """Langevin simulation of the nondimensional overdamped FvK equation (eq:fvk fourier dmnless),
    dξ_n/dt = -g|n|⁴ξ_n - N_n(ξ) + η_n with conserved noise <η_n η_n'> = |n|² δ δ(t - t'),
    pseudo-spectrally on a mode set, `runs` independent runs in parallel on all cores; S_n with
    error bars, the first-order SCE |n|²/(2Γ_n) beside it and eq:S_n fitted per ray.

    The GIL is released while it runs; Ctrl-C stops it within a fraction of a second and raises
    KeyboardInterrupt. The result equals ``fvk-sce simulate --json`` with the same arguments
    bit for bit (the CLI's default integrator is "euler", this function's "exp-lm").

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
        Steps per run, >= 1 (1e6 is accepted).
    runs : int
        Independent runs, >= 1; run k uses the seed's stream jumped k times.
    integrator : {"exp-lm", "exp", "lm", "euler"}
        Exponential integrator around the SCE Γ_n with Leimkuhler-Matthews noise (most accurate
        per step), exponential, Leimkuhler-Matthews, or Euler-Maruyama (the paper's).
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
    if corr_lags is None and correlations:
        corr_lags = 16
    raw = _native._simulate(
        g, n, dt, steps, runs, integrator, modes, burn_in, seed,
        bool(linear), bool(sce_start), first_run, corr_lags, precision, bool(checkpoint),
        bool(progress), noise,
    )
    return _arrays(raw)


def _checkpoint_bytes(i, c):
    """One item of merge's list as checkpoint JSON bytes."""
    if isinstance(c, dict) and "checkpoint" in c:
        c = c["checkpoint"]
    if isinstance(c, (bytes, bytearray, memoryview)):
        return bytes(c)
    if isinstance(c, (str, _os.PathLike)):
        try:
            with open(c, "rb") as f:
                return f.read()
        except OSError as e:
            err = _native.InvalidArgument(f"invalid checkpoints = [{i}]: cannot be read: {e}")
            err.param, err.value, err.valid = "checkpoints", f"[{i}]", f"cannot be read: {e}"
            raise err from None
    raise TypeError(
        f"checkpoints[{i}] is a {type(c).__name__}: give checkpoint bytes (simulate(..., "
        "checkpoint=True)[\"checkpoint\"]), the dict simulate returned, or a file path"
    )


def merge(checkpoints):
    """Combine finished simulations of one configuration made as separate jobs (disjoint
    ``first_run`` ranges: Dask tasks, Slurm array tasks) into the statistics of one simulation
    over all their runs. When the ranges tile 0..R the result equals ``simulate(runs=R)`` bit for
    bit (``steps_per_second`` aside, which a merge cannot measure: nan), and it equals
    ``fvk-sce merge --json`` on the same checkpoints.

    Parameters
    ----------
    checkpoints : sequence
        Each item the checkpoint of one job: bytes from ``simulate(..., checkpoint=True)``
        (``r["checkpoint"]``), that whole result dict, or the path of a file written by
        ``fvk-sce simulate --out`` (str or os.PathLike). Any order.

    Returns
    -------
    dict
        The keys of ``simulate``'s result for the merged runs, with ``checkpoint``: the merged
        checkpoint's bytes (``fvk-sce merge --out`` writes the same), which can be merged again or
        written to a file and continued with ``fvk-sce simulate --resume``.

    Raises
    ------
    InvalidArgument
        ``param == "checkpoints"``: an empty list, an unreadable or corrupt checkpoint,
        different configurations, overlapping run ranges or unfinished runs.
    """
    parts = [_checkpoint_bytes(i, c) for i, c in enumerate(checkpoints)]
    return _arrays(_native._merge(parts))


def zero_d(field="real", points=101):
    """The 0-D analogue of the SCE closure (THEORY.md §8): one mode dx = -(a x + b x³) dt + dW
    (field="real") or its complex form (field="complex"), the exact stationary <x²> by
    Gauss-Legendre quadrature against the closure's 1/(2Γ), on ``points`` values of the
    closure's nonlinear fraction φ = 1 - a/Γ from 0 to 1 (b = 1).

    Returns
    -------
    dict of ndarrays ``a``, ``b``, ``phi``, ``exact``, ``closure``, ``excess`` (exact/closure - 1).
    """
    return _columns(_native._zero_d(field, points))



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
    g : sequence of float, each >= 0.
    n : sequence of int, each 2 <= N <= 64.
    modes : sequence of "square", "disk".
    budget : float > 0, seconds per cell at N = 12 on two cores.
    runs : int >= 2.
    seed : int >= 0.
    out : str or path, the cache directory.
    noise : "conserved" (the paper's; the cache of earlier sweeps stays valid) or "white" (each
        cell against the white first-order SCE).
    retry_failed : bool, run again the cells the cache records as failed twice (by default they
        are returned with their recorded ``error`` and not rerun).
    step : "sweep" (the map's step, 0.25/max(Γ_n − g|n|⁴): cached cells keep their keys) or
        "advised" (``simulate(dt="auto")``'s: twice that where the linear part dominates, g ≳ 1).

    Returns
    -------
    dict with ``cells`` (a list of dicts: g, n, modes, dt, runs, time_units, ``bands`` — a list of
    dicts n_lo, n_hi, excess, excess_err, phi, orbits — excess_all, excess_all_err, retried,
    error) and ``zero_d`` (``real`` and ``complex``: dicts of ndarrays a, b, phi, exact, closure,
    excess).
    """
    raw = _native._validity(
        [float(x) for x in g],
        [int(x) for x in n],
        [str(m) for m in modes],
        float(budget),
        int(runs),
        int(seed),
        str(out),
        bool(progress),
        noise,
        bool(retry_failed),
        step,
    )
    raw["zero_d"] = {k: _columns(v) for k, v in raw["zero_d"].items()}
    return raw
