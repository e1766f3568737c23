"""Statistics of signed deviations: the error analysis of the paper (its figs. 11 and 17
quote the full range and the range where "most" points lie; we make "most" the
central 90 %, p5..p95, and add the share within a stated tolerance).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..errors import ParameterError

PERCENTILES = (1, 5, 50, 95, 99)


@dataclass(frozen=True, eq=False)
class DeviationStats:
    """Summary of signed deviations d (mm) of ``count`` points.

    With ``count == 0`` every statistic is None and the histogram is empty.

    Attributes:
        min_mm, max_mm, mean_mm, std_mm (population), rms_mm: sqrt(mean d^2).
        percentiles_mm: {"p1": .., "p5": .., "p50": .., "p95": .., "p99": ..} (linear
            interpolation, numpy's default).
        main_range_mm: (p5, p95), where the central 90 % of the points lie.
        tolerance_mm, within_tolerance (share of |d| <= tolerance, 0..1) and its count.
        histogram_edges_mm (bins + 1,), histogram_counts (bins,): the last bin is
            closed; ``below_histogram`` / ``above_histogram`` count the points outside
            a fixed range, so counts + below + above == count.
    """

    count: int
    min_mm: float | None
    max_mm: float | None
    mean_mm: float | None
    std_mm: float | None
    rms_mm: float | None
    percentiles_mm: dict[str, float] | None
    main_range_mm: tuple[float, float] | None
    tolerance_mm: float
    within_tolerance: float | None
    within_tolerance_count: int
    histogram_edges_mm: np.ndarray
    histogram_counts: np.ndarray
    below_histogram: int = 0
    above_histogram: int = 0

    def to_dict(self) -> dict:
        """JSON-ready: floats, ints, lists and None only."""
        return {
            "count": self.count,
            "min_mm": self.min_mm,
            "max_mm": self.max_mm,
            "mean_mm": self.mean_mm,
            "std_mm": self.std_mm,
            "rms_mm": self.rms_mm,
            "percentiles_mm": None if self.percentiles_mm is None else dict(self.percentiles_mm),
            "main_range_mm": None if self.main_range_mm is None else list(self.main_range_mm),
            "tolerance_mm": self.tolerance_mm,
            "within_tolerance": self.within_tolerance,
            "within_tolerance_count": self.within_tolerance_count,
            "histogram": {
                "edges_mm": [float(x) for x in self.histogram_edges_mm],
                "counts": [int(x) for x in self.histogram_counts],
                "below": self.below_histogram,
                "above": self.above_histogram,
            },
        }


def histogram_range(
    d: np.ndarray,
    mode: Literal["symmetric", "data"] = "symmetric",
    limit_mm: float | None = None,
) -> tuple[float, float]:
    """The histogram's (low, high): ±limit, ±max|d| (symmetric) or [min d, max d]."""
    if limit_mm is not None:
        return -float(limit_mm), float(limit_mm)
    if mode == "symmetric":
        m = float(np.max(np.abs(d))) if d.size else 0.0
        m = m if m > 0 else 1e-6
        return -m, m
    if mode == "data":
        lo, hi = (float(d.min()), float(d.max())) if d.size else (0.0, 0.0)
        if hi <= lo:
            lo, hi = lo - 1e-6, hi + 1e-6
        return lo, hi
    raise ParameterError(f"unknown histogram range mode {mode!r}")


def deviation_stats(
    distances: np.ndarray,
    tolerance_mm: float = 1.0,
    bins: int = 41,
    range_mode: Literal["symmetric", "data"] = "symmetric",
    limit_mm: float | None = None,
) -> DeviationStats:
    """Statistics of signed deviations ``distances`` (N,) mm (N may be 0)."""
    d = np.asarray(distances, dtype=np.float64).ravel()
    if not tolerance_mm > 0:
        raise ParameterError(f"tolerance_mm must be > 0, got {tolerance_mm}")
    if bins < 1:
        raise ParameterError(f"histogram bins must be >= 1, got {bins}")
    if not np.all(np.isfinite(d)):
        raise ParameterError("deviations contain NaN or infinity")
    lo, hi = histogram_range(d, range_mode, limit_mm)
    edges = np.linspace(lo, hi, bins + 1)
    if d.size == 0:
        return DeviationStats(
            0,
            None,
            None,
            None,
            None,
            None,
            None,
            None,
            float(tolerance_mm),
            None,
            0,
            edges,
            np.zeros(bins, dtype=np.int64),
        )
    counts, _ = np.histogram(d, bins=edges)
    pct = np.percentile(d, PERCENTILES)
    within = int(np.count_nonzero(np.abs(d) <= tolerance_mm))
    mean = float(d.mean())
    return DeviationStats(
        count=int(d.size),
        min_mm=float(d.min()),
        max_mm=float(d.max()),
        mean_mm=mean,
        std_mm=float(d.std()),
        rms_mm=float(np.sqrt(np.mean(d * d))),
        percentiles_mm={f"p{p}": float(v) for p, v in zip(PERCENTILES, pct, strict=True)},
        main_range_mm=(float(pct[1]), float(pct[3])),
        tolerance_mm=float(tolerance_mm),
        within_tolerance=within / d.size,
        within_tolerance_count=within,
        histogram_edges_mm=edges,
        histogram_counts=counts.astype(np.int64),
        below_histogram=int(np.count_nonzero(d < lo)),
        above_histogram=int(np.count_nonzero(d > hi)),
    )
