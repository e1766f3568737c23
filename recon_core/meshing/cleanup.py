"""Mesh clean-up: Taubin smoothing, small components, repair. New Mesh objects out.

* Taubin (1995) "Curve and surface smoothing without shrinkage": each iteration is a
  Laplacian step with λ > 0 then one with μ < −λ, a low-pass filter that does not shrink
  the surface the way repeated Laplacian smoothing does. Open3D's ``filter_smooth_taubin``.
* Small components: triangles connected through shared edges (a triangle-edge incidence
  graph, scipy connected components); components below a triangle count go.
* Repair, in numpy so vertex scalars follow (Open3D loses the vertex map): merge exactly
  coincident vertices, drop triangles with a repeated vertex or zero area, drop
  duplicated triangles (the same vertex set in any order; Open3D keeps a copy of the
  opposite orientation, a double-sided sliver we do not want), make every edge manifold
  (an edge with more than two triangles keeps its two largest, as Open3D's
  ``remove_non_manifold_edges`` does, removing all excess triangles in one pass), drop
  unreferenced vertices.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..errors import MeshingError, ParameterError
from ..types import Mesh
from ._o3d import mesh_arrays, o3d_mesh
from .ops import check_mesh, edge_index, submesh, triangle_areas, vertex_normals


def taubin_smooth(
    mesh: Mesh, iterations: int = 10, lambda_: float = 0.5, mu: float = -0.53
) -> Mesh:
    """Taubin smoothing (module docstring); vertex order, triangles and scalars unchanged."""
    check_mesh(mesh)
    if iterations < 0 or not 0 < lambda_ < 1 or not -1 < mu < 0 or -mu <= lambda_:
        raise ParameterError(
            f"Taubin needs iterations >= 0, 0 < lambda < 1, -1 < mu < -lambda; got {iterations}, {lambda_}, {mu}"
        )
    if iterations == 0 or mesh.n_triangles == 0:
        return mesh
    smoothed = o3d_mesh(mesh).filter_smooth_taubin(
        number_of_iterations=int(iterations), lambda_filter=float(lambda_), mu=float(mu)
    )
    V, _ = mesh_arrays(smoothed)
    if V.shape != mesh.vertices.shape:
        raise MeshingError("Taubin smoothing changed the vertex count")
    return Mesh(
        vertices=V,
        triangles=mesh.triangles.copy(),
        vertex_normals=None if mesh.vertex_normals is None else vertex_normals(V, mesh.triangles),
        vertex_scalars=dict(mesh.vertex_scalars),
    )


def triangle_components(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(F,) component label of each triangle (edge-connected) and (C,) triangles per component."""
    nf = triangles.shape[0]
    if nf == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    edges, tri_edges = edge_index(triangles)
    ne = edges.shape[0]
    rows = np.repeat(np.arange(nf), 3)
    graph = coo_matrix(
        (np.ones(3 * nf, dtype=np.int8), (rows, nf + tri_edges.ravel())), shape=(nf + ne, nf + ne)
    )
    _, labels = connected_components(graph, directed=False)
    _, tri_label = np.unique(labels[:nf], return_inverse=True)
    return tri_label, np.bincount(tri_label)


def remove_small_components_counted(
    mesh: Mesh, min_triangle_fraction: float = 0.01, min_triangles: int | None = None
) -> tuple[Mesh, int]:
    """:func:`remove_small_components` and the number of components removed."""
    check_mesh(mesh)
    if not 0 <= min_triangle_fraction < 1 or (min_triangles is not None and min_triangles < 0):
        raise ParameterError(
            f"need 0 <= min_triangle_fraction < 1 and min_triangles >= 0, got {min_triangle_fraction}, {min_triangles}"
        )
    label, size = triangle_components(mesh.triangles)
    if size.size == 0:
        return mesh, 0
    limit = min_triangles if min_triangles is not None else min_triangle_fraction * mesh.n_triangles
    small = size < limit
    if small.all():  # never remove everything: keep the largest
        small[np.argmax(size)] = False
    return submesh(mesh, keep_triangles=~small[label]), int(small.sum())


def remove_small_components(
    mesh: Mesh, min_triangle_fraction: float = 0.01, min_triangles: int | None = None
) -> Mesh:
    """Drop edge-connected components with fewer than ``min_triangles`` triangles (default:
    ``min_triangle_fraction`` of all triangles). The largest component always stays."""
    return remove_small_components_counted(mesh, min_triangle_fraction, min_triangles)[0]


def repair_counted(mesh: Mesh) -> tuple[Mesh, dict[str, int]]:
    """:func:`repair` and what it removed, by kind."""
    check_mesh(mesh)
    counts: dict[str, int] = {}
    V, F = mesh.vertices, mesh.triangles.astype(np.int64)
    # 1. exactly coincident vertices -> the first of each group
    _, first, inverse = np.unique(V, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    counts["duplicated_vertices"] = int(V.shape[0] - first.size)
    rep = first[inverse]  # representative (original index) of every vertex
    F = rep[F]
    # 2. degenerate: a repeated vertex or zero area
    degenerate = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 0] == F[:, 2])
    degenerate |= triangle_areas(V, F) == 0.0
    counts["degenerate_triangles"] = int(degenerate.sum())
    F = F[~degenerate]
    # 3. duplicated triangles (same vertex set)
    _, first_tri = np.unique(np.sort(F, axis=1), axis=0, return_index=True)
    keep = np.zeros(F.shape[0], dtype=bool)
    keep[first_tri] = True
    counts["duplicated_triangles"] = int((~keep).sum())
    F = F[keep]
    # 4. non-manifold edges: keep the two largest triangles of each edge
    n_nonmanifold = 0
    if F.shape[0]:
        _, tri_edges = edge_index(F)
        area = triangle_areas(V, F)
        e = tri_edges.ravel()
        t = np.repeat(np.arange(F.shape[0]), 3)
        order = np.lexsort((-area[t], e))  # by edge, largest triangle first
        e_sorted = e[order]
        start = np.r_[True, e_sorted[1:] != e_sorted[:-1]]
        group_start = np.maximum.accumulate(np.where(start, np.arange(e.size), 0))
        rank = np.arange(e.size) - group_start
        drop_tri = np.zeros(F.shape[0], dtype=bool)
        drop_tri[t[order][rank >= 2]] = True
        n_nonmanifold = int(np.unique(e_sorted[rank >= 2]).size)
        counts["non_manifold_triangles"] = int(drop_tri.sum())
        F = F[~drop_tri]
    else:
        counts["non_manifold_triangles"] = 0
    counts["non_manifold_edges"] = n_nonmanifold
    before = Mesh(V, F, mesh.vertex_normals, dict(mesh.vertex_scalars))
    # 5. unreferenced vertices (submesh drops every vertex no triangle uses)
    out = submesh(before)
    counts["unreferenced_vertices"] = int(
        V.shape[0] - out.n_vertices - counts["duplicated_vertices"]
    )
    return out, counts


def repair(mesh: Mesh) -> Mesh:
    """Repaired copy of ``mesh`` (module docstring)."""
    return repair_counted(mesh)[0]
