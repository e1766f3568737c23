"""load_mesh (OBJ / STL test objects) and mesh_scan_setup on the third-party hulls."""

import gzip
import shutil

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import ParameterError, ScanReadError
from recon_core.synthetic import load_mesh, mesh_scan_setup, simulate_scans, wigley_hull_mesh
from recon_core.synthetic.checks import overlap_matrix
from recon_core.synthetic.meshes import triangle_normals
from recon_core.types import transform_points


def _face_sizes(path):
    return np.array([len(line.split()) - 1 for line in path.read_text().splitlines()
                     if line.startswith("f ")])


def test_kcs_obj_polygons_units_and_axes(shared_data):
    path = shared_data / "hull_kcs_model_obj" / "KCS_ship.obj"
    V, F = load_mesh(path)  # metres -> mm
    sizes = _face_sizes(path)
    assert V.shape == (32779, 3) and F.shape == (int((sizes - 2).sum()), 3)
    assert F.min() >= 0 and F.max() < V.shape[0]
    # SOURCE.md: |y| <= 0.5095 m, keel at z = -0.3418 m, x from about -3.9 to +3.7 m.
    assert np.abs(V[:, 1]).max() == pytest.approx(509.5, abs=0.5)
    assert V[:, 2].min() == pytest.approx(-341.8, abs=0.5)
    assert -4000 < V[:, 0].min() < -3800 and 3600 < V[:, 0].max() < 3800


def test_obj_matches_open3d_reader(shared_data, tmp_path):
    """Cross-check against Open3D's OBJ reader (tinyobjloader) on the propeller OBJ."""
    src = shared_data / "propeller_openfoam_tutorial" / "propeller.obj.gz"
    V, F = load_mesh(src, unit="mm")
    plain = tmp_path / "propeller.obj"
    with gzip.open(src, "rb") as fi, open(plain, "wb") as fo:
        shutil.copyfileobj(fi, fo)
    m = o3d.io.read_triangle_mesh(str(plain))
    Vo, Fo = np.asarray(m.vertices), np.asarray(m.triangles)
    assert V.shape == (19097, 3) and F.shape == (37240, 3)
    assert Fo.shape == F.shape
    # Open3D may reorder vertices; compare the triangles' corner coordinates.
    np.testing.assert_allclose(np.sort(V[F].reshape(-1, 9), axis=0),
                               np.sort(Vo[Fo].reshape(-1, 9), axis=0), atol=1e-6)
    # SOURCE.md: tip radius 0.1137 m about the y axis.
    assert np.hypot(V[:, 0], V[:, 2]).max() == pytest.approx(0.1137, abs=1e-4)


def test_binary_stl_round_trip_through_open3d(tmp_path):
    V, F = wigley_hull_mesh(n_x=21, n_z=6)
    m = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(V / 1000.0),
                                  o3d.utility.Vector3iVector(F.astype(np.int32)))
    m.compute_triangle_normals()
    path = tmp_path / "hull.stl"
    assert o3d.io.write_triangle_mesh(str(path), m)  # binary (Open3D writes no ASCII STL)
    V2, F2 = load_mesh(path, unit="m")
    assert F2.shape == F.shape and V2.shape == V.shape  # corners merged back
    np.testing.assert_allclose(V2[F2], V[F], atol=1e-3)  # float32 in the file
    gz = tmp_path / "hull.stl.gz"
    gz.write_bytes(gzip.compress(path.read_bytes()))
    V3, F3 = load_mesh(gz, unit="m")
    np.testing.assert_array_equal(V3, V2)
    np.testing.assert_array_equal(F3, F2)


def test_ascii_stl_matches_open3d_reader(shared_data, tmp_path):
    src = shared_data / "hull_wigley_openfoam" / "wigley.stl.gz"
    V, F = load_mesh(src, unit="mm")
    plain = tmp_path / "wigley.stl"
    plain.write_bytes(gzip.decompress(src.read_bytes()))
    m = o3d.io.read_triangle_mesh(str(plain))
    Vo, Fo = np.asarray(m.vertices), np.asarray(m.triangles)
    assert F.shape == Fo.shape == (12896, 3)
    np.testing.assert_allclose(np.sort(V[F].reshape(-1, 9), axis=0),
                               np.sort(Vo[Fo].reshape(-1, 9), axis=0), atol=1e-6)
    # Shared vertices: a closed surface has about half as many vertices as triangles.
    assert V.shape[0] < 0.6 * F.shape[0]


def test_obj_relative_indices_texture_slashes_and_fans(tmp_path):
    p = tmp_path / "poly.obj"
    p.write_text(
        "# test\ng a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n"
        "vt 0 0\nvn 0 0 1\n"
        "f 1/1/1 2/1/1 3/1/1 5//1 4\r\n"
        "f\t-3 -2 -1\n"
    )
    V, F = load_mesh(p, unit="cm")
    np.testing.assert_allclose(V[4], [5.0, 15.0, 0.0])
    np.testing.assert_array_equal(F, [[0, 1, 2], [0, 2, 4], [0, 4, 3], [2, 3, 4]])
    _, area = triangle_normals(V, F)
    assert area[:3].sum() == pytest.approx(100.0 + 25.0)  # square + roof triangle, cm -> mm


def test_load_mesh_errors(tmp_path):
    with pytest.raises(ScanReadError, match="not found"):
        load_mesh(tmp_path / "none.obj")
    (tmp_path / "x.ply").write_text("ply\n")
    with pytest.raises(ScanReadError, match="extension"):
        load_mesh(tmp_path / "x.ply")
    (tmp_path / "e.obj").write_text("# nothing\n")
    with pytest.raises(ScanReadError, match="no 'v'"):
        load_mesh(tmp_path / "e.obj")
    (tmp_path / "o.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(ScanReadError, match="out of range"):
        load_mesh(tmp_path / "o.obj")
    (tmp_path / "z.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
    with pytest.raises(ScanReadError, match="index 0"):
        load_mesh(tmp_path / "z.obj")
    (tmp_path / "g.stl").write_bytes(b"\x00" * 100)
    with pytest.raises(ScanReadError):
        load_mesh(tmp_path / "g.stl")
    (tmp_path / "t.obj.gz").write_bytes(b"not gzip")
    with pytest.raises(ScanReadError):
        load_mesh(tmp_path / "t.obj.gz")
    with pytest.raises(ParameterError):
        load_mesh(tmp_path / "o.obj", unit="furlong")


def _connected(M, threshold):
    """Is the graph with an edge wherever either view shares > threshold connected?"""
    A = np.maximum(M, M.T) > threshold
    seen, todo = {0}, [0]
    while todo:
        i = todo.pop()
        for j in np.flatnonzero(A[i]):
            if int(j) not in seen:
                seen.add(int(j))
                todo.append(int(j))
    return len(seen) == M.shape[0]


def test_mesh_scan_setup_on_the_kcs_hull(shared_data):
    V, F = load_mesh(shared_data / "hull_kcs_model_obj" / "KCS_ship.obj")
    V, F, stations = mesh_scan_setup(V, F, n_views=5, seed=0)
    assert stations.shape == (5, 3)
    scans = simulate_scans(V, F, stations, points_per_view=15_000, noise_sigma_mm=0.3,
                           outlier_fraction=0.0, seed=1)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(V.astype(np.float32)), o3d.core.Tensor(F.astype(np.uint32)))
    for s in scans:
        assert abs(len(s.view) - 15_000) < 0.05 * 15_000
        p = transform_points(s.T_world_view, s.view.points)
        dist = scene.compute_distance(o3d.core.Tensor(p.astype(np.float32))).numpy()
        assert np.sqrt(np.mean(dist**2)) < 0.3 and dist.max() < 6 * 0.3
    M = overlap_matrix(scans)
    assert _connected(M, 0.3)
    # The high stations see the deck, which links port and starboard.
    assert max(M[0, 2], M[2, 0]) > 0.3 and max(M[2, 4], M[4, 2]) > 0.3
