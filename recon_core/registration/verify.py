"""Verification of an alignment: inlier shares both ways, RMSE, information, quality."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..types import dot_rows

COS_NORMAL = 0.5  # normals within 60 degrees


def normals_agree(n_a: np.ndarray, n_b: np.ndarray, signed: bool) -> np.ndarray:
    """(N,) bool: row-wise normals within 60 degrees; without ``signed``, up to sign.

    Signed is right when both views' normals face their scanners (:mod:`.scanner`):
    two scans of one surface point see it from the same side. Unsigned keeps views
    whose orientation is a guess (propagation) from losing true correspondences.
    """
    c = dot_rows(n_a, n_b)
    return c > COS_NORMAL if signed else np.abs(c) > COS_NORMAL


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
    signed: bool = False,
) -> tuple[float, float, float, np.ndarray, float]:
    """(fitness_b, overlap, RMSE, information (6, 6), quality) of an alignment.

    Inliers: nearest neighbour within ``dist_mm``, normals within 60 degrees and
    point-to-plane distance below ``plane_mm`` (default ``dist_mm``), searched both
    ways (b in a, a in b); overlap is the larger of the two inlier fractions (the
    share of the smaller view that lies on the other). *Quality* weighs each inlier by
    Tukey's biweight of its plane distance with c = 3 ``sigma_mm`` (the noise level),
    so that a loose fit (a wrong blade, a twin that only roughly matches) counts far
    less than a tight one with the same overlap, and **subtracts one for every near
    miss**: a point within ``dist_mm`` of the other view, normals agreeing, but more
    than 3 ``sigma_mm`` off its plane. Where two scans of one surface overlap, they
    coincide to within the noise; a wrong placement that lays a surface parallel to
    another at a few noise levels (a propeller flipped about a radial axis, which maps
    the blades onto themselves but for rake, skew and the leading / trailing edge
    asymmetry: 30-60 % near misses against 2-10 % for the right placement, measured
    on the simulated propellers) is contradicted by those points, not supported.
    This is the near-surface form of the visibility-consistency tests of Huber &
    Hebert (2003, "Fully automatic registration of multiple 3D data sets", section 4).
    ``signed`` (both views' normals face their scanners): normals must agree in sign
    too, so that a match laying the back of one surface against the front of the
    other loses its support (:func:`normals_agree`).
    """
    plane = dist_mm if plane_mm is None else plane_mm
    sig = plane / 3.0 if sigma_mm is None else sigma_mm

    def quality(res: np.ndarray, n_miss: int, n_all: int) -> float:
        u = np.minimum(np.abs(res) / (3.0 * sig), 1.0)
        return float((np.sum((1.0 - u**2) ** 2) - n_miss) / max(n_all, 1))

    R, t = T_a_b[:3, :3], T_a_b[:3, 3]
    pb_a = pb @ R.T + t
    nb_a = nb @ R.T
    ta = tree_a if tree_a is not None else cKDTree(pa)
    d, ia = ta.query(pb_a, k=1, distance_upper_bound=dist_mm)
    ok = np.isfinite(d)
    ia_ok = ia[ok]
    agree = normals_agree(nb_a[ok], na[ia_ok], signed)
    res_ok = np.abs(dot_rows(pb_a[ok] - pa[ia_ok], na[ia_ok]))
    miss = int(np.sum(agree & (res_ok > 3.0 * sig)))
    ok[ok] = agree & (res_ok < plane)
    fit_b = float(ok.mean())
    q, n = pa[ia[ok]], na[ia[ok]]
    r = dot_rows(pb_a[ok] - q, n)
    rmse = float(np.sqrt(np.mean(r**2))) if r.size else float("inf")
    a = np.hstack([np.cross(q, n), n])
    info = a.T @ a
    # the other way: a's points in b's frame
    tb = tree_b if tree_b is not None else cKDTree(pb)
    pa_b = (pa - t) @ R
    d2, ib = tb.query(pa_b, k=1, distance_upper_bound=dist_mm)
    ok2 = np.isfinite(d2)
    ib_ok = ib[ok2]
    agree2 = normals_agree(na[ok2] @ R, nb[ib_ok], signed)
    res2 = np.abs(dot_rows(pa_b[ok2] - pb[ib_ok], nb[ib_ok]))
    miss2 = int(np.sum(agree2 & (res2 > 3.0 * sig)))
    ok2[ok2] = agree2 & (res2 < plane)
    r2 = dot_rows(pa_b[ok2] - pb[ib[ok2]], nb[ib[ok2]])
    overlap = max(fit_b, float(ok2.mean()))
    return fit_b, overlap, rmse, info, max(quality(r, miss, pb.shape[0]),
                                           quality(r2, miss2, pa.shape[0]))
