"""Ball pivoting (Bernardini et al. 1999, Open3D) with radii from the point spacing.

A ball of radius r rolls over the oriented points; three points it touches without
enclosing others make a triangle. It interpolates the points (no smoothing, no invented
surface, holes stay holes) but needs r above the local spacing: we roll balls of
``radii_spacings`` × spacing in turn (default 1, 2, 4), small first, so that sparse
regions are closed by the larger balls without the large ones bridging detail.
"""

from __future__ import annotations

import numpy as np
import open3d as o3d

from ..errors import MeshingError, ParameterError
from ..filtering.report import check_normals, check_points
from ..filtering.spacing import estimate_spacing
from ..types import Mesh
from ._o3d import mesh_arrays, o3d_cloud
from .ops import vertex_normals


def ball_pivoting_radii(
    points: np.ndarray, radii_spacings=(1.0, 2.0, 4.0), spacing_mm: float | None = None
) -> list[float]:
    """Ball radii in mm: ``radii_spacings`` × the point spacing, ascending."""
    if not radii_spacings or any(not r > 0 for r in radii_spacings):
        raise ParameterError(
            f"ball radii must be positive multiples of the spacing, got {radii_spacings}"
        )
    spacing = estimate_spacing(points) if spacing_mm is None else float(spacing_mm)
    return sorted(float(r) * spacing for r in radii_spacings)


def ball_pivoting_mesh(
    points: np.ndarray,
    normals: np.ndarray,
    radii: list[float] | None = None,
    spacing_mm: float | None = None,
) -> Mesh:
    """Ball-pivoting mesh of oriented points; vertices are the input points (all of them,
    including any the balls never reached: :func:`~.cleanup.repair` drops those)."""
    pts = check_points(points, min_points=3)
    nrm = check_normals(normals, pts.shape[0])
    r = (
        ball_pivoting_radii(pts, spacing_mm=spacing_mm)
        if radii is None
        else [float(x) for x in radii]
    )
    if not r or any(not x > 0 for x in r):
        raise ParameterError(f"ball radii must be positive, got {radii}")
    out = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(
        o3d_cloud(pts, nrm), o3d.utility.DoubleVector(sorted(r))
    )
    V, F = mesh_arrays(out)
    if F.shape[0] == 0:
        raise MeshingError(
            f"ball pivoting with radii {sorted(r)} mm made no triangles from {pts.shape[0]} points"
        )
    if V.shape[0] != pts.shape[0]:
        raise MeshingError(
            f"ball pivoting returned {V.shape[0]} vertices for {pts.shape[0]} points"
        )
    vn = vertex_normals(V, F)
    unused = np.linalg.norm(vn, axis=1) == 0
    vn[unused] = nrm[unused]
    # keep the input's orientation: flip triangles whose normals oppose the point normals
    a, b, c = (V[F[:, i]] for i in range(3))
    fn = np.cross(b - a, c - a)
    flip = np.einsum("ij,ij->i", fn, nrm[F].sum(axis=1)) < 0
    F[flip] = F[flip][:, [0, 2, 1]]
    return Mesh(V, F, vertex_normals(V, F) if flip.any() else vn)
