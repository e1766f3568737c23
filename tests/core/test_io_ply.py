"""PLY: ASCII / binary LE / BE, range grids (ASCII and binary), NaN, gzip, units."""

from __future__ import annotations

import gzip

import numpy as np
import pytest

from recon_core.errors import ParameterError, ScanReadError
from recon_core.io import probe_scan, read_scan
from tests.core.test_io_support import ply_bytes, write


def _cloud(n=500, seed=0):
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(n, 3)) * 1000 + [5e5, -2e4, 300.0]
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return pts, nrm, rng.random(n)


def _binary(order: str, pts, nrm, inten, ptype="double", extra_uchar=False) -> bytes:
    t = {"float": "f4", "double": "f8"}[ptype]
    names = ["x", "y", "z", "nx", "ny", "nz", "intensity"]
    fields = [(c, order + t) for c in names] + ([("red", "u1")] if extra_uchar else [])
    rec = np.empty(len(pts), dtype=fields)
    for j, c in enumerate("xyz"):
        rec[c] = pts[:, j]
        rec["n" + c] = nrm[:, j]
    rec["intensity"] = inten
    if extra_uchar:
        rec["red"] = np.arange(len(pts)) % 256
    enc = {"<": "binary_little_endian", ">": "binary_big_endian"}[order]
    head = [f"format {enc} 1.0", f"element vertex {len(pts)}"]
    head += [f"property {ptype} {c}" for c in names] + (
        ["property uchar red"] if extra_uchar else []
    )
    return ply_bytes(head, rec.tobytes())


@pytest.mark.parametrize("order", ["<", ">"])
@pytest.mark.parametrize("ptype", ["float", "double"])
@pytest.mark.parametrize("mixed", [False, True])
def test_binary_ply_round_trip(tmp_path, order, ptype, mixed):
    pts, nrm, inten = _cloud()
    f = write(tmp_path / "a.ply", _binary(order, pts, nrm, inten, ptype, mixed))
    (v,) = read_scan(f)
    cast = np.float32 if ptype == "float" else np.float64
    np.testing.assert_array_equal(v.points, pts.astype(cast).astype(np.float64))
    np.testing.assert_array_equal(v.normals, nrm.astype(cast).astype(np.float64))
    np.testing.assert_array_equal(v.intensity, inten.astype(cast).astype(np.float64))
    assert v.points.dtype == np.float64 and v.meta["format"] == "ply"
    assert v.points.flags.c_contiguous and v.normals.flags.c_contiguous
    if mixed:
        np.testing.assert_array_equal(v.meta["scalars"]["red"], np.arange(len(pts)) % 256)
    info = probe_scan(f)
    assert (info.format, info.n_points, info.has_normals, info.structured) == (
        "ply",
        len(pts),
        True,
        False,
    )


def test_extra_properties_follow_the_points_through_subsets(tmp_path):
    """A file's extra per-point properties stay row-aligned with the points: through the
    max_points stride cap and through any later View.subset (a filter's mask)."""
    pts, nrm, inten = _cloud(n=1000)
    f = write(tmp_path / "s.ply", _binary("<", pts, nrm, inten, "float", True))
    (v,) = read_scan(f, max_points=300, oversize="subsample")
    stride = v.meta["subsample_stride"]
    assert stride == 4 and len(v) == 250
    np.testing.assert_array_equal(v.meta["scalars"]["red"], (np.arange(0, 1000, 4)) % 256)
    keep = v.points[:, 0] > np.median(v.points[:, 0])
    w = v.subset(keep)
    np.testing.assert_array_equal(w.meta["scalars"]["red"], v.meta["scalars"]["red"][keep])
    assert len(v.meta["scalars"]["red"]) == len(v)  # the original is unchanged


def test_ascii_ply_with_units_and_gzip(tmp_path):
    pts, nrm, _ = _cloud(200)
    body = "\n".join(" ".join(f"{x:.17g}" for x in row) for row in np.c_[pts, nrm]).encode() + b"\n"
    head = ["format ascii 1.0", "element vertex 200"] + [
        f"property double {c}" for c in ("x", "y", "z", "nx", "ny", "nz")
    ]
    data = ply_bytes(head, body)
    (v,) = read_scan(write(tmp_path / "a.ply", data))
    np.testing.assert_array_equal(v.points, pts)
    (m,) = read_scan(tmp_path / "a.ply", unit="m")
    np.testing.assert_allclose(m.points, pts * 1000.0)
    np.testing.assert_array_equal(m.normals, nrm)  # normals are not scaled
    (i,) = read_scan(tmp_path / "a.ply", unit="in")
    np.testing.assert_allclose(i.points, pts * 25.4)
    (g,) = read_scan(write(tmp_path / "a.ply.gz", gzip.compress(data)))
    np.testing.assert_array_equal(g.points, pts)
    assert g.meta["gzip"] is True and g.name == "a.ply.gz"
    assert probe_scan(tmp_path / "a.ply.gz").n_points == 200
    with pytest.raises(ParameterError):
        read_scan(tmp_path / "a.ply", unit="furlong")


def test_binary_range_grid(tmp_path):
    """A binary Stanford-style range grid: row/col from the list element, walked
    without a Python loop (tokens.orbit), with a face element after it."""
    rng = np.random.default_rng(4)
    n_rows, n_cols = 40, 30
    hit = rng.random(n_rows * n_cols) < 0.6
    cells = np.flatnonzero(hit)
    order = rng.permutation(cells.size)  # vertices in arbitrary order
    vert_cell = cells[order]
    pts = np.c_[vert_cell % n_cols * 0.5, vert_cell // n_cols * 0.7, rng.random(cells.size)].astype(
        "<f4"
    )
    vid_of_cell = np.full(n_rows * n_cols, -1)
    vid_of_cell[vert_cell] = np.arange(cells.size)
    grid = bytearray()
    for k in range(n_rows * n_cols):  # test-side reference encoding
        if vid_of_cell[k] < 0:
            grid += b"\x00"
        else:
            grid += b"\x01" + int(vid_of_cell[k]).to_bytes(4, "little", signed=True)
    faces = np.zeros(3, dtype=[("n", "u1"), ("v", "<i4", 3)])
    faces["n"] = 3
    faces["v"] = [[0, 1, 2], [1, 2, 3], [2, 3, 4]]
    head = [
        "format binary_little_endian 1.0",
        f"obj_info num_cols {n_cols}",
        f"obj_info num_rows {n_rows}",
        f"element vertex {cells.size}",
        "property float x",
        "property float y",
        "property float z",
        f"element range_grid {n_rows * n_cols}",
        "property list uchar int vertex_indices",
        "element face 3",
        "property list uchar int vertex_indices",
    ]
    f = write(tmp_path / "g.ply", ply_bytes(head, pts.tobytes() + bytes(grid) + faces.tobytes()))
    (v,) = read_scan(f)
    np.testing.assert_array_equal(v.row, vert_cell // n_cols)
    np.testing.assert_array_equal(v.col, vert_cell % n_cols)
    np.testing.assert_allclose(v.points[:, 0], v.col * 0.5, rtol=1e-6)
    assert probe_scan(f).structured
    # a lying face count: one face more than the bytes hold
    bad = ply_bytes(
        [h.replace("element face 3", "element face 4") for h in head],
        pts.tobytes() + bytes(grid) + faces.tobytes(),
    )
    with pytest.raises(ScanReadError, match="truncated"):
        read_scan(write(tmp_path / "bad.ply", bad))
    fewer = ply_bytes(
        [h.replace("element face 3", "element face 2") for h in head],
        pts.tobytes() + bytes(grid) + faces.tobytes(),
    )
    with pytest.raises(ScanReadError, match="13 bytes after the last declared element"):
        read_scan(write(tmp_path / "fewer.ply", fewer))


def test_mesh_ply_with_mixed_faces_reads_vertices(tmp_path):
    """Faces are skipped (uniform lists in one gather, mixed ones by the orbit walk)."""
    pts = np.random.default_rng(6).random((50, 3)).astype("<f4")
    tri = np.zeros(4, dtype=[("n", "u1"), ("v", "<i4", 3)])
    tri["n"], tri["v"] = 3, 1
    quad = np.zeros(2, dtype=[("n", "u1"), ("v", "<i4", 4)])
    quad["n"], quad["v"] = 4, 2
    head = ["format binary_little_endian 1.0", "element vertex 50"]
    head += [f"property float {c}" for c in "xyz"]
    head += ["element face 6", "property list uchar int vertex_indices"]
    body = pts.tobytes() + tri.tobytes() + quad.tobytes()
    (v,) = read_scan(write(tmp_path / "mixed.ply", ply_bytes(head, body)))
    np.testing.assert_array_equal(v.points, pts.astype(np.float64))
    with pytest.raises(ScanReadError, match="truncated"):
        read_scan(write(tmp_path / "mixed_short.ply", ply_bytes(head, body[:-1])))


def test_nan_points_dropped_with_row_col_kept(tmp_path):
    pts, _, _ = _cloud(100)
    pts[[3, 50, 99]] = np.nan
    pts[7, 1] = np.inf
    rec = np.empty(
        100, dtype=[("x", "<f8"), ("y", "<f8"), ("z", "<f8"), ("row", "<i4"), ("col", "<i4")]
    )
    for j, c in enumerate("xyz"):
        rec[c] = pts[:, j]
    rec["row"], rec["col"] = np.arange(100) // 10, np.arange(100) % 10
    head = [
        "format binary_little_endian 1.0",
        "element vertex 100",
        "property double x",
        "property double y",
        "property double z",
        "property int row",
        "property int col",
    ]
    (v,) = read_scan(write(tmp_path / "n.ply", ply_bytes(head, rec.tobytes())))
    keep = np.setdiff1d(np.arange(100), [3, 7, 50, 99])
    np.testing.assert_array_equal(v.points, pts[keep])
    np.testing.assert_array_equal(v.row, keep // 10)
    np.testing.assert_array_equal(v.col, keep % 10)
    assert v.meta["n_dropped_nonfinite"] == 4


def test_nan_in_homogeneous_fast_path(tmp_path):
    pts, nrm, inten = _cloud(50)
    pts[10] = np.nan
    (v,) = read_scan(write(tmp_path / "h.ply", _binary("<", pts, nrm, inten, "float")))
    assert len(v) == 49 and v.meta["n_dropped_nonfinite"] == 1
    nrm[20] = np.nan
    with pytest.raises(ScanReadError, match="non-finite normals"):
        read_scan(write(tmp_path / "h2.ply", _binary("<", pts, nrm, inten, "float")))


def test_points_views_are_correct_columns(tmp_path):
    """x,y,z not in order and not adjacent: the reader must pick columns, not slice."""
    rng = np.random.default_rng(8)
    m = rng.normal(size=(64, 4))
    head = [
        "format binary_little_endian 1.0",
        "element vertex 64",
        "property double z",
        "property double q",
        "property double x",
        "property double y",
    ]
    (v,) = read_scan(write(tmp_path / "o.ply", ply_bytes(head, m.tobytes())))
    np.testing.assert_array_equal(v.points, m[:, [2, 3, 0]])
    np.testing.assert_array_equal(v.meta["scalars"]["q"], m[:, 1])


@pytest.mark.parametrize("ptype", ["float", "double"])
def test_truncated_binary_vertex_block_names_the_file(tmp_path, ptype):
    """A vertex block shorter than the header promises is a ScanReadError naming the
    file, on both conversion paths."""
    pts, nrm, inten = _cloud(100)
    data = _binary("<", pts, nrm, inten, ptype)
    f = write(tmp_path / f"cut_{ptype}.ply", data[:-5])
    with pytest.raises(ScanReadError, match="truncated") as err:
        read_scan(f)
    assert err.value.path == str(f) and str(f) in str(err.value)
