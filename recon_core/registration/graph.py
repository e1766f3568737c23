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


def _vote(cands, comp, pose, probes, tol_mm, banned, done, i0, j0, members, placement=None):
    """The candidate that joins comp(i0) and comp(j0) in the best-supported placement.

    All candidates between the two components are grouped by the relative placement
    they imply (agreement within ``tol_mm`` on j0's probes); the placement with the
    largest summed overlap wins, and its best candidate becomes the tree edge. A single
    strong twin then loses to several consistent weaker pairs.

    Several pairs can agree on a wrong placement too: the views of one side of a
    near-symmetric hull all match the other side's views turned by 180 degrees (four
    port-starboard pairs agree), while the right placement hangs on two keel pairs
    whose slides along the hull differ. With ``placement(views, poses) -> float`` (the
    support of a component: the share of each view's points lying on the others, see
    :class:`.refine.Support`), up to ``MAX_PLACEMENTS`` distinct placements are scored
    by the support of the joined component, and one beats the summed-overlap winner
    only by more than 2 %.
    """
    ca, cb = comp[i0], comp[j0]
    group = []
    for c in cands:
        _, i, j, h, T, _ = c
        if (i, j) in done or (i, j, h) in banned:
            continue
        if {comp[i], comp[j]} != {ca, cb}:
            continue
        M = pose[i] @ T @ invert_rigid(pose[j])  # maps comp(j)'s root frame into comp(i)'s
        if comp[i] == cb:
            M = invert_rigid(M)
        group.append((c, M))
    ref_pts = probes[j0] @ pose[j0][:3, :3].T + pose[j0][:3, 3]
    scored = []
    for c, M in group:
        score = sum(c2[0] for c2, M2 in group if _disagreement(M, M2, ref_pts) < tol_mm)
        scored.append((score, c, M))
    scored.sort(key=lambda s: -s[0])  # stable: ties keep the candidates' order
    best = scored[0][1]
    if placement is None:
        return best
    distinct: list[tuple[float, tuple, np.ndarray]] = []
    for sc, c, M in scored:
        if all(_disagreement(M, M2, ref_pts) >= tol_mm for _, _, M2 in distinct):
            distinct.append((sc, c, M))
        if len(distinct) == MAX_PLACEMENTS:
            break
    if len(distinct) < 2:
        return best
    views = members[ca] + members[cb]
    best_s = None
    for _, c, M in distinct:
        poses = [pose[v] for v in members[ca]] + [M @ pose[v] for v in members[cb]]
        s = float(placement(views, poses))
        if best_s is None or s > best_s * 1.02 + 1e-9:
            best, best_s = c, s
    return best


#: distinct placements of a join scored by support (:func:`_vote`)
MAX_PLACEMENTS = 3


def _greedy(n, cands, probes, tol_mm, banned, placement=None):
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
            ov, i, j, h, T, info = _vote(cands, comp, pose, probes, tol_mm, banned, done, i, j,
                                         members, placement)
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
    banned: set[tuple[int, int, int]] | None = None,
    placement=None,
) -> GraphSelection:
    """Consistent spanning forest and loop closures, see the module docstring.

    Args:
        n_views: number of views.
        candidates: (overlap, i, j, hypothesis index, T_i_j (4, 4), information (6, 6))
            with i < j, already filtered by the caller's minimum overlap.
        probes: per view (P, 3) points in its own frame used to measure disagreement.
        tol_mm: a loop closure is consistent when it moves the probes less than this.
        rounds: rounds of the cycle vote (step 3); 0: the greedy forest as it is.
        placement: optional support of a component, ``placement(views, poses)``, that
            decides between distinct placements of a join (:func:`_vote`).
    """
    cands = sorted(candidates, key=lambda c: -c[0])
    banned = set() if banned is None else set(banned)
    for _ in range(max(rounds, 1)):
        comp, pose, edges, rejected, adj, tree_ids, loops, ends = _greedy(
            n_views, cands, probes, tol_mm, banned, placement
        )
        tree_adj = {u: [(v, e) for v, e in lst if edges[e].tree] for u, lst in adj.items()}
        bad = np.zeros(len(edges))
        good = np.zeros(len(edges))
        for (_, ok), (i, j) in zip(loops, ends, strict=True):
            for e in _tree_path(tree_adj, i, j):
                (good if ok else bad)[e] += 1
        worst = [e for e in tree_ids if bad[e] >= 2 and bad[e] > good[e]]
        if not worst or rounds == 0:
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


def _split(sel: GraphSelection, e: Edge) -> set[int]:
    """Views on j's side of tree edge e (the tree without e)."""
    adj: dict[int, list[int]] = {}
    for f in sel.edges:
        if f.tree and f is not e:
            adj.setdefault(f.i, []).append(f.j)
            adj.setdefault(f.j, []).append(f.i)
    side, q = {e.j}, deque([e.j])
    while q:
        u = q.popleft()
        for v in adj.get(u, []):
            if v not in side:
                side.add(v)
                q.append(v)
    return side


def search_configurations(
    n_views: int,
    candidates: list[tuple[float, int, int, int, np.ndarray, np.ndarray]],
    probes: list[np.ndarray],
    tol_mm: float,
    support,
    max_rounds: int = 4,
    exhaustive_up_to: int = 7,
    placement=None,
) -> list[tuple[float, GraphSelection]]:
    """Cycle-consistent selections by *support*, best first (see below).

    Returns the best selection and the distinct runners-up whose support is within 2 %
    of it (near-symmetric objects: the caller refines each and keeps the tightest).

    A symmetric object admits several cycle-consistent configurations: on the Wigley
    hull the views of one side can all be placed, consistently, on the other side
    turned by 180 degrees (their pair overlaps are real, their cycles close). The data
    then tells them apart only by how much of each view the others explain: placed
    right, the keel view is covered on both sides; placed as twins, half of it is
    covered by nothing. ``support(selection) -> float`` scores a selection (the sum
    over views of the share of their points lying on another view of the same
    component); views left out score nothing.

    The search (a local search over placements): a move picks a set B of views,
    forbids every candidate joining B to the other views in their current relative
    placement, and rebuilds greedily, so that B is placed anew by other hypotheses.
    The sets B are the sides of every tree edge and, up to ``exhaustive_up_to`` views,
    every proper subset not holding view 0 (2^(n-1) - 1 moves: the views of one side of
    a hull hang on several tree edges, no single split moves them together). The best
    move is kept while it raises the support by more than 2 %.
    """
    best = select_edges(n_views, candidates, probes, tol_mm, placement=placement)
    best_s = float(support(best))
    seen: list[tuple[float, GraphSelection]] = [(best_s, best)]
    # the forest before the cycle vote: the vote counts loops, not their quality, and
    # two loose hypotheses that agree on a wrong placement can ban the one right link
    # (the sparse propeller: a RANSAC match of quality 0.40 whose loop closes, banned by
    # two principal-axes / FGR hypotheses of quality 0.10); support decides between them
    plain = select_edges(n_views, candidates, probes, tol_mm, rounds=0, placement=placement)
    plain_s = float(support(plain))
    seen.append((plain_s, plain))
    if plain_s > best_s * 1.02 + 1e-9:
        best, best_s = plain, plain_s
    banned: set[tuple[int, int, int]] = set(best.banned)
    subsets: list[set[int]] = []
    if n_views <= exhaustive_up_to:
        for mask in range(1, 2 ** (n_views - 1)):
            subsets.append({k + 1 for k in range(n_views - 1) if mask >> k & 1})
    for _ in range(max_rounds):
        moves = [_split(best, e) for e in best.edges if e.tree] + subsets
        round_best = None
        for side in moves:
            forbid = set()
            for _ov, i, j, h, T, _info in candidates:
                if (i in side) == (j in side):
                    continue
                if best.component[i] != best.component[j] or best.component[i] < 0:
                    continue
                if _disagreement(best.T_root_view[i] @ T, best.T_root_view[j], probes[j]) < tol_mm:
                    forbid.add((i, j, h))
            if not forbid:
                continue
            sel = select_edges(n_views, candidates, probes, tol_mm, banned=banned | forbid,
                               placement=placement)
            s = float(support(sel))
            seen.append((s, sel))
            if s > best_s * 1.02 + 1e-9 and (round_best is None or s > round_best[0]):
                round_best = (s, sel, forbid)
        if round_best is None:
            break
        best_s, best, forbid = round_best
        banned |= forbid
    # distinct runners-up (another placement with nearly the same support), best first
    out: list[tuple[float, GraphSelection]] = []
    for sc, sel in sorted(seen, key=lambda x: -x[0]):
        if sc < 0.98 * best_s:
            break
        key = sel.T_root_view
        if all(max(_disagreement(a, b, probes[k]) for k, (a, b) in enumerate(zip(key, o.T_root_view, strict=True)))
               >= tol_mm or not np.array_equal(sel.component, o.component) for _, o in out):
            out.append((sc, sel))
    return out
