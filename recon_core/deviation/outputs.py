"""All deviation outputs of one report into a directory: JSON, pictures, per-point PLY."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..errors import ExportError, ParameterError
from ..params.deviation import DeviationParams
from .pictures import plot_deviation_histogram, render_deviation_picture
from .ply import write_deviation_ply
from .report import DeviationReport


def write_deviation_outputs(
    out_dir: str | os.PathLike,
    points: np.ndarray,
    report: DeviationReport,
    params: DeviationParams | None = None,
    stem: str = "deviation",
) -> dict[str, Path]:
    """Write ``<stem>.json`` (the report with the effective parameters), ``<stem>.png``
    (colour-mapped cloud, points outside the surfaces in grey), ``<stem>_histogram.png``
    and ``<stem>.ply`` (x, y, z, deviation). Returns {kind: path}.
    """
    params = params or DeviationParams()
    pts = np.asarray(points, dtype=float)
    if pts.shape != (report.distances.shape[0], 3):
        raise ParameterError(
            f"points {pts.shape} do not match the report's {report.distances.shape}"
        )
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ExportError(f"{out}: cannot create directory ({exc})") from exc
    paths = {
        "json": out / f"{stem}.json",
        "image": out / f"{stem}.png",
        "histogram": out / f"{stem}_histogram.png",
        "ply": out / f"{stem}.ply",
    }
    doc = report.to_dict()
    doc["params"] = params.model_dump(mode="json")
    try:
        paths["json"].write_text(json.dumps(doc, indent=2))
    except OSError as exc:
        raise ExportError(f"{paths['json']}: cannot write ({exc})") from exc
    render_deviation_picture(
        paths["image"],
        pts,
        report.distances,
        view_direction=None if params.view_direction is None else np.asarray(params.view_direction),
        width_px=params.image_width_px,
        height_px=params.image_height_px,
        color_range_mm=params.color_range_mm,
        colormap=params.colormap,
        point_size_px=params.point_size_px,
        grey=~report.counted,
        title=f"Signed deviation ({report.method})",
    )
    plot_deviation_histogram(paths["histogram"], report.stats)
    write_deviation_ply(paths["ply"], pts, report.distances)
    return paths
