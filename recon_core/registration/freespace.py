"""Free-space check of a merge: no view may lie where another view's scanner saw through.

A scanner that returned a point at range r along a ray saw empty space along that ray
up to r. So when view j, in the merged poses, puts surface in front of view i's returns,
along i's own rays from i's scanner, one of the two is placed wrong. Scores do not show
this: on a propeller scanned from six stations, whose upstream and downstream halves
share only thin edges, the wrong placements of the pairs across the halves scored 0.41
to 0.71 of their overlap and the right ones 0.66 to 0.79 (``multiview.CONTRADICTED``
cannot separate them), and the halves were merged 230-250 mm apart with every view
converged. Their free space does separate them (measured on the fine levels, every pair
of registered views, the larger of its two directions): right pairs of the simulated
propeller sets (5 and 6 stations, 20 k - 1 M points) and hulls have 0.0-1.9 % of their
points in the other's free space, the wrong pairs of that merge 10.9-25 %.

The test works on the fine levels in view i's frame: a point q of view j (about
``SAMPLE`` of them, strided) is compared
with the ``K`` returns of view i nearest to it in direction from i's scanner, all within
1.5 fine voxels at q's range (else i did not scan there: no evidence); q violates i's
free space when it lies more than 3 fine voxels in front of every one of them (the
nearest return alone is unsafe at grazing incidence, where the range changes fast
between neighbouring rays). Views whose scanner position is unknown
(:attr:`.features.PreparedView.scanner_mm` None) are not tested as i.

:func:`conflict_drops` then leaves out views until no pair is in conflict, the view with
the most conflicts first (ties: the larger summed share): the two halves of a wrong
merge lose one whole half, which is reported failed, as a half that cannot be joined
is. A slide along a smooth hull or the exact twin of a symmetric one does not violate
free space and is not caught here (the weak-constraint flags and the twin rejection do
that).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..types import invert_rigid, transform_points
from .features import PreparedView
from .parallel import map_ordered
from .refine import probe

#: returns of view i compared with each point of view j, nearest by direction
K = 8
#: fine points of view j tested per pair (strided): a share, not a census
SAMPLE = 6000
#: a pair is in conflict when more than this share of one view's tested points lies in
#: the other's free space (right pairs measured at most 1.9 %, wrong ones 10.9 % and up)
CONFLICT = 0.05


def _rays(p: PreparedView) -> tuple[cKDTree, np.ndarray]:
    d = p.points[-1] - p.scanner_mm
    r = np.linalg.norm(d, axis=1)
    return cKDTree(d / r[:, None]), r


def violation_shares(prepared: list[PreparedView], T_world_view: list[np.ndarray],
                     views: list[int], threads: int = 1) -> np.ndarray:
    """(n, n) matrix: entry (i, j) the share of view j's tested fine points that lie in
    view i's free space in the poses ``T_world_view`` (module docstring); NaN where
    not computed (i or j not in ``views``, i's scanner unknown, their bounding spheres
    apart, or none of j's points within i's scanned directions)."""
    n = len(prepared)
    V = np.full((n, n), np.nan)
    centre, radius = {}, {}
    for k in views:
        c = prepared[k].centroid
        radius[k] = float(np.linalg.norm(prepared[k].points[-1] - c, axis=1).max())
        centre[k] = transform_points(T_world_view[k], c[None])[0]
    tested = [i for i in views if prepared[i].scanner_mm is not None]
    rays = dict(zip(tested, map_ordered(lambda i: _rays(prepared[i]), tested, threads),
                    strict=True))
    jobs = [(i, j) for i in tested for j in views
            if j != i and np.linalg.norm(centre[i] - centre[j]) < radius[i] + radius[j]]

    def share(ij: tuple[int, int]) -> float:
        i, j = ij
        tree, r_i = rays[i]
        s, v = prepared[i].scanner_mm, prepared[i].voxels_mm[-1]
        T_ij = invert_rigid(T_world_view[i]) @ T_world_view[j]
        q = transform_points(T_ij, probe(prepared[j], SAMPLE)) - s
        r_q = np.linalg.norm(q, axis=1)
        k = min(K, r_i.shape[0])
        dist, idx = tree.query(q / r_q[:, None], k=k)
        dist, idx = dist.reshape(-1, k), idx.reshape(-1, k)
        scanned = np.all(dist <= 1.5 * v / r_q[:, None], axis=1)
        if not scanned.any():
            return float("nan")
        in_front = r_i[idx].min(axis=1) - r_q > 3.0 * v
        return float(np.count_nonzero(scanned & in_front) / np.count_nonzero(scanned))

    for (i, j), s in zip(jobs, map_ordered(share, jobs, threads), strict=True):
        V[i, j] = s
    return V


def conflict_drops(prepared: list[PreparedView], T_world_view: list[np.ndarray],
                   views: list[int], threads: int = 1) -> dict[int, str]:
    """Views to leave out so that no pair of the others is in conflict, each with its
    reason (module docstring); empty when the merge is consistent."""
    V = violation_shares(prepared, T_world_view, views, threads)
    W = np.fmax(V, V.T)  # the larger direction; NaN only where neither was computed
    conflict = np.nan_to_num(W) > CONFLICT
    left = set(views)
    drops: dict[int, str] = {}
    while True:
        idx = sorted(left)
        sub = conflict[np.ix_(idx, idx)]
        if not sub.any():
            return drops
        load = np.nan_to_num(W[np.ix_(idx, idx)]) * sub
        worst = max(range(len(idx)), key=lambda a: (int(sub[a].sum()), float(load[a].sum())))
        k = idx[worst]
        other = idx[int(np.argmax(load[worst]))]
        drops[k] = (f"in the merge it contradicts view {prepared[other].name!r}: "
                    f"{100 * W[k, other]:.0f} % of the points of one lie where the other's "
                    f"scanner saw through (free space; a pair is in conflict above "
                    f"{100 * CONFLICT:.0f} %)")
        left.discard(k)
