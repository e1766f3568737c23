"""Write simulated scans to disk through the :mod:`recon_core.io` writers."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..errors import ExportError, ParameterError
from .scanner import SimulatedScan


def _truth(scans: Sequence[SimulatedScan], files: list[Path]) -> dict:
    return {
        "units": "mm",
        "convention": "p_world = T_world_view @ p_view (column vectors)",
        "views": [
            {
                "name": s.view.name,
                "file": files[min(i, len(files) - 1)].name,
                "T_world_view": s.T_world_view.tolist(),
                "station_world": s.station_world.tolist(),
                "n_points": len(s.view),
                "outlier_indices": np.flatnonzero(s.outlier_mask).tolist(),
            }
            for i, s in enumerate(scans)
        ],
    }


def write_scans(
    scans: Sequence[SimulatedScan],
    out_dir: str | Path,
    fmt: str = "ply",
    with_pose_hints: bool = False,
    *,
    truth_json: bool = False,
) -> list[Path]:
    """Write the views as scan files a user would upload.

    Args:
        scans: from :func:`simulate_scans`.
        out_dir: created if missing.
        fmt: ``"ply"``: one binary PLY per view, ``<view name>.ply``, with normals (if
            simulated), the intensity scalar and the row / col grid indices;
            ``"e57"``: one ``scans.e57`` holding every view (structured).
        with_pose_hints: store a pose per view: the view's ``T_world_view_hint`` when
            the simulation made one (``pose_hint_error``), else the true
            ``T_world_view``. E57: as each scan's pose (without hints: identity, the
            E57 way of saying "no pose"); PLY, which has no pose: in ``poses.json``
            (file name -> 4x4 list) beside the files.
        truth_json: also write ``ground_truth.json`` (true poses, stations, outlier
            indices), not listed in the result.

    Returns:
        the scan files written, in view order (one ``scans.e57`` for E57).

    Raises:
        ParameterError: unknown format or no scans; ExportError: the writer failed.
    """
    scans = list(scans)
    if not scans:
        raise ParameterError("write_scans: no scans to write")
    fmt = fmt.lower()
    if fmt not in ("ply", "e57"):
        raise ParameterError(f"write_scans: unknown format {fmt!r}; use 'ply' or 'e57'")
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ExportError(f"cannot create {out}: {exc}") from exc
    files: list[Path] = []
    hints = [s.view.T_world_view_hint if s.view.T_world_view_hint is not None
             else s.T_world_view for s in scans]
    if fmt == "ply":
        from ..io import write_ply

        for s in scans:
            v = s.view
            path = out / f"{v.name}.ply"
            scalars = {"intensity": v.intensity} if v.intensity is not None else None
            write_ply(path, v.points, normals=v.normals, scalars=scalars, row=v.row, col=v.col,
                      binary=True)
            files.append(path)
        if with_pose_hints:
            table = {f.name: np.asarray(h).tolist() for f, h in zip(files, hints, strict=True)}
            (out / "poses.json").write_text(json.dumps(table, indent=1))
    else:
        from ..io import write_views_e57

        path = out / "scans.e57"
        poses = hints if with_pose_hints else [np.eye(4) for _ in scans]
        write_views_e57(path, [s.view for s in scans], poses=poses)
        files.append(path)
    if truth_json:
        (out / "ground_truth.json").write_text(json.dumps(_truth(scans, files)))
    return files
