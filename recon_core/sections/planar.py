"""Planar sections of a mesh: stations (x = const), waterlines (z = const), buttocks
(y = const) and general planes ``n · (p − o) = offset``.

Per plane (vectorised over the triangles): signed vertex distances
``d = n · (p − o) − offset``, the triangles whose distance range spans zero, their
crossed edges and segments (:func:`.chain.crossed_edges`), one point per crossed edge
``p = a + t (b − a)``, ``t = d_a / (d_a − d_b)`` (exact on the mesh: the linear
interpolation of a linear function along a straight edge), then the chaining of
:mod:`.chain`. The distances are computed once for all planes sharing a normal.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ParameterError
from ..types import Mesh
from .chain import chain_segments, crossed_edges, polylines_from_chains
from .section import Section, check_section_mesh, point3, unit_vector

_AXES = {"station": np.array([1.0, 0.0, 0.0]), "buttock": np.array([0.0, 1.0, 0.0]),
         "waterline": np.array([0.0, 0.0, 1.0])}


def merge_tolerance(vertices: np.ndarray) -> float:
    """Distance below which two section points count as one: 1e-9 of the mesh size."""
    return 1e-9 * max(1.0, float(np.ptp(vertices, axis=0).max()))


def section_offsets(lo_mm: float, hi_mm: float, spacing_mm: float, origin_mm: float = 0.0,
                    max_count: int = 10_000) -> np.ndarray:
    """Offsets ``origin + k · spacing`` strictly inside (lo, hi), increasing."""
    if not (np.isfinite(spacing_mm) and spacing_mm > 0):
        raise ParameterError(f"section spacing must be > 0 mm, got {spacing_mm}")
    k0 = int(np.floor((lo_mm - origin_mm) / spacing_mm)) + 1
    k1 = int(np.ceil((hi_mm - origin_mm) / spacing_mm)) - 1
    if k1 - k0 + 1 > max_count:
        raise ParameterError(
            f"spacing {spacing_mm} mm gives {k1 - k0 + 1} sections over {hi_mm - lo_mm:.1f} mm "
            f"(limit {max_count})"
        )
    return origin_mm + spacing_mm * np.arange(k0, k1 + 1, dtype=np.float64)


def plane_sections(
    mesh: Mesh,
    normal: Sequence[float] | np.ndarray,
    offsets_mm: Sequence[float] | np.ndarray | None = None,
    *,
    spacing_mm: float | None = None,
    origin: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0),
    kind: str = "plane",
) -> list[Section]:
    """Sections of ``mesh`` by the planes ``normal · (p − origin) = offset``.

    Args:
        mesh: the triangle mesh (mm).
        normal: (3,) plane normal (normalised here).
        offsets_mm: (M,) plane offsets along the normal; or None with ``spacing_mm``:
            every multiple of the spacing strictly inside the mesh's extent.
        origin: (3,) the point of offset 0.
        kind: the :class:`Section` kind to record (``"station"``, ...).

    Returns:
        one :class:`Section` per offset, in the given order (empty ones included:
        a plane that misses the mesh has no polylines).
    """
    V, F = check_section_mesh(mesh)
    n = unit_vector(normal, "plane normal")
    o = point3(origin, "plane origin")
    h = (V - o) @ n
    if offsets_mm is None:
        if spacing_mm is None:
            raise ParameterError("give the plane offsets or a spacing")
        offs = section_offsets(float(h.min()), float(h.max()), float(spacing_mm))
    else:
        offs = np.asarray(offsets_mm, dtype=np.float64).reshape(-1)
        if not np.isfinite(offs).all():
            raise ParameterError("plane offsets must be finite")
    h_tri = h[F]
    tmin, tmax = h_tri.min(axis=1), h_tri.max(axis=1)
    tol = merge_tolerance(V)
    out = []
    for off in offs.tolist():  # one vectorised cut per plane
        cand = F[(tmin < off) & (tmax >= off)]
        d = h - off
        edges, segs = crossed_edges(cand, d >= 0.0, V.shape[0])
        if edges.shape[0]:
            da, db = d[edges[:, 0]], d[edges[:, 1]]
            t = da / (da - db)
            pts = V[edges[:, 0]] + t[:, None] * (V[edges[:, 1]] - V[edges[:, 0]])
            lines, flags = polylines_from_chains(pts, chain_segments(segs, edges.shape[0]), tol)
        else:
            lines, flags = [], []
        out.append(Section(kind, float(off), lines, flags, n.copy(), o.copy()))
    return out


def _axis_sections(kind: str, mesh: Mesh, values_mm, spacing_mm) -> list[Section]:
    return plane_sections(mesh, _AXES[kind], values_mm, spacing_mm=spacing_mm, kind=kind)


def stations(mesh: Mesh, x_mm=None, *, spacing_mm: float | None = None) -> list[Section]:
    """Sections x = const (the body plan's stations)."""
    return _axis_sections("station", mesh, x_mm, spacing_mm)


def waterlines(mesh: Mesh, z_mm=None, *, spacing_mm: float | None = None) -> list[Section]:
    """Sections z = const (waterlines)."""
    return _axis_sections("waterline", mesh, z_mm, spacing_mm)


def buttocks(mesh: Mesh, y_mm=None, *, spacing_mm: float | None = None) -> list[Section]:
    """Sections y = const (buttock lines)."""
    return _axis_sections("buttock", mesh, y_mm, spacing_mm)
