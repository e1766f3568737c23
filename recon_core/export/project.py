"""Closest points on a B-spline / NURBS patch, vectorised (point inversion).

*The NURBS Book* sec. 6.1 (eqs. 6.3-6.7): seed each point with the nearest node of a
parameter grid, then Newton iterations on ``f = S_u . r``, ``g = S_v . r`` with
``r = S(u, v) - P``; parameters are clamped to the domain (eq. 6.7, non-periodic).
Where the Newton matrix is not positive definite (far from the surface, near a
ridge of the distance function) we take the Gauss-Newton step instead (the
``r . S_uv`` terms dropped), which always descends. For points on the surface the
iteration converges quadratically, which is what the read-back check relies on.

Used by the read-back verification (samples of a read-back face against our own
patch) and by trimming (which side of a patch a piece lies on). Closed directions
(a full hub cylinder, a blade section closed at the trailing edge) are detected so
that a foot on the seam is not reported as a boundary foot.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..bspline import SurfaceArrays

__all__ = ["Projection", "closest_points", "closed_directions"]


@dataclass(frozen=True, eq=False)
class Projection:
    """Feet of the points on the patch.

    Attributes:
        u, v: (N,) parameters of the feet.
        foot: (N, 3) surface points S(u, v).
        distance: (N,) |P - S(u, v)|.
        signed: (N,) (P - S) . n with n = S_u x S_v normalised (0 where degenerate).
        on_boundary: (N,) the foot is on an open boundary of the patch (not a seam).
    """

    u: np.ndarray
    v: np.ndarray
    foot: np.ndarray
    distance: np.ndarray
    signed: np.ndarray
    on_boundary: np.ndarray


def closed_directions(surf: SurfaceArrays, tol_mm: float = 1e-6) -> tuple[bool, bool]:
    """Whether the patch closes on itself along u (S(u0, v) = S(u1, v)) and along v."""
    (u0, u1), (v0, v1) = surf.domain
    t = np.linspace(0.0, 1.0, 17)
    vs = v0 + (v1 - v0) * t
    us = u0 + (u1 - u0) * t
    gap_u = surf.evaluate(np.full(17, u0), vs) - surf.evaluate(np.full(17, u1), vs)
    gap_v = surf.evaluate(us, np.full(17, v0)) - surf.evaluate(us, np.full(17, v1))
    return (
        bool(np.linalg.norm(gap_u, axis=1).max() <= tol_mm),
        bool(np.linalg.norm(gap_v, axis=1).max() <= tol_mm),
    )


def _seed_grid(surf: SurfaceArrays, n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """A parameter grid of about ``n_nodes`` nodes, spaced evenly in 3-D along both
    directions (counts in proportion to the control polygon's lengths), with at
    least four nodes per knot span."""
    (u0, u1), (v0, v1) = surf.domain
    ctrl = surf.ctrl
    len_u = float(np.linalg.norm(np.diff(ctrl, axis=0), axis=2).sum(axis=0).mean())
    len_v = float(np.linalg.norm(np.diff(ctrl, axis=1), axis=2).sum(axis=1).mean())
    ratio = max(len_u, 1e-9) / max(len_v, 1e-9)
    spans_u = len(np.unique(surf.knots_u)) - 1
    spans_v = len(np.unique(surf.knots_v)) - 1
    gu = int(np.clip(np.sqrt(n_nodes * ratio), 4 * spans_u + 1, 2049))
    gv = int(np.clip(n_nodes / gu, 4 * spans_v + 1, 2049))
    uu, vv = np.meshgrid(np.linspace(u0, u1, gu), np.linspace(v0, v1, gv), indexing="ij")
    return uu.ravel(), vv.ravel()


def _newton(surf, pts, u, v, max_iter, param_tol):
    """Clamped Newton / Gauss-Newton iterations from (u, v); returns the new (u, v)."""
    (u0, u1), (v0, v1) = surf.domain
    du_lim, dv_lim = 0.25 * (u1 - u0), 0.25 * (v1 - v0)
    u, v = u.copy(), v.copy()
    active = np.ones(len(pts), dtype=bool)
    for _ in range(max_iter):
        if not active.any():
            break
        ia = np.nonzero(active)[0]
        d = surf.derivatives(u[ia], v[ia], 2)
        r = d[:, 0, 0] - pts[ia]
        s_u, s_v = d[:, 1, 0], d[:, 0, 1]
        f = np.einsum("nd,nd->n", s_u, r)
        g = np.einsum("nd,nd->n", s_v, r)
        a11 = np.einsum("nd,nd->n", s_u, s_u)
        a12 = np.einsum("nd,nd->n", s_u, s_v)
        a22 = np.einsum("nd,nd->n", s_v, s_v)
        n11 = a11 + np.einsum("nd,nd->n", r, d[:, 2, 0])
        n12 = a12 + np.einsum("nd,nd->n", r, d[:, 1, 1])
        n22 = a22 + np.einsum("nd,nd->n", r, d[:, 0, 2])
        det_n = n11 * n22 - n12 * n12
        newton = (n11 > 0) & (det_n > 1e-12 * np.maximum(a11 * a22, 1e-300))
        j11 = np.where(newton, n11, a11)
        j12 = np.where(newton, n12, a12)
        j22 = np.where(newton, n22, a22)
        det = j11 * j22 - j12 * j12
        ok = det > 0
        safe = np.where(ok, det, 1.0)
        step_u = np.clip(np.where(ok, -(j22 * f - j12 * g) / safe, 0.0), -du_lim, du_lim)
        step_v = np.clip(np.where(ok, -(-j12 * f + j11 * g) / safe, 0.0), -dv_lim, dv_lim)
        nu_ = np.clip(u[ia] + step_u, u0, u1)
        nv_ = np.clip(v[ia] + step_v, v0, v1)
        moved = np.maximum(np.abs(nu_ - u[ia]) / (u1 - u0), np.abs(nv_ - v[ia]) / (v1 - v0))
        u[ia], v[ia] = nu_, nv_
        active[ia[moved <= param_tol]] = False
    return u, v


def closest_points(
    surf: SurfaceArrays,
    points: np.ndarray,
    *,
    seeds_uv: tuple[np.ndarray, np.ndarray] | None = None,
    n_nodes: int = 8192,
    n_starts: int = 3,
    max_iter: int = 30,
    param_tol: float = 1e-13,
) -> Projection:
    """Closest points of ``points`` (N, 3) on ``surf`` (see the module docstring).

    Each point starts from its ``n_starts`` nearest nodes of a grid of about
    ``n_nodes`` nodes (several starts, because a thin closed blade has a second
    local minimum on its other side) and, if given, from ``seeds_uv``; the start
    giving the smallest distance wins. The iteration stops when the parameter step
    is below ``param_tol`` times the domain size, or after ``max_iter`` steps.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    n = len(pts)
    (u0, u1), (v0, v1) = surf.domain
    su, sv = _seed_grid(surf, n_nodes)
    k = int(min(max(n_starts, 1), len(su)))
    _, idx = cKDTree(surf.evaluate(su, sv)).query(pts, k=k)
    idx = idx.reshape(n, k)
    start_u, start_v = su[idx], sv[idx]
    if seeds_uv is not None:
        start_u = np.column_stack([start_u, np.clip(np.asarray(seeds_uv[0], float), u0, u1)])
        start_v = np.column_stack([start_v, np.clip(np.asarray(seeds_uv[1], float), v0, v1)])
    n_try = start_u.shape[1]
    rep = np.repeat(pts, n_try, axis=0)
    uu, vv = _newton(surf, rep, start_u.ravel(), start_v.ravel(), max_iter, param_tol)
    dist = np.linalg.norm(surf.evaluate(uu, vv) - rep, axis=1).reshape(n, n_try)
    best = np.argmin(dist, axis=1)
    u = uu.reshape(n, n_try)[np.arange(n), best]
    v = vv.reshape(n, n_try)[np.arange(n), best]
    foot = surf.evaluate(u, v)
    nrm = surf.normals(u, v)
    diff = pts - foot
    closed_u, closed_v = closed_directions(surf)
    eps_u, eps_v = 1e-9 * (u1 - u0), 1e-9 * (v1 - v0)
    # On the seam of a closed direction the surface may have a crease (a blade's
    # trailing edge): sign by the mean of the normals on both sides of the seam.
    for closed, t, t0, t1, eps, axis in (
        (closed_u, u, u0, u1, eps_u, 0),
        (closed_v, v, v0, v1, eps_v, 1),
    ):
        seam = ((t <= t0 + eps) | (t >= t1 - eps)) if closed else np.zeros(len(t), bool)
        if seam.any():
            other = v[seam] if axis == 0 else u[seam]
            lo, hi = np.full(int(seam.sum()), t0), np.full(int(seam.sum()), t1)
            if axis == 0:
                both = surf.normals(lo, other) + surf.normals(hi, other)
            else:
                both = surf.normals(other, lo) + surf.normals(other, hi)
            length = np.linalg.norm(both, axis=1, keepdims=True)
            nrm[seam] = np.divide(both, length, out=np.zeros_like(both), where=length > 0)
    at_u = ((u <= u0 + eps_u) | (u >= u1 - eps_u)) & (not closed_u)
    at_v = ((v <= v0 + eps_v) | (v >= v1 - eps_v)) & (not closed_v)
    return Projection(
        u=u,
        v=v,
        foot=foot,
        distance=np.linalg.norm(diff, axis=1),
        signed=np.einsum("nd,nd->n", diff, nrm),
        on_boundary=at_u | at_v,
    )
