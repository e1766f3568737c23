"""Voxel thinning of a merged cloud, returning indices so attributes follow.

The cloud is hashed into cubic voxels of edge ``voxel_mm`` (integer cell coordinates
packed into one int64 key, sorted once). Open3D's ``voxel_down_sample`` replaces each
voxel by the mean of its points, which blurs a sharp edge and leaves no index into the
input; we keep, per voxel, the input point nearest the voxel's mean, so normals,
intensities and view labels of the kept points are the input's. The voxel count (and
so the number of kept points) is Open3D's (same grid origin; tested).
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .report import FilterStepReport, Timer, check_points


def voxel_keys(points: np.ndarray, voxel_mm: float, origin: np.ndarray | None = None) -> np.ndarray:
    """(N,) int64 key of each point's voxel (cells counted from ``origin``, default the min corner)."""
    pts = check_points(points)
    if not (np.isfinite(voxel_mm) and voxel_mm > 0):
        raise ParameterError(f"voxel size must be > 0 mm, got {voxel_mm}")
    lo = pts.min(axis=0) if origin is None else np.asarray(origin, dtype=np.float64)
    cell = np.floor((pts - lo) / voxel_mm).astype(np.int64)
    if (cell < 0).any():
        raise ParameterError("voxel origin must not lie above any point")
    dims = cell.max(axis=0) + 1
    if float(dims[0]) * float(dims[1]) * float(dims[2]) >= 2.0**62:
        raise ParameterError(
            f"voxel {voxel_mm} mm is too small for the cloud's extent ({dims} cells)"
        )
    return (cell[:, 0] * dims[1] + cell[:, 1]) * dims[2] + cell[:, 2]


def voxel_thin(points: np.ndarray, voxel_mm: float) -> tuple[np.ndarray, FilterStepReport]:
    """Indices (K,) int64, ascending, of one point per occupied voxel: the one nearest the
    voxel's mean (module docstring). The grid starts half a voxel below the minimum
    corner, as Open3D's does."""
    with Timer() as timer:
        pts = check_points(points)
        keys = voxel_keys(pts, voxel_mm, origin=pts.min(axis=0) - 0.5 * voxel_mm)
        order = np.argsort(keys, kind="stable")
        k_sorted = keys[order]
        start = np.flatnonzero(np.r_[True, k_sorted[1:] != k_sorted[:-1]])
        count = np.diff(np.r_[start, k_sorted.size])
        p_sorted = pts[order]
        mean = np.add.reduceat(p_sorted, start, axis=0) / count[:, None]
        group = np.repeat(np.arange(start.size), count)
        d2 = ((p_sorted - mean[group]) ** 2).sum(axis=1)
        # within each voxel (contiguous in `order`), the first entry of least d2
        at_min = np.flatnonzero(d2 == np.minimum.reduceat(d2, start)[group])
        first = at_min[np.r_[True, group[at_min][1:] != group[at_min][:-1]]]
        kept = np.sort(order[first])
    return kept, FilterStepReport(
        name="voxel_thinning",
        n_in=int(pts.shape[0]),
        n_removed=int(pts.shape[0] - kept.size),
        params={"voxel_mm": float(voxel_mm), "n_voxels": int(start.size)},
        seconds=timer.seconds,
    )
