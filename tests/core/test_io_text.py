"""Text point clouds: the column rules of recon_core.io.text."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.errors import ScanReadError
from recon_core.io import probe_scan, read_scan
from tests.core.test_io_support import write


def _rows(a: np.ndarray, sep=" ", fmt="%.10g") -> str:
    return "\n".join(sep.join(fmt % x for x in r) for r in a) + "\n"


@pytest.fixture
def cloud():
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(300, 3)) * 100
    nrm = rng.normal(size=(300, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    rgb = rng.integers(0, 256, (300, 3)).astype(float)
    inten = rng.random(300)
    return pts, nrm, rgb, inten


def test_xyz_plain(tmp_path, cloud):
    pts = cloud[0]
    (v,) = read_scan(write(tmp_path / "a.xyz", _rows(pts).encode()))
    np.testing.assert_allclose(v.points, pts, rtol=1e-9)
    assert v.normals is None and v.intensity is None and v.meta["unit"] == "mm"
    assert v.points.flags.c_contiguous
    assert probe_scan(tmp_path / "a.xyz").n_points == 300


def test_pts_count_line_intensity_rgb(tmp_path, cloud):
    pts, _, rgb, inten = cloud
    text = "300\n" + _rows(np.c_[pts, inten, rgb])
    (v,) = read_scan(write(tmp_path / "a.pts", text.encode()), unit="m")
    np.testing.assert_allclose(v.points, pts * 1000, rtol=1e-9)
    np.testing.assert_allclose(v.intensity, inten, rtol=1e-9)
    assert v.meta["declared_count"] == 300 and v.meta["ignored_columns"] == ["r", "g", "b"]
    assert probe_scan(tmp_path / "a.pts").n_points == 300
    with pytest.raises(ScanReadError, match="declares 301 points, the file has 300"):
        read_scan(write(tmp_path / "b.pts", ("301\n" + _rows(np.c_[pts, inten, rgb])).encode()))


def test_six_columns_normals_vs_colours(tmp_path, cloud):
    pts, nrm, rgb, _ = cloud
    (v,) = read_scan(write(tmp_path / "n.txt", _rows(np.c_[pts, nrm], fmt="%.12g").encode()))
    np.testing.assert_allclose(v.normals, nrm, rtol=1e-9)
    (c,) = read_scan(write(tmp_path / "c.txt", _rows(np.c_[pts, rgb]).encode()))
    assert c.normals is None and c.meta["columns"][3:] == ["r", "g", "b"]
    junk = np.c_[pts, rgb + 0.5]
    with pytest.raises(ScanReadError, match="neither unit normals"):
        read_scan(write(tmp_path / "j.txt", _rows(junk).encode()))


def test_csv_with_cloudcompare_header(tmp_path, cloud):
    pts, nrm, rgb, inten = cloud
    text = "//X,Y,Z,R,G,B,Nx,Ny,Nz,Intensity\n" + _rows(
        np.c_[pts, rgb, nrm, inten], sep=",", fmt="%.12g"
    )
    (v,) = read_scan(write(tmp_path / "a.csv", text.encode()))
    np.testing.assert_allclose(v.points, pts, rtol=1e-9)
    np.testing.assert_allclose(v.normals, nrm, rtol=1e-9)
    np.testing.assert_allclose(v.intensity, inten, rtol=1e-9)
    assert v.meta["delimiter"] == ","
    assert probe_scan(tmp_path / "a.csv").has_normals


def test_comments_blank_lines_semicolons(tmp_path, cloud):
    pts = cloud[0][:10]
    text = "# exported\n\n" + _rows(pts, sep=";").replace("\n", "\n\n", 3)
    (v,) = read_scan(write(tmp_path / "a.txt", text.encode()))
    np.testing.assert_allclose(v.points, pts, rtol=1e-9)


@pytest.mark.parametrize(
    "text,match",
    [
        ("1 2 3\n4 5 x\n", "line 2: non-numeric"),
        ("1 2 3\n4 5\n", "line 2: 2 values"),
        ("1 2\n3 4\n", "at least x y z"),
        ("a b c\n", "zero points"),
        ("x y q\n1 2 3\n", "no x, y, z"),
        ("1 2 3 4 5 6 7 8\n", "8 columns without a header"),
        ("# nothing\n\n", "zero points"),
        ("nan nan nan\nnan nan nan\n", "none of the 2 points"),
    ],
)
def test_text_errors(tmp_path, text, match):
    f = write(tmp_path / "bad.xyz", text.encode())
    with pytest.raises(ScanReadError, match=match) as err:
        read_scan(f)
    assert err.value.path == str(f)


def test_gzip_text_and_pcd(tmp_path, cloud, shared_data):
    import gzip

    pts = cloud[0]
    (v,) = read_scan(write(tmp_path / "a.xyz.gz", gzip.compress(_rows(pts).encode())))
    np.testing.assert_allclose(v.points, pts, rtol=1e-9)
    assert v.meta["gzip"] and v.meta["format"] == "text"
    assert probe_scan(tmp_path / "a.xyz.gz").n_points == 300
    raw = (shared_data / "pcd_samples" / "milk_color.pcd").read_bytes()
    (g,) = read_scan(write(tmp_path / "m.pcd.gz", gzip.compress(raw)))
    (p,) = read_scan(shared_data / "pcd_samples" / "milk_color.pcd")
    np.testing.assert_array_equal(g.points, p.points)
    with pytest.raises(ScanReadError, match="corrupt gzip"):
        read_scan(write(tmp_path / "bad.xyz.gz", gzip.compress(_rows(pts).encode())[:-20]))
