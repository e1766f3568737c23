"""Stage ``report``: ``report.json`` (versioned; ``report.schema.json`` at the repo root)
and the human report ``report.html`` (+ ``report.pdf``), from what the stages wrote.

Everything needed to reproduce the result (inputs with checksums, the effective
parameters, the library versions) and to judge it (registration per view and pair,
filtering counts, the mesh, the surfaces, deviation statistics and histogram, the
propeller's blade table or the hull's offsets, timings, warnings, artifacts).
"""

from __future__ import annotations

import datetime as dt
from importlib import metadata

from ..params import PipelineParams
from ..types import ProgressFn
from .stages import STAGES, Phase, register_stage, stage_done_marker
from .workspace import Workspace, sha256_file

REPORT_VERSION = "1"
REPORT_JSON = "report.json"
REPORT_HTML = "report.html"
REPORT_PDF = "report.pdf"
JOB_INFO = "job.json"  # written by the service: {"job_id": ..., "run": ...}

_LIBRARIES = ("hullscan", "numpy", "scipy", "open3d", "cadquery-ocp-novtk", "geomdl", "laspy",
              "pye57", "ezdxf", "rhino3dm", "pydantic")


def library_versions() -> dict[str, str]:
    out = {}
    for name in _LIBRARIES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    return out


def _ratio(num, den) -> float | None:
    """num / den, or None (JSON null) where a section value is undefined (NaN on disk
    reads back as null, see :mod:`.workspace`)."""
    if num is None or den is None or not den:
        return None
    return float(num) / float(den)


def _opt(ws: Workspace, rel: str):
    return ws.read_json(rel) if ws.exists(rel) else None


def build_report(ws: Workspace, params: PipelineParams) -> dict:
    """The report dict from the workspace (every section present as far as the job ran)."""
    from .ingest import VIEWS_INDEX

    views = _opt(ws, VIEWS_INDEX) or []
    inputs = []
    for k, item in enumerate(ws.inputs()):
        mine = [v for v in views if v["input"] == k]
        inputs.append({"name": item.name, "sha256": item.sha256, "size": item.size,
                       "unit": item.unit or (mine[0]["unit"] if mine else None),
                       "format": mine[0]["format"] if mine else None, "views": len(mine),
                       "n_points": int(sum(v["n_points"] for v in mine))})
    reg = _opt(ws, "work/register/registration.json") or {"views": [], "pairs": []}
    for p in reg.get("pairs", []):
        p.setdefault("inlier_rmse_mm", p.get("residual_mm"))
        p.setdefault("converged", bool(p.get("used")))
    model = _opt(ws, "work/fit/model.json") or {}
    dev = _opt(ws, "deviation.json")
    tol = params.deviation.tolerance_mm
    surfaces = []
    per_patch = (dev or {}).get("per_patch", {})
    for p in model.get("patches", []):
        st = per_patch.get(p["name"]) or {}
        surfaces.append({
            "name": p["name"], "kind": p["route"], "degree_u": p["degree"][0],
            "degree_v": p["degree"][1], "n_ctrl_u": p["n_ctrl"][0], "n_ctrl_v": p["n_ctrl"][1],
            "rational": p["rational"], "fit_rms_mm": p["rms_mm"], "fit_max_mm": p["max_mm"],
            "fit_converged": p["converged"], "n_points": p["n_points"],
            "rms_mm": st.get("rms_mm", p["rms_mm"]),
            "max_deviation_mm": max(abs(st.get("min_mm", 0.0)), abs(st.get("max_mm", 0.0)))
            if st else p["max_mm"],
            "tolerance_mm": tol,
            "within_tolerance": bool(st.get("within_tolerance", 0.0) >= 0.95) if st else None,
        })
    deviation = None
    if dev is not None:
        # DeviationReport.to_dict(), plus the overall statistics and histogram on top
        deviation = {k: v for k, v in dev.items() if k != "params"}
        deviation["n_points"] = int(dev.get("n_points", dev["stats"]["count"]))
        deviation["statistics"] = {k: v for k, v in dev["stats"].items() if k != "histogram"}
        deviation["histogram"] = dev["stats"]["histogram"]
        deviation["tolerance_mm"] = tol
    propeller = hull = None
    summary = model.get("summary", {})
    if model.get("kind") == "propeller":
        propeller = {"Z": summary["blade_count"], "diameter_mm": summary["diameter_mm"],
                     "hub_radius_mm": 0.5 * summary["hub_diameter_mm"],
                     "hub_diameter_mm": summary["hub_diameter_mm"],
                     "right_handed": summary["right_handed"],
                     "axis_point_mm": summary["axis_point_mm"], "axis_dir": summary["axis_dir"],
                     "blade_parameters": [
                         dict(row, pitch_over_D=_ratio(row.get("pitch_mm"), summary["diameter_mm"]))
                         for row in summary["blade_parameters"]],
                     "files": ["blade_parameters.csv", "sections.png"]}
    elif model.get("kind") == "hull":
        hull = {k: summary[k] for k in ("length_mm", "beam_mm", "depth_mm", "bulb", "regions",
                                         "stations_x_mm", "waterlines_z_mm")}
        hull["offsets"] = _offsets(ws)
        hull["files"] = ["offsets.csv", "bodyplan.dxf", "bodyplan.png", "sections/stations.json",
                         "sections/waterlines.json"]
    verdict = None
    if deviation is not None and deviation["stats"].get("within_tolerance") is not None:
        share = float(deviation["stats"]["within_tolerance"])
        need = params.deviation.required_share
        # a view the registration leaves nearly free can slide along the surface into
        # itself (a blade along its helix, a strake along the hull): the deviation cannot
        # see that, so the verdict says it instead of passing silently
        weak = [v.get("name", "?") for v in reg.get("views", [])
                if v.get("weakly_constrained") and not v.get("failed")]
        caveat = (f"; registration weakly constrained for {len(weak)} view(s) "
                  f"({', '.join(map(str, weak))}): a slide along the surface does not show in "
                  "the deviation, check the registration warnings" if weak else "")
        verdict = {"pass": share >= need, "share_within_tolerance": share,
                   "required_share": need, "tolerance_mm": tol,
                   "weakly_constrained_views": weak,
                   "message": f"{'PASS' if share >= need else 'FAIL'}: {100 * share:.1f} % of the "
                              f"points within ±{tol:g} mm (required {100 * need:.0f} %){caveat}"}
    timings = {}
    for stage in STAGES:
        done = _opt(ws, stage_done_marker(stage))
        if done is not None:
            timings[stage] = float(done["seconds"])
    warnings = list(reg.get("warnings", [])) + list(model.get("warnings", []))
    job = _opt(ws, JOB_INFO) or {}
    return {
        "report_version": REPORT_VERSION,
        "job_id": job.get("job_id"),
        "run": job.get("run", 1),
        "created": dt.datetime.now(dt.UTC).isoformat(),
        "object_kind": model.get("kind", params.object.kind),
        "object": {"kind": model.get("kind", params.object.kind)},
        "verdict": verdict,
        "inputs": inputs,
        "parameters": params.model_dump(mode="json"),
        "library_versions": library_versions(),
        "registration": reg,
        "filtering": _opt(ws, "work/filter/report.json") or {},
        "mesh": _opt(ws, "work/mesh/report.json") or {},
        "model": {k: v for k, v in model.items() if k in ("kind", "frame", "summary", "files")},
        "surfaces": surfaces,
        "deviation": deviation,
        "propeller": propeller,
        "hull": hull,
        "export": _opt(ws, "work/export/report.json"),
        "timings": timings,
        "warnings": warnings,
        "artifacts": [],
    }


def _offsets(ws: Workspace) -> dict | None:
    """The offsets table as nested lists (x_mm, z_mm, half_breadth_mm[x][z], None = no surface)."""
    if not ws.exists("offsets.csv"):
        return None
    from ..sections import read_offsets_csv

    t = read_offsets_csv(ws.path("offsets.csv"))
    hb = [[None if v != v else float(v) for v in row] for row in t.half_breadth_mm.tolist()]
    return {"x_mm": t.x_mm.tolist(), "z_mm": t.z_mm.tolist(), "half_breadth_mm": hb}


def list_artifacts(ws: Workspace) -> list[dict]:
    """Every artifact file of the workspace (top level and ``sections/``) with its checksum."""
    from .artifacts import artifact_paths, media_type

    out = []
    for p in artifact_paths(ws.root):
        rel = p.relative_to(ws.root).as_posix()
        out.append({"name": rel, "size": p.stat().st_size, "sha256": sha256_file(p),
                    "media_type": media_type(rel)})
    return out


def _report(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from .report_html import render_report_html
    from .report_pdf import write_report_pdf

    report = build_report(ws, params)
    # the human reports first, so that report.json can list them with their checksums
    report["artifacts"] = list_artifacts(ws) + [{"name": REPORT_JSON}]
    with ws.atomic(REPORT_HTML) as tmp:
        tmp.write_text(render_report_html(report, ws.root), encoding="utf-8")
    with ws.atomic(REPORT_PDF) as tmp:
        write_report_pdf(report, ws.root, tmp)
    report["artifacts"] = [a for a in list_artifacts(ws) if a["name"] != REPORT_JSON] + \
        [{"name": REPORT_JSON, "media_type": "application/json"}]
    ws.write_json(REPORT_JSON, report)


register_stage("report", Phase("report", "report", None, None, _report))
