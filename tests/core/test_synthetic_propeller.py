"""Propellers: PFF parsing, section profiles, blade geometry, mesh and scans."""

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import ParameterError, ScanReadError
from recon_core.synthetic import (
    PropellerDesign,
    a08_meanline,
    blade_section_3d,
    default_propeller,
    naca66_thickness,
    propeller_mesh,
    propeller_scan_setup,
    simulate_scans,
    vp1304_design,
)
from recon_core.synthetic.checks import overlap_matrix
from recon_core.synthetic.meshes import triangle_normals
from recon_core.types import transform_points


@pytest.fixture(scope="module")
def pff_path(shared_data):
    return shared_data / "propeller_pptc_vp1304" / "case2_PPTC.PFF"


@pytest.fixture(scope="module")
def vp1304(pff_path):
    return vp1304_design(pff_path)


# --------------------------------------------------------------------------- PFF


def test_vp1304_header_and_table_values(vp1304):
    d = vp1304
    assert d.diameter_mm == 250.0 and d.hub_diameter_mm == 75.0 and d.hub_length_mm == 63.75
    assert d.blade_count == 5 and d.right_handed
    np.testing.assert_array_equal(
        d.r_over_R, [0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.975, 1.0])
    # Values read by hand from case2_PPTC.PFF.
    assert (d.chord_mm[0], d.pitch_mm[0], d.le_offset_mm[0]) == (45.0, 350.0, 18.25)
    assert (d.max_camber_mm[0], d.max_thickness_mm[0], d.rake_mm[0]) == (0.675, 13.525, 0.0)
    assert (d.chord_mm[1], d.pitch_mm[1], d.rake_mm[1]) == (56.25, 363.75, -0.5)
    assert (d.chord_mm[5], d.pitch_mm[5], d.le_offset_mm[5]) == (104.167, 408.75, 61.6666)
    assert (d.chord_mm[-1], d.pitch_mm[-1], d.le_offset_mm[-1], d.rake_mm[-1]) == (
        25.0, 338.75, -14.5834, -2.5)
    st, suc, pre = d.section_offsets[0]
    assert st.shape == suc.shape == pre.shape == (43,)
    assert (st[0], suc[0], pre[0]) == (-0.51822492e-03, 0.38848721, 0.38848721)
    assert (st[23], suc[23], pre[23]) == (0.49974089, 7.3910728, -6.0409155)
    assert (st[-1], suc[-1], pre[-1]) == (1.0, -0.98130996e-02, -0.98130996e-02)
    st, suc, pre = d.section_offsets[-1]
    assert (st[0], suc[1], pre[1]) == (-0.25957281e-04, 0.24230189e-01, -0.35729800e-02)
    assert np.all(d.skew_deg == 0.0)


def test_vp1304_against_the_particulars_sheet(vp1304):
    """geo.txt: P0.7 = 408.75 mm, C0.70 = 104.167 mm, P0.7/D = 1.635; the header
    MaxThick / MaxCamber agree with the offsets (as SOURCE.md checked)."""
    d = vp1304
    i = int(np.flatnonzero(d.r_over_R == 0.7)[0])
    assert d.pitch_mm[i] == 408.75 and d.chord_mm[i] == pytest.approx(104.167)
    assert d.pitch_mm[i] / d.diameter_mm == pytest.approx(1.635)
    for k, (_st, suc, pre) in enumerate(d.section_offsets):
        assert np.max(suc - pre) == pytest.approx(d.max_thickness_mm[k], abs=1e-3)
        assert np.max(0.5 * (suc + pre)) == pytest.approx(d.max_camber_mm[k], abs=1e-3)


def test_pff_errors_name_the_file(tmp_path, pff_path):
    with pytest.raises(ScanReadError, match="not found"):
        vp1304_design(tmp_path / "missing.PFF")
    text = pff_path.read_bytes()
    cut = tmp_path / "cut.PFF"
    cut.write_bytes(text[: len(text) // 2])
    with pytest.raises(ScanReadError, match="cut.PFF"):
        vp1304_design(cut)
    bad = tmp_path / "bad.PFF"
    bad.write_bytes(text.replace(b"350.00000", b"35O.00000", 1))
    with pytest.raises(ScanReadError, match="bad number"):
        vp1304_design(bad)
    other = tmp_path / "other.PFF"
    other.write_bytes(b"hello\r\n")
    with pytest.raises(ScanReadError, match="not a PFF"):
        vp1304_design(other)


# ------------------------------------------------------------------- profiles


def test_a08_meanline_matches_the_tabulated_values():
    """Abbott & von Doenhoff Appendix II, a = 0.8 (cli = 1): y_max/c = 0.0679 at x = 0.5;
    normalised ordinates as tabulated (e.g. in OpenProp)."""
    x = np.array([0.0, 0.0125, 0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 0.9, 0.95, 1.0])
    table = np.array([0.0, 0.0907, 0.2712, 0.4482, 0.6993, 0.8635, 0.9615, 0.9786, 0.7027,
                      0.3586, 0.1713, 0.0])
    y = a08_meanline(x)
    assert y.max() <= 0.0680 and a08_meanline(0.5) == pytest.approx(0.0679, abs=1e-4)
    np.testing.assert_allclose(y / a08_meanline(0.5), table, atol=2e-3)


def test_naca66_thickness_form():
    x = np.linspace(0, 1, 10001)
    t = naca66_thickness(x)
    assert t[0] == 0.0 and t.max() == pytest.approx(1.0, abs=1e-4)
    assert x[np.argmax(t)] == pytest.approx(0.45, abs=0.01)
    assert t[-1] == pytest.approx(0.0666)
    # Round nose: t grows like sqrt(x) near the leading edge.
    assert naca66_thickness(4e-4) / naca66_thickness(1e-4) == pytest.approx(2.0, rel=0.05)


# ------------------------------------------------------------------ sections


def _unwrap(points):
    """(K, 3) section points -> radius (K,), circumferential arc c = r theta, axial x."""
    r = np.hypot(points[:, 1], points[:, 2])
    theta = np.unwrap(np.arctan2(points[:, 2], points[:, 1]))
    return r, r * theta, points[:, 0]


def _nose_tail(design, k, suc, pre):
    """Recovered pitch, helix chord length, and the nose-tail line midpoint (c, x) of a
    section from its 3-D points only, correcting for the design's end offsets."""
    r, cs, xs = _unwrap(suc)
    _, cp, xp = _unwrap(pre)
    le = np.array([cs[0], xs[0]])
    te = 0.5 * (np.array([cs[-1], xs[-1]]) + np.array([cp[-1], xp[-1]]))
    v = le - te
    ang_obs = np.arctan2(-v[1], abs(v[0]))  # LE upstream (-x): angle below the rotation plane
    if design.section_offsets is None:
        y_le, y_te = 0.0, 0.0
        span = 1.0
    else:
        st, so, po = design.section_offsets[k]
        y_le, y_te = so[0], 0.5 * (so[-1] + po[-1])
        span = st[-1] - st[0]
    chord_obs = np.hypot(*v)
    dy = y_le - y_te
    # The observed LE-TE line is the nose-tail line turned by atan(dy / chord) towards
    # the suction side (which lies upstream); undo it.
    phi = ang_obs - np.arctan2(dy, np.sqrt(chord_obs**2 - dy**2))
    pitch = 2 * np.pi * r[0] * np.tan(phi)
    return pitch, np.sqrt(chord_obs**2 - dy**2) / span, r


@pytest.mark.parametrize("which", ["default", "vp1304"])
def test_section_pitch_chord_and_radius_from_the_geometry(which, vp1304):
    design = default_propeller() if which == "default" else vp1304
    for k, x in enumerate(design.r_over_R):
        suc, pre = blade_section_3d(design, x)
        assert suc.shape == pre.shape == (60, 3)
        pitch, chord, r = _nose_tail(design, k, suc, pre)
        np.testing.assert_allclose(r, x * design.radius_mm, rtol=1e-12)
        np.testing.assert_allclose(np.hypot(pre[:, 1], pre[:, 2]), x * design.radius_mm, rtol=1e-12)
        assert pitch == pytest.approx(design.pitch_mm[k], rel=1e-3), (x, pitch)
        assert chord == pytest.approx(design.chord_mm[k], rel=1e-3), (x, chord)


def test_default_section_thickness_skew_and_rake():
    d = default_propeller()
    for k, x in enumerate(d.r_over_R):
        suc, pre = blade_section_3d(d, x)
        _, cs, xs = _unwrap(suc)
        _, cp, xp = _unwrap(pre)
        # Thickness: distance between the sides at the same station, max = t_max.
        t = np.hypot(cs - cp, xs - xp)
        assert t.max() == pytest.approx(d.max_thickness_mm[k], rel=5e-3)
        # Mid-chord reference: the nose-tail midpoint sits at theta = skew, x = rake.
        le = np.array([cs[0], xs[0]])
        te = 0.5 * np.array([cs[-1] + cp[-1], xs[-1] + xp[-1]])
        mid = 0.5 * (le + te)
        r = x * d.radius_mm
        assert np.degrees(mid[0] / r) == pytest.approx(d.skew_deg[k], abs=1e-9)
        assert mid[1] == pytest.approx(d.rake_mm[k], abs=1e-9)
        # Suction side upstream of the pressure side (-x) for this right-handed design.
        assert np.mean(xs - xp) < 0


def test_vp1304_leading_edge_offset_places_the_section(vp1304):
    """PFF: the leading edge lies DistLeaEdge along the nose-tail line from the
    reference line (theta = 0 without skew)."""
    d = vp1304
    for k in (0, 5, 11):
        x = d.r_over_R[k]
        suc, _ = blade_section_3d(d, x)
        r = x * d.radius_mm
        phi = np.arctan2(d.pitch_mm[k], 2 * np.pi * r)
        st, so, _ = d.section_offsets[k]
        # LE point: xi = le - s0 * chord along t, y0 along n (right-handed: theta = -c / r).
        xi = d.le_offset_mm[k] - st[0] * d.chord_mm[k]
        c = xi * np.cos(phi) - so[0] * np.sin(phi)
        xa = -xi * np.sin(phi) - so[0] * np.cos(phi) + d.rake_mm[k]
        np.testing.assert_allclose(suc[0], [xa, r * np.cos(-c / r), r * np.sin(-c / r)], atol=1e-9)


def test_left_handed_is_the_mirror_image():
    rh = default_propeller()
    lh = PropellerDesign(**{**rh.__dict__, "right_handed": False})
    s1, p1 = blade_section_3d(rh, 0.7)
    s2, p2 = blade_section_3d(lh, 0.7)
    np.testing.assert_allclose(s2, s1 * [1, 1, -1], atol=1e-12)
    np.testing.assert_allclose(p2, p1 * [1, 1, -1], atol=1e-12)


def test_design_validation():
    d = default_propeller()
    base = dict(d.__dict__)
    with pytest.raises(ParameterError):
        PropellerDesign(**{**base, "r_over_R": d.r_over_R[::-1]})
    with pytest.raises(ParameterError):
        PropellerDesign(**{**base, "r_over_R": d.r_over_R * 0.9})  # tip not at 1.0
    with pytest.raises(ParameterError):
        PropellerDesign(**{**base, "chord_mm": d.chord_mm[:-1]})
    with pytest.raises(ParameterError):
        PropellerDesign(**{**base, "hub_diameter_mm": 300.0})
    with pytest.raises(ParameterError):
        PropellerDesign(**{**base, "blade_count": 0})
    with pytest.raises(ParameterError):
        blade_section_3d(d, 0.1)  # below the root section
    with pytest.raises(ParameterError, match="hub"):
        propeller_mesh(PropellerDesign(**{**base, "hub_length_mm": 20.0}))
    with pytest.raises(ParameterError):
        default_propeller(blade_count=1)


# ---------------------------------------------------------------------- mesh


@pytest.mark.parametrize("which", ["default", "vp1304"])
def test_mesh_normals_face_outward_and_contain_the_design_sections(which, vp1304):
    design = default_propeller() if which == "default" else vp1304
    V, F = propeller_mesh(design)
    assert V.dtype == np.float64 and F.dtype == np.int64
    n, area = triangle_normals(V, F)
    assert area.min() > 0
    assert np.hypot(V[:, 1], V[:, 2]).max() == pytest.approx(design.radius_mm, abs=1e-9)
    # Every first hit of rays from all round is on the front of its triangle.
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(V.astype(np.float32)), o3d.core.Tensor(F.astype(np.uint32)))
    rng = np.random.default_rng(0)
    origins = rng.normal(size=(200_000, 3))
    origins *= 600.0 / np.linalg.norm(origins, axis=1, keepdims=True)
    aim = rng.uniform(-1, 1, size=origins.shape) * [40, 125, 125]
    d = aim - origins
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    ans = scene.cast_rays(o3d.core.Tensor(np.concatenate([origins, d], 1).astype(np.float32)))
    ids = ans["primitive_ids"].numpy()
    hit = ids != o3d.t.geometry.RaycastingScene.INVALID_ID
    assert hit.mean() > 0.3
    facing = np.einsum("ij,ij->i", n[ids[hit].astype(np.int64)], d[hit])
    assert np.all(facing < 0)
    # The design sections are mesh vertices (blade 0).
    for x in design.r_over_R[[0, 4, -1]]:
        suc, pre = blade_section_3d(design, x)
        tree_d = np.min(np.linalg.norm(V[None, :, :] - suc[::7, None, :], axis=2), axis=1)
        assert tree_d.max() < 1e-9


@pytest.fixture(scope="module")
def vp1304_scans(vp1304):
    V, F, stations = propeller_scan_setup(vp1304, n_views=5, seed=0)
    return V, F, simulate_scans(V, F, stations, points_per_view=60_000, noise_sigma_mm=0.0,
                                outlier_fraction=0.0, seed=5)


@pytest.fixture(scope="module")
def default_scans():
    V, F, stations = propeller_scan_setup(None, n_views=5, seed=0)
    return V, F, simulate_scans(V, F, stations, points_per_view=60_000, noise_sigma_mm=0.0,
                                outlier_fraction=0.0, seed=5)


def _blade_count(p, design):
    """Blades crossing the ring 0.6 R..0.7 R: runs of occupied 2-deg angle bins."""
    r = np.hypot(p[:, 1], p[:, 2])
    ring = (r > 0.6 * design.radius_mm) & (r < 0.7 * design.radius_mm)
    theta = np.degrees(np.arctan2(p[ring, 2], p[ring, 1])) % 360
    occ = np.bincount((theta // 2).astype(int), minlength=180) > 0
    return int(np.sum(occ & ~np.roll(occ, 1)))


@pytest.mark.parametrize("which", ["default", "vp1304"])
def test_scanned_blade_count_diameter_and_both_faces(which, vp1304, vp1304_scans, default_scans):
    design = default_propeller() if which == "default" else vp1304
    V, F, scans = default_scans if which == "default" else vp1304_scans
    P = np.concatenate([transform_points(s.T_world_view, s.view.points) for s in scans])
    assert _blade_count(P, design) == design.blade_count
    r = np.hypot(P[:, 1], P[:, 2])
    assert r.max() <= design.radius_mm + 1e-6
    assert design.radius_mm - r.max() < 0.1
    # Both faces: from downstream (x > 0) and upstream stations, blade points seen.
    blade = r > design.hub_radius_mm + 2
    seen_from = np.concatenate([np.full(len(s.view), np.sign(s.station_world[0])) for s in scans])
    assert (blade & (seen_from > 0)).sum() > 10_000 and (blade & (seen_from < 0)).sum() > 10_000
    # Inside the hub radius only the hub's ends are seen: the sunk blade roots stay hidden.
    inner = r < 0.97 * design.hub_radius_mm
    assert inner.sum() > 100
    assert np.all(np.abs(P[inner, 0]) > 0.5 * design.hub_length_mm - 0.15 * design.hub_radius_mm)


def test_propeller_setup_neighbours_overlap(default_scans, vp1304_scans):
    for _, _, scans in (default_scans, vp1304_scans):
        M = overlap_matrix(scans)
        n = len(scans)
        for i in range(n):
            j = (i + 1) % n
            assert max(M[i, j], M[j, i]) > 0.25, (i, j, M[i, j], M[j, i])
