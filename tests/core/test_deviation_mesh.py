"""Deviation against a reference model: STL / OBJ meshes (sign by pseudo-normal) and STEP."""

import numpy as np
import pytest

from recon_core.deviation import (
    load_reference_mesh,
    mesh_deviation_report,
    project_on_mesh,
    project_points,
    reference_deviation_report,
)
from recon_core.errors import ParameterError, ScanReadError
from recon_core.params.deviation import DeviationParams
from recon_core.types import Mesh
from tests.core.test_deviation_project import bilinear, cylinder


def write_binary_stl(path, V, T):
    rec = np.zeros(len(T), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    p = V[T]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    rec["n"] = n / np.linalg.norm(n, axis=1, keepdims=True)
    rec["v"] = p
    with open(path, "wb") as fh:
        fh.write(b"hullscan test".ljust(80, b" "))
        fh.write(np.uint32(len(T)).tobytes())
        rec.tofile(fh)


def half_cylinder(R=100.0, H=200.0, nt=180, nz=20):
    """Open shell: theta 0..pi, z 0..H, triangles wound so the normals point outwards."""
    th, z = np.linspace(0, np.pi, nt + 1), np.linspace(0, H, nz + 1)
    TH, Z = np.meshgrid(th, z, indexing="ij")
    V = np.stack([R * np.cos(TH), R * np.sin(TH), Z], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nt), np.arange(nz), indexing="ij")
    a = (i * (nz + 1) + j).ravel()
    b, c, d = a + nz + 1, a + 1, a + nz + 2
    T = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])
    return V, T, R * (1 - np.cos(np.pi / nt / 2))


def test_open_shell_sign_by_normal_where_ray_parity_fails(tmp_path):
    import open3d as o3d

    V, T, chord = half_cylinder()
    path = tmp_path / "half_cylinder.stl"
    write_binary_stl(path, V, T)
    rng = np.random.default_rng(21)
    n = 20_000
    t = rng.uniform(0.05, np.pi - 0.05, n)
    z = rng.uniform(5, 195, n)
    off = rng.uniform(-30, 30, n)
    P = np.stack([(100 + off) * np.cos(t), (100 + off) * np.sin(t), z], 1)
    rep = reference_deviation_report(P, path, DeviationParams(reference_unit="mm"))
    assert rep.method == "mesh" and rep.outside_count == 0
    # within the tessellation's chord error (plus float32 vertices in the STL)
    assert np.abs(rep.distances - off).max() <= chord + 1e-4
    clear = np.abs(off) > chord  # (closer than the chord error the mesh itself decides)
    assert np.all(np.sign(rep.distances[clear]) == np.sign(off[clear]))
    # Open3D's signed distance counts ray crossings: on an open shell that is wrong
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(V.astype(np.float32)), o3d.core.Tensor(T.astype(np.uint32)))
    parity = scene.compute_signed_distance(o3d.core.Tensor(P.astype(np.float32))).numpy()
    assert np.mean(np.sign(parity[clear]) != np.sign(off[clear])) > 0.01


def test_points_beyond_an_open_edge_are_outside():
    V, T, _ = half_cylinder()
    rng = np.random.default_rng(22)
    t = rng.uniform(-0.6, -0.2, 500)  # below the theta = 0 edge: beyond the shell
    P = np.stack([100 * np.cos(t), 100 * np.sin(t), rng.uniform(5, 195, 500)], 1)
    rep = mesh_deviation_report(P, Mesh(V, T), DeviationParams(outside_margin_mm=1.0))
    assert rep.outside.all() and rep.stats.count == 0
    mp = project_on_mesh(P, Mesh(V, T))
    assert mp.on_boundary.all()
    # beyond the edge x = 100, y = 0, measured in the plane of the edge's triangles
    half = np.pi / 180 / 2
    nf = np.array([np.cos(half), np.sin(half), 0.0])
    r = P - np.stack([np.full(500, 100.0), np.zeros(500), P[:, 2]], 1)
    np.testing.assert_allclose(
        mp.tangential_mm, np.linalg.norm(r - np.outer(r @ nf, nf), axis=1), rtol=1e-6
    )


def test_closed_box_pseudonormals_at_edges_and_corners():
    """Points nearest an edge or a corner of a cube: the sign is right (a face normal
    alone would get some of them wrong) and |d| is the Euclidean distance."""
    V = np.array([[x, y, z] for x in (0, 10.0) for y in (0, 10.0) for z in (0, 10.0)])
    faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    T = np.array([[f[0], f[1], f[2]] for f in faces] + [[f[0], f[2], f[3]] for f in faces])
    rng = np.random.default_rng(23)
    P = rng.uniform(-5, 15, (20_000, 3))
    mp = project_on_mesh(P, Mesh(V, T))
    q = np.clip(P, 0, 10)
    inside = np.all((P > 0) & (P < 10), axis=1)
    d_out = np.linalg.norm(P - q, axis=1)
    d_in = np.min(np.concatenate([P, 10 - P], axis=1), axis=1)
    expect = np.where(inside, -d_in, d_out)
    np.testing.assert_allclose(mp.distance, expect, atol=1e-9)
    assert np.count_nonzero(mp.feature == 1) > 100 and np.count_nonzero(mp.feature == 2) > 100
    assert not mp.on_boundary.any()


def test_kcs_hull_obj(shared_data):
    """The KCS hull (OBJ with polygons, metres): points offset along a face normal from
    inside a face; |d| against Open3D's unsigned distance, signs by the offsets."""
    import open3d as o3d

    mesh = load_reference_mesh(shared_data / "hull_kcs_model_obj" / "KCS_ship.obj", unit="m")
    V, T = mesh.vertices, mesh.triangles
    assert np.ptp(V[:, 0]) == pytest.approx(7600, rel=0.05)  # ~7.3 m Lpp plus ends, in mm
    p = V[T]
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    rng = np.random.default_rng(24)
    big = np.flatnonzero(area > np.percentile(area, 50))
    tri = rng.choice(big, 3000)
    w = rng.dirichlet([4, 4, 4], 3000)
    S = np.einsum("nk,nkc->nc", w, p[tri])
    nrm = np.cross(p[tri, 1] - p[tri, 0], p[tri, 2] - p[tri, 0])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    off = rng.uniform(-2, 2, 3000)
    P = S + off[:, None] * nrm
    mp = project_on_mesh(P, mesh)
    scene = o3d.t.geometry.RaycastingScene()
    shift = V.mean(axis=0)
    scene.add_triangles(
        o3d.core.Tensor((V - shift).astype(np.float32)), o3d.core.Tensor(T.astype(np.uint32))
    )
    unsigned = scene.compute_distance(o3d.core.Tensor((P - shift).astype(np.float32))).numpy()
    # never farther than the source face, nor than Open3D's float32 closest point (which
    # is off by up to 0.16 mm on this file's sliver triangles, hence our float64 redo)
    assert np.all(np.abs(mp.distance) <= np.abs(off) + 1e-9)
    assert np.all(np.abs(mp.distance) <= unsigned + 2e-3)
    assert np.mean(np.abs(np.abs(mp.distance) - unsigned) < 2e-3) > 0.99
    own_face = np.abs(np.abs(mp.distance) - np.abs(off)) < 1e-9  # the source face is closest
    assert own_face.mean() > 0.9
    assert np.all(np.sign(mp.distance[own_face]) == np.sign(off[own_face]))
    assert np.abs(mp.distance[own_face] - off[own_face]).max() < 1e-9


def test_reference_file_errors(tmp_path):
    with pytest.raises(ScanReadError):
        reference_deviation_report(np.zeros((2, 3)), tmp_path / "missing.stl")
    bad = tmp_path / "model.xyz"
    bad.write_text("1 2 3\n")
    with pytest.raises(ScanReadError):
        reference_deviation_report(np.zeros((2, 3)), bad)
    with pytest.raises(ParameterError):
        project_on_mesh(np.zeros((2, 3)), Mesh(np.zeros((3, 3)), np.array([[0, 1, 5]])))


def test_step_reference_exact_foot_points(tmp_path):
    """A STEP file (written by recon_core.export) with a NURBS cylinder and a plate:
    exact foot points on the faces' B-spline carriers, to 1e-8 mm."""
    export = pytest.importorskip("recon_core.export.step_iges")
    R, H = 500.0, 800.0
    plate = bilinear([1000, -500, 0], [2000, -500, 0], [1000, 500, 0], [2000, 500, 0])
    path = tmp_path / "design.step"
    export.write_step(path, [("shell", cylinder(R, H)), ("plate", plate)], sew=False)
    rng = np.random.default_rng(25)
    n = 4000
    th, z = rng.uniform(-np.pi, np.pi, n), rng.uniform(10, H - 10, n)
    rho = R + rng.uniform(-20, 20, n)
    P_cyl = np.stack([rho * np.cos(th), rho * np.sin(th), z], 1)
    P_pl = np.stack(
        [rng.uniform(1010, 1990, n), rng.uniform(-490, 490, n), rng.uniform(-20, 20, n)], 1
    )
    rep = reference_deviation_report(
        np.r_[P_cyl, P_pl], path, DeviationParams(cad_deflection_mm=0.05)
    )
    assert rep.method == "cad" and rep.meta["exact_count"] == 2 * n
    expect = np.r_[rho - R, P_pl[:, 2]]
    assert np.abs(np.abs(rep.distances) - np.abs(expect)).max() < 1e-8
    # the sign follows the faces' orientation in the file, consistently per face
    s = np.sign(rep.distances) * np.sign(expect)
    assert abs(s[:n].sum()) == n and abs(s[n:].sum()) == n
    np.testing.assert_array_equal(rep.patch, np.r_[np.zeros(n), np.ones(n)])


@pytest.mark.slow
def test_trimmed_step_falls_back_to_the_tessellation_where_trimmed_away(tmp_path):
    """A propeller hub + blade, trimmed and joined (recon_core.export): near the kept
    faces the distances are the exact B-spline ones; near the blade root that was cut
    away inside the hub, the untrimmed carrier would claim ~1 mm, the report says
    what the trimmed model says (its tessellation)."""
    trimming = pytest.importorskip("recon_core.export.trimming")
    step_iges = pytest.importorskip("recon_core.export.step_iges")
    geometry = pytest.importorskip("tests.core.test_export_geometry")
    patches = [("hub", geometry.cylinder()), ("blade", geometry.blade())]
    path = tmp_path / "propeller.step"
    step_iges.write_step(path, trimming.trim_and_join(patches, tolerance_mm=0.1))
    rng = np.random.default_rng(26)
    blade = patches[1][1]
    r0, r1 = 30.0, 200.0

    def near_blade(r_lo, r_hi, n, off):
        u = rng.uniform(0, 1, n)
        v = (rng.uniform(r_lo, r_hi, n) - r0) / (r1 - r0)
        d = blade.derivatives(u, v, 1)
        nrm = np.cross(d[:, 1, 0], d[:, 0, 1])
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
        return d[:, 0, 0] + rng.uniform(-off, off, n)[:, None] * nrm

    kept = near_blade(80, 190, 2000, 2.0)
    cut = near_blade(36, 42, 300, 1.0)  # the root inside the hub, removed by the trim
    params = DeviationParams(cad_deflection_mm=0.05)
    rep = reference_deviation_report(np.r_[kept, cut], path, params)
    carrier = project_points(np.r_[kept, cut], [s for _, s in patches])
    np.testing.assert_allclose(
        np.abs(rep.distances[:2000]), np.abs(carrier.distance[:2000]), atol=1e-8
    )
    assert rep.meta["mesh_count"] >= 300 and rep.surface_error_mm == 0.05
    assert np.abs(carrier.distance[2000:]).max() < 1.5  # what the carrier would say
    # the trimmed model (hub wall, kept blade) is farther than the removed root surface
    assert np.abs(rep.distances[2000:]).min() > 2.5
    from recon_core.export import read_cad_mesh

    ref = project_on_mesh(cut, read_cad_mesh(path, 0.05))
    np.testing.assert_allclose(rep.distances[2000:], ref.distance, atol=1e-12)
