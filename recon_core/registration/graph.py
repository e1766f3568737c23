"""Which pair results to trust: a consistent spanning tree plus loop closures.

Single pair registrations fail where views overlap little, and near-symmetric objects
produce wrong hypotheses that verify well on their own (a hull's 180 degree twin, a
propeller's wrong blade). A wrong relative pose shows up as an *inconsistent cycle*:
composing the pair transforms around a loop of the view graph does not give the
identity. We therefore:

1. rank all verified hypotheses of all pairs (every pair may offer several) by
   overlap;
2. build a spanning forest greedily (Kruskal on overlap; Zahn-style maximum spanning
   tree): a hypothesis joining two components becomes a tree edge, one inside a
   component is a *loop closure* and is accepted only if it agrees with the tree path
   (largest displacement of the view's probe points below ``tol_mm``), else rejected;
   a pair contributes at most one hypothesis;
3. charge every rejected loop to the tree edges on its path; a tree edge contradicted
   by more loops than support it (at least two) is banned and the forest rebuilt
   (a few rounds). This is the cycle-consistency test of Zach, Klopschitz & Pollefeys
   (CVPR 2010, "Disambiguating visual relations using loop constraints") in its
   simplest greedy form.

Poses are ``T_root_view`` per component; the caller picks the reference view.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from ..types import invert_rigid


@dataclass(frozen=True)
class Edge:
    """A chosen relative pose ``T_i_j`` (maps j into i) of pair (i, j)."""

    i: int
    j: int
    T_i_j: np.ndarray
    overlap: float
    information: np.ndarray
    tree: bool
    hypothesis: int


@dataclass(frozen=True)
class GraphSelection:
    """Result of :func:`select_edges`.

    Attributes:
        edges: tree edges and accepted loop closures.
        rejected: (i, j, hypothesis index) candidates found inconsistent.
        component: (n,) int component label per view (-1: no verified edge at all).
        T_root_view: per view (4, 4) pose in its component's root frame.
        banned: (i, j, hypothesis) tree edges banned by the cycle vote.
    """

    edges: tuple[Edge, ...]
    rejected: tuple[tuple[int, int, int], ...]
    component: np.ndarray
    T_root_view: tuple[np.ndarray, ...]
    banned: tuple[tuple[int, int, int], ...]


def _disagreement(T_a: np.ndarray, T_b: np.ndarray, probe: np.ndarray) -> float:
    """Largest displacement (mm) between two poses of the same probe points."""
    D = invert_rigid(T_a) @ T_b
    return float(np.max(np.linalg.norm(probe @ D[:3, :3].T + D[:3, 3] - probe, axis=1)))


def _tree_path(adj: dict[int, list[tuple[int, int]]], a: int, b: int) -> list[int]:
    """Edge ids on the tree path a -> b (breadth-first)."""
    prev: dict[int, tuple[int, int]] = {a: (-1, -1)}
    q = deque([a])
    while q:
        u = q.popleft()
        if u == b:
            break
        for v, e in adj.get(u, []):
            if v not in prev:
                prev[v] = (u, e)
                q.append(v)
    path = []
    u = b
    while u != a and u in prev:
        u, e = prev[u]
        path.append(e)
    return path


def _greedy(n, cands, probes, tol_mm, banned):
    comp = list(range(n))
    members = {k: [k] for k in range(n)}
    pose = [np.eye(4) for _ in range(n)]
    edges: list[Edge] = []
    rejected: list[tuple[int, int, int]] = []
    done: set[tuple[int, int]] = set()
    adj: dict[int, list[tuple[int, int]]] = {}
    tree_ids: list[int] = []
    loops: list[tuple[int, bool]] = []  # (edge-or-candidate index, consistent)
    loop_ends: list[tuple[int, int]] = []
    for ov, i, j, h, T, info in cands:
        if (i, j) in done or (i, j, h) in banned:
            continue
        if comp[i] != comp[j]:
            ci, cj = comp[i], comp[j]
            M = pose[i] @ T @ invert_rigid(pose[j])
            for k in members[cj]:
                pose[k] = M @ pose[k]
                comp[k] = ci
            members[ci] += members.pop(cj)
            adj.setdefault(i, []).append((j, len(edges)))
            adj.setdefault(j, []).append((i, len(edges)))
            tree_ids.append(len(edges))
            edges.append(Edge(i, j, T, ov, info, True, h))
            done.add((i, j))
        else:
            dis = _disagreement(pose[i] @ T, pose[j], probes[j])
            ok = dis < tol_mm
            if ok:
                edges.append(Edge(i, j, T, ov, info, False, h))
                done.add((i, j))
            else:
                rejected.append((i, j, h))
            loops.append((len(edges) - 1 if ok else -1, ok))
            loop_ends.append((i, j))
    return comp, pose, edges, rejected, adj, tree_ids, loops, loop_ends


def select_edges(
    n_views: int,
    candidates: list[tuple[float, int, int, int, np.ndarray, np.ndarray]],
    probes: list[np.ndarray],
    tol_mm: float,
    rounds: int = 4,
) -> GraphSelection:
    """Consistent spanning forest and loop closures, see the module docstring.

    Args:
        n_views: number of views.
        candidates: (overlap, i, j, hypothesis index, T_i_j (4, 4), information (6, 6))
            with i < j, already filtered by the caller's minimum overlap.
        probes: per view (P, 3) points in its own frame used to measure disagreement.
        tol_mm: a loop closure is consistent when it moves the probes less than this.
    """
    cands = sorted(candidates, key=lambda c: -c[0])
    banned: set[tuple[int, int, int]] = set()
    for _ in range(rounds):
        comp, pose, edges, rejected, adj, tree_ids, loops, ends = _greedy(
            n_views, cands, probes, tol_mm, banned
        )
        tree_adj = {u: [(v, e) for v, e in lst if edges[e].tree] for u, lst in adj.items()}
        bad = np.zeros(len(edges))
        good = np.zeros(len(edges))
        for (_, ok), (i, j) in zip(loops, ends, strict=True):
            for e in _tree_path(tree_adj, i, j):
                (good if ok else bad)[e] += 1
        worst = [e for e in tree_ids if bad[e] >= 2 and bad[e] > good[e]]
        if not worst:
            break
        e = max(worst, key=lambda k: bad[k] - good[k])
        banned.add((edges[e].i, edges[e].j, edges[e].hypothesis))
    labels = np.full(n_views, -1, dtype=np.int64)
    linked = {k for ed in edges for k in (ed.i, ed.j)}
    roots = sorted(set(comp))
    for k in range(n_views):
        if k in linked:
            labels[k] = roots.index(comp[k])
    return GraphSelection(
        tuple(edges), tuple(rejected), labels, tuple(pose), tuple(sorted(banned))
    )
