"""Stage ``filter``: chord deviation / outliers / normals per view (in its own frame,
on its scan lines), then the registered views merged, thinned and smoothed.

Outputs: ``work/filter/cloud.npz`` (points, normals, view index: the cloud every later
stage uses), ``work/filter/report.json`` (what each step removed) and the artifact
``merged.ply``.
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from ..params import PipelineParams
from ..types import ProgressFn, transform_normals, transform_points
from .ingest import view_index
from .register import registration_poses
from .stages import Phase, register_stage
from .store import load_view, save_view
from .workspace import Workspace

CLOUD = "work/filter/cloud.npz"
FILTER_REPORT = "work/filter/report.json"
MERGED_PLY = "merged.ply"


def _units(ws: Workspace, params: PipelineParams) -> list[str]:
    _, ok = registration_poses(ws)
    return [str(k) for k, good in enumerate(ok) if good]


def _filter_one(ws: Workspace, params: PipelineParams, unit: str, progress: ProgressFn | None) -> None:
    from ..filtering import filter_view

    k = int(unit)
    view = load_view(ws, view_index(ws)[k]["file"])
    filtered, reports = filter_view(view, params.filtering)
    save_view(ws, f"work/filter/view_{k:03d}.npz", filtered)
    ws.write_json(f"work/filter/view_{k:03d}.json", {
        "name": view.name, "n_in": len(view), "n_out": len(filtered),
        "steps": [asdict(r) for r in reports]})


def _merge(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..filtering import bilateral_filter, filter_merged
    from ..io import write_ply

    poses, ok = registration_poses(ws)
    pts, nrm, idx, per_view = [], [], [], []
    for k in (int(u) for u in _units(ws, params)):
        v = load_view(ws, f"work/filter/view_{k:03d}.npz")
        pts.append(transform_points(poses[k], v.points))
        nrm.append(transform_normals(poses[k], v.normals) if v.normals is not None else None)
        idx.append(np.full(len(v), k, dtype=np.int32))
        per_view.append(ws.read_json(f"work/filter/view_{k:03d}.json"))
    points = np.vstack(pts)
    normals = np.vstack(nrm) if all(n is not None for n in nrm) else None
    view_of = np.concatenate(idx)
    n_merged = points.shape[0]
    # thinning first, then the bilateral filter on its own: the deviation report measures
    # the thinned points as scanned, the mesh and the surfaces are built on the smoothed
    fp = params.filtering
    raw_pts, out_nrm, reports = filter_merged(points, normals, fp.model_copy(update={"bilateral": False}))
    out_pts = raw_pts
    if fp.bilateral and raw_pts.shape[0] >= 4:
        if out_nrm is None:
            from ..filtering import estimate_normals

            out_nrm = estimate_normals(raw_pts, fp.normals_k)
        out_pts, rep = bilateral_filter(raw_pts, out_nrm, k=fp.bilateral_k,
                                        sigma_d_mm=fp.bilateral_sigma_d_mm,
                                        sigma_n_mm=fp.bilateral_sigma_n_mm,
                                        iterations=fp.bilateral_iterations)
        reports.append(rep)
    if out_pts.shape[0] != n_merged:  # thinned: keep the view of the nearest kept point
        from scipy.spatial import cKDTree

        view_of = view_of[cKDTree(points).query(out_pts, k=1)[1]]
    ws.write_arrays(CLOUD, points=out_pts, points_raw=raw_pts, normals=out_nrm, view_index=view_of)
    write_ply(ws.path(MERGED_PLY), out_pts, normals=out_nrm, scalars={"view": view_of.astype(float)})
    ws.write_json(FILTER_REPORT, {
        "views": per_view,
        "merged": {"n_in": n_merged, "n_out": int(out_pts.shape[0]),
                   "steps": [asdict(r) for r in reports]},
    })


def load_cloud(ws: Workspace) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """The filtered, merged, smoothed cloud the mesh and the surfaces are built on:
    (points (N, 3), normals (N, 3) | None, view index (N,))."""
    a = ws.read_arrays(CLOUD)
    return a["points"], a.get("normals"), a["view_index"]


def load_scan_points(ws: Workspace) -> np.ndarray:
    """(N, 3) the filtered, merged points before smoothing: what the deviation measures."""
    return ws.read_arrays(CLOUD)["points_raw"]


register_stage("filter", Phase("filter", "views", _units, _filter_one, _merge))
