"""Point-to-point ICP in the paper's SVD form (Besl & McKay 1992), written by us.

The paper (DESIGN.md section 1) solves each ICP step in closed form:

    p_bar = mean(p_i),  q_bar = mean(q_i)                       (centroids)
    H = sum_i (p_i - p_bar)(q_i - q_bar)^T                      (3x3 cross-covariance)
    H = U S V^T                                                 (SVD)
    R = V U^T,  t = q_bar - R p_bar

Two gaps in the paper's formulas are closed here:

* **Reflection fix** (Arun, Huang & Blostein 1987; Umeyama 1991): when the points are
  degenerate (coplanar, or noisy and nearly coplanar) ``V U^T`` can be a reflection
  (det = -1). We then flip the sign of V's last column (the singular vector of the
  smallest singular value) and recompute ``R = V' U^T``, the closest proper rotation.
* **Convention**: the result is our 4x4 ``T_target_source`` for column vectors,
  ``q ~ R p + t`` (p in the source frame, q in the target frame).

Point-to-point is the paper's reference method, not the default of the pipeline: on
smooth hulls it converges very slowly (DESIGN.md section 6). The pipeline's default is
point-to-plane (see :mod:`.pairwise` and :mod:`.joint`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError, RegistrationError
from ..types import transform_points


def _check_points(name: str, a: np.ndarray) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ParameterError(f"{name} must be (N, 3), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"{name} contains NaN or infinite coordinates")
    return a


def best_fit_transform(
    source: np.ndarray, target: np.ndarray, weights: np.ndarray | None = None
) -> np.ndarray:
    """The rigid ``T_target_source`` (4, 4) minimising sum w_i |R p_i + t - q_i|^2.

    Besl & McKay (1992) section III.C with the SVD solution and the reflection fix
    described in the module docstring. ``source`` and ``target`` are (N, 3) float64
    rows that correspond one to one; ``weights`` (N,) >= 0 optionally (a weighted
    centroid and cross-covariance, the usual robust-ICP extension).

    Raises:
        ParameterError: shapes differ, fewer than 3 pairs, negative or all-zero weights.
        RegistrationError: the points are collinear (the rotation about their line is
            undetermined).
    """
    P = _check_points("source", source)
    Q = _check_points("target", target)
    if P.shape != Q.shape:
        raise ParameterError(f"source {P.shape} and target {Q.shape} must have the same shape")
    if P.shape[0] < 3:
        raise ParameterError(f"need at least 3 point pairs, got {P.shape[0]}")
    if weights is None:
        w = np.full(P.shape[0], 1.0 / P.shape[0])
    else:
        w = np.asarray(weights, dtype=np.float64).reshape(-1)
        if w.shape[0] != P.shape[0] or np.any(w < 0) or not np.all(np.isfinite(w)):
            raise ParameterError("weights must be (N,) finite and >= 0")
        if w.sum() <= 0:
            raise ParameterError("weights are all zero")
        w = w / w.sum()
    p_bar = w @ P
    q_bar = w @ Q
    Pc = P - p_bar
    Qc = Q - q_bar
    H = (Pc * w[:, None]).T @ Qc  # sum w (p - p_bar)(q - q_bar)^T
    U, S, Vt = np.linalg.svd(H)
    scale = max(S[0], np.finfo(float).tiny)
    if S[1] <= 1e-12 * scale:
        raise RegistrationError(
            "point pairs are collinear (or coincide): the rotation is undetermined"
        )
    V = Vt.T
    R = V @ U.T
    if np.linalg.det(R) < 0:  # reflection: flip V's last column (smallest singular value)
        V[:, 2] = -V[:, 2]
        R = V @ U.T
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = q_bar - R @ p_bar
    return T


def best_fit_transform_batch(P: np.ndarray, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised :func:`best_fit_transform` for B small problems at once.

    P, Q: (B, K, 3) float64 (K >= 3 pairs each, equal weights). Returns (R (B, 3, 3),
    t (B, 3)) with the same SVD solution and reflection fix; degenerate (collinear)
    samples come back as whatever the SVD gives and are rejected by the caller's
    inlier count. Used by the RANSAC of :mod:`.global_`.
    """
    p_bar = P.mean(axis=1)
    q_bar = Q.mean(axis=1)
    H = np.einsum("bki,bkj->bij", P - p_bar[:, None], Q - q_bar[:, None])
    U, _, Vt = np.linalg.svd(H)
    V = np.swapaxes(Vt, 1, 2)
    R = V @ np.swapaxes(U, 1, 2)
    neg = np.linalg.det(R) < 0
    if np.any(neg):
        V[neg, :, 2] *= -1.0
        R[neg] = V[neg] @ np.swapaxes(U[neg], 1, 2)
    t = q_bar - np.einsum("bij,bj->bi", R, p_bar)
    return R, t


@dataclass(frozen=True, eq=False)
class PointToPointResult:
    """Result of :func:`icp_point_to_point`.

    Attributes:
        T_target_source: (4, 4) float64.
        converged: the update fell below the tolerance before ``max_iter``.
        iterations: SVD steps taken.
        fitness: fraction of source points with a target neighbour within ``max_dist_mm``.
        inlier_rmse_mm: RMS distance of those pairs.
    """

    T_target_source: np.ndarray
    converged: bool
    iterations: int
    fitness: float
    inlier_rmse_mm: float


def icp_point_to_point(
    source: np.ndarray,
    target: np.ndarray,
    T_init: np.ndarray | None = None,
    max_dist_mm: float = np.inf,
    max_iter: int = 50,
    tol: float = 1e-9,
    correspondences: np.ndarray | None = None,
) -> PointToPointResult:
    """Besl-McKay point-to-point ICP: closest points, SVD step, repeat.

    Each iteration pairs every source point (moved by the current estimate) with its
    nearest target point (scipy cKDTree), drops pairs farther than ``max_dist_mm``,
    and solves the step with :func:`best_fit_transform`. Stops when the step's
    rotation angle (rad) plus translation (relative to the cloud radius) is below
    ``tol``.

    ``correspondences`` (M, 2) int (source index, target index) fixes the pairing for
    every iteration instead of searching neighbours (used to cross-check against
    Open3D's estimator on an identical correspondence set; with fixed pairs the loop
    converges in one step, which is the check).
    """
    P = _check_points("source", source)
    Q = _check_points("target", target)
    if max_iter < 1:
        raise ParameterError("max_iter must be >= 1")
    T = np.eye(4) if T_init is None else np.asarray(T_init, dtype=np.float64).copy()
    radius = max(float(np.linalg.norm(P - P.mean(0), axis=1).max()), 1e-12)
    tree = None if correspondences is not None else cKDTree(Q)
    converged = False
    n_iter = 0
    for it in range(1, max_iter + 1):
        n_iter = it
        Pm = transform_points(T, P)
        if correspondences is not None:
            c = np.asarray(correspondences, dtype=np.int64)
            src, dst = Pm[c[:, 0]], Q[c[:, 1]]
        else:
            d, idx = tree.query(Pm, k=1, distance_upper_bound=max_dist_mm)
            ok = np.isfinite(d)
            if ok.sum() < 3:
                raise RegistrationError(
                    f"ICP lost its correspondences: {int(ok.sum())} pairs within {max_dist_mm} mm"
                )
            src, dst = Pm[ok], Q[idx[ok]]
        dT = best_fit_transform(src, dst)
        T = dT @ T
        angle = np.arccos(np.clip((np.trace(dT[:3, :3]) - 1.0) / 2.0, -1.0, 1.0))
        if angle + np.linalg.norm(dT[:3, 3]) / radius < tol:
            converged = True
            break
    Pm = transform_points(T, P)
    d, _ = cKDTree(Q).query(Pm, k=1, distance_upper_bound=max_dist_mm)
    ok = np.isfinite(d)
    fitness = float(ok.mean())
    rmse = float(np.sqrt(np.mean(d[ok] ** 2))) if ok.any() else float("inf")
    return PointToPointResult(T, converged, n_iter, fitness, rmse)
