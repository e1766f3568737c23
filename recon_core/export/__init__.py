"""CAD and mesh export: STEP / IGES through OpenCASCADE, meshes, Rhino 3DM, geomdl JSON.

Patches arrive as ``[(name, SurfaceArrays), ...]`` in millimetres (the fitting
stage's output). The modules follow the export steps:

    occ           SurfaceArrays <-> Geom_BSplineSurface, faces, shape queries, BRepMesh
    shell         faces sewn into open shells where neighbours meet
    trimming      split intersecting patches (blade into hub), keep the outer parts
    step_iges     STEP AP214 / IGES 5.3 writers (atomic) and the reader
    verify        read back: surfaces, a reference mesh, the acceptance check
    project       vectorised closest points on a patch (point inversion)
    meshes        PLY / STL / OBJ writers (numpy, binary where the format allows)
    rhino         Rhino 3DM (rhino3dm): NURBS surfaces and the mesh
    geomdl_json   geomdl's JSON exchange format

Names are resolved lazily, so ``from recon_core.export import write_stl`` does not
load OpenCASCADE.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "CadExportReport": "step_iges",
    "write_step": "step_iges",
    "write_iges": "step_iges",
    "JoinedModel": "trimming",
    "trim_and_join": "trimming",
    "CadVerification": "verify",
    "read_cad_faces": "verify",
    "read_cad_surfaces": "verify",
    "read_cad_mesh": "verify",
    "verify_cad_file": "verify",
    "write_mesh_ply": "meshes",
    "write_stl": "meshes",
    "write_obj": "meshes",
    "write_3dm": "rhino",
    "read_3dm_surfaces": "rhino",
    "write_geomdl_json": "geomdl_json",
    "read_geomdl_json": "geomdl_json",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'recon_core.export' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
