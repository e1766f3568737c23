"""Every shared sample file either loads with its known point count or fails with
ScanReadError naming the file. Counts come from the SOURCE.md files and the headers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from recon_core.errors import ScanReadError
from recon_core.io import probe_scan, read_scan
from recon_core.types import transform_points

# expected points per view (None: must fail with ScanReadError)
BUNNY = {  # ASCII range grids, header 'element vertex N'
    "bun000.ply": 40256,
    "bun045.ply": 40097,
    "bun090.ply": 30379,
    "bun180.ply": 40251,
    "bun270.ply": 31701,
    "bun315.ply": 35336,
    "chin.ply": 37738,
    "ear_back.ply": 32193,
    "top2.ply": 38298,
    "top3.ply": 36023,
}
PCD = {  # SOURCE.md: table scene 209,280 finite of 640 x 480
    "bun0.pcd": 397,
    "bun4.pcd": 361,
    "milk_color.pcd": 13704,
    "table_scene_mug_stereo_textured.pcd": 209280,
}
LAS = {"autzen_trim.laz": 110000, "simple.las": 1065, "simple.laz": 1065, "simple.copc.laz": 1065}
E57 = {
    "reference/bunnyDouble.e57": 30571,
    "reference/bunnyInt32.e57": 30571,
    "self/ColouredCubeDouble.e57": 7680,
    "self/ColouredCubeFloat.e57": 7680,
    "3rdParty/ColourRepresentation.e57": 153,
    "self/InvalidCVHeader.e57": None,
    "self/ZeroPoints.e57": None,
    "self/ZeroPointsInvalid.e57": None,
    "self/bad-crc.e57": None,
    "self/empty.e57": None,
    "self/PinholeImageWithDistortionParameters.e57": None,  # images only, no 3D scan
}
PYE57 = {
    "pumpAVisualReferenceImage.e57": 155201,
    "testWithNormals.e57": 2,
    "translationWithoutRotation.e57": 4,
}


def _cases(shared: Path):
    out = []
    for name, n in BUNNY.items():
        out.append((shared / "stanford_bunny_scans" / "data" / name, n))
    for name, n in PCD.items():
        out.append((shared / "pcd_samples" / name, n))
    for name, n in LAS.items():
        out.append((shared / "las_laz_samples" / name, n))
    for name, n in E57.items():
        out.append((shared / "e57_samples" / "libE57Format-test-data" / name, n))
    for name, n in PYE57.items():
        out.append((shared / "e57_samples" / "pye57" / name, n))
    return out


def test_every_sample_file_is_listed(shared_data):
    listed = {p for p, _ in _cases(shared_data)}
    on_disk = set()
    for d in ("e57_samples", "las_laz_samples", "pcd_samples"):
        on_disk |= {p for p in (shared_data / d).rglob("*") if p.is_file() and p.suffix != ".md"}
    on_disk |= set((shared_data / "stanford_bunny_scans" / "data").glob("*.ply"))
    assert on_disk - listed == set(), "sample files without an expectation"


@pytest.mark.timeout(120)
def test_samples_load_or_fail_cleanly(shared_data):
    failures = []
    for path, expected in _cases(shared_data):
        if expected is None:
            with pytest.raises(ScanReadError) as err:
                read_scan(path)
            assert str(path) in str(err.value) and err.value.path == str(path)
            with pytest.raises(ScanReadError):
                probe_scan(path)
            continue
        views = read_scan(path)
        got = [len(v) for v in views]
        if got != [expected]:
            failures.append((path.name, got, expected))
        v = views[0]
        assert v.points.dtype == np.float64 and v.points.shape == (expected, 3)
        assert v.points.flags.c_contiguous and (v.normals is None or v.normals.flags.c_contiguous)
        assert np.isfinite(v.points).all()
        assert v.name == path.name and v.source == str(path)
        info = probe_scan(path)
        assert info.n_scans == 1 and info.n_points >= expected
    assert not failures


def test_bunny_range_grid_rows_cols(shared_data):
    """Spot-check against an independent line-by-line parse of the range grid, and
    the scanner geometry: x = 0.5 mm * col + const (obj_info echo_lgincr 0.0005 m)."""
    path = shared_data / "stanford_bunny_scans" / "data" / "bun045.ply"
    (v,) = read_scan(path, unit="m")
    lines = path.read_text().splitlines()
    start = lines.index("end_header") + 1
    n_vert = BUNNY["bun045.ply"]
    grid = lines[start + n_vert :]
    assert len(grid) == 400 * 512
    rng = np.random.default_rng(0)
    filled = [k for k in rng.choice(len(grid), 4000, replace=False) if grid[k].split()[0] != "0"]
    assert len(filled) > 300
    for k in filled:
        vid = int(grid[k].split()[1])
        r, c = divmod(k, 512)
        assert (v.row[vid], v.col[vid]) == (r, c)
        assert float(lines[start + vid].split()[0]) * 1000 == pytest.approx(v.points[vid, 0])
    slope, icpt = np.polyfit(v.col, v.points[:, 0], 1)
    assert slope == pytest.approx(0.5, abs=1e-4)
    assert np.abs(v.points[:, 0] - (slope * v.col + icpt)).max() < 0.2
    assert v.meta["range_grid"] == {"num_rows": 400, "num_cols": 512}
    assert v.meta["obj_info"]["echo_lgincr"] == "0.000500"
    assert v.row.dtype == np.int32 and v.is_structured


def test_bunny_unit_default_is_mm_and_override_scales(shared_data):
    path = shared_data / "stanford_bunny_scans" / "data" / "bun000.ply"
    (mm,) = read_scan(path)
    (m,) = read_scan(path, unit="m")
    assert mm.meta["unit"] == "mm" and m.meta["unit"] == "m"
    np.testing.assert_allclose(m.points, mm.points * 1000.0)
    # about 0.15 m across
    assert 100 < np.ptp(m.points[:, 0]) < 200


def test_bunny_matches_open3d(shared_data):
    o3d = pytest.importorskip("open3d")
    path = shared_data / "stanford_bunny_scans" / "data" / "bun000.ply"
    (v,) = read_scan(path)
    ref = np.asarray(o3d.io.read_point_cloud(str(path)).points)
    np.testing.assert_allclose(v.points, ref, rtol=0, atol=1e-7)


def test_pcd_organised_cloud_and_open3d(shared_data):
    o3d = pytest.importorskip("open3d")
    path = shared_data / "pcd_samples" / "table_scene_mug_stereo_textured.pcd"
    (v,) = read_scan(path, unit="m")
    assert len(v) == 209280 and v.meta["n_dropped_nonfinite"] == 307200 - 209280
    assert 0 <= v.row.min() and v.row.max() < 480 and 0 <= v.col.min() and v.col.max() < 640
    ref = np.asarray(o3d.io.read_point_cloud(str(path), remove_nan_points=False).points)
    assert ref.shape == (307200, 3)
    idx = v.row.astype(np.int64) * 640 + v.col
    np.testing.assert_allclose(v.points, ref[idx] * 1000.0, rtol=2e-7)  # float32 data
    assert not np.isfinite(np.delete(ref, idx, axis=0)).all(axis=1).any()
    z = v.points[:, 2]
    assert 690 < z.min() and z.max() < 2600  # SOURCE.md: z 0.69-2.59 m


def test_pcd_ascii_normals_and_milk(shared_data):
    (b0,) = read_scan(shared_data / "pcd_samples" / "bun0.pcd", unit="m")
    assert b0.normals is not None
    np.testing.assert_allclose(np.linalg.norm(b0.normals, axis=1), 1.0, atol=1e-5)
    np.testing.assert_allclose(b0.points[0], [5.4215998, 113.49, 40.748999], rtol=1e-12)
    (milk,) = read_scan(shared_data / "pcd_samples" / "milk_color.pcd", unit="m")
    z = milk.points[:, 2]
    assert 700 < z.min() and z.max() < 900 and milk.row is None  # SOURCE.md: z 0.71-0.89 m


def test_las_units_and_large_coordinates(shared_data):
    laspy = pytest.importorskip("laspy")
    d = shared_data / "las_laz_samples"
    (autzen,) = read_scan(d / "autzen_trim.laz")
    assert autzen.meta["unit"] == "ft" and autzen.meta["unit_source"] == "geokeys"
    raw = laspy.read(str(d / "autzen_trim.laz"))
    np.testing.assert_array_equal(autzen.points[:, 0], np.asarray(raw.x) * 304.8)
    x = autzen.points[:, 0] / 304.8
    assert 636001.7 < x.min() and x.max() < 637179.3  # SOURCE.md bounds (feet)
    # 0.01 ft resolution survives the float64 mm conversion exactly enough
    assert np.abs(x * 100 - np.round(x * 100)).max() < 1e-6
    assert autzen.intensity is not None and autzen.intensity.shape == (110000,)
    (las,) = read_scan(d / "simple.las")
    (laz,) = read_scan(d / "simple.laz")
    np.testing.assert_array_equal(las.points, laz.points)
    assert las.meta["unit"] == "m" and las.meta["unit_source"] == "default"
    (ft,) = read_scan(d / "simple.las", unit="ft")
    np.testing.assert_allclose(ft.points, las.points * 0.3048)
    (copc,) = read_scan(d / "simple.copc.laz")
    assert copc.meta["unit_source"] == "wkt" and copc.meta["copc"]
    assert copc.meta["mm_per_unit"][0] == 1000.0
    assert copc.meta["mm_per_unit"][2] == pytest.approx(304.8006096)  # NAVD88 height (ftUS)


def test_e57_pump_structured_with_intensity(shared_data):
    pye57 = pytest.importorskip("pye57")
    path = shared_data / "e57_samples" / "pye57" / "pumpAVisualReferenceImage.e57"
    (v,) = read_scan(path)
    assert v.is_structured and v.intensity is not None
    assert v.row.min() >= 0 and v.row.max() == 1073 and v.col.max() == 344
    assert len(np.unique(v.row.astype(np.int64) * 345 + v.col)) == len(v)
    ref = pye57.E57(str(path)).read_scan_raw(0)
    np.testing.assert_allclose(v.points[:, 0], ref["cartesianX"] * 1000.0)
    np.testing.assert_array_equal(v.row, ref["rowIndex"])
    lo, hi = v.points.min(axis=0) / 1000, v.points.max(axis=0) / 1000
    np.testing.assert_allclose(lo, [-2.90, -5.30, -1.90], atol=0.01)  # SOURCE.md bounds
    np.testing.assert_allclose(hi, [1.72, -0.79, 1.84], atol=0.01)
    np.testing.assert_array_equal(v.T_world_view_hint, np.eye(4))
    assert v.meta["pose_in_file"] is False


def test_e57_bunny_double_and_int32_agree(shared_data):
    d = shared_data / "e57_samples" / "libE57Format-test-data" / "reference"
    (a,) = read_scan(d / "bunnyDouble.e57")
    (b,) = read_scan(d / "bunnyInt32.e57")
    np.testing.assert_allclose(a.points, b.points, atol=1e-3 + 1e-9)  # 1e-6 m scaled ints
    lo, hi = a.points.min(axis=0), a.points.max(axis=0)
    np.testing.assert_allclose(lo, [-94.689, 40.011, -61.873], atol=1e-3)
    np.testing.assert_allclose(hi, [61.009, 187.321, 58.799], atol=1e-3)


def test_e57_normals_and_translation_only_pose(shared_data):
    d = shared_data / "e57_samples" / "pye57"
    (nv,) = read_scan(d / "testWithNormals.e57")
    assert nv.normals is not None and nv.normals.shape == (2, 3)
    np.testing.assert_allclose(np.linalg.norm(nv.normals, axis=1), 1.0, atol=1e-6)
    assert probe_scan(d / "testWithNormals.e57").has_normals
    (t,) = read_scan(d / "translationWithoutRotation.e57")
    T = t.T_world_view_hint
    np.testing.assert_array_equal(T[:3, :3], np.eye(3))
    assert t.meta["pose_in_file"] is True
    import pye57

    e = pye57.E57(str(d / "translationWithoutRotation.e57"))
    np.testing.assert_allclose(T[:3, 3], e.get_header(0).translation * 1000.0)
    world = e.read_scan(0, transform=True, ignore_missing_fields=True)
    np.testing.assert_allclose(
        transform_points(T, t.points),
        np.c_[world["cartesianX"], world["cartesianY"], world["cartesianZ"]] * 1000,
    )
