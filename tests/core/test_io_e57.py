"""E57 details on generated files: spherical coordinates, invalid states, row/col,
scans with zero points, scaled-integer fields."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.errors import ScanReadError
from recon_core.io import probe_scan, read_scan

libe57 = pytest.importorskip("pye57.libe57")


def _write_e57(path, scans):
    """scans: list of dicts field -> (kind, array); kind 'f' double float, 'i' integer,
    's' scaled integer (scale 1e-4)."""
    imf = libe57.ImageFile(str(path), "w")
    imf.extensionsAdd("", libe57.E57_V1_0_URI)
    root = imf.root()
    root.set("formatName", libe57.StringNode(imf, "ASTM E57 3D Imaging Data File"))
    root.set("guid", libe57.StringNode(imf, "{test}"))
    root.set("versionMajor", libe57.IntegerNode(imf, 1))
    root.set("versionMinor", libe57.IntegerNode(imf, 0))
    data3d = libe57.VectorNode(imf, True)
    root.set("data3D", data3d)
    for k, fields in enumerate(scans):
        scan = libe57.StructureNode(imf)
        data3d.append(scan)
        scan.set("guid", libe57.StringNode(imf, f"{{scan{k}}}"))
        proto = libe57.StructureNode(imf)
        bufs = libe57.VectorSourceDestBuffer()
        keep = []
        n = len(next(iter(fields.values()))[1])
        for name, (kind, a) in fields.items():
            if kind == "f":
                lo, hi = (float(a.min()), float(a.max())) if n else (0.0, 0.0)
                proto.set(name, libe57.FloatNode(imf, lo, libe57.E57_DOUBLE, lo, hi))
                buf = np.ascontiguousarray(a, dtype=np.float64)
            elif kind == "s":
                proto.set(name, libe57.ScaledIntegerNode(imf, 0, -(2**30), 2**30, 1e-4, 0.0))
                buf = np.ascontiguousarray(a, dtype=np.float64)
            else:
                lo, hi = (int(a.min()), int(a.max())) if n else (0, 0)
                proto.set(name, libe57.IntegerNode(imf, lo, lo, hi))
                buf = np.ascontiguousarray(a, dtype=np.longlong)
            keep.append(buf)
            bufs.append(libe57.SourceDestBuffer(imf, name, buf, max(n, 1), True, True))
        points = libe57.CompressedVectorNode(imf, proto, libe57.VectorNode(imf, True))
        scan.set("points", points)
        writer = points.writer(bufs)
        if n:
            writer.write(n)
        writer.close()
    imf.close()


def test_spherical_coordinates_and_invalid_state(tmp_path):
    rng = np.random.default_rng(0)
    n = 600
    xyz = rng.normal(size=(n, 3)) * [4.0, 3.0, 1.5]  # metres
    r = np.linalg.norm(xyz, axis=1)
    az = np.arctan2(xyz[:, 1], xyz[:, 0])
    el = np.arcsin(xyz[:, 2] / r)
    state = (rng.random(n) < 0.2).astype(np.int64) * rng.integers(1, 3, n)
    row, col = np.arange(n) // 30, np.arange(n) % 30
    _write_e57(
        tmp_path / "sph.e57",
        [
            {
                "sphericalRange": ("f", r),
                "sphericalAzimuth": ("f", az),
                "sphericalElevation": ("f", el),
                "sphericalInvalidState": ("i", state),
                "rowIndex": ("i", row),
                "columnIndex": ("i", col),
                "intensity": ("i", np.arange(n) % 100),
            }
        ],
    )
    (v,) = read_scan(tmp_path / "sph.e57")
    keep = state == 0
    np.testing.assert_allclose(v.points, xyz[keep] * 1000.0, atol=1e-9)
    np.testing.assert_array_equal(v.row, row[keep])
    np.testing.assert_array_equal(v.col, col[keep])
    np.testing.assert_array_equal(v.intensity, (np.arange(n) % 100)[keep])
    assert v.meta["coordinates"] == "spherical" and v.meta["n_invalid_state"] == int((~keep).sum())
    info = probe_scan(tmp_path / "sph.e57")
    assert info.structured and info.n_points == n


def test_cartesian_invalid_state_and_scaled_integers(tmp_path):
    rng = np.random.default_rng(1)
    n = 300
    xyz = np.round(rng.normal(size=(n, 3)) * 2.0, 4)  # representable at scale 1e-4
    state = np.zeros(n, dtype=np.int64)
    state[::7] = 2
    _write_e57(
        tmp_path / "c.e57",
        [
            {
                "cartesianX": ("s", xyz[:, 0]),
                "cartesianY": ("s", xyz[:, 1]),
                "cartesianZ": ("s", xyz[:, 2]),
                "cartesianInvalidState": ("i", state),
            }
        ],
    )
    (v,) = read_scan(tmp_path / "c.e57", unit="mm")  # unit override: values taken as mm
    np.testing.assert_allclose(v.points, xyz[state == 0], atol=1e-9)
    assert len(v) == n - len(state[::7]) and v.meta["unit_source"] == "override"


def test_multi_scan_with_an_empty_scan_names_it(tmp_path):
    pts = np.random.default_rng(2).normal(size=(50, 3))
    good = {f"cartesian{c}": ("f", pts[:, j]) for j, c in enumerate("XYZ")}
    empty = {f"cartesian{c}": ("f", np.zeros(0)) for c in "XYZ"}
    _write_e57(tmp_path / "m.e57", [good, empty])
    with pytest.raises(ScanReadError, match="scan 1 holds zero points"):
        read_scan(tmp_path / "m.e57")
    with pytest.raises(ScanReadError, match="scan 1 holds zero points"):
        probe_scan(tmp_path / "m.e57")


def test_all_points_invalid(tmp_path):
    pts = np.random.default_rng(3).normal(size=(20, 3))
    fields = {f"cartesian{c}": ("f", pts[:, j]) for j, c in enumerate("XYZ")}
    fields["cartesianInvalidState"] = ("i", np.full(20, 1))
    _write_e57(tmp_path / "inv.e57", [fields])
    with pytest.raises(ScanReadError, match="all 20 points are flagged invalid"):
        read_scan(tmp_path / "inv.e57")
