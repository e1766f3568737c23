"""The ray-cast scanner (recon_core.synthetic.scanner): poses, noise, outliers, scan order."""

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import CancelledError, ParameterError
from recon_core.synthetic import (
    WigleySurface,
    hull_scan_setup,
    propeller_scan_setup,
    ring_stations,
    simulate_scans,
)
from recon_core.types import invert_rigid, transform_points

SIGMA = 0.5


def _scene(V, F):
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(V.astype(np.float32)), o3d.core.Tensor(F.astype(np.uint32)))
    return scene


@pytest.fixture(scope="module")
def propeller():
    return propeller_scan_setup(n_views=5, seed=0)


@pytest.fixture(scope="module")
def noisy_propeller_scans(propeller):
    V, F, stations = propeller
    return simulate_scans(V, F, stations, points_per_view=40_000, noise_sigma_mm=SIGMA,
                          outlier_fraction=0.01, seed=11)


def _along_ray_residual(scene, station, p_world):
    """Range of each point minus the range of the first surface hit along the same ray."""
    d = p_world - station
    rng = np.linalg.norm(d, axis=1)
    d /= rng[:, None]
    rays = np.concatenate([np.broadcast_to(station, d.shape), d], 1).astype(np.float32)
    t = scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy().astype(np.float64)
    return rng - t


def test_poses_are_rigid_far_from_identity_and_map_to_the_world(propeller, noisy_propeller_scans):
    V, F, stations = propeller
    angles = []
    for k, s in enumerate(noisy_propeller_scans):
        T = s.T_world_view
        R = T[:3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
        angles.append(np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))))
        np.testing.assert_array_equal(s.station_world, stations[k])
        assert s.view.name == f"station_{k}" and s.view.points.dtype == np.float64
        assert s.view.T_world_view_hint is None and s.view.is_structured
        # The view's own frame is not the world: raw points are far from the mesh.
        assert np.linalg.norm(T[:3, 3] - stations[k]) > 1.0 or angles[-1] > 5
    assert np.median(angles) > 30  # uniform on SO(3): median angle ~126 deg


def test_scanner_frames_when_not_random(propeller):
    V, F, stations = propeller
    scans = simulate_scans(V, F, stations[:2], points_per_view=5_000, seed=2, random_frames=False)
    for s, st in zip(scans, stations[:2], strict=True):
        expected = np.eye(4)
        expected[:3, 3] = st
        np.testing.assert_array_equal(s.T_world_view, expected)
        # In the scanner frame the range is |p|.
        assert np.linalg.norm(s.view.points, axis=1).min() > 500


def test_noise_is_sigma_along_the_ray_and_outliers_are_exactly_the_flagged_points(
        propeller, noisy_propeller_scans):
    V, F, _ = propeller
    scene = _scene(V, F)
    for s in noisy_propeller_scans:
        p = transform_points(s.T_world_view, s.view.points)
        res = _along_ray_residual(scene, s.station_world, p)
        m = s.outlier_mask
        assert m.sum() == round(0.01 * len(p)) == s.view.meta["n_outliers"]
        rms = np.sqrt(np.mean(res[~m] ** 2))
        assert abs(rms - SIGMA) < 0.1 * SIGMA, rms
        assert abs(np.mean(res[~m])) < 0.05 * SIGMA
        assert np.all(np.abs(res[~m]) < 6 * SIGMA)
        assert np.all(np.abs(res[m]) >= 5 * SIGMA - 1e-3)
        assert np.all(np.abs(res[m]) <= 50 * SIGMA + 1e-3)


def test_distance_to_mesh_matches_sigma_times_incidence(propeller, noisy_propeller_scans):
    """Range noise sigma along the ray is sigma * cos(incidence) off the surface: the RMS
    closest-point distance equals sigma * sqrt(mean cos^2) within 10 %."""
    V, F, _ = propeller
    scene = _scene(V, F)
    for s in noisy_propeller_scans:
        p = transform_points(s.T_world_view, s.view.points)[~s.outlier_mask]
        ans = scene.compute_closest_points(o3d.core.Tensor(p.astype(np.float32)))
        q = ans["points"].numpy().astype(np.float64)
        n = ans["primitive_normals"].numpy().astype(np.float64)
        dist = np.linalg.norm(p - q, axis=1)
        d = p - s.station_world
        cos = np.abs(np.einsum("ij,ij->i", n, d)) / np.linalg.norm(d, axis=1)
        expected = SIGMA * np.sqrt(np.mean(cos**2))
        rms = np.sqrt(np.mean(dist**2))
        assert abs(rms - expected) < 0.1 * expected, (rms, expected)


def test_intensity_is_cos_incidence_and_normals_face_the_scanner(propeller):
    V, F, stations = propeller
    s = simulate_scans(V, F, stations[:1], points_per_view=10_000, seed=4, with_normals=True,
                       noise_sigma_mm=0.0, outlier_fraction=0.0)[0]
    n = s.view.normals
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    st_view = transform_points(invert_rigid(s.T_world_view), s.station_world[None])[0]
    to_scanner = st_view - s.view.points
    to_scanner /= np.linalg.norm(to_scanner, axis=1, keepdims=True)
    cos = np.einsum("ij,ij->i", n, to_scanner)
    np.testing.assert_allclose(cos, s.view.intensity, atol=1e-9)
    assert cos.min() >= np.cos(np.radians(85)) - 1e-9


def test_points_per_view_is_met_and_max_range_is_respected(propeller):
    V, F, stations = propeller
    scans = simulate_scans(V, F, stations, points_per_view=20_000, seed=5)
    for s in scans:
        assert abs(len(s.view) - 20_000) < 0.05 * 20_000
    limit = 950.0
    scans = simulate_scans(V, F, stations[:2], points_per_view=5_000, seed=5, noise_sigma_mm=0.0,
                           outlier_fraction=0.0, max_range_mm=limit, random_frames=False)
    for s in scans:
        assert np.linalg.norm(s.view.points, axis=1).max() <= limit + 1e-9


def test_rows_and_columns_are_scan_lines_in_raster_order():
    V, F, stations = hull_scan_setup(n_views=3, seed=0)
    scans = simulate_scans(V, F, stations, points_per_view=20_000, noise_sigma_mm=0.0,
                           outlier_fraction=0.0, seed=2, surface=WigleySurface())
    for s in scans:
        v = s.view
        n_rows, n_cols = v.meta["grid_shape"]
        assert v.row.dtype == np.int32 and v.col.dtype == np.int32
        assert v.row.min() >= 0 and v.row.max() < n_rows and v.col.max() < n_cols
        flat = v.row.astype(np.int64) * n_cols + v.col
        assert np.all(np.diff(flat) > 0)  # row-major, no repeats
        same_row = v.row[1:] == v.row[:-1]
        assert np.mean(v.col[1:][same_row] - v.col[:-1][same_row] == 1) > 0.95
        # Rows are lines of constant elevation, row 0 at the top; columns: azimuth.
        p = transform_points(s.T_world_view, v.points) - s.station_world
        el = np.arctan2(p[:, 2], np.hypot(p[:, 0], p[:, 1]))
        step = np.radians(v.meta["angular_step_deg"])
        el_expected = np.radians(v.meta["elevation_range_deg"][1]) - step * v.row
        np.testing.assert_allclose(el, el_expected, atol=1e-9)
        # Chord heights (the paper's chord-deviation measure) on triples of consecutive
        # columns are those of a smooth curve: h <= l^2 kappa / 8 for a chord of length l,
        # kappa <= the hull's largest curvature B / T^2 = 0.0064 / mm plus the bend of the
        # scan cone (a circle of radius r_h about the vertical: tan|el| / r_h), except
        # across the keel crease and silhouettes; far below a 2-3 sigma filter threshold.
        i = np.flatnonzero((v.row[2:] == v.row[:-2]) & (v.col[2:] - v.col[:-2] == 2))
        a, b, c = p[i], p[i + 1], p[i + 2]
        chord = np.linalg.norm(c - a, axis=1)
        h = np.linalg.norm(np.cross(b - a, c - a), axis=1) / chord
        r_h = np.hypot(b[:, 0], b[:, 1])
        kappa = 400.0 / 250.0**2 + np.abs(b[:, 2]) / r_h**2
        bound = 1.05 * chord**2 * kappa / 8 + 1e-9
        assert np.mean(h <= bound) > 0.98
        assert np.median(h) < 0.02
        assert i.size > 0.9 * len(v)


def test_same_seed_same_scans_distinct_seeds_differ(propeller):
    V, F, stations = propeller
    kw = dict(points_per_view=8_000, noise_sigma_mm=SIGMA, outlier_fraction=0.02)
    a = simulate_scans(V, F, stations[:2], seed=7, **kw)
    b = simulate_scans(V, F, stations[:2], seed=7, **kw)
    c = simulate_scans(V, F, stations[:2], seed=8, **kw)
    for x, y, z in zip(a, b, c, strict=True):
        np.testing.assert_array_equal(x.view.points, y.view.points)
        np.testing.assert_array_equal(x.view.row, y.view.row)
        np.testing.assert_array_equal(x.outlier_mask, y.outlier_mask)
        np.testing.assert_array_equal(x.T_world_view, y.T_world_view)
        assert not np.allclose(x.T_world_view, z.T_world_view)
        # Same grid (same geometry), different noise and outliers.
        np.testing.assert_array_equal(x.view.col, z.view.col)
        pw_x = transform_points(x.T_world_view, x.view.points)
        pw_z = transform_points(z.T_world_view, z.view.points)
        assert np.sqrt(np.mean(np.sum((pw_x - pw_z) ** 2, 1))) > 0.3 * SIGMA
        assert not np.array_equal(x.outlier_mask, z.outlier_mask)


def test_pose_hints_have_the_requested_error(propeller):
    V, F, stations = propeller
    scans = simulate_scans(V, F, stations[:3], points_per_view=5_000, seed=9,
                           pose_hint_error=(5.0, 20.0))
    for s in scans:
        H = s.view.T_world_view_hint
        D = H @ invert_rigid(s.T_world_view)  # the world-frame perturbation
        ang = np.degrees(np.arccos(np.clip((np.trace(D[:3, :3]) - 1) / 2, -1, 1)))
        assert ang == pytest.approx(5.0, abs=1e-9)
        c = transform_points(s.T_world_view, s.view.points).mean(axis=0)
        assert np.linalg.norm(transform_points(D, c[None])[0] - c) == pytest.approx(20.0, abs=1e-9)
    exact = simulate_scans(V, F, stations[:1], points_per_view=2_000, seed=9,
                           pose_hint_error=(0.0, 0.0))[0]
    np.testing.assert_allclose(exact.view.T_world_view_hint, exact.T_world_view, atol=1e-12)


def test_target_point_narrows_the_window(propeller):
    V, F, stations = propeller
    aim = V[np.argmax(V[:, 1])]  # a blade tip vertex
    s = simulate_scans(V, F, stations[:1], target=aim, points_per_view=3_000, seed=1,
                       noise_sigma_mm=0.0, outlier_fraction=0.0, random_frames=False)[0]
    to_aim = (aim - stations[0]) / np.linalg.norm(aim - stations[0])
    d = s.view.points / np.linalg.norm(s.view.points, axis=1, keepdims=True)
    assert np.degrees(np.arccos(np.clip(d @ to_aim, -1, 1))).max() < 1.5  # 1 deg margin
    assert abs(len(s.view) - 3_000) < 150


def test_ring_stations_geometry():
    st = ring_stations([10.0, 20.0, 30.0], 500.0, 4, height_mm=-100.0, start_deg=90.0)
    np.testing.assert_allclose(st, [[10, 520, -70], [-490, 20, -70], [10, -480, -70], [510, 20, -70]],
                               atol=1e-9)
    with pytest.raises(ParameterError):
        ring_stations([0, 0, 0], -1.0, 3)


def test_bad_inputs_raise_parameter_errors(propeller):
    V, F, stations = propeller
    with pytest.raises(ParameterError):
        simulate_scans(V, F, stations[:, :2])
    with pytest.raises(ParameterError):
        simulate_scans(V, F, stations, noise_sigma_mm=-1.0)
    with pytest.raises(ParameterError):
        simulate_scans(V, F, stations, outlier_fraction=0.6)
    with pytest.raises(ParameterError):
        simulate_scans(V, F + V.shape[0], stations)
    with pytest.raises(ParameterError):
        simulate_scans(V * np.nan, F, stations)
    with pytest.raises(ParameterError, match="sees no surface"):
        simulate_scans(V, F, stations[:1], max_range_mm=10.0)
    with pytest.raises(ParameterError, match="coincides"):
        simulate_scans(V, F, V[:1])


def test_progress_callback_can_cancel(propeller):
    V, F, stations = propeller
    calls = []
    simulate_scans(V, F, stations[:2], points_per_view=2_000,
                   progress=lambda f, m: calls.append(f))
    assert calls[0] == 0.0 and calls[-1] == 1.0 and len(calls) == 3
    with pytest.raises(CancelledError):
        simulate_scans(V, F, stations[:2], points_per_view=2_000, progress=lambda f, m: False)
