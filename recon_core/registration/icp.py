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
from .joint import exp_se3_batch
from .verify import normals_agree


def robust_weights(r: np.ndarray, scale: float | np.ndarray, kernel: str) -> np.ndarray:
    """IRLS weights of an M-estimator for residuals r at scale s (broadcast against r)."""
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
        T_init: (4, 4) initial pose, or (H, 4, 4) for H independent runs from H starts
            (hypotheses), refined together: one k-d tree query and one batched solve
            per iteration for all of them, each stopping on its own; returns (H, 4, 4).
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
    T0 = np.asarray(T_init, dtype=np.float64)
    T = T0.reshape(-1, 4, 4).copy()
    m = source.shape[0]
    live = np.arange(T.shape[0])  # the runs still iterating
    for _ in range(max_iter):
        if live.size == 0:
            break
        R = np.swapaxes(T[live, :3, :3], 1, 2)  # (A, 3, 3) transposed rotations
        p = np.matmul(source[None], R) + T[live, None, :3, 3]  # (A, M, 3)
        d, idx = tr.query(p.reshape(-1, 3), k=1, distance_upper_bound=max_dist_mm)
        ok = np.isfinite(d)
        idx = np.where(ok, idx, 0)
        q, n = target[idx], target_normals[idx]
        if source_normals is not None:
            ok &= normals_agree(np.matmul(source_normals[None], R).reshape(-1, 3), n, signed)
        ok, q, n = ok.reshape(-1, m), q.reshape(-1, m, 3), n.reshape(-1, m, 3)
        cnt = ok.sum(axis=1)
        enough = cnt >= 6
        if not enough.all():  # too few pairs left: that run stops where it is
            live, ok, p, q, n, cnt = (x[enough] for x in (live, ok, p, q, n, cnt))
            if live.size == 0:
                break
        r = np.einsum("amk,amk->am", p - q, n)
        if scale_mm:
            s = np.full(live.size, float(scale_mm))
        else:
            s = np.maximum(1.4826 * _row_medians(np.abs(r), ok), 1e-9)
        w = np.where(ok, robust_weights(r, s[:, None], kernel), 0.0)
        okf = ok.astype(np.float64)
        c = np.einsum("am,amk->ak", okf, q) / cnt[:, None]  # overlap centroids
        qc = q - c[:, None]
        rho2 = np.einsum("am,amk,amk->a", okf, qc, qc) / cnt
        pc = p - c[:, None]
        a = np.empty(pc.shape[:2] + (6,))  # (A, M, 6): [(p - c) x n, n]
        a[..., 0] = pc[..., 1] * n[..., 2] - pc[..., 2] * n[..., 1]
        a[..., 1] = pc[..., 2] * n[..., 0] - pc[..., 0] * n[..., 2]
        a[..., 2] = pc[..., 0] * n[..., 1] - pc[..., 1] * n[..., 0]
        a[..., 3:] = n
        aw = a * w[:, :, None]
        H = np.matmul(np.swapaxes(aw, 1, 2), a)
        g = np.einsum("ami,am->ai", aw, r)
        mu = damping * w.sum(axis=1)
        H[:, [0, 1, 2], [0, 1, 2]] += (rho2 * mu)[:, None]
        H[:, [3, 4, 5], [3, 4, 5]] += mu[:, None]
        xi, solved = _solve_each(H, -g)
        live, xi, c, rho2 = live[solved], xi[solved], c[solved], rho2[solved]
        if live.size == 0:
            break
        C = np.tile(np.eye(4), (live.size, 1, 1))
        C[:, :3, 3] = c
        Ci = np.tile(np.eye(4), (live.size, 1, 1))
        Ci[:, :3, 3] = -c
        T[live] = C @ exp_se3_batch(xi) @ Ci @ T[live]
        rho = np.sqrt(rho2)
        moved = np.linalg.norm(xi[:, :3], axis=1) * rho + np.linalg.norm(xi[:, 3:], axis=1)
        live = live[moved >= tol * rho]
    return T.reshape(T0.shape)


def _row_medians(x: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """(A,) median of each row of x (A, M) over its entries where ok (at least one)."""
    xs = np.sort(np.where(ok, x, np.inf), axis=1)
    k = ok.sum(axis=1)
    rows = np.arange(x.shape[0])
    return 0.5 * (xs[rows, (k - 1) // 2] + xs[rows, k // 2])


def _solve_each(H: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Solutions of the (A, 6, 6) systems and which of them were solvable (A,) bool."""
    try:
        return np.linalg.solve(H, b[:, :, None])[:, :, 0], np.ones(H.shape[0], dtype=bool)
    except np.linalg.LinAlgError:  # one singular system: solve them one by one
        x = np.zeros_like(b)
        ok = np.zeros(H.shape[0], dtype=bool)
        for k in range(H.shape[0]):
            try:
                x[k] = np.linalg.solve(H[k], b[k])
                ok[k] = True
            except np.linalg.LinAlgError:
                pass
        return x, ok
