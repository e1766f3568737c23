"""Sections as files: JSON (one object per section, :meth:`.Section.to_dict`) and CSV
(one row per point: kind, value, polyline, point index, closed, x, y, z)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from ..errors import ExportError
from .section import Section


def write_sections_json(sections: list[Section], path: str | Path) -> Path:
    """``{"units": "mm", "sections": [Section.to_dict(), ...]}``."""
    path = Path(path)
    try:
        path.write_text(json.dumps({"units": "mm", "sections": [s.to_dict() for s in sections]}),
                        encoding="utf-8")
    except OSError as err:
        raise ExportError(f"{path}: cannot write the sections: {err}") from err
    return path


def read_sections_json(path: str | Path) -> list[Section]:
    """Sections back from :func:`write_sections_json`."""
    path = Path(path)
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise ExportError(f"{path}: cannot read the sections: {err}") from err
    out = []
    for d in data["sections"]:
        out.append(Section(d["kind"], float(d["value_mm"]),
                           [np.asarray(p["points_mm"], dtype=np.float64).reshape(-1, 3)
                            for p in d["polylines"]],
                           [bool(p["closed"]) for p in d["polylines"]],
                           np.asarray(d["direction"], dtype=np.float64),
                           np.asarray(d["origin"], dtype=np.float64)))
    return out


def write_sections_csv(sections: list[Section], path: str | Path) -> Path:
    """One row per point (module doc); closed polylines list their repeated end point."""
    path = Path(path)
    try:
        with path.open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(["kind", "value_mm", "polyline", "point", "closed", "x_mm", "y_mm", "z_mm"])
            for s in sections:
                for i, (p, c) in enumerate(zip(s.polylines, s.closed, strict=True)):
                    for j, q in enumerate(p.tolist()):
                        w.writerow([s.kind, f"{s.value_mm:.6g}", i, j, int(c),
                                    f"{q[0]:.6f}", f"{q[1]:.6f}", f"{q[2]:.6f}"])
    except OSError as err:
        raise ExportError(f"{path}: cannot write the sections: {err}") from err
    return path
