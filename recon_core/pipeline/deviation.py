"""Stage ``deviation``: every filtered scan point against the fitted surfaces.

Artifacts: ``deviation.json`` (statistics, histogram, per patch), ``deviation.png``
(the colour-mapped cloud), ``deviation_histogram.png``, ``deviation.ply`` (x, y, z and
the signed deviation as a scalar property).
"""

from __future__ import annotations

import os
import shutil

from ..params import PipelineParams
from ..types import ProgressFn
from .filter import load_scan_points
from .fit import load_patches
from .stages import Phase, register_stage
from .workspace import Workspace

DEVIATION_JSON = "deviation.json"


def _deviation(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..deviation import deviation_report, write_deviation_outputs

    points = load_scan_points(ws)
    report = deviation_report(points, load_patches(ws), params.deviation, progress)
    tmp = ws.work("deviation", "out")
    if tmp.exists():
        shutil.rmtree(tmp)
    paths = write_deviation_outputs(tmp, points, report, params.deviation)
    for path in paths.values():  # each file lands whole (rename within one file system)
        os.replace(path, ws.path(path.name))


register_stage("deviation", Phase("deviation", "deviation", None, None, _deviation))
