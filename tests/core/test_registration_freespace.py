"""Free-space check of a merge (registration.freespace)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from recon_core.registration import choose_voxel_sizes, prepare_view
from recon_core.registration.freespace import CONFLICT, conflict_drops, violation_shares
from recon_core.synthetic import propeller_scan_setup, simulate_scans


@pytest.fixture(scope="module")
def three_views():
    V, F, S = propeller_scan_setup(n_views=5, seed=0)
    scans = simulate_scans(V, F, S, points_per_view=20_000, noise_sigma_mm=0.5,
                           outlier_fraction=0.01, seed=0, random_frames=True)[:3]
    views = [s.view for s in scans]
    coarse, fine = choose_voxel_sizes(views)
    return [prepare_view(v, coarse, fine) for v in views], [s.T_world_view for s in scans]


def test_true_poses_leave_free_space_free(three_views):
    prepared, truth = three_views
    V = violation_shares(prepared, truth, [0, 1, 2])
    assert np.all(np.isnan(np.diag(V)))
    off = V[~np.eye(3, dtype=bool)]
    assert np.isfinite(off).all()
    assert off.max() < 0.4 * CONFLICT, np.round(V, 4)
    assert conflict_drops(prepared, truth, [0, 1, 2]) == {}


def test_a_view_placed_in_front_of_another_is_left_out(three_views):
    prepared, truth = three_views
    wrong = [T.copy() for T in truth]
    # view 2 moved 40 mm towards view 0's scanner: its surface now hangs in the space
    # view 0 saw through
    s0 = truth[0][:3, :3] @ prepared[0].scanner_mm + truth[0][:3, 3]
    c2 = truth[2][:3, :3] @ prepared[2].points[-1].mean(0) + truth[2][:3, 3]
    wrong[2][:3, 3] += 40.0 * (s0 - c2) / np.linalg.norm(s0 - c2)
    V = violation_shares(prepared, wrong, [0, 1, 2])
    assert np.fmax(V[0, 2], V[2, 0]) > 2 * CONFLICT, np.round(V, 3)
    drops = conflict_drops(prepared, wrong, [0, 1, 2])
    assert list(drops) == [2]
    assert "saw through" in drops[2]
    assert any(repr(p.name) in drops[2] for p in prepared[:2])


def test_views_without_a_known_scanner_are_not_tested(three_views):
    prepared, truth = three_views
    blind = [replace(p, scanner_mm=None) for p in prepared]
    V = violation_shares(blind, truth, [0, 1, 2])
    assert np.all(np.isnan(V))
    assert conflict_drops(blind, truth, [0, 1, 2]) == {}
