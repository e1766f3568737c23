"""Spikes out of dense structured views before registration (registration.despike)."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.params.registration import RegistrationParams
from recon_core.registration import register_views
from recon_core.registration.despike import despike, despike_views, wants_despike
from recon_core.synthetic import propeller_scan_setup, simulate_scans
from recon_core.types import View

from .registration_helpers import all_pair_errors

BLADES = 4  # default_propeller()


def _propeller(n_views: int, points: int, seed: int):
    V, F, S = propeller_scan_setup(n_views=n_views, seed=seed)
    return simulate_scans(V, F, S, points_per_view=points, noise_sigma_mm=0.5,
                          outlier_fraction=0.01, seed=seed, random_frames=True)


@pytest.fixture(scope="module")
def dense_view():
    return _propeller(2, 300_000, 3)[0]


def test_auto_despikes_only_dense_structured_views(dense_view):
    view = dense_view.view
    auto = RegistrationParams()
    assert len(view) >= auto.despike_ratio * auto.fine_points
    assert wants_despike(view, auto)
    # fewer points than despike_ratio x fine_points: thinning already outweighs spikes
    assert not wants_despike(view, RegistrationParams(fine_points=len(view) // 4))
    assert not wants_despike(view, RegistrationParams(despike="never"))
    unstructured = View(name="no grid", points=view.points)
    assert not wants_despike(unstructured, auto)
    assert wants_despike(unstructured, RegistrationParams(despike="always"))


def test_despike_removes_the_spikes_and_keeps_the_surface(dense_view):
    view, spikes = dense_view.view, dense_view.outlier_mask
    kept, n = despike(view)
    assert n == len(view) - len(kept) > 0
    # a grid cell (row, col) names one return: which of them survived
    width = int(view.col.max()) + 1
    removed = ~np.isin(view.row.astype(np.int64) * width + view.col,
                       kept.row.astype(np.int64) * width + kept.col)
    recall = removed[spikes].mean()
    lost = removed[~spikes].mean()
    assert recall >= 0.95, f"spikes removed {recall:.3f}"
    assert lost <= 0.02, f"surface returns removed {lost:.4f}"
    assert [m for _, m in despike_views([view, view], RegistrationParams(despike="never"))] == [0, 0]


@pytest.mark.slow
def test_dense_propeller_with_mixed_pixels_registers():
    """5 stations x 1 M returns, 1 % mixed pixels: thinning kept every spike as a whole
    point (26-32 % of the fine level, 60-70 % of the coarse one) and the views were
    merged 251 mm off. Despiked first: 0.13 mm worst pair (measured), bar 0.5."""
    scans = _propeller(5, 1_000_000, 1)
    views = [s.view for s in scans]
    res = register_views(views)
    assert not res.failed
    assert all(v.despiked > 0.005 * len(s.view) for v, s in zip(res.views, scans, strict=True))
    M = all_pair_errors([s.T_world_view for s in scans], res.T_world_view, views, BLADES)
    assert np.nanmax(M) <= 0.5, f"worst pair {np.nanmax(M):.3f} mm (modulo the blade turn)"


@pytest.mark.slow
def test_pipeline_despikes_per_view_and_reports_it(tmp_path):
    """The register stage's despike units: the copies the voxel sizes and the prepare
    units use, and the counts in registration.json (here forced on small views)."""
    from recon_core.pipeline.ingest import load_views

    from .pipeline_helpers import run_job

    scans = _propeller(5, 20_000, 0)
    ws = run_job(scans, tmp_path, {"registration": {"despike": "always"}}, until="register")
    views = load_views(ws)
    assert all(v.is_structured for v in views)
    reg = ws.read_json("work/register/registration.json")
    scale = ws.read_json("work/register/scale.json")
    expected = [despike(v)[1] for v in views]
    assert [v["despiked"] for v in reg["views"]] == scale["despiked"] == expected
    assert all(n > 0.005 * len(v) for n, v in zip(expected, views, strict=True))
    assert not any(v["failed"] for v in reg["views"])
