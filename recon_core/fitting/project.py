"""Bulk evaluation and point projection (parameter correction) on curves and surfaces.

Parameter correction (Hoschek 1988, "Intrinsic parametrization for approximation",
CAGD 5; the point inversion itself is NURBS Book §6.1): each point's parameter moves
to its foot point on the current fit, which makes the residual the point-to-surface
distance instead of a distance to a fixed parameter.

* Curves: Newton on ``f(u) = C'(u)·(C(u) - P)`` (§6.1, eq. 6.3), falling back to the
  Gauss-Newton denominator ``|C'|²`` where ``f'`` is not positive.
* Surfaces: Gauss-Newton on ``(u, v)`` with ``J = [S_u S_v]``: §6.1's Newton system
  without the second-derivative terms ``r·S_uu`` etc., which keeps the 2×2 system
  positive definite (our departure; it converges as fast for small residuals).

Both are vectorised over all points; a step that does not reduce a point's distance
is rejected and that point's step halved for the next iteration. Parameters are
clamped to the domain, or wrapped for periodic directions. Unknown starting
parameters are seeded from the nearest vertex of a tessellation (cKDTree).
"""

from __future__ import annotations

import numpy as np

from ..bspline import CurveArrays, SurfaceArrays
from .evaluate import PatchPolynomials, curves_eval, surface_eval


def _clamp_or_wrap(x: np.ndarray, lo: float, hi: float, periodic: bool) -> np.ndarray:
    if periodic:
        return lo + np.mod(x - lo, hi - lo)
    return np.clip(x, lo, hi)


def project_to_curve(
    curve: CurveArrays, points: np.ndarray, u0: np.ndarray, n_iter: int = 3,
    periodic: bool = False, fixed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Foot-point parameters (N,) and distances (N,) of ``points`` on ``curve`` (Newton).

    ``fixed`` (N,) bool marks parameters that must not move (interpolated end points).
    """
    return project_to_curves(
        curve.degree, curve.knots, curve.ctrl[None], np.zeros(len(points), np.int64), points, u0,
        n_iter, periodic, fixed,
    )


def project_to_curves(
    degree: int, knots: np.ndarray, ctrl: np.ndarray, which: np.ndarray, points: np.ndarray,
    u0: np.ndarray, n_iter: int = 3, periodic: bool = False, fixed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`project_to_curve` for point k onto curve ``which[k]`` of (K, n, d) ``ctrl``."""
    lo, hi = float(knots[degree]), float(knots[-degree - 1])
    u = np.asarray(u0, dtype=float).copy()
    scale = np.ones_like(u)
    C = curves_eval(degree, knots, ctrl, which, u, 2)
    r = C[0] - points
    dist2 = np.einsum("nd,nd->n", r, r)
    for it in range(n_iter):
        f = np.einsum("nd,nd->n", C[1], r)
        fp = np.einsum("nd,nd->n", C[2], r) + np.einsum("nd,nd->n", C[1], C[1])
        gn = np.einsum("nd,nd->n", C[1], C[1])
        den = np.where(fp > 1e-12 * np.maximum(gn, 1e-300), fp, gn)
        step = np.divide(f, den, out=np.zeros_like(f), where=den > 0)
        u_new = _clamp_or_wrap(u - scale * step, lo, hi, periodic)
        if fixed is not None:
            u_new[fixed] = u[fixed]
        last = it == n_iter - 1  # the last step needs no derivatives
        C_new = curves_eval(degree, knots, ctrl, which, u_new, 0 if last else 2)
        r_new = C_new[0] - points
        d2_new = np.einsum("nd,nd->n", r_new, r_new)
        ok = d2_new <= dist2
        u = np.where(ok, u_new, u)
        if not last:
            C[:, ok] = C_new[:, ok]
        r[ok] = r_new[ok]
        dist2 = np.where(ok, d2_new, dist2)
        scale = np.where(ok, 1.0, 0.5 * scale)
    return u, np.sqrt(dist2)


def seed_on_surface(surf: SurfaceArrays, points: np.ndarray, grid: int | None = None):
    """Starting (u, v) of each point: the nearest vertex of a tessellation (cKDTree)."""
    from scipy.spatial import cKDTree

    (u0, u1), (v0, v1) = surf.domain
    nu, nv = surf.ctrl.shape[:2]
    gu = grid or int(np.clip(4 * nu, 40, 400))
    gv = grid or int(np.clip(4 * nv, 40, 400))
    gridu, gridv = np.meshgrid(np.linspace(u0, u1, gu), np.linspace(v0, v1, gv), indexing="ij")
    uu, vv = gridu.ravel(), gridv.ravel()
    tree = cKDTree(surface_eval(surf, uu, vv)[:, 0])
    _, k = tree.query(points, workers=-1)
    return uu[k], vv[k]


def project_to_surface(
    surf: SurfaceArrays, points: np.ndarray, u0: np.ndarray | None = None,
    v0: np.ndarray | None = None, n_iter: int = 5, periodic_u: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Foot-point parameters (u, v) (N,) and distances (N,) by vectorised Gauss-Newton.

    Without ``u0, v0`` the start is :func:`seed_on_surface`. One evaluation of
    ``S, S_u, S_v`` per iteration (:class:`~.evaluate.PatchPolynomials`, converted
    once); rejected steps are halved for the next one.
    """
    (ulo, uhi), (vlo, vhi) = surf.domain
    if u0 is None or v0 is None:
        u0, v0 = seed_on_surface(surf, points)
    u = np.asarray(u0, dtype=float).copy()
    v = np.asarray(v0, dtype=float).copy()
    scale = np.ones_like(u)
    poly = PatchPolynomials.from_surface(surf)
    D = poly.evaluate(u, v, 1)
    r = D[:, 0] - points
    dist2 = np.einsum("nd,nd->n", r, r)
    for it in range(n_iter):
        Su, Sv = D[:, 1], D[:, 2]
        a = np.einsum("nd,nd->n", Su, Su)
        b = np.einsum("nd,nd->n", Su, Sv)
        c = np.einsum("nd,nd->n", Sv, Sv)
        gu = np.einsum("nd,nd->n", Su, r)
        gv = np.einsum("nd,nd->n", Sv, r)
        det = a * c - b * b
        good = det > 1e-14 * np.maximum(a * c, 1e-300)
        inv = np.divide(scale, det, out=np.zeros_like(det), where=good)
        du = -(c * gu - b * gv) * inv
        dv = -(a * gv - b * gu) * inv
        u_new = _clamp_or_wrap(u + du, ulo, uhi, periodic_u)
        v_new = np.clip(v + dv, vlo, vhi)
        last = it == n_iter - 1  # the last step needs no derivatives
        D_new = poly.evaluate(u_new, v_new, 0 if last else 1)
        r_new = D_new[:, 0] - points
        d2_new = np.einsum("nd,nd->n", r_new, r_new)
        ok = d2_new <= dist2
        u = np.where(ok, u_new, u)
        v = np.where(ok, v_new, v)
        if not last:
            D[ok] = D_new[ok]
        r[ok] = r_new[ok]
        dist2 = np.where(ok, d2_new, dist2)
        scale = np.where(ok, 1.0, 0.5 * scale)
    return u, v, np.sqrt(dist2)
