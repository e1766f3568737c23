"""Simulated scans of real test-ship hulls (KCS, KVLCC2, DTMB 5415 model OBJs) through the
whole pipeline; the surfaces against the original mesh.

Issue bar: the fitted surfaces' deviation from the original mesh has p95 ≤ 1 mm at model
scale. Measured where the surfaces stand for data: at the foot points of the scan points
on them (a patch's corners beyond the data are not surface the model claims). The scans
come as one E57 with rough scan poses (2° and 20 mm off), refined by the registration.
"""

import numpy as np
import pytest

from recon_core import synthetic as syn
from recon_core.deviation import deviation_report, project_on_mesh
from recon_core.pipeline.filter import load_scan_points
from recon_core.pipeline.fit import load_patches
from recon_core.types import Mesh

from .pipeline_helpers import run_job, to_truth, under_keel_stations

HULLS = {
    "kcs": "hull_kcs_model_obj/KCS_ship.obj",
    "kvlcc2": "hull_kvlcc2_model_obj/KVLCC2_ship.obj",
    "dtmb5415": "hull_dtmb5415_model_obj/DTMB5415_ship.obj",
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(HULLS))
def test_real_hull_surfaces_within_a_millimetre_of_the_design(name, shared_data, tmp_path):
    V, F = syn.load_mesh(shared_data / HULLS[name], unit="m")
    V, F, ring = syn.mesh_scan_setup(V, F, n_views=6, seed=2)
    stations = np.vstack([ring, under_keel_stations(V)])
    scans = syn.simulate_scans(V, F, stations, points_per_view=120_000, noise_sigma_mm=0.3,
                               outlier_fraction=0.01, seed=2, pose_hint_error=(2.0, 20.0))
    ws = run_job(scans, tmp_path, {"object": {"kind": "hull"}}, until="fit", fmt="e57")
    points = load_scan_points(ws)
    rep = deviation_report(points, load_patches(ws))
    feet = to_truth(scans, ws, rep.foot[~rep.outside])
    d = np.abs(project_on_mesh(feet, Mesh(V, F)).distance)
    p95 = float(np.percentile(d, 95))
    assert p95 <= 1.0, f"{name}: surfaces vs design mesh p95 {p95:.3f} mm (median {np.median(d):.3f})"
