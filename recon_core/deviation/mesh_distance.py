"""Signed distances of points to a triangle mesh (a reference model as STL / OBJ).

Closest triangle: Open3D ``RaycastingScene.compute_closest_points`` (float32, on
vertices shifted to their bounding-box centre). The closest point on that
triangle is then recomputed in float64 (Ericson, *Real-Time Collision Detection*
§5.1.5, vectorised), which also tells whether it lies inside the face, on an edge
or on a vertex.

Sign: Open3D's signed distance counts ray crossings (parity), which is wrong for
open shells (a hull without its deck, a blade). We sign by the angle-weighted
pseudo-normal of the closest feature instead (Bærentzen & Aanæs, "Signed distance
computation using the angle weighted pseudonormal", IEEE TVCG 11(3), 2005): the
face normal inside a face, the sum of the two face normals on an edge, the
angle-weighted sum of the incident face normals on a vertex. With a consistently
oriented mesh, d > 0 on the side the triangles' normals (right-hand rule) face.

The float32 query can pick a triangle whose distance exceeds the closest one's
by float32 rounding (~6e-8 of the coordinates, 5e-3 mm on a 150 m hull), and by
up to ~0.2 mm next to sliver triangles: there every triangle around the chosen
one is re-tested in float64.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..types import Mesh

FACE, EDGE, VERTEX = 0, 1, 2


@dataclass(frozen=True, eq=False)
class MeshProjection:
    """Per point (N,): signed ``distance``, ``foot`` (N, 3), ``triangle`` index,
    ``feature`` (0 face, 1 edge, 2 vertex), ``normal`` (N, 3) the unit pseudo-normal
    used for the sign, ``on_boundary`` (the foot lies on a boundary edge or vertex
    of the mesh) and ``tangential_mm`` (how far P lies beyond that boundary, in the
    triangle's plane; ~0 for feet inside a face)."""

    distance: np.ndarray
    foot: np.ndarray
    triangle: np.ndarray
    feature: np.ndarray
    normal: np.ndarray
    on_boundary: np.ndarray
    tangential_mm: np.ndarray


def _check(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    V = np.asarray(mesh.vertices, dtype=np.float64)
    T = np.asarray(mesh.triangles)
    if V.ndim != 2 or V.shape[1] != 3 or len(V) < 3 or not np.all(np.isfinite(V)):
        raise ParameterError(f"mesh vertices must be finite (V >= 3, 3), got {V.shape}")
    if T.ndim != 2 or T.shape[1] != 3 or len(T) == 0 or not np.issubdtype(T.dtype, np.integer):
        raise ParameterError(f"mesh triangles must be integer (F >= 1, 3), got {T.shape} {T.dtype}")
    if T.min() < 0 or T.max() >= len(V):
        raise ParameterError("mesh triangle indices out of range")
    return V, T.astype(np.int64)


@dataclass(frozen=True, eq=False)
class _Topology:
    face_normal: np.ndarray  # (F, 3) unit
    edge_of: np.ndarray  # (F, 3) edge id of local edges (v0 v1), (v1 v2), (v2 v0)
    edge_normal: np.ndarray  # (E, 3) unit
    edge_boundary: np.ndarray  # (E,) bool, one incident face
    vertex_normal: np.ndarray  # (V, 3) unit, angle weighted
    vertex_boundary: np.ndarray  # (V,) bool


def _unit(x: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(x, axis=-1, keepdims=True)
    return np.divide(x, n, out=np.zeros_like(x), where=n > 0)


def _topology(V: np.ndarray, T: np.ndarray) -> _Topology:
    p = V[T]  # (F, 3, 3)
    fn = _unit(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]))
    e = np.stack([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]], axis=1).reshape(-1, 2)
    e.sort(axis=1)
    _, edge_id, counts = np.unique(e, axis=0, return_inverse=True, return_counts=True)
    edge_id = edge_id.reshape(-1)
    n_e = len(counts)
    fn3 = np.repeat(fn, 3, axis=0)
    en = np.stack([np.bincount(edge_id, fn3[:, c], minlength=n_e) for c in range(3)], axis=1)
    # interior angles at the three corners
    ang = np.empty((len(T), 3))
    for k in range(3):
        a = _unit(p[:, (k + 1) % 3] - p[:, k])
        b = _unit(p[:, (k + 2) % 3] - p[:, k])
        ang[:, k] = np.arccos(np.clip(np.einsum("ij,ij->i", a, b), -1.0, 1.0))
    vid = T.reshape(-1)
    w = ang.reshape(-1, 1) * fn3
    vn = np.stack([np.bincount(vid, w[:, c], minlength=len(V)) for c in range(3)], axis=1)
    boundary_e = counts == 1
    vb = np.zeros(len(V), dtype=bool)
    vb[np.unique(e[boundary_e[edge_id]])] = True
    return _Topology(fn, edge_id.reshape(-1, 3), _unit(en), boundary_e, _unit(vn), vb)


def closest_on_triangles(
    P: np.ndarray, A: np.ndarray, B: np.ndarray, C: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest points on triangles ABC (Ericson §5.1.5), all (N, 3) float64.

    Returns (foot (N, 3), feature (N,) 0/1/2 face/edge/vertex, which (N,) the local
    vertex 0..2 for a vertex, the local edge 0 (AB), 1 (BC), 2 (CA) for an edge).
    """

    def dot(x, y):
        return np.einsum("ij,ij->i", x, y)

    ab, ac, ap = B - A, C - A, P - A
    bp, cp = P - B, P - C
    d1, d2 = dot(ab, ap), dot(ac, ap)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    vc = d1 * d4 - d3 * d2
    vb = d5 * d2 - d1 * d6
    va = d3 * d6 - d5 * d4
    with np.errstate(divide="ignore", invalid="ignore"):
        t_ab = d1 / (d1 - d3)
        t_ac = d2 / (d2 - d6)
        t_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        den = va + vb + vc
        fv, fw = vb / den, vc / den
    # Ericson's tests in his order; the first that holds wins
    conds = [
        (d1 <= 0) & (d2 <= 0),  # vertex A
        (d3 >= 0) & (d4 <= d3),  # vertex B
        (vc <= 0) & (d1 >= 0) & (d3 <= 0),  # edge AB
        (d6 >= 0) & (d5 <= d6),  # vertex C
        (vb <= 0) & (d2 >= 0) & (d6 <= 0),  # edge CA
        (va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0),  # edge BC
    ]
    region = np.select(conds, [1, 2, 3, 4, 5, 6], default=0)
    # every candidate is formed and np.select keeps one: the NaNs of the branches not
    # taken (a degenerate triangle's zero denominators) are never used
    with np.errstate(invalid="ignore"):
        feet = [
            A + fv[:, None] * ab + fw[:, None] * ac,
            A,
            B,
            A + t_ab[:, None] * ab,
            C,
            A + t_ac[:, None] * ac,
            B + t_bc[:, None] * (C - B),
        ]
    foot = np.select([region[:, None] == k for k in range(7)], feet)
    feature = np.array([FACE, VERTEX, VERTEX, EDGE, VERTEX, EDGE, EDGE])[region]
    which = np.array([0, 0, 1, 0, 2, 2, 1])[region]
    # degenerate triangles give non-finite candidates: fall back to the nearest vertex
    bad = ~np.all(np.isfinite(foot), axis=1)
    if np.any(bad):
        cand = np.stack([A[bad], B[bad], C[bad]], axis=1)
        k = np.argmin(np.linalg.norm(cand - P[bad, None], axis=2), axis=1)
        foot[bad] = cand[np.arange(len(k)), k]
        feature[bad] = VERTEX
        which[bad] = k
    return foot, feature, which


def _recheck_slivers(
    P: np.ndarray,
    V: np.ndarray,
    T: np.ndarray,
    tri: np.ndarray,
    foot: np.ndarray,
    feature: np.ndarray,
    which: np.ndarray,
    min_aspect: float = 0.05,
) -> None:
    """Re-test, in float64, every triangle around the chosen one where a sliver is near.

    Open3D's float32 closest point is off by up to ~0.2 mm on sliver triangles (min
    altitude < ``min_aspect`` x longest edge; fan-triangulated OBJ polygons have many),
    enough to pick the wrong one of two neighbours. For points whose triangle touches a
    vertex of a sliver, all triangles around its three vertices are tried (in place).
    """
    p = V[T]
    edges = np.linalg.norm(p - p[:, [1, 2, 0]], axis=2)
    longest = edges.max(axis=1)
    area2 = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    sliver = area2 < 2.0 * min_aspect * longest * longest
    near = np.zeros(len(V), dtype=bool)
    near[T[sliver].ravel()] = True
    pts = np.flatnonzero(near[T[tri]].any(axis=1))
    if pts.size == 0:
        return
    # vertex -> incident triangles (CSR), then every point's candidates around 3 vertices
    order = np.argsort(T.ravel(), kind="stable")
    tri_of = order // 3
    start = np.searchsorted(T.ravel()[order], np.arange(len(V) + 1))
    verts = T[tri[pts]].ravel()  # (3 m,)
    counts = start[verts + 1] - start[verts]
    owner = np.repeat(np.repeat(np.arange(pts.size), 3), counts)
    first = np.repeat(start[verts], counts)
    offs = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    cand = tri_of[first + offs]
    q = P[pts][owner]
    f_c, feat_c, which_c = closest_on_triangles(q, V[T[cand, 0]], V[T[cand, 1]], V[T[cand, 2]])
    dist = np.linalg.norm(q - f_c, axis=1)
    best = np.lexsort((dist, owner))
    keep = best[np.r_[True, owner[best][1:] != owner[best][:-1]]]
    k = pts[owner[keep]]
    tri[k], foot[k], feature[k], which[k] = cand[keep], f_c[keep], feat_c[keep], which_c[keep]


def project_on_mesh(points: np.ndarray, mesh: Mesh) -> MeshProjection:
    """Closest points and pseudo-normal signed distances of ``points`` (N, 3) on ``mesh``."""
    import open3d as o3d

    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0 or not np.all(np.isfinite(pts)):
        raise ParameterError(f"points must be a finite, non-empty (N, 3) array, got {pts.shape}")
    V, T = _check(mesh)
    shift = 0.5 * (V.min(axis=0) + V.max(axis=0))
    Vl, Pl = V - shift, pts - shift
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(
        o3d.core.Tensor(Vl.astype(np.float32)), o3d.core.Tensor(T.astype(np.uint32))
    )
    ans = scene.compute_closest_points(o3d.core.Tensor(Pl.astype(np.float32)))
    tri = ans["primitive_ids"].numpy().astype(np.int64)
    if np.any(tri >= len(T)):
        raise ParameterError("closest-point query found no triangle for some points")
    topo = _topology(V, T)
    A, B, C = (Vl[T[tri, k]] for k in range(3))
    foot, feature, which = closest_on_triangles(Pl, A, B, C)
    _recheck_slivers(Pl, Vl, T, tri, foot, feature, which)
    normal = topo.face_normal[tri].copy()
    on_e = feature == EDGE
    eid = topo.edge_of[tri[on_e], which[on_e]]
    normal[on_e] = topo.edge_normal[eid]
    on_v = feature == VERTEX
    vid = T[tri[on_v], which[on_v]]
    normal[on_v] = topo.vertex_normal[vid]
    boundary = np.zeros(len(pts), dtype=bool)
    boundary[on_e] = topo.edge_boundary[eid]
    boundary[on_v] = topo.vertex_boundary[vid]
    diff = Pl - foot
    full = np.linalg.norm(diff, axis=1)
    s = np.einsum("ij,ij->i", diff, normal)
    fn = topo.face_normal[tri]
    dn = np.einsum("ij,ij->i", diff, fn)
    tangential = np.sqrt(np.maximum(full * full - dn * dn, 0.0))
    tangential[~boundary] = 0.0
    return MeshProjection(
        distance=np.where(s < 0, -full, full),
        foot=foot + shift,
        triangle=tri,
        feature=feature.astype(np.int8),
        normal=normal,
        on_boundary=boundary,
        tangential_mm=tangential,
    )
