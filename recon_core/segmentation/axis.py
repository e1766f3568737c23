"""The shaft axis, hub radius and tip radius of a propeller point cloud.

1. **Start**: the inertia (covariance) tensor of the points. A propeller with Z >= 3
   blades is rotationally symmetric about its shaft, so two eigenvalues are nearly equal
   and the axis is the eigenvector of the most distinct one (the one farthest from the
   other two). Uneven scan coverage tilts it by a few degrees; that is what step 2 is for.
2. **Refinement**: a least-squares cylinder fit to the hub (the hub is the one surface of
   the propeller that is a circular cylinder about the shaft). Residual
   ``|(p − o) × a| − ρ`` over the hub points (scipy
   ``least_squares``; Shakarji 1998, *Least-squares fitting algorithms of the NIST
   algorithm testing system*, §3.6, in a robust form: Cauchy loss), parametrised by two rotation
   angles of ``a``, two shifts of ``o`` normal to it and ρ. The hub points are first the
   sharpest peak of the radial distribution about the starting axis, then the points
   within three robust standard deviations of the fitted cylinder (and, where normals
   are given, whose normal is within 30 deg of radial), refitted twice.
3. **Tip radius**: the outer edge of the radial distribution of the blade points. Near
   the tip the number of points per unit radius is the blade's surface per unit radius,
   about linear in r, cut at R, plus a spike at R (the tip cap, which lies on the
   cylinder r = R: on the VP1304 scans it holds as many points as 0.4 mm of blade), all
   blurred by the radial noise. The radial part of the range noise depends on the ray's
   angle to the radius, so the blur is modelled as two Gaussians, and the model
   ``Σ f_i [(a + b (r − R)) Φ((R − r)/σ_i) − b σ_i φ((R − r)/σ_i) + w φ((r − R)/σ_i)/σ_i]``
   is fitted to the histogram of the outermost radii (weighted least squares). R is the
   edge itself: a high percentile minus k σ, or the steepest drop of the histogram, is
   pushed outwards by the cap (measured on a VP1304 scan, σ = 0.5 mm: the steepest
   drop is 0.09 mm out, the one-Gaussian fit 0.045 mm, this fit 0.025 mm).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares
from scipy.special import ndtr

from ..errors import FittingError


def principal_axis(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centroid (3,), unit axis (3,) of the most distinct covariance eigenvalue, and the
    (3,) eigenvalues (ascending)."""
    c = points.mean(axis=0)
    cov = np.cov((points - c).T)
    w, vec = np.linalg.eigh(cov)
    gaps = np.array([min(abs(w[i] - w[j]) for j in range(3) if j != i) for i in range(3)])
    return c, vec[:, int(np.argmax(gaps))], w


def radial(points: np.ndarray, origin: np.ndarray, axis: np.ndarray):
    """Axial coordinate (N,), radius (N,) and unit radial directions (N, 3)."""
    rel = points - origin
    x = rel @ axis
    q = rel - np.outer(x, axis)
    r = np.linalg.norm(q, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        e = np.where(r[:, None] > 0, q / r[:, None], 0.0)
    return x, r, e


def perpendicular_basis(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors completing ``a`` to a right-handed orthonormal frame."""
    helper = np.eye(3)[int(np.argmin(np.abs(a)))]
    u = np.cross(a, helper)
    u /= np.linalg.norm(u)
    return u, np.cross(a, u)


@dataclass(frozen=True)
class CylinderFit:
    """A fitted hub cylinder: axis point (3,), unit axis (3,), radius, robust residual
    scale (1.4826 × median |residual|, mm) and the number of points used."""

    origin: np.ndarray
    axis: np.ndarray
    radius_mm: float
    residual_mm: float
    n_points: int


def fit_cylinder(points: np.ndarray, origin: np.ndarray, axis: np.ndarray, radius: float,
                 f_scale_mm: float = 0.5, max_points: int = 40_000,
                 loss: str = "soft_l1") -> CylinderFit:
    """Robust least-squares cylinder through (N, 3) points from a starting axis (module
    doc); more than ``max_points`` points are thinned to an even stride first."""
    if points.shape[0] < 20:
        raise FittingError(f"hub cylinder fit: only {points.shape[0]} hub points")
    n_all = int(points.shape[0])
    if n_all > max_points:
        points = points[:: int(np.ceil(n_all / max_points))]
    u, v = perpendicular_basis(axis)
    c = points.mean(axis=0)
    o0 = origin + ((c - origin) @ axis) * axis  # axis point nearest the hub centroid
    rel0 = points - o0

    def unpack(p):
        a = axis + p[0] * u + p[1] * v
        a = a / np.linalg.norm(a)
        return o0 + p[2] * u + p[3] * v, a, p[4]

    def residual(p):
        o, a, rho = unpack(p)
        rel = rel0 - (o - o0)
        return np.linalg.norm(np.cross(rel, a), axis=1) - rho

    sol = least_squares(residual, np.array([0.0, 0.0, 0.0, 0.0, radius]), loss=loss,
                        f_scale=f_scale_mm, x_scale="jac", max_nfev=200)
    o, a, rho = unpack(sol.x)
    res = residual(sol.x)
    return CylinderFit(o, a, float(abs(rho)), float(1.4826 * np.median(np.abs(res))), n_all)


def _hub_peak(r: np.ndarray, bin_mm: float) -> float:
    """Radius of the sharpest peak of the radial histogram inside half the largest radius."""
    rmax = float(np.quantile(r, 0.999))
    inner = r[r < 0.6 * rmax]
    if inner.size < 50:
        raise FittingError("no hub found: too few points near the axis")
    nb = max(8, int(np.ceil(0.6 * rmax / bin_mm)))
    counts, edges = np.histogram(inner, bins=nb, range=(0.0, 0.6 * rmax))
    # per unit area of the cylinder of that radius: the end faces' points spread as r dr
    centres = 0.5 * (edges[:-1] + edges[1:])
    dens = counts / np.maximum(centres, bin_mm)
    k = np.ones(3) / 3.0
    smooth = np.convolve(dens, k, mode="same")
    return float(centres[int(np.argmax(smooth))])


def fit_hub(points: np.ndarray, normals: np.ndarray | None, origin: np.ndarray,
            axis: np.ndarray, rounds: int = 4) -> tuple[CylinderFit, np.ndarray]:
    """Hub cylinder and the (N,) bool mask of the points used in the last round.

    The first band (±max(5 % r, 2 mm) about the radial peak) holds blade roots too; a
    Cauchy loss (mode-seeking: on the VP1304 scans without normals soft-L1 ends 0.7 deg
    and 1 mm off, Cauchy within 0.03 deg and 0.03 mm) and bands of 3 robust standard
    deviations in the later rounds leave them out."""
    _, r, e = radial(points, origin, axis)
    span = float(np.quantile(r, 0.999))
    r0 = _hub_peak(r, bin_mm=max(span / 400.0, 0.05))
    band = max(0.05 * r0, 2.0)
    mask = np.abs(r - r0) < band
    if normals is not None:
        mask &= np.abs(np.einsum("ij,ij->i", normals, e)) > np.cos(np.radians(30.0))
    fit = fit_cylinder(points[mask], origin, axis, r0, f_scale_mm=band / 4.0, loss="cauchy")
    for _ in range(rounds - 1):
        _, r, e = radial(points, fit.origin, fit.axis)
        tol = max(3.0 * fit.residual_mm, 1e-3 * fit.radius_mm)
        mask = np.abs(r - fit.radius_mm) < tol
        if normals is not None:
            mask &= np.abs(np.einsum("ij,ij->i", normals, e)) > np.cos(np.radians(30.0))
        fit = fit_cylinder(points[mask], fit.origin, fit.axis, fit.radius_mm,
                           f_scale_mm=max(fit.residual_mm, 1e-3), loss="cauchy")
    return fit, mask


def _edge(R, s, a, b, w, r):
    """Counts of a density ``a + b (r − R)`` cut at R plus a spike w at R, blurred by a
    Gaussian of standard deviation s (module doc)."""
    z = (R - r) / s
    phi = np.exp(-0.5 * z * z) / np.sqrt(2.0 * np.pi)
    return (a + b * (r - R)) * ndtr(z) - b * s * phi + w * phi / s


def _edge_model(p: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Two-component noise: a fraction f (logistic of p[3]) blurred by s1, the rest by s2
    (points whose ray meets the surface obliquely carry less radial noise)."""
    R, s1, s2, g, a, b, w = p
    f = 1.0 / (1.0 + np.exp(-g))
    return (f * _edge(R, abs(s1) + 1e-6, a, b, w, r)
            + (1.0 - f) * _edge(R, abs(s2) + 1e-6, a, b, w, r))


def tip_radius(r_blade: np.ndarray, bin_mm: float = 0.05, window_mm: float = 5.0) -> float:
    """Tip radius R from the blade points' radii (module doc).

    The histogram of the radii in a window below the 99.95th percentile is fitted by
    :func:`_edge_model`, weighted by the counts' Poisson standard deviation and started
    from the steepest drop of the smoothed histogram."""
    if r_blade.size < 200:
        raise FittingError(f"tip radius: only {r_blade.size} blade points")
    q = float(np.quantile(r_blade, 0.9995))
    lo, hi = q - window_mm, q + 0.4 * window_mm
    n_bins = max(20, int(round((hi - lo) / bin_mm)))
    counts, edges = np.histogram(r_blade, bins=n_bins, range=(lo, hi))
    centres = 0.5 * (edges[:-1] + edges[1:])
    smooth = np.convolve(counts, np.ones(5) / 5.0, mode="same")
    R0 = float(centres[int(np.argmin(np.gradient(smooth)[2:-2])) + 2])
    inside = counts[centres < R0 - 1.0]
    a0 = float(np.median(inside)) if inside.size else float(counts.max())
    p0 = np.array([R0, 0.1, 0.5, 0.0, a0, 0.0, 0.0])
    weight = 1.0 / np.sqrt(np.maximum(counts, 5.0))
    sol = least_squares(lambda p: (_edge_model(p, centres) - counts) * weight, p0,
                        max_nfev=2000)
    R = float(sol.x[0])
    if not (lo < R < hi) or not np.isfinite(R):
        raise FittingError(
            f"tip radius: the edge fit failed (R = {R:.3f} mm, window {lo:.1f}-{hi:.1f} mm)")
    return R
