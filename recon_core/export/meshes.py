"""Triangle mesh writers: PLY (binary), STL (binary / ASCII), OBJ, all with numpy.

Each file is assembled as whole arrays (numpy structured records for the binary
formats, one C-level ``%`` formatting pass for the text formats), never a Python
loop per vertex or triangle, and written atomically (temporary file, then
``os.replace``). Coordinates are millimetres; float64 is kept wherever the format
allows it (PLY ``double`` properties, 17 significant digits in OBJ and ASCII STL);
binary STL is float32 by definition (about 1e-3 mm at 10 m from the origin: shift
shipyard coordinates before writing binary STL when that matters).
"""

from __future__ import annotations

import os
import re

import numpy as np

from ..errors import ParameterError
from ..types import Mesh
from ._atomic import atomic_target

__all__ = ["write_mesh_ply", "write_stl", "write_obj"]

_PLY_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_RESERVED = {"x", "y", "z", "nx", "ny", "nz"}


def check_mesh(mesh: Mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(vertices (V, 3) float64, triangles (F, 3) int64, normals or None), validated."""
    verts = np.asarray(mesh.vertices, dtype=float)
    tris = np.asarray(mesh.triangles)
    if verts.ndim != 2 or verts.shape[1] != 3 or len(verts) == 0:
        raise ParameterError(f"mesh vertices must be (V, 3) with V > 0, got {verts.shape}")
    if tris.ndim != 2 or tris.shape[1] != 3:
        raise ParameterError(f"mesh triangles must be (F, 3), got {tris.shape}")
    if len(tris) and not np.issubdtype(tris.dtype, np.integer):
        raise ParameterError(f"mesh triangles must be integers, got {tris.dtype}")
    tris = tris.astype(np.int64, copy=False)
    if not np.all(np.isfinite(verts)):
        raise ParameterError("mesh vertices have non-finite coordinates")
    if len(tris) and (tris.min() < 0 or tris.max() >= len(verts)):
        raise ParameterError(f"triangle indices outside 0..{len(verts) - 1}")
    normals = None
    if mesh.vertex_normals is not None:
        normals = np.asarray(mesh.vertex_normals, dtype=float)
        if normals.shape != verts.shape or not np.all(np.isfinite(normals)):
            raise ParameterError(f"vertex normals must be finite {verts.shape}")
    return verts, tris, normals


def write_mesh_ply(
    path: str | os.PathLike, mesh: Mesh, scalars: dict[str, np.ndarray] | None = None
) -> None:
    """Binary little-endian PLY: vertices (double), normals if present, one ``double``
    property per scalar (``mesh.vertex_scalars`` updated with ``scalars``), faces as
    ``list uchar int``."""
    verts, tris, normals = check_mesh(mesh)
    props = {**mesh.vertex_scalars, **(scalars or {})}
    fields = [("x", "<f8"), ("y", "<f8"), ("z", "<f8")]
    if normals is not None:
        fields += [("nx", "<f8"), ("ny", "<f8"), ("nz", "<f8")]
    for name, values in props.items():
        if not _PLY_NAME.match(name) or name in _RESERVED:
            raise ParameterError(f"scalar name {name!r} is not a usable PLY property name")
        arr = np.asarray(values)
        if arr.shape != (len(verts),):
            raise ParameterError(f"scalar {name!r} has shape {arr.shape}, need ({len(verts)},)")
        fields.append((name, "<f8"))
    if len(verts) > np.iinfo(np.int32).max:
        raise ParameterError("too many vertices for PLY int indices")
    vrec = np.empty(len(verts), dtype=fields)
    vrec["x"], vrec["y"], vrec["z"] = verts.T
    if normals is not None:
        vrec["nx"], vrec["ny"], vrec["nz"] = normals.T
    for name, values in props.items():
        vrec[name] = np.asarray(values, dtype=float)
    frec = np.empty(len(tris), dtype=[("n", "u1"), ("idx", "<i4", (3,))])
    frec["n"] = 3
    frec["idx"] = tris
    header = ["ply", "format binary_little_endian 1.0", "comment hullscan, units mm"]
    header.append(f"element vertex {len(verts)}")
    header += [f"property double {name}" for name, _ in fields]
    header += [f"element face {len(tris)}", "property list uchar int vertex_indices"]
    header.append("end_header")
    with atomic_target(path) as tmp, open(tmp, "wb") as fh:
        fh.write(("\n".join(header) + "\n").encode("ascii"))
        vrec.tofile(fh)
        frec.tofile(fh)


def _facet_normals(verts: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """(F, 3) unit normals by the right-hand rule (componentwise cross product:
    ``np.cross`` is 3-4x slower on millions of rows)."""
    a = verts[tris[:, 0]]
    e1 = verts[tris[:, 1]] - a
    e2 = verts[tris[:, 2]] - a
    n = np.empty_like(e1)
    n[:, 0] = e1[:, 1] * e2[:, 2] - e1[:, 2] * e2[:, 1]
    n[:, 1] = e1[:, 2] * e2[:, 0] - e1[:, 0] * e2[:, 2]
    n[:, 2] = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    length = np.sqrt(np.einsum("nd,nd->n", n, n))[:, None]
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def write_stl(path: str | os.PathLike, mesh: Mesh, binary: bool = True) -> None:
    """STL, binary (float32, 50 bytes per triangle) or ASCII (17 significant digits).

    Facet normals are computed from the triangles' winding (right-hand rule); STL
    has no shared vertices, readers merge them by coordinates.
    """
    verts, tris, _ = check_mesh(mesh)
    if len(tris) == 0:
        raise ParameterError("an STL file needs at least one triangle")
    normals = _facet_normals(verts, tris)
    if binary:
        rec = np.zeros(len(tris), dtype=[("n", "<f4", (3,)), ("v", "<f4", (3, 3)), ("attr", "<u2")])
        rec["n"] = normals
        for k in range(3):  # corner by corner: no (F, 3, 3) float64 temporary
            rec["v"][:, k] = verts[tris[:, k]]
        head = b"hullscan binary STL, units mm".ljust(80, b" ")
        with atomic_target(path) as tmp, open(tmp, "wb") as fh:
            fh.write(head)
            fh.write(np.uint32(len(tris)).tobytes())
            rec.tofile(fh)
        return
    facet = (
        "facet normal %.17g %.17g %.17g\n outer loop\n"
        "  vertex %.17g %.17g %.17g\n  vertex %.17g %.17g %.17g\n"
        "  vertex %.17g %.17g %.17g\n endloop\nendfacet\n"
    )
    data = np.concatenate([normals, verts[tris].reshape(-1, 9)], axis=1)
    body = (facet * len(tris)) % tuple(data.ravel().tolist())
    with atomic_target(path) as tmp, open(tmp, "w", encoding="ascii") as fh:
        fh.write("solid hullscan\n")
        fh.write(body)
        fh.write("endsolid hullscan\n")


def write_obj(path: str | os.PathLike, mesh: Mesh) -> None:
    """Wavefront OBJ: ``v`` (17 significant digits), ``vn`` if normals are present,
    ``f`` with 1-based indices (``a//a`` when normals are written)."""
    verts, tris, normals = check_mesh(mesh)
    parts = ["# hullscan mesh, units mm\n"]
    parts.append(("v %.17g %.17g %.17g\n" * len(verts)) % tuple(verts.ravel().tolist()))
    one = tris + 1
    if normals is not None:
        parts.append(("vn %.17g %.17g %.17g\n" * len(verts)) % tuple(normals.ravel().tolist()))
        faces = np.repeat(one, 2, axis=1)  # a a b b c c
        parts.append(("f %d//%d %d//%d %d//%d\n" * len(tris)) % tuple(faces.ravel().tolist()))
    else:
        parts.append(("f %d %d %d\n" * len(tris)) % tuple(one.ravel().tolist()))
    with atomic_target(path) as tmp, open(tmp, "w", encoding="ascii") as fh:
        fh.writelines(parts)
