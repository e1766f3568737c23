"""Parameters for fitting: chord / centripetal for ordered sections, base surfaces for clouds.

Ordered points (a section polyline) get ``ū`` by NURBS Book eq. 9.5 (chord length,
exponent 1) or eq. 9.6 (centripetal, exponent 1/2: ``d = sum |Q_k - Q_{k-1}|^(1/2)``,
``ū_k = ū_{k-1} + |Q_k - Q_{k-1}|^(1/2) / d``). Scattered points get ``(u, v)`` by
projection onto a base surface (Weiss et al. 2002, "Advanced surface fitting
techniques", CAGD 19, §3): a best-fit plane (PCA) for graph-like patches, a cylinder
for a hub, or a given :class:`~recon_core.bspline.SurfaceArrays` (a coarse fit).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..bspline import SurfaceArrays
from ..errors import FittingError, ParameterError


def check_points(points: np.ndarray, dims: tuple[int, ...] = (3,), min_points: int = 2) -> np.ndarray:
    """(N, d) finite float64 points or :class:`ParameterError` / :class:`FittingError`."""
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] not in dims:
        raise ParameterError(f"points must be (N, d) with d in {dims}, got shape {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ParameterError("points contain NaN or infinite coordinates")
    if pts.shape[0] < min_points:
        raise FittingError(f"at least {min_points} points needed, got {pts.shape[0]}")
    return pts


def chord_params(points: np.ndarray, exponent: float = 1.0, closed: bool = False) -> np.ndarray:
    """(N,) parameters in [0, 1] of an ordered polyline (eq. 9.5; eq. 9.6 for exponent 1/2).

    Closed polylines include the chord from the last point back to the first, so the
    parameters lie in ``[0, 1)`` and ``1`` is the first point again. A repeated first
    point at the end of a closed polyline must be removed by the caller.
    """
    pts = check_points(points, (2, 3))
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    if closed:
        seg = np.append(seg, np.linalg.norm(pts[0] - pts[-1]))
    w = seg**exponent
    total = w.sum()
    if not total > 0.0:
        raise FittingError("all points coincide: no parameters")
    u = np.concatenate([[0.0], np.cumsum(w)]) / total
    u = u[: pts.shape[0]] if closed else u
    if not closed:
        u[-1] = 1.0
    return u


def centripetal_params(points: np.ndarray, closed: bool = False) -> np.ndarray:
    """Centripetal parameters, NURBS Book eq. 9.6 (exponent 1/2; Lee 1989)."""
    return chord_params(points, 0.5, closed)


@dataclass(frozen=True, eq=False)
class PlaneBase:
    """A base plane: ``u`` along ``axis_u``, ``v`` along ``axis_v`` (orthonormal, (3,))."""

    origin: np.ndarray
    axis_u: np.ndarray
    axis_v: np.ndarray


@dataclass(frozen=True, eq=False)
class CylinderBase:
    """A base cylinder: axis through ``axis_point`` along unit ``axis_dir``; ``u`` is the
    angle from ``ref_dir`` (unit, perpendicular to the axis) right-handed about the
    axis, ``v`` the axial position."""

    axis_point: np.ndarray
    axis_dir: np.ndarray
    radius: float
    ref_dir: np.ndarray


@dataclass(frozen=True, eq=False)
class BaseParams:
    """Parameters of scattered points on a base: ``u``, ``v`` (N,) in [0, 1].

    ``lengths_mm`` are the base's extents along ``u`` and ``v`` (they scale the
    smoothing energy to physical units); ``periodic_u`` says that ``u`` wraps
    (a full turn of a cylinder).
    """

    u: np.ndarray
    v: np.ndarray
    lengths_mm: tuple[float, float]
    periodic_u: bool


def fit_plane(points: np.ndarray) -> PlaneBase:
    """Least-squares plane by PCA: the two largest principal directions span it."""
    pts = check_points(points, (3,), 3)
    c = pts.mean(axis=0)
    _, s, vt = np.linalg.svd(pts - c, full_matrices=False)
    if s[1] <= 1e-12 * max(s[0], 1.0):
        raise FittingError("points are collinear: no base plane")
    e_u, e_v = vt[0], vt[1]
    return PlaneBase(origin=c, axis_u=e_u, axis_v=np.cross(np.cross(e_u, e_v), e_u))


def _perpendicular(a: np.ndarray) -> np.ndarray:
    t = np.eye(3)[int(np.argmin(np.abs(a)))]
    e = t - (t @ a) * a
    return e / np.linalg.norm(e)


def fit_cylinder(
    points: np.ndarray, axis_dir: np.ndarray | None = None, max_samples: int = 20000, seed: int = 0
) -> CylinderBase:
    """Least-squares cylinder: minimise sum (dist(p, axis) - r)^2 (scipy least_squares).

    The starting axis is the principal direction whose variance differs most from
    the other two (the axis of a long band is the largest, of a short hub the
    smallest); with ``axis_dir`` given the direction is held and only the axis
    position and radius are fitted. Runs on at most ``max_samples`` points (seeded).
    """
    from scipy.optimize import least_squares

    pts = check_points(points, (3,), 6)
    if pts.shape[0] > max_samples:
        pts = pts[np.random.default_rng(seed).choice(pts.shape[0], max_samples, replace=False)]
    c0 = pts.mean(axis=0)
    if axis_dir is None:
        w, vec = np.linalg.eigh(np.cov((pts - c0).T))
        gaps = [abs(w[0] - w[1]) + abs(w[0] - w[2]), 0.0, abs(w[2] - w[0]) + abs(w[2] - w[1])]
        a0 = vec[:, int(np.argmax(gaps))]
        fit_dir = True
    else:
        a0 = np.asarray(axis_dir, dtype=float)
        if a0.shape != (3,) or not np.linalg.norm(a0) > 0:
            raise ParameterError("axis_dir must be a non-zero (3,) vector")
        a0 = a0 / np.linalg.norm(a0)
        fit_dir = False
    e1 = _perpendicular(a0)
    e2 = np.cross(a0, e1)

    def axis(x):
        a = a0 + (x[3] * e1 + x[4] * e2 if fit_dir else 0.0)
        return c0 + x[0] * e1 + x[1] * e2, a / np.linalg.norm(a)

    def resid(x):
        c, a = axis(x)
        d = pts - c
        return np.linalg.norm(d - np.outer(d @ a, a), axis=1) - x[2]

    d0 = pts - c0
    r0 = float(np.mean(np.linalg.norm(d0 - np.outer(d0 @ a0, a0), axis=1)))
    x0 = np.array([0.0, 0.0, r0] + ([0.0, 0.0] if fit_dir else []))
    sol = least_squares(resid, x0, x_scale="jac")
    if not sol.success or not sol.x[2] > 0:
        raise FittingError(f"cylinder fit failed: {sol.message}")
    c, a = axis(sol.x)
    c = c + ((pts - c) @ a).mean() * a  # axis point at the data's axial centre
    return CylinderBase(axis_point=c, axis_dir=a, radius=float(sol.x[2]), ref_dir=_perpendicular(a))


def cylinder_coordinates(base: CylinderBase, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(angle in [0, 2π), axial position, radius) of every point, each (N,)."""
    a = np.asarray(base.axis_dir, float)
    e1 = np.asarray(base.ref_dir, float)
    e2 = np.cross(a, e1)
    d = points - np.asarray(base.axis_point, float)
    s = d @ a
    x, y = d @ e1, d @ e2
    theta = np.mod(np.arctan2(y, x), 2.0 * np.pi)
    return theta, s, np.hypot(x, y)


def _unit_interval(x: np.ndarray, what: str) -> tuple[np.ndarray, float]:
    lo, hi = float(x.min()), float(x.max())
    if not hi - lo > 0.0:
        raise FittingError(f"points have no extent along {what}")
    return (x - lo) / (hi - lo), hi - lo


def parametrize_on_base(
    points: np.ndarray,
    base: PlaneBase | CylinderBase | SurfaceArrays,
    periodic_u: bool | None = None,
    max_gap_deg: float = 10.0,
    projection_steps: int = 5,
) -> BaseParams:
    """Parameters of scattered points by projection onto ``base`` (Weiss et al. §3).

    Plane: the in-plane coordinates scaled to [0, 1]. Cylinder: ``u`` = angle / 2π
    when the data go all the way round (``periodic_u=None``: the widest angular gap
    is below ``max_gap_deg``), else the angle measured from the end of the widest gap
    and scaled over the covered sector; ``v`` = axial position scaled to [0, 1].
    Surface: foot points of a tessellation-seeded Gauss-Newton projection
    (:func:`~recon_core.fitting.project.project_to_surface`), rescaled from its domain.
    """
    pts = check_points(points, (3,), 4)
    if isinstance(base, PlaneBase):
        d = pts - np.asarray(base.origin, float)
        u, lu = _unit_interval(d @ np.asarray(base.axis_u, float), "the plane's u axis")
        v, lv = _unit_interval(d @ np.asarray(base.axis_v, float), "the plane's v axis")
        return BaseParams(u, v, (lu, lv), False)
    if isinstance(base, CylinderBase):
        theta, s, _ = cylinder_coordinates(base, pts)
        ts = np.sort(theta)
        gaps = np.diff(np.concatenate([ts, [ts[0] + 2.0 * np.pi]]))
        g = int(np.argmax(gaps))
        if periodic_u is None:
            periodic_u = bool(gaps[g] < np.deg2rad(max_gap_deg))
        v, lv = _unit_interval(s, "the cylinder axis")
        if periodic_u:
            return BaseParams(theta / (2.0 * np.pi), v, (2.0 * np.pi * base.radius, lv), True)
        start = ts[(g + 1) % ts.size]
        u, extent = _unit_interval(np.mod(theta - start, 2.0 * np.pi), "the cylinder's angle")
        return BaseParams(u, v, (extent * base.radius, lv), False)
    if isinstance(base, SurfaceArrays):
        from .project import project_to_surface

        (u0, u1), (v0, v1) = base.domain
        u, v, _ = project_to_surface(base, pts, n_iter=projection_steps)
        net = base.ctrl
        lu = float(np.linalg.norm(np.diff(net, axis=0), axis=-1).sum(axis=0).mean())
        lv = float(np.linalg.norm(np.diff(net, axis=1), axis=-1).sum(axis=1).mean())
        return BaseParams((u - u0) / (u1 - u0), (v - v0) / (v1 - v0), (lu, lv), bool(periodic_u))
    raise ParameterError(f"unknown base {type(base).__name__}: PlaneBase, CylinderBase or SurfaceArrays")
