"""Global (initial-pose-free) hypotheses for one pair: FPFH + RANSAC (top-k) and FGR.

The paper registers by ICP from a manual initial pose; we replace the manual step by
feature matching (DESIGN.md section 2):

* **RANSAC on FPFH correspondences** (Rusu, Blodow & Beetz 2009, "Fast Point Feature
  Histograms for 3D registration", section V; the sample-consensus scheme of Fischler &
  Bolles 1981). Ours differs from Open3D's ``registration_ransac_based_on_feature_matching``
  in two ways: it is vectorised (a batch of triplets is screened by the edge-length test,
  solved by a batched Besl-McKay SVD and scored against all correspondences at once), and
  it returns the **top-k distinct hypotheses**, not just the best one. Near-symmetric
  objects (a hull's 180 degree twin, a propeller's blades) make the best-scoring sample
  wrong often enough that the choice must be left to the ICP verification of
  :mod:`.pairwise` and to the cycle checks of :mod:`.graph`.
* **Fast Global Registration** (Zhou, Park & Koltun 2016) through Open3D, one more
  hypothesis.

Convention: hypotheses are ``T_a_b`` (4, 4), mapping the source ``b`` into the target ``a``.
"""

from __future__ import annotations

import math
import threading

import numpy as np
import open3d as o3d
from scipy.spatial import cKDTree

from ..errors import ParameterError, RegistrationError
from ..types import dot_rows
from .svd_icp import best_fit_transform, best_fit_transform_batch

#: serialises the calls that seed and then draw from Open3D's global random engine
_OPEN3D_RNG = threading.Lock()


def feature_correspondences(
    fpfh_a: np.ndarray, fpfh_b: np.ndarray, k: int = 2
) -> tuple[np.ndarray, np.ndarray]:
    """Candidate correspondences (M, 2) int (index in a, index in b) and a mutual flag (M,).

    Each b point is paired with its k nearest a points in FPFH space and each a point
    with its nearest b point; pairs found in both directions are flagged mutual.
    """
    fa = np.asarray(fpfh_a, dtype=np.float64)
    fb = np.asarray(fpfh_b, dtype=np.float64)
    _, ia = cKDTree(fa).query(fb, k=k)
    ia = ia.reshape(fb.shape[0], -1)
    _, ib = cKDTree(fb).query(fa, k=1)
    c1 = np.column_stack([ia.ravel(), np.repeat(np.arange(fb.shape[0]), ia.shape[1])])
    c2 = np.column_stack([np.arange(fa.shape[0]), ib])
    allc = np.vstack([c1, c2])
    key = allc[:, 0] * (fb.shape[0] + 1) + allc[:, 1]
    uniq, first, counts = np.unique(key, return_index=True, return_counts=True)
    return allc[first], counts > 1


def _rotation_angle(R: np.ndarray) -> np.ndarray:
    tr = np.trace(R, axis1=-2, axis2=-1)
    return np.arccos(np.clip((tr - 1.0) / 2.0, -1.0, 1.0))


def samples_needed(inlier_share: float, confidence: float = 0.999) -> float:
    """Triplets to draw so that one is all-inlier with ``confidence`` (Fischler & Bolles
    1981): ``log(1 - confidence) / log(1 - w**3)``, ``inf`` when ``w**3`` underflows.

    Computed with :func:`math.log1p` on Python floats: ``1 - w**3`` rounds to 1 for
    ``w < 1e-5`` and ``log(1) = 0`` would divide by zero (CI saw that warning).
    """
    w = min(max(float(inlier_share), 0.0), 1.0)
    p = w**3
    if not p > 0.0:
        return math.inf
    if p >= 1.0:
        return 1.0
    return math.log(1.0 - confidence) / math.log1p(-p)


def ransac_hypotheses(
    pa: np.ndarray,
    pb: np.ndarray,
    corr: np.ndarray,
    inlier_mm: float,
    n_samples: int = 20000,
    top_k: int = 6,
    distinct_mm: float | None = None,
    mutual: np.ndarray | None = None,
    edge_ratio: float = 0.9,
    seed: int = 0,
    normals: tuple[np.ndarray, np.ndarray] | None = None,
) -> list[tuple[np.ndarray, int]]:
    """Top-k distinct RANSAC hypotheses ``(T_a_b, inlier count)``, best first.

    Args:
        pa, pb: (Na, 3), (Nb, 3) coarse points of the target a and the source b.
        corr: (M, 2) int correspondences (index in a, index in b).
        inlier_mm: a correspondence is an inlier when |T pb - pa| < inlier_mm.
        n_samples: triplets drawn (in batches).
        top_k: hypotheses returned.
        distinct_mm: two hypotheses are the same when they move the source's points by
            less than this (default: 10 * inlier_mm).
        mutual: (M,) bool; half of the triplets are drawn from mutual matches.
        edge_ratio: Open3D's edge-length test: each triplet edge in b within this
            ratio of its edge in a.
        normals: (na (Na, 3), nb (Nb, 3)) normals facing each view's scanner: an
            inlier's normals must then also agree in sign (within 60 degrees), so that
            a triplet laying one surface's back against the other's front scores
            nothing (:func:`.verify.normals_agree`).

    Each hypothesis is re-estimated from all of its inliers (the local optimisation
    of LO-RANSAC, Chum et al. 2003) before the distinctness test.
    """
    if corr.shape[0] < 3:
        return []
    if inlier_mm <= 0:
        raise ParameterError("inlier_mm must be > 0")
    rng = np.random.default_rng(seed)
    A = pa[corr[:, 0]]
    B = pb[corr[:, 1]]
    NA = NB = None
    if normals is not None:
        NA, NB = normals[0][corr[:, 0]], normals[1][corr[:, 1]]
    M = corr.shape[0]
    mut_idx = np.flatnonzero(mutual) if mutual is not None else np.empty(0, int)
    diam = float(np.linalg.norm(pb.max(0) - pb.min(0)))
    min_edge = max(3.0 * inlier_mm, 0.02 * diam)
    # screen on a fixed random subset of the correspondences; re-score the best on all
    sub = rng.choice(M, size=min(M, 1500), replace=False)
    A_s, B_s = A[sub], B[sub]
    NA_s, NB_s = (NA[sub], NB[sub]) if NA is not None else (None, None)
    keep_R, keep_t, keep_s = [], [], []
    batch = 5000
    for start in range(0, n_samples, batch):
        nb = min(batch, n_samples - start)
        if mut_idx.size >= 3 and start % (2 * batch) == 0:
            s = mut_idx[rng.integers(0, mut_idx.size, size=(nb, 3))]
        else:
            s = rng.integers(0, M, size=(nb, 3))
        a3, b3 = A[s], B[s]
        da, db = a3 - np.roll(a3, 1, axis=1), b3 - np.roll(b3, 1, axis=1)
        ea, eb = np.sqrt(dot_rows(da, da)), np.sqrt(dot_rows(db, db))
        ok = np.all(
            (eb >= edge_ratio * ea) & (ea >= edge_ratio * eb) & (ea > min_edge), axis=1
        )
        if not ok.any():
            continue
        ok = np.flatnonzero(ok)[:1500]
        R, t = best_fit_transform_batch(b3[ok], a3[ok])
        for c0 in range(0, R.shape[0], 256):
            Rc, tc = R[c0 : c0 + 256], t[c0 : c0 + 256]
            moved = np.matmul(B_s[None], np.swapaxes(Rc, 1, 2)) + tc[:, None, :]
            dm = moved - A_s
            hit = dot_rows(dm, dm) < inlier_mm**2
            if NA_s is not None:
                hit &= dot_rows(np.matmul(NB_s[None], np.swapaxes(Rc, 1, 2)), NA_s) > 0.5
            score = np.sum(hit, axis=1)
            keep_R.append(Rc)
            keep_t.append(tc)
            keep_s.append(score)
        # adaptive stop (Fischler & Bolles): enough samples for 99.9 % confidence
        # (no inlier at all after a batch: a hopeless pair, stop; this is what the old
        # log(1 - 1e-18) = 0 division did, by accident)
        w = float(max(x.max() for x in keep_s)) / A_s.shape[0]
        if w == 0.0 or start + nb >= samples_needed(w):
            break
    if not keep_s:
        return []
    R = np.concatenate(keep_R)
    t = np.concatenate(keep_t)
    score = np.concatenate(keep_s)
    order = np.argsort(-score, kind="stable")
    order = order[score[order] >= 3]
    radius = float(np.linalg.norm(pb - pb.mean(0), axis=1).max())
    distinct = 10.0 * inlier_mm if distinct_mm is None else distinct_mm
    c_b = pb.mean(0)
    # non-maximum suppression on the raw samples (vectorised), then LO on the survivors
    Ro, moved_c = R[order], np.einsum("sij,j->si", R[order], c_b) + t[order]
    alive = np.ones(order.size, dtype=bool)
    picked: list[int] = []
    while alive.any() and len(picked) < top_k:
        n = int(np.argmax(alive))  # best remaining (order is sorted by score)
        picked.append(int(order[n]))
        dR = np.einsum("sji,jk->sik", Ro, Ro[n])
        far = _rotation_angle(dR) * radius + np.linalg.norm(moved_c - moved_c[n], axis=1)
        alive &= far >= distinct
    out: list[tuple[np.ndarray, int]] = []
    def inliers(T: np.ndarray) -> np.ndarray:
        d = B @ T[:3, :3].T + T[:3, 3] - A
        inl = dot_rows(d, d) < inlier_mm**2
        if NA is not None:
            inl &= dot_rows(NB @ T[:3, :3].T, NA) > 0.5
        return inl

    for i in picked:
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R[i], t[i]
        for _ in range(2):
            inl = inliers(T)
            if inl.sum() < 3:
                break
            try:
                T = best_fit_transform(B[inl], A[inl])
            except RegistrationError:  # inliers on a line: keep the sampled estimate
                break
        out.append((T, int(inliers(T).sum())))
    out.sort(key=lambda h: -h[1])
    return out


def fgr_hypothesis(
    pa: np.ndarray,
    na: np.ndarray,
    fa: np.ndarray,
    pb: np.ndarray,
    nb: np.ndarray,
    fb: np.ndarray,
    max_corr_mm: float,
    seed: int = 0,
) -> np.ndarray | None:
    """Fast Global Registration (Zhou et al. 2016, Open3D) ``T_a_b``, or None if it fails.

    Open3D's FGR draws its tuple test from Open3D's *global* random engine, which is
    seeded from ``std::random_device`` at start-up: unseeded, two processes (or two
    calls) give different hypotheses (measured: 50-560 mm apart on the simulated
    propeller pairs), and a pair that keeps the FGR hypothesis then differs from run to
    run. We seed the engine with ``seed`` right before the call, under a lock so that
    threads of one process do not draw from it in between.
    """

    def cloud(p: np.ndarray, n: np.ndarray) -> o3d.geometry.PointCloud:
        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p))
        pc.normals = o3d.utility.Vector3dVector(n)
        return pc

    def feat(f: np.ndarray) -> o3d.pipelines.registration.Feature:
        ft = o3d.pipelines.registration.Feature()
        ft.data = np.ascontiguousarray(f.T)
        return ft

    opt = o3d.pipelines.registration.FastGlobalRegistrationOption(
        maximum_correspondence_distance=max_corr_mm, iteration_number=64
    )
    with _OPEN3D_RNG:
        o3d.utility.random.seed(int(seed) % (1 << 31))
        res = o3d.pipelines.registration.registration_fgr_based_on_feature_matching(
            cloud(pb, nb), cloud(pa, na), feat(fb), feat(fa), opt
        )
    T = np.asarray(res.transformation).copy()
    if not np.all(np.isfinite(T)) or abs(np.linalg.det(T[:3, :3]) - 1.0) > 1e-6:
        return None
    return T


def pca_hypotheses(pa: np.ndarray, pb: np.ndarray, n_roll: int = 12) -> list[np.ndarray]:
    """Principal-axes hypotheses ``T_a_b`` for surfaces without distinctive features.

    FPFH describes local curvature; on a smooth hull it is nearly the same everywhere
    (2 % correct matches on the simulated Wigley hull, against 6-37 % on the bunny) and
    RANSAC then returns twins. The principal axes of the two views' points (eigenvectors
    of their covariance) are a global, feature-free cue: for each choice of the primary
    axis (largest or smallest variance) and its sign, the rotation that aligns b's axis
    with a's, followed by ``n_roll`` turns about it, with the centroids matched
    (2 x 2 x n_roll hypotheses). Coarse ICP of :mod:`.pairwise` takes the hypotheses
    that land within its basin the rest of the way; the others are dropped by the
    verification.
    """
    def frame(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        m = p.mean(axis=0)
        _, v = np.linalg.eigh(np.cov((p - m).T))
        return m, v  # columns by ascending variance

    ma, va = frame(pa)
    mb, vb = frame(pb)
    out = []
    for ax in (2, 0):
        ua = va[:, ax]
        for sign in (1.0, -1.0):
            ub = sign * vb[:, ax]
            R0 = _align(ub, ua)
            for k in range(n_roll):
                R = _axis_angle(ua, 2.0 * np.pi * k / n_roll) @ R0
                T = np.eye(4)
                T[:3, :3] = R
                T[:3, 3] = ma - R @ mb
                out.append(T)
    return out


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    a = axis / np.linalg.norm(axis)
    K = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * K @ K


def _align(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector u onto unit vector v."""
    c = float(np.clip(u @ v, -1.0, 1.0))
    w = np.cross(u, v)
    s = float(np.linalg.norm(w))
    if s < 1e-12:
        if c > 0:
            return np.eye(3)
        perp = np.cross(u, [1.0, 0.0, 0.0])
        if np.linalg.norm(perp) < 1e-6:
            perp = np.cross(u, [0.0, 1.0, 0.0])
        return _axis_angle(perp, np.pi)
    return _axis_angle(w / s, float(np.arctan2(s, c)))
