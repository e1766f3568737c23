"""The service-facing steps: pair registration from any start, failed views, hints, serialisation."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest

from recon_core.errors import ParameterError
from recon_core.registration import (
    PreparedView,
    candidate_pairs,
    choose_voxel_size,
    choose_voxel_sizes,
    merge_views,
    prepare_view,
    register_pair,
    register_views,
    solve_multiview,
)
from recon_core.types import View

from .registration_helpers import bunny_views, pair_error, turn


@pytest.fixture(scope="module")
def bunny(shared_data):
    return bunny_views(shared_data)


def _rigid(rng, min_deg=60.0, max_deg=180.0, t=200.0):
    axis = rng.normal(size=3)
    T = turn(axis, np.radians(rng.uniform(min_deg, max_deg)))
    T[:3, 3] = rng.uniform(-t, t, 3)
    return T


def test_pair_from_random_rotation_both_ways(bunny):
    """bun000 / bun045 (about 75 % overlap), b moved by a random 60-180 degree turn."""
    views, truth = bunny
    rng = np.random.default_rng(11)
    coarse, fine = choose_voxel_sizes(views[:2])
    a = prepare_view(views[0], coarse, fine)
    for trial in range(3):
        M = _rigid(rng)
        vb = View("moved", views[1].points @ M[:3, :3].T + M[:3, 3])
        b = prepare_view(vb, coarse, fine)
        T_true = np.linalg.inv(truth[0]) @ truth[1] @ np.linalg.inv(M)
        ab = register_pair(a, b)
        ba = register_pair(b, a)
        assert ab.converged and ba.converged
        for T_est, pts in ((ab.T_a_b, vb.points), (np.linalg.inv(ba.T_a_b), vb.points)):
            err = pair_error(np.eye(4), T_true, np.eye(4), T_est, pts)
            assert err < 1.0, f"trial {trial}: {err:.3f} mm"
        assert ab.hypotheses_tried >= 3 and 0.5 < ab.overlap <= 1.0
        assert ab.information.shape == (6, 6) and np.all(np.linalg.eigvalsh(ab.information) > -1e-6)


def test_foreign_view_fails_and_is_not_merged(bunny):
    """Three bunny scans plus a scan of another object: the stranger is failed, not merged."""
    views, truth = bunny
    rng = np.random.default_rng(3)
    d = rng.normal(size=(30000, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    blob = d * (60 + 8 * np.sin(5 * d[:, [0]]) * np.cos(3 * d[:, [1]]))
    blob = blob[blob[:, 2] > 0]  # one side, as a scanner sees it
    stranger = View("stranger", blob + [0.0, 100.0, 0.0])
    subset = [views[0], views[1], views[5], stranger]
    res = register_views(subset)
    assert [v.failed for v in res.views] == [False, False, False, True]
    assert res.views[3].reason and not res.views[3].converged
    assert any("stranger" in w for w in res.warnings)
    pts, _, idx = merge_views(subset, res)
    assert 3 not in set(np.unique(idx))
    assert pts.shape[0] == sum(len(v) for v in subset[:3])
    for i, j in ((0, 1), (0, 2), (1, 2)):
        k = (0, 1, 5)
        err = pair_error(truth[k[i]], truth[k[j]], res.views[i].T_world_view,
                         res.views[j].T_world_view, subset[j].points)
        assert err < 0.8


def test_hints_are_used_and_define_the_world(bunny):
    views, truth = bunny
    rng = np.random.default_rng(5)
    hinted = []
    for v, T in zip(views[:3], truth[:3], strict=True):
        P = turn(rng.normal(size=3), np.radians(2.0), v.points.mean(0))
        P[:3, 3] += rng.normal(scale=1.0, size=3)
        hinted.append(View(v.name, v.points, T_world_view_hint=T @ P))
    res = register_views(hinted)
    assert not res.failed
    # the world is the hints' world (not view 0's frame), to within the hint errors
    for k in range(3):
        assert np.linalg.norm(res.views[k].T_world_view[:3, 3] - truth[k][:3, 3]) < 20.0
    for i, j in ((0, 1), (0, 2), (1, 2)):
        err = pair_error(truth[i], truth[j], res.views[i].T_world_view, res.views[j].T_world_view,
                         views[j].points)
        assert err < 0.8


def test_steps_serialise_and_chain(bunny, tmp_path):
    views, _ = bunny
    sub = views[:3]
    v0 = choose_voxel_size(sub)
    coarse, fine = choose_voxel_sizes(sub)
    assert v0 == coarse and 0 < fine < coarse
    prepared = [prepare_view(v, coarse, fine) for v in sub]
    buf = io.BytesIO()
    np.savez(buf, **prepared[1].to_npz_dict())
    buf.seek(0)
    back = PreparedView.from_npz_dict(np.load(buf))
    assert back.name == prepared[1].name and back.voxels_mm == prepared[1].voxels_mm
    for x, y in zip(back.points, prepared[1].points, strict=True):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(back.boundary, prepared[1].boundary)
    prepared[1] = back
    pairs = candidate_pairs(prepared)
    assert pairs == [(0, 1), (0, 2), (1, 2)]
    results = [register_pair(prepared[i], prepared[j], i=i, j=j, finest_level=1) for i, j in pairs]
    json.dumps([r.to_dict() for r in results])
    res = solve_multiview(3, results, prepared)
    assert res.reference == 0 and not res.failed
    json.dumps(res.to_dict())


def test_bad_inputs(bunny):
    views, _ = bunny
    with pytest.raises(ParameterError):
        register_views(views[:1])
    with pytest.raises(ParameterError):
        prepare_view(View("tiny", np.zeros((5, 3))), 1.0)
    with pytest.raises(ParameterError):
        prepare_view(views[0], -1.0)
    coarse, fine = choose_voxel_sizes(views[:2])
    a = prepare_view(views[0], coarse, fine)
    b = prepare_view(views[1], coarse, fine, n_levels=2)
    with pytest.raises(ParameterError):
        register_pair(a, b)


def test_pair_report_takes_a_residual_read_back_as_null():
    """A failed pair's RMSE is inf; strict workspace JSON stores it as null and reads it
    back as None: the report must still serialise (it did not: TypeError in _num)."""
    from recon_core.registration.results import PairRegistration

    d = PairRegistration(0, 1, 0.0, None, 0.0, False, np.eye(4)).to_dict()
    assert d["residual_mm"] is None
    json.dumps(d, allow_nan=False)
