"""Triangle-mesh helpers of the simulator: reading OBJ / STL test objects, validation.

:func:`load_mesh` reads the third-party hull and propeller meshes in ``shared/data``
(Wavefront OBJ with polygons, ASCII and binary STL, optionally gzipped) into
``(V, 3) float64`` millimetres and ``(F, 3) int64`` triangles. It is a small reader
for test objects, not a scan reader (those are in :mod:`recon_core.io`).
"""

from __future__ import annotations

import gzip
import re
from pathlib import Path

import numpy as np

from ..errors import ParameterError, ScanReadError

#: millimetres per unit
UNIT_MM = {"m": 1000.0, "cm": 10.0, "mm": 1.0, "in": 25.4, "ft": 304.8}


def check_mesh(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Validate a triangle mesh; return it as contiguous float64 / int64 arrays."""
    V = np.ascontiguousarray(vertices, dtype=np.float64)
    if V.ndim != 2 or V.shape[1] != 3 or V.shape[0] < 3:
        raise ParameterError(f"vertices must be (V >= 3, 3), got shape {np.shape(vertices)}")
    if not np.isfinite(V).all():
        raise ParameterError("vertices contain NaN or infinite coordinates")
    T = np.asarray(triangles)
    if T.ndim != 2 or T.shape[1] != 3 or T.shape[0] < 1:
        raise ParameterError(f"triangles must be (F >= 1, 3), got shape {np.shape(triangles)}")
    if not np.issubdtype(T.dtype, np.integer):
        raise ParameterError(f"triangles must be integer indices, got dtype {T.dtype}")
    T = np.ascontiguousarray(T, dtype=np.int64)
    if T.min() < 0 or T.max() >= V.shape[0]:
        raise ParameterError(
            f"triangle indices out of range [0, {V.shape[0]}): min {T.min()}, max {T.max()}"
        )
    return V, T


def triangle_normals(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(F, 3) unit normals (right-hand rule, zero for degenerate faces) and (F,) areas."""
    p0, p1, p2 = (vertices[triangles[:, i]] for i in range(3))
    n = np.cross(p1 - p0, p2 - p0)
    norm = np.linalg.norm(n, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.where(norm[:, None] > 0, n / norm[:, None], 0.0)
    return unit, 0.5 * norm


def drop_degenerate(
    vertices: np.ndarray, triangles: np.ndarray, rel_area: float = 1e-12
) -> np.ndarray:
    """Triangles whose area exceeds ``rel_area * bbox_diagonal**2`` (others removed)."""
    _, area = triangle_normals(vertices, triangles)
    diag = float(np.linalg.norm(np.ptp(vertices, axis=0)))
    return triangles[area > rel_area * diag * diag]


def compact(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Remove vertices no triangle uses; triangles re-indexed, order kept."""
    used = np.zeros(vertices.shape[0], dtype=bool)
    used[triangles.ravel()] = True
    new_index = np.cumsum(used) - 1
    return vertices[used], new_index[triangles].astype(np.int64)


def _read_text_or_bytes(path: Path) -> bytes:
    try:
        if path.suffix.lower() == ".gz":
            with gzip.open(path, "rb") as fh:
                return fh.read()
        return path.read_bytes()
    except FileNotFoundError as exc:
        raise ScanReadError(str(path), "file not found") from exc
    except (OSError, EOFError) as exc:
        raise ScanReadError(str(path), f"cannot read: {exc}") from exc


def _parse_obj(path: Path, data: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Wavefront OBJ: ``v`` lines and ``f`` polygons (``i``, ``i/t``, ``i/t/n``, ``i//n``,
    negative = relative indices), fan-triangulated; groups, objects, materials,
    texture coordinates and normals are ignored."""
    text = data.decode("utf-8", errors="replace")
    lines = text.splitlines()
    v_rows: list[list[str]] = []
    faces: list[list[str]] = []
    v_before: list[int] = []  # vertices defined before each face (for relative indices)
    for line in lines:  # text parsing: one pass over the lines
        key = line[:2]
        if key in ("v ", "v\t"):
            v_rows.append(line.split()[1:4])
        elif key in ("f ", "f\t"):
            faces.append([tok.split("/", 1)[0] for tok in line.split()[1:]])
            v_before.append(len(v_rows))
    if not v_rows:
        raise ScanReadError(str(path), "OBJ has no 'v' vertex lines")
    if not faces:
        raise ScanReadError(str(path), "OBJ has no 'f' face lines")
    try:
        V = np.array(v_rows, dtype=np.float64)
    except ValueError as exc:
        raise ScanReadError(str(path), f"malformed vertex line: {exc}") from exc
    if V.ndim != 2 or V.shape[1] != 3:
        raise ScanReadError(str(path), "a vertex line has fewer than 3 coordinates")
    counts = np.fromiter((len(f) for f in faces), dtype=np.int64, count=len(faces))
    if counts.min() < 3:
        raise ScanReadError(str(path), f"a face has {counts.min()} vertices (need >= 3)")
    try:
        flat = np.array([int(t) for f in faces for t in f], dtype=np.int64)
    except ValueError as exc:
        raise ScanReadError(str(path), f"malformed face index: {exc}") from exc
    if (flat == 0).any():
        raise ScanReadError(str(path), "face index 0 (OBJ indices start at 1)")
    before = np.repeat(np.asarray(v_before, dtype=np.int64), counts)
    flat = np.where(flat > 0, flat - 1, before + flat)  # 1-based, or relative (negative)
    if (flat < 0).any() or (flat >= V.shape[0]).any():
        raise ScanReadError(str(path), f"face index out of range (the file has {V.shape[0]} vertices)")
    # Fan triangulation (v0, v_k, v_k+1) of every polygon, vectorised by offsets.
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    n_tri = counts - 2
    face_of_tri = np.repeat(np.arange(len(faces)), n_tri)
    k = np.arange(int(n_tri.sum())) - np.repeat(np.cumsum(n_tri) - n_tri, n_tri)
    s = starts[face_of_tri]
    T = np.stack([flat[s], flat[s + 1 + k], flat[s + 2 + k]], 1)
    return V, T


_FLOAT = rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_VERTEX_RE = re.compile(rb"vertex\s+(" + _FLOAT + rb")\s+(" + _FLOAT + rb")\s+(" + _FLOAT + rb")")


def _parse_stl(path: Path, data: bytes) -> tuple[np.ndarray, np.ndarray]:
    """ASCII or binary STL; identical corner coordinates are merged into shared vertices."""
    is_binary = False
    if len(data) >= 84:
        n = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
        is_binary = len(data) == 84 + 50 * n
    if is_binary:
        rec = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
        arr = np.frombuffer(data, dtype=rec, count=n, offset=84)
        corners = arr["v"].reshape(-1, 3).astype(np.float64)
    else:
        if not data.lstrip()[:5].lower() == b"solid":
            raise ScanReadError(str(path), "neither a binary STL (size mismatch) nor ASCII ('solid')")
        found = _VERTEX_RE.findall(data)
        corners = np.array(found, dtype=np.float64).reshape(-1, 3) if found else np.zeros((0, 3))
        if corners.shape[0] % 3:
            raise ScanReadError(str(path), f"{corners.shape[0]} vertex lines, not a multiple of 3")
    if corners.shape[0] == 0:
        raise ScanReadError(str(path), "STL has no triangles")
    V, inverse = np.unique(corners, axis=0, return_inverse=True)
    T = inverse.reshape(-1, 3).astype(np.int64)
    return V, T


def load_mesh(path: str | Path, unit: str = "m") -> tuple[np.ndarray, np.ndarray]:
    """Read an OBJ or STL (ASCII or binary; ``.gz`` allowed) into millimetres.

    Args:
        path: ``*.obj``, ``*.stl``, optionally with ``.gz``.
        unit: the file's length unit, one of ``m`` (default: the hull and propeller
            meshes in ``shared/data`` are in metres), ``cm``, ``mm``, ``in``, ``ft``.

    Returns:
        vertices (V, 3) float64 mm, triangles (F, 3) int64 (polygons fan-triangulated,
        degenerate triangles kept as in the file).

    Raises:
        ScanReadError: missing / unreadable / malformed file, unknown extension.
        ParameterError: unknown unit.
    """
    if unit not in UNIT_MM:
        raise ParameterError(f"unknown unit {unit!r}; expected one of {sorted(UNIT_MM)}")
    path = Path(path)
    suffixes = [s.lower() for s in path.suffixes]
    ext = suffixes[-2] if suffixes and suffixes[-1] == ".gz" and len(suffixes) >= 2 else (
        suffixes[-1] if suffixes else ""
    )
    if ext not in (".obj", ".stl"):
        raise ScanReadError(str(path), f"unsupported mesh extension {ext or '(none)'!r}; use .obj or .stl")
    data = _read_text_or_bytes(path)
    V, T = _parse_obj(path, data) if ext == ".obj" else _parse_stl(path, data)
    if not np.isfinite(V).all():
        raise ScanReadError(str(path), "non-finite vertex coordinates")
    return V * UNIT_MM[unit], T
