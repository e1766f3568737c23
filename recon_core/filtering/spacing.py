"""Point spacing: the length every "in spacings" parameter is measured in."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from .report import check_points


def estimate_spacing(points: np.ndarray, sample: int = 20_000, seed: int = 0) -> float:
    """Median nearest-neighbour distance in mm, from a seeded sample of at most ``sample`` points.

    Exact duplicates (distance 0) are ignored, so a cloud stored twice has the spacing
    of one copy. Raises ParameterError for fewer than 2 distinct points.
    """
    pts = check_points(points, min_points=2)
    tree = cKDTree(pts)
    if pts.shape[0] > sample:
        idx = np.random.default_rng(seed).choice(pts.shape[0], sample, replace=False)
        query = pts[idx]
    else:
        query = pts
    d, _ = tree.query(query, k=min(4, pts.shape[0]))
    d = d[:, 1:]
    # first non-zero neighbour distance of each query point
    d = np.where(d > 0, d, np.inf).min(axis=1)
    d = d[np.isfinite(d)]
    if d.size == 0:
        raise ParameterError("points: all points coincide, the spacing is undefined")
    return float(np.median(d))
