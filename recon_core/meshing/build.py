"""The fast-modelling stage: points → mesh → repair → small components → smoothing.

The paper's "fast modeling" (DESIGN §1): triangulate the cloud, then smooth and repair
the mesh. ``build_mesh`` reads :class:`~recon_core.params.meshing.MeshParams` and calls
the plain-valued functions of this package; the result says what each step removed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..filtering.report import check_normals, check_points
from ..filtering.spacing import estimate_spacing
from ..params.meshing import MeshParams
from ..types import Mesh, ProgressFn, report_progress
from .cleanup import remove_small_components_counted, repair_counted, taubin_smooth
from .ops import vertex_normals
from .pivoting import ball_pivoting_mesh, ball_pivoting_radii
from .poisson import poisson_reconstruct


@dataclass(frozen=True, eq=False)
class MeshResult:
    """The stage's mesh and what happened.

    Attributes:
        mesh: the final mesh (vertex normals set; Poisson: ``vertex_scalars["density"]``).
        method: "poisson" or "ball_pivoting".
        depth: the Poisson octree depth used (None for ball pivoting).
        spacing_mm: the point spacing the lengths were derived from.
        n_removed_by_density: Poisson vertices dropped below the density quantile.
        n_removed_by_distance: Poisson vertices dropped as too far from the input.
        n_components_removed: small components dropped.
        repair_counts: what :func:`~.cleanup.repair` removed, by kind.
        timings: seconds per step.
        radii_mm: ball radii (ball pivoting only).
    """

    mesh: Mesh
    method: str
    depth: int | None
    spacing_mm: float
    n_removed_by_density: int = 0
    n_removed_by_distance: int = 0
    n_components_removed: int = 0
    repair_counts: dict[str, int] = field(default_factory=dict)
    timings: dict[str, float] = field(default_factory=dict)
    radii_mm: tuple[float, ...] = ()


def build_mesh(
    points: np.ndarray,
    normals: np.ndarray,
    params: MeshParams | None = None,
    progress: ProgressFn | None = None,
) -> MeshResult:
    """Mesh oriented points (N, 3) / (N, 3) by ``params.method``, then repair, drop small
    components and smooth (module docstring). Raises MeshingError / ResourceLimitError."""
    params = MeshParams() if params is None else params
    pts = check_points(points, min_points=10)
    nrm = check_normals(normals, pts.shape[0])
    timings: dict[str, float] = {}
    report_progress(progress, 0.0, "meshing: spacing")
    t = time.perf_counter()
    spacing = estimate_spacing(pts)
    timings["spacing"] = time.perf_counter() - t

    depth: int | None = None
    n_density = n_distance = 0
    radii: tuple[float, ...] = ()
    report_progress(progress, 0.05, f"meshing: {params.method}")
    if params.method == "poisson":
        limit = None if params.memory_limit_gb is None else params.memory_limit_gb * 1e9
        res = poisson_reconstruct(
            pts,
            nrm,
            depth=params.depth,
            density_quantile=params.density_quantile,
            spacing_mm=spacing,
            trim_distance_spacings=params.trim_distance_spacings,
            cell_spacings=params.cell_spacings,
            scale=params.scale,
            min_depth=params.depth_min,
            max_depth=params.depth_max,
            memory_limit_bytes=limit,
            memory_fraction=params.memory_fraction,
        )
        mesh, depth = res.mesh, res.depth
        n_density, n_distance = res.n_removed_by_density, res.n_removed_by_distance
        timings["poisson"] = res.seconds_poisson
        timings["trim"] = res.seconds_trim
    else:
        radii = tuple(ball_pivoting_radii(pts, params.bpa_radii_spacings, spacing))
        t = time.perf_counter()
        mesh = ball_pivoting_mesh(pts, nrm, list(radii))
        timings["ball_pivoting"] = time.perf_counter() - t

    counts: dict[str, int] = {}
    if params.repair:
        report_progress(progress, 0.7, "meshing: repair")
        t = time.perf_counter()
        mesh, counts = repair_counted(mesh)
        timings["repair"] = time.perf_counter() - t
    n_components = 0
    if params.min_component_fraction > 0:
        report_progress(progress, 0.8, "meshing: small components")
        t = time.perf_counter()
        mesh, n_components = remove_small_components_counted(mesh, params.min_component_fraction)
        timings["components"] = time.perf_counter() - t
    if params.smooth_iterations > 0:
        report_progress(progress, 0.9, "meshing: Taubin smoothing")
        t = time.perf_counter()
        mesh = taubin_smooth(mesh, params.smooth_iterations, params.taubin_lambda, params.taubin_mu)
        timings["smooth"] = time.perf_counter() - t
    mesh = Mesh(
        mesh.vertices,
        mesh.triangles,
        vertex_normals(mesh.vertices, mesh.triangles),
        mesh.vertex_scalars,
    )
    report_progress(progress, 1.0, "meshing: done")
    return MeshResult(
        mesh=mesh,
        method=params.method,
        depth=depth,
        spacing_mm=spacing,
        n_removed_by_density=n_density,
        n_removed_by_distance=n_distance,
        n_components_removed=n_components,
        repair_counts=counts,
        timings=timings,
        radii_mm=radii,
    )
