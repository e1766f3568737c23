"""The propeller bar on a Poisson mesh of simulated scans: VP1304 blade sections against
the PFF, Z, D and the hub radius from the points (the end-to-end test will be held to it).

Scans: 6 stations round the propeller, 100 k returns each, σ = 0.5 mm range noise and
1 % outliers, scanner frames (``random_frames=False``: no registration here); per-view
filtering (chord noise, outliers, PCA normals towards the scanner), the merged cloud's
bilateral filter, screened Poisson at depth 9 with the default trimming
(``build_mesh``). Measured on this set-up (seed 5): chords within 0.64 % (upper
quartile over the blades: the Poisson surface erodes the sub-millimetre edges by
0.1-0.5 mm per end, so per blade the chord runs short), pitch within 0.83 % (0.53 % and
0.83 % at r/R = 0.4 and 0.5, where the exact mesh already gives 0.85 % and 0.31 %: the
PFF's nose–tail line passes below the nose there); the blades scatter by 0.6-2.7 % in
pitch, so the bar rests on the median over five blades and on a mesh this dense (on a
depth-8 mesh of the same cloud pitch was off by 1.5 %). D within 0.07 mm, r_hub within
0.03 mm, the axis within 0.02 deg.
"""

import numpy as np
import pytest

from recon_core.filtering.chain import filter_merged, filter_view
from recon_core.meshing import build_mesh
from recon_core.params.meshing import MeshParams
from recon_core.sections import blade_table, design_mid_chord, write_blade_table_csv
from recon_core.segmentation import segment_propeller
from recon_core.synthetic import propeller_scan_setup, simulate_scans, vp1304_design
from recon_core.types import transform_normals, transform_points

X_BAR = np.array([0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95])


@pytest.fixture(scope="module")
def scanned(shared_data):
    design = vp1304_design(shared_data / "propeller_pptc_vp1304" / "case2_PPTC.PFF")
    V, F, S = propeller_scan_setup(design, n_views=6, seed=5)
    scans = simulate_scans(V, F, S, points_per_view=100_000, noise_sigma_mm=0.5, seed=5,
                           random_frames=False)
    P, N = [], []
    for s in scans:
        v, _ = filter_view(s.view)
        P.append(transform_points(s.T_world_view, v.points))
        N.append(transform_normals(s.T_world_view, v.normals))
    P, N, _ = filter_merged(np.concatenate(P), np.concatenate(N))
    mesh = build_mesh(P, N, MeshParams(depth=9)).mesh
    seg = segment_propeller(P, N)
    return design, P, mesh, seg


@pytest.mark.slow
def test_segmentation_of_the_scans(scanned):
    design, P, mesh, seg = scanned
    assert seg.blade_count == 5
    assert abs(seg.diameter_mm - design.diameter_mm) < 0.5
    assert abs(seg.hub_radius_mm - design.hub_radius_mm) < 0.2
    assert np.degrees(np.arccos(min(1.0, abs(seg.axis_dir[0])))) < 0.2
    assert seg.right_handed


@pytest.mark.slow
def test_blade_sections_of_the_poisson_mesh_against_the_pff(scanned, tmp_path):
    design, P, mesh, seg = scanned
    tab = blade_table(mesh, seg.T_world_prop, seg.blade_count, seg.tip_radius_mm, X_BAR)
    exp = design_mid_chord(design, X_BAR)
    dc = tab.values["chord_mm"] / exp["chord_mm"] - 1
    dp = tab.values["pitch_mm"] / exp["pitch_mm"] - 1
    assert np.abs(dc).max() < 0.01, dc
    assert np.abs(dp).max() < 0.01, dp
    assert tab.right_handed and not tab.frame_flipped
    assert np.all(tab.n_blades == 5)
    # skew is measured from the segmentation's blade-0 direction: compare its variation
    ds = tab.values["skew_deg"] - exp["skew_deg"]
    assert np.ptp(ds) < 0.5
    assert np.abs(tab.values["rake_mm"] - exp["rake_mm"]).max() < 0.6
    i = [int(np.flatnonzero(design.r_over_R == x)[0]) for x in X_BAR]
    # the Poisson surface thickens thin sections by a few tenths of a millimetre
    np.testing.assert_allclose(tab.values["max_thickness_mm"], design.max_thickness_mm[i], atol=0.6)
    assert write_blade_table_csv(tab, tmp_path / "blade_parameters.csv").stat().st_size > 0
