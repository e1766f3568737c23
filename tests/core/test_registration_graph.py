"""The view graph's joins (recon_core.registration.graph): a near-symmetric hull's twin.

Replays, on exact poses, the graph of the 5-view Wigley hull with a fuller bow
(test_registration_synthetic.py::test_near_symmetric_hull_*): port views 0, 1, starboard
views 2, 3, keel view 4. Every port-starboard pair offers only its half-turn twin, and
the four twins agree with each other; the right link hangs on the keel view, whose two
port matches slid along the hull by different amounts (37 and 42 mm, measured), so they
do not pool. Summed overlap alone joins the two sides as twins.
"""

from __future__ import annotations

import numpy as np

from recon_core.registration.graph import search_configurations, select_edges
from recon_core.types import invert_rigid

from .registration_helpers import turn


def _shift(x):
    S = np.eye(4)
    S[:3, 3] = x
    return S


def _hull_graph():
    rng = np.random.default_rng(5)
    T = []
    for _ in range(5):
        P = turn(rng.normal(size=3), rng.uniform(0, np.pi))
        P[:3, 3] = rng.uniform(-3000, 3000, 3)
        T.append(P)
    probes = [rng.uniform(-500, 500, (200, 3)) for _ in range(5)]
    twin = turn([0.0, 0.0, 1.0], np.pi)  # the half turn about the vertical, world frame

    def cand(q, i, j, h=0, W=np.eye(4)):
        return (q, i, j, h, invert_rigid(T[i]) @ W @ T[j], np.eye(6))

    cands = [
        cand(0.902, 0, 1), cand(0.901, 2, 3),
        cand(0.435, 2, 4), cand(0.433, 3, 4),
        cand(0.419, 1, 4, W=invert_rigid(_shift([37.0, 0.0, 0.0]))),
        cand(0.417, 0, 4, W=invert_rigid(_shift([-42.0, 0.0, 0.0]))),
        cand(0.392, 1, 2, W=twin), cand(0.371, 1, 3, W=twin),
        cand(0.361, 0, 3, W=twin), cand(0.347, 0, 2, W=twin),
    ]
    return T, probes, cands


def _error(sel, T, a, b):
    """Largest probe displacement (mm) of view b's estimated pose relative to view a."""
    D = (invert_rigid(invert_rigid(T[a]) @ T[b])
         @ invert_rigid(sel.T_root_view[a]) @ sel.T_root_view[b])
    p = np.random.default_rng(0).uniform(-500, 500, (50, 3))
    return float(np.max(np.linalg.norm(p @ D[:3, :3].T + D[:3, 3] - p, axis=1)))


def test_join_placement_is_decided_by_support_not_by_the_count_of_twins():
    T, probes, cands = _hull_graph()

    shared = {(0, 1), (2, 3), (0, 4), (1, 4), (2, 4), (3, 4)}  # the true overlaps

    def placement(views, poses):
        """Stand-in for refine.Support.placement: per view, the share of the views its
        scan really shares surface with that lie on it (placed within 100 mm)."""
        pos = dict(zip(views, poses, strict=True))
        total = 0.0
        for a in views:
            nb = [b for b in views if (min(a, b), max(a, b)) in shared]
            on = 0
            for b in nb:
                D = invert_rigid(invert_rigid(T[a]) @ T[b]) @ invert_rigid(pos[a]) @ pos[b]
                on += np.linalg.norm(D[:3, 3]) < 100.0 and np.trace(D[:3, :3]) > 2.9
            total += on / max(len(nb), 1)
        return total

    plain = select_edges(5, cands, probes, 8.0, rounds=0)
    assert _error(plain, T, 0, 2) > 1000.0  # the four twins outvote the keel links
    sel = select_edges(5, cands, probes, 8.0, rounds=0, placement=placement)
    assert all(sel.component == sel.component[0])
    assert max(_error(sel, T, 0, k) for k in range(5)) < 50.0  # only the keel slides
    assert _error(sel, T, 0, 1) < 1e-6 and _error(sel, T, 2, 3) < 1e-6

    def support(s):
        return sum(placement([k for k in range(5) if s.component[k] == c],
                             [s.T_root_view[k] for k in range(5) if s.component[k] == c])
                   for c in set(s.component.tolist()) if c >= 0)

    best_s, best = search_configurations(5, cands, probes, 8.0, support, placement=placement)[0]
    assert best_s == 5.0 and max(_error(best, T, 0, k) for k in range(5)) < 50.0
