"""Cylindrical sections ``r = const`` about an axis (the propeller's blade sections), and
their unrolling into the expanded (c = r θ, x) plane.

The field is ``f(p) = |q(p)|² − r²`` with ``q`` the component of ``p − o`` normal to the
axis ``a``. Along a mesh edge ``p(t) = a + t (b − a)`` the radial component is linear in
t, so the crossing solves the quadratic

    A t² + 2 B t + C = 0,   A = |q_b − q_a|²,  B = q_a · (q_b − q_a),  C = |q_a|² − r²

exactly; where the end points lie on opposite sides there is one root in [0, 1] (the
larger if ``a`` is inside, the smaller if outside), computed in the cancellation-free
form ``t₁ = Q / A, t₂ = C / Q, Q = −(B + sign(B) √(B² − AC))`` (Press et al.,
*Numerical Recipes*, §5.6). Every section point therefore lies on the cylinder. An edge
with both ends outside whose chord dips inside (a mesh much coarser than the blade's
thickness) is missed, as in any vertex-sign cutter.

Unrolling: in the propeller frame (x along the axis, θ from +y towards +z), a point at
angle θ maps to ``(u, x) = (r (θ − θ_ref), x)``; the map is an isometry of the cylinder
onto the plane, so lengths and angles (chord, pitch angle) are those of the expanded
section. θ is unwrapped along the polyline, so a loop that straddles θ_ref ± π stays in
one piece.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ParameterError
from ..types import Mesh, invert_rigid, transform_points
from .chain import chain_segments, crossed_edges, polylines_from_chains
from .planar import merge_tolerance
from .section import Section, check_section_mesh, point3, unit_vector


def _edge_roots(qa: np.ndarray, qb: np.ndarray, r: float, inside_a: np.ndarray) -> np.ndarray:
    """(E,) crossing parameter t in [0, 1] of |q_a + t (q_b − q_a)| = r (module doc)."""
    dq = qb - qa
    A = np.einsum("ij,ij->i", dq, dq)
    B = np.einsum("ij,ij->i", qa, dq)
    C = np.einsum("ij,ij->i", qa, qa) - r * r
    disc = np.sqrt(np.clip(B * B - A * C, 0.0, None))
    Q = -(B + np.where(B >= 0.0, disc, -disc))
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(A > 0, Q / A, 0.0)
        t2 = np.where(Q != 0, C / Q, 0.0)
    t = np.where(inside_a, np.maximum(t1, t2), np.minimum(t1, t2))
    return np.clip(t, 0.0, 1.0)


def cylindrical_sections(
    mesh: Mesh,
    radii_mm: Sequence[float] | np.ndarray,
    axis_point: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0),
    axis_dir: Sequence[float] | np.ndarray = (1.0, 0.0, 0.0),
) -> list[Section]:
    """Sections of ``mesh`` by the cylinders of radii ``radii_mm`` about an axis.

    Args:
        mesh: the triangle mesh (mm).
        radii_mm: (M,) positive radii.
        axis_point, axis_dir: a point of the axis and its direction (normalised here).

    Returns:
        one :class:`Section` (kind ``"cylinder"``, ``value_mm`` = r) per radius; the
        polylines are in mesh coordinates and lie on the cylinder.
    """
    V, F = check_section_mesh(mesh)
    a = unit_vector(axis_dir, "axis direction")
    o = point3(axis_point, "axis point")
    radii = np.asarray(radii_mm, dtype=np.float64).reshape(-1)
    if not np.isfinite(radii).all() or (radii <= 0).any():
        raise ParameterError(f"section radii must be positive and finite, got {radii}")
    rel = V - o
    q = rel - np.outer(rel @ a, a)
    rho2 = np.einsum("ij,ij->i", q, q)
    r_tri = rho2[F]
    # A triangle's radius range is not spanned by its vertices' alone (an edge can pass
    # nearer the axis), but a sign change needs vertices on both sides, so this suffices.
    tmin, tmax = r_tri.min(axis=1), r_tri.max(axis=1)
    tol = merge_tolerance(V)
    out = []
    for r in radii.tolist():  # one vectorised cut per radius
        r2 = r * r
        cand = F[(tmin < r2) & (tmax >= r2)]
        edges, segs = crossed_edges(cand, rho2 >= r2, V.shape[0])
        if edges.shape[0]:
            ia, ib = edges[:, 0], edges[:, 1]
            t = _edge_roots(q[ia], q[ib], r, rho2[ia] < r2)
            pts = V[ia] + t[:, None] * (V[ib] - V[ia])
            lines, flags = polylines_from_chains(pts, chain_segments(segs, edges.shape[0]), tol)
        else:
            lines, flags = [], []
        out.append(Section("cylinder", float(r), lines, flags, a.copy(), o.copy()))
    return out


def cylindrical_section(mesh: Mesh, radius_mm: float, axis_point=(0.0, 0.0, 0.0),
                        axis_dir=(1.0, 0.0, 0.0)) -> Section:
    """One cylindrical section (see :func:`cylindrical_sections`)."""
    return cylindrical_sections(mesh, [radius_mm], axis_point, axis_dir)[0]


def polar_coordinates(points: np.ndarray, T_world_prop: np.ndarray) -> np.ndarray:
    """(K, 3) (x, r, θ) of world points in the propeller frame (θ from +y to +z)."""
    p = transform_points(invert_rigid(np.asarray(T_world_prop, dtype=np.float64)),
                         np.asarray(points, dtype=np.float64).reshape(-1, 3))
    return np.stack([p[:, 0], np.hypot(p[:, 1], p[:, 2]), np.arctan2(p[:, 2], p[:, 1])], 1)


def unroll(points: np.ndarray, T_world_prop: np.ndarray, radius_mm: float,
           theta_ref_rad: float = 0.0) -> np.ndarray:
    """(K, 2) expanded coordinates ``(u, x) = (r (θ − θ_ref), x)`` of a polyline (K, 3)
    on the cylinder of ``radius_mm`` (module doc); θ − θ_ref starts in (−π, π] and is
    unwrapped along the polyline."""
    if not (np.isfinite(radius_mm) and radius_mm > 0):
        raise ParameterError(f"radius must be positive, got {radius_mm}")
    xrt = polar_coordinates(points, T_world_prop)
    th = np.unwrap(xrt[:, 2] - theta_ref_rad)
    th -= 2.0 * np.pi * np.round(th[0] / (2.0 * np.pi))
    return np.stack([radius_mm * th, xrt[:, 0]], axis=1)


def wrap(ux: np.ndarray, T_world_prop: np.ndarray, radius_mm: float,
         theta_ref_rad: float = 0.0) -> np.ndarray:
    """Inverse of :func:`unroll`: (K, 2) expanded coordinates back to (K, 3) world points."""
    ux = np.asarray(ux, dtype=np.float64).reshape(-1, 2)
    th = ux[:, 0] / radius_mm + theta_ref_rad
    p = np.stack([ux[:, 1], radius_mm * np.cos(th), radius_mm * np.sin(th)], 1)
    return transform_points(np.asarray(T_world_prop, dtype=np.float64), p)
