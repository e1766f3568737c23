"""Ship outputs from station sections: the offsets table and the body plan.

* **Offsets table** (the shipyard's table of offsets): the half-breadth at every station
  x and waterline z, read off the station sections: each station polyline segment that
  crosses ``z = z_w`` gives a y by linear interpolation along the segment; the
  half-breadth is the largest |y| (both sides of a closed hull, or one side of a half
  model). Where no segment crosses (above the deck, below the keel, past the ends) the
  entry is empty (NaN in the arrays, an empty cell in the CSV).
* **Body plan**: the station curves in the (y, z) plane, the forebody stations on the
  right (+y) and the afterbody stations mirrored to the left, the waterlines as
  horizontal lines, the centreline, labels; written as DXF (ezdxf, millimetres,
  one layer per kind) and PNG (matplotlib, Agg backend).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ExportError, ParameterError
from .section import Section


@dataclass(frozen=True, eq=False)
class OffsetsTable:
    """Half-breadths (S, W) mm at stations ``x_mm`` (S,) and waterlines ``z_mm`` (W,);
    NaN where the station has no surface at that waterline."""

    x_mm: np.ndarray
    z_mm: np.ndarray
    half_breadth_mm: np.ndarray


def _segments3(section: Section) -> np.ndarray:
    segs = [np.stack([p[:-1], p[1:]], axis=1) for p in section.polylines if p.shape[0] > 1]
    return np.concatenate(segs) if segs else np.zeros((0, 2, 3))


def half_breadths(section: Section, z_mm: np.ndarray) -> np.ndarray:
    """(W,) largest |y| of the section's polylines at each height (NaN: no crossing)."""
    z = np.asarray(z_mm, dtype=np.float64).reshape(-1)
    segs = _segments3(section)
    out = np.full(z.shape[0], np.nan)
    if segs.shape[0] == 0:
        return out
    za, zb = segs[:, 0, 2][:, None], segs[:, 1, 2][:, None]
    lo, hi = np.minimum(za, zb), np.maximum(za, zb)
    g = z[None, :]
    hit = (lo <= g) & (g <= hi) & (hi > lo)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(hit, (g - za) / (zb - za), 0.0)
    y = np.abs(segs[:, 0, 1][:, None] + t * (segs[:, 1, 1] - segs[:, 0, 1])[:, None])
    any_hit = hit.any(axis=0)
    out[any_hit] = np.where(hit, y, -np.inf).max(axis=0)[any_hit]
    return out


def offsets_table(stations: list[Section], z_mm) -> OffsetsTable:
    """The offsets table of station sections (kind ``"station"``) at waterlines ``z_mm``."""
    if not stations:
        raise ParameterError("offsets table: no station sections")
    for s in stations:
        if s.kind != "station":
            raise ParameterError(f"offsets table needs station sections, got a {s.kind!r}")
    z = np.asarray(z_mm, dtype=np.float64).reshape(-1)
    if z.size == 0 or not np.isfinite(z).all():
        raise ParameterError("offsets table: waterlines must be finite and non-empty")
    hb = np.stack([half_breadths(s, z) for s in stations])
    return OffsetsTable(np.array([s.value_mm for s in stations]), z, hb)


def write_offsets_csv(table: OffsetsTable, path: str | Path) -> Path:
    """CSV ``station_x_mm, waterline_z_mm, half_breadth_mm``, one row per (station,
    waterline); the half-breadth cell is empty where there is no surface."""
    path = Path(path)
    try:
        with path.open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(["station_x_mm", "waterline_z_mm", "half_breadth_mm"])
            for i, x in enumerate(table.x_mm):
                for j, z in enumerate(table.z_mm):
                    v = table.half_breadth_mm[i, j]
                    w.writerow([f"{x:.6g}", f"{z:.6g}", "" if np.isnan(v) else f"{v:.4f}"])
    except OSError as err:
        raise ExportError(f"{path}: cannot write the offsets table: {err}") from err
    return path


def read_offsets_csv(path: str | Path) -> OffsetsTable:
    """Read back a CSV of :func:`write_offsets_csv`."""
    path = Path(path)
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.DictReader(fh))
    except OSError as err:
        raise ExportError(f"{path}: cannot read the offsets table: {err}") from err
    xs = np.array(sorted({float(r["station_x_mm"]) for r in rows}))
    zs = np.array(sorted({float(r["waterline_z_mm"]) for r in rows}))
    hb = np.full((xs.size, zs.size), np.nan)
    for r in rows:
        v = r["half_breadth_mm"]
        if v != "":
            hb[np.searchsorted(xs, float(r["station_x_mm"])),
               np.searchsorted(zs, float(r["waterline_z_mm"]))] = float(v)
    return OffsetsTable(xs, zs, hb)


def station_half_curves(section: Section, tol_mm: float = 1e-6) -> list[np.ndarray]:
    """(K, 2) (|y|, z) runs of the section's points on the port side (y >= 0); a
    station of a symmetric hull gives one curve from the deck edge to the keel."""
    out = []
    for p in section.polylines:
        keep = p[:, 1] >= -tol_mm
        if not keep.any():
            continue
        edges = np.diff(np.concatenate([[0], keep.astype(np.int8), [0]]))
        starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        for a, b in zip(starts.tolist(), ends.tolist(), strict=True):  # per run
            if b - a >= 2:
                out.append(np.stack([np.abs(p[a:b, 1]), p[a:b, 2]], axis=1))
    return out


def body_plan_curves(stations: list[Section], midship_x_mm: float, bow_towards_plus_x: bool = True):
    """Per station: (label, side ±1 (forebody +1 right, afterbody −1 left), [(K, 2) (y, z)])."""
    out = []
    for s in stations:
        fwd = (s.value_mm - midship_x_mm) * (1.0 if bow_towards_plus_x else -1.0) > 0
        side = 1.0 if fwd else -1.0
        curves = [np.stack([side * c[:, 0], c[:, 1]], 1) for c in station_half_curves(s)]
        out.append((f"x={s.value_mm:g}", side, curves))
    return out


def write_body_plan_dxf(stations: list[Section], waterlines_z_mm, path: str | Path, *,
                        midship_x_mm: float = 0.0, bow_towards_plus_x: bool = True,
                        text_height_mm: float | None = None) -> Path:
    """The body plan as DXF (module doc): layers STATIONS_FWD / STATIONS_AFT (one
    LWPOLYLINE per station curve), WATERLINES, CENTRELINE, LABELS; units mm."""
    import ezdxf
    from ezdxf.enums import TextEntityAlignment

    path = Path(path)
    plan = body_plan_curves(stations, midship_x_mm, bow_towards_plus_x)
    pts = [c for _, _, cs in plan for c in cs]
    if not pts:
        raise ParameterError("body plan: the stations have no port-side curves")
    allp = np.concatenate(pts)
    ymax = float(np.abs(allp[:, 0]).max())
    zlo, zhi = float(allp[:, 1].min()), float(allp[:, 1].max())
    h = text_height_mm if text_height_mm is not None else 0.02 * max(zhi - zlo, ymax)
    doc = ezdxf.new("R2010", setup=True)
    doc.units = ezdxf.units.MM
    for name, color in (("STATIONS_FWD", 1), ("STATIONS_AFT", 5), ("WATERLINES", 3),
                        ("CENTRELINE", 7), ("LABELS", 7)):
        doc.layers.add(name, color=color)
    msp = doc.modelspace()
    for label, side, curves in plan:  # per station
        layer = "STATIONS_FWD" if side > 0 else "STATIONS_AFT"
        for c in curves:
            msp.add_lwpolyline(c.tolist(), dxfattribs={"layer": layer})
        if curves:
            top = max(curves, key=lambda c: c[:, 1].max())
            i = int(np.argmax(top[:, 1]))
            msp.add_text(label, height=h, dxfattribs={"layer": "LABELS"}).set_placement(
                (float(top[i, 0]), float(top[i, 1]) + 0.5 * h), align=TextEntityAlignment.BOTTOM_CENTER)
    for z in np.asarray(waterlines_z_mm, dtype=np.float64).reshape(-1).tolist():
        msp.add_line((-1.05 * ymax, z), (1.05 * ymax, z), dxfattribs={"layer": "WATERLINES"})
        msp.add_text(f"WL z={z:g}", height=h, dxfattribs={"layer": "LABELS"}).set_placement(
            (1.07 * ymax, z), align=TextEntityAlignment.MIDDLE_LEFT)
    msp.add_line((0.0, zlo - 0.05 * (zhi - zlo)), (0.0, zhi + 0.05 * (zhi - zlo)),
                 dxfattribs={"layer": "CENTRELINE"})
    try:
        doc.saveas(path)
    except OSError as err:
        raise ExportError(f"{path}: cannot write the body plan: {err}") from err
    return path


def write_body_plan_png(stations: list[Section], waterlines_z_mm, path: str | Path, *,
                        midship_x_mm: float = 0.0, bow_towards_plus_x: bool = True,
                        dpi: int = 120) -> Path:
    """The body plan as a PNG (matplotlib, Agg canvas; same drawing as the DXF)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    plan = body_plan_curves(stations, midship_x_mm, bow_towards_plus_x)
    if not any(cs for _, _, cs in plan):
        raise ParameterError("body plan: the stations have no port-side curves")
    fig = Figure(figsize=(10, 6))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    for _, side, curves in plan:
        for c in curves:
            ax.plot(c[:, 0], c[:, 1], color="tab:red" if side > 0 else "tab:blue", lw=0.8)
    ymax = max(float(np.abs(c[:, 0]).max()) for _, _, cs in plan for c in cs)
    for z in np.asarray(waterlines_z_mm, dtype=np.float64).reshape(-1):
        ax.axhline(z, color="0.6", lw=0.5)
        ax.text(1.02 * ymax, z, f"WL {z:g}", fontsize=6, va="center")
    ax.axvline(0.0, color="k", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("y (mm): afterbody ← | → forebody")
    ax.set_ylabel("z (mm)")
    ax.set_title("Body plan")
    try:
        fig.savefig(path, dpi=int(dpi))
    except OSError as err:
        raise ExportError(f"{path}: cannot write the body plan PNG: {err}") from err
    return path
