"""The whole pipeline on simulated scans of the PPTC VP1304 propeller (SVA's design table).

Issue bar: registration → filtering → fitting recovers Z = 5, D within 0.5 mm, and pitch
and chord at each r/R from 0.4 to 0.95 within 1 % of the table. Plus the job's artifacts,
a valid report, and STEP / IGES files that read back exactly.

The scans come as one E57 whose scan poses are a rough guess (3° and 5 mm off each true
pose, as a total station or a scanner's own registration gives): registration refines
them (coarse from the hints, ICP, pose graph), so this measures the modelling. The bars
for registration from no hints at all are in tests/core/test_registration_synthetic.py.
"""

import json

import numpy as np
import pytest

from recon_core import synthetic as syn

from .pipeline_helpers import run_job

RADII = (0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95)


@pytest.fixture(scope="module")
def vp1304_job(tmp_path_factory, shared_data):
    design = syn.vp1304_design(shared_data / "propeller_pptc_vp1304" / "case2_PPTC.PFF")
    V, F, stations = syn.propeller_scan_setup(design, n_views=6, seed=1)
    scans = syn.simulate_scans(V, F, stations, points_per_view=100_000, noise_sigma_mm=0.5,
                               outlier_fraction=0.01, seed=1, pose_hint_error=(3.0, 5.0))
    params = {"object": {"kind": "propeller"}, "sections": {"r_over_R": list(RADII)}}
    ws = run_job(scans, tmp_path_factory.mktemp("vp1304"), params, fmt="e57")
    return design, ws


@pytest.mark.slow
def test_vp1304_blade_count_and_diameter(vp1304_job):
    _, ws = vp1304_job
    prop = ws.read_json("report.json")["propeller"]
    assert prop["Z"] == 5
    assert abs(prop["diameter_mm"] - 250.0) <= 0.5, prop["diameter_mm"]


@pytest.mark.slow
@pytest.mark.parametrize("field,design_field", [("pitch_mm", "pitch_mm"), ("chord_mm", "chord_mm")])
def test_vp1304_pitch_and_chord_within_one_percent(vp1304_job, field, design_field):
    design, ws = vp1304_job
    rows = ws.read_json("report.json")["propeller"]["blade_parameters"]
    table = np.interp(RADII, design.r_over_R, getattr(design, design_field))
    got = np.array([r[field] for r in rows])
    err = 100.0 * (got / table - 1.0)
    assert np.all(np.abs(err) <= 1.0), dict(zip(RADII, np.round(err, 2), strict=True))


@pytest.mark.slow
def test_vp1304_cad_files_read_back(vp1304_job, repo_root):
    import jsonschema

    _, ws = vp1304_job
    report = ws.read_json("report.json")
    jsonschema.validate(report, json.loads((repo_root / "report.schema.json").read_text()))
    files = report["export"]["files"]
    for name in ("surface.step", "surface.igs"):
        v = files[name]["verification"]
        assert v["ok"] and v["same_face_count"] and v["shell_valid"], (name, v)
        assert v["max_sample_error_mm"] <= 1e-4
    assert files["surface.step"]["n_faces"] == 6  # the hub and five blades
    for name in ("blade_parameters.csv", "sections.png", "deviation.png", "report.html"):
        assert ws.exists(name), name
