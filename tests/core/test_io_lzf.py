"""LZF decompression against a byte-at-a-time reference decoder."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from recon_core.io.lzf import LZFError, lzf_decompress
from recon_core.io.tokens import orbit
from tests.core.test_io_support import lzf_compress_ref, lzf_decompress_ref


def _payloads():
    rng = np.random.default_rng(11)
    yield "random", bytes(rng.integers(0, 256, 20000, dtype=np.uint8))
    yield "zeros (overlapping offset-1 copies)", b"\x00" * 50000
    yield "period 3", b"abc" * 7000
    yield "small alphabet", bytes(rng.integers(0, 3, 30000, dtype=np.uint8))
    floats = rng.normal(size=4000).astype(np.float32)
    floats[::7] = np.nan
    yield "float32 with NaN runs", floats.tobytes() + np.full(3000, np.nan, np.float32).tobytes()
    yield "one byte", b"x"


@pytest.mark.parametrize("label,data", list(_payloads()), ids=[p[0] for p in _payloads()])
def test_lzf_matches_reference(label, data):
    comp = lzf_compress_ref(data)
    assert lzf_decompress_ref(comp) == data  # the encoder is sound
    out = lzf_decompress(comp, len(data))
    assert out.dtype == np.uint8
    assert out.tobytes() == data


def test_lzf_long_stream_crosses_windows(monkeypatch):
    import recon_core.io.lzf as lzf

    monkeypatch.setattr(lzf, "WINDOW", 4096)  # force many windows and cross-window refs
    rng = np.random.default_rng(5)
    data = bytes(rng.integers(0, 5, 60000, dtype=np.uint8))
    assert lzf.lzf_decompress(lzf_compress_ref(data), len(data)).tobytes() == data


def test_lzf_real_pcd_block(shared_data):
    raw = (shared_data / "pcd_samples" / "milk_color.pcd").read_bytes()
    at = raw.index(b"DATA binary_compressed\n") + len(b"DATA binary_compressed\n")
    csize, usize = struct.unpack("<II", raw[at : at + 8])
    comp = raw[at + 8 : at + 8 + csize]
    assert lzf_decompress(comp, usize).tobytes() == lzf_decompress_ref(comp)


@pytest.mark.parametrize("cut", [1, 2, 5, 100])
def test_lzf_truncated_stream_raises(cut):
    data = b"hello world, hello world, hello hello" * 50
    comp = lzf_compress_ref(data)
    with pytest.raises(LZFError):
        lzf_decompress(comp[:-cut], len(data))


def test_lzf_wrong_length_and_bad_reference_raise():
    comp = lzf_compress_ref(b"abcabcabcabc" * 10)
    with pytest.raises(LZFError, match="decodes to"):
        lzf_decompress(comp, 5)
    with pytest.raises(LZFError, match="before the start"):
        lzf_decompress(bytes([0xE0, 0x00, 0x05]), 9)  # a reference with nothing before it
    with pytest.raises(LZFError):
        lzf_decompress(b"", 10)


def test_orbit_walks_variable_records():
    rng = np.random.default_rng(2)
    sizes = rng.integers(1, 40, 100000)
    starts_true = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    total = int(sizes.sum())
    size_at = np.ones(total, dtype=np.int64)  # garbage between record starts
    size_at[starts_true] = sizes
    size_at[starts_true + 0] = sizes

    def step(lo, hi):
        return np.arange(lo, hi) + size_at[lo:hi]

    starts, end = orbit(step, 0, total, block=4096)
    assert end == total
    np.testing.assert_array_equal(starts, starts_true)
    starts, _ = orbit(step, 0, total, max_records=777, block=1000)
    np.testing.assert_array_equal(starts, starts_true[:777])
