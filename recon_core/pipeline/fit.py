"""Stage ``fit``: traditional modelling — segmentation, sections, B-spline patches.

Outputs: ``work/fit/model.json`` (kind, summary, patches' figures, warnings),
``work/fit/patches.npz`` (the surfaces, for the later stages), and the section
artifacts: a propeller's ``blade_parameters.csv`` and ``sections.png``; a hull's
``offsets.csv``, ``bodyplan.dxf``, ``bodyplan.png`` and ``sections/*.json|csv``.
"""

from __future__ import annotations

import numpy as np

from ..bspline import SurfaceArrays
from ..params import PipelineParams
from ..types import ProgressFn
from .filter import load_cloud
from .mesh import load_mesh
from .stages import Phase, register_stage
from .workspace import Workspace

MODEL = "work/fit/model.json"
PATCHES = "work/fit/patches.npz"


def _fit(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..filtering import estimate_spacing
    from ..modeling import model_object

    points, normals, _ = load_cloud(ws)
    mesh = load_mesh(ws)
    model = model_object(params.object.kind, points, normals, mesh, params.segmentation,
                         params.sections, params.fitting, estimate_spacing(points), progress)
    save_patches(ws, [(p.name, p.arrays) for p in model.patches])
    files = _write_section_files(ws, model, mesh)
    ws.write_json(MODEL, {
        "kind": model.kind, "summary": model.summary, "frame": model.frame.tolist(),
        "patches": [p.to_dict() for p in model.patches], "warnings": list(model.warnings),
        "files": files})


def _write_section_files(ws: Workspace, model, mesh) -> list[str]:
    from ..sections import (
        write_blade_table_csv,
        write_body_plan_dxf,
        write_body_plan_png,
        write_offsets_csv,
        write_sections_csv,
        write_sections_json,
    )

    written = []

    def put(name: str, writer) -> None:
        with ws.atomic(name) as tmp:
            writer(tmp)
        written.append(name)

    if model.kind == "propeller":
        put("blade_parameters.csv", lambda p: write_blade_table_csv(model.tables["blade_table"], p))
        put("sections.png", lambda p: _blade_sections_png(model, mesh, p))
    elif model.kind == "hull":
        st, wl = model.sections["stations"], model.sections["waterlines"]
        zs = model.summary["waterlines_z_mm"]
        bow = (model.summary.get("bulb") or {}).get("bow_sign", 1) > 0
        put("offsets.csv", lambda p: write_offsets_csv(model.tables["offsets"], p))
        put("bodyplan.dxf", lambda p: write_body_plan_dxf(st, zs, p, bow_towards_plus_x=bow))
        put("bodyplan.png", lambda p: write_body_plan_png(st, zs, p, bow_towards_plus_x=bow))
        for name, secs in (("stations", st), ("waterlines", wl)):
            put(f"sections/{name}.json", lambda p, s=secs: write_sections_json(s, p))
            put(f"sections/{name}.csv", lambda p, s=secs: write_sections_csv(s, p))
    return written


def _blade_sections_png(model, mesh, path) -> None:
    """Blade 0's expanded sections at every r/R (r·θ, x), as the paper draws them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..sections import blade_loops, unroll

    table = model.tables["blade_table"]
    T, R = table.T_world_prop, table.tip_radius_mm
    loops, _ = blade_loops(mesh, T, table.blade_count, R, table.r_over_R)
    fig, ax = plt.subplots(figsize=(9, 5), dpi=110)
    for i, x in enumerate(table.r_over_R):
        loop = loops[0, i]
        if np.isnan(loop).any():
            continue
        ux = unroll(loop, T, float(x) * R, 0.0)
        ax.plot(ux[:, 0], ux[:, 1], lw=1.0, label=f"r/R {x:.2f}")
    ax.set_xlabel("r·θ (mm)")
    ax.set_ylabel("x (mm)")
    ax.set_title("blade 0: expanded cylindrical sections")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)


def save_patches(ws: Workspace, patches: list[tuple[str, SurfaceArrays]]) -> None:
    arrays: dict[str, np.ndarray] = {"names": np.array([n for n, _ in patches])}
    for k, (_, a) in enumerate(patches):
        arrays[f"p{k}_deg"] = np.array([a.degree_u, a.degree_v])
        arrays[f"p{k}_ku"], arrays[f"p{k}_kv"], arrays[f"p{k}_ctrl"] = a.knots_u, a.knots_v, a.ctrl
        if a.weights is not None:
            arrays[f"p{k}_w"] = a.weights
    ws.write_arrays(PATCHES, **arrays)


def load_patches(ws: Workspace) -> list[tuple[str, SurfaceArrays]]:
    a = ws.read_arrays(PATCHES)
    out = []
    for k, name in enumerate(a["names"].tolist()):
        du, dv = (int(x) for x in a[f"p{k}_deg"])
        out.append((str(name), SurfaceArrays(du, dv, a[f"p{k}_ku"], a[f"p{k}_kv"], a[f"p{k}_ctrl"],
                                             a.get(f"p{k}_w"))))
    return out


register_stage("fit", Phase("fit", "model", None, None, _fit))
