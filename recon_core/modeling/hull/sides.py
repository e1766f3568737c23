"""The hull's sides: skinned through the stations, then refined on the scan points.

Per side (NURBS Book §10.3, then Weiss et al. 2002 §3 with a surface as the base):

1. stations x = const of the mesh, every one turned into the side's run keel → deck
   edge (:func:`.sections.station_run`); stations that are not simple (a skeg, a dome,
   a bulb, a rudder) or disagree with their neighbours (mesh holes) are dropped and the
   longest unbroken block of good stations is kept: its ends bound the side in x;
2. the runs, resampled to the same number of points by arc length (one common
   parameter vector), are skinned (:func:`recon_core.fitting.skin_sections`);
3. the skinned surface is the *base*: the side's scan points are projected onto it
   (their foot points give ``(u, v)``), the points farther than :data:`GATE_MM` from it
   are not the side's (deck-edge spill, appendages between stations) and are left out
   (the gate: half the mesh's scale, or six robust sigmas of the distances if larger),
   and the rest are fitted by least squares with knot insertion to the job's surface
   tolerance (:func:`recon_core.fitting.fit_surface_uv`).

Why not the skinned surface itself: it passes through the mesh's stations, and the
Poisson mesh is smoothed (about 0.1 mm median, more at the bilge and the deck edge);
the least-squares fit stands on the scan points themselves and its domain is the
skinned one, so it holds data everywhere (no extrapolated corners).
"""

from __future__ import annotations

import numpy as np

from ...errors import FittingError
from ...fitting import fit_surface_uv, project_to_surface, skin_sections
from ...params.fitting import FitParams
from ...sections import stations
from ...types import Mesh
from .sections import SECTION_POINTS, consistent_stations, longest_block, station_run

GATE_SCALES = 0.5  # mesh scales: a scan point farther from the skinned base is not the side's
GATE_SIGMAS = 6.0  # ... unless within this many robust sigmas of the points' distances
MIN_STATIONS = 4


def side_runs(mesh_h: Mesh, xs: np.ndarray, side: int, scale_mm: float,
              keel_tol_mm: float) -> tuple[list[np.ndarray | None], np.ndarray]:
    """Every station's run on one side (None where refused) and the usable block's
    station indices (module doc, step 1)."""
    lo, hi = mesh_h.vertices[:, 2].min(), mesh_h.vertices[:, 2].max()
    zc = 0.5 * float(lo + hi)
    runs = [station_run(s, side, zc, scale_mm, keel_tol_mm=keel_tol_mm) for s in stations(mesh_h, xs)]
    return runs, longest_block(consistent_stations(runs))


def skin_side(runs: list[np.ndarray], fit: FitParams):
    """The skinned base through the chosen runs (step 2): :class:`SurfaceFit`."""
    c = fit.curve
    u = np.linspace(0.0, 1.0, SECTION_POINTS)
    return skin_sections(runs, degree_u=c.degree, degree_v=fit.skin.degree_v, tol_mm=c.tol_mm,
                         max_ctrl_u=min(c.max_ctrl, SECTION_POINTS // 3), fixed_ends=False,
                         tol_measure=c.tol_measure, param_correction=c.param_correction,
                         newton_steps=c.newton_steps, params=[u] * len(runs),
                         projection_steps=fit.skin.projection_steps)


def _net_lengths(ctrl: np.ndarray) -> tuple[float, float]:
    lu = float(np.linalg.norm(np.diff(ctrl, axis=0), axis=-1).sum(axis=0).mean())
    lv = float(np.linalg.norm(np.diff(ctrl, axis=1), axis=-1).sum(axis=1).mean())
    return lu, lv


def distance_to_base(base, points_h: np.ndarray, grid: tuple[int, int] = (200, 800)):
    """Approximate distances (N,) of points to the base and the (u, v) seeds (N,) of
    their foot points, from a ``grid`` tessellation (cKDTree): the distance to the
    nearest sample's tangent plane where the point lies within one sample spacing of
    it along the surface, else (beyond an edge) the distance to the edge, the sample's
    spacing taken off: a noisy point just past the sheer or the keel is still the side's."""
    from scipy.spatial import cKDTree

    from ...fitting.evaluate import surface_eval

    (u0, u1), (v0, v1) = base.domain
    uu, vv = np.meshgrid(np.linspace(u0, u1, grid[0]), np.linspace(v0, v1, grid[1]), indexing="ij")
    uu, vv = uu.ravel(), vv.ravel()
    D = surface_eval(base, uu, vv, 1)
    S, n = D[:, 0], np.cross(D[:, 1], D[:, 2])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    g = S.reshape(grid[0], grid[1], 3)
    h = 1.5 * max(float(np.median(np.linalg.norm(np.diff(g, axis=0), axis=-1))),
                  float(np.median(np.linalg.norm(np.diff(g, axis=1), axis=-1))))
    _, k = cKDTree(S).query(points_h, workers=-1)
    r = points_h - S[k]
    dn = np.abs(np.einsum("ij,ij->i", r, n[k]))
    full = np.linalg.norm(r, axis=1)
    tangential = np.sqrt(np.maximum(full**2 - dn**2, 0.0))
    beyond = np.sqrt(dn**2 + np.maximum(tangential - h, 0.0) ** 2)
    return np.where(tangential <= h, dn, beyond), uu[k], vv[k]


def refine_on_points(base, points_h: np.ndarray, fit: FitParams, max_points: int,
                     rng: np.random.Generator, scale_mm: float):
    """(SurfaceFit, (N,) bool the points within the gate of the base) (step 3;
    ``scale_mm``: the mesh's scale)."""
    (u0, u1), (v0, v1) = base.domain
    d, us, vs = distance_to_base(base, points_h)
    gate = max(GATE_SCALES * scale_mm, GATE_SIGMAS * 1.4826 * float(np.median(d)))
    near = d <= gate
    if near.sum() < 100:
        raise FittingError(f"only {int(near.sum())} scan points lie near the skinned side")
    idx = np.flatnonzero(near)
    if idx.size > max_points:
        idx = np.sort(rng.choice(idx, max_points, replace=False))
    u, v, _ = project_to_surface(base, points_h[idx], us[idx], vs[idx], n_iter=3)
    s = fit.surface
    f = fit_surface_uv(points_h[idx], (u - u0) / (u1 - u0), (v - v0) / (v1 - v0),
                       lengths_mm=_net_lengths(base.ctrl), degree_u=s.degree_u,
                       degree_v=s.degree_v, n_ctrl_u=s.n_ctrl_u_init, n_ctrl_v=s.n_ctrl_v_init,
                       max_ctrl_u=s.max_ctrl_u, max_ctrl_v=s.max_ctrl_v, tol_mm=s.tol_mm,
                       tol_measure=s.tol_measure, smoothing=s.smoothing,
                       param_correction=s.param_correction, gn_steps=s.gn_steps,
                       max_iterations=s.max_iterations, min_cell_points=s.min_cell_points,
                       significance=s.significance)
    return f, near
