"""PLY scans: ASCII and binary (little / big endian), with Stanford range grids.

Binary vertex blocks are cast chunk by chunk from the memory-mapped file straight
into the final float64 arrays (:mod:`.ply_vertex`). ASCII vertex blocks go through
``numpy.fromstring``.

Stanford range scans (``element range_grid`` of ``num_rows * num_cols`` lists, one
per scanner pixel, row by row; an empty list is a pixel without return) give each
vertex its ``row = cell // num_cols`` and ``col = cell % num_cols``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..types import View
from ._common import assemble_view, fail
from .ply_header import PlyElement, PlyFormatError, PlyHeader, parse_header, walk_binary_element
from .ply_vertex import convert_vertices
from .tokens import orbit

NORMAL_NAMES = (("nx", "ny", "nz"), ("normal_x", "normal_y", "normal_z"))
INTENSITY_NAMES = ("intensity", "scalar_intensity")


def read_ply(buf: memoryview, path: Path, name: str, factor: float, meta: dict) -> View:
    """Read a PLY byte buffer into a View (points scaled by ``factor`` to millimetres)."""
    try:
        header = parse_header(buf)
        return _read(buf, header, path, name, factor, meta)
    except PlyFormatError as exc:
        raise fail(path, str(exc)) from None


def vertex_layout(header: PlyHeader) -> tuple[PlyElement, dict]:
    """The vertex element and which of its properties are points / normals / ... ."""
    vertex = header.element("vertex")
    if vertex is None:
        raise PlyFormatError("no 'vertex' element (unsupported PLY content)")
    names = [p.name for p in vertex.props]
    if not all(c in names for c in "xyz"):
        raise PlyFormatError("the vertex element has no x/y/z properties (unsupported)")
    if not vertex.is_fixed:
        raise PlyFormatError("list properties in the vertex element are unsupported")
    roles: dict = {"points": ("x", "y", "z")}
    for trio in NORMAL_NAMES:
        if all(t in names for t in trio):
            roles["normals"] = trio
            break
    for nm in INTENSITY_NAMES:
        if nm in names:
            roles["intensity"] = nm
            break
    if "row" in names and "col" in names:
        roles["row"], roles["col"] = "row", "col"
    used = {n for v in roles.values() for n in ((v,) if isinstance(v, str) else v)}
    roles["extra"] = tuple(n for n in names if n not in used)
    return vertex, roles


def _read(
    buf: memoryview, header: PlyHeader, path: Path, name: str, factor: float, meta: dict
) -> View:
    vertex, roles = vertex_layout(header)
    if vertex.count == 0:
        raise fail(path, "the vertex element declares zero points")
    meta.update(
        encoding=header.encoding,
        elements={e.name: e.count for e in header.elements},
        comments=list(header.comments),
        obj_info=dict(header.obj_info),
    )
    u8 = np.frombuffer(buf, dtype=np.uint8)
    if header.encoding == "ascii":
        cols, grid = _read_ascii(u8, header, vertex, roles)
    else:
        cols, grid = _read_binary(u8, header, vertex, roles, factor)
        factor = 1.0  # applied inside the cast
    del u8
    known_finite = cols.pop("_finite", False)
    points = cols["points"]
    if factor != 1.0:
        points = points * factor
    row, col = cols.get("row"), cols.get("col")
    if grid is not None:
        row, col = _grid_rows_cols(grid, header, vertex.count)
        meta["range_grid"] = {
            "num_rows": int(header.obj_info["num_rows"]),
            "num_cols": int(header.obj_info["num_cols"]),
        }
    return assemble_view(
        path,
        name,
        points,
        normals=cols.get("normals"),
        intensity=cols.get("intensity"),
        row=row,
        col=col,
        meta=meta,
        extra=cols.get("extra") or None,
        known_finite=known_finite,
    )


# --------------------------------------------------------------------------- binary


def _read_binary(u8: np.ndarray, header: PlyHeader, vertex: PlyElement, roles: dict, factor: float):
    offset = header.data_offset
    grid_cells = None
    vertex_offset = -1
    for elem in header.elements:
        if elem is vertex:
            vertex_offset = offset
            offset += vertex.count * vertex.record_dtype().itemsize
            if offset > u8.size:
                raise PlyFormatError(
                    f"truncated: the header promises {vertex.count} vertices "
                    f"({offset - header.data_offset} bytes), the file has {u8.size - header.data_offset}"
                )
            continue
        end, starts = walk_binary_element(u8, offset, elem)
        if elem.name == "range_grid" and starts is not None:
            grid_cells = _binary_grid(u8, elem, starts)
        offset = end
    if offset > u8.size:
        raise PlyFormatError(
            f"truncated: the header promises {offset} bytes, the file has {u8.size}"
        )
    if offset < u8.size:
        raise PlyFormatError(
            f"{u8.size - offset} bytes after the last declared element: the header's counts are wrong"
        )
    return convert_vertices(u8, vertex, roles, vertex_offset, factor), grid_cells


def _binary_grid(u8: np.ndarray, elem: PlyElement, starts: np.ndarray) -> np.ndarray:
    """(cells,) vertex index of each range-grid cell (-1 for an empty cell)."""
    (lp,) = [p for p in elem.props if p.is_list]
    before = 0
    for p in elem.props:
        if p is lp:
            break
        before += p.dtype.itemsize
    assert lp.count_dtype is not None
    cpos = starts + before
    counts = _gather(u8, cpos, lp.count_dtype)
    items = _gather(u8, cpos + lp.count_dtype.itemsize, lp.dtype, where=counts > 0)
    return np.where(counts > 0, items, -1)


def _gather(
    u8: np.ndarray, pos: np.ndarray, dtype: np.dtype, where: np.ndarray | None = None
) -> np.ndarray:
    """Values of ``dtype`` at byte positions ``pos`` (unaligned), as int64."""
    size = dtype.itemsize
    safe = np.minimum(pos, u8.size - size)
    raw = u8[safe[:, None] + np.arange(size)]
    vals = raw.copy().view(dtype).reshape(-1).astype(np.int64)
    if where is not None:
        vals = np.where(where, vals, 0)
    return vals


# --------------------------------------------------------------------------- ascii


def _line_bounds(u8: np.ndarray, start: int) -> np.ndarray:
    """Byte offsets (relative to ``start``) just after each newline of the body."""
    return np.flatnonzero(u8[start:] == 10) + 1


def _parse_numbers(text: bytes, dtype, what: str) -> np.ndarray:
    if not text.strip():
        return np.zeros(0, dtype=dtype)
    try:
        return np.fromstring(text, dtype=dtype, sep=" ")
    except ValueError:
        raise PlyFormatError(f"{what}: non-numeric or malformed values") from None


def _read_ascii(u8: np.ndarray, header: PlyHeader, vertex: PlyElement, roles: dict):
    start = header.data_offset
    ends = _line_bounds(u8, start)
    body_len = u8.size - start
    if body_len and (ends.size == 0 or ends[-1] != body_len):
        ends = np.append(ends, body_len)  # a last line without a newline
    line = 0
    out: dict = {}
    grid = None

    def span(first: int, count: int) -> bytes:
        a = 0 if first == 0 else int(ends[first - 1])
        b = int(ends[first + count - 1]) if count else a
        return bytes(u8[start + a : start + b])

    for elem in header.elements:
        if line + elem.count > ends.size:
            raise PlyFormatError(
                f"truncated: element {elem.name!r} needs {elem.count} lines, "
                f"{max(ends.size - line, 0)} remain"
            )
        if elem is vertex:
            nprop = len(vertex.props)
            vals = _parse_numbers(span(line, elem.count), np.float64, "vertex block")
            if vals.size != elem.count * nprop:
                raise PlyFormatError(
                    f"vertex block: expected {elem.count} x {nprop} = {elem.count * nprop} values, "
                    f"found {vals.size} (the header's counts are wrong or lines are malformed)"
                )
            out = _ascii_columns(vals.reshape(elem.count, nprop), vertex, roles)
        elif elem.name == "range_grid":
            grid = _ascii_grid(span(line, elem.count), elem)
        line += elem.count
    if line < ends.size:
        rest = bytes(u8[start + int(ends[line - 1]) if line else start :])
        if rest.strip():
            raise PlyFormatError(
                f"{ends.size - line} lines after the last declared element: the header's counts are wrong"
            )
    return out, grid


def _ascii_columns(block: np.ndarray, vertex: PlyElement, roles: dict) -> dict:
    names = [p.name for p in vertex.props]
    ix = [names.index(c) for c in roles["points"]]
    out: dict = {"points": np.ascontiguousarray(block[:, ix])}  # fancy indexing gives F order
    if "normals" in roles:
        out["normals"] = np.ascontiguousarray(block[:, [names.index(c) for c in roles["normals"]]])
    if "intensity" in roles:
        out["intensity"] = block[:, names.index(roles["intensity"])].copy()
    for key in ("row", "col"):
        if key in roles:
            out[key] = block[:, names.index(roles[key])].astype(np.int32)
    out["extra"] = {e: block[:, names.index(e)].copy() for e in roles["extra"]}
    return out


def _ascii_grid(text: bytes, elem: PlyElement) -> np.ndarray:
    """(cells,) vertex index per range-grid cell from ``<n> [i ...]`` lines (-1: empty)."""
    if len(elem.props) != 1 or not elem.props[0].is_list:
        raise PlyFormatError("range_grid must have exactly one list property")
    toks = _parse_numbers(text, np.int64, "range_grid")
    total = toks.size
    if total == 0 and elem.count:
        raise PlyFormatError("range_grid: no values")

    def step(lo: int, hi: int) -> np.ndarray:
        c = toks[lo:hi]
        return np.arange(lo, hi, dtype=np.int64) + 1 + np.where(c < 0, total, c)

    starts, end = orbit(step, 0, total)
    if starts.size != elem.count or end != total:
        raise PlyFormatError(
            f"range_grid: the header declares {elem.count} cells, the lists give {starts.size}"
        )
    counts = toks[starts]
    first = toks[np.minimum(starts + 1, total - 1)]
    return np.where(counts > 0, first, -1)


# --------------------------------------------------------------------------- range grid


def _grid_rows_cols(cells: np.ndarray, header: PlyHeader, n_vertices: int):
    """row/col per vertex from the grid; every vertex must sit in exactly one cell."""
    try:
        n_rows = int(header.obj_info["num_rows"])
        n_cols = int(header.obj_info["num_cols"])
    except (KeyError, ValueError):
        raise PlyFormatError("range_grid without integer obj_info num_rows / num_cols") from None
    if n_rows * n_cols != cells.size:
        raise PlyFormatError(
            f"range_grid has {cells.size} cells, obj_info says {n_rows} x {n_cols} = {n_rows * n_cols}"
        )
    filled = np.flatnonzero(cells >= 0)
    vids = cells[filled]
    if vids.size and (vids.max() >= n_vertices):
        raise PlyFormatError(f"range_grid refers to vertex {int(vids.max())} of {n_vertices}")
    if vids.size != n_vertices or np.bincount(vids, minlength=n_vertices).max(initial=0) != 1:
        raise PlyFormatError(
            f"range_grid lists {vids.size} cells for {n_vertices} vertices: "
            "each vertex must appear in exactly one cell"
        )
    row = np.empty(n_vertices, dtype=np.int32)
    col = np.empty(n_vertices, dtype=np.int32)
    row[vids] = filled // n_cols
    col[vids] = filled % n_cols
    return row, col
