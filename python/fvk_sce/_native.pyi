"""Type stubs of the extension module fvk_sce._native (python/src/*.rs). The public functions
are re-exported by the package; the underscored ones are the raw forms the package wraps and
the benchmark's timers. Keep in step with the #[pyo3(signature)] of each function; the test
python/tests/test_typing.py compares names, parameters and defaults with the module."""

from typing import Any, Literal, Sequence, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str
# PyO3 lists every name added to the module here, the underscored ones too.
__all__ = [
    "ConvergenceError",
    "InvalidArgument",
    "__version__",
    "_bench_ab",
    "_bench_gamma_exact",
    "_bench_lattice",
    "_continuum",
    "_merge",
    "_sample",
    "_simulate",
    "_validity",
    "_zero_d",
    "ab",
    "coupling",
    "fold",
    "gamma_exact",
    "lattice",
    "series",
]

class InvalidArgument(ValueError):
    """An argument outside its valid range: "invalid PARAM = VALUE: VALID"."""

    param: str | None
    value: str | None
    valid: str | None

class ConvergenceError(RuntimeError):
    """A numerical method failed; the CLI's exit code 1."""

    message: str | None
    exit_code: int | None
    method: str | None
    reached: str | None

@overload
def ab(g: float, closure: Literal["first"] | None = "first", components: None = None) -> tuple[float, float]: ...  # type: ignore[overload-overlap]
@overload
def ab(g: ArrayLike, closure: Literal["first"] | None = "first", components: None = None) -> tuple[NDArray[np.float64], NDArray[np.float64]]: ...
@overload
def ab(g: float, closure: Literal["screened"], components: float | None = None) -> tuple[float, float, float]: ...  # type: ignore[overload-overlap]
@overload
def ab(g: ArrayLike, closure: Literal["screened"], components: float | None = None) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
def fold() -> dict[str, float]: ...
def series(order: int | None = 4) -> tuple[NDArray[np.float64], NDArray[np.float64], float | None]: ...
def coupling(
    *,
    thickness: float,
    young: float,
    noise: float,
    friction: float | None = None,
    density: float | None = None,
    damping_rate: float | None = None,
    poisson: float | None = 0.0,
) -> float: ...
@overload
def gamma_exact(q: float, g: float, cutoff: float | None = 1.0) -> float: ...  # type: ignore[overload-overlap]
@overload
def gamma_exact(q: ArrayLike, g: float, cutoff: float | None = 1.0) -> NDArray[np.float64]: ...
def lattice(
    g: float,
    n: int,
    *,
    modes: Literal["square", "disk"] | None = "square",
    tol: float | None = None,
    iteration: Literal["anderson", "baseline"] | None = "anderson",
    closure: Literal["first", "screened", "dynamic"] | None = "first",
    noise: Literal["conserved", "white"] | None = "conserved",
    components: float | None = None,
    trace: tuple[int, int] | Sequence[tuple[int, int]] | None = None,
) -> tuple[NDArray[np.float64], dict[str, Any]]: ...

# The raw forms take every argument as the caller gave it (None for a default); the package's
# wrappers document them.
def _continuum(
    g: object,
    cutoff: object,
    points: object,
    q_min: object,
    method: object,
    tol: object,
    series_order: object,
    closure: object,
    noise: object,
    components: object,
) -> dict[str, Any]: ...
def _simulate(
    g: object,
    n: object,
    dt: object,
    steps: object,
    runs: object,
    integrator: object,
    modes: object,
    burn_in: object,
    seed: object,
    linear: object,
    sce_start: object,
    first_run: object,
    correlations: object,
    corr_lags: object,
    precision: object,
    checkpoint: object,
    progress: object,
    noise: object,
    resume: object,
    out: object,
    checkpoint_every: object,
) -> dict[str, Any]: ...
def _sample(
    g: object,
    n: object,
    steps: object,
    modes: object,
    step: object,
    proposal: object,
    burn_in: object,
    runs: object,
    seed: object,
    linear: object,
    sce_start: object,
    first_run: object,
    lags: object,
    checkpoint: object,
    progress: object,
    resume: object,
    out: object,
    checkpoint_every: object,
) -> dict[str, Any]: ...
def _merge(checkpoints: list[bytes]) -> dict[str, Any]: ...
def _zero_d(field: object, points: object) -> list[dict[str, float]]: ...
def _validity(
    g: object,
    n: object,
    modes: object,
    budget: object,
    runs: object,
    seed: object,
    out: object,
    progress: object,
    noise: object,
    retry_failed: object,
    step: object,
    shard: object,
    status: object,
    csv: object,
) -> dict[str, Any]: ...
def _bench_ab(g: float, reps: int) -> float: ...
def _bench_gamma_exact(q: list[float], g: float, cutoff: float) -> float: ...
def _bench_lattice(g: float, n: int) -> tuple[float, float, dict[str, Any]]: ...
