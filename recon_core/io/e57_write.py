"""The libE57 side of :func:`recon_core.io.writers.write_views_e57`.

The node layout follows ASTM E2807 §8 (``/data3D`` scan structure: guid, name,
pose, indexBounds, intensityLimits, cartesianBounds, points) and libE57's
``E57SimpleWriter``. Cartesian coordinates are FloatNode double; normals use the
``nor`` extension that CloudCompare reads.
"""

from __future__ import annotations

import os
import uuid
from pathlib import Path

import numpy as np

from ..errors import ExportError
from ..types import View
from ._common import first_line

NOR_URI = "http://www.libe57.org/E57_NOR_surface_normals.txt"
CHUNK = 1 << 20


def write_e57(path: Path, views: list[View], poses: list[np.ndarray], guid: str) -> None:
    from pye57 import libe57

    from .writers import matrix_quaternion

    tmp = path.with_name(path.name + ".part")
    try:
        imf = libe57.ImageFile(str(tmp), "w")
    except libe57.E57Exception as exc:
        raise ExportError(f"{path}: libE57 cannot create the file: {first_line(exc)}") from None
    try:
        imf.extensionsAdd("", libe57.E57_V1_0_URI)
        if any(v.normals is not None for v in views):
            imf.extensionsAdd("nor", NOR_URI)
        root = imf.root()
        root.set("formatName", libe57.StringNode(imf, "ASTM E57 3D Imaging Data File"))
        root.set("guid", libe57.StringNode(imf, "{" + guid + "}"))
        root.set("versionMajor", libe57.IntegerNode(imf, 1))
        root.set("versionMinor", libe57.IntegerNode(imf, 0))
        root.set("e57LibraryVersion", libe57.StringNode(imf, str(libe57.E57_LIBRARY_ID)))
        root.set("coordinateMetadata", libe57.StringNode(imf, ""))
        when = libe57.StructureNode(imf)
        when.set("dateTimeValue", libe57.FloatNode(imf, 0.0))
        when.set("isAtomicClockReferenced", libe57.IntegerNode(imf, 0))
        root.set("creationDateTime", when)
        data3d = libe57.VectorNode(imf, True)
        root.set("data3D", data3d)
        root.set("images2D", libe57.VectorNode(imf, True))
        for view, T in zip(views, poses, strict=True):
            _write_scan(imf, libe57, data3d, view, T, matrix_quaternion(T[:3, :3]))
        imf.close()
    except libe57.E57Exception as exc:
        imf.cancel()
        _remove(tmp)
        raise ExportError(f"{path}: libE57 failed to write: {first_line(exc)}") from None
    os.replace(tmp, path)


def _remove(p: Path) -> None:
    try:
        p.unlink()
    except FileNotFoundError:
        pass


def _write_scan(imf, libe57, data3d, view: View, T: np.ndarray, q: np.ndarray) -> None:
    n = len(view)
    xyz = view.points / 1000.0  # E57 is metres
    scan = libe57.StructureNode(imf)
    data3d.append(scan)
    scan.set("guid", libe57.StringNode(imf, "{" + str(uuid.uuid4()) + "}"))
    scan.set("name", libe57.StringNode(imf, view.name))
    scan.set("description", libe57.StringNode(imf, "written by hullscan recon_core.io"))
    pose = libe57.StructureNode(imf)
    rot = libe57.StructureNode(imf)
    for c, v in zip("wxyz", q, strict=True):
        rot.set(c, libe57.FloatNode(imf, float(v)))
    pose.set("rotation", rot)
    tr = libe57.StructureNode(imf)
    for c, v in zip("xyz", T[:3, 3] / 1000.0, strict=True):
        tr.set(c, libe57.FloatNode(imf, float(v)))
    pose.set("translation", tr)
    scan.set("pose", pose)
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    bounds = libe57.StructureNode(imf)
    for j, c in enumerate("xyz"):
        bounds.set(f"{c}Minimum", libe57.FloatNode(imf, float(lo[j])))
        bounds.set(f"{c}Maximum", libe57.FloatNode(imf, float(hi[j])))
    scan.set("cartesianBounds", bounds)

    proto = libe57.StructureNode(imf)
    columns: dict[str, np.ndarray] = {}
    for j, c in enumerate(("cartesianX", "cartesianY", "cartesianZ")):
        proto.set(
            c, libe57.FloatNode(imf, float(lo[j]), libe57.E57_DOUBLE, float(lo[j]), float(hi[j]))
        )
        columns[c] = np.ascontiguousarray(xyz[:, j])
    if view.intensity is not None:
        it = np.asarray(view.intensity, dtype=np.float64)
        ilo, ihi = float(it.min()), float(it.max())
        proto.set("intensity", libe57.FloatNode(imf, ilo, libe57.E57_DOUBLE, ilo, ihi))
        limits = libe57.StructureNode(imf)
        limits.set("intensityMinimum", libe57.FloatNode(imf, ilo))
        limits.set("intensityMaximum", libe57.FloatNode(imf, ihi))
        scan.set("intensityLimits", limits)
        columns["intensity"] = np.ascontiguousarray(it)
    if view.row is not None and view.col is not None:
        ib = libe57.StructureNode(imf)
        for key, a in (("row", view.row), ("column", view.col)):
            a64 = np.asarray(a).astype(np.longlong)
            amin, amax = int(a64.min()), int(a64.max())
            proto.set(f"{key}Index", libe57.IntegerNode(imf, amin, amin, amax))
            ib.set(f"{key}Minimum", libe57.IntegerNode(imf, amin))
            ib.set(f"{key}Maximum", libe57.IntegerNode(imf, amax))
            columns[f"{key}Index"] = a64
        scan.set("indexBounds", ib)
    if view.normals is not None:
        for j, c in enumerate(("nor:normalX", "nor:normalY", "nor:normalZ")):
            proto.set(c, libe57.FloatNode(imf, 0.0, libe57.E57_DOUBLE, -1.0, 1.0))
            columns[c] = np.ascontiguousarray(np.clip(view.normals[:, j], -1.0, 1.0))

    codecs = libe57.VectorNode(imf, True)
    points = libe57.CompressedVectorNode(imf, proto, codecs)
    scan.set("points", points)
    chunk = min(CHUNK, n)
    staging = {k: np.empty(chunk, dtype=a.dtype) for k, a in columns.items()}
    bufs = libe57.VectorSourceDestBuffer()
    for k, a in staging.items():
        bufs.append(libe57.SourceDestBuffer(imf, k, a, chunk, True, True))
    writer = points.writer(bufs)
    for i in range(0, n, chunk):
        m = min(chunk, n - i)
        for k, a in columns.items():
            staging[k][:m] = a[i : i + m]
        writer.write(m)
    writer.close()
