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
with a robust scale) floored at the data's own roughness (:func:`.quadric.roughness`), and a
correspondence distance that shrinks to the noise level. The floor matters on clean
data: there the MAD collapses to the voxel quantisation (0.01 mm on the simulated
noise-free hull, roughness 0.07 mm), Tukey's weights then reject every correspondence
that still sees a misalignment along a nearly free motion, and the refinement walked
a hull's port-starboard slide from 15 to 39 mm instead of back to the truth (0.2 mm
with the floor).
This is the linearised multi-view ICP of Pulli (1999, "Multiview registration for large
data sets") and Benjemaa & Schmitt (1997), solved densely (n is small).

Both directions of every pair are used (points of i on planes of j and of j on planes
of i), which cancels the one-sided bias of nearest-plane matching. Target normals are
those of the fine voxel level (voxel centroids already average the scanner noise).

Where we depart from the plane: by default (``surface="quadric"``) the target of a
correspondence is the local quadric patch of the nearest target point (:mod:`.quadric`),
its residual the distance to the patch and its normal the patch's at the foot point.
Along a nearly free motion the plane's residual is dominated by the tangential offset
times the normal's error (measured on the simulated hull's keel strips at 0.5 mm noise:
the Gauss-Newton information along the slide 8 times too large, the joint step pulled
3-12 mm off the truth; 1.4 mm on the patches).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import partial

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from ..types import ProgressFn, dot_rows, invert_rigid, report_progress
from .matching import PairStats, Target, match_directions, pair_statistics
from .parallel import map_ordered
from .quadric import Patches, fit_patches, roughness
from .verify import normals_agree


def exp_se3(xi: np.ndarray) -> np.ndarray:
    """(4, 4) rigid motion of a twist (omega, v) (Rodrigues' formula for the rotation)."""
    return exp_se3_batch(np.asarray(xi, dtype=np.float64)[None])[0]


def exp_se3_batch(xi: np.ndarray) -> np.ndarray:
    """(A, 4, 4) rigid motions of (A, 6) twists (omega, v), see :func:`exp_se3`."""
    w, v = xi[:, :3], xi[:, 3:]
    th = np.sqrt(np.einsum("ij,ij->i", w, w))
    K = np.zeros((xi.shape[0], 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = w[:, 2], -w[:, 1], w[:, 0]
    KK = K @ K
    small = th < 1e-12  # first order: R = I + K, V = I + K / 2
    t = np.where(small, 1.0, th)
    a = np.where(small, 1.0, np.sin(t) / t)[:, None, None]
    b = np.where(small, 0.0, (1.0 - np.cos(t)) / t**2)[:, None, None]
    c = np.where(small, 0.0, (t - np.sin(t)) / t**3)[:, None, None]
    bv = np.where(small[:, None, None], 0.5, b)
    eye = np.eye(3)
    T = np.zeros((xi.shape[0], 4, 4))
    T[:, :3, :3] = eye + a * K + b * KK
    T[:, :3, 3] = np.einsum("aij,aj->ai", eye + bv * K + c * KK, v)
    T[:, 3, 3] = 1.0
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


#: The joint step has converged when a step moves no view by more than this share of
#: the robust residual scale (the noise); the multi-view report quotes it.
CONVERGED_STEP = 1e-2

@dataclass(frozen=True)
class JointResult:
    T_world_view: tuple[np.ndarray, ...]
    converged: bool
    iterations: int
    scale_mm: float
    pairs: tuple[PairStats, ...]
    view_fitness: np.ndarray  # (n,) share of a view's probe points matched somewhere
    view_rmse_mm: np.ndarray  # (n,)
    # the Gauss-Newton system of the last step, for the per-view constraint
    # (:func:`.confidence.view_constraints`): twists (omega, v) about ``centre``, world frame
    information: np.ndarray | None = None  # (6n, 6n) sum w a a^T (reference rows included)
    info_weight: np.ndarray | None = None  # (n,) summed robust weights of each view's terms
    centre: np.ndarray | None = None  # (3,) world point the twists turn about
    view_centroid: np.ndarray | None = None  # (n, 3) world centroid of each view's samples
    view_radius: np.ndarray | None = None  # (n,) largest sample distance from it (mm)
    ref: int = 0
    last_step_mm: float = 0.0  # how far the last step moved any view (mm)
    # the targets' quadric patches (fitted where correspondences landed), for a later
    # pass on the same points (``patches=``)
    patches: tuple[Patches | None, ...] | None = field(default=None, repr=False, compare=False)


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
    signed: list[bool] | None = None,
    damping: float = 1e-9,
    objective: str = "symmetric",
    accelerate: bool = True,
    noise_mm: float | None = None,
    surface: str = "quadric",
    threads: int = 1,
    trees: list[cKDTree] | None = None,
    patches: Sequence[Patches | None] | None = None,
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
        signed: per view, whether its normals face its scanner; a pair of two such
            views matches only normals that agree in sign (:func:`.verify.normals_agree`:
            the back of one surface never pairs with the front of the other, e.g. the
            two sides of a hull's sharp bow), other pairs up to sign.
        noise_mm: floor of the robust scale, the data's own roughness (distance of a
            point from its neighbours' plane); default :func:`.quadric.roughness` of ``points``
            (the median over the views).
        surface: "quadric": residuals on each target point's local quadric patch
            (:mod:`.quadric`); "plane": on its tangent plane.
        threads: threads for the per-view set-up and the per-pair-direction matching
            (:func:`.parallel.thread_count`; the result does not depend on it: the
            terms are summed in the serial order).
        trees: per view a k-d tree of ``points`` to reuse (default: built here).
        patches: per view the quadric patches of ``points`` to reuse (an earlier pass's
            :attr:`JointResult.patches`; their fits are kept and extended here).
    """
    n = len(points)
    if not 0 <= ref < n:
        raise ParameterError("reference view out of range")
    rng = np.random.default_rng(seed)
    sgn = [False] * n if signed is None else [bool(x) for x in signed]
    if surface not in ("quadric", "plane"):
        raise ParameterError(f"unknown target surface {surface!r}")
    bnd = boundary if boundary is not None else [np.zeros(p.shape[0], bool) for p in points]

    def target(k: int) -> tuple[Target, float]:
        p, nr = points[k], normals[k]
        tr = cKDTree(p) if trees is None else trees[k]
        # the tangential reach of a target point: its spacing (median neighbour distance)
        tan = float(np.median(tr.query(p[:: max(1, p.shape[0] // 2000)], k=2)[0][:, 1]))
        rough = roughness(p, nr, tr) if noise_mm is None else 0.0
        pat = None if patches is None else patches[k]
        if surface != "quadric":
            pat = None
        elif pat is None:
            pat = fit_patches(p, nr, tr)
        return Target(p, nr, tr, bnd[k], tan, pat), rough

    made = list(map_ordered(target, range(n), threads))
    tgt = [t for t, _ in made]
    trees = [t.tree for t in tgt]
    floor = float(np.median([r for _, r in made])) if noise_mm is None else float(noise_mm)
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
    # the sources of each pair direction that can match at all: within 2 max_dist of the
    # target at the start (the poses move by far less during the refinement), so later
    # iterations query only the overlap
    dirs = [(s, t) for i, j in pairs for s, t in ((i, j), (j, i))]

    def reach(st: tuple[int, int]) -> np.ndarray:
        s, t = st
        D = invert_rigid(T[t]) @ T[s]
        d, _ = trees[t].query(subs[s] @ D[:3, :3].T + D[:3, 3], k=1,
                              distance_upper_bound=2.0 * max_d)
        return np.flatnonzero(np.isfinite(d))

    cand = dict(zip(dirs, map_ordered(reach, dirs, threads), strict=True))
    converged = False
    it = 0
    step = 0.0
    prev = None  # the last raw step, rotations scaled by the radius (acceleration test)
    # each free view's centroid (relative to the centre) and radius: how far a step moves it
    cen_k = np.array([T[k][:3, :3] @ subs[k].mean(0) + T[k][:3, 3] - centre for k in free])
    rad_k = np.array([float(np.linalg.norm(subs[k] - subs[k].mean(0), axis=1).max())
                      for k in free])
    wscale = np.tile(np.r_[radius, radius, radius, 1.0, 1.0, 1.0], len(free))
    H_last, W_last = None, None
    for it in range(1, iterations + 1):
        H = np.zeros((6 * n, 6 * n))
        g = np.zeros(6 * n)
        W = np.zeros(n)
        all_r = []
        src_w = [subs[k] @ T[k][:3, :3].T + T[k][:3, 3] for k in range(n)]
        nrm_w = [sub_n[k] @ T[k][:3, :3].T for k in range(n)]
        found = match_directions([(src_w[s][cand[s, t]], t) for s, t in dirs], tgt, T,
                                 max_d, threads)

        matches = [m for m in map_ordered(
            _compatible, [(s, t, cand[s, t], f, src_w[s], nrm_w[s], sgn[s] and sgn[t], centre)
                          for (s, t), f in zip(dirs, found, strict=True)], threads)
                   if m is not None]
        if it == 1 and matches:  # the first scale from the data too (Zhang 1994)
            r0 = np.concatenate([m[2] for m in matches])
            scale = max(1.4826 * float(np.median(np.abs(r0 - np.median(r0)))),
                        1e-3 * min_dist_mm, floor)
        blocks = map_ordered(partial(_blocks, scale=scale, kernel=kernel, objective=objective),
                             matches, threads)
        for (s, t, *_), (Hss, Htt, Hst, Hts, gs, gt, wsum, r) in zip(matches, blocks,
                                                                     strict=True):
            si, ti = slice(6 * s, 6 * s + 6), slice(6 * t, 6 * t + 6)
            H[si, si] += Hss
            H[ti, ti] += Htt
            H[si, ti] -= Hst
            H[ti, si] -= Hts
            g[si] += gs
            g[ti] -= gt
            W[s] += wsum
            W[t] += wsum
            all_r.append(r)
        if not all_r:
            break
        H_last, W_last = H, W
        r_all = np.concatenate(all_r)
        idx = np.concatenate([np.arange(6 * k, 6 * k + 6) for k in free])
        Hf = H[np.ix_(idx, idx)]
        dg = np.diag(Hf).copy()
        D = damping * np.maximum(dg, 1e-12 * max(float(dg.max()), 1e-300))
        try:
            xi = np.linalg.solve(Hf + np.diag(D), -g[idx])
        except np.linalg.LinAlgError:
            break
        # trust region: no view moves by more than half the correspondence distance in
        # one step (beyond it the step's correspondences say nothing; a nearly free
        # motion would otherwise jump by metres on a small gradient)
        # Besl & McKay (1992, section IV-C) acceleration: when two successive steps point
        # the same way and shrink geometrically (ratio rho), the remaining steps sum to
        # about xi / (1 - rho); take that at once (at most 10 x). Along nearly free
        # motions (a hull strake's slide, a propeller's screw) re-matching otherwise
        # creeps there over dozens of iterations.
        xw = xi * wscale
        if accelerate and prev is not None:
            cos = float(xw @ prev) / max(float(np.linalg.norm(xw) * np.linalg.norm(prev)), 1e-300)
            rho = float(np.linalg.norm(xw) / max(np.linalg.norm(prev), 1e-300))
            prev = xw
            if cos > 0.95 and rho < 0.97:
                xi = xi * min(1.0 / (1.0 - rho), 10.0)
                prev = None  # the next step starts a new sequence
        else:
            prev = xw
        xs = xi.reshape(-1, 6)
        moves = np.linalg.norm(xs[:, :3], axis=1) * rad_k + np.linalg.norm(
            xs[:, 3:] + np.cross(xs[:, :3], cen_k), axis=1)
        if moves.size and float(moves.max()) > 0.5 * max_d:
            xi = xi * (0.5 * max_d / float(moves.max()))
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
        scale = max(1.4826 * mad, 1e-3 * min_dist_mm, floor)
        max_d = max(min_dist_mm, min(max_d, 3.0 * 4.685 * scale))
        report_progress(progress, it / iterations, f"joint refinement step {it}, {step:.2e} mm")
        if step < CONVERGED_STEP * scale:  # the views move by a hundredth of the noise
            converged = True
            break
    stats, fit, rmse = pair_statistics(tgt, subs, sub_n, T, pairs, max_d,
                                       scale if inlier_mm is None else inlier_mm / 3.0, sgn,
                                       cand, threads)
    src = [s_k if s_k.shape[0] else points[k] for k, s_k in enumerate(subs)]
    cen_all = np.array([T[k][:3, :3] @ src[k].mean(0) + T[k][:3, 3] for k in range(n)])
    rad_all = np.array([max(float(np.linalg.norm(src[k] - src[k].mean(0), axis=1).max()), 1e-9)
                        for k in range(n)])
    return JointResult(tuple(T), converged, it, scale, stats, fit, rmse, H_last, W_last,
                       centre, cen_all, rad_all, ref, step, tuple(t.patches for t in tgt))


def _compatible(d: tuple):
    """One direction's matches (``joint_refine``) whose normals agree, or None (< 6):
    (s, t, residuals, target normals, source points, source normals, target points),
    world coordinates about ``centre``."""
    s, t, c, (ok, r, n_w, q_w), src_w, nrm_w, signed, centre = d
    n_s = nrm_w[c][ok]
    compat = normals_agree(n_s, n_w, signed)
    if compat.sum() < 6:
        return None
    return (s, t, r[compat], n_w[compat], src_w[c][ok][compat] - centre, n_s[compat],
            q_w[compat] - centre)


def _blocks(match: tuple, scale: float, kernel: str, objective: str):
    """One direction's terms of the Gauss-Newton system from its :func:`_compatible`
    matches: (H_ss, H_tt, H_st, H_ts, g_s, g_t, summed weight, residuals)."""
    _, _, r, n_w, p_w, n_s, q_w = match
    if objective == "symmetric":
        # Rusinkiewicz (2019): residual along the mean normal, both views move
        n_s = n_s * np.sign(dot_rows(n_s, n_w))[:, None]
        m = n_s + n_w
        m /= np.maximum(np.sqrt(dot_rows(m, m)), 1e-12)[:, None]
        dpq = p_w - q_w
        r = dot_rows(dpq, m)
        a = np.hstack([np.cross(p_w, m) + np.cross(n_s, dpq), m])
        b_t = np.hstack([np.cross(q_w, m) - np.cross(n_w, dpq), m])
    else:
        a = np.hstack([np.cross(p_w, n_w), n_w])
        b_t = a
    w = _weights(r, scale, kernel)
    aw = a * w[:, None]
    bw = b_t * w[:, None]
    return (aw.T @ a, bw.T @ b_t, aw.T @ b_t, bw.T @ a, aw.T @ r, bw.T @ r, float(w.sum()), r)
