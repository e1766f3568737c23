"""Starting parameters for the projection: closest points on a tessellation.

Each patch is tessellated on a parameter grid refined per knot span (so that
dense knots get dense triangles), all patches go into one Open3D
``RaycastingScene``, and ``compute_closest_points`` returns for every scan point
the closest triangle, its patch (geometry id) and the barycentric coordinates
(a, b) of the closest point, ``q = (1 - a - b) q0 + a q1 + b q2``. The same
weights applied to the vertices' (u, v) give the seed parameters, off the exact
foot point by about the tessellation's chord error; Newton's method
(:mod:`.project`) takes it from there (DESIGN.md §6: ~0.35 s for 1 M points on
200 k triangles, against 10 s for 5 Gauss-Newton steps from a k-d tree seed).

Open3D's scene is float32: vertices and queries are shifted to a local origin
first, and only the triangle and the weights are used, never the float32 point.
Open3D objects stay in this module.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .evaluate import PatchEvaluator


@dataclass(frozen=True, eq=False)
class Tessellation:
    """Triangles of one patch on a parameter grid, in the evaluator's shifted frame.

    vertices (V, 3) float64, triangles (F, 3) int64, uv (V, 2) float64,
    chord_error_mm: largest distance, at the triangles' centroids, between the
    triangle and the surface (an estimate of how far off a seed can be).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    uv: np.ndarray
    chord_error_mm: float


def _param_grid(knots: np.ndarray, degree: int, per_span: int) -> np.ndarray:
    """Parameters: ``per_span`` equal steps inside every non-empty knot span."""
    k = np.unique(knots[degree : len(knots) - degree])
    steps = np.linspace(0.0, 1.0, per_span + 1)[:-1]
    grid = (k[:-1, None] + (k[1:] - k[:-1])[:, None] * steps[None, :]).ravel()
    return np.r_[grid, k[-1]]


def tessellate(ev: PatchEvaluator, per_span_u: int, per_span_v: int) -> Tessellation:
    """Grid tessellation of one patch (two triangles per parameter cell)."""
    gu = _param_grid(ev.knots_u, ev.pu, per_span_u)
    gv = _param_grid(ev.knots_v, ev.pv, per_span_v)
    U, V = np.meshgrid(gu, gv, indexing="ij")
    uv = np.stack([U.ravel(), V.ravel()], axis=1)
    verts = ev.evaluate(uv[:, 0], uv[:, 1], 0)[0].T.copy()
    nu, nv = len(gu), len(gv)
    i, j = np.meshgrid(np.arange(nu - 1), np.arange(nv - 1), indexing="ij")
    a = (i * nv + j).ravel()
    b, c, d = a + nv, a + 1, a + nv + 1
    # counter-clockwise in (u, v): the triangle normals follow S_u x S_v
    tris = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])
    cen_uv = uv[tris].mean(axis=1)
    cen_s = ev.evaluate(cen_uv[:, 0], cen_uv[:, 1], 0)[0].T
    chord = float(np.max(np.linalg.norm(verts[tris].mean(axis=1) - cen_s, axis=1)))
    return Tessellation(verts, tris.astype(np.int64), uv, chord)


def tessellate_all(evs: list[PatchEvaluator], triangle_budget: int) -> list[Tessellation]:
    """Tessellate every patch with the same subdivisions per knot span, ~budget in all."""
    if triangle_budget < 8 * len(evs):
        raise ParameterError(
            f"triangle budget {triangle_budget} is too small for {len(evs)} patches"
        )
    spans = [
        (
            len(np.unique(e.knots_u[e.pu : len(e.knots_u) - e.pu])) - 1,
            len(np.unique(e.knots_v[e.pv : len(e.knots_v) - e.pv])) - 1,
        )
        for e in evs
    ]
    cells = sum(su * sv for su, sv in spans)
    per_span = max(1, int(np.sqrt(triangle_budget / (2.0 * cells))))
    return [tessellate(e, per_span, per_span) for e in evs]


@dataclass(frozen=True, eq=False)
class Seeds:
    """patch (N,) int64 index into the tessellation list, uv (N, 2) float64."""

    patch: np.ndarray
    uv: np.ndarray


def closest_on_tessellations(points: np.ndarray, tessellations: list[Tessellation]) -> Seeds:
    """Seed patch and (u, v) of every point: the closest tessellated triangle.

    ``points`` (N, 3) float64 in the evaluators' shifted frame.
    """
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    gid_to_patch: dict[int, int] = {}
    for k, tess in enumerate(tessellations):
        gid = scene.add_triangles(
            o3d.core.Tensor(tess.vertices.astype(np.float32)),
            o3d.core.Tensor(tess.triangles.astype(np.uint32)),
        )
        gid_to_patch[int(gid)] = k
    query = o3d.core.Tensor(np.ascontiguousarray(points, dtype=np.float32))
    ans = scene.compute_closest_points(query)
    gids = ans["geometry_ids"].numpy().astype(np.int64)
    prim = ans["primitive_ids"].numpy().astype(np.int64)
    bary = ans["primitive_uvs"].numpy().astype(np.float64)  # (a, b) of q1, q2
    lut = np.full(max(gid_to_patch) + 1, -1, dtype=np.int64)
    for gid, k in gid_to_patch.items():
        lut[gid] = k
    if np.any(gids > len(lut) - 1):
        raise ParameterError("tessellation query returned no triangle for some points")
    patch = lut[gids]
    a, b = bary[:, 0], bary[:, 1]
    if len(tessellations) == 1:
        return Seeds(patch, _interpolate_uv(tessellations[0], prim, a, b))
    uv = np.empty((len(points), 2))
    for k, tess in enumerate(tessellations):
        sel = np.flatnonzero(patch == k)
        uv[sel] = _interpolate_uv(tess, prim[sel], a[sel], b[sel])
    return Seeds(patch, uv)


def _interpolate_uv(tess: Tessellation, prim: np.ndarray, a: np.ndarray, b: np.ndarray):
    """(1 - a - b) uv0 + a uv1 + b uv2 of the triangles ``prim``, (n, 2)."""
    tri = tess.triangles[prim]
    uv0, uv1, uv2 = tess.uv[tri[:, 0]], tess.uv[tri[:, 1]], tess.uv[tri[:, 2]]
    return uv0 + a[:, None] * (uv1 - uv0) + b[:, None] * (uv2 - uv0)
