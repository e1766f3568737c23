"""Blade-section parameters on exact sections: default propellers and the VP1304 PFF."""

import csv
from dataclasses import replace

import numpy as np
import pytest

from recon_core.errors import FittingError, ParameterError
from recon_core.sections import (
    blade_loops,
    blade_parameters,
    blade_table,
    cylindrical_section,
    design_mid_chord,
    fit_blade_section_curves,
    section_loop_3d,
    split_by_blade,
    unroll,
    write_blade_table_csv,
)
from recon_core.synthetic import blade_section_3d, default_propeller, propeller_mesh, vp1304_design
from recon_core.types import Mesh

X_BAR = np.array([0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95])


@pytest.fixture(scope="module")
def vp1304(shared_data):
    return vp1304_design(shared_data / "propeller_pptc_vp1304" / "case2_PPTC.PFF")


@pytest.fixture(scope="module")
def vp_mesh(vp1304):
    return Mesh(*propeller_mesh(vp1304))


def _segment_distance(q: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(Q,) distance of points to a polyline (K, 3)."""
    a, b = poly[:-1], poly[1:]
    keep = np.linalg.norm(b - a, axis=1) > 0
    a, b = a[keep], b[keep]
    ab = b - a
    t = np.clip(np.einsum("qkj,kj->qk", q[:, None, :] - a[None], ab) / np.einsum("kj,kj->k", ab, ab), 0, 1)
    return np.linalg.norm(q[:, None, :] - (a[None] + t[..., None] * ab[None]), axis=2).min(axis=1)


def _gt_loop_ux(design, x, theta_ref=0.0):
    suc, pre = blade_section_3d(design, x)
    loop = np.concatenate([suc, pre[::-1]])
    return unroll(loop, np.eye(4), x * design.radius_mm, theta_ref)


@pytest.mark.parametrize("right_handed", [True, False])
def test_exact_default_section_parameters(right_handed):
    d = replace(default_propeller(4), right_handed=right_handed)
    exp = design_mid_chord(d, d.r_over_R[1:-1])
    for i, x in enumerate(d.r_over_R[1:-1]):
        p = blade_parameters(_gt_loop_ux(d, x), x * d.radius_mm, d.radius_mm)
        assert p.right_handed is right_handed and p.le_upstream
        assert p.r_over_R == pytest.approx(x)
        assert p.chord_mm == pytest.approx(exp["chord_mm"][i], rel=2e-4)
        assert p.pitch_mm == pytest.approx(exp["pitch_mm"][i], rel=1e-3)  # measured <= 0.04 %
        assert p.pitch_angle_deg == pytest.approx(exp["pitch_angle_deg"][i], abs=0.02)
        assert p.skew_deg == pytest.approx(exp["skew_deg"][i], abs=0.01)
        assert p.rake_mm == pytest.approx(exp["rake_mm"][i], abs=0.01)
        assert p.max_thickness_mm == pytest.approx(d.max_thickness_mm[i + 1], abs=0.01)
        assert p.max_camber_mm == pytest.approx(d.max_camber_mm[i + 1], abs=0.01)


def test_pieces_in_any_order_give_the_same_parameters():
    d = default_propeller(5)
    loop = _gt_loop_ux(d, 0.6)
    whole = blade_parameters(loop, 0.6 * d.radius_mm)
    pieces = [loop[70:], loop[:31], loop[30:71][::-1]]  # shuffled, one reversed
    split = blade_parameters(pieces, 0.6 * d.radius_mm)
    for f in ("chord_mm", "pitch_mm", "skew_deg", "rake_mm", "max_thickness_mm"):
        assert getattr(split, f) == pytest.approx(getattr(whole, f), rel=1e-9, abs=1e-9)
    # a hole in the middle of the face is bridged
    holed = blade_parameters([loop[:80], loop[90:]], 0.6 * d.radius_mm)
    assert holed.chord_mm == pytest.approx(whole.chord_mm, rel=1e-6)
    assert holed.pitch_mm == pytest.approx(whole.pitch_mm, rel=1e-3)


def test_vp1304_exact_mesh_table_against_the_pff(vp1304, vp_mesh):
    """Chord and pitch on the exact mesh. The PFF's nose–tail line passes below the nose
    at the inner radii (LE offset 0.31 mm at r/R = 0.4, 0.14 mm at 0.5, 0 from 0.8 out),
    which no geometric nose definition recovers: measured 0.85 % / 0.31 % there,
    <= 0.1 % further out; chords <= 0.03 %."""
    tab = blade_table(vp_mesh, np.eye(4), 5, vp1304.radius_mm, X_BAR)
    exp = design_mid_chord(vp1304, X_BAR)
    dc = tab.values["chord_mm"] / exp["chord_mm"] - 1
    dp = tab.values["pitch_mm"] / exp["pitch_mm"] - 1
    assert np.abs(dc).max() < 0.001
    assert np.abs(dp).max() < 0.01
    assert np.abs(dp[X_BAR >= 0.6]).max() < 0.0015
    assert np.all(tab.n_blades == 5) and tab.right_handed and not tab.frame_flipped
    np.testing.assert_allclose(tab.spread["pitch_mm"], 0.0, atol=1e-6)  # identical blades
    np.testing.assert_allclose(tab.values["skew_deg"], exp["skew_deg"], atol=0.15)
    np.testing.assert_allclose(tab.values["rake_mm"], exp["rake_mm"], atol=0.25)
    i = [int(np.flatnonzero(vp1304.r_over_R == x)[0]) for x in X_BAR]
    np.testing.assert_allclose(tab.values["max_thickness_mm"], vp1304.max_thickness_mm[i], atol=0.02)
    # camber is measured from our nose–tail line: 0.16 / 0.07 mm lower at 0.4 / 0.5 where
    # the PFF's line passes below the nose (see above)
    outer = X_BAR >= 0.6
    np.testing.assert_allclose(tab.values["max_camber_mm"][outer], vp1304.max_camber_mm[i][outer], atol=0.03)
    np.testing.assert_allclose(tab.values["max_camber_mm"], vp1304.max_camber_mm[i], atol=0.2)


def test_a_frame_pointing_upstream_is_turned(vp1304, vp_mesh):
    T_up = np.diag([-1.0, 1.0, -1.0, 1.0])  # x upstream, blade 0 still on +y
    tab = blade_table(vp_mesh, T_up, 5, vp1304.radius_mm, [0.5, 0.7])
    assert tab.frame_flipped
    np.testing.assert_allclose(tab.T_world_prop, np.eye(4), atol=1e-12)
    ref = blade_table(vp_mesh, np.eye(4), 5, vp1304.radius_mm, [0.5, 0.7])
    for f in ("chord_mm", "pitch_mm", "rake_mm", "skew_deg"):
        np.testing.assert_allclose(tab.values[f], ref.values[f], atol=1e-9)


def test_blade_numbering_follows_the_frame(vp1304, vp_mesh):
    """Rotating the frame by one blade pitch about x renumbers the blades, nothing else."""
    a = 2 * np.pi / 5
    T = np.eye(4)
    T[1:3, 1:3] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    tab = blade_table(vp_mesh, T, 5, vp1304.radius_mm, [0.6])
    ref = blade_table(vp_mesh, np.eye(4), 5, vp1304.radius_mm, [0.6])
    np.testing.assert_allclose(tab.values["skew_deg"], ref.values["skew_deg"], atol=1e-6)
    np.testing.assert_allclose(tab.per_blade["chord_mm"], ref.per_blade["chord_mm"], atol=1e-6)


def test_blade_table_csv(vp1304, vp_mesh, tmp_path):
    tab = blade_table(vp_mesh, np.eye(4), 5, vp1304.radius_mm, [0.5, 0.7, 0.9], radial_offsets=(0.0,))
    path = write_blade_table_csv(tab, tmp_path / "blade_parameters.csv")
    rows = list(csv.DictReader(path.open()))
    assert [float(r["r_over_R"]) for r in rows] == [0.5, 0.7, 0.9]
    for r, c in zip(rows, tab.values["chord_mm"], strict=True):
        assert float(r["chord_mm"]) == pytest.approx(c, rel=1e-5)
        assert int(r["n_blades"]) == 5 and float(r["pitch_mm_spread"]) < 1e-3


def test_section_loops_and_curves_for_skinning(vp1304, vp_mesh):
    loops = []
    for x in (0.5, 0.7, 0.9):
        s = cylindrical_section(vp_mesh, x * vp1304.radius_mm)
        pieces = split_by_blade(s, np.eye(4), 5, 0.0)[0]
        ux = [unroll(p, np.eye(4), s.value_mm) for p in pieces]
        params = blade_parameters(ux, s.value_mm, vp1304.radius_mm)
        loop = section_loop_3d(ux, params, np.eye(4), n_side=80)
        assert loop.shape == (159, 3)
        np.testing.assert_array_equal(loop[0], loop[-1])
        np.testing.assert_allclose(np.hypot(loop[:, 1], loop[:, 2]), s.value_mm, atol=1e-9)
        # on the design section, within the mesh's chordal error between its points
        suc, pre = blade_section_3d(vp1304, x)
        gt = np.concatenate([suc, pre[::-1]])
        d = _segment_distance(loop, gt)
        assert np.median(d) < 0.005  # on the section polyline, up to its chord-to-arc sag
        assert d.max() < 0.15  # the TE point sits on the fitted camber line
        loops.append(loop)
    fits = fit_blade_section_curves(loops, tol_mm=0.05)
    assert len(fits) == 3 and all(f.converged for f in fits)
    assert len({f.n_ctrl for f in fits}) == 1  # one knot vector
    assert max(f.max_mm for f in fits) <= 0.05
    for f, loop in zip(fits, loops, strict=True):  # closed through the TE seam
        ends = f.arrays.ctrl[[0, -1]]
        np.testing.assert_allclose(ends, loop[[0, 0]], atol=1e-9)


def test_bad_sections_are_refused():
    with pytest.raises(ParameterError):
        blade_parameters(np.zeros((10, 2)) * np.nan, 50.0)
    with pytest.raises(ParameterError):
        blade_parameters(np.zeros((10, 2)), -1.0)
    with pytest.raises(FittingError):
        blade_parameters(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]), 50.0)
    with pytest.raises(FittingError):
        line = np.stack([np.linspace(0, 10, 20), np.linspace(0, 5, 20)], 1)
        blade_parameters(line, 50.0)
    with pytest.raises(ParameterError):
        blade_table(Mesh(np.zeros((3, 3)), np.array([[0, 1, 2]])), np.eye(4), 1, 100.0, [0.5])


def test_blade_loops_of_every_blade(vp1304, vp_mesh):
    loops, params = blade_loops(vp_mesh, np.eye(4), 5, vp1304.radius_mm, [0.5, 0.7, 0.9], n_side=40)
    assert loops.shape == (5, 3, 79, 3) and np.isfinite(loops).all()
    assert all(p is not None for row in params for p in row)
    # blade k is blade 0 turned by 2 pi k / 5 about x
    for k in range(1, 5):
        a = 2 * np.pi * k / 5
        Rk = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
        np.testing.assert_allclose(loops[k], loops[0] @ Rk.T, atol=1e-6)
    fits = fit_blade_section_curves(list(loops[2]), tol_mm=0.05)
    assert all(f.converged for f in fits)
