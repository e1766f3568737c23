"""No silent wrong merge: views that fall into groups not verified against each other.

Small synthetic clouds (a few thousand points): two bumpy objects that share nothing,
each scanned as overlapping views. Only the main group (most views) is registered and
merged; every view of the other group is reported failed with a reason, also when a
(forged) pair hypothesis claims to join the groups but nothing confirms it at the fine
level.
"""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.registration import (
    choose_voxel_sizes,
    merge_views,
    prepare_view,
    register_pair,
    register_views,
    solve_multiview,
)
from recon_core.registration.pairwise import Hypothesis, PairResult
from recon_core.types import View

from .registration_helpers import pair_error, turn


def _blob(rng, n, lobes, radius):
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    a, b, c = lobes
    return d * (radius + 0.15 * radius * np.sin(a * d[:, [0]]) * np.cos(b * d[:, [1]] + c))


def _views_of(points, name, directions, rng):
    """Views of a blob seen from directions (the half facing each), in random frames."""
    out, truth = [], []
    for k, u in enumerate(directions):
        u = np.asarray(u, float) / np.linalg.norm(u)
        seen = points[points @ u > 0.1 * np.linalg.norm(points, axis=1).mean()]
        T = turn(rng.normal(size=3), rng.uniform(0.5, 3.0))
        T[:3, 3] = rng.uniform(-300, 300, 3)
        local = (seen - T[:3, 3]) @ T[:3, :3]  # T maps the view's frame into the world
        out.append(View(f"{name}{k}", local + rng.normal(scale=0.05, size=local.shape)))
        truth.append(T)
    return out, truth


@pytest.fixture(scope="module")
def two_objects():
    rng = np.random.default_rng(11)
    a = _blob(rng, 24000, (5, 3, 0.0), 60.0)
    b = _blob(rng, 24000, (2, 7, 1.0), 45.0) + [500.0, 0.0, 0.0]
    va, ta = _views_of(a, "a", [(1, 0, 0.3), (0.3, 1, 0), (-0.2, 0.6, 1)], rng)
    vb, tb = _views_of(b - [500.0, 0.0, 0.0], "b", [(1, 0.2, 0), (0.2, 1, 0.3)], rng)
    return va + vb, ta + tb


def _check(res, views, truth):
    assert [v.failed for v in res.views] == [False, False, False, True, True]
    for k in (3, 4):
        assert res.views[k].reason and not res.views[k].converged
        assert any(repr(views[k].name) in w for w in res.warnings)
    pts, _, idx = merge_views(views, res)
    assert set(np.unique(idx)) == {0, 1, 2}
    assert pts.shape[0] == sum(len(v) for v in views[:3])
    for i, j in ((0, 1), (0, 2), (1, 2)):
        e = pair_error(truth[i], truth[j], res.T_world_view[i], res.T_world_view[j],
                       views[j].points)
        assert e < 1.0, f"pair {i}-{j}: {e:.3f} mm"


def test_unlinked_group_is_failed_not_merged(two_objects):
    views, truth = two_objects
    res = register_views(views)
    _check(res, views, truth)


def test_forged_link_between_groups_is_not_trusted(two_objects):
    """A pair result that claims a good overlap between the groups (a wrong hypothesis
    the pair step believed): the graph may join the groups, the fine level must not."""
    views, truth = two_objects
    coarse, fine = choose_voxel_sizes(views, 2500, 30000)
    prepared = [prepare_view(v, coarse, fine) for v in views]
    results = []
    for i in range(5):
        for j in range(i + 1, 5):
            results.append(register_pair(prepared[i], prepared[j], i=i, j=j, finest_level=1,
                                         seed=i * 5 + j))
    forged = np.eye(4)
    forged[:3, 3] = [5.0, 0.0, 0.0]  # b1 laid next to a0: they do not touch there
    info = np.eye(6) * 1e4
    h = Hypothesis(forged, 0.9, 0.9, 0.1, "forged", info, 0.9)
    results.append(PairResult(0, 4, forged, True, 0.9, 0.1, 0.9, info, 1, (h,), 1))
    res = solve_multiview(5, results, prepared)
    _check(res, views, truth)
