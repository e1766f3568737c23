"""Text point clouds: XYZ, PTS, CSV, TXT, ASC.

Rules (applied in this order; anything else is a ScanReadError naming the line):

1. Leading blank lines and lines starting with ``#`` are comments.
2. PTS count line: if the first remaining line is a single integer, it is the point
   count (Leica PTS) and the number of data rows must equal it.
3. Header line: if the next line has any non-numeric token it names the columns
   (a leading ``//`` is stripped: CloudCompare writes ``//X,Y,Z,...``). Recognised
   names, case-insensitive: ``x y z``, ``nx ny nz`` / ``normal_x ...``,
   ``intensity`` / ``i`` / ``scalar_intensity`` / ``reflectance``; ``r g b`` /
   ``red green blue`` and any other column are ignored (listed in
   ``meta["ignored_columns"]``). x, y and z must be present.
4. Delimiter: comma or semicolon if the first data line has one, else whitespace.
5. Without a header, columns follow ``x y z [intensity] [r g b] [nx ny nz]`` by
   count: 3 xyz; 4 +intensity; 6 +rgb or +normals; 7 +intensity+rgb or
   +intensity+normals; 9 +rgb+normals; 10 +intensity+rgb+normals. For 6 and 7 the
   last three columns are normals if every row has unit length (|n| within 1e-2),
   colours if every value is an integer in 0..255, otherwise the file is rejected as
   ambiguous (add a header line).
6. Every data row must have the same number of values; blank lines are skipped.

Parsing is vectorised: ``numpy.fromstring`` over the whole data block; the row
structure is checked from the positions of tokens and newlines.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..types import View
from ._common import assemble_view, fail

_NUM = re.compile(rb"^[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?|nan|inf|infinity)$", re.I)
ALIASES = {
    "x": "x",
    "y": "y",
    "z": "z",
    "nx": "nx",
    "ny": "ny",
    "nz": "nz",
    "normal_x": "nx",
    "normal_y": "ny",
    "normal_z": "nz",
    "intensity": "intensity",
    "i": "intensity",
    "scalar_intensity": "intensity",
    "reflectance": "intensity",
}
LAYOUTS = {
    3: ("x y z",),
    4: ("x y z intensity",),
    6: ("x y z nx ny nz", "x y z r g b"),
    7: ("x y z intensity nx ny nz", "x y z intensity r g b"),
    9: ("x y z r g b nx ny nz",),
    10: ("x y z intensity r g b nx ny nz",),
}


def _is_number(tok: bytes) -> bool:
    return bool(_NUM.match(tok))


def read_text(buf: memoryview, path: Path, name: str, factor: float, meta: dict) -> View:
    data = bytes(buf)
    if b"\x00" in data[:65536]:
        raise fail(path, "not a text point cloud (binary content)")
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    lines_seen = 0
    pos = 0
    declared = None
    header: list[str] | None = None

    def next_line(p: int) -> tuple[bytes, int]:
        nl = data.find(b"\n", p)
        end = len(data) if nl < 0 else nl + 1
        return data[p:end], end

    # 1-3: comments, count line, header line
    while pos < len(data):
        line, end = next_line(pos)
        s = line.strip()
        if not s or s.startswith(b"#"):
            pos, lines_seen = end, lines_seen + 1
            continue
        toks = s.replace(b",", b" ").replace(b";", b" ").split()
        if declared is None and header is None and len(toks) == 1 and toks[0].isdigit():
            declared = int(toks[0])
            pos, lines_seen = end, lines_seen + 1
            continue
        if header is None and not all(_is_number(t) for t in toks):
            if s.startswith(b"//"):
                s = s[2:]
            try:
                header = [
                    t.lower() for t in s.decode("utf-8").replace(",", " ").replace(";", " ").split()
                ]
            except UnicodeDecodeError:
                raise fail(
                    path, f"line {lines_seen + 1}: not a text point cloud (undecodable header)"
                ) from None
            pos, lines_seen = end, lines_seen + 1
            continue
        break
    body = data[pos:]
    if not body.strip():
        raise fail(
            path,
            "the file holds zero points"
            + (f" (the count line says {declared})" if declared else ""),
        )
    first, _ = next_line(pos)
    delim = b"," if b"," in first else (b";" if b";" in first else None)
    if delim is not None:
        body = body.replace(delim, b" ")
    ncol, rows = _row_structure(body, lines_seen, path)
    try:
        vals = np.fromstring(body, dtype=np.float64, sep=" ")
    except ValueError:
        raise fail(path, f"line {_first_bad_line(body, lines_seen)}: non-numeric value") from None
    if vals.size != ncol * rows:
        raise fail(path, f"expected {rows} rows x {ncol} values, parsed {vals.size}")
    table = vals.reshape(rows, ncol)
    if declared is not None and declared != rows:
        raise fail(path, f"the count line declares {declared} points, the file has {rows} rows")
    names = _column_names(header, table, path)
    ignored = [n for n in names if n not in ("x", "y", "z", "nx", "ny", "nz", "intensity")]
    idx = {n: i for i, n in enumerate(names)}
    points = np.ascontiguousarray(
        table[:, [idx["x"], idx["y"], idx["z"]]]
    )  # fancy indexing: F order
    if factor != 1.0:
        points *= factor
    normals = (
        np.ascontiguousarray(table[:, [idx["nx"], idx["ny"], idx["nz"]]])
        if all(k in idx for k in ("nx", "ny", "nz"))
        else None
    )
    intensity = table[:, idx["intensity"]].copy() if "intensity" in idx else None
    meta.update(
        columns=names,
        ignored_columns=ignored,
        delimiter=(delim or b" ").decode(),
        declared_count=declared,
    )
    return assemble_view(path, name, points, normals=normals, intensity=intensity, meta=meta)


def _row_structure(body: bytes, line_offset: int, path: Path) -> tuple[int, int]:
    """(values per row, rows): every non-blank line must have the same token count."""
    u8 = np.frombuffer(body, dtype=np.uint8)
    space = (u8 == 32) | (u8 == 9) | (u8 == 13) | (u8 == 10) | (u8 == 11) | (u8 == 12)
    tok_start = np.flatnonzero(~space & np.concatenate(([True], space[:-1])))
    newlines = np.flatnonzero(u8 == 10)
    line_of_tok = np.searchsorted(newlines, tok_start)
    per_line = np.bincount(line_of_tok, minlength=newlines.size + 1)
    nonblank = np.flatnonzero(per_line)
    if nonblank.size == 0:
        raise fail(path, "the file holds zero points")
    counts = per_line[nonblank]
    ncol = int(counts[0])
    bad = np.flatnonzero(counts != ncol)
    if bad.size:
        ln = int(nonblank[bad[0]]) + line_offset + 1
        raise fail(path, f"line {ln}: {int(counts[bad[0]])} values, the first data row has {ncol}")
    if ncol < 3:
        raise fail(path, f"rows have {ncol} values, at least x y z are needed")
    return ncol, int(nonblank.size)


def _first_bad_line(body: bytes, line_offset: int) -> int:
    for i, line in enumerate(body.split(b"\n")):
        if any(not _is_number(t) for t in line.split()):
            return i + line_offset + 1
    return line_offset + 1


def _column_names(header: list[str] | None, table: np.ndarray, path: Path) -> list[str]:
    ncol = table.shape[1]
    if header is not None:
        if len(header) != ncol:
            raise fail(path, f"the header names {len(header)} columns, the rows have {ncol}")
        names = [ALIASES.get(h, h) for h in header]
        if not all(c in names for c in ("x", "y", "z")):
            raise fail(path, f"the header {header} has no x, y, z columns")
        return names
    if ncol not in LAYOUTS:
        raise fail(path, f"{ncol} columns without a header line: add one naming the columns")
    options = LAYOUTS[ncol]
    if len(options) == 1:
        return options[0].split()
    last = table[:, -3:]
    with np.errstate(invalid="ignore"):
        unit = np.abs(np.linalg.norm(last, axis=1) - 1.0) <= 1e-2
        colour = (last == np.round(last)) & (last >= 0) & (last <= 255)
    if unit.all():
        return options[0].split()
    if colour.all():
        return options[1].split()
    raise fail(
        path,
        f"{ncol} columns without a header: the last three are neither unit normals nor 0-255 colours",
    )
