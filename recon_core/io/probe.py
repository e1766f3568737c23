"""``probe_scan``: validate a scan's header (and that the file is long enough)
without reading its points. The API calls it before queueing a job, so this module
imports only numpy and the standard library at import time (laspy / pye57 are
imported inside the LAS and E57 branches, which need them to read a header).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._common import DEFAULT_UNIT, check_file, fail, first_line, gunzip, is_gzip, read_head
from .detect import detect_format
from .ply_header import PlyFormatError, parse_header

#: bytes read to count lines of a text file per step
_CHUNK = 1 << 24


@dataclass(frozen=True)
class ScanInfo:
    """What a scan file declares.

    Attributes:
        format: "ply" | "pcd" | "text" | "las" | "laz" | "e57".
        n_points: declared points over all scans (before dropping NaN / invalid ones);
            for text files without a PTS count line, the number of data lines.
        n_scans: number of scans (Views) the file gives.
        has_normals: per-point normals present.
        structured: scan-line order present (range grid, row/col, organised PCD,
            E57 rowIndex/columnIndex).
        unit_default: the unit read_scan assumes without ``unit=`` ("mm" or "m";
            a LAS header may still declare feet, see :mod:`recon_core.io.las`).
        scan_points: declared points per scan.
        encoding: format detail ("binary_little_endian", "binary_compressed", ...).
    """

    format: str
    n_points: int
    n_scans: int
    has_normals: bool
    structured: bool
    unit_default: str
    scan_points: tuple[int, ...] = ()
    encoding: str = ""


def probe_scan(path: str | os.PathLike) -> ScanInfo:
    """Check the header of a scan file; raise ScanReadError as ``read_scan`` would."""
    p = Path(path)
    size = check_file(p)
    head = read_head(p, 1 << 16)
    gz = is_gzip(head)
    if gz:
        payload = gunzip(p)
        head, size = payload[: 1 << 20], len(payload)
    fmt = detect_format(p, head[:4096], gz_inner=gz)
    if fmt == "ply":
        return _probe_ply(p, head if gz else read_head(p, 1 << 20), size)
    if fmt == "pcd":
        return _probe_pcd(p, head, size)
    if fmt == "las":
        return _probe_las(p, size)
    if fmt == "e57":
        return _probe_e57(p)
    return _probe_text(p, payload if gz else None)


def _probe_ply(p: Path, head: bytes, size: int) -> ScanInfo:
    from .ply import vertex_layout

    try:
        h = parse_header(head)
        vertex, roles = vertex_layout(h)
    except PlyFormatError as exc:
        raise fail(p, str(exc)) from None
    if vertex.count == 0:
        raise fail(p, "the vertex element declares zero points")
    body = size - h.data_offset
    if h.encoding == "ascii":
        need = sum(e.count * max(len(e.props), 1) * 2 for e in h.elements)  # "v " per value
    else:
        need = 0
        for e in h.elements:
            if e.is_fixed:
                need += e.count * e.record_dtype().itemsize
            else:
                # at least the count of each list (an empty list) and every scalar
                need += e.count * sum(
                    (q.count_dtype or q.dtype).itemsize if q.is_list else q.dtype.itemsize
                    for q in e.props
                )
    if body < need:
        raise fail(
            p, f"truncated: the header promises at least {need} bytes of data, the file has {body}"
        )
    structured = h.element("range_grid") is not None or "row" in roles
    return ScanInfo(
        "ply", vertex.count, 1, "normals" in roles, structured, "mm", (vertex.count,), h.encoding
    )


def _probe_pcd(p: Path, head: bytes, size: int) -> ScanInfo:
    from .pcd import NORMALS, PcdFormatError, parse_pcd_header

    try:
        h = parse_pcd_header(head)
    except PcdFormatError as exc:
        raise fail(p, str(exc)) from None
    if h.points == 0:
        raise fail(p, "the header declares zero points")
    body = size - h.data_offset
    rec = h.record_dtype().itemsize
    if h.data == "binary" and body != h.points * rec:
        raise fail(p, f"{h.points} points need {h.points * rec} bytes of data, the file has {body}")
    if h.data == "binary_compressed":
        if body < 8:
            raise fail(p, "truncated: no compressed-size words after DATA")
        csize, usize = (
            int(v) for v in np.frombuffer(head, dtype="<u4", count=2, offset=h.data_offset)
        )
        if usize != h.points * rec or csize > body - 8:
            raise fail(
                p,
                f"compressed block sizes ({csize}, {usize}) do not fit {h.points} points / the file",
            )
    if h.data == "ascii" and body < h.points * sum(h.counts) * 2:
        raise fail(p, f"truncated: {h.points} ASCII points cannot fit in {body} bytes")
    return ScanInfo(
        "pcd",
        h.points,
        1,
        all(c in h.fields for c in NORMALS),
        h.height > 1,
        "mm",
        (h.points,),
        h.data,
    )


def _probe_las(p: Path, size: int) -> ScanInfo:
    import laspy
    import laspy.errors

    from .las import LASPY_ERRORS, check_las_header

    check_las_header(p)
    try:
        with laspy.open(str(p)) as r:
            h = r.header
            n = int(h.point_count)
            compressed = bool(h.are_points_compressed)
            need = int(h.offset_to_point_data) + (0 if compressed else n * int(h.point_format.size))
    except (laspy.errors.LaspyException, *LASPY_ERRORS) as exc:
        raise fail(p, f"laspy cannot read the header: {first_line(exc)}") from None
    if n == 0:
        raise fail(p, "the file holds zero points")
    if size < need:
        raise fail(p, f"truncated: {n} points need {need} bytes, the file has {size}")
    fmt = "laz" if compressed else "las"
    return ScanInfo(fmt, n, 1, False, False, DEFAULT_UNIT[fmt], (n,), str(h.version))


def _probe_e57(p: Path) -> ScanInfo:
    from .e57 import NORMALS, open_e57, scan_fields

    e57, libe57 = open_e57(p)
    try:
        data3d = e57.data3d
        counts, normals, structured = [], [], []
        size = p.stat().st_size
        for k in range(len(data3d)):
            scan = data3d[k]
            if not scan.isDefined("points"):
                raise fail(p, f"scan {k} has no points node")
            names, info = scan_fields(scan, libe57)
            n = int(scan["points"].childCount())
            bits = sum(b for _, _, _, b in info.values())
            if n == 0:
                raise fail(p, f"scan {k} holds zero points")
            if bits and n * bits > size * 8:
                raise fail(p, f"scan {k} declares {n} points, more than the {size}-byte file holds")
            counts.append(n)
            normals.append(all(f in names for f in NORMALS))
            structured.append("rowIndex" in names and "columnIndex" in names)
    except (libe57.E57Exception, RuntimeError, ValueError, IndexError, TypeError) as exc:
        raise fail(p, f"libE57: {first_line(exc)}") from None
    finally:
        e57.close()
    if not counts:
        raise fail(p, "the file has no 3D scans (empty /data3D)")
    return ScanInfo(
        "e57", sum(counts), len(counts), all(normals), all(structured), "m", tuple(counts)
    )


def _probe_text(p: Path, payload: bytes | None) -> ScanInfo:
    """Counts non-blank lines (streamed) and checks the first rows parse."""
    from .text import _is_number

    first = payload[: 1 << 16] if payload is not None else read_head(p, 1 << 16)
    if b"\x00" in first:
        raise fail(p, "not a text point cloud (binary content)")
    lines = [
        ln.strip()
        for ln in first.split(b"\n")[:-1]
        if ln.strip() and not ln.strip().startswith(b"#")
    ]
    if not lines and first.strip():
        lines = [first.strip()]
    declared = None
    if lines and lines[0].isdigit():
        declared = int(lines[0])
        lines = lines[1:]
    header = bool(lines) and not all(
        _is_number(t) for t in lines[0].replace(b",", b" ").replace(b";", b" ").split()
    )
    data = lines[1:] if header else lines
    if not data:
        raise fail(p, "the file holds zero points")
    width = {len(ln.replace(b",", b" ").replace(b";", b" ").split()) for ln in data[:100]}
    if len(width) != 1 or min(width) < 3:
        raise fail(p, "the first rows do not have a consistent count of >= 3 values")
    for ln in data[:100]:
        if not all(_is_number(t) for t in ln.replace(b",", b" ").replace(b";", b" ").split()):
            raise fail(p, f"non-numeric value in row {ln[:60]!r}")
    if declared is not None:
        n = declared
    else:
        n = _count_lines(p, payload) - (1 if header else 0) - _leading_comments(first)
    names = lines[0].decode("utf-8", "replace").lower() if header else ""
    normals = header and ("nx" in names or "normal_x" in names)
    return ScanInfo("text", n, 1, bool(normals), False, "mm", (n,), "")


def _leading_comments(first: bytes) -> int:
    k = 0
    for ln in first.split(b"\n"):
        s = ln.strip()
        if s and not s.startswith(b"#"):
            break
        k += 1
    return k


def _count_lines(p: Path, payload: bytes | None) -> int:
    """Non-blank-terminated line count, streamed in 16 MiB chunks."""
    if payload is not None:
        data = payload
        return data.count(b"\n") + (0 if data.endswith(b"\n") else 1) - data.count(b"\n\n")
    n = 0
    last = b"\n"
    with open(p, "rb") as f:
        while chunk := f.read(_CHUNK):
            n += chunk.count(b"\n")
            last = chunk[-1:]
    return n + (0 if last == b"\n" else 1)
