"""Propeller segmentation: shaft axis, hub and tip radii, blade count, one point set per
blade, handedness and the propeller frame, from a point cloud (DESIGN §1: the blades are
modelled from their sections, the hub directly from its points).

The steps (each documented where it is implemented):

1. axis start from the inertia tensor, refined by a robust cylinder fit to the hub
   (:mod:`.axis`); the hub radius is the fitted cylinder's;
2. tip radius R from the outer edge of the blade points' radial distribution (:mod:`.axis`);
3. blade count Z from the angular occupancy at mid radius (:mod:`.blades`);
4. blade point sets: voxel components beyond the hub, small pieces by angular sector,
   the roots attached by proximity (:mod:`.blades`);
5. the frame ``T_world_prop``: x along the shaft (its sign from ``axis_hint``, else the
   axis's largest world component is made positive: geometry alone does not tell
   upstream from downstream; :func:`recon_core.sections.propeller.blade_table`
   decides it from the leading edges), origin on the axis at the hub's axial middle,
   y towards blade 0's mid-radius centre line; blades numbered by increasing θ (about
   +x, from +y towards +z);
6. handedness from the sign of the blade sections' pitch at mid radius (:mod:`.blades`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import FittingError, ParameterError
from ..filtering.report import check_normals, check_points
from ..filtering.spacing import estimate_spacing
from .axis import fit_hub, perpendicular_basis, principal_axis, radial, tip_radius
from .blades import (
    HUB,
    UNASSIGNED,
    attach_roots,
    circular_mean,
    detect_blade_count,
    handedness,
    label_blades,
)


@dataclass(frozen=True, eq=False)
class PropellerSegmentation:
    """What :func:`segment_propeller` found.

    Attributes:
        T_world_prop: (4, 4) propeller frame → world: x along the shaft, origin on the
            axis at the hub's axial middle, blade 0's mid-radius centre line along +y.
        hub_radius_mm, tip_radius_mm: r_hub and R (mm).
        blade_count: Z.
        right_handed: from the pitch sign (see :mod:`.blades`).
        pitch_estimate_mm: rough mid-radius pitch from the points (the sections give
            the real one).
        labels: (N,) int64 per input point: blade 0..Z-1, ``HUB`` (-1) or
            ``UNASSIGNED`` (-2, a core point far from every blade: an outlier).
        blade_indices: Z index arrays into the input points, blade 0 first.
        hub_indices: index array of the hub points.
        hub_x_range_mm: (2,) axial extent of the hub surface points in the frame.
        hub_residual_mm: robust scale of the hub cylinder fit (≈ the radial noise).
        harmonics: (13,) amplitudes of the angular occupancy's harmonics 0..12.
    """

    T_world_prop: np.ndarray
    hub_radius_mm: float
    tip_radius_mm: float
    blade_count: int
    right_handed: bool
    pitch_estimate_mm: float
    labels: np.ndarray
    blade_indices: tuple[np.ndarray, ...]
    hub_indices: np.ndarray
    hub_x_range_mm: np.ndarray
    hub_residual_mm: float
    harmonics: np.ndarray

    @property
    def diameter_mm(self) -> float:
        return 2.0 * self.tip_radius_mm

    @property
    def axis_point(self) -> np.ndarray:
        return self.T_world_prop[:3, 3].copy()

    @property
    def axis_dir(self) -> np.ndarray:
        return self.T_world_prop[:3, 0].copy()


def _frame(origin: np.ndarray, x_axis: np.ndarray, y_dir: np.ndarray) -> np.ndarray:
    y = y_dir - (y_dir @ x_axis) * x_axis
    y /= np.linalg.norm(y)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x_axis, y, np.cross(x_axis, y), origin
    return T


def _reference_direction(axis: np.ndarray, hint) -> np.ndarray:
    """World direction blade 0 should be nearest: the hint, else world +y, else +z."""
    cands = [np.asarray(hint, dtype=np.float64)] if hint is not None else []
    cands += [np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])]
    for c in cands:
        p = c - (c @ axis) * axis
        if np.linalg.norm(p) > 0.5 * np.linalg.norm(c):
            return p / np.linalg.norm(p)
    raise ParameterError(f"blade0_hint {hint!r} is parallel to the shaft axis")


def segment_propeller(
    points: np.ndarray,
    normals: np.ndarray | None = None,
    blade_count: int | None = None,
    *,
    axis_hint: np.ndarray | None = None,
    blade0_hint: np.ndarray | None = None,
    voxel_mm: float | None = None,
    margin_mm: float | None = None,
    max_start_points: int = 200_000,
    seed: int = 0,
) -> PropellerSegmentation:
    """Segment a propeller cloud into hub and blades (module doc).

    Args:
        points: (N, 3) float64 mm, world frame (registered and filtered).
        normals: (N, 3) unit normals (any sign) or None; they sharpen the hub and root
            selection.
        blade_count: Z if known, else detected (2..12).
        axis_hint: a world direction the frame's +x should point along (downstream).
        blade0_hint: a world direction blade 0 should be nearest (default world +y).
        voxel_mm: voxel edge for the blade components (default 3 point spacings).
        margin_mm: radial clearance above the hub for the blade cores (default
            max(3 × hub residual, 2 spacings, 1 % of r_hub)).
        max_start_points: sample size for the inertia-tensor start.
        seed: seeds that sample.

    Raises:
        ParameterError: bad arrays or hints.
        FittingError: no hub, no separable blades, too few points.
    """
    pts = check_points(points, min_points=1000)
    nrm = None if normals is None else check_normals(normals, pts.shape[0])
    if blade_count is not None and not (isinstance(blade_count, (int, np.integer))
                                        and 2 <= int(blade_count) <= 12):
        raise ParameterError(f"blade_count must be an integer 2..12, got {blade_count!r}")
    spacing = estimate_spacing(pts)
    voxel = 3.0 * spacing if voxel_mm is None else float(voxel_mm)
    if not voxel > 0:
        raise ParameterError(f"voxel_mm must be > 0, got {voxel_mm}")

    rng = np.random.default_rng(seed)
    sample = pts if pts.shape[0] <= max_start_points else pts[
        rng.choice(pts.shape[0], max_start_points, replace=False)]
    c0, a0, _ = principal_axis(sample)
    hub, hub_mask = fit_hub(pts, nrm, c0, a0)
    axis = hub.axis
    if axis_hint is not None:
        h = np.asarray(axis_hint, dtype=np.float64).reshape(-1)
        if h.shape != (3,) or not np.isfinite(h).all() or np.linalg.norm(h) == 0:
            raise ParameterError(f"axis_hint must be a non-zero 3-vector, got {axis_hint!r}")
        axis = axis if axis @ h >= 0 else -axis
    elif axis[int(np.argmax(np.abs(axis)))] < 0:
        axis = -axis

    x, r, e = radial(pts, hub.origin, axis)
    r_hub = hub.radius_mm
    margin = (max(3.0 * hub.residual_mm, 2.0 * spacing, 0.01 * r_hub)
              if margin_mm is None else float(margin_mm))
    r_core = r_hub + margin
    R = tip_radius(r[r > r_core])
    if R <= r_core:
        raise FittingError(f"tip radius {R:.2f} mm is inside the hub clearance {r_core:.2f} mm")

    u, v = perpendicular_basis(axis)
    rel = pts - hub.origin
    theta = np.arctan2(rel @ v, rel @ u)
    span = R - r_hub
    z_found, amp = detect_blade_count(r, theta, r_hub + 0.3 * span, r_hub + 0.7 * span)
    z = int(blade_count) if blade_count is not None else z_found

    labels = label_blades(pts, r, theta, z, r_core, R, voxel)
    labels = attach_roots(pts, r, e, nrm, labels, r_hub, r_core, spacing)

    # blade 0 and the order: mid-radius centre directions
    r_mid = r_hub + 0.5 * span
    band = max(0.05 * span, 2.0 * voxel)
    ref = _reference_direction(axis, blade0_hint)
    ref_th = float(np.arctan2(ref @ v, ref @ u))
    centre = np.empty(z)
    for k in range(z):  # per blade
        m = (labels == k) & (np.abs(r - r_mid) < band)
        if m.sum() < 10:
            m = labels == k
        centre[k] = circular_mean(theta[m])
    rel_c = (centre - ref_th) % (2 * np.pi)
    rel_c = np.where(rel_c > 2 * np.pi - np.pi / z, rel_c - 2 * np.pi, rel_c)
    order = np.argsort(rel_c)  # blade 0 nearest the reference, then increasing θ
    new_of_old = np.empty(z, dtype=np.int64)
    new_of_old[order] = np.arange(z)
    labels = np.where(labels >= 0, new_of_old[np.maximum(labels, 0)], labels)
    th0 = centre[order[0]]
    y_dir = np.cos(th0) * u + np.sin(th0) * v

    hub_x = x[hub_mask]
    x_mid = 0.5 * (np.quantile(hub_x, 0.005) + np.quantile(hub_x, 0.995))
    T = _frame(hub.origin + x_mid * axis, axis, y_dir)
    theta_p = np.arctan2(rel @ T[:3, 2], rel @ T[:3, 1])
    right, pitch = handedness(r, theta_p, x - x_mid, labels, z, r_mid, band)
    return PropellerSegmentation(
        T_world_prop=T,
        hub_radius_mm=r_hub,
        tip_radius_mm=R,
        blade_count=z,
        right_handed=right,
        pitch_estimate_mm=pitch,
        labels=labels,
        blade_indices=tuple(np.flatnonzero(labels == k) for k in range(z)),
        hub_indices=np.flatnonzero(labels == HUB),
        hub_x_range_mm=np.array([np.quantile(hub_x, 0.005), np.quantile(hub_x, 0.995)]) - x_mid,
        hub_residual_mm=hub.residual_mm,
        harmonics=amp,
    )


__all__ = ["HUB", "UNASSIGNED", "PropellerSegmentation", "segment_propeller"]


