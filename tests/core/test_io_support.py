"""Test helpers for the io tests (reference LZF codec, CRC-32C, E57 page repair),
with tests of the helpers themselves against published check values."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

# ----------------------------------------------------------------------------- LZF reference


def lzf_decompress_ref(src: bytes) -> bytes:
    """Byte-at-a-time LZF decoder, straight from liblzf's lzf_d.c (the reference)."""
    out = bytearray()
    i = 0
    while i < len(src):
        c = src[i]
        i += 1
        if c < 32:
            out += src[i : i + c + 1]
            i += c + 1
        else:
            length = c >> 5
            if length == 7:
                length += src[i]
                i += 1
            ref = len(out) - ((c & 31) << 8) - src[i] - 1
            i += 1
            for k in range(length + 2):
                out.append(out[ref + k])
    return bytes(out)


def lzf_compress_ref(data: bytes) -> bytes:
    """A small greedy LZF encoder (hash of 3 bytes, offsets <= 8192, lengths <= 264)."""
    out = bytearray()
    lit = bytearray()
    table: dict[bytes, int] = {}
    i, n = 0, len(data)

    def flush() -> None:
        while lit:
            chunk = lit[:32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
            del lit[:32]

    while i < n:
        key = data[i : i + 3]
        ref = table.get(key, -1) if len(key) == 3 else -1
        table[key] = i
        if ref >= 0 and 0 < i - ref <= 8192:
            length = 0
            while i + length < n and length < 264 and data[ref + length] == data[i + length]:
                length += 1
            if length >= 3:
                flush()
                off = i - ref - 1
                ln = length - 2
                if ln < 7:
                    out.append((ln << 5) | (off >> 8))
                else:
                    out.append((7 << 5) | (off >> 8))
                    out.append(ln - 7)
                out.append(off & 0xFF)
                i += length
                continue
        lit.append(data[i])
        i += 1
    flush()
    return bytes(out)


# ----------------------------------------------------------------------------- CRC-32C / E57

_POLY = 0x82F63B78
_TABLE = []
for _i in range(256):
    _c = _i
    for _ in range(8):
        _c = (_c >> 1) ^ _POLY if _c & 1 else _c >> 1
    _TABLE.append(_c)


def crc32c(data: bytes) -> int:
    c = 0xFFFFFFFF
    for x in data:
        c = _TABLE[(c ^ x) & 0xFF] ^ (c >> 8)
    return c ^ 0xFFFFFFFF


def e57_logical(data: bytes) -> bytearray:
    """The logical byte stream of an E57 file (1024-byte pages minus their 4-byte CRC)."""
    return bytearray(b"".join(data[p : p + 1020] for p in range(0, len(data) - 1023, 1024)))


def e57_physical(logical: bytes) -> bytes:
    """Pages with freshly computed (big-endian) CRC-32C checksums."""
    out = bytearray()
    for p in range(0, len(logical), 1020):
        page = logical[p : p + 1020]
        out += page + struct.pack(">I", crc32c(page))
    return bytes(out)


def e57_xml(data: bytes) -> tuple[int, int]:
    """(logical offset, length) of the XML section."""
    phys, length = struct.unpack("<QQ", data[24:40])
    return phys - (phys // 1024) * 4, length


# ----------------------------------------------------------------------------- misc


def ply_bytes(header_lines: list[str], body: bytes) -> bytes:
    return ("\n".join(["ply", *header_lines, "end_header"]) + "\n").encode() + body


def write(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


# ----------------------------------------------------------------------------- helper tests


def test_crc32c_check_value():
    # the standard CRC-32C check value (RFC 3720 / iSCSI)
    assert crc32c(b"123456789") == 0xE3069283


def test_e57_page_repair_is_identity_on_a_valid_file(shared_data):
    f = shared_data / "e57_samples" / "pye57" / "testWithNormals.e57"
    data = f.read_bytes()
    assert e57_physical(e57_logical(data)) == data


def test_lzf_reference_codec_round_trip():
    rng = np.random.default_rng(3)
    data = bytes(rng.integers(0, 4, 5000, dtype=np.uint8)) + b"\x00" * 3000 + bytes(range(256)) * 3
    assert lzf_decompress_ref(lzf_compress_ref(data)) == data
