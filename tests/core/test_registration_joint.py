"""The joint multi-view refinement (recon_core.registration.joint) against ground truth.

The robust scale of the joint step is floored at the data's own roughness: on noise-free
scans the MAD of the residuals collapses to ~0.01 mm, Tukey's weights then reject every
correspondence that still sees a misalignment along the hull's nearly free slide, and
the refinement walked 38.8 mm away from a start 15 mm off (poses from the true hints).
The residuals are measured on each target point's quadric patch (recon_core.registration
.quadric), not its tangent plane: the normals' noise no longer pulls the slide (from the
true hints at 0.1 mm noise 1.0 -> 0.34 mm, at 0.5 mm 3.4 -> 1.4 mm).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from recon_core.registration import register_views
from recon_core.registration.quadric import fit_patches, roughness, surface_residuals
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


def test_quadric_patch_distance_on_a_sphere_with_noisy_normals():
    """Points on a 300 mm sphere cap, normals with 0.01 rad noise; probes at known signed
    distances (N(0, 1 mm)) along the true normal: the patch residual of the nearest point
    is the distance within 0.005 mm, the tangent plane's is off by up to ~0.09 mm."""
    from scipy.spatial import cKDTree

    rng = np.random.default_rng(0)
    R, n = 300.0, 20_000
    uv = rng.uniform(-100, 100, (n, 2))
    centre = np.array([0.0, 0.0, -R])
    pts = np.column_stack([uv, np.sqrt(R * R - np.sum(uv**2, 1)) - R])
    nrm = (pts - centre) / R + rng.normal(0, 0.01, (n, 3))
    nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    q = rng.uniform(-80, 80, (500, 2))
    on = np.column_stack([q, np.sqrt(R * R - np.sum(q**2, 1)) - R])
    dist = rng.normal(0, 1.0, 500)
    probes = on + dist[:, None] * (on - centre) / R
    _, idx = cKDTree(pts).query(probes)
    r, _ = surface_residuals(probes, pts[idx], idx, fit_patches(pts, nrm))
    assert np.max(np.abs(r - dist)) < 0.005
    plane = np.sum((probes - pts[idx]) * nrm[idx], axis=1)
    assert np.max(np.abs(plane - dist)) > 0.02  # what the tangent plane would give


def _hull_from_true_hints(sigma_mm: float) -> float:
    V, F, S = hull_scan_setup(n_views=5, seed=0)
    scans = simulate_scans(V, F, S, points_per_view=100_000, noise_sigma_mm=sigma_mm,
                           outlier_fraction=0.0, seed=0, random_frames=True,
                           surface=WigleySurface())
    views = [s.view for s in scans]
    truth = [s.T_world_view for s in scans]
    hinted = [dataclasses.replace(v, T_world_view_hint=t)
              for v, t in zip(views, truth, strict=True)]
    res = register_views(hinted)
    assert not any(v.failed for v in res.views)
    return float(np.nanmax(all_pair_errors(truth, res.T_world_view, views)))


@pytest.mark.slow
def test_hull_at_0_1_mm_noise_from_the_true_poses_stays_within_0_5_mm():
    """sigma = 0.1 mm, pose hints = the truth: every pair within 0.5 mm (1.0 mm on the
    tangent planes; 0.34 mm on the quadric patches)."""
    assert _hull_from_true_hints(0.1) <= 0.5


@pytest.mark.slow
def test_noise_free_hull_from_the_true_poses_stays_within_0_5_mm():
    """sigma = 0, no outliers, pose hints = the truth: every pair within 0.5 mm (38.8 mm
    with the residuals' MAD as the only scale; 0.21 mm with the roughness floor,
    0.23 mm on the quadric patches)."""
    assert _hull_from_true_hints(0.0) <= 0.5
