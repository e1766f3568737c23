"""Least-squares charts for the parts of a hull the skinned sides do not cover.

The ends beyond the skinned stations (a bow above a bulb, a stem, a transom with its
overhang, a skeg, a rudder, a sonar dome) are not simple sections. They are cut into
*charts*, each the graph of a function over a plane of the hull frame, and every chart
is fitted by direct least squares (Weiss et al. 2002 on a base plane, via
:func:`recon_core.fitting.fit_surface_uv`):

1. every point takes the axis of the hull frame (±x, ±y, ±z) its outward normal is
   nearest to (six classes, the normal within 54.7° of its axis): over the plane
   normal to that axis the surface is locally a graph;
2. the points of a class are split into connected pieces on a voxel grid
   (26-adjacency, ``scipy.ndimage.label``): a rudder's side and the hull's side are
   different charts, so are the tops of a bulb and of the deck;
3. each piece large enough, without its thin tails (what a morphological opening of
   its (u, v) occupancy grid removes, :data:`TAIL_CELLS`: a chain of stray points along
   a knife-edge keel would stretch the chart's rectangle over a region it has no data
   in; a piece that is all strip is kept whole), is fitted over its plane (u, v along
   the two other axes),
   together with its *seam band*: the points of its class and of its sheet (the same
   connected piece of the whole cloud's class, other patches' points included) within
   :data:`SEAM_VOXELS` voxels of it. The chart then agrees with its neighbour (a skinned
   side) across the seam instead of bending off beyond its own data, where the scan
   points near the seam would find it closest.

Each chart stands for its piece only (``Patch.point_index``); the B-spline covers the
piece's bounding rectangle and is held by the thin-plate term beyond the data.
Departure from a shipyard's practice: the charts meet along the 45° lines of the
normal, not along feature lines, and are not trimmed.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from ...errors import FittingError, ParameterError
from ...fitting import fit_surface_uv
from ...params.fitting import FitParams
from ...segmentation.blades import voxel_components
from ..common import transform_surface
from ..result import Patch

#: the six axes (hull frame) and the plane axes (u, v) of their charts
AXES = np.array([[0, 1, 0], [0, -1, 0], [0, 0, -1], [0, 0, 1], [1, 0, 0], [-1, 0, 0]], float)
PLANE_UV = ((0, 2), (0, 2), (0, 1), (0, 1), (1, 2), (1, 2))
MAX_GRID = 2048  # voxels along the longest side at most
TAIL_CELLS = 2  # a piece's parts narrower than 2 * TAIL_CELLS + 1 voxels are tails, cut off
SEAM_VOXELS = 30  # the seam band's width (voxels) beyond a chart's own points
#: what a fit of ours may raise on a difficult (not a wrong) input; the hull modeller
#: then leaves that part to the charts (or drops a chart) with a warning instead of
#: failing the job (ParameterError: from the inputs we derive, e.g. a station run turned
#: the other way; the caller's own inputs are checked before)
FIT_ERRORS = (FittingError, ParameterError, np.linalg.LinAlgError, ValueError)


def normal_classes(normals_h: np.ndarray) -> np.ndarray:
    """(N,) index into :data:`AXES` of the axis each (hull-frame) normal is nearest to."""
    return np.argmax(normals_h @ AXES.T, axis=1)


def chart_voxel(points: np.ndarray, spacing_mm: float) -> float:
    """The voxel edge for the pieces: three point spacings, at most MAX_GRID per side."""
    return max(3.0 * spacing_mm, float(np.ptp(points, axis=0).max()) / MAX_GRID)


def fit_graph(points_h: np.ndarray, axis: int, fit: FitParams, max_points: int,
              rng: np.random.Generator):
    """Least-squares fit of hull-frame points as a graph over the plane of ``axis``
    (:data:`PLANE_UV`); at most ``max_points`` of them (a seeded sample) are fitted."""
    iu, iv = PLANE_UV[axis]
    q = points_h if points_h.shape[0] <= max_points else \
        points_h[rng.choice(points_h.shape[0], max_points, replace=False)]
    a, b = q[:, iu], q[:, iv]
    la, lb = max(float(np.ptp(a)), 1e-6), max(float(np.ptp(b)), 1e-6)
    s = fit.surface
    return fit_surface_uv(q, (a - a.min()) / la, (b - b.min()) / lb, lengths_mm=(la, lb),
                          degree_u=s.degree_u, degree_v=s.degree_v, n_ctrl_u=s.n_ctrl_u_init,
                          n_ctrl_v=s.n_ctrl_v_init, max_ctrl_u=s.max_ctrl_u,
                          max_ctrl_v=s.max_ctrl_v, tol_mm=s.tol_mm, tol_measure=s.tol_measure,
                          smoothing=s.smoothing, param_correction=s.param_correction,
                          gn_steps=s.gn_steps, max_iterations=s.max_iterations,
                          min_cell_points=s.min_cell_points, significance=s.significance)


def fit_charts(points_h: np.ndarray, normals_h: np.ndarray, free: np.ndarray, T_world_hull: np.ndarray,
               fit: FitParams, *, spacing_mm: float, min_points: int, max_points: int,
               names: tuple[str, ...], end_of, warnings: list[str], seed: int = 0) -> list[Patch]:
    """Charts (module doc) of the points ``free`` (N,) bool of the cloud.

    ``names``: one name per axis of :data:`AXES`; ``end_of(x_mm) -> str`` names the end a
    chart lies at ("fore" / "aft"). Pieces under ``min_points`` are left out.
    """
    from scipy.spatial import cKDTree

    idx = np.flatnonzero(free)
    if idx.size < min_points:
        return []
    cls_all = normal_classes(normals_h)
    cls = cls_all[idx]
    voxel = chart_voxel(points_h[idx], spacing_mm)
    rng = np.random.default_rng(seed)
    patches: list[Patch] = []
    used: dict[str, int] = {}
    def core(m: np.ndarray, c: int) -> np.ndarray:
        """The piece without its thin tails (module doc, step 3)."""
        cells = np.floor((points_h[m][:, PLANE_UV[c]] - points_h[m][:, PLANE_UV[c]].min(axis=0))
                         / voxel).astype(np.int64)
        occ = np.zeros(cells.max(axis=0) + 1, dtype=bool)
        occ[cells[:, 0], cells[:, 1]] = True
        box = np.ones((3, 3), dtype=bool)  # holes in a sparse body closed first, then the tails opened off
        solid = ndimage.binary_closing(np.pad(occ, TAIL_CELLS), structure=box, iterations=TAIL_CELLS)
        body = ndimage.binary_opening(solid, structure=box, iterations=TAIL_CELLS)
        body = body[TAIL_CELLS:-TAIL_CELLS, TAIL_CELLS:-TAIL_CELLS]
        keep = body[cells[:, 0], cells[:, 1]]
        return m[keep] if keep.sum() >= 0.5 * m.size else m  # a strip as a whole: kept

    for c in range(AXES.shape[0]):  # per class, then per piece
        members = idx[cls == c]
        if members.size < min_points:
            continue
        comp = voxel_components(points_h[members], voxel)
        ids, counts = np.unique(comp, return_counts=True)
        sheet_idx = np.flatnonzero(cls_all == c)  # the class over the whole cloud: the sheets
        sheet = np.zeros(points_h.shape[0], dtype=np.int64)
        sheet[sheet_idx] = voxel_components(points_h[sheet_idx], voxel) + 1  # 0: not the class
        for cid in ids[np.argsort(-counts)][: int((counts >= min_points).sum())]:
            m = core(members[comp == cid], c)
            base = f"{end_of(float(np.median(points_h[m, 0])))}_{names[c]}"
            used[base] = used.get(base, 0) + 1
            name = base if used[base] == 1 else f"{base}_{used[base]}"
            # the seam band (module doc, step 3): taken points of the piece's sheet near it
            band = sheet_idx[(sheet[sheet_idx] == np.bincount(sheet[m]).argmax()) & ~free[sheet_idx]]
            if band.size:
                lo, hi = points_h[m].min(axis=0), points_h[m].max(axis=0)
                r = SEAM_VOXELS * voxel
                band = band[np.all((points_h[band] >= lo - r) & (points_h[band] <= hi + r), axis=1)]
            if band.size:
                sub = m if m.size <= 50_000 else rng.choice(m, 50_000, replace=False)
                d, _ = cKDTree(points_h[sub]).query(points_h[band], distance_upper_bound=r, workers=-1)
                band = band[np.isfinite(d)]
            try:
                f = fit_graph(points_h[np.concatenate([m, band])], c, fit, max_points, rng)
            except FIT_ERRORS as e:
                warnings.append(f"{name}: not fitted ({type(e).__name__}: {e})")
                continue
            patches.append(Patch(name, transform_surface(f.arrays, T_world_hull), "lsq", f.rms_mm,
                                 f.max_mm, int(f.u.size), f.converged, m))
    return patches
