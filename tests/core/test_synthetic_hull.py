"""Wigley hull: analytic formula, mesh, exact simulated scans (recon_core.synthetic.hull)."""

import numpy as np
import pytest

from recon_core.errors import ParameterError
from recon_core.synthetic import (
    WigleySurface,
    hull_scan_setup,
    load_mesh,
    simulate_scans,
    wigley_half_breadth,
    wigley_hull_mesh,
)
from recon_core.synthetic.checks import overlap_matrix
from recon_core.synthetic.meshes import triangle_normals
from recon_core.types import transform_points

L, B, T = 4000.0, 400.0, 250.0


def test_half_breadth_known_values():
    assert wigley_half_breadth(0.0, 0.0) == pytest.approx(B / 2)
    # y = 200 (1 - (2*1000/4000)^2)(1 - (125/250)^2) = 200 * 0.75 * 0.75
    assert wigley_half_breadth(1000.0, -125.0) == pytest.approx(112.5, rel=1e-15)
    assert wigley_half_breadth(-1000.0, -125.0) == pytest.approx(112.5, rel=1e-15)
    np.testing.assert_array_equal(wigley_half_breadth(np.array([2000.0, -2000.0, 0.0]),
                                                      np.array([-100.0, -30.0, -250.0])), 0.0)
    # Broadcasting: a (3, 1) x against a (4,) z.
    y = wigley_half_breadth(np.array([[0.0], [500.0], [1500.0]]), np.linspace(-250, 0, 4))
    assert y.shape == (3, 4)
    # Above the waterline: the vertical side (waterline value).
    assert wigley_half_breadth(500.0, 80.0) == wigley_half_breadth(500.0, 0.0)


def test_half_breadth_rejects_bad_dimensions():
    with pytest.raises(ParameterError):
        wigley_half_breadth(0.0, 0.0, length_mm=-1.0)
    with pytest.raises(ParameterError):
        wigley_hull_mesh(n_x=2)


def test_mesh_vertices_lie_on_the_analytic_surface():
    V, F = wigley_hull_mesh(n_x=401, n_z=61)
    y = wigley_half_breadth(V[:, 0], V[:, 2])
    assert np.max(np.abs(np.abs(V[:, 1]) - y)) <= 1e-9 * (B / 2)
    # Both sides, sharing only the centre-plane vertices (keel row + stem + stern).
    n_centre = 401 + 2 * (61 - 1)
    assert V.shape == (401 * 61 + 401 * 61 - n_centre, 3)
    assert F.shape == (2 * 2 * 400 * 60, 3) and F.dtype == np.int64 and V.dtype == np.float64
    assert (V[:, 1] > 0).sum() == (V[:, 1] < 0).sum()
    assert V[:, 0].min() == -L / 2 and V[:, 0].max() == L / 2
    assert V[:, 2].min() == -T and V[:, 2].max() == 0.0


def test_mesh_normals_point_out_of_the_hull():
    V, F = wigley_hull_mesh(n_x=101, n_z=21)
    n, area = triangle_normals(V, F)
    assert area.min() > 0  # no triangle lies in the centre plane
    c = V[F].mean(axis=1)
    assert np.all(np.sign(n[:, 1]) == np.sign(c[:, 1]))
    # Each triangle's normal agrees with the analytic gradient of |y| - h at its centroid.
    g = WigleySurface().gradient(c)
    g /= np.linalg.norm(g, axis=1, keepdims=True)
    assert np.min(np.einsum("ij,ij->i", n, g)) > 0.95


def test_freeboard_adds_vertical_sides():
    V, F = wigley_hull_mesh(freeboard_mm=60.0, n_x=81, n_z=13)
    above = V[:, 2] > 0
    assert above.any() and V[:, 2].max() == pytest.approx(60.0)
    np.testing.assert_allclose(np.abs(V[above, 1]), wigley_half_breadth(V[above, 0], 0.0), rtol=1e-12)
    n, _ = triangle_normals(V, F)
    assert np.all(np.sign(n[:, 1]) == np.sign(V[F].mean(axis=1)[:, 1]))


def test_formula_matches_the_openfoam_wigley_stl(shared_data):
    """Third-party cross-check: OpenFOAM's Wigley STL (L = 1 m, B/L = 0.1, T/L = 0.0625)
    fits our half-breadth within the 6e-5 m its SOURCE.md reports."""
    V, F = load_mesh(shared_data / "hull_wigley_openfoam" / "wigley.stl.gz", unit="m")
    assert F.shape[0] == 12896
    below = V[:, 2] <= 0
    y = wigley_half_breadth(V[below, 0], V[below, 2], 1000.0, 100.0, 62.5)
    err = np.abs(np.abs(V[below, 1]) - y)
    assert err.max() < 0.065  # mm
    assert np.median(err) < 0.02


@pytest.fixture(scope="module")
def exact_hull_scans():
    V, F, stations = hull_scan_setup(n_views=5, seed=0)
    scans = simulate_scans(V, F, stations, points_per_view=30_000, noise_sigma_mm=0.0,
                           outlier_fraction=0.0, seed=3, surface=WigleySurface())
    return V, F, stations, scans


def test_noise_free_scan_points_lie_on_the_analytic_surface(exact_hull_scans):
    _, _, _, scans = exact_hull_scans
    surf = WigleySurface()
    for s in scans:
        p = transform_points(s.T_world_view, s.view.points)
        y = wigley_half_breadth(p[:, 0], p[:, 2])
        assert np.max(np.abs(np.abs(p[:, 1]) - y)) < 1e-6
        assert np.all(p[:, 2] >= -T - 1e-6) and np.all(p[:, 2] <= 1e-6)
        assert s.view.meta["refine_dropped"] < 0.001 * len(s.view)
        # Grazing returns are gone: incidence <= 85 deg against the exact normal.
        g = surf.gradient(p)
        d = p - s.station_world
        cos = np.abs(np.einsum("ij,ij->i", g, d)) / (np.linalg.norm(g, axis=1) * np.linalg.norm(d, axis=1))
        assert cos.min() >= np.cos(np.radians(85.0)) - 1e-9


def test_mesh_only_hits_are_exact_on_the_triangles():
    """Without the analytic refinement the float64 hits lie on the mesh (distance ~1e-9)
    and off the analytic surface by at most the mesh's chordal error (~0.014 mm)."""
    V, F, stations = hull_scan_setup(n_views=3, seed=0)
    scans = simulate_scans(V, F, stations, points_per_view=20_000, noise_sigma_mm=0.0,
                           outlier_fraction=0.0, seed=1, random_frames=False)
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(V.astype(np.float32)), o3d.core.Tensor(F.astype(np.uint32)))
    for s in scans:
        p = transform_points(s.T_world_view, s.view.points)
        dist = scene.compute_distance(o3d.core.Tensor(p.astype(np.float32))).numpy()
        assert dist.max() < 2e-3  # float32 closest-point query on ~3 m coordinates
        off = np.abs(np.abs(p[:, 1]) - wigley_half_breadth(p[:, 0], p[:, 2]))
        assert off.max() < 0.02 and off.max() > 1e-4  # a mesh, not the analytic surface


def test_low_stations_see_the_bottom(exact_hull_scans):
    _, _, stations, scans = exact_hull_scans
    keel = scans[-1]
    assert keel.station_world[2] < -T and abs(keel.station_world[1]) < 1e-9
    p = transform_points(keel.T_world_view, keel.view.points)
    assert (p[:, 2] < -0.9 * T).mean() > 0.2
    assert (p[:, 1] > 0).mean() > 0.3 and (p[:, 1] < 0).mean() > 0.3  # both sides


def test_hull_setup_overlaps_link_every_view(exact_hull_scans):
    _, _, _, scans = exact_hull_scans
    M = overlap_matrix(scans)
    # Side views of the same side share most of it; the keel view links both sides.
    assert M[0, 1] > 0.5 and M[2, 3] > 0.5
    assert min(M[4, :4].max(), M[:4, 4].max()) > 0.2
    assert all(max(M[4, k], M[k, 4]) > 0.2 for k in range(4))


def test_hull_setup_stations_depend_on_the_seed_only_a_little():
    _, _, a = hull_scan_setup(n_views=5, seed=0)
    _, _, b = hull_scan_setup(n_views=5, seed=0)
    _, _, c = hull_scan_setup(n_views=5, seed=1)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert np.max(np.abs(a - c)) < 800.0  # jitter, not a different set-up
    _, _, f = hull_scan_setup(n_views=4, freeboard_mm=100.0)
    assert f.shape == (4, 3) and f[0, 2] == pytest.approx(100.0 - 0.4 * T, abs=0.05 * T)
    with pytest.raises(ParameterError):
        hull_scan_setup(n_views=2)


def test_asymmetric_hull_has_a_fuller_bow_and_an_exact_gradient():
    c = 0.2
    # y = 200 (1 - 0.25)(1 + 0.2 * 0.5)(1 - 0.25) at x = +1000, (1 - 0.2 * 0.5) at -1000
    assert wigley_half_breadth(1000.0, -125.0, asymmetry=c) == pytest.approx(112.5 * 1.1)
    assert wigley_half_breadth(-1000.0, -125.0, asymmetry=c) == pytest.approx(112.5 * 0.9)
    assert wigley_half_breadth(0.0, 0.0, asymmetry=c) == pytest.approx(B / 2)
    with pytest.raises(ParameterError, match="asymmetry"):
        WigleySurface(asymmetry=1.0)
    V, F = wigley_hull_mesh(n_x=101, n_z=21, asymmetry=c)
    surf = WigleySurface(asymmetry=c)
    assert np.max(np.abs(surf.residual(V))) <= 1e-9
    # the analytic gradient against central differences, off the centre plane
    rng = np.random.default_rng(0)
    p = np.stack([rng.uniform(-1900, 1900, 50), rng.uniform(20, 150, 50) * rng.choice([-1, 1], 50),
                  rng.uniform(-240, -10, 50)], 1)
    h = 1e-4
    num = np.stack([(surf.residual(p + h * e) - surf.residual(p - h * e)) / (2 * h)
                    for e in np.eye(3)], 1)
    np.testing.assert_allclose(surf.gradient(p), num, atol=1e-6)
    # no longer the same under a half turn about the vertical (x, y) -> (-x, -y)
    turned = V * np.array([-1.0, -1.0, 1.0])
    assert np.percentile(np.abs(surf.residual(turned)), 90) > 5.0
