"""PCD (Point Cloud Library) scans, v0.5 and v0.7: ascii, binary, binary_compressed.

Header (PCL ``pcd_io``): ``VERSION``, ``FIELDS``, ``SIZE``, ``TYPE`` (F float, U / I
unsigned / signed integer), ``COUNT``, ``WIDTH``, ``HEIGHT``, ``VIEWPOINT`` (v0.7),
``POINTS``, ``DATA``. ``binary`` stores packed records point after point;
``binary_compressed`` stores ``uint32 compressed size, uint32 raw size`` and an LZF
stream whose payload is field by field (all x, then all y, ...). An organised cloud
(``HEIGHT > 1``) gives ``row = i // WIDTH``, ``col = i % WIDTH``; NaN points ("no
return") are dropped and the others keep their row/col. The VIEWPOINT goes to
``meta["viewpoint"]`` (tx ty tz qw qx qy qz), not to the pose hint: PCL stores the
sensor's acquisition pose there, not a registration.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..types import View
from ._common import assemble_view, fail
from .lzf import LZFError, lzf_decompress

KEYS = (
    "VERSION",
    "FIELDS",
    "SIZE",
    "TYPE",
    "COUNT",
    "WIDTH",
    "HEIGHT",
    "VIEWPOINT",
    "POINTS",
    "DATA",
)
TYPES = {
    ("F", 4): "f4",
    ("F", 8): "f8",
    ("U", 1): "u1",
    ("U", 2): "u2",
    ("U", 4): "u4",
    ("U", 8): "u8",
    ("I", 1): "i1",
    ("I", 2): "i2",
    ("I", 4): "i4",
    ("I", 8): "i8",
}
NORMALS = ("normal_x", "normal_y", "normal_z")
MAX_HEADER = 1 << 16


class PcdFormatError(ValueError):
    pass


@dataclass(frozen=True)
class PcdHeader:
    version: str
    fields: tuple[str, ...]
    dtypes: tuple[np.dtype, ...]
    counts: tuple[int, ...]
    width: int
    height: int
    points: int
    data: str
    viewpoint: tuple[float, ...]
    data_offset: int

    def record_dtype(self) -> np.dtype:
        parts = []
        for i, (f, t, c) in enumerate(zip(self.fields, self.dtypes, self.counts, strict=True)):
            key = f if f != "_" and f not in self.fields[:i] else f"_pad{i}"
            parts.append((key, t) if c == 1 else (key, t, (c,)))
        return np.dtype(parts)


def parse_pcd_header(buf: bytes | memoryview) -> PcdHeader:
    head = bytes(buf[:MAX_HEADER])
    values: dict[str, list[str]] = {}
    pos = 0
    data_offset = -1
    while pos < len(head):
        nl = head.find(b"\n", pos)
        if nl < 0:
            break
        raw = head[pos:nl]
        pos = nl + 1
        try:
            line = raw.decode("ascii").strip()
        except UnicodeDecodeError:
            raise PcdFormatError("the header is not ASCII text") from None
        if not line or line.startswith("#"):
            continue
        words = line.split()
        key = words[0].upper()
        if key not in KEYS:
            raise PcdFormatError(f"unknown header line {line[:40]!r}")
        values[key] = words[1:]
        if key == "DATA":
            data_offset = pos
            break
    if data_offset < 0:
        raise PcdFormatError("no DATA line in the header")
    for req in ("FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "DATA"):
        if req not in values:
            raise PcdFormatError(f"the header has no {req} line")
    fields = tuple(values["FIELDS"])
    n = len(fields)
    counts_s = values.get("COUNT", ["1"] * n)
    if not (len(values["SIZE"]) == len(values["TYPE"]) == len(counts_s) == n):
        raise PcdFormatError("FIELDS, SIZE, TYPE and COUNT have different lengths")
    try:
        sizes = [int(s) for s in values["SIZE"]]
        counts = tuple(int(c) for c in counts_s)
        width, height = int(values["WIDTH"][0]), int(values["HEIGHT"][0])
        points = int(values["POINTS"][0]) if "POINTS" in values else width * height
        viewpoint = tuple(
            float(v) for v in values.get("VIEWPOINT", ["0", "0", "0", "1", "0", "0", "0"])
        )
    except (ValueError, IndexError):
        raise PcdFormatError("a numeric header value is malformed") from None
    dtypes = []
    for f, t, s in zip(fields, values["TYPE"], sizes, strict=True):
        tkey = (t.upper(), s)
        if tkey not in TYPES:
            raise PcdFormatError(f"field {f!r}: unsupported TYPE {t} with SIZE {s}")
        dtypes.append(np.dtype("<" + TYPES[tkey]))
    if min(counts, default=1) < 1 or width < 0 or height < 0 or points < 0:
        raise PcdFormatError("negative or zero COUNT / WIDTH / HEIGHT / POINTS")
    if width * height != points:
        raise PcdFormatError(f"WIDTH x HEIGHT = {width * height} but POINTS = {points}")
    data = values["DATA"][0].lower() if values["DATA"] else ""
    if data not in ("ascii", "binary", "binary_compressed"):
        raise PcdFormatError(f"unsupported DATA encoding {data!r}")
    if not all(c in fields for c in "xyz"):
        raise PcdFormatError("no x/y/z fields (unsupported)")
    version = values.get("VERSION", ["?"])[0]
    return PcdHeader(
        version, fields, tuple(dtypes), counts, width, height, points, data, viewpoint, data_offset
    )


def read_pcd(buf: memoryview, path: Path, name: str, factor: float, meta: dict) -> View:
    try:
        h = parse_pcd_header(buf)
        rec = _records(buf, h)
    except (PcdFormatError, LZFError) as exc:
        raise fail(path, str(exc)) from None
    if h.points == 0:
        raise fail(path, "the header declares zero points")
    points = np.empty((h.points, 3))
    for j, c in enumerate("xyz"):
        np.multiply(rec[c], factor, out=points[:, j], casting="unsafe")
    normals = None
    if all(c in h.fields for c in NORMALS):
        normals = np.empty((h.points, 3))
        for j, c in enumerate(NORMALS):
            normals[:, j] = rec[c]
    intensity = rec["intensity"].astype(np.float64) if "intensity" in h.fields else None
    row = col = None
    if h.height > 1:
        i = np.arange(h.points)
        row, col = i // h.width, i % h.width
    meta.update(
        version=h.version,
        encoding=h.data,
        width=h.width,
        height=h.height,
        viewpoint=h.viewpoint,
        fields=list(h.fields),
    )
    return assemble_view(
        path, name, points, normals=normals, intensity=intensity, row=row, col=col, meta=meta
    )


def _records(buf: memoryview, h: PcdHeader) -> dict[str, np.ndarray]:
    """Per-field arrays (copies, native byte order) for the fields we use."""
    rec = h.record_dtype()
    want = [f for f in ("x", "y", "z", *NORMALS, "intensity") if f in h.fields]
    total = len(buf)
    start = h.data_offset
    if h.data == "binary":
        need = h.points * rec.itemsize
        have = total - start
        if have < need:
            raise PcdFormatError(
                f"truncated: {h.points} points need {need} bytes of data, the file has {have}"
            )
        if have > need:
            raise PcdFormatError(
                f"{have - need} bytes after the declared {h.points} points: POINTS is wrong"
            )
        arr = np.ndarray((h.points,), dtype=rec, buffer=buf, offset=start)
        return {f: _scalar(arr[f], f) for f in want}
    if h.data == "binary_compressed":
        if total - start < 8:
            raise PcdFormatError("truncated: no compressed-size words after DATA")
        csize, usize = (int(v) for v in np.frombuffer(buf, dtype="<u4", count=2, offset=start))
        if usize != h.points * rec.itemsize:
            raise PcdFormatError(
                f"the compressed block holds {usize} bytes, {h.points} points need {h.points * rec.itemsize}"
            )
        if csize > total - start - 8:
            raise PcdFormatError(
                f"truncated: the compressed block has {total - start - 8} of {csize} bytes"
            )
        raw = lzf_decompress(
            np.frombuffer(buf, dtype=np.uint8, count=csize, offset=start + 8), usize
        )
        out = {}
        off = 0
        for f, t, c in zip(h.fields, h.dtypes, h.counts, strict=True):
            if f in want:
                col = raw[off : off + h.points * t.itemsize * c].view(t).reshape(h.points, c)
                out[f] = _scalar(col[:, 0], f)
            off += h.points * t.itemsize * c
        return out
    text = bytes(buf[start:])
    ncol = sum(h.counts)
    if not text.strip():
        raise PcdFormatError(f"no ASCII data: the header declares {h.points} points")
    try:
        vals = np.fromstring(text, dtype=np.float64, sep=" ")
    except ValueError:
        raise PcdFormatError("ASCII data: non-numeric or malformed values") from None
    if vals.size != h.points * ncol:
        raise PcdFormatError(
            f"ASCII data has {vals.size} values, {h.points} points x {ncol} columns need {h.points * ncol}"
        )
    table = vals.reshape(h.points, ncol)
    first = np.cumsum((0,) + h.counts[:-1])
    return {f: table[:, first[h.fields.index(f)]].copy() for f in want}


def _scalar(a: np.ndarray, name: str) -> np.ndarray:
    if a.ndim != 1:
        raise PcdFormatError(f"field {name!r} must have COUNT 1")
    return a.astype(a.dtype.newbyteorder("="), copy=True)
