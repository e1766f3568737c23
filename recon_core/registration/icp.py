"""Point-to-plane ICP with a robust kernel and Levenberg-Marquardt damping (ours).

Chen & Medioni (1992): minimise sum_k w_k (n_k . (R p_k + t - q_k))^2 over the rigid
motion, q_k the nearest target point of the moved source point p_k and n_k its normal.
Each step linearises the rotation about the target overlap's centroid c (small-angle
model, Low 2004), so the 6x6 normal matrix is ``H = sum w a a^T``, ``a = [(p - c) x n, n]``.

Two departures from the textbook (and from Open3D's ``registration_icp``):

* **damping**: the step solves ``(H + mu N D) xi = -g`` with ``D = diag(rho^2 I, I)``
  (rho the RMS radius about c, which balances rotation against translation). On long
  smooth strakes H is nearly singular along the sliding direction, and an undamped
  step there is pure noise: Open3D's point-to-plane ICP slid a hull pair by 1.7 m from
  its true pose on the coarse level; with mu = 1e-3 it stays within a voxel;
* **robust weights**: Tukey's biweight (c = 4.685 s) or Huber (c = 1.345 s) on the
  point-to-plane residual, s from the caller (the measured noise) or, when not given,
  1.4826 MAD of the residuals (Zhang 1994).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from ..types import dot_rows
from .joint import exp_se3
from .verify import normals_agree


def robust_weights(r: np.ndarray, scale: float, kernel: str) -> np.ndarray:
    """IRLS weights of an M-estimator for residuals r at scale s."""
    if kernel == "tukey":
        u = np.minimum(np.abs(r) / (4.685 * scale), 1.0)
        return (1.0 - u**2) ** 2
    if kernel == "huber":
        c = 1.345 * scale
        a = np.abs(r)
        return np.where(a <= c, 1.0, c / np.maximum(a, 1e-300))
    if kernel == "none":
        return np.ones_like(r)
    raise ParameterError(f"unknown robust kernel {kernel!r}")


def icp_point_to_plane(
    target: np.ndarray,
    target_normals: np.ndarray,
    source: np.ndarray,
    T_init: np.ndarray,
    max_dist_mm: float,
    max_iter: int = 30,
    kernel: str = "tukey",
    scale_mm: float | None = None,
    damping: float = 1e-3,
    tree: cKDTree | None = None,
    tol: float = 1e-6,
    source_normals: np.ndarray | None = None,
    signed: bool = False,
) -> np.ndarray:
    """Refined ``T_target_source`` (4, 4) from ``T_init`` (module docstring).

    Args:
        target, target_normals: (N, 3) target points and unit normals.
        source: (M, 3) source points.
        max_dist_mm: nearest neighbours farther than this are not paired.
        scale_mm: robust scale (None: MAD of each iteration's residuals).
        damping: mu of the LM term (0: plain Gauss-Newton).
        tree: a cKDTree of ``target`` to reuse across calls.
        tol: stop when the step moves the overlap's points by less than tol * rho.
        source_normals: (M, 3) unit normals of ``source``; when given, pairs whose
            normals differ by more than 60 degrees are dropped (up to sign unless
            ``signed``: both views' normals face their scanners, see :mod:`.verify`).
    """
    tr = tree if tree is not None else cKDTree(target)
    T = np.asarray(T_init, dtype=np.float64).copy()
    for _ in range(max_iter):
        p = source @ T[:3, :3].T + T[:3, 3]
        d, idx = tr.query(p, k=1, distance_upper_bound=max_dist_mm)
        ok = np.isfinite(d)
        if source_normals is not None:
            ok[ok] = normals_agree(source_normals[ok] @ T[:3, :3].T, target_normals[idx[ok]],
                                   signed)
        if ok.sum() < 6:
            break
        q = target[idx[ok]]
        n = target_normals[idx[ok]]
        p = p[ok]
        r = dot_rows(p - q, n)
        s = scale_mm if scale_mm else max(1.4826 * float(np.median(np.abs(r))), 1e-9)
        w = robust_weights(r, s, kernel)
        c = q.mean(axis=0)
        qc = q - c
        rho2 = float(np.mean(dot_rows(qc, qc)))
        pc = p - c
        a = np.empty((r.size, 6))
        a[:, 0] = pc[:, 1] * n[:, 2] - pc[:, 2] * n[:, 1]
        a[:, 1] = pc[:, 2] * n[:, 0] - pc[:, 0] * n[:, 2]
        a[:, 2] = pc[:, 0] * n[:, 1] - pc[:, 1] * n[:, 0]
        a[:, 3:] = n
        aw = a * w[:, None]
        H = aw.T @ a
        g = aw.T @ r
        D = np.diag([rho2, rho2, rho2, 1.0, 1.0, 1.0]) * (damping * w.sum())
        try:
            xi = np.linalg.solve(H + D, -g)
        except np.linalg.LinAlgError:
            break
        C = np.eye(4)
        C[:3, 3] = c
        Ci = np.eye(4)
        Ci[:3, 3] = -c
        T = C @ exp_se3(xi) @ Ci @ T
        if np.linalg.norm(xi[:3]) * np.sqrt(rho2) + np.linalg.norm(xi[3:]) < tol * np.sqrt(rho2):
            break
    return T

