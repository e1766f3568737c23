"""Rhino 3DM files through ``rhino3dm`` (openNURBS): NURBS surfaces and a mesh.

openNURBS stores a knot vector without the two superfluous end knots of *The NURBS
Book*'s clamped form: ``n + p - 1`` values for ``n`` control points of degree ``p``
(order ``p + 1``), so ours is theirs with the first and last value repeated once
more. Control points are set in homogeneous form ``(w x, w y, w z, w)``
(``NurbsSurfacePointList[i, j] = Point4d``, ``GetPoint`` returns the Euclidean
point). The model's unit system is millimetres.

rhino3dm has no bulk setters: control points, knots, mesh vertices and faces are
set one call each (about 4 us per mesh vertex), the only Python loops here.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import rhino3dm as _rhino3dm

from ..bspline import SurfaceArrays
from ..errors import ExportError, ParameterError
from ..types import Mesh
from ._atomic import atomic_target
from ._checks import Patches, check_patches
from .meshes import check_mesh

__all__ = ["write_3dm", "read_3dm_surfaces", "to_rhino_surface", "from_rhino_surface"]

#: rhino3dm's bundled type stubs mark writable properties read-only and its lists
#: as not indexable; the module is used untyped here.
rhino3dm: Any = _rhino3dm


def to_rhino_surface(surf: SurfaceArrays) -> Any:
    """A ``rhino3dm.NurbsSurface`` with the same control points, weights and knots."""
    ctrl = np.asarray(surf.ctrl, dtype=float)
    if ctrl.ndim != 3 or ctrl.shape[2] != 3:
        raise ParameterError(f"ctrl must be (n_u, n_v, 3), got {ctrl.shape}")
    nu, nv, _ = ctrl.shape
    pu, pv = int(surf.degree_u), int(surf.degree_v)
    for knots, n, p, axis in ((surf.knots_u, nu, pu, "u"), (surf.knots_v, nv, pv, "v")):
        if len(knots) != n + p + 1:
            raise ParameterError(f"knots_{axis}: {len(knots)} values, need {n + p + 1}")
    rational = surf.weights is not None
    weights = np.ones((nu, nv)) if surf.weights is None else np.asarray(surf.weights, float)
    if weights.shape != (nu, nv) or np.any(weights <= 0):
        raise ParameterError(f"weights must be ({nu}, {nv}) positive")
    out = rhino3dm.NurbsSurface.Create(3, rational, pu + 1, pv + 1, nu, nv)
    homog = np.concatenate([ctrl * weights[..., None], weights[..., None]], axis=2)
    for i, row in enumerate(homog.tolist()):
        for j, (x, y, z, w) in enumerate(row):
            out.Points[i, j] = rhino3dm.Point4d(x, y, z, w)
    for target, knots in ((out.KnotsU, surf.knots_u), (out.KnotsV, surf.knots_v)):
        for k, val in enumerate(np.asarray(knots, dtype=float)[1:-1].tolist()):
            target[k] = val
    if not out.IsValid:
        raise ExportError("rhino3dm rejects the surface as invalid (knots or points)")
    return out


def from_rhino_surface(srf: Any) -> SurfaceArrays:
    """:class:`SurfaceArrays` of a ``rhino3dm.NurbsSurface`` (end knots restored)."""
    nu, nv = srf.Points.CountU, srf.Points.CountV
    homog = np.array(
        [[tuple(_xyzw(srf.Points[i, j])) for j in range(nv)] for i in range(nu)], dtype=float
    )
    w = homog[..., 3]
    ctrl = homog[..., :3] / w[..., None]
    knots = []
    for klist in (srf.KnotsU, srf.KnotsV):
        inner = np.array([klist[k] for k in range(len(klist))], dtype=float)
        knots.append(np.concatenate([inner[:1], inner, inner[-1:]]))
    return SurfaceArrays(
        degree_u=int(srf.OrderU) - 1,
        degree_v=int(srf.OrderV) - 1,
        knots_u=knots[0],
        knots_v=knots[1],
        ctrl=ctrl,
        weights=w if srf.IsRational else None,
    )


def _xyzw(p: Any) -> tuple[float, float, float, float]:
    return p.X, p.Y, p.Z, p.W


def _rhino_mesh(mesh: Mesh) -> Any:
    verts, tris, normals = check_mesh(mesh)
    out = rhino3dm.Mesh()
    out.Vertices.UseDoublePrecisionVertices = True
    for x, y, z in verts.tolist():
        out.Vertices.Add(x, y, z)
    for a, b, c in tris.tolist():
        out.Faces.AddFace(a, b, c)
    if normals is not None:
        for x, y, z in normals.tolist():
            out.Normals.Add(x, y, z)
    return out


#: triangles of the mesh embedded in a 3DM: rhino3dm adds vertices and faces one Python
#: call at a time (~25 us each) and compresses on write, so a 3 M-triangle scan mesh took
#: 74 s; the full mesh is in mesh.ply / mesh.stl, the 3DM gets a preview of this size.
MAX_3DM_MESH_TRIANGLES = 200_000


def _preview(mesh: Mesh, max_triangles: int) -> Mesh:
    """The mesh, or a vertex-clustered copy of about ``max_triangles`` (Open3D)."""
    verts, tris, _ = check_mesh(mesh)
    if tris.shape[0] <= max_triangles:
        return mesh
    import open3d as o3d

    m = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(verts),
                                  o3d.utility.Vector3iVector(tris.astype(np.int32)))
    # cell edge from the area: a surface of area A in cells of edge c has ~2 A / c^2 triangles
    cell = float(np.sqrt(2.0 * max(m.get_surface_area(), 1e-12) / max_triangles))
    for _ in range(6):
        out = m.simplify_vertex_clustering(cell)
        if len(out.triangles) <= max_triangles:
            break
        cell *= 1.25
    out.remove_degenerate_triangles()
    out.remove_unreferenced_vertices()
    out.compute_vertex_normals()
    return Mesh(vertices=np.asarray(out.vertices, dtype=np.float64),
                triangles=np.asarray(out.triangles, dtype=np.int64),
                vertex_normals=np.asarray(out.vertex_normals, dtype=np.float64))


def write_3dm(
    path: str | os.PathLike,
    patches: Patches,
    mesh: Mesh | None = None,
    *,
    mesh_name: str = "scan_mesh",
    max_mesh_triangles: int = MAX_3DM_MESH_TRIANGLES,
) -> None:
    """A Rhino 3DM model (millimetres): every patch a named ``NurbsSurface`` and, if
    given, the mesh as a named ``Mesh`` object (vertex-clustered to about
    ``max_mesh_triangles`` when it is larger). Written atomically."""
    items = check_patches(patches)
    if Path(path).suffix.lower() != ".3dm":
        raise ParameterError(f"{path}: write_3dm needs a .3dm path")
    model = rhino3dm.File3dm()
    model.Settings.ModelUnitSystem = rhino3dm.UnitSystem.Millimeters
    for name, surf in items:
        attrs = rhino3dm.ObjectAttributes()
        attrs.Name = name
        model.Objects.AddSurface(to_rhino_surface(surf), attrs)
    if mesh is not None:
        attrs = rhino3dm.ObjectAttributes()
        attrs.Name = mesh_name
        model.Objects.AddMesh(_rhino_mesh(_preview(mesh, max_mesh_triangles)), attrs)
    with atomic_target(path) as tmp:
        if not model.Write(tmp, 0):
            raise ExportError(f"{path}: rhino3dm could not write the model")


def read_3dm_surfaces(path: str | os.PathLike) -> list[tuple[str, SurfaceArrays]]:
    """(object name, surface) of every NURBS surface in a 3DM file, in file order."""
    if not Path(path).is_file():
        raise ExportError(f"{path}: no such file")
    model = rhino3dm.File3dm.Read(str(path))
    if model is None:
        raise ExportError(f"{path}: not a readable 3DM file")
    out = []
    for obj in model.Objects:
        geom = obj.Geometry
        if isinstance(geom, rhino3dm.NurbsSurface):
            out.append((obj.Attributes.Name or "", from_rhino_surface(geom)))
    return out
