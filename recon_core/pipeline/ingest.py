"""Stage ``ingest``: every input file read into views (one per scan), per file."""

from __future__ import annotations

from ..errors import ParameterError
from ..params import PipelineParams
from ..types import ProgressFn
from .stages import Phase, register_stage
from .store import load_view, save_view
from .workspace import Workspace

VIEWS_INDEX = "work/ingest/views.json"


def _units(ws: Workspace, params: PipelineParams) -> list[str]:
    items = ws.inputs()
    if not items:
        raise ParameterError("the job has no scan files")
    return [str(k) for k in range(len(items))]


def _read(ws: Workspace, params: PipelineParams, unit: str, progress: ProgressFn | None) -> None:
    from ..io import read_scan

    k = int(unit)
    item = ws.inputs()[k]
    p = params.ingest
    views = read_scan(ws.input_path(item), unit=item.unit or p.read_unit(), name=item.name,
                      max_points=p.max_points_per_view, oversize=p.oversize)
    entries = []
    for s, v in enumerate(views):
        rel = f"work/ingest/in{k:03d}_{s:03d}.npz"
        save_view(ws, rel, v)
        entries.append({"file": rel, "name": v.name, "input": k, "n_points": len(v),
                        "structured": v.is_structured, "has_pose_hint": v.T_world_view_hint is not None,
                        "unit": v.meta.get("unit"), "format": v.meta.get("format")})
    ws.write_json(f"work/ingest/in{k:03d}.json", entries)


def _collect(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    entries = []
    for k in range(len(ws.inputs())):
        entries.extend(ws.read_json(f"work/ingest/in{k:03d}.json"))
    ws.write_json(VIEWS_INDEX, entries)


def view_index(ws: Workspace) -> list[dict]:
    """The views of the job, in input order (after ``ingest``)."""
    return ws.read_json(VIEWS_INDEX)


def load_views(ws: Workspace) -> list:
    return [load_view(ws, e["file"]) for e in view_index(ws)]


register_stage("ingest", Phase("ingest", "read", _units, _read, _collect))
