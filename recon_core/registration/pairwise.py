"""One pair: hypotheses, ICP coarse-to-fine, verification, information matrix.

The pair step of the multi-view method (DESIGN.md section 2):

1. **Hypotheses**: ``T_init`` when the caller has one (pose hints), else the top-k
   RANSAC hypotheses and FGR of :mod:`.global_` on the coarse level.
2. **Verification**: every hypothesis is refined by point-to-plane ICP (Chen & Medioni
   1992; ours, damped) on the coarse level and scored by its *quality* (Tukey-weighted
   inlier share of the smaller cloud, normals within 60 degrees); the best few go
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
from .joint import joint_refine
from .svd_icp import icp_point_to_point
from .verify import evaluate, normals_agree

_reg = o3d.pipelines.registration


@dataclass(frozen=True, eq=False)
class Hypothesis:
    """One verified candidate ``T_a_b`` with its fine-level scores."""

    T_a_b: np.ndarray
    overlap: float
    fitness: float
    inlier_rmse_mm: float
    origin: str
    information: np.ndarray
    quality: float

    def to_dict(self) -> dict:
        return {
            "T_a_b": self.T_a_b.tolist(),
            "overlap": self.overlap,
            "fitness": self.fitness,
            "inlier_rmse_mm": self.inlier_rmse_mm,
            "origin": self.origin,
            "quality": self.quality,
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
    signed: bool = False,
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
                                  1e-3, tree, source_normals=nb, signed=signed)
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


def _polish(a: PreparedView, b: PreparedView, sc: tuple, noise: float) -> tuple:
    """Finest level: the symmetric, undamped two-view refinement of :mod:`.joint`.

    The damped one-sided ICP stops early along a nearly free direction (a hull pair
    slides); matching both ways with plain Gauss-Newton steps removes that bias.
    """
    v = max(a.voxels_mm[-1], b.voxels_mm[-1])
    sg = a.signed and b.signed
    jr = joint_refine([a.points[-1], b.points[-1]], [a.normals[-1], b.normals[-1]],
                      [np.eye(4), sc[4]], [(0, 1)], 0, 3.0 * v, 1.5 * v, 15, "tukey", 20000,
                      None, 0, [a.boundary, b.boundary], signed=[sg, sg],
                      trees=[a.tree(), b.tree()])
    T = jr.T_world_view[1]
    fit, ov, rmse, info, qual = evaluate(a.points[-1], a.normals[-1], b.points[-1],
                                         b.normals[-1], T, max(1.5 * v, 3.0 * noise), None, None,
                                         max(v / 4.0, 3.0 * noise), max(noise, v / 8.0), sg)
    return (qual, fit, rmse, info, T, sc[5], ov)


def _verify_level(a, b, lvl, hyps, noise, method, kernel) -> list:
    """ICP every hypothesis on pyramid level ``lvl`` and score it, best first."""
    v = max(a.voxels_mm[lvl], b.voxels_mm[lvl])
    pa, na, pb, nb = a.points[lvl], a.normals[lvl], b.points[lvl], b.normals[lvl]
    tree_a, tree_b = a.tree(lvl), b.tree(lvl)
    max_d = max(2.0 * v, 4.0 * noise)
    scale = max(noise, v / 4.0) if lvl > 0 else None
    cap = 800 if lvl == 0 else 3000  # ICP sources: the scores use every point
    stride = max(1, int(np.ceil(pb.shape[0] / cap)))
    pb_icp, nb_icp = pb[::stride], nb[::stride]
    sg = a.signed and b.signed
    iters = 12 if lvl else 8
    if method == "point_to_plane" and hyps:  # all hypotheses in one batched ICP
        refined = list(icp_point_to_plane(pa, na, pb_icp, np.array([T for T, _ in hyps]),
                                          max_d, iters, kernel, scale, 1e-3, tree_a,
                                          source_normals=nb_icp, signed=sg))
    else:
        refined = [icp_refine(pa, na, pb_icp, nb_icp, T, max_d, method, kernel, scale, iters,
                              tree_a, sg) for T, _ in hyps]
    scored = []
    for T2, (_, origin) in zip(refined, hyps, strict=True):
        fit, ov, rmse, info, qual = evaluate(pa, na, pb, nb, T2, max(1.5 * v, 3.0 * noise),
                                             tree_a, tree_b, max(v / 4.0, 3.0 * noise),
                                             max(noise, v / 8.0), sg)
        scored.append((qual, fit, rmse, info, T2, origin, ov))
    scored.sort(key=lambda s: -s[0])
    return scored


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


#: a pair whose best RANSAC hypothesis verifies below this quality on the coarse level
#: also gets the FGR and principal-axes hypotheses (FPFH is nearly uninformative on
#: smooth hulls: 2 % correct matches, against 6-37 % on the bunny's pairs)
QUALITY_TRIGGER = 0.3

#: fallback hypotheses (FGR and 48 principal-axes ones) left after the screening: the
#: screen ranks by inlier share, which a near-symmetric hull's twin wins (it overlaps
#: more); on the 5-view Wigley hull with a fuller bow (``asymmetry`` 0.2) the right
#: side-keel matches ranked 6th-9th and were lost with 5
FALLBACK_SCREEN = 10


def _hypotheses(a: PreparedView, b: PreparedView, n_samples: int, top_k: int,
                seed: int) -> list[tuple[np.ndarray, str]]:
    v = a.voxels_mm[0]
    corr, mutual = feature_correspondences(a.fpfh, b.fpfh)
    found = ransac_hypotheses(
        a.points[0], b.points[0], corr, 1.5 * v, n_samples, top_k, mutual=mutual, seed=seed,
        normals=(a.normals[0], b.normals[0]) if a.signed and b.signed else None,
    )
    return [(T, "ransac") for T, _ in found]


def _fallback_hypotheses(a: PreparedView, b: PreparedView, use_fgr: bool,
                         use_pca: bool, seed: int = 0) -> list[tuple[np.ndarray, str]]:
    v = a.voxels_mm[0]
    hyps = []
    if use_fgr:
        T = fgr_hypothesis(
            a.points[0], a.normals[0], a.fpfh, b.points[0], b.normals[0], b.fpfh, 3.0 * v, seed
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
    stride = max(1, int(np.ceil(pb.shape[0] / 400)))
    sub, sub_n = pb[::stride], b.normals[0][::stride]
    sg = a.signed and b.signed
    if not hyps:
        return []
    T2 = icp_point_to_plane(a.points[0], a.normals[0], sub, np.array([T for T, _ in hyps]),
                            2.0 * v, 5, "tukey", v / 4.0, 1e-3, tree_a, source_normals=sub_n,
                            signed=sg)
    Rt = np.swapaxes(T2[:, :3, :3], 1, 2)
    d, idx = tree_a.query((np.matmul(sub[None], Rt) + T2[:, None, :3, 3]).reshape(-1, 3), k=1,
                          distance_upper_bound=v)
    ok = np.isfinite(d)
    idx = np.where(ok, idx, 0)
    ok &= normals_agree(np.matmul(sub_n[None], Rt).reshape(-1, 3), a.normals[0][idx], sg)
    share = ok.reshape(len(hyps), -1).mean(axis=1)
    scored = [(float(share[k]), T2[k], origin) for k, (_, origin) in enumerate(hyps)]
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
    screen: int = 5,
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
        use_fgr, use_pca: add the FGR and the principal-axes hypotheses when the best
            RANSAC hypothesis verifies poorly (see ``QUALITY_TRIGGER``).
        screen: hypotheses left after the short-ICP screening (all if fewer).
        min_overlap: below this verified overlap the pair does not converge.
    """
    if a.n_levels != b.n_levels:
        raise ParameterError("prepared views have different pyramid depths")
    last = a.n_levels - 1 if finest_level is None else int(finest_level)
    if not 0 <= last < a.n_levels:
        raise ParameterError(f"finest_level must be in [0, {a.n_levels - 1}]")
    noise = max(a.noise_mm, b.noise_mm)
    tree0 = a.tree(0)
    if T_init is not None:
        hyps = [(np.asarray(T_init, dtype=np.float64), "init")]
    else:
        hyps = _hypotheses(a, b, n_samples, top_k, seed)
    n_tried = len(hyps)
    if len(hyps) > screen:
        hyps = _screen(a, b, hyps, tree0, screen)
    scored = _verify_level(a, b, 0, hyps, noise, method, kernel)
    if T_init is None and (not scored or scored[0][0] < QUALITY_TRIGGER):
        # FPFH found nothing convincing (smooth hull, symmetric part): add FGR and the
        # principal-axes hypotheses, screen and verify them too
        extra = _fallback_hypotheses(a, b, use_fgr, use_pca, seed)
        n_tried += len(extra)
        n_fb = max(screen, FALLBACK_SCREEN)
        extra = _screen(a, b, extra, tree0, n_fb) if len(extra) > n_fb else extra
        scored = sorted(scored + _verify_level(a, b, 0, extra, noise, method, kernel),
                        key=lambda s: -s[0])
    if not scored:
        return PairResult(i, j, np.eye(4), False, 0.0, float("inf"), 0.0, np.zeros((6, 6)),
                          n_tried, (), 0, "no hypotheses")
    scored = _dedup(scored, b.points[-1], max(a.voxels_mm[0], b.voxels_mm[0]))
    for lvl in range(1, last + 1):
        hyps = [(sc[4], sc[5]) for sc in scored[:keep]]
        scored = _dedup(_verify_level(a, b, lvl, hyps, noise, method, kernel),
                        b.points[-1], max(a.voxels_mm[lvl], b.voxels_mm[lvl]))
    if last == a.n_levels - 1 and method == "point_to_plane":
        scored = [_polish(a, b, sc, noise) for sc in scored[:keep]]
        scored.sort(key=lambda s: -s[0])
    _, fit, rmse, info, T, _, ov = scored[0]
    alts = tuple(Hypothesis(s[4], s[6], s[1], s[2], s[5], s[3], s[0]) for s in scored[:keep])
    ok = ov >= min_overlap
    return PairResult(i, j, T, ok, fit, rmse, ov, info, n_tried, alts, last,
                      "" if ok else f"verified overlap {ov:.3f} < {min_overlap}")
