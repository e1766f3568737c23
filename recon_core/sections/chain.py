"""Mesh ∩ level set → segments → ordered polylines.

Cutting (the classic marching-triangles step, e.g. Botsch et al., *Polygon Mesh
Processing*, 2010, §7.1): a scalar field ``f`` at the vertices (signed plane distance,
or ``|radial|² − r²`` for a cylinder) marks each vertex above (``f >= 0``) or below the
level set. A triangle whose vertices are not all on one side has exactly two sides with
a sign change; its piece of the section is the segment between the crossing points on
those two sides. A crossing point is keyed by the *undirected* mesh edge, so the two
triangles sharing an edge share the point: the segments form a graph whose nodes are
crossed edges, of degree 2 inside a manifold mesh and 1 on its boundary. A vertex
exactly on the level set counts as above (symbolic perturbation): no triangle is cut
twice and the section passes through that vertex.

Chaining: the node graph is built with numpy (degree, two neighbour slots per node);
nodes of degree > 2 (non-manifold edges) are split so that every chain stays simple.
The walk that orders each chain visits every *segment* once in Python (sections have
thousands of segments, not millions), starting from the open ends and then from the
nodes left over, which lie on closed loops.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError


def crossed_edges(
    triangles: np.ndarray, above: np.ndarray, n_vertices: int
) -> tuple[np.ndarray, np.ndarray]:
    """Crossed edges of the triangles and the segment of every cut triangle.

    Args:
        triangles: (F, 3) int64 (only these are cut: pass the candidates).
        above: (V,) bool, ``f >= 0`` at every vertex.
        n_vertices: V.

    Returns:
        edges (E, 2) int64 vertex pairs ``i < j`` with ``above[i] != above[j]``;
        segments (S, 2) int64 indices into ``edges``, one per cut triangle.
    """
    if triangles.shape[0] == 0:
        return np.zeros((0, 2), np.int64), np.zeros((0, 2), np.int64)
    a = triangles
    b = np.roll(triangles, -1, axis=1)  # sides v0v1, v1v2, v2v0
    cross = above[a] != above[b]
    cut = cross.any(axis=1)
    rows, cols = np.nonzero(cross[cut])  # exactly two sides per cut triangle, row-major
    ta, tb = a[cut][rows, cols], b[cut][rows, cols]
    lo, hi = np.minimum(ta, tb), np.maximum(ta, tb)
    keys, inverse = np.unique(lo * np.int64(n_vertices) + hi, return_inverse=True)
    edges = np.stack([keys // n_vertices, keys % n_vertices], axis=1)
    return edges, inverse.reshape(-1, 2).astype(np.int64)


def _split_high_degree(segments: np.ndarray, n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """Give every segment end at a node of degree > 2 its own copy of the node.

    Returns the new segments and (n_new_nodes,) the original node of every node."""
    deg = np.bincount(segments.ravel(), minlength=n_nodes)
    origin = np.arange(n_nodes)
    high = deg[segments] > 2
    if not high.any():
        return segments, origin
    seg = segments.copy()
    k = int(high.sum())
    new_ids = n_nodes + np.arange(k)
    origin = np.concatenate([origin, seg[high]])
    seg[high] = new_ids
    return seg, origin


def chain_segments(segments: np.ndarray, n_nodes: int) -> list[tuple[np.ndarray, bool]]:
    """Order the segments of a node graph into simple chains.

    Args:
        segments: (S, 2) int node pairs (undirected; duplicates and self-loops dropped).
        n_nodes: number of nodes.

    Returns:
        one ``(nodes (K,) int64, closed)`` per chain: the node sequence (a closed chain
        lists each node once; its last node joins its first) and whether it closes.
    """
    seg = np.asarray(segments, dtype=np.int64).reshape(-1, 2)
    if seg.size and (seg.min() < 0 or seg.max() >= n_nodes):
        raise ParameterError(f"segment node ids outside 0..{n_nodes - 1}")
    seg = seg[seg[:, 0] != seg[:, 1]]
    if seg.shape[0] == 0:
        return []
    lo, hi = np.minimum(seg[:, 0], seg[:, 1]), np.maximum(seg[:, 0], seg[:, 1])
    key = np.unique(lo * np.int64(n_nodes) + hi)  # integer keys: far faster than axis=0
    seg = np.stack([key // n_nodes, key % n_nodes], axis=1)
    seg, origin = _split_high_degree(seg, n_nodes)
    n = origin.shape[0]
    ends = np.concatenate([seg[:, 0], seg[:, 1]])
    partner = np.concatenate([seg[:, 1], seg[:, 0]])
    order = np.argsort(ends, kind="stable")
    ends, partner = ends[order], partner[order]
    first = np.searchsorted(ends, ends, side="left")
    slot = np.arange(ends.shape[0]) - first  # 0 or 1 (degree <= 2 after the split)
    nb = np.full((n, 2), -1, dtype=np.int64)
    nb[ends, slot] = partner
    deg = (nb >= 0).sum(axis=1)
    starts = np.concatenate([np.flatnonzero(deg == 1), np.flatnonzero(deg == 2)])

    nb0, nb1 = nb[:, 0].tolist(), nb[:, 1].tolist()
    visited = bytearray(n)
    chains: list[tuple[np.ndarray, bool]] = []
    for st in starts.tolist():  # one pass per chain; the inner walk is per segment
        if visited[st]:
            continue
        path = [st]
        visited[st] = 1
        prev, cur, closed = -1, st, False
        while True:
            a, b = nb0[cur], nb1[cur]
            if a >= 0 and a != prev and not visited[a]:
                nxt = a
            elif b >= 0 and b != prev and not visited[b]:
                nxt = b
            else:
                closed = len(path) > 2 and st in (a, b)
                break
            path.append(nxt)
            visited[nxt] = 1
            prev, cur = cur, nxt
        chains.append((origin[np.asarray(path, dtype=np.int64)], closed))
    return chains


def polylines_from_chains(
    points: np.ndarray, chains: list[tuple[np.ndarray, bool]], tol_mm: float
) -> tuple[list[np.ndarray], list[bool]]:
    """(K, 3) polylines of node positions; consecutive points closer than ``tol_mm``
    (a section through a mesh vertex meets it from several edges) are merged; a closed
    chain repeats its first point at the end; chains of fewer than 2 points are dropped."""
    lines, flags = [], []
    for nodes, closed in chains:
        p = points[nodes]
        if closed:
            p = np.concatenate([p, p[:1]])
        if p.shape[0] > 1:
            step = np.linalg.norm(np.diff(p, axis=0), axis=1)
            keep = np.concatenate([[True], step > tol_mm])
            if closed:  # keep the exact closing point, drop a duplicate before it
                keep[-1] = True
                if p.shape[0] > 2 and step[-1] <= tol_mm:
                    keep[-2] = False
            p = p[keep]
        if closed and p.shape[0] < 4:
            continue
        if p.shape[0] < 2:
            continue
        lines.append(p)
        flags.append(bool(closed))
    return lines, flags
