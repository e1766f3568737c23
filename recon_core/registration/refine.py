"""Poses of one view-graph selection: pose graph, joint refinement, placement support.

The last step of the multi-view method (:mod:`.multiview`, step 4), for one
cycle-consistent selection of pair hypotheses (:mod:`.graph`):

1. the *main component* (most views; ties to the lowest view index), its spanning tree
   composed into poses and smoothed by the pose graph (:mod:`.posegraph`);
2. the joint point-to-plane least squares of :mod:`.joint` in two passes: every pair
   whose fine probes touch (within a coarse voxel), from the coarse voxel down, on a
   quarter of the samples; then the pairs whose verified overlap is real
   (``joint_min_overlap``) on all the fine points, to convergence. Boundary bands are
   left out of both passes, except in pass 2 the bands that fit the other views as
   well as the interior does at the pass-1 poses (:func:`reliable_bands`);
3. **placement support**: at the final poses, the views must be linked to each other
   by pairs with a real overlap (the pass-2 pairs). A view whose share of points on
   other views is below ``fail_fitness``, or that hangs on no such pair, or a group
   of views linked among themselves but not to the rest (the pair hypotheses that
   joined it were not confirmed at the fine level), is **failed and left out**; the
   largest linked group stays (ties: the one holding the lowest view index) and is
   refined again without the others. A group placed where nothing confirms it is
   never merged silently.

:class:`Support` scores a selection for :func:`.graph.search_configurations`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import RegistrationError
from ..types import dot_rows, invert_rigid, transform_points
from .features import PreparedView
from .graph import GraphSelection, _disagreement
from .joint import JointResult, joint_refine
from .parallel import map_ordered
from .posegraph import optimise_pose_graph
from .verify import normals_agree

#: confirmed correspondences that keep a pair of scanner-facing views in the final pass
MIN_SIGNED_CORR = 50


def probe_index(p: PreparedView, m: int = 300) -> np.ndarray:
    """Indices of about m fine points of a view, evenly strided (in scan / voxel order)."""
    n = p.points[-1].shape[0]
    return np.arange(0, n, max(1, n // m))


def probe(p: PreparedView, m: int = 300) -> np.ndarray:
    """About m fine points of a view (:func:`probe_index`)."""
    return p.points[-1][probe_index(p, m)]


class Support:
    """Support of a graph selection: sum over views of the share of their probe points
    that lie on another view of their component (plane distance < v0 / 2, normals within
    60 degrees, in sign where both views face their scanners), see
    :func:`.graph.search_configurations`."""

    def __init__(self, prepared: list[PreparedView], v0: float, threads: int = 1) -> None:
        self.p = prepared
        self.v0 = v0
        self.threads = threads  # over the views of a placement (the sum keeps its order)
        self.trees = list(map_ordered(lambda p: p.tree(), prepared, threads))
        self.probe_idx = [probe_index(p) for p in prepared]

    def __call__(self, sel: GraphSelection) -> float:
        total = 0.0
        for c in set(int(x) for x in sel.component if x >= 0):
            views = [int(k) for k in np.flatnonzero(sel.component == c)]
            total += self.placement(views, [sel.T_root_view[k] for k in views])
        return total

    def placement(self, views: list[int], poses: list[np.ndarray]) -> float:
        """Support of one component: ``views`` at ``poses`` (one frame)."""
        total = 0.0
        for share in map_ordered(lambda a: self._on_others(a, views, poses), range(len(views)),
                                 self.threads):
            total += share
        return total

    def _on_others(self, a: int, views: list[int], poses: list[np.ndarray]) -> float:
        """Share of the probes of ``views[a]`` on the other views (:meth:`placement`)."""
        k = views[a]
        pk = self.p[k]
        ii = self.probe_idx[k]
        pts, nrm = pk.points[-1][ii], pk.normals[-1][ii]
        on = np.zeros(ii.size, dtype=bool)
        for b, m in enumerate(views):
            if m == k:
                continue
            D = invert_rigid(poses[b]) @ poses[a]
            q = pts @ D[:3, :3].T + D[:3, 3]
            d, idx = self.trees[m].query(q, k=1, distance_upper_bound=2.0 * self.v0)
            ok = np.isfinite(d)
            pm, nm = self.p[m].points[-1], self.p[m].normals[-1]
            j = idx[ok]
            good = (np.abs(dot_rows(q[ok] - pm[j], nm[j])) < 0.5 * self.v0) & (
                normals_agree(nrm[ok] @ D[:3, :3].T, nm[j], pk.signed and self.p[m].signed))
            on[np.flatnonzero(ok)[good]] = True
        return float(on.mean())


def overlapping(prepared, T, members, dist) -> list[tuple[int, int]]:
    """Pairs among ``members`` whose fine probes lie within ``dist`` of each other at
    poses T (at least 5 % of either view's probes)."""
    trees = {k: prepared[k].tree() for k in members}
    out = []
    for a, i in enumerate(members):
        for j in members[a + 1:]:
            fr = 0.0
            for s, t in ((i, j), (j, i)):
                D = invert_rigid(T[t]) @ T[s]
                d, _ = trees[t].query(transform_points(D, probe(prepared[s])), k=1,
                                      distance_upper_bound=dist)
                fr = max(fr, float(np.isfinite(d).mean()))
            if fr >= 0.05:
                out.append((i, j))
    return out


def _linked_groups(members: list[int], pairs: list[tuple[int, int]]) -> list[list[int]]:
    """Connected components of ``members`` under ``pairs`` (union-find), largest first,
    ties to the group holding the lowest view index."""
    parent = {k: k for k in members}

    def find(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for i, j in pairs:
        if i in parent and j in parent:
            parent[find(i)] = find(j)
    groups: dict[int, list[int]] = {}
    for k in members:
        groups.setdefault(find(k), []).append(k)
    return sorted(groups.values(), key=lambda g: (-len(g), min(g)))


#: a view's boundary band is kept in the final pass when the point-to-plane residuals of
#: its band points spread at most this much more than its interior points' (below)
BAND_SPREAD_RATIO = 1.1


def _mad(r: np.ndarray) -> float:
    return float(1.4826 * np.median(np.abs(r - np.median(r))))


def reliable_bands(prepared, T, pairs, dist_mm: float, min_points: int = 200,
                   sample: int = 6000, threads: int = 1) -> list[bool]:
    """Per view: whether its boundary band fits the other views as well as its interior.

    :func:`.features.boundary_band` points are left out of the joint step (Turk & Levoy
    1994): range data at silhouettes is noisier and biased. That is a property of the
    sensor, and it can be measured: at poses T, the point-to-plane residuals of a view's
    fine points on the views it overlaps (``pairs``; targets off their own band, normals
    agreeing), split into band and interior. Where the band's robust spread is within
    ``BAND_SPREAD_RATIO`` of the interior's, the band is as good as the rest and is kept
    (about ``sample`` of each view's fine points, strided, are measured).
    Measured (residual spread band / interior): the Stanford bunny's real scans
    1.24-1.59 (band medians +0.01 to +0.07 mm off: biased); the simulated hull 1.00-1.29;
    the simulated propeller 0.85-0.97, where the band holds 31-43 % of the points and
    the blade edges and tips in it are what pins the screw motion along the blades
    (dropped: one 50 k point set converged 0.9 mm off along it, from the true poses too).
    The views are measured on ``threads`` threads (:func:`.parallel.map_ordered`).
    """
    used = sorted({k for ij in pairs for k in ij})
    trees = dict(zip(used, map_ordered(lambda k: prepared[k].tree(), used, threads), strict=True))

    def band_fits(k: int) -> bool:
        pk = prepared[k]
        rb, ri = [], []
        step = max(1, pk.points[-1].shape[0] // sample)
        pts, nrm, band = pk.points[-1][::step], pk.normals[-1][::step], pk.boundary[::step]
        for i, j in pairs:
            if k not in (i, j):
                continue
            m = j if k == i else i
            pm = prepared[m]
            D = invert_rigid(T[m]) @ T[k]
            x = transform_points(D, pts)
            d, idx = trees[m].query(x, k=1, distance_upper_bound=dist_mm)
            ok = np.isfinite(d)
            ok[ok] = ~pm.boundary[idx[ok]] & normals_agree(
                nrm[ok] @ D[:3, :3].T, pm.normals[-1][idx[ok]], pk.signed and pm.signed)
            r = dot_rows(x[ok] - pm.points[-1][idx[ok]], pm.normals[-1][idx[ok]])
            rb.append(r[band[ok]])
            ri.append(r[~band[ok]])
        if not rb:
            return False
        b, i_ = np.concatenate(rb), np.concatenate(ri)
        return bool(b.size >= min_points and i_.size >= min_points
                    and _mad(b) <= BAND_SPREAD_RATIO * _mad(i_))

    return list(map_ordered(band_fits, range(len(prepared)), threads))


class _Arrays:
    """The fine level of every view, as the joint step takes it."""

    def __init__(self, prepared: list[PreparedView]) -> None:
        self.pts = [p.points[-1] for p in prepared]
        self.nrm = [p.normals[-1] for p in prepared]
        self.bnd = [p.boundary for p in prepared]
        self.sgn = [p.signed for p in prepared]
        self.trees = [p.tree() for p in prepared]


def _first_pass(prepared, arr, T, members, ref, prm, v0, vf, inlier_mm) -> JointResult | None:
    """Pass 1 of step 2 (module docstring); None when no two members touch."""
    pairs = overlapping(prepared, T, members, max(2.0 * vf, v0))
    if prm.joint_iterations == 0 or not pairs:
        return None
    return joint_refine(arr.pts, arr.nrm, T, pairs, ref, v0, 1.5 * vf,
                        min(prm.joint_first_iterations, prm.joint_iterations), prm.robust_kernel,
                        max(prm.joint_samples_per_view // 4, 200), None, prm.seed, arr.bnd,
                        inlier_mm, signed=arr.sgn, threads=prm.threads,
                        trees=arr.trees)


def _final_pass(arr, jr: JointResult, ref, prm, vf, inlier_mm) -> JointResult:
    """Pass 2 of step 2 on the pairs pass 1 confirmed."""
    # pairs of views facing their scanners keep even a thin confirmed overlap: signed
    # matching does not pair opposite faces, and on a propeller the few shared points
    # near edges and tips are what pins the screw motion along the blades (measured:
    # 0.75 mm without them, 0.16 mm with)
    strong = [(s.i, s.j) for s in jr.pairs if s.overlap >= prm.joint_min_overlap
              or (arr.sgn[s.i] and arr.sgn[s.j] and s.n_corr >= MIN_SIGNED_CORR)]
    if not strong:
        return jr
    return joint_refine(arr.pts, arr.nrm, list(jr.T_world_view), strong, ref, 3.0 * vf, 1.5 * vf,
                        prm.joint_iterations, prm.robust_kernel, prm.joint_samples_per_view,
                        None, prm.seed, arr.bnd, inlier_mm, signed=arr.sgn, threads=prm.threads,
                        trees=arr.trees, patches=jr.patches)


@dataclass
class Start:
    """A selection's main component composed into poses, after pass 1 (its score)."""

    T: list[np.ndarray]
    members: list[int]
    reasons: dict[int, str]
    ref: int
    jr: JointResult | None

    @property
    def score(self) -> float:
        """Summed fitness of the members after pass 1 (0 when nothing touches)."""
        if self.jr is None or not self.members:
            return 0.0
        return float(np.sum(self.jr.view_fitness[self.members]))


def main_component(labels: np.ndarray) -> list[int]:
    """The views of the component with most views (ties: the one holding the lowest view
    index), ascending; [] when no view is linked (labels all -1)."""
    comps = [int(c) for c in np.unique(labels) if c >= 0]
    if not comps:
        return []
    main = max(comps, key=lambda c: (int(np.sum(labels == c)), -int(np.flatnonzero(labels == c)[0])))
    return [int(k) for k in np.flatnonzero(labels == main)]


def start_selection(sel: GraphSelection, prepared, prm, hints, v0, vf,
                    inlier_mm) -> list[Start]:
    """Step 1 and pass 1 of step 2 for one selection (cheap: compare selections by it).

    Returns the starts to compare by :attr:`Start.score`, the pose graph's first. With
    pose hints, when the pose graph moves a view of the main component by a fine voxel
    (``vf``) or more, the tree as composed is started too: the pairs then started at the
    hints and the composed tree lies in the joint step's basin, while the pose graph,
    weighted by pair information that leaves a propeller blade's screw motion nearly
    free, can move views far along it (the sparse posed demo, seed 0: composed 3.8 mm
    worst pair, after the pose graph 23.6 mm, left 19.6 mm off by the joint step; pass-1
    scores 3.40 composed against 1.75). Without hints the pose graph alone: there the
    composed tree scored the same on the right placements, and higher on a wrong one
    (3.63 against 2.25 on a 242 mm blade twin of the sparse set, seed 1).

    Raises:
        RegistrationError: the selection links no two views at all.
    """
    n_views = len(prepared)
    labels = sel.component
    members = main_component(labels)
    if not members:
        raise RegistrationError("no pair of views has a verified overlap: nothing registers")
    ref = members[0]
    base = np.asarray(hints[ref], dtype=np.float64) if hints is not None else np.eye(4)
    inv_root_ref = invert_rigid(sel.T_root_view[ref])
    T = [base @ inv_root_ref @ sel.T_root_view[k] if k in members else np.eye(4)
         for k in range(n_views)]
    poses = [T]
    if prm.pose_graph and len(members) > 2:
        edges = [e for e in sel.edges if labels[e.i] == labels[ref]]
        T_pg = optimise_pose_graph(T, edges, ref, 2.0 * v0)
        moved = hints is not None and any(
            _disagreement(T[k], T_pg[k], probe(prepared[k])) >= vf for k in members)
        poses = [T_pg, T] if moved else [T_pg]
    reasons = {k: "no verified overlap with the registered views" for k in range(n_views)
               if k not in members}
    arr = _Arrays(prepared)
    out = []
    for Tk in poses:
        jr = _first_pass(prepared, arr, Tk, members, ref, prm, v0, vf, inlier_mm)
        out.append(Start(Tk if jr is None else list(jr.T_world_view), members, dict(reasons),
                         ref, jr))
    return out


def finish_selection(start: Start, prepared, prm, hints, v0, vf, inlier_mm):
    """Pass 2 of step 2 and step 3 (module docstring) from :func:`start_selection`.

    Returns (T_world_view list, members, failure reasons {view: text}, JointResult or
    None, reference view); members is empty when no two views confirm each other.
    """
    arr = _Arrays(prepared)
    T, members, reasons, ref = list(start.T), list(start.members), dict(start.reasons), start.ref
    jr1 = start.jr
    jr = None
    if jr1 is not None:  # keep the boundary bands that fit as well as the interior
        strong = [(s.i, s.j) for s in jr1.pairs if s.overlap >= prm.joint_min_overlap]
        for k, ok in enumerate(reliable_bands(prepared, T, strong, 3.0 * vf,
                                              threads=prm.threads)):
            if ok:
                arr.bnd[k] = np.zeros_like(arr.bnd[k])
    for _ in range(len(prepared)):
        if jr1 is None:
            if prm.joint_iterations > 0:  # verified pairs whose views do not even touch
                for k in members:
                    reasons[k] = "no overlap with the other views at the composed poses"
                members = []
            break
        jr = _final_pass(arr, jr1, ref, prm, vf, inlier_mm)
        T = list(jr.T_world_view)
        low = [k for k in members if jr.view_fitness[k] < prm.fail_fitness]
        for k in low:
            reasons[k] = f"fitness {jr.view_fitness[k]:.3f} < {prm.fail_fitness} after refinement"
        linked = [(s.i, s.j) for s in jr.pairs if s.overlap >= prm.joint_min_overlap
                  and s.i not in low and s.j not in low]
        groups = _linked_groups([k for k in members if k not in low], linked)
        keep = groups[0] if groups else []
        for g in groups[1:]:
            names = ", ".join(repr(prepared[k].name) for k in g)
            for k in g:
                reasons[k] = (f"placement not supported: its group ({names}) shares no "
                              "confirmed overlap with the registered views")
        if len(keep) == len(members):
            break
        if len(keep) < 2:
            for k in keep:
                reasons[k] = "no confirmed overlap with any other view"
            members = []
            break
        members = sorted(keep)
        if ref not in members:  # the world follows the new reference
            new = members[0]
            G = (np.asarray(hints[new], dtype=np.float64) if hints is not None
                 else np.eye(4)) @ invert_rigid(T[new])
            T = [G @ t for t in T]
            ref = new
        jr1 = _first_pass(prepared, arr, T, members, ref, prm, v0, vf, inlier_mm)
        jr = jr1
    return T, members, reasons, jr, ref
