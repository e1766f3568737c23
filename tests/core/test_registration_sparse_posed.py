"""The demo's sparse propeller scans with scanner poses: no slide along the blades' helix.

``scripts/demo`` (``hullscan demo``, :func:`hullscan.samples.simulate_sample`): 5 views
of the simulated propeller (4 equal blades), 20 000 points per view, sigma = 0.5 mm,
1 % outliers, random frames, each view's pose hint 0.5 degrees and 5 mm off (written to
one E57 and read back unchanged: the views here are the simulator's). Errors are the
brief's pair error modulo the blade turn (:mod:`.registration_helpers`), bar 0.5 mm as
for the unposed sets of :mod:`.test_registration_sparse`.

What went wrong: the pairs started at the hints and the spanning tree composed from
them was within 3.8 mm (seed 0); the pose graph, weighted by pair information that
leaves the blades' screw motion nearly free, moved three views 23.6 mm along it, and
the joint step settled 19.6 mm off (the views flagged weakly constrained, the blade
table wrong). Now, with hints, the composed tree competes with the pose graph's poses
by the pass-1 score (:func:`recon_core.registration.refine.start_selection`).
"""

from __future__ import annotations

import numpy as np
import pytest

from .registration_helpers import all_pair_errors
from .test_registration_sparse import BLADES


def _posed_sparse_scans(seed: int):
    from recon_core import synthetic as syn

    V, F, S = syn.propeller_scan_setup(syn.default_propeller(), n_views=5, seed=seed)
    return syn.simulate_scans(V, F, S, points_per_view=20_000, noise_sigma_mm=0.5,
                              outlier_fraction=0.01, seed=seed, random_frames=True,
                              pose_hint_error=(0.5, 5.0))


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2, 4])
def test_posed_sparse_propeller_registers_within_0_5_mm(seed):
    """Measured worst pair before (pose graph only): 19.57 / 0.25 / 0.36 / 0.75 mm (seed
    0: views 1-3 slid and flagged weak); after: 0.15 / 0.24 / 0.26 / 0.12 mm, no view
    weak or failed. The pass-1 scores, composed tree against pose graph: 3.40 / 1.75,
    3.40 / 3.00, 3.45 / 3.04 (seeds 0-2)."""
    from recon_core.registration import register_views

    scans = _posed_sparse_scans(seed)
    views = [s.view for s in scans]
    assert all(v.T_world_view_hint is not None for v in views)
    res = register_views(views)
    assert not res.failed, res.warnings
    M = all_pair_errors([s.T_world_view for s in scans], res.T_world_view, views, BLADES)
    assert np.nanmax(M) <= 0.5, np.round(M, 2)
