"""E57 (ASTM E2807) scans through pye57's libE57Format bindings.

Every ``/data3D`` child is one View, in its own frame; its ``pose`` (rotation
quaternion w, x, y, z and translation, metres) becomes ``T_world_view_hint`` with
the translation in millimetres, so ``transform_points(T_world_view_hint, points)``
gives file-world coordinates. A scan without a pose has the identity pose (the
standard's rule) and ``meta["pose_in_file"] = False``. The scanner stands at the
origin of each scan's own frame: ``meta["scanner_position_mm"] = [0, 0, 0]`` (what
registration and filtering orient normals towards).

We read the compressed vector ourselves with ``libe57.SourceDestBuffer`` (pye57's
``read_scan_raw`` refuses extension fields and buffers row indices as uint16):
cartesianX/Y/Z, else sphericalRange/Azimuth/Elevation (x = r cos e cos a,
y = r cos e sin a, z = r sin e), intensity, rowIndex/columnIndex and CloudCompare's
``nor:normalX/Y/Z`` normals, all converted and scaled by libE57 into float64 /
int64. Points whose ``cartesianInvalidState`` (or ``sphericalInvalidState``) is not
0 are dropped; row/col of the others are kept.

Robustness (tested on the libE57Format invalid samples and ~500 generated corrupt
files: truncations, bit flips with and without repaired page CRCs, edited XML
counts / offsets / bounds): libE57 raised an ``E57Exception`` for each of them and
never crashed or hung the interpreter, so the read runs in process. A record count
larger than the file could hold is refused before any buffer is allocated.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..types import View
from ._common import assemble_view, fail, first_line, unit_factor

CARTESIAN = ("cartesianX", "cartesianY", "cartesianZ")
SPHERICAL = ("sphericalRange", "sphericalAzimuth", "sphericalElevation")
NORMALS = ("nor:normalX", "nor:normalY", "nor:normalZ")


def open_e57(path: Path):
    """(pye57.E57, the libe57 module), or ScanReadError."""
    import pye57
    from pye57 import libe57

    try:
        return pye57.E57(str(path)), libe57
    except (libe57.E57Exception, RuntimeError, ValueError, OSError) as exc:
        raise fail(path, f"libE57 cannot open the file: {first_line(exc)}") from None


def scan_fields(scan, libe57) -> tuple[list[str], dict]:
    """Prototype field names and, per field, (kind, minimum, maximum, bits)."""
    proto = libe57.StructureNode(scan["points"].prototype())
    names: list[str] = []
    info: dict[str, tuple[str, int | None, int | None, int]] = {}
    for i in range(proto.childCount()):
        node = proto[i]
        nm = node.elementName()
        names.append(nm)
        if isinstance(node, libe57.FloatNode):
            bits = 64 if node.precision() == libe57.E57_DOUBLE else 32
            info[nm] = ("float", None, None, bits)
        elif isinstance(node, (libe57.IntegerNode, libe57.ScaledIntegerNode)):
            lo, hi = int(node.minimum()), int(node.maximum())
            info[nm] = ("int", lo, hi, max(hi - lo, 0).bit_length())
        else:
            info[nm] = ("other", None, None, 0)
    return names, info


def read_e57(path: Path, name: str, unit: str | None) -> list[View]:
    e57, libe57 = open_e57(path)
    try:
        return _read_all(e57, libe57, path, name, unit)
    # libE57 errors, and what pybind11 maps C++ exceptions to
    except (libe57.E57Exception, RuntimeError, ValueError, IndexError, TypeError) as exc:
        raise fail(path, f"libE57: {first_line(exc)}") from None
    finally:
        e57.close()


def _read_all(e57, libe57, path: Path, name: str, unit: str | None) -> list[View]:
    factor, unit_name, source = unit_factor(unit, "e57")
    data3d = e57.data3d
    n_scans = len(data3d)
    if n_scans == 0:
        raise fail(path, "the file has no 3D scans (empty /data3D)")
    size = path.stat().st_size
    views = []
    for k in range(n_scans):
        scan = data3d[k]
        vname = name if n_scans == 1 else f"{name}#{k}"
        where = f"scan {k}" if n_scans > 1 else "the scan"
        if not scan.isDefined("points"):
            raise fail(path, f"{where} has no points node")
        names, info = scan_fields(scan, libe57)
        n = int(scan["points"].childCount())
        if n == 0:
            raise fail(path, f"{where} holds zero points")
        bits = sum(b for _, _, _, b in info.values())
        if bits and n * bits > size * 8:
            raise fail(
                path,
                f"{where} declares {n} points ({bits} bits each), more than the {size}-byte file holds",
            )
        views.append(
            _read_one(
                e57,
                libe57,
                scan,
                names,
                n,
                path,
                vname,
                where,
                factor,
                {
                    "format": "e57",
                    "unit": unit_name,
                    "unit_source": source,
                    "scan_index": k,
                    "scan_name": _string(scan, "name", libe57),
                    "guid": _string(scan, "guid", libe57),
                },
            )
        )
    return views


def _read_one(e57, libe57, scan, names, n, path, vname, where, factor, meta) -> View:
    if all(f in names for f in CARTESIAN):
        coords, invalid = CARTESIAN, "cartesianInvalidState"
    elif all(f in names for f in SPHERICAL):
        coords, invalid = SPHERICAL, "sphericalInvalidState"
    else:
        raise fail(
            path, f"{where} has neither cartesianX/Y/Z nor sphericalRange/Azimuth/Elevation fields"
        )
    wanted: dict[str, type] = {c: np.float64 for c in coords}
    if invalid in names:
        wanted[invalid] = np.longlong
    if "intensity" in names:
        wanted["intensity"] = np.float64
    if "rowIndex" in names and "columnIndex" in names:
        wanted["rowIndex"] = wanted["columnIndex"] = np.longlong
    if all(f in names for f in NORMALS):
        for f in NORMALS:
            wanted[f] = np.float64
    arrays = {f: np.empty(n, dtype=t) for f, t in wanted.items()}
    bufs = libe57.VectorSourceDestBuffer()
    for f, a in arrays.items():
        bufs.append(libe57.SourceDestBuffer(e57.image_file, f, a, n, True, True))
    reader = scan["points"].reader(bufs)
    try:
        got = int(reader.read())
        extra = int(reader.read()) if got == n else 0
    finally:
        reader.close()
    if got != n or extra:
        raise fail(path, f"{where}: the header declares {n} points, the data holds {got + extra}")
    if coords == CARTESIAN:
        xyz = np.stack([arrays[c] for c in CARTESIAN], axis=1)
    else:
        r, az, el = (arrays[c] for c in SPHERICAL)
        ce = np.cos(el)
        xyz = np.stack([r * ce * np.cos(az), r * ce * np.sin(az), r * np.sin(el)], axis=1)
        meta["coordinates"] = "spherical"
    xyz *= factor
    keep = None
    if invalid in arrays:
        keep = arrays[invalid] == 0
        meta["n_invalid_state"] = int(n - np.count_nonzero(keep))
        if not keep.any():
            raise fail(path, f"{where}: all {n} points are flagged invalid")

    def sel(a):
        return a if keep is None or a is None else a[keep]

    normals = np.stack([arrays[f] for f in NORMALS], axis=1) if NORMALS[0] in arrays else None
    row = arrays.get("rowIndex")
    col = arrays.get("columnIndex")
    T, has_pose = pose_matrix(scan, libe57, path, where, factor)
    meta["pose_in_file"] = has_pose
    # E57 points are in the scan's own (scanner) frame; the pose maps them to the file's
    meta["scanner_position_mm"] = [0.0, 0.0, 0.0]
    if row is not None:
        ib = _index_bounds(scan, libe57)
        if ib:
            meta["index_bounds"] = ib
    return assemble_view(
        path,
        vname,
        sel(xyz),
        normals=sel(normals),
        intensity=sel(arrays.get("intensity")),
        row=sel(row),
        col=sel(col),
        T_world_view_hint=T,
        meta=meta,
    )


def quaternion_matrix(w: float, x: float, y: float, z: float) -> np.ndarray:
    """Rotation matrix of a unit quaternion (w, x, y, z), Hamilton convention."""
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def pose_matrix(scan, libe57, path: Path, where: str, factor: float) -> tuple[np.ndarray, bool]:
    """(T_world_view (4, 4) with translation in mm, whether the file had a pose)."""
    T = np.eye(4)
    if not scan.isDefined("pose"):
        return T, False
    pose = scan["pose"]
    if pose.isDefined("rotation"):
        q = [float(pose["rotation"][c].value()) for c in "wxyz"]
        norm = math.sqrt(sum(v * v for v in q))
        if not math.isfinite(norm) or abs(norm - 1.0) > 1e-3:
            raise fail(path, f"{where}: pose rotation quaternion has norm {norm:.6g}, not 1")
        T[:3, :3] = quaternion_matrix(*(v / norm for v in q))
    if pose.isDefined("translation"):
        t = [float(pose["translation"][c].value()) for c in "xyz"]
        if not all(math.isfinite(v) for v in t):
            raise fail(path, f"{where}: pose translation is not finite")
        T[:3, 3] = np.array(t) * factor
    return T, True


def _string(node, key: str, libe57) -> str:
    if not node.isDefined(key):
        return ""
    child = node[key]
    return child.value() if isinstance(child, libe57.StringNode) else ""


def _index_bounds(scan, libe57) -> dict:
    if not scan.isDefined("indexBounds"):
        return {}
    ib = scan["indexBounds"]
    out = {}
    for i in range(ib.childCount()):
        c = ib[i]
        if isinstance(c, libe57.IntegerNode):
            out[c.elementName()] = int(c.value())
    return out
