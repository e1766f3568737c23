"""Stage ``mesh``: the fast model, a triangle mesh of the filtered cloud (``mesh.ply``)."""

from __future__ import annotations

from ..params import PipelineParams
from ..types import Mesh, ProgressFn
from .filter import load_cloud
from .stages import Phase, register_stage
from .workspace import Workspace

MESH_PLY = "mesh.ply"
MESH_NPZ = "work/mesh/mesh.npz"
MESH_REPORT = "work/mesh/report.json"


def _mesh(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..errors import MeshingError
    from ..export import write_mesh_ply
    from ..meshing import build_mesh

    points, normals, _ = load_cloud(ws)
    if normals is None:
        raise MeshingError("the merged cloud has no normals (enable filtering.estimate_normals)")
    res = build_mesh(points, normals, params.meshing, progress)
    m = res.mesh
    ws.write_arrays(MESH_NPZ, vertices=m.vertices, triangles=m.triangles, normals=m.vertex_normals)
    with ws.atomic(MESH_PLY) as tmp:
        write_mesh_ply(tmp, m)
    ws.write_json(MESH_REPORT, {
        "method": res.method, "depth": res.depth, "spacing_mm": res.spacing_mm,
        "n_vertices": m.n_vertices, "n_triangles": m.n_triangles,
        "n_removed_by_density": res.n_removed_by_density,
        "n_removed_by_distance": res.n_removed_by_distance,
        "n_components_removed": res.n_components_removed, "repair": res.repair_counts,
        "radii_mm": list(res.radii_mm), "timings": res.timings})


def load_mesh(ws: Workspace) -> Mesh:
    a = ws.read_arrays(MESH_NPZ)
    return Mesh(a["vertices"], a["triangles"], a.get("normals"))


register_stage("mesh", Phase("mesh", "mesh", None, None, _mesh))
