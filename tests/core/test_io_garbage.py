"""Bad files: each raises exactly ScanReadError naming the file, never a crash or hang."""

from __future__ import annotations

import gzip
import re
import struct
import zlib

import numpy as np
import pytest

from recon_core.errors import ScanReadError
from recon_core.io import probe_scan, read_scan
from tests.core.test_io_support import e57_logical, e57_physical, e57_xml, ply_bytes, write

# a hang is a failure: every test here must finish well within a minute
pytestmark = pytest.mark.timeout(60)

EXTS = [
    ".ply",
    ".pcd",
    ".las",
    ".laz",
    ".e57",
    ".xyz",
    ".pts",
    ".csv",
    ".txt",
    ".ply.gz",
    ".stl",
    ".bin",
    "",
]
MAGICS = [
    b"ply\n",
    b"ply\nformat binary_little_endian 1.0\n",
    b"LASF",
    b"ASTM-E57",
    b"# .PCD v0.7\n",
    b"VERSION 0.7\nFIELDS x y z\n",
    b"\x1f\x8b\x08\x00",
]


def _expect_error(path, what=None):
    with pytest.raises(ScanReadError) as err:
        read_scan(path)
    assert err.value.path == str(path) and str(path) in str(err.value)
    assert err.value.reason
    if what:
        assert re.search(what, err.value.reason), err.value.reason
    return err.value


def test_missing_and_empty(tmp_path):
    _expect_error(tmp_path / "nope.ply", "not found")
    _expect_error(write(tmp_path / "empty.e57", b""), "empty")
    _expect_error(write(tmp_path / "empty.xyz", b""), "empty")
    (tmp_path / "dir.ply").mkdir()
    _expect_error(tmp_path / "dir.ply", "regular file")
    for f in ("nope.ply", "empty.e57", "dir.ply"):
        with pytest.raises(ScanReadError):
            probe_scan(tmp_path / f)


def test_unknown_formats(tmp_path):
    _expect_error(write(tmp_path / "a.stl", b"solid x\nendsolid x\n"), "unsupported extension")
    _expect_error(write(tmp_path / "noext", b"\x01\x02\x03"), "no extension")
    _expect_error(write(tmp_path / "a.ply", b"PLY but not really"), "wrong magic")
    _expect_error(write(tmp_path / "a.e57", b"ASTM-E58" + bytes(2000)), "wrong magic")
    _expect_error(write(tmp_path / "a.las.gz", gzip.compress(b"LASF" + bytes(500))), "gzip")


@pytest.mark.parametrize("ext", EXTS)
def test_random_bytes(tmp_path, ext):
    rng = np.random.default_rng(zlib.crc32(ext.encode()))
    for k, size in enumerate([1, 7, 100, 5000, 70000]):
        data = rng.bytes(size)
        if ext.endswith(".gz"):
            data = gzip.compress(data)
        f = write(tmp_path / f"r{k}{ext}", data)
        _expect_error(f)
        with pytest.raises(ScanReadError):
            probe_scan(f)


@pytest.mark.parametrize("magic", MAGICS, ids=lambda m: m[:8].decode("latin1"))
def test_magic_then_garbage(tmp_path, magic):
    rng = np.random.default_rng(len(magic))
    for k, size in enumerate([0, 10, 3000, 70000]):
        for ext in (".ply", ".dat.xyz"):
            f = write(tmp_path / f"m{k}{ext}", magic + rng.bytes(size))
            _expect_error(f)


def _valid_files(shared, tmp_path):
    rng = np.random.default_rng(0)
    rec = rng.normal(size=(2000, 6)).astype("<f4")
    binply = write(
        tmp_path / "bin.ply",
        ply_bytes(
            ["format binary_little_endian 1.0", "element vertex 2000"]
            + [f"property float {c}" for c in ("x", "y", "z", "nx", "ny", "nz")],
            rec.tobytes(),
        ),
    )
    return [
        shared / "stanford_bunny_scans" / "data" / "bun270.ply",
        binply,
        shared / "pcd_samples" / "bun0.pcd",
        shared / "pcd_samples" / "milk_color.pcd",
        shared / "las_laz_samples" / "simple.las",
        shared / "las_laz_samples" / "simple.laz",
        shared / "las_laz_samples" / "simple.copc.laz",
        shared / "e57_samples" / "libE57Format-test-data" / "reference" / "bunnyInt32.e57",
        shared / "e57_samples" / "pye57" / "testWithNormals.e57",
    ]


def test_truncated_copies(shared_data, tmp_path):
    for src in _valid_files(shared_data, tmp_path):
        data = src.read_bytes()
        # PCL pads binary_compressed files after the LZF block: cutting the last 0.1 %
        # of milk_color.pcd only removes padding
        fracs = (0.02, 0.3, 0.5, 0.9) + (() if src.name == "milk_color.pcd" else (0.999,))
        for frac in fracs:
            cut = max(1, int(len(data) * frac))
            f = write(tmp_path / f"cut{cut}_{src.name}", data[:cut])
            _expect_error(f)
        # binary: one byte short; ASCII: the last line missing (a lost final newline is
        # still a complete ASCII file)
        ascii_body = data.endswith(b"\n") and b"\x00" not in data[-200:]
        short = data[: data.rstrip().rfind(b"\n") + 1] if ascii_body else data[:-1]
        if src.name == "milk_color.pcd":  # one byte short of the LZF block, not the padding
            at = data.index(b"DATA binary_compressed\n") + len(b"DATA binary_compressed\n")
            short = data[: at + 8 + struct.unpack_from("<I", data, at)[0] - 1]
        _expect_error(write(tmp_path / f"short_{src.name}", short))


def _edit(data: bytes, old: bytes, new: bytes) -> bytes:
    assert data.count(old) == 1, old
    return data.replace(old, new)


@pytest.mark.parametrize("delta", [-1, 1, 1000])
def test_ply_lying_vertex_counts(shared_data, tmp_path, delta):
    bunny = (shared_data / "stanford_bunny_scans" / "data" / "bun270.ply").read_bytes()
    f = write(
        tmp_path / "lie.ply",
        _edit(bunny, b"element vertex 31701\r\n", f"element vertex {31701 + delta}\r\n".encode()),
    )
    _expect_error(f)
    grid = _edit(
        bunny, b"element range_grid 204800\r\n", f"element range_grid {204800 + delta}\r\n".encode()
    )
    _expect_error(write(tmp_path / "lie_grid.ply", grid))
    rec = np.zeros((100, 3), "<f4").tobytes()
    head = ["format binary_little_endian 1.0", f"element vertex {100 + delta}"] + [
        f"property float {c}" for c in "xyz"
    ]
    _expect_error(write(tmp_path / "lie_bin.ply", ply_bytes(head, rec)), "truncated|after the last")


def test_ply_special_contents(tmp_path):
    head3 = [f"property float {c}" for c in "xyz"]
    nan = np.full((50, 3), np.nan, "<f4").tobytes()
    _expect_error(
        write(
            tmp_path / "nan.ply",
            ply_bytes(["format binary_little_endian 1.0", "element vertex 50", *head3], nan),
        ),
        "none of the 50 points",
    )
    _expect_error(
        write(
            tmp_path / "zero.ply", ply_bytes(["format ascii 1.0", "element vertex 0", *head3], b"")
        ),
        "zero points",
    )
    _expect_error(
        write(
            tmp_path / "noxyz.ply",
            ply_bytes(["format ascii 1.0", "element vertex 1", "property float a"], b"1\n"),
        ),
        "no x/y/z",
    )
    _expect_error(
        write(tmp_path / "noeh.ply", b"ply\nformat ascii 1.0\nelement vertex 1\n"), "end_header"
    )
    _expect_error(
        write(
            tmp_path / "type.ply",
            ply_bytes(["format ascii 1.0", "element vertex 1", "property float128 x"], b""),
        ),
        "unsupported property type",
    )
    _expect_error(
        write(
            tmp_path / "ver.ply",
            ply_bytes(["format ascii 2.0", "element vertex 1", *head3], b"1 2 3\n"),
        ),
        "version",
    )
    _expect_error(
        write(
            tmp_path / "cells.ply",
            ply_bytes(["format ascii 1.0", "element vertex 2", *head3], b"1 2 3\n4 x 6\n"),
        ),
        "non-numeric",
    )
    _expect_error(
        write(
            tmp_path / "short.ply",
            ply_bytes(["format ascii 1.0", "element vertex 2", *head3], b"1 2 3\n4 6\n"),
        ),
        "expected 2 x 3",
    )
    _expect_error(
        write(
            tmp_path / "neg.ply", ply_bytes(["format ascii 1.0", "element vertex -2", *head3], b"")
        ),
        "negative",
    )


@pytest.mark.parametrize("kind", ["ascii", "binary", "binary_compressed"])
@pytest.mark.parametrize("delta", [-1, 1])
def test_pcd_lying_counts(shared_data, tmp_path, kind, delta):
    if kind == "ascii":
        data = (shared_data / "pcd_samples" / "bun4.pcd").read_bytes()
        n = 361
    elif kind == "binary_compressed":
        data = (shared_data / "pcd_samples" / "milk_color.pcd").read_bytes()
        n = 13704
    else:
        pts = np.random.default_rng(1).normal(size=(200, 3)).astype("<f4")
        data = (
            b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 200\nHEIGHT 1\n"
            b"POINTS 200\nDATA binary\n"
        ) + pts.tobytes()
        n = 200
        (v,) = read_scan(write(tmp_path / "ok.pcd", data))
        np.testing.assert_array_equal(v.points, pts.astype(np.float64))
    m = n + delta
    lie = _edit(data, f"POINTS {n}\n".encode(), f"POINTS {m}\n".encode())
    _expect_error(write(tmp_path / "lie1.pcd", lie), "POINTS")
    lie = _edit(lie, f"WIDTH {n}\n".encode(), f"WIDTH {m}\n".encode())
    _expect_error(write(tmp_path / "lie2.pcd", lie))


def test_pcd_bad_headers(tmp_path):
    base = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n"
    _expect_error(
        write(tmp_path / "t.pcd", base.replace("TYPE F F F", "TYPE F F X").encode()),
        "unsupported TYPE",
    )
    _expect_error(
        write(tmp_path / "s.pcd", base.replace("SIZE 4 4 4", "SIZE 4 4 2").encode()),
        "unsupported TYPE",
    )
    _expect_error(
        write(tmp_path / "d.pcd", base.replace("DATA ascii", "DATA zip").encode()), "DATA"
    )
    _expect_error(
        write(tmp_path / "f.pcd", base.replace("FIELDS x y z", "FIELDS x y w").encode()), "x/y/z"
    )
    _expect_error(
        write(tmp_path / "c.pcd", base.replace("1 2 3\n", "1 2 q\n").encode()), "non-numeric"
    )
    _expect_error(
        write(tmp_path / "n.pcd", base.replace("1 2 3\n", "nan nan nan\n").encode()),
        "none of the 1",
    )


def test_las_lying_point_count(shared_data, tmp_path):
    data = bytearray((shared_data / "las_laz_samples" / "simple.las").read_bytes())
    (n,) = struct.unpack_from("<I", data, 107)  # legacy point count, LAS 1.2
    assert n == 1065
    for m in (n - 1, n + 1, 10 * n):
        struct.pack_into("<I", data, 107, m)
        _expect_error(write(tmp_path / f"lie{m}.las", bytes(data)))


def _e57_with_xml_edit(data: bytes, old: bytes, new: bytes) -> bytes:
    assert len(old) == len(new)
    logical = e57_logical(data)
    at, length = e57_xml(data)
    xml = bytes(logical[at : at + length])
    assert xml.count(old) == 1
    logical[at : at + length] = xml.replace(old, new)
    return e57_physical(bytes(logical))


def test_e57_corruptions_with_valid_checksums(shared_data, tmp_path):
    """Corrupt files whose page CRCs are repaired, so libE57 parses the damage."""
    src = shared_data / "e57_samples" / "libE57Format-test-data" / "reference" / "bunnyInt32.e57"
    data = src.read_bytes()
    more = _e57_with_xml_edit(data, b'recordCount="30571"', b'recordCount="99999"')
    _expect_error(write(tmp_path / "more.e57", more), "more than the")  # refused before allocating
    more2 = _e57_with_xml_edit(data, b'recordCount="30571"', b'recordCount="30600"')
    _expect_error(write(tmp_path / "more2.e57", more2))  # libE57 runs out of data
    off = _e57_with_xml_edit(data, b'fileOffset="48"', b'fileOffset="99"')
    _expect_error(write(tmp_path / "off.e57", off))
    rng = np.random.default_rng(7)
    logical = e57_logical(data)
    at, _ = e57_xml(data)
    for k in range(15):  # bit flips in the binary section: error or a clean read
        lg = bytearray(logical)
        idx = rng.integers(48, at, size=int(rng.integers(1, 30)))
        for i in idx:
            lg[i] ^= int(rng.integers(1, 256))
        f = write(tmp_path / f"flip{k}.e57", e57_physical(bytes(lg)))
        try:
            views = read_scan(f)
        except ScanReadError as err:
            assert err.path == str(f)
        else:
            assert len(views) == 1 and np.isfinite(views[0].points).all()
    flipped = bytearray(data)
    flipped[3000] ^= 0xFF  # without CRC repair: a checksum error
    _expect_error(write(tmp_path / "crc.e57", bytes(flipped)), "checksum")


def test_text_garbage(tmp_path):
    _expect_error(write(tmp_path / "a.xyz", b"1 2 3\n" + b"\x00\x01" * 100), "binary content")
    _expect_error(write(tmp_path / "b.csv", b"x,y,z\n1,2,3\n4,five,6\n"), "line 3")
    _expect_error(write(tmp_path / "c.txt", "1 2 3\n4 5 6 é\n".encode()), "line 2")
    _expect_error(write(tmp_path / "d.pts", b"3\n1 2 3\n"), "declares 3")
