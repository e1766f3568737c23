"""One pair: hypotheses, ICP coarse-to-fine, verification, information matrix.

The pair step of the multi-view method (DESIGN.md section 2):

1. **Hypotheses**: ``T_init`` when the caller has one (pose hints), else the top-k
   RANSAC hypotheses and FGR of :mod:`.global_` on the coarse level.
2. **Verification**: every hypothesis is refined by point-to-plane ICP (Chen & Medioni
   1992; Open3D ``registration_icp``) on the coarse level and scored by its *overlap*
   (inlier fraction of the smaller cloud, normals within 60 degrees); the best few go
   down the voxel pyramid, where ICP uses a robust kernel (Tukey by default,
   Zhang 1994 / Huber) whose scale comes from the measured noise level.
3. **Result**: the hypothesis with the largest fine overlap, its fitness
   (Open3D's: inlier fraction of the source b), inlier RMSE (point-to-plane), and
   the 6x6 point-to-plane normal matrix ``sum a a^T``, ``a = [q x n, n]`` over the
   inlier target points q (in a's frame, Open3D's pose-graph convention) as the
   information matrix. Verified alternatives are kept: :mod:`.graph` may pick one of
   them when the best contradicts the cycles of the view graph.

Point-to-point (the paper's Besl-McKay form, :mod:`.svd_icp`) and generalized ICP
(Segal, Haehnel & Thrun 2009) are available through ``method``; point-to-plane is the
default because point-to-point barely moves along smooth hulls (DESIGN.md section 6).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d
from scipy.spatial import cKDTree

from ..errors import ParameterError
from .features import PreparedView
from .global_ import (
    feature_correspondences,
    fgr_hypothesis,
    pca_hypotheses,
    ransac_hypotheses,
)
from .icp import icp_point_to_plane
from .svd_icp import icp_point_to_point

_reg = o3d.pipelines.registration
COS_NORMAL = 0.5  # normals within 60 degrees (unsigned: orientation may differ per view)


@dataclass(frozen=True, eq=False)
class Hypothesis:
    """One verified candidate ``T_a_b`` with its fine-level scores."""

    T_a_b: np.ndarray
    overlap: float
    fitness: float
    inlier_rmse_mm: float
    origin: str
    information: np.ndarray

    def to_dict(self) -> dict:
        return {
            "T_a_b": self.T_a_b.tolist(),
            "overlap": self.overlap,
            "fitness": self.fitness,
            "inlier_rmse_mm": self.inlier_rmse_mm,
            "origin": self.origin,
        }


@dataclass(frozen=True, eq=False)
class PairResult:
    """Registration of view b into view a.

    Attributes:
        i, j: the indices of a and b in the caller's list (-1 when not given).
        T_a_b: (4, 4) float64, maps b's points into a's frame.
        converged: a hypothesis passed verification (overlap >= min_overlap).
        fitness: fraction of b's finest-level points with an inlier in a.
        inlier_rmse_mm: RMS point-to-plane distance of the inliers.
        overlap: inlier fraction of the smaller of the two clouds.
        information: (6, 6) point-to-plane normal matrix (Open3D pose-graph convention).
        hypotheses_tried: hypotheses generated (RANSAC + FGR + init).
        alternatives: verified hypotheses, best first (the first is the result).
        level: the pyramid level the scores were measured on.
        reason: why it did not converge ("" when it did).
    """

    i: int
    j: int
    T_a_b: np.ndarray
    converged: bool
    fitness: float
    inlier_rmse_mm: float
    overlap: float
    information: np.ndarray
    hypotheses_tried: int
    alternatives: tuple[Hypothesis, ...]
    level: int
    reason: str = ""

    def to_dict(self) -> dict:
        return {
            "i": self.i,
            "j": self.j,
            "T_a_b": self.T_a_b.tolist(),
            "converged": self.converged,
            "fitness": self.fitness,
            "inlier_rmse_mm": self.inlier_rmse_mm,
            "overlap": self.overlap,
            "information": self.information.tolist(),
            "hypotheses_tried": self.hypotheses_tried,
            "alternatives": [h.to_dict() for h in self.alternatives],
            "level": self.level,
            "reason": self.reason,
        }


def _cloud(p: np.ndarray, n: np.ndarray | None = None) -> o3d.geometry.PointCloud:
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p))
    if n is not None:
        pc.normals = o3d.utility.Vector3dVector(n)
    return pc


def _kernel(kind: str, scale_mm: float):
    if kind == "tukey":
        return _reg.TukeyLoss(k=4.685 * scale_mm)
    if kind == "huber":
        return _reg.HuberLoss(k=1.345 * scale_mm)
    if kind == "none":
        return _reg.L2Loss()
    raise ParameterError(f"unknown robust kernel {kind!r}")


def icp_refine(
    pa: np.ndarray,
    na: np.ndarray,
    pb: np.ndarray,
    nb: np.ndarray | None,
    T_a_b: np.ndarray,
    max_dist_mm: float,
    method: str = "point_to_plane",
    kernel: str = "tukey",
    scale_mm: float | None = None,
    max_iter: int = 30,
    tree: cKDTree | None = None,
) -> np.ndarray:
    """One ICP run of b onto a from ``T_a_b``; returns the refined ``T_a_b``.

    ``method``: "point_to_plane" (ours, damped and robust, :mod:`.icp`),
    "open3d_point_to_plane" (Open3D with a robust kernel), "generalized" (Open3D GICP),
    "point_to_point" (ours, the paper's :func:`.svd_icp.icp_point_to_point`).
    """
    if method == "point_to_point":
        return icp_point_to_point(pb, pa, T_a_b, max_dist_mm, max_iter, 1e-7).T_target_source
    if method == "point_to_plane":
        return icp_point_to_plane(pa, na, pb, T_a_b, max_dist_mm, max_iter, kernel, scale_mm,
                                  1e-3, tree)
    crit = _reg.ICPConvergenceCriteria(1e-7, 1e-7, max_iter)
    if method == "open3d_point_to_plane":
        est = _reg.TransformationEstimationPointToPlane(
            _kernel(kernel, scale_mm if scale_mm else max_dist_mm / 3.0)
        )
        res = _reg.registration_icp(_cloud(pb), _cloud(pa, na), max_dist_mm, T_a_b, est, crit)
    elif method == "generalized":
        est = _reg.TransformationEstimationForGeneralizedICP()
        res = _reg.registration_generalized_icp(
            _cloud(pb, nb), _cloud(pa, na), max_dist_mm, T_a_b, est, crit
        )
    else:
        raise ParameterError(f"unknown ICP method {method!r}")
    return np.asarray(res.transformation).copy()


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
) -> tuple[float, float, float, np.ndarray]:
    """(fitness_b, overlap, point-to-plane RMSE, information (6, 6)) of an alignment.

    Inliers: nearest neighbour within ``dist_mm``, normals within 60 degrees and
    point-to-plane distance below ``plane_mm`` (default ``dist_mm``), searched both
    ways (b in a, a in b); overlap is the larger of the two inlier fractions (the
    share of the smaller view that lies on the other).
    """
    plane = dist_mm if plane_mm is None else plane_mm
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
    overlap = max(fit_b, float(ok2.mean()))
    return fit_b, overlap, rmse, info


def _dedup(scored: list, pts: np.ndarray, tol_mm: float) -> list:
    """Drop refined hypotheses that moved onto an earlier (better) one."""
    probe = pts[:: max(1, pts.shape[0] // 200)]
    out: list = []
    for s in scored:
        moved = probe @ s[4][:3, :3].T + s[4][:3, 3]
        if all(
            np.max(np.linalg.norm(moved - (probe @ o[4][:3, :3].T + o[4][:3, 3]), axis=1)) > tol_mm
            for o in out
        ):
            out.append(s)
    return out


def _hypotheses(a: PreparedView, b: PreparedView, n_samples: int, top_k: int, use_fgr: bool,
                use_pca: bool, seed: int) -> list[tuple[np.ndarray, str]]:
    v = a.voxels_mm[0]
    corr, mutual = feature_correspondences(a.fpfh, b.fpfh)
    hyps = [
        (T, "ransac")
        for T, _ in ransac_hypotheses(
            a.points[0], b.points[0], corr, 1.5 * v, n_samples, top_k, mutual=mutual, seed=seed
        )
    ]
    if use_fgr:
        T = fgr_hypothesis(
            a.points[0], a.normals[0], a.fpfh, b.points[0], b.normals[0], b.fpfh, 3.0 * v
        )
        if T is not None:
            hyps.append((T, "fgr"))
    if use_pca:
        hyps += [(T, "pca") for T in pca_hypotheses(a.points[0], b.points[0])]
    return hyps


def _screen(a: PreparedView, b: PreparedView, hyps, tree_a: cKDTree, n_best: int):
    """Short ICP on a thinned source for every hypothesis; the n_best by inlier share."""
    v = max(a.voxels_mm[0], b.voxels_mm[0])
    pb = b.points[0]
    sub = pb[:: max(1, int(np.ceil(pb.shape[0] / 600)))]
    scored = []
    for T, origin in hyps:
        T2 = icp_point_to_plane(a.points[0], a.normals[0], sub, T, 2.0 * v, 6, "tukey", None,
                                1e-3, tree_a)
        d, _ = tree_a.query(sub @ T2[:3, :3].T + T2[:3, 3], k=1, distance_upper_bound=v)
        scored.append((float(np.isfinite(d).mean()), T2, origin))
    scored.sort(key=lambda s: -s[0])
    return [(T, o) for _, T, o in scored[:n_best]]


def register_pair(
    a: PreparedView,
    b: PreparedView,
    T_init: np.ndarray | None = None,
    *,
    i: int = -1,
    j: int = -1,
    method: str = "point_to_plane",
    kernel: str = "tukey",
    finest_level: int | None = None,
    n_samples: int = 20000,
    top_k: int = 6,
    use_fgr: bool = True,
    use_pca: bool = True,
    screen: int = 8,
    keep: int = 2,
    min_overlap: float = 0.1,
    seed: int = 0,
) -> PairResult:
    """Register view b into view a (coarse to fine), see the module docstring.

    Args:
        a, b: prepared views with the same number of pyramid levels.
        T_init: (4, 4) initial ``T_a_b`` (from pose hints); skips global matching.
        finest_level: the last pyramid level used (default: the finest). The
            multi-view solver stops pairs at the middle level and refines jointly.
        top_k: RANSAC hypotheses kept; keep: hypotheses carried below the coarse level.
        use_fgr, use_pca: add the FGR and the principal-axes hypotheses.
        screen: hypotheses left after the short-ICP screening (all if fewer).
        min_overlap: below this verified overlap the pair does not converge.
    """
    if a.n_levels != b.n_levels:
        raise ParameterError("prepared views have different pyramid depths")
    last = a.n_levels - 1 if finest_level is None else int(finest_level)
    if not 0 <= last < a.n_levels:
        raise ParameterError(f"finest_level must be in [0, {a.n_levels - 1}]")
    if T_init is not None:
        hyps = [(np.asarray(T_init, dtype=np.float64), "init")]
    else:
        hyps = _hypotheses(a, b, n_samples, top_k, use_fgr, use_pca, seed)
    n_tried = len(hyps)
    if len(hyps) > screen:
        hyps = _screen(a, b, hyps, cKDTree(a.points[0]), screen)
    if not hyps:
        return PairResult(i, j, np.eye(4), False, 0.0, float("inf"), 0.0, np.zeros((6, 6)),
                          0, (), 0, "no feature hypotheses")
    noise = max(a.noise_mm, b.noise_mm)
    scored = []
    for lvl in range(last + 1):
        v = max(a.voxels_mm[lvl], b.voxels_mm[lvl])
        pa, na, pb, nb = a.points[lvl], a.normals[lvl], b.points[lvl], b.normals[lvl]
        tree_a, tree_b = cKDTree(pa), cKDTree(pb)
        max_d = max(2.0 * v, 4.0 * noise)
        scale = max(noise, v / 4.0) if lvl > 0 else None
        pb_icp = pb if lvl or pb.shape[0] <= 1200 else pb[:: int(np.ceil(pb.shape[0] / 1200))]
        scored = []
        for T, origin in hyps:
            T2 = icp_refine(pa, na, pb_icp, None, T, max_d, method,
                            kernel, scale, 30 if lvl else 15, tree_a)
            fit, ov, rmse, info = evaluate(pa, na, pb, nb, T2, max(1.5 * v, 3.0 * noise),
                                           tree_a, tree_b, max(v / 4.0, 3.0 * noise))
            scored.append((ov, fit, rmse, info, T2, origin))
        scored.sort(key=lambda s: -s[0])
        scored = _dedup(scored, b.points[-1], v)
        hyps = [(s[4], s[5]) for s in scored[:keep]]
    ov, fit, rmse, info, T, _ = scored[0]
    alts = tuple(Hypothesis(s[4], s[0], s[1], s[2], s[5], s[3]) for s in scored[:keep])
    ok = ov >= min_overlap
    return PairResult(i, j, T, ok, fit, rmse, ov, info, n_tried, alts, last,
                      "" if ok else f"verified overlap {ov:.3f} < {min_overlap}")
