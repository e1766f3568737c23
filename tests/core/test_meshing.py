"""Fast modelling: trimmed screened Poisson on open shells, depth from the spacing, the
memory guard, ball pivoting, Taubin smoothing, components and repair (vs Open3D)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import open3d as o3d
import pytest
from scipy.spatial import cKDTree

from recon_core.errors import CancelledError, ParameterError, ResourceLimitError
from recon_core.filtering import estimate_spacing
from recon_core.meshing import (
    ball_pivoting_mesh,
    build_mesh,
    check_poisson_memory,
    choose_poisson_depth,
    poisson_memory_estimate,
    poisson_mesh,
    poisson_reconstruct,
    remove_small_components,
    repair,
    taubin_smooth,
    triangle_components,
)
from recon_core.meshing.cleanup import remove_small_components_counted, repair_counted
from recon_core.params.meshing import MeshParams
from recon_core.types import Mesh


def cylinder_patch(n=12_000, R=200.0, half_angle=np.pi / 3, height=300.0, sigma=0.1, seed=0):
    """An open cylinder patch (axis z), outward normals: Poisson closes it with a lid."""
    rng = np.random.default_rng(seed)
    th = rng.uniform(-half_angle, half_angle, n)
    z = rng.uniform(0, height, n)
    N = np.column_stack([np.cos(th), np.sin(th), np.zeros(n)])
    P = N * R + np.column_stack([np.zeros(n), np.zeros(n), z]) + rng.normal(0, sigma, (n, 3))
    return P, N


def wigley_shell(n=30_000, L=2000.0, B=200.0, T=125.0, seed=0):
    """Both sides of a Wigley hull, open at the deck (z = 0), outward normals."""
    rng = np.random.default_rng(seed)
    x, z = rng.uniform(-L / 2, L / 2, n), rng.uniform(-T, 0.0, n)
    side = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    xi, ze = 2 * x / L, z / T
    y = side * 0.5 * B * (1 - xi**2) * (1 - ze**2)
    gx = side * 0.5 * B * (-4 * xi / L) * (1 - ze**2)
    gz = side * 0.5 * B * (1 - xi**2) * (-2 * ze / T)
    N = np.column_stack([-gx, np.ones(n), -gz]) * side[:, None]
    return np.column_stack([x, y, z]), N / np.linalg.norm(N, axis=1, keepdims=True)


def distance_to_mesh(mesh: Mesh, query: np.ndarray) -> np.ndarray:
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(
        o3d.core.Tensor(mesh.vertices.astype(np.float32)),
        o3d.core.Tensor(mesh.triangles.astype(np.uint32)),
    )
    return (
        scene.compute_distance(o3d.core.Tensor(query.astype(np.float32))).numpy().astype(np.float64)
    )


@pytest.fixture(scope="module")
def cylinder():
    P, N = cylinder_patch()
    return P, N, poisson_reconstruct(P, N)


def test_poisson_on_an_open_patch_stays_near_and_covers_the_input(cylinder):
    """Bar: every vertex within a few spacings of the input; >= 99 % of the input within
    2 spacings of the mesh; no invented lid (the raw Poisson mesh has one)."""
    P, N, res = cylinder
    sp = res.spacing_mm
    m = res.mesh
    d_vertex = cKDTree(P).query(m.vertices)[0]
    cell = np.ptp(P, axis=0).max() * 1.1 / 2**res.depth
    assert d_vertex.max() <= max(2.0 * sp, cell) + 1e-9
    assert d_vertex.max() <= 3.0 * sp
    d_input = distance_to_mesh(m, P)
    assert (d_input <= 2.0 * sp).mean() >= 0.99
    # the surface itself: radial error small, and nothing at the closing lid (r << R)
    r = np.hypot(m.vertices[:, 0], m.vertices[:, 1])
    assert np.percentile(np.abs(r - 200.0), 99) < 1.0
    assert np.abs(r - 200.0).max() < 3 * sp
    assert res.n_removed_by_distance > 0 and "density" in m.vertex_scalars
    # the same reconstruction untrimmed runs a skirt of invented surface past the edges
    raw = poisson_reconstruct(P, N, density_quantile=0.0, trim_distance_mm=1e9, depth=res.depth)
    d_raw = cKDTree(P).query(raw.mesh.vertices)[0]
    assert (d_raw > 5 * sp).mean() > 0.02 and d_raw.max() > 10 * sp
    # vertex normals agree with the input's orientation (outwards)
    radial = m.vertices[:, :2] / r[:, None]
    assert np.median(np.einsum("ij,ij->i", m.vertex_normals[:, :2], radial)) > 0.99


def test_poisson_is_deterministic(cylinder):
    """The same cloud gives the same mesh, bit for bit (a service job must reproduce a
    direct run; Open3D's parallel solver does not: 70 963 vs 70 985 vertices measured)."""
    P, N, res = cylinder
    again = poisson_reconstruct(P, N)
    assert np.array_equal(again.mesh.vertices, res.mesh.vertices)
    assert np.array_equal(again.mesh.triangles, res.mesh.triangles)


def test_poisson_on_a_hull_shell_has_no_deck_lid():
    P, N = wigley_shell(n=15_000)
    res = poisson_reconstruct(P, N, depth=8)  # the spacing asks for 10: too slow for a test
    sp = res.spacing_mm
    m = res.mesh
    cell = np.ptp(P, axis=0).max() * 1.1 / 2**8
    # Poisson closes the open deck (z = 0); after trimming nothing stands above it
    raw = poisson_reconstruct(P, N, density_quantile=0.0, trim_distance_mm=1e9, depth=8)
    assert raw.mesh.vertices[:, 2].max() > 5.0 * cell
    assert m.vertices[:, 2].max() <= max(2.0 * sp, cell) + 1e-9
    # and nothing spans the inside of the hull: every vertex near the true side surface
    x, z = m.vertices[:, 0], np.clip(m.vertices[:, 2], -125.0, 0.0)
    half = 100.0 * (1 - (x / 1000.0) ** 2) * (1 - (z / 125.0) ** 2)
    assert np.percentile(np.abs(np.abs(m.vertices[:, 1]) - half), 99) < 2.0 * sp
    assert (distance_to_mesh(m, P) <= 2.0 * sp).mean() >= 0.99
    assert choose_poisson_depth(P, sp) == 10


def test_depth_from_the_spacing():
    P, _ = cylinder_patch(n=5000)
    sp = 2.0
    d = choose_poisson_depth(P, sp, min_depth=4, max_depth=14)
    ratio = np.ptp(P, axis=0).max() * 1.1 / sp  # cube edge in spacings
    assert 2 ** (d - 1) < ratio <= 2**d  # the finest cell is at most one spacing, above half
    assert choose_poisson_depth(P, sp, cell_spacings=2.0, min_depth=4, max_depth=14) == d - 1
    assert choose_poisson_depth(P, sp, max_depth=d - 2) == d - 2
    assert choose_poisson_depth(P, 1000.0, min_depth=6) == 6
    with pytest.raises(ParameterError):
        choose_poisson_depth(P, 0.0)
    # the estimated spacing is used when none is given
    assert choose_poisson_depth(P) == choose_poisson_depth(P, estimate_spacing(P))


def test_too_deep_a_poisson_is_refused_before_it_starts():
    P, N = cylinder_patch(n=5000)
    with pytest.raises(ResourceLimitError, match=r"depth 12 .* GB") as err:
        poisson_reconstruct(P, N, depth=12, memory_limit_bytes=1e8)
    assert err.value.code == "resource_limit"
    with pytest.raises(ResourceLimitError, match="available"):
        check_poisson_memory(16, 10**9)  # ~ 1 TB: more than any fraction of this machine
    with pytest.raises(ResourceLimitError):
        build_mesh(P, N, MeshParams(depth=11, memory_limit_gb=0.05))
    assert check_poisson_memory(6, 1000, limit_bytes=1e9) == poisson_memory_estimate(6, 1000)


def test_memory_model_grows_with_depth_and_points():
    e = [poisson_memory_estimate(d, 10**6) for d in range(6, 13)]
    assert np.all(np.diff(e) > 0)
    assert poisson_memory_estimate(10, 2 * 10**6) > poisson_memory_estimate(10, 10**6)
    ratios = np.diff(e[-3:]) / np.diff(e[-4:-1])
    assert np.allclose(ratios, 4.0, rtol=0.05)  # the octree term dominates at depth


@pytest.mark.slow
def test_memory_model_bounds_a_measured_peak():
    """Peak RSS of poisson_reconstruct in a fresh process (200 k points, depth 9) is below
    the model's estimate, and the estimate is not more than 3 x the peak."""
    code = """
import ctypes, json, sys
import numpy as np
sys.path.insert(0, REPO)
from tests.core.test_meshing import wigley_shell
from recon_core.meshing.poisson import poisson_reconstruct
P, N = wigley_shell(200_000)
ctypes.CDLL("libc.so.6").malloc_trim(0)
open("/proc/self/clear_refs", "w").write("5")
def kb(f):
    return next(int(l.split()[1]) for l in open("/proc/self/status") if l.startswith(f + ":"))
before = kb("VmRSS")
poisson_reconstruct(P, N, depth=9, memory_limit_bytes=1e15)
print(json.dumps({"extra": (kb("VmHWM") - before) * 1024}))
""".replace("REPO", repr(str(Path(__file__).resolve().parents[2])))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    extra = json.loads(out.stdout.strip().splitlines()[-1])["extra"]
    est = poisson_memory_estimate(9, 200_000)
    assert extra <= est <= 3.0 * extra, (extra, est)


def test_poisson_mesh_returns_the_mesh_and_checks_input():
    P, N = cylinder_patch(n=8000)
    m = poisson_mesh(P, N, depth=7)
    assert isinstance(m, Mesh) and m.n_triangles > 1000
    with pytest.raises(ParameterError):
        poisson_mesh(P, N[:-1])
    with pytest.raises(ParameterError):
        poisson_mesh(P, N, density_quantile=1.5)
    with pytest.raises(ParameterError):
        poisson_mesh(P[:5], N[:5])


def grid_patch(n=60, spacing=2.0):
    g = np.stack(np.meshgrid(np.arange(n), np.arange(n)), -1).reshape(-1, 2) * spacing
    z = 0.002 * ((g - g.mean(0)) ** 2).sum(1)  # a shallow bowl
    P = np.column_stack([g, z])
    N = np.column_stack([-0.004 * (g - g.mean(0)), np.ones(len(g))])
    return P, N / np.linalg.norm(N, axis=1, keepdims=True)


def test_ball_pivoting_interpolates_the_points():
    P, N = grid_patch()
    m = ball_pivoting_mesh(P, N)
    assert np.array_equal(m.vertices, P)  # vertices are the input points
    # a regular grid of n x n points has 2 (n - 1)^2 triangles; nearly all are found
    assert m.n_triangles >= 0.95 * 2 * 59**2
    fn = np.cross(
        m.vertices[m.triangles[:, 1]] - m.vertices[m.triangles[:, 0]],
        m.vertices[m.triangles[:, 2]] - m.vertices[m.triangles[:, 0]],
    )
    assert (np.einsum("ij,ij->i", fn, N[m.triangles[:, 0]]) > 0).all()  # facing like N
    assert (distance_to_mesh(m, P) < 1e-3).all()
    with pytest.raises(ParameterError):
        ball_pivoting_mesh(P, N, radii=[-1.0])


def noisy_sphere(R=100.0, sigma=0.5, seed=0) -> tuple[Mesh, float]:
    s = o3d.geometry.TriangleMesh.create_sphere(radius=R, resolution=60)
    V = np.asarray(s.vertices).copy()
    F = np.asarray(s.triangles).astype(np.int64)
    V *= (1 + np.random.default_rng(seed).normal(0, sigma / R, len(V)))[:, None]
    return Mesh(V, F, vertex_scalars={"id": np.arange(len(V), dtype=float)}), R


def test_taubin_smoothing_denoises_without_shrinking():
    mesh, R = noisy_sphere()
    before = np.linalg.norm(mesh.vertices, axis=1) - R
    out = taubin_smooth(mesh, iterations=10)
    after = np.linalg.norm(out.vertices, axis=1) - R
    assert np.sqrt(np.mean(after**2)) < 0.5 * np.sqrt(np.mean(before**2))
    assert abs(after.mean()) < 0.1
    # plain Laplacian smoothing of the same strength shrinks the sphere far more
    lap = mesh_o3d = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(mesh.vertices),
        o3d.utility.Vector3iVector(mesh.triangles.astype(np.int32)),
    )
    lap = mesh_o3d.filter_smooth_laplacian(number_of_iterations=20, lambda_filter=0.5)
    shrink_lap = np.linalg.norm(np.asarray(lap.vertices), axis=1).mean() - R
    assert shrink_lap < 5 * after.mean() - 0.2
    assert np.array_equal(out.triangles, mesh.triangles) and "id" in out.vertex_scalars
    assert taubin_smooth(mesh, iterations=0) is mesh
    with pytest.raises(ParameterError):
        taubin_smooth(mesh, lambda_=0.6, mu=-0.5)


def two_pieces() -> Mesh:
    s = o3d.geometry.TriangleMesh.create_sphere(radius=10.0, resolution=20)
    V = np.asarray(s.vertices)
    F = np.asarray(s.triangles).astype(np.int64)
    tet = o3d.geometry.TriangleMesh.create_tetrahedron(radius=1.0)
    Vt = np.asarray(tet.vertices) + 50.0
    Ft = np.asarray(tet.triangles).astype(np.int64) + len(V)
    V2 = np.vstack([V, Vt, Vt + 10.0])
    F2 = np.vstack([F, Ft, Ft + len(Vt)])
    return Mesh(V2, F2, vertex_scalars={"x": V2[:, 0].copy()})


def test_small_components_go_and_the_large_one_stays():
    m = two_pieces()
    labels, sizes = triangle_components(m.triangles)
    assert sorted(sizes.tolist()) == [4, 4, m.n_triangles - 8]
    out, n_removed = remove_small_components_counted(m, min_triangle_fraction=0.01)
    assert n_removed == 2 and out.n_triangles == m.n_triangles - 8
    assert np.array_equal(out.vertex_scalars["x"], out.vertices[:, 0])
    # cross-check the labels with Open3D's clustering
    o3m = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(m.vertices),
        o3d.utility.Vector3iVector(m.triangles.astype(np.int32)),
    )
    o3_labels, o3_sizes, _ = o3m.cluster_connected_triangles()
    assert sorted(np.asarray(o3_sizes).tolist()) == sorted(sizes.tolist())
    assert len(set(zip(labels.tolist(), np.asarray(o3_labels).tolist(), strict=True))) == 3
    assert remove_small_components(m, min_triangles=5).n_triangles == out.n_triangles


def broken_mesh() -> Mesh:
    """A 3 x 3 grid of quads with defects: a duplicated vertex, a duplicated triangle
    (reversed), a degenerate triangle, a non-manifold fin on an edge, an unused vertex."""
    g = np.stack(np.meshgrid(np.arange(4.0), np.arange(4.0)), -1).reshape(-1, 2)
    V = np.column_stack([g, np.zeros(16)])
    F = []
    for i in range(3):
        for j in range(3):
            a, b, c, d = 4 * i + j, 4 * i + j + 1, 4 * (i + 1) + j, 4 * (i + 1) + j + 1
            F += [[a, b, d], [a, d, c]]
    F = np.array(F)
    # 16: a copy of vertex 5; 17, 18: small fins' tips (areas 0.07, 0.14 < 0.5); 19: unused
    V = np.vstack([V, V[5], [[0.5, 0.5, 0.1], [0.6, 0.6, 0.2], [9.0, 9.0, 9.0]]])
    extra = np.array(
        [
            [16, 6, 10],  # uses the duplicate of vertex 5 (a triangle {5, 6, 10} exists: dup)
            [0, 5, 5],  # repeated vertex: degenerate
            [0, 5, 17],  # fin 1 on edge (0, 5), which has two triangles already
            [0, 5, 18],  # fin 2
            [10, 5, 6],  # duplicate of (5, 6, 10), rotated
        ]
    )
    return Mesh(V, np.vstack([F, extra]), vertex_scalars={"x": V[:, 0].copy()})


def test_repair_removes_the_defects_like_open3d():
    m = broken_mesh()
    out, counts = repair_counted(m)
    assert counts["duplicated_vertices"] == 1
    assert counts["degenerate_triangles"] == 1
    assert counts["duplicated_triangles"] == 2
    assert counts["non_manifold_edges"] == 1 and counts["non_manifold_triangles"] == 2
    assert counts["unreferenced_vertices"] == 3  # (9, 9, 9), and the fins' tips 17, 18
    assert out.n_triangles == 18 and out.n_vertices == 16
    assert np.array_equal(out.vertex_scalars["x"], out.vertices[:, 0])
    # Open3D's own repair chain reaches the same mesh
    o3m = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(m.vertices),
        o3d.utility.Vector3iVector(m.triangles.astype(np.int32)),
    )
    o3m = (
        o3m.remove_duplicated_vertices().remove_degenerate_triangles().remove_duplicated_triangles()
    )
    o3m = o3m.remove_non_manifold_edges().remove_unreferenced_vertices()
    assert len(o3m.triangles) == out.n_triangles and len(o3m.vertices) == out.n_vertices
    ours = {tuple(sorted(map(tuple, out.vertices[t].round(9).tolist()))) for t in out.triangles}
    V3, F3 = np.asarray(o3m.vertices), np.asarray(o3m.triangles)
    theirs = {tuple(sorted(map(tuple, V3[t].round(9).tolist()))) for t in F3}
    assert ours == theirs
    o3out = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(out.vertices),
        o3d.utility.Vector3iVector(out.triangles.astype(np.int32)),
    )
    assert o3out.is_edge_manifold() and repair(out).n_triangles == out.n_triangles
    # a duplicate of the opposite orientation is a duplicate to us (Open3D keeps it)
    flipped = Mesh(out.vertices, np.vstack([out.triangles, out.triangles[:1, ::-1]]))
    assert repair(flipped).n_triangles == out.n_triangles


@pytest.mark.parametrize("method", ["poisson", "ball_pivoting"])
def test_build_mesh_runs_the_stage(method):
    P, N = cylinder_patch(n=8000, sigma=0.05, seed=3)
    calls = []
    res = build_mesh(
        P, N, MeshParams(method=method, smooth_iterations=3), progress=lambda f, m: calls.append(f)
    )
    assert res.method == method and res.mesh.n_triangles > 1000
    assert (res.depth is not None) == (method == "poisson")
    assert calls[0] == 0.0 and calls[-1] == 1.0 and np.all(np.diff(calls) >= 0)
    assert {"repair", "components", "smooth"} <= set(res.timings)
    assert np.allclose(np.linalg.norm(res.mesh.vertex_normals, axis=1), 1.0)
    if method == "ball_pivoting":
        assert len(res.radii_mm) == 3 and res.radii_mm[0] == pytest.approx(res.spacing_mm)
    assert (distance_to_mesh(res.mesh, P) <= 2.0 * res.spacing_mm).mean() >= 0.98
    with pytest.raises(CancelledError):
        build_mesh(P, N, MeshParams(method=method), progress=lambda f, m: f < 0.5)
