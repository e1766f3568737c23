"""The joint multi-view refinement (recon_core.registration.joint) against ground truth.

The robust scale of the joint step is floored at the data's own roughness: on noise-free
scans the MAD of the residuals collapses to ~0.01 mm, Tukey's weights then reject every
correspondence that still sees a misalignment along the hull's nearly free slide, and
the refinement walked 38.8 mm away from a start 15 mm off (poses from the true hints).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from recon_core.registration import register_views
from recon_core.registration.joint import roughness
from recon_core.synthetic import WigleySurface, hull_scan_setup, simulate_scans

from .registration_helpers import all_pair_errors


def test_roughness_of_a_noisy_plane_is_its_sigma():
    """Points z ~ N(0, 0.3 mm) on a plane: distance from the 12 neighbours' centroid along
    the normal is N(0, sigma^2 (1 + 1/12)), so the robust RMS is 0.3 * 1.04 mm."""
    rng = np.random.default_rng(0)
    n = 20_000
    pts = np.column_stack([rng.uniform(0, 400, n), rng.uniform(0, 400, n), rng.normal(0, 0.3, n)])
    nrm = np.tile([0.0, 0.0, 1.0], (n, 1))
    assert roughness(pts, nrm) == pytest.approx(0.3 * np.sqrt(1 + 1 / 12), rel=0.05)


@pytest.mark.slow
def test_noise_free_hull_from_the_true_poses_stays_within_0_5_mm():
    """sigma = 0, no outliers, pose hints = the truth: every pair within 0.5 mm (38.8 mm
    with the residuals' MAD as the only scale; 0.21 mm with the roughness floor)."""
    V, F, S = hull_scan_setup(n_views=5, seed=0)
    scans = simulate_scans(V, F, S, points_per_view=100_000, noise_sigma_mm=0.0,
                           outlier_fraction=0.0, seed=0, random_frames=True,
                           surface=WigleySurface())
    views = [s.view for s in scans]
    truth = [s.T_world_view for s in scans]
    hinted = [dataclasses.replace(v, T_world_view_hint=t) for v, t in zip(views, truth, strict=True)]
    res = register_views(hinted)
    assert not any(v.failed for v in res.views)
    errors = all_pair_errors(truth, res.T_world_view, views)
    assert np.nanmax(errors) <= 0.5
