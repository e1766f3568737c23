"""Ray geometry of the scanner simulator: scan windows, ray grids, exact hits, frames."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError


def angular_window(
    station: np.ndarray, points: np.ndarray, margin_deg: float = 1.0
) -> tuple[float, float, float, float]:
    """Azimuth / elevation window (radians) covering ``points`` seen from ``station``.

    Azimuth is measured about +z from +x, elevation from the horizontal plane. The
    azimuth range is centred on the mean viewing direction (so it never wraps) and
    widened by ``margin_deg`` plus 2 % of its span; a station inside the points'
    bounding box gets the full panorama. Returns ``(az_min, az_max, el_min, el_max)``.
    """
    v = np.asarray(points, dtype=np.float64) - station
    dist = np.linalg.norm(v, axis=1)
    if dist.min() <= 1e-9:
        raise ParameterError(f"station {station.tolist()} coincides with a target point")
    u = v / dist[:, None]
    az = np.arctan2(v[:, 1], v[:, 0])
    el = np.arctan2(v[:, 2], np.hypot(v[:, 0], v[:, 1]))
    m = u.mean(axis=0)
    az_c = float(np.arctan2(m[1], m[0])) if np.hypot(m[0], m[1]) > 1e-12 else 0.0
    rel = (az - az_c + np.pi) % (2.0 * np.pi) - np.pi
    margin = np.radians(margin_deg)
    lo, hi = np.asarray(points).min(axis=0), np.asarray(points).max(axis=0)
    inside = bool(np.all(station > lo) and np.all(station < hi))
    span = float(rel.max() - rel.min())
    if inside or span + 2 * margin >= 2 * np.pi * 0.98:
        az0, az1 = az_c - np.pi, az_c + np.pi * (1.0 - 1e-9)
    else:
        pad = margin + 0.02 * span
        az0, az1 = az_c + rel.min() - pad, az_c + rel.max() + pad
    espan = float(el.max() - el.min())
    pad_e = margin + 0.02 * espan
    el0 = max(-0.5 * np.pi, float(el.min()) - pad_e)
    el1 = min(0.5 * np.pi, float(el.max()) + pad_e)
    return float(az0), float(az1), el0, el1


def grid_directions(el: np.ndarray, az: np.ndarray) -> np.ndarray:
    """(len(el) * len(az), 3) unit directions, row-major (elevation rows, azimuth columns)."""
    ce, se = np.cos(el)[:, None], np.sin(el)[:, None]
    ca, sa = np.cos(az)[None, :], np.sin(az)[None, :]
    d = np.empty((el.shape[0], az.shape[0], 3))
    d[..., 0] = ce * ca
    d[..., 1] = ce * sa
    d[..., 2] = se
    return d.reshape(-1, 3)


def triangle_hits(
    V: np.ndarray, T: np.ndarray, origin: np.ndarray, d: np.ndarray, tri: np.ndarray
) -> np.ndarray:
    """Float64 ray parameter t of rays ``origin + t d`` on their hit triangles
    (Moller & Trumbore 1997, vectorised); NaN for a ray parallel to its triangle."""
    p0 = V[T[tri, 0]]
    e1 = V[T[tri, 1]] - p0
    e2 = V[T[tri, 2]] - p0
    pvec = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, pvec)
    qvec = np.cross(origin - p0, e1)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.einsum("ij,ij->i", e2, qvec) / det
    t[np.abs(det) < 1e-300] = np.nan
    return t


def newton_along_rays(surface, origin: np.ndarray, d: np.ndarray, t0: np.ndarray,
                      iters: int = 20, tol_mm: float = 1e-9, max_shift_mm: float = 5.0):
    """Move ray hits onto an implicit surface ``F(p) = 0`` by Newton steps in t:
    ``t <- t - F(o + t d) / (grad F . d)``.

    Returns (t (N,), converged (N,) bool, unit normals (N, 3) = grad F / |grad F|).
    A ray counts as converged when ``|F| <= tol_mm`` (F in mm with |grad F| >= 1 bounds
    the distance) and the hit moved less than ``max_shift_mm`` from the mesh hit.
    """
    t = t0.copy()
    active = np.flatnonzero(np.isfinite(t))
    for _ in range(iters):  # iterations, each vectorised over the rays still moving
        if active.size == 0:
            break
        da = d[active]
        p = origin + t[active, None] * da
        F = surface.residual(p)
        gd = np.einsum("ij,ij->i", surface.gradient(p), da)
        safe = np.abs(gd) > 1e-12
        step = np.where(safe, F / np.where(safe, gd, 1.0), 0.0)
        t[active] -= step
        active = active[safe & (np.abs(step) > 1e-12)]
    p = origin + t[:, None] * d
    F = surface.residual(p)
    g = surface.gradient(p)
    n = g / np.linalg.norm(g, axis=1, keepdims=True)
    ok = np.isfinite(t) & (np.abs(F) <= tol_mm) & (np.abs(t - t0) <= max_shift_mm)
    return t, ok, n


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A rotation uniform on SO(3): a normalised 4-D Gaussian is uniform on S^3
    (Muller 1959), and unit quaternions cover SO(3) twice, evenly."""
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def axis_angle(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """Rodrigues' rotation matrix about a unit axis."""
    a = axis / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * K + (1 - np.cos(angle_rad)) * (K @ K)


def pose_hint(T_world_view: np.ndarray, centre_world: np.ndarray, error: tuple[float, float],
              rng: np.random.Generator) -> np.ndarray:
    """The true pose perturbed in the world frame: a rotation of exactly ``error[0]``
    degrees about a random axis through ``centre_world``, then a translation of exactly
    ``error[1]`` mm in a random direction."""
    deg, mm = (float(v) for v in error)
    if deg < 0 or mm < 0 or not np.isfinite(deg + mm):
        raise ParameterError(f"pose_hint_error must be (deg >= 0, mm >= 0), got {error}")
    axis = rng.normal(size=3)
    shift = rng.normal(size=3)
    R = axis_angle(axis, np.radians(deg))
    D = np.eye(4)
    D[:3, :3] = R
    D[:3, 3] = centre_world - R @ centre_world + mm * shift / np.linalg.norm(shift)
    return D @ T_world_view
