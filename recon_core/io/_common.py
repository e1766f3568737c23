"""Pieces shared by the readers: units, byte sources, finite filtering, View assembly.

Nothing here imports a third-party reader; laspy and pye57 are imported inside
their own modules' functions so that ``import recon_core.io`` stays light (the API
process calls :func:`recon_core.io.probe_scan` and must not pull in Open3D).
"""

from __future__ import annotations

import gzip
import mmap
import os
import zlib
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..errors import ParameterError, ScanReadError
from ..types import View

#: Millimetres per unit. DESIGN §5: millimetres inside the core.
UNIT_TO_MM: dict[str, float] = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4, "ft": 304.8}

#: Formats whose specification fixes metres (E57) or whose files are conventionally
#: metric (LAS/LAZ, unless the header declares its linear unit); everything else is
#: millimetres unless ``unit=`` says otherwise.
DEFAULT_UNIT: dict[str, str] = {"e57": "m", "las": "m", "laz": "m"}

#: Largest gzip payload we decompress into memory (a guard against gzip bombs).
MAX_GZIP_BYTES = 8 << 30


def unit_factor(unit: str | None, fmt: str) -> tuple[float, str, str]:
    """(millimetres per file unit, unit name, where the unit came from)."""
    if unit is None:
        name = DEFAULT_UNIT.get(fmt, "mm")
        return UNIT_TO_MM[name], name, "default"
    if unit not in UNIT_TO_MM:
        raise ParameterError(f"unit must be one of {sorted(UNIT_TO_MM)} or None, got {unit!r}")
    return UNIT_TO_MM[unit], unit, "override"


def fail(path: str | os.PathLike, reason: str) -> ScanReadError:
    """The one error every reader raises: ``"<path>: <reason>"``."""
    return ScanReadError(str(path), reason)


def first_line(message: object) -> str:
    """The first line of a third-party message (libE57 appends multi-line debug dumps)."""
    text = str(message).strip()
    return text.splitlines()[0] if text else type(message).__name__


def check_file(path: Path) -> int:
    """Raise ScanReadError for a missing, non-regular or empty file; return its size."""
    try:
        st = path.stat()
    except FileNotFoundError:
        raise fail(path, "file not found") from None
    except OSError as exc:
        raise fail(path, f"cannot stat file: {exc.strerror or exc}") from None
    if not path.is_file():
        raise fail(path, "not a regular file")
    if st.st_size == 0:
        raise fail(path, "file is empty (0 bytes)")
    return int(st.st_size)


def read_head(path: Path, n: int = 4096) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read(n)
    except OSError as exc:
        raise fail(path, f"cannot open file: {exc.strerror or exc}") from None


def is_gzip(head: bytes) -> bool:
    return head[:2] == b"\x1f\x8b"


def gunzip(path: Path) -> bytes:
    """The whole decompressed payload of a ``.gz`` file (bounded by MAX_GZIP_BYTES)."""
    try:
        with gzip.open(path, "rb") as f:
            data = f.read(MAX_GZIP_BYTES + 1)
    except (OSError, EOFError, zlib.error) as exc:
        raise fail(path, f"corrupt gzip stream: {exc}") from None
    if len(data) > MAX_GZIP_BYTES:
        raise fail(path, f"gzip payload larger than {MAX_GZIP_BYTES} bytes")
    if not data:
        raise fail(path, "gzip payload is empty (0 bytes)")
    return data


@contextmanager
def byte_source(path: Path) -> Iterator[memoryview]:
    """The file's bytes as a read-only memory map (gzip payloads are read by ``gunzip``).

    Mapping avoids the copy that ``read()`` makes into a fresh buffer: the binary
    readers cast straight from the page cache into their float64 outputs. Arrays
    built on this buffer must be copied before the context exits.
    """
    try:
        f = open(path, "rb")
    except OSError as exc:
        raise fail(path, f"cannot open file: {exc.strerror or exc}") from None
    with f:
        try:
            mm = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
        except (OSError, ValueError) as exc:
            raise fail(path, f"cannot map file: {exc}") from None
    view = memoryview(mm)
    try:
        yield view
    finally:
        try:
            view.release()
            mm.close()
        except BufferError:
            # An array still exports the map (a traceback in flight can keep a reader's
            # frame alive); the garbage collector closes the map with that array.
            pass


def finite_rows(points: np.ndarray) -> np.ndarray | None:
    """Boolean mask of rows with all coordinates finite, or None if all are finite.

    The fast path is one reduction (a sum is finite only if every term is finite);
    only files that do have non-finite values pay for the per-row mask.
    """
    if points.dtype.kind in "iu":
        return None
    with np.errstate(over="ignore", invalid="ignore"):
        total = np.add.reduce(points, axis=None)
    if np.isfinite(total):
        return None
    return np.isfinite(points).all(axis=1)


def assemble_view(
    path: Path,
    name: str,
    points: np.ndarray,
    *,
    normals: np.ndarray | None = None,
    intensity: np.ndarray | None = None,
    row: np.ndarray | None = None,
    col: np.ndarray | None = None,
    T_world_view_hint: np.ndarray | None = None,
    meta: dict | None = None,
    extra: dict[str, np.ndarray] | None = None,
    known_finite: bool = False,
) -> View:
    """Drop non-finite points (keeping row/col of the rest) and build the View.

    ``points`` must already be (N, 3) float64 millimetres. ``extra`` holds further
    per-point arrays (PLY scalar properties, ...) filtered with the same mask and
    stored in ``meta["scalars"]``. Zero points, or no finite point, is an error.
    ``known_finite`` skips the checks when the reader already made them on the
    contiguous record block (points and normals; cheaper than on strided views).
    """
    meta = dict(meta or {})
    n = int(points.shape[0])
    if n == 0:
        raise fail(path, "the file holds zero points")
    keep = None if known_finite else finite_rows(points)
    dropped = 0
    if keep is not None:
        kept = int(np.count_nonzero(keep))
        if kept == 0:
            raise fail(path, f"none of the {n} points has finite coordinates (all NaN/inf)")
        dropped = n - kept

    def take(a: np.ndarray | None) -> np.ndarray | None:
        return None if a is None or keep is None else a[keep]

    if keep is not None:
        points = points[keep]
        normals, intensity = take(normals), take(intensity)
        row, col = take(row), take(col)
        if extra:
            extra = {k: v[keep] for k, v in extra.items()}
    if normals is not None and not known_finite and finite_rows(normals) is not None:
        bad = int(np.count_nonzero(~np.isfinite(normals).all(axis=1)))
        raise fail(path, f"{bad} points with finite coordinates have non-finite normals")
    if intensity is not None and intensity.dtype.kind == "f" and not np.isfinite(intensity).all():
        raise fail(path, "intensity values are not finite")
    meta["n_dropped_nonfinite"] = dropped
    if extra:
        meta["scalars"] = extra
    return View(
        name=name,
        points=points,
        normals=normals,
        intensity=intensity,
        row=None if row is None else row.astype(np.int32, copy=False),
        col=None if col is None else col.astype(np.int32, copy=False),
        T_world_view_hint=T_world_view_hint,
        source=str(path),
        meta=meta,
    )
