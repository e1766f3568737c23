"""Per-point deviation as a binary PLY scalar field (CloudCompare, MeshLab, Open3D open it).

Written with numpy (a structured array and one ``tofile``): x, y, z and the
deviation as ``property double``, little-endian, atomically (temporary file, then
rename) so a failed write never leaves half a file.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import ExportError, ParameterError

_FIELDS = ("x", "y", "z", "deviation")
_DTYPE = np.dtype([(name, "<f8") for name in _FIELDS])


def write_deviation_ply(path: str | os.PathLike, points: np.ndarray, deviation: np.ndarray) -> None:
    """Write ``points`` (N, 3) mm with ``deviation`` (N,) mm to a binary PLY at ``path``."""
    pts = np.asarray(points, dtype=np.float64)
    dev = np.asarray(deviation, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ParameterError(f"points must be (N, 3), got {pts.shape}")
    if dev.shape != (pts.shape[0],):
        raise ParameterError(f"deviation must be ({pts.shape[0]},), got {dev.shape}")
    rec = np.empty(len(pts), dtype=_DTYPE)
    rec["x"], rec["y"], rec["z"] = pts[:, 0], pts[:, 1], pts[:, 2]
    rec["deviation"] = dev
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        "comment hullscan signed deviation, millimetres\n"
        f"element vertex {len(pts)}\n"
        "property double x\nproperty double y\nproperty double z\n"
        "property double deviation\nend_header\n"
    ).encode("ascii")
    target = Path(path)
    tmp = target.with_name(f".{target.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            fh.write(header)
            rec.tofile(fh)
        os.replace(tmp, target)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise ExportError(f"{target}: cannot write PLY ({exc})") from exc


def read_deviation_ply(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read back a file of :func:`write_deviation_ply`: (points (N, 3), deviation (N,))."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise ExportError(f"{p}: cannot read ({exc})") from exc
    end = raw.find(b"end_header\n")
    if not raw.startswith(b"ply\n") or end < 0:
        raise ExportError(f"{p}: not a PLY file")
    lines = raw[:end].decode("ascii", "replace").splitlines()
    n = next((int(ln.split()[2]) for ln in lines if ln.startswith("element vertex")), -1)
    props = [ln.split()[2] for ln in lines if ln.startswith("property double")]
    if "format binary_little_endian 1.0" not in lines or props != list(_FIELDS) or n < 0:
        raise ExportError(f"{p}: not a deviation PLY (x, y, z, deviation as doubles)")
    body = raw[end + len(b"end_header\n") :]
    if len(body) != n * _DTYPE.itemsize:
        raise ExportError(f"{p}: {len(body)} data bytes, expected {n * _DTYPE.itemsize}")
    rec = np.frombuffer(body, dtype=_DTYPE)
    return np.stack([rec["x"], rec["y"], rec["z"]], axis=1), rec["deviation"].copy()
