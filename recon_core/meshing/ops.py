"""Mesh operations in numpy: sub-meshes that keep vertex scalars aligned, normals, areas."""

from __future__ import annotations

import numpy as np

from ..errors import MeshingError
from ..types import Mesh


def check_mesh(mesh: Mesh) -> None:
    """Raise MeshingError unless vertices are (V, 3) finite and triangles (F, 3) in range."""
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.triangles)
    if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3:
        raise MeshingError(f"mesh arrays must be (V, 3) and (F, 3), got {V.shape} and {F.shape}")
    if not np.isfinite(V).all():
        raise MeshingError("mesh vertices contain NaN or infinite coordinates")
    if F.size and (F.min() < 0 or F.max() >= V.shape[0]):
        raise MeshingError(f"mesh triangles index outside the {V.shape[0]} vertices")
    for name, s in mesh.vertex_scalars.items():
        if np.asarray(s).shape != (V.shape[0],):
            raise MeshingError(
                f"vertex scalar {name!r} has shape {np.asarray(s).shape}, not ({V.shape[0]},)"
            )


def triangle_areas(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(F,) float64 triangle areas."""
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(V, 3) unit vertex normals: area-weighted sums of the adjacent face normals
    (zero vectors for vertices in no triangle)."""
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    fn = np.cross(b - a, c - a)  # length = 2 × area: area weighting for free
    acc = np.zeros_like(vertices)
    for i in range(3):
        np.add.at(acc, triangles[:, i], fn)
    length = np.linalg.norm(acc, axis=1, keepdims=True)
    return np.divide(acc, length, out=np.zeros_like(acc), where=length > 0)


def submesh(
    mesh: Mesh, keep_vertices: np.ndarray | None = None, keep_triangles: np.ndarray | None = None
) -> Mesh:
    """The mesh restricted to kept triangles whose three vertices are kept; vertices that no
    kept triangle uses are dropped. Normals and vertex scalars follow the vertices."""
    nv, nf = mesh.n_vertices, mesh.n_triangles
    kv = np.ones(nv, dtype=bool) if keep_vertices is None else np.asarray(keep_vertices, dtype=bool)
    kt = (
        np.ones(nf, dtype=bool)
        if keep_triangles is None
        else np.asarray(keep_triangles, dtype=bool)
    )
    tris = mesh.triangles
    kt = kt & kv[tris].all(axis=1)
    tris = tris[kt]
    used = np.zeros(nv, dtype=bool)
    used[tris.ravel()] = True
    new_index = np.cumsum(used) - 1
    return Mesh(
        vertices=mesh.vertices[used],
        triangles=new_index[tris].astype(np.int64),
        vertex_normals=None if mesh.vertex_normals is None else mesh.vertex_normals[used],
        vertex_scalars={k: np.asarray(v)[used] for k, v in mesh.vertex_scalars.items()},
    )


def edge_index(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Undirected edges of the triangles: (E, 2) unique sorted vertex pairs and the (F, 3)
    edge number of each triangle side (sides v0v1, v1v2, v2v0)."""
    sides = np.stack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]], axis=1)
    sides = np.sort(sides.reshape(-1, 2), axis=1)
    edges, inverse = np.unique(sides, axis=0, return_inverse=True)
    return edges, inverse.reshape(-1, 3)
