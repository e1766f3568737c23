"""Registration alone on simulated scans of a real test-ship hull (the KCS model OBJ).

The scans of the KCS case of :mod:`.test_pipeline_real_hulls` (6 stations around the hull, 3 under the
keel, 120 000 points per view, sigma = 0.3 mm, 1 % outliers, pose hints 2 degrees and
20 mm off), registered by :func:`recon_core.registration.register_views` from the hints,
without the rest of the pipeline (about 30 s against 130 s). A change to the joint
refinement once registered this set 16.4 mm off (worst pair) while every other
registration test passed; the surface bar of the pipeline test caught it only there.

Fewer points per view are *not* representative: on the same stations, 60 000 points per
view left the middle under-keel view 9.0 mm off and 30 000 three views 3-5 mm off,
none failed or flagged weakly constrained (measured at f64c6ef). Since 2026-12-22 such a
registration is no longer reported as a good one: the joint refinement runs up to 40
steps, and at 60 000 points it is still moving there (6.5 mm off; 0.025 mm in its last
step), so its views are reported not converged, with a warning, while the 120 000 point
set converges (0.70 mm). At the old cap of 12 steps both were still moving (0.16 and
0.25 mm in the last step) and every view was reported converged regardless.
"""

from __future__ import annotations

import numpy as np
import pytest

from recon_core import synthetic as syn

from .pipeline_helpers import under_keel_stations
from .registration_helpers import all_pair_errors


def _kcs_scans(shared_data, points_per_view: int) -> list:
    """The KCS stations (6 around, 3 under the keel), sigma 0.3 mm, 1 % outliers, hints
    2 degrees and 20 mm off."""
    V, F = syn.load_mesh(shared_data / "hull_kcs_model_obj/KCS_ship.obj", unit="m")
    V, F, ring = syn.mesh_scan_setup(V, F, n_views=6, seed=2)
    stations = np.vstack([ring, under_keel_stations(V)])
    return syn.simulate_scans(V, F, stations, points_per_view=points_per_view,
                              noise_sigma_mm=0.3, outlier_fraction=0.01, seed=2,
                              pose_hint_error=(2.0, 20.0))


@pytest.mark.slow
def test_kcs_hull_registers_from_rough_scan_poses_within_a_millimetre(shared_data):
    """Worst pair error (the brief's bar, :func:`.registration_helpers.pair_error`) at
    most 1.0 mm. Measured at f64c6ef: 0.735 mm (views 2 and 3, on one side of the 7.7 m
    long model, against the middle under-keel view 7), no view failed or weak; through
    the whole pipeline 0.74 mm."""
    from recon_core.registration import register_views

    scans = _kcs_scans(shared_data, 120_000)
    views = [s.view for s in scans]
    assert all(v.T_world_view_hint is not None for v in views)
    res = register_views(views)
    assert not res.failed, res.warnings
    M = all_pair_errors([s.T_world_view for s in scans], res.T_world_view, views)
    assert np.nanmax(M) <= 1.0, np.round(M, 2)
    assert all(v.converged for v in res.views), res.warnings


@pytest.mark.slow
def test_kcs_hull_at_60k_points_per_view_is_reported_not_converged(shared_data):
    """The same stations at 60 000 points per view register several millimetres off
    (6.5 mm worst pair, measured 2026-12-22) without a failed or weak view: the joint
    refinement's creep along the hull is the only sign, and it must be reported (every
    registered view not converged, and a warning), never a clean result."""
    from recon_core.registration import register_views

    scans = _kcs_scans(shared_data, 60_000)
    views = [s.view for s in scans]
    res = register_views(views)
    M = all_pair_errors([s.T_world_view for s in scans], res.T_world_view, views)
    if np.nanmax(M) <= 1.0:  # a better registration may converge: then it must be good
        assert all(v.converged for v in res.views if not v.failed)
        return
    assert not any(v.converged for v in res.views if not v.failed), np.round(M, 2)
    assert any("joint refinement stopped" in w for w in res.warnings), res.warnings
