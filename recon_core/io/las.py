"""LAS / LAZ / COPC scans through laspy (lazrs for the LASzip-compressed ones).

Coordinates are ``X * scale + offset`` in float64 (laspy's scaled arrays), so large
survey coordinates (Oregon State Plane, 10^5..10^6) keep their 0.01-unit resolution
exactly after the conversion to millimetres.

Units: the header's declared linear unit wins over the metre default (DESIGN §5
says metres "unless the file says otherwise"): the WKT coordinate system
(``UNIT[...]`` of the PROJCS, ``VERT_CS`` for z) when the header flags WKT, else the
GeoTIFF keys (ProjLinearUnitsGeoKey 3076, VerticalUnitsGeoKey 4099; EPSG 9001 metre,
9002 international foot, 9003 US survey foot, 32767 with 3077/4100 the size in
metres). x/y and z are scaled separately when the horizontal and vertical units
differ (the COPC sample: metres + US survey feet). A geographic (degrees) system is
rejected. ``unit=`` overrides all of it. What was used is in ``meta["unit"]``,
``meta["unit_source"]`` and ``meta["mm_per_unit"]`` (x, y, z).
"""

from __future__ import annotations

import math
import re
import struct
from pathlib import Path

import numpy as np

from ..types import View
from ._common import UNIT_TO_MM, assemble_view, fail, first_line, unit_factor

EPSG_UNITS_M = {9001: 1.0, 9002: 0.3048, 9003: 1200.0 / 3937.0, 9036: 1000.0}
#: minimum point record length per point data format (LAS 1.4 R15, table 7 ff.)
RECORD_MIN = (20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67)
LASPY_ERRORS: tuple[type[BaseException], ...] = (
    ValueError,
    OSError,
    EOFError,
    RuntimeError,
    IndexError,
    TypeError,
    KeyError,
    struct.error,
)


def check_las_header(path: Path) -> dict:
    """Validate the public header block before laspy sees the file.

    laspy trusts the header: random bytes after ``LASF`` with a VLR count of 10^9
    keep it reading empty VLRs for minutes. We check the fixed fields against each
    other and the file size (LAS 1.4 R15 §2.4) and return them.
    """
    size = path.stat().st_size
    with open(path, "rb") as f:
        head = f.read(375)
    if len(head) < 227:
        raise fail(path, f"truncated: {len(head)} bytes, a LAS header has at least 227")
    major, minor = head[24], head[25]
    (header_size, offset, n_vlrs, fmt_id, rec_len, legacy_n) = struct.unpack_from(
        "<HIIBHI", head, 94
    )
    scales = struct.unpack_from("<3d", head, 131)
    if major != 1 or minor > 4:
        raise fail(path, f"unsupported LAS version {major}.{minor}")
    if not (227 <= header_size <= offset <= size):
        raise fail(
            path,
            f"inconsistent header: header size {header_size}, point data at {offset}, file {size} bytes",
        )
    if n_vlrs * 54 > offset - header_size:
        raise fail(
            path, f"the header declares {n_vlrs} VLRs, which cannot fit before the point data"
        )
    compressed = bool(fmt_id & 0x80)
    fmt = fmt_id & 0x3F
    if fmt > 10 or rec_len < RECORD_MIN[fmt]:
        raise fail(path, f"unsupported point format {fmt} with record length {rec_len}")
    if not all(math.isfinite(s_) and s_ != 0 for s_ in scales):
        raise fail(path, f"invalid scale factors {scales}")
    n = legacy_n
    if minor >= 4 and len(head) >= 255:
        (n64,) = struct.unpack_from("<Q", head, 247)
        n = n64 or legacy_n
    if not compressed and offset + n * rec_len > size:
        raise fail(
            path, f"truncated: {n} points need {offset + n * rec_len} bytes, the file has {size}"
        )
    if minor >= 4 and len(head) >= 247:
        evlr_at, n_evlrs = struct.unpack_from("<QI", head, 235)
        _check_evlrs(path, evlr_at, n_evlrs, size)
    return {
        "version": f"{major}.{minor}",
        "n_points": n,
        "compressed": compressed,
        "point_format": fmt,
    }


def read_las(path: Path, name: str, unit: str | None) -> View:
    import laspy
    import laspy.errors

    check_las_header(path)
    try:
        las = laspy.read(str(path))
    except (laspy.errors.LaspyException, *LASPY_ERRORS) as exc:
        raise fail(path, f"laspy cannot read the file: {first_line(exc)}") from None
    h = las.header
    n = int(h.point_count)
    if n == 0:
        raise fail(path, "the file holds zero points")
    got = len(las.points)
    if got != n:
        raise fail(path, f"the header declares {n} points, the file holds {got}")
    _check_length(h, path, n)
    if unit is not None:
        f, unit_name, source = unit_factor(unit, "las")
        factors = (f, f, f)
    else:
        factors, unit_name, source = header_units(h, path)
    points = np.empty((n, 3))
    for j, (axis, f) in enumerate(zip("xyz", factors, strict=True)):
        np.multiply(np.asarray(las[axis], dtype=np.float64), f, out=points[:, j])
    intensity = (
        np.asarray(las.intensity, dtype=np.float64)
        if "intensity" in las.point_format.dimension_names
        else None
    )
    meta = {
        "format": "laz" if h.are_points_compressed else "las",
        "unit": unit_name,
        "unit_source": source,
        "mm_per_unit": factors,
        "las_version": str(h.version),
        "point_format": int(h.point_format.id),
        "scales": tuple(float(s) for s in h.scales),
        "offsets": tuple(float(o) for o in h.offsets),
        "copc": any(getattr(v, "user_id", "") == "copc" for v in h.vlrs),
    }
    return assemble_view(path, name, points, intensity=intensity, meta=meta)


def _check_evlrs(path: Path, at: int, count: int, size: int) -> None:
    """Each extended VLR (60-byte header + payload) must lie inside the file."""
    if count == 0:
        return
    if count * 60 > size:
        raise fail(path, f"the header declares {count} extended VLRs, more than the file can hold")
    with open(path, "rb") as f:
        for k in range(count):
            f.seek(at)
            head = f.read(60)
            if len(head) < 60:
                raise fail(path, f"truncated: extended VLR {k} header at byte {at} is past the end")
            (length,) = struct.unpack_from("<Q", head, 20)
            at += 60 + length
            if at > size:
                raise fail(
                    path, f"truncated: extended VLR {k} ends at byte {at}, the file has {size}"
                )


def _check_length(h, path: Path, n: int) -> None:
    """Uncompressed LAS: the point records must end where the file (or its EVLRs) does."""
    if h.are_points_compressed or int(h.point_format.id) in (4, 5, 9, 10):  # LAZ / waveforms
        return
    end = int(h.offset_to_point_data) + n * int(h.point_format.size)
    limit = (
        int(h.start_of_first_evlr)
        if int(getattr(h, "number_of_evlrs", 0) or 0) > 0
        else path.stat().st_size
    )
    if end < limit:
        raise fail(
            path,
            f"{limit - end} bytes after the {n} declared points: the header's point count is wrong",
        )


def header_units(h, path: Path) -> tuple[tuple[float, float, float], str, str]:
    """(mm per unit for x, y, z; unit name; "wkt" | "geokeys" | "default")."""
    wkt = next(
        (v.string for v in h.vlrs if hasattr(v, "string") and isinstance(v.string, str)), None
    )
    geo = next((v for v in h.vlrs if hasattr(v, "geo_keys")), None)
    readers = [
        ("wkt", lambda: _wkt_units(wkt, path)),
        ("geokeys", lambda: _geokey_units(h, geo, path)),
    ]
    if not h.global_encoding.wkt:
        readers.reverse()
    for source, reader in readers:
        units = reader()
        if units is not None:
            horiz, vert = units
            factors = (
                horiz * 1000.0,
                horiz * 1000.0,
                (vert if vert is not None else horiz) * 1000.0,
            )
            return factors, _unit_name(factors), source
    f = UNIT_TO_MM["m"]
    return (f, f, f), "m", "default"


def _unit_name(factors: tuple[float, float, float]) -> str:
    names = []
    for f in factors:
        match = [k for k, v in UNIT_TO_MM.items() if abs(v - f) < 1e-9 * v]
        names.append(
            match[0] if match else ("us_ft" if abs(f - 1200000.0 / 3937.0) < 1e-6 else f"{f:g}mm")
        )
    return names[0] if len(set(names)) == 1 else "/".join(names)


def _geokey_units(h, geo, path: Path) -> tuple[float, float | None] | None:
    if geo is None:
        return None
    keys = {k.id: k for k in geo.geo_keys}
    doubles = next((list(v.doubles) for v in h.vlrs if hasattr(v, "doubles")), [])

    def size(code_key: int, size_key: int) -> float | None:
        if code_key not in keys:
            return None
        k = keys[code_key]
        code = int(k.value_offset) if k.tiff_tag_location == 0 else None
        if code in EPSG_UNITS_M:
            return EPSG_UNITS_M[code]
        if code == 32767 and size_key in keys:
            s = keys[size_key]
            if s.tiff_tag_location == 34736 and s.value_offset < len(doubles):
                return float(doubles[s.value_offset])
        raise fail(path, f"GeoTIFF key {code_key}: unsupported linear unit code {code}; pass unit=")

    horiz = size(3076, 3077)
    if horiz is None:
        model = keys.get(1024)
        if model is not None and model.tiff_tag_location == 0 and model.value_offset == 2:
            raise fail(
                path, "geographic coordinates (degrees) are not supported: reproject, or pass unit="
            )
        return None
    return horiz, size(4099, 4100)


_NODE = re.compile(r"(PROJCS|PROJCRS|VERT_CS|VERTCRS|GEOGCS|GEOGCRS)\s*\[")
_KIND = {
    "PROJCS": "proj",
    "PROJCRS": "proj",
    "VERT_CS": "vert",
    "VERTCRS": "vert",
    "GEOGCS": "geog",
    "GEOGCRS": "geog",
}
_UNIT = re.compile(r'(?:UNIT|LENGTHUNIT)\s*\[\s*"([^"]*)"\s*,\s*([0-9.eE+-]+)')


def _wkt_units(wkt: str | None, path: Path) -> tuple[float, float | None] | None:
    """Length units (metres per unit) of the projected and vertical systems in WKT1/2."""
    if not wkt:
        return None
    found: dict[str, float] = {}
    for m in _NODE.finditer(wkt):
        unit = _own_unit(wkt, m.end() - 1)
        if unit is not None:
            found.setdefault(_KIND[m.group(1)], unit)
    if "proj" not in found:
        if "geog" in found:
            raise fail(
                path, "geographic coordinates (degrees) are not supported: reproject, or pass unit="
            )
        return None
    return found["proj"], found.get("vert")


def _own_unit(s: str, open_at: int) -> float | None:
    """The UNIT that is a direct child of the node whose ``[`` is at ``open_at``.

    Characters nested two brackets deep (a GEOGCS's degree UNIT inside a PROJCS, an
    AUTHORITY inside the UNIT) are blanked, so only direct children match.
    """
    out = []
    depth = 0
    in_str = False
    for ch in s[open_at:]:
        if ch == '"':
            in_str = not in_str
        if not in_str and ch in "[(":
            depth += 1
        out.append(ch if depth <= 2 else " ")
        if not in_str and ch in "])":
            depth -= 1
            if depth == 0:
                break
    # depth 1 is the node's own arguments, depth 2 its direct children's arguments
    units = _UNIT.findall("".join(out))
    if not units:
        return None
    try:
        return float(units[-1][1])
    except ValueError:
        return None
