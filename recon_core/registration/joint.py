"""Joint multi-view point-to-plane least squares over all overlapping pairs at once.

After the pose graph, every view's pose is refined together: the unknowns are small
motions xi_k = (omega_k, v_k) of all views but the reference (6 (n - 1) unknowns),
applied on the left in a world frame centred on the scene, ``T_k <- Exp(xi_k) T_k``.
For a correspondence between a point p of view i and the plane (q, n) of view j
(nearest neighbour, both in world coordinates) the residual is the point-to-plane
distance of Chen & Medioni (1992), r = n . (p - q). Its exact first-order Jacobian is

    dr/dxi_i = a,  dr/dxi_j = -a,  a = [p x n, n]

(the residual depends only on the relative pose, so a common motion of both views
leaves it unchanged). Each pair contributes the 6x6 block A = sum w a a^T and the
6-vector b = sum w a r, assembled like a graph Laplacian; a few Gauss-Newton steps
with Tukey (or Huber) weights, scale from the residuals' MAD (Zhang 1994, M-estimators
with a robust scale), and a correspondence distance that shrinks to the noise level.
This is the linearised multi-view ICP of Pulli (1999, "Multiview registration for large
data sets") and Benjemaa & Schmitt (1997), solved densely (n is small).

Both directions of every pair are used (points of i on planes of j and of j on planes
of i), which cancels the one-sided bias of nearest-plane matching. Target normals are
those of the fine voxel level (voxel centroids already average the scanner noise).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from ..types import ProgressFn, invert_rigid, report_progress

COS_NORMAL = 0.5


def exp_se3(xi: np.ndarray) -> np.ndarray:
    """(4, 4) rigid motion of a twist (omega, v) (Rodrigues' formula for the rotation)."""
    w, v = xi[:3], xi[3:]
    th = float(np.linalg.norm(w))
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    if th < 1e-12:
        R = np.eye(3) + K
        V = np.eye(3) + 0.5 * K
    else:
        R = np.eye(3) + np.sin(th) / th * K + (1 - np.cos(th)) / th**2 * K @ K
        V = np.eye(3) + (1 - np.cos(th)) / th**2 * K + (th - np.sin(th)) / th**3 * K @ K
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = V @ v
    return T


def _weights(r: np.ndarray, scale: float, kernel: str) -> np.ndarray:
    if kernel == "tukey":
        c = 4.685 * scale
        u = np.clip(np.abs(r) / c, 0, 1)
        return (1 - u**2) ** 2
    if kernel == "huber":
        c = 1.345 * scale
        a = np.abs(r)
        return np.where(a <= c, 1.0, c / np.maximum(a, 1e-300))
    if kernel == "none":
        return np.ones_like(r)
    raise ParameterError(f"unknown robust kernel {kernel!r}")


@dataclass(frozen=True)
class PairStats:
    """Correspondence statistics of one pair at the final poses."""

    i: int
    j: int
    overlap: float  # larger of the two inlier fractions
    residual_mm: float  # RMS point-to-plane distance of the inliers
    n_corr: int


@dataclass(frozen=True)
class JointResult:
    T_world_view: tuple[np.ndarray, ...]
    converged: bool
    iterations: int
    scale_mm: float
    pairs: tuple[PairStats, ...]
    view_fitness: np.ndarray  # (n,) share of a view's probe points matched somewhere
    view_rmse_mm: np.ndarray  # (n,)


def _match(src_w, tree_j, pts_j, nrm_j, Tinv_j, R_j, max_d, bnd_j=None):
    """Correspondences of world points on view j's planes: (mask, r, a (m, 6))."""
    p_j = src_w @ Tinv_j[:3, :3].T + Tinv_j[:3, 3]
    d, idx = tree_j.query(p_j, k=1, distance_upper_bound=max_d)
    ok = np.isfinite(d)
    if bnd_j is not None:
        ok[ok] = ~bnd_j[idx[ok]]
    q = pts_j[idx[ok]]
    n = nrm_j[idx[ok]]
    r = np.sum((p_j[ok] - q) * n, axis=1)
    return ok, r, n @ R_j.T


def joint_refine(
    points: list[np.ndarray],
    normals: list[np.ndarray],
    T_world_view: list[np.ndarray],
    pairs: list[tuple[int, int]],
    ref: int,
    max_dist_mm: float,
    min_dist_mm: float,
    iterations: int = 10,
    kernel: str = "tukey",
    samples_per_view: int = 6000,
    progress: ProgressFn | None = None,
    seed: int = 0,
    boundary: list[np.ndarray] | None = None,
    inlier_mm: float | None = None,
    sources: list[np.ndarray] | None = None,
) -> JointResult:
    """Refine all poses jointly (module docstring); returns the new ``T_world_view``.

    Args:
        points, normals: per view (N_k, 3) fine-level points and unit normals.
        T_world_view: per view initial (4, 4) poses.
        pairs: (i, j) overlapping pairs to use (both directions are matched).
        ref: the view held fixed (its pose is the gauge).
        max_dist_mm: correspondence distance of the first iteration; it shrinks to
            max(min_dist_mm, 3 robust sigmas) afterwards.
        samples_per_view: source points per view per direction (random, fixed).
        boundary: per view (N_k,) bool, points on the scan's boundary: never used as
            sources, and correspondences landing on them are dropped (Turk & Levoy
            1994: range data is least reliable at the silhouette, and nearest-plane
            pairs there are biased).
        inlier_mm: plane distance of an inlier in the final statistics (default three
            robust sigmas of the last step).
        sources: per view (M_k, 3) points to match instead of samples of ``points``
            (e.g. raw scan points: no voxel-grid quantisation on the source side);
            their normals and boundary flags are those of the nearest ``points``.
    """
    n = len(points)
    if not 0 <= ref < n:
        raise ParameterError("reference view out of range")
    rng = np.random.default_rng(seed)
    trees = [cKDTree(p) for p in points]
    bnd = boundary if boundary is not None else [np.zeros(p.shape[0], bool) for p in points]
    subs, sub_n = [], []
    for k in range(n):
        if sources is not None:
            src = np.asarray(sources[k], dtype=np.float64)
            _, near = trees[k].query(src, k=1)
            keep = ~bnd[k][near]
            src, near = src[keep], near[keep]
            if src.shape[0] > samples_per_view:
                pick = np.sort(rng.choice(src.shape[0], samples_per_view, replace=False))
                src, near = src[pick], near[pick]
            subs.append(src)
            sub_n.append(normals[k][near])
            continue
        pool = np.flatnonzero(~bnd[k])
        if pool.size > samples_per_view:
            pool = np.sort(rng.choice(pool, samples_per_view, replace=False))
        subs.append(points[k][pool])
        sub_n.append(normals[k][pool])
    T = [np.asarray(t, dtype=np.float64).copy() for t in T_world_view]
    centre = np.mean([T[k][:3, :3] @ points[k].mean(0) + T[k][:3, 3] for k in range(n)], axis=0)
    radius = max(float(np.linalg.norm(np.ptp(np.vstack(subs), axis=0))), 1e-9)
    free = [k for k in range(n) if k != ref]
    col = {k: c for c, k in enumerate(free)}
    max_d = float(max_dist_mm)
    scale = max_d / 3.0
    converged = False
    it = 0
    for it in range(1, iterations + 1):
        H = np.zeros((6 * n, 6 * n))
        g = np.zeros(6 * n)
        all_r = []
        src_w = [subs[k] @ T[k][:3, :3].T + T[k][:3, 3] for k in range(n)]
        nrm_w = [sub_n[k] @ T[k][:3, :3].T for k in range(n)]
        for i, j in pairs:
            for s, t in ((i, j), (j, i)):
                Tinv = invert_rigid(T[t])
                ok, r, n_w = _match(src_w[s], trees[t], points[t], normals[t], Tinv,
                                    T[t][:3, :3], max_d, bnd[t])
                compat = np.abs(np.sum(nrm_w[s][ok] * n_w, 1)) > COS_NORMAL
                r, n_w = r[compat], n_w[compat]
                p_w = src_w[s][ok][compat] - centre
                if r.size < 6:
                    continue
                w = _weights(r, scale, kernel)
                a = np.hstack([np.cross(p_w, n_w), n_w])
                aw = a * w[:, None]
                A = aw.T @ a
                b = aw.T @ r
                si, ti = slice(6 * s, 6 * s + 6), slice(6 * t, 6 * t + 6)
                H[si, si] += A
                H[ti, ti] += A
                H[si, ti] -= A
                H[ti, si] -= A
                g[si] += b
                g[ti] -= b
                all_r.append(r)
        if not all_r:
            break
        r_all = np.concatenate(all_r)
        idx = np.concatenate([np.arange(6 * k, 6 * k + 6) for k in free])
        Hf = H[np.ix_(idx, idx)]
        damp = 1e-9 * max(np.trace(Hf) / max(Hf.shape[0], 1), 1e-30)
        try:
            xi = np.linalg.solve(Hf + damp * np.eye(Hf.shape[0]), -g[idx])
        except np.linalg.LinAlgError:
            break
        step = 0.0
        for k in free:
            x = xi[6 * col[k] : 6 * col[k] + 6]
            C = np.eye(4)
            C[:3, 3] = centre
            Ci = np.eye(4)
            Ci[:3, 3] = -centre
            T[k] = C @ exp_se3(x) @ Ci @ T[k]
            step = max(step, float(np.linalg.norm(x[:3]) * radius + np.linalg.norm(x[3:])))
        mad = float(np.median(np.abs(r_all - np.median(r_all))))
        scale = max(1.4826 * mad, 1e-3 * min_dist_mm)
        max_d = max(min_dist_mm, min(max_d, 3.0 * 4.685 * scale))
        report_progress(progress, it / iterations, f"joint refinement step {it}, {step:.2e} mm")
        if step < 1e-4 * scale:
            converged = True
            break
    stats, fit, rmse = _final_stats(points, normals, subs, sub_n, trees, T, pairs, max_d,
                                    scale if inlier_mm is None else inlier_mm / 3.0, bnd)
    return JointResult(tuple(T), converged, it, scale, stats, fit, rmse)


def _final_stats(points, normals, subs, sub_n, trees, T, pairs, max_d, scale, bnd):
    n = len(points)
    matched = [np.zeros(s.shape[0], dtype=bool) for s in subs]
    sq = np.zeros(n)
    cnt = np.zeros(n)
    out = []
    inl = 3.0 * scale
    for i, j in pairs:
        fr, rs, m = [], [], 0
        for s, t in ((i, j), (j, i)):
            src = subs[s] @ T[s][:3, :3].T + T[s][:3, 3]
            Tinv = invert_rigid(T[t])
            ok, r, n_w = _match(src, trees[t], points[t], normals[t], Tinv, T[t][:3, :3],
                                max_d, bnd[t])
            nrm = sub_n[s] @ T[s][:3, :3].T
            good = (np.abs(np.sum(nrm[ok] * n_w, 1)) > COS_NORMAL) & (np.abs(r) < inl)
            sel = np.flatnonzero(ok)[good]
            matched[s][sel] = True
            fr.append(sel.size / max(subs[s].shape[0], 1))
            rs.append(r[good])
            sq[s] += float(np.sum(r[good] ** 2))
            cnt[s] += good.sum()
            m += int(good.sum())
        rr = np.concatenate(rs)
        out.append(PairStats(i, j, float(max(fr)), float(np.sqrt(np.mean(rr**2))) if rr.size else float("inf"), m))
    fit = np.array([m.mean() for m in matched])
    rmse = np.where(cnt > 0, np.sqrt(sq / np.maximum(cnt, 1)), np.inf)
    return tuple(out), fit, rmse
