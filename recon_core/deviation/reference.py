"""Inspection against a reference model: the as-built scan against the design.

* STL / OBJ (optionally ``.gz``): read with :func:`recon_core.synthetic.load_mesh`
  (OBJ polygons fan-triangulated) in ``params.reference_unit``; distances to the
  triangles, signed by the pseudo-normal (:mod:`.mesh_distance`).
* STEP / IGES: through :mod:`recon_core.export` (OpenCASCADE). The faces'
  B-spline carrier surfaces give exact foot points (:mod:`.project`), but a CAD
  face is usually trimmed and the carrier extends past the trim. So the file is
  also tessellated (``read_cad_mesh``, which respects the trims, linear deflection
  ``params.cad_deflection_mm``) and each point keeps its exact B-spline distance
  only where it agrees with its distance to the trimmed tessellation within
  twice the deflection; elsewhere (the foot fell in a trimmed-away region) the
  mesh distance is used. Signs follow the faces' orientation in the file (the
  tessellation's normals), so a REVERSED face flips its carrier's S_u x S_v.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import ParameterError, ScanReadError
from ..params.deviation import DeviationParams
from ..types import Mesh, ProgressFn, report_progress
from .mesh_distance import project_on_mesh
from .project import project_points
from .report import DeviationReport, assemble_report, mesh_deviation_report

MESH_EXT = (".stl", ".obj")
CAD_EXT = (".step", ".stp", ".iges", ".igs")


def _ext(path: Path) -> str:
    suffixes = [s.lower() for s in path.suffixes]
    if len(suffixes) >= 2 and suffixes[-1] == ".gz":
        return suffixes[-2]
    return suffixes[-1] if suffixes else ""


def load_reference_mesh(path: str | os.PathLike, unit: str = "mm") -> Mesh:
    """A reference STL / OBJ as a :class:`Mesh` in millimetres (``unit``: the file's unit)."""
    from ..synthetic.meshes import load_mesh

    vertices, triangles = load_mesh(Path(path), unit=unit)
    return Mesh(vertices=vertices, triangles=triangles)


def _unique_names(names: list[str | None]) -> tuple[str, ...]:
    out: list[str] = []
    for k, name in enumerate(names):
        base = name or f"face{k}"
        out.append(base if base not in out else f"{base}#{k}")
    return tuple(out)


def cad_deviation_report(
    points: np.ndarray,
    path: str | os.PathLike,
    params: DeviationParams | None = None,
    progress: ProgressFn | None = None,
) -> DeviationReport:
    """Deviation of ``points`` (N, 3) mm from the faces of a STEP / IGES file (see module doc)."""
    from ..export import read_cad_faces, read_cad_mesh

    params = params or DeviationParams()
    deflection = params.cad_deflection_mm
    faces = read_cad_faces(path)
    names = _unique_names([name for name, _ in faces])
    report_progress(progress, 0.05, "deviation: tessellating the reference")
    mesh = read_cad_mesh(path, deflection)
    mp = project_on_mesh(points, mesh)
    report_progress(progress, 0.2, "deviation: projecting on the reference faces")
    exact = project_points(
        points,
        [s for _, s in faces],
        triangle_budget=params.seed_triangles,
        tol_mm=params.newton_tol_mm,
        max_iter=params.newton_max_iter,
        foot_tol_mm=params.newton_foot_tol_mm,
    )
    # orientation from the file: flip the carrier's sign where its normal opposes the mesh's
    flip = np.einsum("ij,ij->i", exact.normal, mp.normal) < 0
    d_exact = np.where(flip, -exact.distance, exact.distance)
    inside_trim = (
        exact.converged
        & ~(exact.on_boundary & (exact.tangential_mm > params.outside_margin_mm))
        & (np.abs(d_exact - mp.distance) <= 2.0 * deflection + 1e-9)
    )
    distances = np.where(inside_trim, d_exact, mp.distance)
    foot = np.where(inside_trim[:, None], exact.foot, mp.foot)
    outside = ~inside_trim & mp.on_boundary & (mp.tangential_mm > params.outside_margin_mm)
    n = len(distances)
    meta = {
        "exact_count": int(np.count_nonzero(inside_trim)),
        "mesh_count": int(n - np.count_nonzero(inside_trim)),
        "cad_deflection_mm": deflection,
        "n_faces": len(faces),
        "n_triangles": mesh.n_triangles,
    }
    report_progress(progress, 1.0, "deviation: done")
    return assemble_report(
        distances,
        exact.patch,
        names,
        outside,
        np.ones(n, dtype=bool),
        foot,
        params,
        "cad",
        deflection if meta["mesh_count"] else 0.0,
        meta,
    )


def reference_deviation_report(
    points: np.ndarray,
    path: str | os.PathLike,
    params: DeviationParams | None = None,
    progress: ProgressFn | None = None,
) -> DeviationReport:
    """Deviation of ``points`` (N, 3) mm from a reference model file (STL, OBJ, STEP, IGES).

    Raises ScanReadError for a missing file or an unsupported format.
    """
    params = params or DeviationParams()
    p = Path(path)
    if not p.is_file():
        raise ScanReadError(str(p), "reference model not found")
    ext = _ext(p)
    if ext in MESH_EXT:
        mesh = load_reference_mesh(p, params.reference_unit)
        return mesh_deviation_report(points, mesh, params, name=p.name)
    if ext in CAD_EXT:
        if params.reference_unit != "mm":
            raise ParameterError("STEP / IGES carry their own unit; leave reference_unit at 'mm'")
        return cad_deviation_report(points, p, params, progress)
    raise ScanReadError(
        str(p),
        f"unsupported reference format {ext or '(none)'!r}; "
        f"use one of {', '.join(MESH_EXT + CAD_EXT)}",
    )
