"""The deviation report: signed distances of a scan to the fitted patches (or a reference
model), which patch each point belongs to, the points not covered by any surface,
and the statistics overall and per patch (the paper's error analysis, §1 of DESIGN.md).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..bspline import SurfaceArrays
from ..errors import ParameterError
from ..params.deviation import DeviationParams
from ..types import Mesh, ProgressFn
from .mesh_distance import project_on_mesh
from .project import project_points
from .stats import DeviationStats, deviation_stats


@dataclass(frozen=True, eq=False)
class DeviationReport:
    """Deviation of N points (mm).

    Attributes:
        distances: (N,) float64 signed distance to the closest patch (positive on
            the side the patch normal S_u x S_v, or the mesh's face normal, points to).
        patch: (N,) int64 index into ``patch_names`` of the closest patch.
        patch_names: the names of the patches (or ``("reference",)`` for a mesh).
        outside: (N,) bool, the point lies beyond a patch edge by more than the
            margin: not covered by the surface, left out of the statistics.
        converged: (N,) bool, the foot point was found to tolerance (always True
            for a mesh); points that failed are left out of the statistics too.
        foot: (N, 3) float64 foot points.
        stats: statistics over the counted points (neither outside nor failed).
        per_patch: the same per patch name (every patch, possibly with count 0).
        outside_count, unconverged_count: how many points were left out, and why.
        method: "bspline" (exact foot points on the patches), "mesh" or "cad".
        surface_error_mm: how far the geometry used may be from the reference:
            0 for B-spline patches (exact), the chord error for a mesh bound, ...
        meta: free-form figures of the method (seed chord error, iterations, ...).
    """

    distances: np.ndarray
    patch: np.ndarray
    patch_names: tuple[str, ...]
    outside: np.ndarray
    converged: np.ndarray
    foot: np.ndarray
    stats: DeviationStats
    per_patch: dict[str, DeviationStats]
    outside_count: int
    unconverged_count: int
    method: str
    surface_error_mm: float = 0.0
    meta: dict = field(default_factory=dict)

    @property
    def counted(self) -> np.ndarray:
        """(N,) bool, the points the statistics are over."""
        return ~self.outside & self.converged

    def to_dict(self) -> dict:
        """The JSON report (no per-point arrays)."""
        return {
            "method": self.method,
            "n_points": int(self.distances.shape[0]),
            "counted": int(self.stats.count),
            "outside_count": self.outside_count,
            "unconverged_count": self.unconverged_count,
            "surface_error_mm": self.surface_error_mm,
            "stats": self.stats.to_dict(),
            "per_patch": {name: s.to_dict() for name, s in self.per_patch.items()},
            "meta": dict(self.meta),
        }


def assemble_report(
    distances: np.ndarray,
    patch: np.ndarray,
    names: tuple[str, ...],
    outside: np.ndarray,
    converged: np.ndarray,
    foot: np.ndarray,
    params: DeviationParams,
    method: str,
    surface_error_mm: float,
    meta: dict,
) -> DeviationReport:
    counted = ~outside & converged
    d = distances[counted]

    def stats(x: np.ndarray) -> DeviationStats:
        return deviation_stats(
            x,
            params.tolerance_mm,
            params.histogram_bins,
            params.histogram_range,
            params.histogram_limit_mm,
        )

    per = {name: stats(distances[counted & (patch == k)]) for k, name in enumerate(names)}
    return DeviationReport(
        distances=distances,
        patch=patch,
        patch_names=names,
        outside=outside,
        converged=converged,
        foot=foot,
        stats=stats(d),
        per_patch=per,
        outside_count=int(np.count_nonzero(outside)),
        unconverged_count=int(np.count_nonzero(~converged)),
        method=method,
        surface_error_mm=float(surface_error_mm),
        meta=meta,
    )


def _names(surfaces: Sequence[tuple[str, SurfaceArrays]]) -> tuple[tuple[str, ...], list]:
    if not surfaces:
        raise ParameterError("no surfaces for the deviation report")
    names, surfs = [], []
    for item in surfaces:
        if not (isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], SurfaceArrays)):
            raise ParameterError("surfaces must be a list of (name, SurfaceArrays) pairs")
        names.append(str(item[0]))
        surfs.append(item[1])
    if len(set(names)) != len(names):
        raise ParameterError(f"patch names must be unique, got {names}")
    return tuple(names), surfs


def deviation_report(
    points: np.ndarray,
    surfaces: Sequence[tuple[str, SurfaceArrays]],
    params: DeviationParams | None = None,
    progress: ProgressFn | None = None,
) -> DeviationReport:
    """Signed deviation of ``points`` (N, 3) mm from named B-spline / NURBS patches.

    Exact foot points (tessellation seed + Newton, :func:`.project.project_points`);
    each point takes the closest patch; points beyond a patch edge by more than
    ``params.outside_margin_mm`` are reported as outside, not as deviation.
    """
    params = params or DeviationParams()
    names, surfs = _names(surfaces)
    pr = project_points(
        points,
        surfs,
        triangle_budget=params.seed_triangles,
        tol_mm=params.newton_tol_mm,
        max_iter=params.newton_max_iter,
        foot_tol_mm=params.newton_foot_tol_mm,
        progress=progress,
    )
    outside = pr.on_boundary & (pr.tangential_mm > params.outside_margin_mm)
    meta = {
        "seed_chord_error_mm": pr.seed_chord_error_mm,
        "max_evaluations": int(pr.evaluations.max()),
        "mean_evaluations": float(pr.evaluations.mean()),
    }
    return assemble_report(
        pr.distance, pr.patch, names, outside, pr.converged, pr.foot, params, "bspline", 0.0, meta
    )


def mesh_deviation_report(
    points: np.ndarray,
    mesh: Mesh,
    params: DeviationParams | None = None,
    name: str = "reference",
    surface_error_mm: float = 0.0,
) -> DeviationReport:
    """Signed deviation of ``points`` (N, 3) mm from a triangle mesh (sign by pseudo-normal)."""
    params = params or DeviationParams()
    mp = project_on_mesh(points, mesh)
    n = len(mp.distance)
    outside = mp.on_boundary & (mp.tangential_mm > params.outside_margin_mm)
    meta = {
        "n_triangles": int(np.asarray(mesh.triangles).shape[0]),
        "features": {
            k: int(np.count_nonzero(mp.feature == i))
            for i, k in enumerate(("face", "edge", "vertex"))
        },
    }
    return assemble_report(
        mp.distance,
        np.zeros(n, dtype=np.int64),
        (name,),
        outside,
        np.ones(n, dtype=bool),
        mp.foot,
        params,
        "mesh",
        surface_error_mm,
        meta,
    )
