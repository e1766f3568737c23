"""Measurements on simulated scan sets (used by the tests and to choose presets)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from ..types import transform_points
from .scanner import SimulatedScan


def overlap_matrix(scans: Sequence[SimulatedScan], spacing_factor: float = 3.0) -> np.ndarray:
    """(n, n) share of view i's points lying within ``spacing_factor`` x its median
    point spacing of a point of view j (true poses, world frame); the diagonal is 1.

    The share of *surface* two views have in common, as a registration sees it; not
    symmetric (a dense close view and a sparse far one share unequal fractions).
    """
    if len(scans) < 1 or not spacing_factor > 0:
        raise ParameterError("overlap_matrix needs >= 1 scan and spacing_factor > 0")
    P = [transform_points(s.T_world_view, s.view.points) for s in scans]
    trees = [cKDTree(p) for p in P]
    n = len(P)
    M = np.eye(n)
    for i in range(n):  # pairs of views, each query vectorised
        nn, _ = trees[i].query(P[i], k=2)
        tol = spacing_factor * float(np.median(nn[:, 1]))
        for j in range(n):
            if i != j:
                d, _ = trees[j].query(P[i], distance_upper_bound=tol)
                M[i, j] = float(np.mean(np.isfinite(d)))
    return M
