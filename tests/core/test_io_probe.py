"""probe_scan, the import weight of recon_core.io, max_points and IngestParams."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from pydantic import ValidationError

from recon_core.errors import ScanReadError
from recon_core.io import probe_scan, read_scan, write_ply
from recon_core.params.io import IngestParams


def test_import_and_probe_stay_light(repo_root, shared_data):
    """The API imports recon_core.io and probes uploads: no Open3D, scipy, laspy or
    pye57 may be pulled in by the import, nor Open3D/scipy by a PLY/PCD probe."""
    code = (
        "import sys\n"
        "import recon_core.io as io\n"
        "heavy = [m for m in ('open3d', 'scipy', 'laspy', 'pye57', 'OCP', 'geomdl') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
        f"io.probe_scan({str(shared_data / 'stanford_bunny_scans/data/bun000.ply')!r})\n"
        f"io.probe_scan({str(shared_data / 'pcd_samples/milk_color.pcd')!r})\n"
        "heavy = [m for m in ('open3d', 'scipy', 'laspy', 'pye57') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
    )
    subprocess.run([sys.executable, "-c", code], cwd=repo_root, check=True, timeout=120)


def test_probe_fields(shared_data, tmp_path):
    bun = probe_scan(shared_data / "stanford_bunny_scans" / "data" / "bun000.ply")
    assert (bun.format, bun.n_points, bun.structured, bun.has_normals, bun.unit_default) == (
        "ply",
        40256,
        True,
        False,
        "mm",
    )
    table = probe_scan(shared_data / "pcd_samples" / "table_scene_mug_stereo_textured.pcd")
    assert (table.n_points, table.structured, table.encoding) == (307200, True, "binary_compressed")
    pump = probe_scan(shared_data / "e57_samples" / "pye57" / "pumpAVisualReferenceImage.e57")
    assert (pump.format, pump.n_points, pump.structured, pump.unit_default) == (
        "e57",
        155201,
        True,
        "m",
    )
    autzen = probe_scan(shared_data / "las_laz_samples" / "autzen_trim.laz")
    assert (autzen.format, autzen.n_points) == ("laz", 110000)
    rng = np.random.default_rng(0)
    write_ply(tmp_path / "a.ply", rng.normal(size=(300, 3)), normals=rng.normal(size=(300, 3)))
    info = probe_scan(tmp_path / "a.ply")
    assert (info.n_points, info.has_normals, info.encoding) == (300, True, "binary_little_endian")
    data = (tmp_path / "a.ply").read_bytes()
    (tmp_path / "short.ply").write_bytes(data[: len(data) - 100])
    with pytest.raises(ScanReadError, match="truncated"):
        probe_scan(tmp_path / "short.ply")


def test_max_points_error_and_subsample(tmp_path):
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(1000, 3))
    write_ply(tmp_path / "a.ply", pts, row=np.arange(1000) // 10, col=np.arange(1000) % 10)
    with pytest.raises(ScanReadError, match="1000 points, more than max_points=300"):
        read_scan(tmp_path / "a.ply", max_points=300)
    (v,) = read_scan(tmp_path / "a.ply", max_points=300, oversize="subsample")
    assert len(v) == 250 and v.meta["subsample_stride"] == 4  # ceil(1000 / 300)
    np.testing.assert_array_equal(v.points, pts[::4])
    np.testing.assert_array_equal(v.row, (np.arange(1000) // 10)[::4])
    (w,) = read_scan(tmp_path / "a.ply", max_points=1000)
    assert len(w) == 1000


def test_ingest_params():
    p = IngestParams()
    assert p.unit == "auto" and p.read_unit() is None and p.max_points_per_view == 5_000_000
    assert IngestParams(unit="ft").read_unit() == "ft"
    with pytest.raises(ValidationError):
        IngestParams(unit="yd")
    with pytest.raises(ValidationError):
        IngestParams(max_points_per_view=0)
    with pytest.raises(ValidationError):
        IngestParams(oversize="drop")
    with pytest.raises(ValidationError):
        IngestParams(bogus=1)
