"""The 10 Stanford bunny scans in one multi-view call, from identity, no hints."""

from __future__ import annotations

import json

import numpy as np
import pytest

from recon_core.registration import merge_views, register_views

from .registration_helpers import all_pair_errors, bunny_views


@pytest.fixture(scope="module")
def bunny(shared_data):
    views, truth = bunny_views(shared_data)
    result = register_views(views)
    return views, truth, result


def test_bunny_all_45_pairs_within_0_6_mm(bunny):
    views, truth, result = bunny
    assert not result.failed, result.warnings
    M = all_pair_errors(truth, result.T_world_view, views)
    worst = np.nanmax(M)
    # every one of the 45 pairs, both directions (max over the points of scan j)
    assert worst <= 0.6, f"worst pair error {worst:.3f} mm, median {np.nanmedian(M):.3f} mm"
    assert result.reference == 0
    np.testing.assert_allclose(result.views[0].T_world_view, np.eye(4), atol=1e-12)


def test_bunny_report_is_complete_and_json(bunny):
    views, _, result = bunny
    assert len(result.views) == 10
    for v in result.views:
        assert v.converged and not v.failed
        assert not v.weakly_constrained, v.constraint_note  # information 125-540, measured
        assert (v.slip_mm is None) == (v is result.views[result.reference])
        assert 0.3 < v.fitness <= 1.0
        assert 0.0 < v.inlier_rmse_mm < 0.5
        R = v.T_world_view[:3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-9)
    used = [p for p in result.pairs if p.used]
    assert len(used) >= 9  # at least a spanning set
    for p in used:
        assert 0 <= p.i < p.j < 10 and 0 < p.overlap <= 1 and p.residual_mm < 0.5
        assert p.confidence is None or len(p.confidence["eigenvalues"]) == 6
    # the bunny's well-overlapping pairs fix all six motions
    strong = [p for p in used if p.overlap > 0.4 and p.confidence is not None]
    assert strong and not any(p.confidence["weak"] for p in strong)
    d = json.loads(json.dumps(result.to_dict()))
    assert len(d["views"]) == 10 and np.asarray(d["views"][3]["T_world_view"]).shape == (4, 4)
    pts, nrm, idx = merge_views(views, result)
    assert pts.shape == (sum(len(v) for v in views), 3) and nrm is None
    assert set(np.unique(idx)) == set(range(10))
