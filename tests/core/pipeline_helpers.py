"""Simulated jobs for the pipeline tests: scans written as files, run like a user would."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from recon_core import synthetic as syn
from recon_core.params import PipelineParams
from recon_core.pipeline import Workspace, run_pipeline
from recon_core.types import invert_rigid, transform_points


def run_job(scans, workdir: Path, params: dict | None = None, until: str = "report",
            fmt: str = "ply"):
    """Write the scans (PLY, or one E57 that carries each view's ``T_world_view_hint`` as
    its scan pose, the way a scanner's registration software exports a station), run the
    pipeline on them; returns the workspace."""
    hints = fmt == "e57" and all(s.view.T_world_view_hint is not None for s in scans)
    files = syn.write_scans(scans, workdir / "scans", fmt=fmt, with_pose_hints=hints)
    ws = Workspace(workdir / "job")
    for f in files:
        ws.add_input(f.name, f, copy=False)
    p = PipelineParams.model_validate({**(params or {}), "until": until})
    run_pipeline(ws, p)
    return ws


def estimated_poses(ws: Workspace) -> list[np.ndarray]:
    reg = ws.read_json("work/register/registration.json")
    return [np.asarray(v["T_world_view"]) for v in reg["views"]]


def T_true_est(scans, ws: Workspace) -> np.ndarray:
    """The map from the job's world (the reference view's frame) to the simulator's."""
    reg = ws.read_json("work/register/registration.json")
    r = int(reg["reference"])
    return scans[r].T_world_view @ invert_rigid(estimated_poses(ws)[r])


def to_truth(scans, ws: Workspace, points: np.ndarray) -> np.ndarray:
    return transform_points(T_true_est(scans, ws), points)


def under_keel_stations(V: np.ndarray) -> np.ndarray:
    """Three tripods under the hull in the dock (along the keel, off the centreline), so
    that the flat of bottom is seen at moderate incidence as a shipyard scans it."""
    lo, hi = V.min(axis=0), V.max(axis=0)
    c = 0.5 * (lo + hi)
    length = hi[0] - lo[0]
    z = lo[2] - 0.8 * (hi[2] - lo[2])
    return np.array([[c[0] + f * length, c[1] + s * 0.3 * (hi[1] - lo[1]), z]
                     for f, s in ((-0.3, 1.0), (0.0, -1.0), (0.3, 1.0))])
