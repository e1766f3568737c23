"""Correspondences of the joint step (:mod:`.joint`), many pair directions at once.

A *direction* (s, t) pairs world points of view s with view t's data: the nearest
target point (within the correspondence distance, off the target's boundary band,
within the target's spacing of it along its tangent plane), and the target's plane or
quadric patch there (:mod:`.quadric`). :func:`match_directions` matches a list of
directions on threads (:func:`.parallel.map_ordered`: the k-d tree queries and the
large array operations release the GIL), results in input order;
:func:`pair_statistics` sums them up per pair at the final poses.

Bit-identical for every thread count: the quadric patches are fitted lazily, in
batches, and a batch's median neighbour distance scales the fit's ridge term
(:func:`.quadric._fit`), so the batch a patch is fitted in changes its coefficients in
the last bits. The batches are therefore claimed in the directions' input order, in
one serial pass between the queries and the fits (:meth:`.quadric.Patches.claim`),
exactly the batches a serial run fits.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..types import dot_rows, invert_rigid
from .parallel import map_ordered
from .quadric import Patches, surface_residuals
from .verify import normals_agree


@dataclass(frozen=True)
class PairStats:
    """Correspondence statistics of one pair at the final poses."""

    i: int
    j: int
    overlap: float  # larger of the two inlier fractions
    residual_mm: float  # RMS point-to-plane distance of the inliers
    n_corr: int


@dataclass(frozen=True)
class Target:
    """One view as the target of correspondences, in its own frame.

    Attributes:
        points, normals: (N, 3) fine points and unit normals.
        tree: k-d tree of ``points``.
        boundary: (N,) bool, points no correspondence may land on.
        tan_mm: largest offset of a source from its target point along the target's
            tangent plane (inf: no limit).
        patches: the quadric patches of ``points``, or None (tangent planes).
    """

    points: np.ndarray
    normals: np.ndarray
    tree: cKDTree
    boundary: np.ndarray
    tan_mm: float = np.inf
    patches: Patches | None = None


@dataclass(frozen=True)
class _Near:
    """Nearest target points of one direction, in the target's frame."""

    ok: np.ndarray  # (m,) bool: the source has a correspondence
    p: np.ndarray  # (k, 3) the matched sources
    q: np.ndarray  # (k, 3) their target points
    n: np.ndarray  # (k, 3) the target normals there
    r: np.ndarray  # (k,) plane distances
    j: np.ndarray  # (k,) target point indices


def _nearest(src_w: np.ndarray, tgt: Target, Tinv: np.ndarray, max_d: float) -> _Near:
    """Pairs whose source lies more than ``tgt.tan_mm`` from the target point *along*
    its tangent plane are dropped: off the edge of the target's data, the plane of its
    last point is extrapolated, and the curvature makes such residuals one-sided
    (kappa d^2 / 2: 0.3 mm at 10 mm on the simulated hull's bilge), which drags nearly
    free motions by millimetres."""
    p_j = src_w @ Tinv[:3, :3].T + Tinv[:3, 3]
    d, idx = tgt.tree.query(p_j, k=1, distance_upper_bound=max_d)
    ok = np.isfinite(d)
    ok[ok] = ~tgt.boundary[idx[ok]]
    q = tgt.points[idx[ok]]
    n = tgt.normals[idx[ok]]
    dv = p_j[ok] - q
    r = dot_rows(dv, n)
    j = idx[ok]
    if np.isfinite(tgt.tan_mm):
        near = dot_rows(dv, dv) - r * r < tgt.tan_mm * tgt.tan_mm
        ok[np.flatnonzero(ok)[~near]] = False
        r, n, q, j = r[near], n[near], q[near], j[near]
    return _Near(ok, p_j[ok], q, n, r, j)


def _to_world(nr: _Near, tgt: Target, T_t: np.ndarray, Tinv: np.ndarray):
    """(ok, r, normals, target points) of one direction, in the world; with patches
    the residual and normal are the patch's and the target point is p's foot on it."""
    r, n, q = nr.r, nr.n, nr.q
    if tgt.patches is not None:
        r, n = surface_residuals(nr.p, q, nr.j, tgt.patches)
        q = nr.p - r[:, None] * n
    R = T_t[:3, :3]
    return nr.ok, r, n @ R.T, q @ R.T + (-R @ Tinv[:3, 3])


def match_directions(sources: list[tuple[np.ndarray, int]], targets: list[Target],
                     T_world_view: list[np.ndarray], max_d: float, threads: int = 1) -> list:
    """Correspondences of world points ``src_w`` (m, 3) on view ``t`` for every
    ``(src_w, t)`` of ``sources``, in order: per direction (ok (m,) bool, residuals (k,),
    target normals (k, 3) and target points (k, 3) in the world), k = ok.sum()."""
    Tinv = {t: invert_rigid(T_world_view[t]) for _, t in sources}
    near = list(map_ordered(lambda st: _nearest(st[0], targets[st[1]], Tinv[st[1]], max_d),
                            sources, threads))
    batches = []  # claimed in input order: the batches of a serial run (module docstring)
    for (_, t), nr in zip(sources, near, strict=True):
        pat = targets[t].patches
        if pat is not None:
            todo = pat.claim(nr.j)
            if todo.size:
                batches.append((pat, todo))
    list(map_ordered(lambda b: b[0].fit(b[1]), batches, threads))
    return list(map_ordered(lambda k: _to_world(near[k], targets[sources[k][1]],
                                                T_world_view[sources[k][1]],
                                                Tinv[sources[k][1]]),
                            range(len(sources)), threads))


def pair_statistics(tgt: list[Target], subs, sub_n, T, pairs, max_d: float, scale: float, sgn,
                    cand, threads: int = 1):
    """Correspondence statistics of the joint step's pairs at poses T: (PairStats per
    pair, per view the share of its sources ``subs`` (normals ``sub_n``) matched within
    3 ``scale`` of some view, per view the RMS residual of those), from the candidate
    sources ``cand`` of each direction (``joint_refine``)."""
    dirs = [(s, t) for i, j in pairs for s, t in ((i, j), (j, i))]
    found = iter(match_directions(
        [(subs[s][cand[s, t]] @ T[s][:3, :3].T + T[s][:3, 3], t) for s, t in dirs],
        list(tgt), T, max_d, threads))
    n = len(tgt)
    matched = [np.zeros(s.shape[0], dtype=bool) for s in subs]
    sq = np.zeros(n)
    cnt = np.zeros(n)
    out = []
    inl = 3.0 * scale
    for i, j in pairs:
        fr, rs, m = [], [], 0
        for s, t in ((i, j), (j, i)):
            c = cand[s, t]
            ok, r, n_w, _ = next(found)
            nrm = sub_n[s][c] @ T[s][:3, :3].T
            good = normals_agree(nrm[ok], n_w, sgn[s] and sgn[t]) & (np.abs(r) < inl)
            sel = c[np.flatnonzero(ok)[good]]
            matched[s][sel] = True
            fr.append(sel.size / max(subs[s].shape[0], 1))
            rs.append(r[good])
            sq[s] += float(np.sum(r[good] ** 2))
            cnt[s] += good.sum()
            m += int(good.sum())
        rr = np.concatenate(rs)
        rms = float(np.sqrt(np.mean(rr**2))) if rr.size else float("inf")
        out.append(PairStats(i, j, float(max(fr)), rms, m))
    fit = np.array([m.mean() for m in matched])
    rmse = np.where(cnt > 0, np.sqrt(sq / np.maximum(cnt, 1)), np.inf)
    return tuple(out), fit, rmse
