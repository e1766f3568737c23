"""Writers: per-point PLY (CloudCompare-compatible scalar fields) and multi-scan E57.

``write_ply`` writes ``x y z`` as double (millimetres, no precision lost on
shipyard-size coordinates), normals ``nx ny nz`` as double, colours
``red green blue`` as uchar, each scalar as ``property double <name>`` (CloudCompare
shows them as scalar fields), and ``row`` / ``col`` as int. Binary little endian by
default (one ``tofile`` of a structured array); ASCII through ``numpy.savetxt``.

``write_views_e57`` writes one ``/data3D`` scan per View, in metres as E57 defines,
with double-precision Cartesian fields (pye57's own writer stores float32), the
pose (quaternion w, x, y, z + translation), ``rowIndex`` / ``columnIndex``,
intensity and ``nor:normalX/Y/Z`` normals (CloudCompare's extension) when present.
"""

from __future__ import annotations

import os
import uuid
from pathlib import Path

import numpy as np

from ..errors import ExportError, ParameterError
from ..types import View

NOR_URI = "http://www.libe57.org/E57_NOR_surface_normals.txt"


def _as(name: str, a, n: int | None, width: int | None, dtype) -> np.ndarray:
    arr = np.asarray(a)
    if width is None:
        if arr.ndim != 1 or (n is not None and arr.shape[0] != n):
            raise ParameterError(f"{name} must have shape ({n},), got {arr.shape}")
    elif arr.ndim != 2 or arr.shape[1] != width or (n is not None and arr.shape[0] != n):
        raise ParameterError(
            f"{name} must have shape ({n if n is not None else 'N'}, {width}), got {arr.shape}"
        )
    if arr.dtype.kind not in "biuf":
        raise ParameterError(f"{name} must be numeric, got dtype {arr.dtype}")
    return arr.astype(dtype, copy=False)


def write_ply(
    path: str | os.PathLike,
    points: np.ndarray,
    normals: np.ndarray | None = None,
    colors: np.ndarray | None = None,
    scalars: dict[str, np.ndarray] | None = None,
    row: np.ndarray | None = None,
    col: np.ndarray | None = None,
    binary: bool = True,
) -> None:
    """Write a per-point PLY.

    Args:
        points: (N, 3) float64 millimetres.
        normals: (N, 3) or None.
        colors: (N, 3) uint8-range values or None.
        scalars: name -> (N,) values, written as ``property double <name>``.
        row, col: (N,) integer scan-line indices or None (both or neither).
        binary: binary_little_endian (default) or ascii.

    Raises:
        ParameterError: bad shapes, names or values; ExportError: the file cannot be written.
    """
    pts = _as("points", points, None, 3, np.float64)
    n = pts.shape[0]
    if n == 0:
        raise ParameterError("points is empty: a PLY scan needs at least one point")
    fields: list[tuple[str, str, np.ndarray]] = [
        (c, "double", pts[:, j]) for j, c in enumerate("xyz")
    ]
    if normals is not None:
        nrm = _as("normals", normals, n, 3, np.float64)
        fields += [(c, "double", nrm[:, j]) for j, c in enumerate(("nx", "ny", "nz"))]
    if colors is not None:
        rgb = np.asarray(colors)
        _as("colors", rgb, n, 3, np.float64)
        if rgb.size and (rgb.min() < 0 or rgb.max() > 255):
            raise ParameterError("colors must be in 0..255")
        rgb = rgb.astype(np.uint8)
        fields += [(c, "uchar", rgb[:, j]) for j, c in enumerate(("red", "green", "blue"))]
    if (row is None) != (col is None):
        raise ParameterError("row and col go together: give both or neither")
    if row is not None:
        fields += [
            ("row", "int", _as("row", row, n, None, np.int32)),
            ("col", "int", _as("col", col, n, None, np.int32)),
        ]
    taken = {f[0] for f in fields}
    for key, values in (scalars or {}).items():
        if not key.isidentifier() or key in taken:
            raise ParameterError(
                f"scalar name {key!r} must be an identifier and not clash with {sorted(taken)}"
            )
        fields.append((key, "double", _as(f"scalars[{key!r}]", values, n, None, np.float64)))
        taken.add(key)
    ply_to_np = {"double": "<f8", "uchar": "u1", "int": "<i4"}
    header = [
        "ply",
        f"format {'binary_little_endian' if binary else 'ascii'} 1.0",
        "comment written by hullscan recon_core.io (millimetres)",
        f"element vertex {n}",
    ]
    header += [f"property {t} {nm}" for nm, t, _ in fields]
    header.append("end_header")
    head = ("\n".join(header) + "\n").encode("ascii")
    try:
        with open(path, "wb") as f:
            f.write(head)
            if binary:
                rec = np.empty(n, dtype=[(nm, ply_to_np[t]) for nm, t, _ in fields])
                for nm, _, v in fields:
                    rec[nm] = v
                rec.tofile(f)
            else:
                fmt = ["%.17g" if t == "double" else "%d" for _, t, _ in fields]
                table = np.column_stack([v.astype(np.float64) for _, _, v in fields])
                np.savetxt(f, table, fmt=fmt, delimiter=" ")
    except OSError as exc:
        raise ExportError(f"{path}: cannot write PLY: {exc.strerror or exc}") from None


def matrix_quaternion(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method)."""
    t = np.trace(R)
    if t > 0:
        s = 2.0 * np.sqrt(1.0 + t)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    qa = np.array(q)
    if qa[0] < 0:
        qa = -qa
    return qa / np.linalg.norm(qa)


def write_views_e57(
    path: str | os.PathLike, views: list[View], poses: list[np.ndarray] | None = None
) -> None:
    """Write Views as one E57 file: scan k = views[k] in its own frame, in metres.

    Args:
        views: the scans; points in millimetres in each view's frame.
        poses: (4, 4) ``T_world_view`` per view (translation in mm); default each
            view's ``T_world_view_hint`` (identity when None).

    Raises:
        ParameterError: bad input (no views, mismatched poses, non-rigid pose, NaN);
        ExportError: libE57 failed to write.
    """
    from .e57_write import write_e57

    if not views:
        raise ParameterError("write_views_e57 needs at least one view")
    if poses is not None and len(poses) != len(views):
        raise ParameterError(f"{len(poses)} poses for {len(views)} views")
    mats = []
    for k, v in enumerate(views):
        T = poses[k] if poses is not None else v.T_world_view_hint
        T = np.eye(4) if T is None else np.asarray(T, dtype=np.float64)
        if T.shape != (4, 4) or not np.isfinite(T).all():
            raise ParameterError(f"pose {k} must be a finite (4, 4) matrix")
        R = T[:3, :3]
        if not np.allclose(R.T @ R, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
            raise ParameterError(f"pose {k} is not a rigid motion (R^T R != I or det < 0)")
        if len(v) == 0 or not np.isfinite(v.points).all():
            raise ParameterError(f"view {k} ({v.name}) must have finite points")
        mats.append(T)
    try:
        write_e57(Path(path), views, mats, str(uuid.uuid4()))
    except OSError as exc:
        raise ExportError(f"{path}: cannot write E57: {exc}") from None
