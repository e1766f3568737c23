"""Verification of an alignment: inlier shares both ways, RMSE, information, quality."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

COS_NORMAL = 0.5  # normals within 60 degrees (unsigned: orientation may differ per view)


def evaluate(
    pa: np.ndarray,
    na: np.ndarray,
    pb: np.ndarray,
    nb: np.ndarray,
    T_a_b: np.ndarray,
    dist_mm: float,
    tree_a: cKDTree | None = None,
    tree_b: cKDTree | None = None,
    plane_mm: float | None = None,
    sigma_mm: float | None = None,
) -> tuple[float, float, float, np.ndarray, float]:
    """(fitness_b, overlap, RMSE, information (6, 6), quality) of an alignment.

    Inliers: nearest neighbour within ``dist_mm``, normals within 60 degrees and
    point-to-plane distance below ``plane_mm`` (default ``dist_mm``), searched both
    ways (b in a, a in b); overlap is the larger of the two inlier fractions (the
    share of the smaller view that lies on the other). *Quality* weighs each inlier by
    Tukey's biweight of its plane distance with c = 3 ``sigma_mm`` (the noise level),
    so that a loose fit (a wrong blade, a twin that only roughly matches) counts far
    less than a tight one with the same overlap.
    """
    plane = dist_mm if plane_mm is None else plane_mm
    sig = plane / 3.0 if sigma_mm is None else sigma_mm

    def quality(res: np.ndarray, n_all: int) -> float:
        u = np.minimum(np.abs(res) / (3.0 * sig), 1.0)
        return float(np.sum((1.0 - u**2) ** 2) / max(n_all, 1))

    R, t = T_a_b[:3, :3], T_a_b[:3, 3]
    pb_a = pb @ R.T + t
    nb_a = nb @ R.T
    ta = tree_a if tree_a is not None else cKDTree(pa)
    d, ia = ta.query(pb_a, k=1, distance_upper_bound=dist_mm)
    ok = np.isfinite(d)
    ia_ok = ia[ok]
    ok[ok] = (np.abs(np.sum(nb_a[ok] * na[ia_ok], 1)) > COS_NORMAL) & (
        np.abs(np.sum((pb_a[ok] - pa[ia_ok]) * na[ia_ok], 1)) < plane
    )
    fit_b = float(ok.mean())
    q, n = pa[ia[ok]], na[ia[ok]]
    r = np.sum((pb_a[ok] - q) * n, 1)
    rmse = float(np.sqrt(np.mean(r**2))) if r.size else float("inf")
    a = np.hstack([np.cross(q, n), n])
    info = a.T @ a
    # the other way: a's points in b's frame
    tb = tree_b if tree_b is not None else cKDTree(pb)
    pa_b = (pa - t) @ R
    d2, ib = tb.query(pa_b, k=1, distance_upper_bound=dist_mm)
    ok2 = np.isfinite(d2)
    ib_ok = ib[ok2]
    ok2[ok2] = (np.abs(np.sum((na[ok2] @ R) * nb[ib_ok], 1)) > COS_NORMAL) & (
        np.abs(np.sum((pa_b[ok2] - pb[ib_ok]) * nb[ib_ok], 1)) < plane
    )
    r2 = np.sum((pa_b[ok2] - pb[ib[ok2]]) * nb[ib[ok2]], 1)
    overlap = max(fit_b, float(ok2.mean()))
    return fit_b, overlap, rmse, info, max(quality(r, pb.shape[0]), quality(r2, pa.shape[0]))
