"""The per-step report every filter returns, so the job report can say what each step removed."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError


@dataclass(frozen=True)
class FilterStepReport:
    """What one filter step did.

    Attributes:
        name: the step ("chord_noise", "statistical_outliers", "voxel_thinning", ...).
        n_in: points in.
        n_removed: points removed (0 for steps that move points, e.g. "bilateral").
        params: the effective parameters, including values derived from the data
            (an estimated ε, the spacing), plus a few step-specific measurements.
        seconds: wall time of the step.
    """

    name: str
    n_in: int
    n_removed: int
    params: dict = field(default_factory=dict)
    seconds: float = 0.0

    @property
    def n_out(self) -> int:
        return self.n_in - self.n_removed

    @property
    def removed_fraction(self) -> float:
        return self.n_removed / self.n_in if self.n_in else 0.0


class Timer:
    """``with Timer() as t: ...; t.seconds``: wall time of a block."""

    def __enter__(self) -> Timer:
        self._t0 = time.perf_counter()
        self.seconds = 0.0
        return self

    def __exit__(self, *exc: object) -> None:
        self.seconds = time.perf_counter() - self._t0


def check_points(points: np.ndarray, what: str = "points", min_points: int = 1) -> np.ndarray:
    """Validate an (N, 3) finite float array (returned as float64); raise ParameterError otherwise."""
    arr = np.asarray(points)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ParameterError(f"{what} must have shape (N, 3), got {arr.shape}")
    if arr.shape[0] < min_points:
        raise ParameterError(f"{what}: need at least {min_points} points, got {arr.shape[0]}")
    arr = arr.astype(np.float64, copy=False)
    if not np.isfinite(arr).all():
        raise ParameterError(f"{what} contain NaN or infinite coordinates")
    return arr


def check_normals(normals: np.ndarray, n: int) -> np.ndarray:
    """Validate (N, 3) finite normals of non-zero length; returned as unit float64 vectors."""
    arr = check_points(normals, "normals")
    if arr.shape[0] != n:
        raise ParameterError(f"normals: {arr.shape[0]} rows for {n} points")
    length = np.linalg.norm(arr, axis=1)
    if (length < 1e-12).any():
        raise ParameterError(f"normals: {int((length < 1e-12).sum())} have zero length")
    return arr / length[:, None]
