"""Sparse propeller scans registered from scratch: no silent wrong merge of a blade group.

The demo's sparse set: 5 views of the simulated propeller (4 equal blades), 20 000
points per view, sigma = 0.5 mm, 1 % outliers, random frames, no pose hints. Errors are
the brief's pair error modulo the blade turn (:mod:`.registration_helpers`).

What went wrong: the right links between two groups of views (a RANSAC match of
quality 0.4 and a second pair agreeing with it) were banned by the cycle vote of
:mod:`recon_core.registration.graph`, charged with one contradiction per *hypothesis*
(the rejected twin of a pair whose other hypothesis closed the loop) and outvoted by
two loose fallback hypotheses (principal axes / FGR, quality 0.1) that placed one group
~230 mm off; the configuration search started from the voted forest with the right
link banned for good, so it never compared the right placement. The unit test below
replays that vote on exact poses.
"""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.registration.graph import search_configurations, select_edges
from recon_core.types import invert_rigid

from .registration_helpers import all_pair_errors, turn

BLADES = 4


def _poses(rng, n):
    out = []
    for _ in range(n):
        T = turn(rng.normal(size=3), rng.uniform(0, np.pi))
        T[:3, 3] = rng.uniform(-300, 300, 3)
        out.append(T)
    return out


def _cand(q, i, j, h, T_i, T_j, W_i=None):
    """Candidate (quality, i, j, h, T_i_j, information); W_i misplaces view i's side."""
    Ti = T_i if W_i is None else W_i @ T_i
    return (q, i, j, h, invert_rigid(Ti) @ T_j, np.eye(6))


def _seed0_vote():
    """The seed-0 graph on exact poses: groups {0, 3, 4} and {1, 2} joined by 1-3 (0.40),
    confirmed by 2-3 (its second hypothesis; its first is a twin), contradicted only by
    two loose hypotheses 1-4 / 2-4 (0.10) that agree on a wrong placement of {1, 2}."""
    rng = np.random.default_rng(3)
    T = _poses(rng, 5)
    probes = [rng.uniform(-100, 100, (200, 3)) for _ in range(5)]
    wrong = turn([0.3, 1.0, 0.2], np.radians(70), [50.0, 0.0, 0.0])
    twin = turn([1.0, 0.0, 0.0], np.radians(90))
    cands = [
        _cand(0.75, 1, 2, 0, T[1], T[2]),
        _cand(0.71, 0, 4, 0, T[0], T[4]),
        _cand(0.45, 0, 3, 0, T[0], T[3]),
        _cand(0.40, 3, 4, 0, T[3], T[4]),
        _cand(0.397, 1, 3, 0, T[1], T[3]),
        _cand(0.377, 2, 3, 0, T[2], T[3], twin),
        _cand(0.374, 2, 3, 1, T[2], T[3]),
        _cand(0.101, 1, 4, 0, T[1], T[4], wrong),
        _cand(0.100, 2, 4, 0, T[2], T[4], wrong),
    ]
    return T, probes, cands


def _placed_right(sel, T, k):
    D = invert_rigid(sel.T_root_view[0] @ invert_rigid(T[0]) @ T[k]) @ sel.T_root_view[k]
    return sel.component[k] == sel.component[0] and np.allclose(D, np.eye(4), atol=1e-6)


def test_vote_free_forest_competes_with_the_voted_one():
    """The cycle vote (counting loops, not their quality) bans the right link 1-3 and
    places {1, 2} on the loose hypotheses; the search must still offer the forest before
    the vote and pick it when the data support it more. Support here: the views placed
    right relative to view 0 (standing in for the share of each view the others cover,
    :class:`recon_core.registration.refine.Support`: 4.73 right against 4.57 wrong,
    measured on the seed-0 scans)."""
    T, probes, cands = _seed0_vote()

    def support(sel):
        return float(sum(_placed_right(sel, T, k) for k in range(5)))

    best_s, best = search_configurations(5, cands, probes, 8.0, support)[0]
    assert best_s == 5.0 and all(_placed_right(best, T, k) for k in range(5))
    voted = select_edges(5, cands, probes, 8.0)
    assert (1, 3, 0) in voted.banned  # what the vote does on its own
    plain = select_edges(5, cands, probes, 8.0, rounds=0)
    assert plain.banned == () and all(_placed_right(plain, T, k) for k in range(5))


@pytest.fixture(scope="module")
def sparse_propeller():
    from recon_core import synthetic as syn

    def make(seed, n):
        V, F, S = syn.propeller_scan_setup(syn.default_propeller(), n_views=5, seed=seed)
        return syn.simulate_scans(V, F, S, points_per_view=n, noise_sigma_mm=0.5,
                                  outlier_fraction=0.01, seed=seed, random_frames=True)

    return make


@pytest.mark.slow
@pytest.mark.parametrize("seed, n", [(0, 20_000), (1, 20_000), (2, 50_000), (0, 10_000)])
def test_sparse_propeller_registers_within_0_5_mm(sparse_propeller, seed, n):
    """From scratch. Measured before: seeds 0 and 1 at 20 k, two views 230-241 mm off
    (the cycle vote), seed 2 at 50 k, 0.89 mm (the screw motion along the blades, with
    the blade edges left out as boundary band), seed 0 at 10 k, 0.70 mm; no view failed,
    no warning at 20 k / 50 k. After: worst 0.30 / 0.25 / 0.10 / 0.23 mm; with the
    quadric-patch residuals of the joint step (f5e8fa7) 0.38 / 0.30 / 0.21 / 0.27 mm."""
    from recon_core.registration import register_views

    scans = sparse_propeller(seed, n)
    views = [s.view for s in scans]
    res = register_views(views)
    assert not res.failed, res.warnings
    M = all_pair_errors([s.T_world_view for s in scans], res.T_world_view, views, BLADES)
    assert np.nanmax(M) <= 0.5, np.round(M, 2)


def _patch_view(name, x0, x1, rng, edge_noise_mm):
    """A bumpy patch z = f(x, y) over x in [x0, x1], y in [0, 120] mm, 0.15 mm noise, and
    ``edge_noise_mm`` more within 6 mm of the patch's edge (a sensor's silhouette)."""
    from recon_core.types import View

    x, y = np.meshgrid(np.arange(x0, x1, 0.8), np.arange(0.0, 120.0, 0.8))
    x, y = x.ravel(), y.ravel()
    z = 3.0 * np.sin(x / 17.0) * np.cos(y / 23.0)
    edge = np.minimum.reduce([x - x0, x1 - x, y, 120.0 - y]) < 6.0
    z = z + rng.normal(0.0, 0.15, x.size) + edge * rng.normal(0.0, edge_noise_mm, x.size)
    return View(name, np.column_stack([x, y, z]))


@pytest.mark.parametrize("edge_noise_mm, kept", [(0.0, True), (0.5, False)])
def test_boundary_band_kept_only_where_it_fits_as_well_as_the_interior(edge_noise_mm, kept):
    """The joint step drops each view's boundary band (real scanners: noisier, biased
    silhouettes); a band that fits the other view as well as the interior is kept (on
    the simulated propeller it holds the blade edges that pin the screw motion).
    Measured spread ratios band / interior: 0.94 / 0.92 clean, 1.52 / 2.05 noisy."""
    from recon_core.registration import choose_voxel_sizes, prepare_view
    from recon_core.registration.refine import reliable_bands

    rng = np.random.default_rng(5)
    views = [_patch_view("a", 0.0, 100.0, rng, edge_noise_mm),
             _patch_view("b", 40.0, 140.0, rng, edge_noise_mm)]
    coarse, fine = choose_voxel_sizes(views, 2500, 30000)
    prep = [prepare_view(v, coarse, fine) for v in views]
    assert all(p.boundary.mean() > 0.05 for p in prep)
    assert reliable_bands(prep, [np.eye(4), np.eye(4)], [(0, 1)], 3.0 * fine) == [kept, kept]
