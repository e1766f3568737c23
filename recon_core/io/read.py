"""``read_scan``: one entry point for every scan format."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from ..types import View
from ._common import byte_source, check_file, fail, gunzip, is_gzip, read_head, unit_factor
from .detect import detect_format


def read_scan(
    path: str | os.PathLike,
    unit: str | None = None,
    name: str | None = None,
    *,
    max_points: int | None = None,
    oversize: str = "error",
) -> list[View]:
    """Read a scan file into Views (one per scan), points in millimetres, float64.

    Args:
        path: a PLY, PCD, XYZ/PTS/CSV/TXT, LAS/LAZ/COPC or E57 file (PLY, PCD and
            text may be gzip-compressed).
        unit: the file's length unit ("mm", "cm", "m", "in", "ft"), overriding the
            format default (metres for E57 and LAS/LAZ, millimetres otherwise) and
            any unit a LAS header declares.
        name: the View name (default: the file name); a multi-scan E57 gives
            ``"<name>#<index>"``.
        max_points: cap per view (None: no cap); see :func:`cap_points`.
        oversize: "error" (ScanReadError when a view exceeds the cap, checked from
            the header before the points are read) or "subsample" (keep every k-th
            point in file order, deterministic, so scan lines stay ordered).

    Returns:
        list of :class:`recon_core.types.View`; ``meta`` holds "format", "unit",
        "unit_source" and format-specific header data.

    Raises:
        ScanReadError: missing / empty / truncated / malformed / unsupported files.
        ParameterError: an unknown ``unit`` or ``oversize``.
    """
    p = Path(path)
    if oversize not in ("error", "subsample"):
        raise ParameterError(f"oversize must be 'error' or 'subsample', got {oversize!r}")
    if max_points is not None and max_points < 1:
        raise ParameterError(f"max_points must be positive, got {max_points}")
    if unit is not None:
        unit_factor(unit, "")  # validate early
    check_file(p)
    head = read_head(p)
    base = name if name is not None else p.name
    if max_points is not None and oversize == "error":
        from .probe import probe_scan

        info = probe_scan(p)
        over = [k for k, c in enumerate(info.scan_points) if c > max_points]
        if over:
            raise fail(
                p,
                f"scan {over[0]} has {info.scan_points[over[0]]} points, more than max_points={max_points}",
            )
    if is_gzip(head):
        payload = gunzip(p)
        fmt = detect_format(p, payload[:4096], gz_inner=True)
        views = _read_buffer(fmt, memoryview(payload), p, base, unit, gz=True)
    else:
        fmt = detect_format(p, head)
        if fmt == "las":
            from .las import read_las

            views = [read_las(p, base, unit)]
        elif fmt == "e57":
            from .e57 import read_e57

            views = read_e57(p, base, unit)
        else:
            with byte_source(p) as buf:
                views = _read_buffer(fmt, buf, p, base, unit, gz=False)
    if max_points is not None:
        views = [cap_points(v, max_points, oversize) for v in views]
    return views


def _read_buffer(
    fmt: str, buf: memoryview, p: Path, base: str, unit: str | None, gz: bool
) -> list[View]:
    factor, unit_name, source = unit_factor(unit, fmt)
    meta = {"format": fmt, "unit": unit_name, "unit_source": source, "gzip": gz}
    if fmt == "ply":
        from .ply import read_ply

        return [read_ply(buf, p, base, factor, meta)]
    if fmt == "pcd":
        from .pcd import read_pcd

        return [read_pcd(buf, p, base, factor, meta)]
    from .text import read_text

    return [read_text(buf, p, base, factor, meta)]


def cap_points(view: View, max_points: int, oversize: str = "error") -> View:
    """Enforce a per-view point cap: raise, or keep every k-th point (k = ceil(N / cap)).

    The stride subsample is deterministic and keeps file (scan-line) order; it is
    recorded in ``meta["subsample_stride"]``.
    """
    n = len(view)
    if n <= max_points:
        return view
    if oversize == "error":
        raise fail(view.source or view.name, f"{n} points, more than max_points={max_points}")
    stride = -(-n // max_points)
    sub = view.subset(np.arange(0, n, stride))
    meta = dict(sub.meta, subsample_stride=stride, n_points_file=n)
    return View(
        name=sub.name,
        points=sub.points,
        normals=sub.normals,
        intensity=sub.intensity,
        row=sub.row,
        col=sub.col,
        T_world_view_hint=sub.T_world_view_hint,
        source=sub.source,
        meta=meta,
    )
