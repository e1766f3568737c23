"""Statistical and radius outlier removal (k-d tree, vectorised over points).

* Statistical (Rusu et al. 2008, as in PCL / Open3D ``remove_statistical_outlier``): for
  each point the mean distance d̄_i to its k nearest neighbours; keep points with
  d̄_i ≤ mean(d̄) + ratio · std(d̄). Open3D counts the point itself among its k
  neighbours (distance 0); we do the same so the two agree, and test it.
* Radius: keep points with at least ``min_neighbors`` *other* points within
  ``radius_mm`` (Open3D's ``remove_radius_outlier(nb_points=min_neighbors)`` keeps the
  same points; tested).

scipy's cKDTree keeps the arrays ours, and returns masks, so attributes follow.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from .report import FilterStepReport, Timer, check_points

_CHUNK = 200_000  # query rows per block: bounds the (chunk, k) temporaries


def statistical_outliers(
    points: np.ndarray,
    k: int = 16,
    std_ratio: float = 3.0,
    local: bool = False,
    min_local_ratio: float = 2.0,
) -> tuple[np.ndarray, FilterStepReport]:
    """Keep-mask (N,) bool of the statistical outlier test (module docstring).

    ``local``: test d̄_i / median(d̄ of its k neighbours) instead of d̄_i (see module
    docstring), with the limit at least ``min_local_ratio``; False is the PCL / Open3D test."""
    with Timer() as timer:
        pts = check_points(points)
        if k < 2 or not std_ratio > 0:
            raise ParameterError(
                f"statistical outliers: need k >= 2 and std_ratio > 0, got {k}, {std_ratio}"
            )
        n = pts.shape[0]
        kk = min(k, n)
        tree = cKDTree(pts)
        mean_d = np.empty(n)
        nbrs = np.empty((n, kk), dtype=np.int64)
        for lo in range(0, n, _CHUNK):
            d, nb = tree.query(pts[lo : lo + _CHUNK], k=kk)
            mean_d[lo : lo + _CHUNK] = d.reshape(-1, kk).mean(axis=1)
            nbrs[lo : lo + _CHUNK] = nb.reshape(-1, kk)
        score = mean_d
        if local:
            ref = np.empty(n)
            for lo in range(0, n, _CHUNK):
                ref[lo : lo + _CHUNK] = np.median(mean_d[nbrs[lo : lo + _CHUNK, 1:]], axis=1)
            score = mean_d / np.maximum(ref, np.finfo(float).tiny)
        mu, sd = float(score.mean()), float(score.std(ddof=1)) if n > 1 else 0.0
        limit = mu + std_ratio * sd
        if local:
            limit = max(limit, min_local_ratio)
        keep = score <= limit
    return keep, FilterStepReport(
        name="statistical_outliers",
        n_in=n,
        n_removed=int((~keep).sum()),
        params={
            "k": k,
            "std_ratio": std_ratio,
            "local": local,
            "mean_distance_mm": float(mean_d.mean()),
            "limit": limit,
        },
        seconds=timer.seconds,
    )


def radius_outliers(
    points: np.ndarray, radius_mm: float, min_neighbors: int = 4
) -> tuple[np.ndarray, FilterStepReport]:
    """Keep-mask (N,) bool: points with >= ``min_neighbors`` others within ``radius_mm``."""
    with Timer() as timer:
        pts = check_points(points)
        if not radius_mm > 0 or min_neighbors < 1:
            raise ParameterError(
                f"radius outliers: need radius_mm > 0, min_neighbors >= 1, got {radius_mm}, {min_neighbors}"
            )
        tree = cKDTree(pts)
        count = np.empty(pts.shape[0], dtype=np.int64)
        for lo in range(0, pts.shape[0], _CHUNK):
            count[lo : lo + _CHUNK] = tree.query_ball_point(
                pts[lo : lo + _CHUNK], r=radius_mm, return_length=True
            )
        keep = (count - 1) >= min_neighbors
    return keep, FilterStepReport(
        name="radius_outliers",
        n_in=int(pts.shape[0]),
        n_removed=int((~keep).sum()),
        params={"radius_mm": float(radius_mm), "min_neighbors": min_neighbors},
        seconds=timer.seconds,
    )
