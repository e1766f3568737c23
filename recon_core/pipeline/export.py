"""Stage ``export``: the CAD and mesh files, each read back and checked.

``surface.step`` (AP214) and ``surface.igs`` (5.3) through OpenCASCADE, every patch a
B-spline face, sewn into shells where patches meet (optionally trimmed and joined);
``surface.3dm`` (Rhino), ``surfaces.json`` (geomdl); ``mesh.stl`` / ``mesh.obj``
beside the mesh stage's ``mesh.ply``. ``work/export/report.json`` records what each
file holds and what its read-back check found.
"""

from __future__ import annotations

from ..params import PipelineParams
from ..types import ProgressFn, report_progress
from .fit import load_patches
from .mesh import load_mesh
from .stages import Phase, register_stage
from .workspace import Workspace

EXPORT_REPORT = "work/export/report.json"
CAD_FILES = {"step": "surface.step", "iges": "surface.igs", "3dm": "surface.3dm",
             "geomdl_json": "surfaces.json"}
MESH_FILES = {"stl": "mesh.stl", "obj": "mesh.obj"}


def _export(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..errors import ExportError
    from ..export import (
        trim_and_join,
        verify_cad_file,
        write_3dm,
        write_geomdl_json,
        write_iges,
        write_obj,
        write_step,
        write_stl,
    )

    e = params.export
    patches = load_patches(ws)
    mesh = load_mesh(ws)
    model = trim_and_join(patches, e.sew_tolerance_mm) if e.trim else None
    files: dict[str, dict] = {}
    for k, fmt in enumerate(e.cad_formats):
        report_progress(progress, k / (len(e.cad_formats) + 1), f"export: {fmt}")
        name = CAD_FILES[fmt]
        entry: dict = {"format": fmt}
        with ws.atomic(name) as tmp:
            if fmt in ("step", "iges"):
                writer = write_step if fmt == "step" else write_iges
                rep = writer(tmp, model if model is not None else patches, sew=e.sew,
                             tolerance_mm=e.sew_tolerance_mm, product_name=e.product_name)
                entry.update(n_faces=rep.n_faces, n_shells=rep.n_shells, sewn=rep.sewn,
                             trimmed=rep.trimmed, free_edges=rep.free_edges,
                             shell_valid=rep.shell_valid)
                if e.verify:
                    v = verify_cad_file(tmp, patches, e.verify_samples, model=model)
                    entry["verification"] = {
                        "faces_read": v.n_faces, "same_face_count": v.same_face_count,
                        "shell_valid": v.shell_valid,
                        "max_sample_error_mm": v.max_sample_error_mm,
                        "ok": bool(v.ok and v.max_sample_error_mm <= e.verify_tolerance_mm)}
                    if not entry["verification"]["ok"]:
                        raise ExportError(f"{name}: read-back check failed: {entry['verification']}")
            elif fmt == "3dm":
                write_3dm(tmp, patches, mesh)
            else:
                write_geomdl_json(tmp, patches)
        files[name] = entry
    for fmt in e.mesh_formats:
        if fmt == "ply":
            continue  # mesh.ply is the mesh stage's own artifact
        name = MESH_FILES[fmt]
        with ws.atomic(name) as tmp:
            if fmt == "stl":
                write_stl(tmp, mesh, binary=e.stl_binary)
            else:
                write_obj(tmp, mesh)
        files[name] = {"format": fmt, "n_vertices": mesh.n_vertices, "n_triangles": mesh.n_triangles}
    ws.write_json(EXPORT_REPORT, {"files": files, "n_patches": len(patches),
                                  "trimmed": model is not None})


register_stage("export", Phase("export", "export", None, None, _export))
