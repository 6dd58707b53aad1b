"""Type stubs of the extension module fvk_sce._native (python/src/*.rs). The public functions
are re-exported by the package; the underscored ones are the raw forms the package wraps and
the benchmark's timers. Keep in step with the #[pyo3(signature)] of each function; the test
python/tests/test_typing.py compares names, parameters and defaults with the module."""

from typing import Any, Literal, overload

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
    "_continuum_closure",
    "_continuum_screened",
    "_merge",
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
def ab(g: float, closure: Literal["first"] = "first", components: None = None) -> tuple[float, float]: ...  # type: ignore[overload-overlap]
@overload
def ab(g: ArrayLike, closure: Literal["first"] = "first", components: None = None) -> tuple[NDArray[np.float64], NDArray[np.float64]]: ...
@overload
def ab(g: float, closure: Literal["screened"], components: float | None = None) -> tuple[float, float, float]: ...  # type: ignore[overload-overlap]
@overload
def ab(g: ArrayLike, closure: Literal["screened"], components: float | None = None) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
def fold() -> dict[str, float]: ...
def series(order: int = 4) -> tuple[NDArray[np.float64], NDArray[np.float64], float | None]: ...
def coupling(
    *,
    thickness: float,
    young: float,
    noise: float,
    friction: float | None = None,
    density: float | None = None,
    damping_rate: float | None = None,
    poisson: float = 0.0,
) -> float: ...
@overload
def gamma_exact(q: float, g: float, cutoff: float = 1.0) -> float: ...  # type: ignore[overload-overlap]
@overload
def gamma_exact(q: ArrayLike, g: float, cutoff: float = 1.0) -> NDArray[np.float64]: ...
def lattice(
    g: float,
    n: int,
    *,
    modes: Literal["square", "disk"] = "square",
    tol: float | None = None,
    iteration: Literal["anderson", "baseline"] = "anderson",
    closure: Literal["first", "screened"] = "first",
    noise: Literal["conserved", "white"] = "conserved",
) -> tuple[NDArray[np.float64], dict[str, Any]]: ...
def _continuum(
    g: float,
    cutoff: float,
    points: int,
    q_min: float,
    method: str,
    tol: float,
    series_order: int,
) -> dict[str, Any]: ...
def _continuum_screened(
    g: float,
    cutoff: float,
    points: int,
    q_min: float,
    noise: str | None,
    components: float | None,
) -> dict[str, Any]: ...
def _continuum_closure(closure: str, noise: str | None, components: float | None) -> bool: ...
def _simulate(
    g: float,
    n: int,
    dt: float | Literal["auto"],
    steps: float,
    runs: int,
    integrator: str,
    modes: str,
    burn_in: float | None,
    seed: int,
    linear: bool,
    sce_start: bool,
    first_run: int,
    corr_lags: int | None,
    precision: str | None,
    checkpoint: bool,
    progress: bool,
    noise: str = "conserved",
) -> dict[str, Any]: ...
def _merge(checkpoints: list[bytes]) -> dict[str, Any]: ...
def _zero_d(field: str, points: int) -> list[dict[str, float]]: ...
def _validity(
    g: list[float],
    n: list[int],
    modes: list[str],
    budget: float,
    runs: int,
    seed: int,
    out: str,
    progress: bool,
    noise: str = "conserved",
    retry_failed: bool = False,
    step: str = "sweep",
) -> dict[str, Any]: ...
def _bench_ab(g: float, reps: int) -> float: ...
def _bench_gamma_exact(q: list[float], g: float, cutoff: float) -> float: ...
def _bench_lattice(g: float, n: int) -> tuple[float, float, dict[str, Any]]: ...
