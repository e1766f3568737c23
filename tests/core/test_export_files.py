"""Mesh files (PLY / STL / OBJ, read back with Open3D), Rhino 3DM and geomdl JSON."""

from __future__ import annotations

import json

import numpy as np
import open3d as o3d
import pytest
import rhino3dm
from geomdl import exchange
from pydantic import ValidationError

from recon_core.bspline import surface_from_geomdl
from recon_core.errors import ExportError, ParameterError
from recon_core.export import (
    read_3dm_surfaces,
    read_geomdl_json,
    write_3dm,
    write_geomdl_json,
    write_mesh_ply,
    write_obj,
    write_stl,
)
from recon_core.params.export import ExportParams
from recon_core.types import Mesh

from .test_export_geometry import bicubic_patch, blade, cylinder, split_patches


@pytest.fixture(scope="module")
def mesh() -> Mesh:
    """A sphere far from the origin (shipyard coordinates), normals and a scalar."""
    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=800.0, resolution=40)
    sphere.compute_vertex_normals()
    verts = np.asarray(sphere.vertices) + np.array([61_234.5678, -4_321.125, 987.25])
    rng = np.random.default_rng(4)
    return Mesh(
        vertices=verts,
        triangles=np.asarray(sphere.triangles).astype(np.int64),
        vertex_normals=np.asarray(sphere.vertex_normals).copy(),
        vertex_scalars={"deviation_mm": rng.normal(0.0, 0.3, len(verts))},
    )


def _corners(tm: o3d.geometry.TriangleMesh) -> np.ndarray:
    return np.asarray(tm.vertices)[np.asarray(tm.triangles)]


def test_ply_read_back_by_open3d(tmp_path, mesh):
    path = tmp_path / "m.ply"
    write_mesh_ply(path, mesh, scalars={"quality": np.arange(mesh.n_vertices, dtype=float)})
    back = o3d.io.read_triangle_mesh(str(path))
    assert len(back.vertices) == mesh.n_vertices and len(back.triangles) == mesh.n_triangles
    assert np.array_equal(np.asarray(back.vertices), mesh.vertices)  # float64 kept
    assert np.array_equal(np.asarray(back.triangles), mesh.triangles)
    assert np.allclose(np.asarray(back.vertex_normals), mesh.vertex_normals, atol=1e-15)
    # the scalar properties, parsed from the binary body
    raw = path.read_bytes()
    head, body = raw.split(b"end_header\n", 1)
    props = [
        ln.split()[-1].decode() for ln in head.splitlines() if ln.startswith(b"property double")
    ]
    assert props == ["x", "y", "z", "nx", "ny", "nz", "deviation_mm", "quality"]
    rec = np.frombuffer(body[: mesh.n_vertices * 8 * len(props)], dtype=[(p, "<f8") for p in props])
    assert np.array_equal(rec["deviation_mm"], mesh.vertex_scalars["deviation_mm"])
    assert np.array_equal(rec["quality"], np.arange(mesh.n_vertices, dtype=float))


@pytest.mark.parametrize("binary", [True, False])
def test_stl_read_back_by_open3d(tmp_path, mesh, binary):
    path = tmp_path / "m.stl"
    write_stl(path, mesh, binary=binary)
    back = o3d.io.read_triangle_mesh(str(path))
    assert len(back.triangles) == mesh.n_triangles
    merged = back.remove_duplicated_vertices()
    assert len(merged.vertices) == mesh.n_vertices
    corners = _corners(back)
    # binary STL is float32; Open3D's STL reader keeps float32 for ASCII too
    assert np.abs(corners - mesh.vertices[mesh.triangles]).max() <= 2e-7 * 62_000.0
    if binary:
        assert path.stat().st_size == 84 + 50 * mesh.n_triangles
        facet_n = np.frombuffer(
            path.read_bytes()[84:], dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]
        )["n"]
        vn = mesh.vertex_normals[mesh.triangles].mean(axis=1)
        assert np.mean(np.einsum("nd,nd->n", facet_n, vn) > 0.9) > 0.99  # winding = normals
    else:
        nums = [
            ln.split()[1:]
            for ln in path.read_text().splitlines()
            if ln.strip().startswith("vertex")
        ]
        exact = np.array(nums, dtype=float).reshape(-1, 3, 3)
        assert np.array_equal(exact, mesh.vertices[mesh.triangles])  # 17 digits: exact


def test_obj_read_back_by_open3d(tmp_path, mesh):
    path = tmp_path / "m.obj"
    write_obj(path, mesh)
    back = o3d.io.read_triangle_mesh(str(path))
    assert len(back.vertices) == mesh.n_vertices and len(back.triangles) == mesh.n_triangles
    # Open3D (tinyobjloader) reads float32 and reorders vertices: compare corners
    assert np.abs(_corners(back) - mesh.vertices[mesh.triangles]).max() <= 2e-7 * 62_000.0
    lines = path.read_text().splitlines()
    v = np.array([ln.split()[1:] for ln in lines if ln.startswith("v ")], dtype=float)
    f = np.array(
        [[int(t.split("//")[0]) for t in ln.split()[1:]] for ln in lines if ln.startswith("f ")]
    )
    assert np.array_equal(v, mesh.vertices) and np.array_equal(f - 1, mesh.triangles)


def test_mesh_writers_refuse_bad_meshes(tmp_path, mesh):
    bad_index = Mesh(mesh.vertices, mesh.triangles + mesh.n_vertices)
    nan = Mesh(np.where(mesh.vertices > 62_000, np.nan, mesh.vertices), mesh.triangles)
    for writer in (write_mesh_ply, write_stl, write_obj):
        with pytest.raises(ParameterError, match="indices"):
            writer(tmp_path / "x.ply", bad_index)
        with pytest.raises(ParameterError, match="non-finite"):
            writer(tmp_path / "x.ply", nan)
    with pytest.raises(ParameterError, match="scalar"):
        write_mesh_ply(tmp_path / "x.ply", mesh, scalars={"short": np.zeros(3)})
    with pytest.raises(ParameterError, match="property name"):
        write_mesh_ply(tmp_path / "x.ply", mesh, scalars={"x": np.zeros(mesh.n_vertices)})
    with pytest.raises(ExportError, match="directory"):
        write_stl(tmp_path / "no" / "x.stl", mesh)
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------ 3DM


def _rel_err(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1.0))


def test_3dm_round_trip_evaluates_like_ours(tmp_path, mesh):
    patches = split_patches(bicubic_patch(), 2) + [("hub", cylinder()), ("blade", blade())]
    path = tmp_path / "model.3dm"
    write_3dm(path, patches, mesh=mesh)
    model = rhino3dm.File3dm.Read(str(path))
    assert model.Settings.ModelUnitSystem == rhino3dm.UnitSystem.Millimeters
    objs = list(model.Objects)
    surfaces = [o for o in objs if isinstance(o.Geometry, rhino3dm.NurbsSurface)]
    meshes = [o for o in objs if isinstance(o.Geometry, rhino3dm.Mesh)]
    assert [o.Attributes.Name for o in surfaces] == [n for n, _ in patches]
    assert len(meshes) == 1 and len(meshes[0].Geometry.Vertices) == mesh.n_vertices
    assert meshes[0].Geometry.Faces.Count == mesh.n_triangles
    rng = np.random.default_rng(6)
    for obj, (_, ours) in zip(surfaces, patches, strict=True):
        srf = obj.Geometry
        assert srf.IsValid and srf.IsRational == (ours.weights is not None)
        (u0, u1), (v0, v1) = ours.domain
        u, v = rng.uniform(u0, u1, 200), rng.uniform(v0, v1, 200)
        theirs = np.array(
            [[p.X, p.Y, p.Z] for p in (srf.PointAt(a, b) for a, b in zip(u, v, strict=True))]
        )
        assert _rel_err(theirs, ours.evaluate(u, v)) < 1e-9
    back = read_3dm_surfaces(path)
    for (name, arr), (want_name, want) in zip(back, patches, strict=True):
        assert name == want_name
        assert np.array_equal(arr.knots_u, want.knots_u) and np.array_equal(
            arr.knots_v, want.knots_v
        )
        assert np.allclose(arr.ctrl, want.ctrl, rtol=1e-14, atol=1e-12)


def test_3dm_embeds_a_large_mesh_as_a_preview_near_the_surface(tmp_path, mesh):
    """Over the cap the 3DM gets a vertex-clustered copy (the full mesh is in PLY / STL)."""
    cap = mesh.n_triangles // 4
    path = tmp_path / "model.3dm"
    write_3dm(path, [("a", bicubic_patch())], mesh=mesh, max_mesh_triangles=cap)
    [m] = [o.Geometry for o in rhino3dm.File3dm.Read(str(path)).Objects
           if isinstance(o.Geometry, rhino3dm.Mesh)]
    assert 0.3 * cap <= m.Faces.Count <= cap
    v = np.array([[p.X, p.Y, p.Z] for p in m.Vertices])
    centre = np.array([61_234.5678, -4_321.125, 987.25])
    r = np.linalg.norm(v - centre, axis=1)
    assert np.abs(r - 800.0).max() < 0.05 * 800.0  # on the sphere within a cell


def test_3dm_refuses_bad_paths(tmp_path):
    with pytest.raises(ParameterError, match=".3dm"):
        write_3dm(tmp_path / "x.step", [("a", bicubic_patch())])
    with pytest.raises(ExportError, match="no such file"):
        read_3dm_surfaces(tmp_path / "none.3dm")


# ------------------------------------------------------------------ geomdl JSON


def test_geomdl_json_round_trip(tmp_path):
    patches = split_patches(bicubic_patch(), 4) + [("hub", cylinder())]
    path = tmp_path / "patches.json"
    write_geomdl_json(path, patches)
    imported = exchange.import_json(str(path))  # plain geomdl reads it
    assert [s.name for s in imported] == [n for n, _ in patches]
    rng = np.random.default_rng(12)
    for surf, (_, ours) in zip(imported, patches, strict=True):
        uv = rng.uniform(0.0, 1.0, (100, 2))
        theirs = np.array(surf.evaluate_list(uv.tolist()))
        assert _rel_err(theirs, ours.evaluate(uv[:, 0], uv[:, 1])) < 1e-9
        arr = surface_from_geomdl(surf)
        if ours.weights is None:
            assert np.array_equal(arr.ctrl, ours.ctrl)  # exact float round trip
        else:  # geomdl stores w P and divides again: a rounding per coordinate
            assert np.allclose(arr.ctrl, ours.ctrl, rtol=1e-15, atol=1e-13)
            assert np.array_equal(arr.weights, ours.weights)
    back = read_geomdl_json(path)
    assert [n for n, _ in back] == [n for n, _ in patches]
    assert back[-1][1].weights is not None and back[0][1].weights is None
    assert json.loads(path.read_text())["shape"]["type"] == "surface"


def test_geomdl_json_errors(tmp_path):
    with pytest.raises(ExportError, match="no such file"):
        read_geomdl_json(tmp_path / "none.json")
    junk = tmp_path / "junk.json"
    junk.write_text('{"hello": 1}')
    with pytest.raises(ExportError, match="not a geomdl"):
        read_geomdl_json(junk)
    with pytest.raises(ParameterError, match=".json"):
        write_geomdl_json(tmp_path / "x.txt", [("a", bicubic_patch())])


# ------------------------------------------------------------------ parameters


def test_export_params():
    p = ExportParams()
    assert p.cad_formats == ("step", "iges", "3dm", "geomdl_json") and p.sew
    assert p.sew_tolerance_mm == 0.1 and p.mesh_formats == ("ply", "stl")
    assert ExportParams(sew_tolerance_mm=0.5, trim=True).trim
    for bad in (
        {"sew_tolerance_mm": 0.0},
        {"cad_formats": ("dwg",)},
        {"unknown": 1},
        {"verify_samples": 5},
    ):
        with pytest.raises(ValidationError):
            ExportParams(**bad)


def test_mesh_writers_do_not_load_opencascade(tmp_path):
    """``recon_core.export`` resolves names lazily: mesh export never imports OCP."""
    import subprocess
    import sys

    code = (
        "import sys, numpy as np\n"
        "from recon_core.export import write_stl, write_geomdl_json\n"
        "from recon_core.types import Mesh\n"
        f"write_stl({str(tmp_path / 't.stl')!r}, Mesh(np.eye(3), np.array([[0, 1, 2]])))\n"
        "assert not any(m == 'OCP' or m.startswith('OCP.') for m in sys.modules), 'OCP loaded'\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "t.stl").stat().st_size == 84 + 50
