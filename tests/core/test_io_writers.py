"""Writers: PLY and E57 round trips (points, normals, scalars, row/col, poses)."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.errors import ParameterError
from recon_core.io import read_scan, write_ply, write_views_e57
from recon_core.io.e57 import quaternion_matrix
from recon_core.io.writers import matrix_quaternion
from recon_core.types import View, transform_points


def _scan(n=2000, seed=0, offset=(4.5e5, -1.2e5, 2.0e3)):
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(n, 3)) * 3000 + np.asarray(offset)
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    row = (np.arange(n) // 50).astype(np.int32)
    col = (np.arange(n) % 50).astype(np.int32)
    return pts, nrm, row, col, rng


def _pose(rng, t_mm):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    T = np.eye(4)
    T[:3, :3] = quaternion_matrix(*q)
    T[:3, 3] = t_mm
    return T


@pytest.mark.parametrize("binary", [True, False])
def test_ply_round_trip(tmp_path, binary):
    pts, nrm, row, col, rng = _scan()
    dev = rng.normal(size=len(pts))
    rgb = rng.integers(0, 256, (len(pts), 3))
    f = tmp_path / "s.ply"
    write_ply(
        f, pts, normals=nrm, colors=rgb, scalars={"deviation": dev}, row=row, col=col, binary=binary
    )
    head = f.read_bytes()[:600].decode("latin1")
    assert "property double deviation" in head and "property uchar red" in head
    assert ("binary_little_endian" in head) == binary
    (v,) = read_scan(f)
    np.testing.assert_array_equal(v.points, pts)  # double, and %.17g round-trips exactly
    np.testing.assert_array_equal(v.normals, nrm)
    np.testing.assert_array_equal(v.row, row)
    np.testing.assert_array_equal(v.col, col)
    np.testing.assert_array_equal(v.meta["scalars"]["deviation"], dev)
    np.testing.assert_array_equal(v.meta["scalars"]["red"], rgb[:, 0])


def test_ply_readable_by_open3d(tmp_path):
    o3d = pytest.importorskip("open3d")
    pts, nrm, *_ = _scan(500)
    write_ply(tmp_path / "o.ply", pts, normals=nrm, scalars={"deviation": np.zeros(500)})
    pc = o3d.io.read_point_cloud(str(tmp_path / "o.ply"))
    np.testing.assert_array_equal(np.asarray(pc.points), pts)
    np.testing.assert_allclose(np.asarray(pc.normals), nrm)


def test_ply_writer_rejects_bad_input(tmp_path):
    pts, nrm, row, col, _ = _scan(10)
    with pytest.raises(ParameterError):
        write_ply(tmp_path / "a.ply", pts[:, :2])
    with pytest.raises(ParameterError):
        write_ply(tmp_path / "a.ply", pts, normals=nrm[:5])
    with pytest.raises(ParameterError):
        write_ply(tmp_path / "a.ply", pts, row=row)
    with pytest.raises(ParameterError):
        write_ply(tmp_path / "a.ply", pts, scalars={"x": np.zeros(10)})
    with pytest.raises(ParameterError):
        write_ply(tmp_path / "a.ply", pts, colors=np.full((10, 3), 300))
    with pytest.raises(ParameterError):
        write_ply(tmp_path / "a.ply", np.zeros((0, 3)))


def test_quaternion_round_trip():
    rng = np.random.default_rng(9)
    for _ in range(200):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        q *= np.sign(q[0])
        R = quaternion_matrix(*q)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(matrix_quaternion(R), q, atol=1e-10)
    # 180-degree rotations (trace -1) take the other branch
    for axis in np.eye(3):
        R = 2 * np.outer(axis, axis) - np.eye(3)
        np.testing.assert_allclose(quaternion_matrix(*matrix_quaternion(R)), R, atol=1e-12)


def test_e57_round_trip_multi_scan(tmp_path):
    pts, nrm, row, col, rng = _scan()
    T0 = _pose(rng, [1500.0, -2500.0, 800.0])
    T1 = _pose(rng, [-40000.0, 12000.0, 3.0])
    inten = rng.random(len(pts))
    v0 = View("station A", pts, normals=nrm, intensity=inten, row=row, col=col)
    v1 = View("station B", pts[:700] - 100.0, T_world_view_hint=T1)
    f = tmp_path / "multi.e57"
    write_views_e57(f, [v0, v1], [T0, T1])
    views = read_scan(f)
    assert [v.name for v in views] == ["multi.e57#0", "multi.e57#1"]
    a, b = views
    assert a.meta["scan_name"] == "station A" and a.meta["unit"] == "m"
    np.testing.assert_allclose(a.points, pts, rtol=0, atol=1e-9)  # mm -> m -> mm in float64
    np.testing.assert_allclose(a.normals, nrm, atol=1e-15)
    np.testing.assert_array_equal(a.row, row)
    np.testing.assert_array_equal(a.col, col)
    np.testing.assert_allclose(a.intensity, inten)
    np.testing.assert_allclose(a.T_world_view_hint, T0, atol=1e-12)
    np.testing.assert_allclose(b.T_world_view_hint, T1, atol=1e-12)
    assert b.normals is None and b.row is None and len(b) == 700
    # world coordinates agree with pye57's own transform
    import pye57

    e = pye57.E57(str(f))
    w = e.read_scan(1, transform=True, ignore_missing_fields=True)
    np.testing.assert_allclose(
        transform_points(b.T_world_view_hint, b.points),
        np.c_[w["cartesianX"], w["cartesianY"], w["cartesianZ"]] * 1000,
        atol=1e-6,
    )


def test_e57_writer_defaults_and_errors(tmp_path):
    pts, *_ = _scan(100)
    f = tmp_path / "one.e57"
    write_views_e57(f, [View("v", pts)])
    (v,) = read_scan(f)
    assert v.name == "one.e57"
    np.testing.assert_allclose(v.T_world_view_hint, np.eye(4))
    with pytest.raises(ParameterError):
        write_views_e57(tmp_path / "x.e57", [])
    with pytest.raises(ParameterError):
        write_views_e57(tmp_path / "x.e57", [View("v", pts)], [np.eye(4), np.eye(4)])
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(ParameterError, match="rigid"):
        write_views_e57(tmp_path / "x.e57", [View("v", pts)], [bad])
    nan = pts.copy()
    nan[0, 0] = np.nan
    with pytest.raises(ParameterError, match="finite"):
        write_views_e57(tmp_path / "x.e57", [View("v", nan)])
    assert not (tmp_path / "x.e57").exists()
