"""Any other object (a bunny, a casting): least-squares height-field patches.

The cloud is split by the direction its normals face: each point joins the one of
the six principal directions (± the cloud's PCA axes) its normal is nearest; each
connected piece of a direction's points (voxel adjacency) is nearly a height field
over the plane normal to that direction, and is fitted there by direct least
squares (``recon_core.fitting.fit_surface``). Untrimmed: each patch stands for its
piece only (deviation reports the rest as outside).
"""

from __future__ import annotations

import numpy as np

from ..errors import FittingError
from ..fitting import PlaneBase
from ..params.fitting import FitParams
from ..segmentation.blades import voxel_components
from ..types import ProgressFn, report_progress
from .common import lsq_fit
from .result import ModelResult, Patch

MIN_PATCH_FRACTION = 0.02
MAX_GRID = 256


def model_generic(points: np.ndarray, normals: np.ndarray, fit_params: FitParams,
                  spacing_mm: float, progress: ProgressFn | None = None) -> ModelResult:
    """Height-field patches of an arbitrary cloud (N, 3) with unit normals (N, 3)."""
    if normals is None:
        raise FittingError("generic modelling needs normals")
    c = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - c, full_matrices=False)
    dirs = np.vstack([vt, -vt])  # (6, 3)
    label = np.argmax(normals @ dirs.T, axis=1)
    extent = float(np.ptp(points, axis=0).max())
    voxel = max(3.0 * spacing_mm, extent / MAX_GRID)
    min_points = max(500, int(MIN_PATCH_FRACTION * points.shape[0]))
    patches, warnings = [], []
    for d in range(6):
        sel = np.flatnonzero(label == d)
        if sel.size < min_points:
            continue
        comp = voxel_components(points[sel], voxel)
        ids, counts = np.unique(comp, return_counts=True)
        for cid in ids[counts >= min_points]:
            members = sel[comp == cid]
            n = dirs[d]
            e_u = vt[(d % 3 + 1) % 3]
            e_v = np.cross(n, e_u)
            base = PlaneBase(origin=points[members].mean(axis=0), axis_u=e_u, axis_v=e_v)
            try:
                f = lsq_fit(points[members], fit_params, base)
            except FittingError as e:
                warnings.append(f"patch {len(patches)}: {e}")
                continue
            patches.append(Patch(f"patch_{len(patches)}", f.arrays, "lsq", f.rms_mm, f.max_mm,
                                 int(members.size), f.converged, members))
        report_progress(progress, (d + 1) / 6, f"generic: direction {d + 1} of 6")
    if not patches:
        raise FittingError("generic: no piece of the cloud is large enough for a patch")
    summary = {"n_patches": len(patches), "voxel_mm": voxel,
               "points_in_patches": int(sum(p.n_points for p in patches))}
    return ModelResult("generic", tuple(patches), summary, {}, np.eye(4), {}, tuple(warnings))
