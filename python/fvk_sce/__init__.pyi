"""Type stubs of the package fvk_sce (python/fvk_sce/__init__.py); the docstrings are there.
Keep in step with __init__.py: python/tests/test_typing.py compares names, parameters and
defaults with the package."""

from os import PathLike
from typing import Any, Literal, Mapping, Sequence, Union

import numpy as np
from numpy.typing import NDArray

from ._native import ConvergenceError as ConvergenceError
from ._native import InvalidArgument as InvalidArgument
from ._native import ab as ab
from ._native import coupling as coupling
from ._native import fold as fold
from ._native import gamma_exact as gamma_exact
from ._native import series as series

__version__: str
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

def lattice(
    g: float,
    n: int,
    *,
    modes: Literal["square", "disk"] = "square",
    tol: float | None = None,
    iteration: Literal["anderson", "baseline"] = "anderson",
    closure: Literal["first", "screened", "dynamic"] = "first",
    noise: Literal["conserved", "white"] = "conserved",
    components: float | None = None,
    trace: tuple[int, int] | Sequence[tuple[int, int]] | None = None,
) -> tuple[NDArray[np.float64], dict[str, Any]]: ...
def continuum(
    g: float,
    *,
    cutoff: float = 1.0,
    points: int = 200,
    q_min: float = 1e-6,
    method: Literal["all", "exact", "shoot-q", "shoot-log"] | None = None,
    tol: float | None = None,
    series_order: int | None = None,
    closure: Literal["first", "screened"] = "first",
    noise: Literal["conserved", "white"] | None = None,
    components: float | None = None,
) -> dict[str, Any]: ...

# What merge and resume take for one job: checkpoint bytes, a result dict, or a file path.
_CheckpointLike = Union[bytes, bytearray, memoryview, str, PathLike[str], Mapping[str, Any]]

def simulate(
    g: float,
    n: int,
    dt: float | Literal["auto"],
    steps: int,
    *,
    runs: int = 10,
    integrator: Literal["exp-lm", "exp", "lm", "euler", "rock", "exp-rock"] = "exp-lm",
    modes: Literal["square", "disk"] = "square",
    burn_in: int | None = None,
    seed: int = 1,
    linear: bool = False,
    sce_start: bool = False,
    first_run: int = 0,
    correlations: bool = False,
    corr_lags: int | None = None,
    precision: Literal["f64", "f32"] | None = None,
    checkpoint: bool = False,
    progress: bool = True,
    noise: Literal["conserved", "white"] = "conserved",
    resume: _CheckpointLike | None = None,
    out: str | PathLike[str] | None = None,
    checkpoint_every: int | None = None,
) -> dict[str, Any]: ...
def sample(
    g: float,
    n: int,
    steps: int,
    *,
    modes: Literal["square", "disk"] = "square",
    step: float = 0.2,
    proposal: Literal["exp", "euler"] = "exp",
    burn_in: int | None = None,
    runs: int = 4,
    seed: int = 1,
    linear: bool = False,
    sce_start: bool = False,
    first_run: int = 0,
    lags: int = 16,
    checkpoint: bool = False,
    progress: bool = True,
    resume: _CheckpointLike | None = None,
    out: str | PathLike[str] | None = None,
    checkpoint_every: int | None = None,
) -> dict[str, Any]: ...
def merge(checkpoints: Sequence[_CheckpointLike] | _CheckpointLike) -> dict[str, Any]: ...
def zero_d(
    field: Literal["real", "complex"] = "real", points: int = 101
) -> dict[str, NDArray[np.float64]]: ...
def validity(
    g: Sequence[float] | float = (0.0, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0),
    n: Sequence[int] | int = (4, 8, 12),
    modes: Sequence[Literal["square", "disk"]] | Literal["square", "disk"] = ("square", "disk"),
    *,
    budget: float = 36.0,
    runs: int = 4,
    seed: int = 1,
    out: str | PathLike[str] | None = "validity",
    progress: bool = True,
    noise: Literal["conserved", "white"] = "conserved",
    retry_failed: bool = False,
    step: Literal["sweep", "advised"] = "sweep",
    shard: str | None = None,
    status: bool = False,
    csv: str | PathLike[str] | None = None,
) -> dict[str, Any]: ...
