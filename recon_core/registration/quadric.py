"""Local quadric patches of a point cloud: point-to-surface residuals for :mod:`.joint`.

The point-to-plane residual n_q . (p - q) of a correspondence (p, q) measures p against
the tangent plane of its nearest target point q. On a point set thinned to a voxel grid
the tangential offset t = p - q (up to about half the spacing) enters it twice: through
the surface's curvature (kappa |t|^2 / 2) and through the normal's error (t . dn). Along
a nearly free motion (a hull strake's slide) the true signal n . delta is smaller than
either: 1e-3 of the motion on the simulated hull's keel strips, against 5e-3 rad normal
noise at 0.5 mm range noise, which made the Gauss-Newton information along the slide
8 times too large and pulled the joint step millimetres off the truth.

Here each target point carries a least-squares quadric height field over its k nearest
neighbours, in a frame (e1, e2, n) at the point (Hoppe et al. 1992 use the plane; the
second-order fit is the osculating jet of Cazals & Pouget 2005, "Estimating differential
quantities using polynomial fitting of osculating jets"):

    w = a u^2 + b u v + c v^2 + d u + e v + f.

A source point p in that frame, (u, v, w), has the residual r = (w - h(u, v)) / |g|,
g = (-h_u, -h_v, 1), its first-order distance to the patch, and the patch normal
E g / |g| at its foot: no curvature term, the normal's tilt absorbed by (d, e), and
the residual continuous as the nearest point changes (neighbouring patches agree).

:func:`roughness` is the scale floor of the joint step (the data's own noise level).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..types import dot_rows


class Patches:
    """Quadric patches of a cloud's points, fitted on first use (only the points some
    correspondence lands on): frame rows (e1, e2, n) (N, 3, 3), coefficients (N, 6)."""

    def __init__(self, points: np.ndarray, normals: np.ndarray, tree: cKDTree | None = None,
                 k: int = 16) -> None:
        self.points = points
        self.tree = tree if tree is not None else cKDTree(points)
        self.k = int(min(k, points.shape[0]))
        self.frame = _frames(normals)
        self.coef = np.zeros((points.shape[0], 6))
        self.done = np.zeros(points.shape[0], dtype=bool)

    def ensure(self, idx: np.ndarray) -> None:
        """Fit the patches of the points ``idx`` not fitted yet."""
        self.fit(self.claim(idx))

    def claim(self, idx: np.ndarray) -> np.ndarray:
        """The points of ``idx`` not fitted yet (sorted, unique), marked as fitted: the
        next batch, to :meth:`fit` (the batch changes a fit in the last bits, so a
        threaded caller claims in its serial order, then fits the batches in any)."""
        todo = np.unique(idx[~self.done[idx]])
        self.done[todo] = True
        return todo

    def fit(self, todo: np.ndarray) -> None:
        """Fit the patches of one batch of points (from :meth:`claim`)."""
        if todo.size:
            self.coef[todo] = _fit(self.points, self.tree, self.frame, todo, self.k)


def _frames(normals: np.ndarray) -> np.ndarray:
    n = normals / np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    # a helper axis least aligned with n, then Gram-Schmidt
    h = np.zeros_like(n)
    h[np.arange(n.shape[0]), np.argmin(np.abs(n), axis=1)] = 1.0
    e1 = h - np.sum(h * n, axis=1)[:, None] * n
    e1 /= np.linalg.norm(e1, axis=1)[:, None]
    e2 = np.cross(n, e1)
    return np.stack([e1, e2, n], axis=1)


def _fit(points: np.ndarray, tree: cKDTree, frame: np.ndarray, which: np.ndarray,
         k: int) -> np.ndarray:
    """(m, 6) coefficients of the patches of points ``which`` over their k nearest
    neighbours; the quadratic terms are ridge-regularised (a fit on nearly collinear
    neighbours falls back towards the plane through them)."""
    d, idx = tree.query(points[which], k=k)
    h = max(float(np.median(d[:, -1])), 1e-9)  # length scale of the conditioning
    X = points[idx] - points[which][:, None, :]
    L = np.einsum("mki,mji->mkj", X, frame[which]) / h  # (m, k, 3) local, scaled
    u, v, w = L[..., 0], L[..., 1], L[..., 2]
    A = np.stack([u * u, u * v, v * v, u, v, np.ones_like(u)], axis=-1)
    M = np.einsum("mki,mkj->mij", A, A)
    M[:, [0, 1, 2], [0, 1, 2]] += 1e-3 * k
    c = np.linalg.solve(M, np.einsum("mki,mk->mi", A, w)[..., None])[..., 0]
    # back to millimetres: w = h W(u / h, v / h) scales the quadratic terms by 1 / h
    return c * np.array([1.0 / h, 1.0 / h, 1.0 / h, 1.0, 1.0, h])


def fit_patches(points: np.ndarray, normals: np.ndarray, tree: cKDTree | None = None,
                k: int = 16) -> Patches:
    """:class:`Patches` of ``points`` (N, 3) with unit ``normals`` (N, 3) (lazy fits)."""
    return Patches(points, normals, tree, k)


def surface_residuals(p: np.ndarray, q: np.ndarray, idx: np.ndarray,
                      patches: Patches) -> tuple[np.ndarray, np.ndarray]:
    """Residuals (m,) and patch normals (m, 3) of points p (m, 3) on the patches of the
    target points ``idx`` (m,) at q = their positions (m, 3), all in the target's frame."""
    patches.ensure(idx)
    E = patches.frame[idx]
    a, b, c, d, e, f = patches.coef[idx].T
    L = np.einsum("mij,mj->mi", E, p - q)
    u, v, w = L[:, 0], L[:, 1], L[:, 2]
    hgt = a * u * u + b * u * v + c * v * v + d * u + e * v + f
    g = np.stack([-(2 * a * u + b * v + d), -(b * u + 2 * c * v + e), np.ones_like(u)], axis=1)
    gn = np.sqrt(dot_rows(g, g))
    n = np.einsum("mji,mj->mi", E, g) / gn[:, None]
    return (w - hgt) / gn, n


def roughness(points: np.ndarray, normals: np.ndarray, tree: cKDTree | None = None,
              k: int = 12, m: int | None = 2000, neighbours: np.ndarray | None = None) -> float:
    """Robust RMS distance (mm) of about ``m`` of the points (strided; None: all of them)
    from the plane through their k nearest neighbours' centroid along their normal
    (:attr:`.features.PreparedView.noise_mm` is this over all the fine points): the scale
    below which a point-to-plane residual says nothing about the poses (noise, voxel
    quantisation, curvature at the point spacing). ``neighbours``: with ``m`` None, the
    (N, >= k + 1) nearest-neighbour indices of every point (itself first), if known."""
    k = min(k, points.shape[0] - 1)
    if k < 1:
        return 0.0
    step = 1 if m is None else max(1, points.shape[0] // m)
    probe, nrm = points[::step], normals[::step]
    if neighbours is not None and step == 1 and neighbours.shape[1] > k:
        idx = neighbours[:, : k + 1]
    else:
        tree = tree if tree is not None else cKDTree(points)
        _, idx = tree.query(probe, k=k + 1)
    c = points[idx[:, 1:]].mean(axis=1)
    return float(1.4826 * np.median(np.abs(dot_rows(probe - c, nrm))))
