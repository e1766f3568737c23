"""PLY vertex-block conversion (recon_core.io.ply_vertex): chunks, threads, byte orders,
mixed and double records bit for bit against numpy, non-finite rows at chunk edges."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.errors import ScanReadError
from recon_core.io import read_scan
from tests.core.test_io_support import ply_bytes, write

# --------------------------------------------------------------------------- chunked conversion


def _mixed_records(n: int, order: str, seed: int = 11) -> np.ndarray:
    """x/y/z float32 out of order and apart, float64 normals, int row/col, uchar, ushort."""
    rng = np.random.default_rng(seed)
    fields = [
        ("red", "u1"),
        ("z", order + "f4"),
        ("nx", order + "f8"),
        ("x", order + "f4"),
        ("row", order + "i4"),
        ("ny", order + "f8"),
        ("nz", order + "f8"),
        ("y", order + "f4"),
        ("col", order + "i4"),
        ("intensity", order + "f4"),
        ("tag", order + "u2"),
    ]
    rec = np.zeros(n, dtype=fields)
    for c in "xyz":
        rec[c] = rng.normal(size=n) * 3.0
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    for j, c in enumerate(("nx", "ny", "nz")):
        rec[c] = nrm[:, j]
    rec["row"], rec["col"] = np.arange(n) // 50, np.arange(n) % 50
    rec["red"], rec["tag"] = np.arange(n) % 256, (np.arange(n) * 7) % 65536
    rec["intensity"] = rng.random(n)
    return rec


def _ply_of(rec: np.ndarray, order: str) -> bytes:
    names = {"u1": "uchar", "f4": "float", "f8": "double", "i4": "int", "u2": "ushort"}
    enc = {"<": "binary_little_endian", ">": "binary_big_endian"}[order]
    head = [f"format {enc} 1.0", f"element vertex {len(rec)}"]
    head += [f"property {names[rec.dtype[c].str[1:]]} {c}" for c in rec.dtype.names]
    return ply_bytes(head, rec.tobytes())


@pytest.fixture(params=[(1, 37), (2, 37), (2, 1 << 15)], ids=["1thread", "2threads", "1chunk"])
def conversion(request, monkeypatch):
    """Run the converter with small chunks (many of them, a short last one) and threads."""
    from recon_core.io import ply_vertex

    threads, chunk = request.param
    monkeypatch.setattr(ply_vertex, "CONVERT_THREADS", threads)
    monkeypatch.setattr(ply_vertex, "CHUNK_RECORDS", chunk)
    monkeypatch.setattr(ply_vertex, "THREAD_MIN_RECORDS", 0)
    return request.param


@pytest.mark.parametrize("order", ["<", ">"])
def test_chunked_conversion_matches_numpy(tmp_path, conversion, order):
    """Every output, chunk by chunk, equals numpy's own cast of the same records,
    with the unit scale applied to the points only."""
    n = 1001  # 27 chunks of 37 and a short one
    rec = _mixed_records(n, order)
    f = write(tmp_path / "m.ply", _ply_of(rec, order))
    (v,) = read_scan(f, unit="m")
    want = np.stack([rec[c].astype(np.float64) for c in "xyz"], axis=1) * 1000.0
    np.testing.assert_array_equal(v.points, want)
    np.testing.assert_array_equal(
        v.normals, np.stack([rec[c].astype(np.float64) for c in ("nx", "ny", "nz")], axis=1)
    )
    np.testing.assert_array_equal(v.intensity, rec["intensity"].astype(np.float64))
    np.testing.assert_array_equal(v.row, np.arange(n) // 50)
    np.testing.assert_array_equal(v.col, np.arange(n) % 50)
    assert v.row.dtype == np.int32 and v.col.dtype == np.int32
    np.testing.assert_array_equal(v.meta["scalars"]["red"], np.arange(n) % 256)
    np.testing.assert_array_equal(v.meta["scalars"]["tag"], (np.arange(n) * 7) % 65536)
    assert v.meta["scalars"]["tag"].dtype == np.dtype("=u2")
    for a in (v.points, v.normals):
        assert a.dtype == np.float64 and a.flags.c_contiguous and a.shape == (n, 3)


def test_chunked_nonfinite_in_late_chunks(tmp_path, conversion):
    """NaN / inf points in the last chunks (the second thread's) are dropped with their
    row/col; a non-finite normal there is an error."""
    n = 1001
    rec = _mixed_records(n, "<")
    bad = [40, 700, 1000]
    rec["x"][bad[0]], rec["y"][bad[1]], rec["z"][bad[2]] = np.nan, np.inf, -np.inf
    (v,) = read_scan(write(tmp_path / "n.ply", _ply_of(rec, "<")))
    keep = np.setdiff1d(np.arange(n), bad)
    assert v.meta["n_dropped_nonfinite"] == 3 and len(v) == n - 3
    np.testing.assert_array_equal(v.points[:, 0], rec["x"][keep].astype(np.float64))
    np.testing.assert_array_equal(v.row, keep // 50)
    rec["ny"][999] = np.nan
    with pytest.raises(ScanReadError, match="non-finite normals"):
        read_scan(write(tmp_path / "nn.ply", _ply_of(rec, "<")))


def test_chunked_finite_check_survives_overflowing_sums(tmp_path, conversion):
    """Huge finite coordinates overflow the chunk sums to inf: the exact per-row check
    must then keep every point (the sum is only a fast path)."""
    pts = np.full((300, 3), 1.0e307)
    pts[::2] *= -1.0
    pts[:150] = 1.5e308
    head = ["format binary_little_endian 1.0", "element vertex 300"]
    head += [f"property double {c}" for c in "xyz"]
    (v,) = read_scan(write(tmp_path / "big.ply", ply_bytes(head, pts.astype("<f8").tobytes())))
    assert len(v) == 300 and v.meta["n_dropped_nonfinite"] == 0
    np.testing.assert_array_equal(v.points, pts)


def test_integer_coordinates(tmp_path, conversion):
    """Integer x/y/z (no finiteness to check) are cast and scaled exactly."""
    rec = np.zeros(500, dtype=[("x", "<i4"), ("y", "<i2"), ("z", "<u2")])
    rec["x"] = np.arange(500) * 1000 - 250_000
    rec["y"], rec["z"] = -np.arange(500), np.arange(500) * 3
    head = ["format binary_little_endian 1.0", "element vertex 500"]
    head += ["property int x", "property short y", "property ushort z"]
    (v,) = read_scan(write(tmp_path / "i.ply", ply_bytes(head, rec.tobytes())), unit="cm")
    np.testing.assert_array_equal(v.points[:, 0], (np.arange(500) * 1000 - 250_000) * 10.0)
    np.testing.assert_array_equal(v.points[:, 1], -np.arange(500) * 10.0)
    np.testing.assert_array_equal(v.points[:, 2], np.arange(500) * 30.0)


def _read_in_child(path, queue):
    (v,) = read_scan(path)
    queue.put(float(v.points.sum()))


def test_threaded_read_after_fork(tmp_path, monkeypatch):
    """The conversion pool made before a fork (Celery prefork) does not exist in the
    child: a threaded read there must make its own instead of waiting forever."""
    import multiprocessing as mp

    from recon_core.io import ply_vertex

    monkeypatch.setattr(ply_vertex, "CONVERT_THREADS", 2)
    monkeypatch.setattr(ply_vertex, "CHUNK_RECORDS", 64)
    monkeypatch.setattr(ply_vertex, "THREAD_MIN_RECORDS", 0)
    rec = _mixed_records(2000, "<")
    f = write(tmp_path / "fork.ply", _ply_of(rec, "<"))
    (v,) = read_scan(f)  # the parent's pool now exists
    assert ply_vertex._POOL is not None
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    child = ctx.Process(target=_read_in_child, args=(f, queue))
    child.start()
    child.join(timeout=30)
    if child.is_alive():
        child.kill()
        pytest.fail("the threaded read hung in the forked child")
    assert child.exitcode == 0
    assert queue.get(timeout=5) == float(v.points.sum())


# --------------------------------------------------------------------------- float64 copy path


def _double_records(n: int, order: str, pad: int, seed: int = 5) -> np.ndarray:
    """Double x/y/z out of order between other properties, double normals: the copy path
    (native order) or the cast path (big-endian). ``pad`` uchar properties in front
    leave the doubles unalignable (record size not a multiple of 8)."""
    rng = np.random.default_rng(seed)
    fields = [(f"p{k}", "u1") for k in range(pad)]
    fields += [
        ("y", order + "f8"),
        ("nz", order + "f8"),
        ("q", order + "f8"),
        ("x", order + "f8"),
        ("nx", order + "f8"),
        ("ny", order + "f8"),
        ("z", order + "f8"),
    ]
    rec = np.zeros(n, dtype=fields)
    for c in ("x", "y", "z", "nx", "ny", "nz"):
        rec[c] = rng.normal(size=n) * 1.0e3
    edge = [-0.0, 5e-324, -1.7976931348623157e308]  # signed zero, subnormal, -max
    rec["x"][: len(edge)] = edge[:n]
    rec["q"] = rng.random(n)
    for k in range(pad):
        rec[f"p{k}"] = (np.arange(n) + k) % 256
    return rec


def _ply_at(rec: np.ndarray, order: str, misalign: int) -> bytes:
    """``_ply_of`` with a comment that puts the vertex block ``misalign`` bytes past a
    multiple of 8 (the file is mapped page-aligned)."""
    data = _ply_of(rec, order)
    head_len = len(data) - rec.nbytes
    fill = (misalign - head_len - len("comment \n")) % 8 + 8
    return data[:4] + b"comment " + b"a" * fill + b"\n" + data[4:]


@pytest.mark.parametrize("order", ["<", ">"])
@pytest.mark.parametrize(
    "pad,misalign",
    [(0, 0), (0, 5), (3, 0), (3, 6)],
    ids=["aligned", "staged", "unalignable", "unalignable2"],
)
def test_double_records_bit_for_bit(tmp_path, conversion, order, pad, misalign):
    """Double coordinates come out bit for bit (signed zero, subnormal, extremes), in
    the header's x/y/z order, aligned in the file or not, over many chunks and threads."""
    n = 1001
    rec = _double_records(n, order, pad)
    data = _ply_at(rec, order, misalign)
    assert (len(data) - rec.nbytes) % 8 == misalign
    (v,) = read_scan(write(tmp_path / "d.ply", data))
    for got, names in ((v.points, "xyz"), (v.normals, ("nx", "ny", "nz"))):
        want = np.stack([rec[c].astype(np.float64) for c in names], axis=1)
        assert got.tobytes() == want.tobytes()
        assert got.dtype == np.float64 and got.flags.c_contiguous and got.shape == (n, 3)
    assert np.signbit(v.points[0, 0]) and v.points[1, 0] == 5e-324
    np.testing.assert_array_equal(v.meta["scalars"]["q"], rec["q"])
    for k in range(pad):
        np.testing.assert_array_equal(v.meta["scalars"][f"p{k}"], (np.arange(n) + k) % 256)


def test_double_records_scaled_and_nonfinite(tmp_path, conversion):
    """The copy path applies the unit scale to the points only and keeps the finite
    check: NaN / inf rows anywhere are dropped, a non-finite normal is an error."""
    n = 1001
    rec = _double_records(n, "<", 0)
    rec["x"][:3] = 1.0
    bad = [0, 36, 37, 999, 1000]  # first row, both sides of a 37-chunk boundary, last rows
    rec["x"][bad[0]], rec["y"][bad[1]], rec["z"][bad[2]] = np.nan, np.inf, -np.inf
    rec["x"][bad[3]], rec["z"][bad[4]] = -np.inf, np.nan
    (v,) = read_scan(write(tmp_path / "dn.ply", _ply_at(rec, "<", 3)), unit="m")
    keep = np.setdiff1d(np.arange(n), bad)
    assert v.meta["n_dropped_nonfinite"] == len(bad) and len(v) == n - len(bad)
    want = np.stack([rec[c][keep] for c in "xyz"], axis=1) * 1000.0
    assert v.points.tobytes() == want.tobytes()
    np.testing.assert_array_equal(v.normals[:, 0], rec["nx"][keep])
    rec["ny"][500] = np.inf
    with pytest.raises(ScanReadError, match="non-finite normals"):
        read_scan(write(tmp_path / "dnn.ply", _ply_at(rec, "<", 3)))


@pytest.mark.parametrize("n", [37 * 27, 37 * 27 + 1, 36, 1])
def test_chunk_boundaries(tmp_path, monkeypatch, n):
    """Exact multiples of the chunk, one record over, less than one chunk, one record;
    float32 and float64 records, one and two threads, blocks of one and two chunks."""
    from recon_core.io import ply_vertex

    monkeypatch.setattr(ply_vertex, "CHUNK_RECORDS", 37)
    monkeypatch.setattr(ply_vertex, "THREAD_MIN_RECORDS", 0)
    rec32 = _mixed_records(n, "<")
    rec64 = _double_records(n, "<", 0)
    for threads, block in ((1, 37), (2, 37), (2, 74)):
        monkeypatch.setattr(ply_vertex, "CONVERT_THREADS", threads)
        monkeypatch.setattr(ply_vertex, "BLOCK_RECORDS", block)
        for rec in (rec32, rec64):
            (v,) = read_scan(write(tmp_path / "b.ply", _ply_of(rec, "<")))
            want = np.stack([rec[c].astype(np.float64) for c in "xyz"], axis=1)
            assert v.points.tobytes() == want.tobytes(), (threads, block, rec.dtype)


def test_wide_records_get_fewer_per_chunk():
    from recon_core.io import ply_vertex

    assert ply_vertex._chunk_records(24) == ply_vertex.CHUNK_RECORDS
    assert ply_vertex._chunk_records(12) == ply_vertex.CHUNK_RECORDS
    assert ply_vertex._chunk_records(48) == ply_vertex.CHUNK_RECORDS // 2
    assert ply_vertex._chunk_records(10**9) == 1


def test_blocks_hand_out_every_chunk_once():
    """Threads pulling blocks from one _Blocks see every chunk start exactly once."""
    import threading

    from recon_core.io.ply_vertex import _Blocks

    starts = range(0, 10_007, 7)
    blocks = _Blocks(starts, 3)
    seen: list[list[int]] = [[] for _ in range(4)]

    def pull(k):
        for s in blocks.chunks():
            seen[k].append(s)

    workers = [threading.Thread(target=pull, args=(k,)) for k in range(4)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert sorted(s for part in seen for s in part) == list(starts)
    for part in seen:  # each thread's chunks come in whole blocks of 3 (the last: 2)
        for i in range(0, len(part), 3):
            assert np.all(np.diff(part[i : i + 3]) == 7)
