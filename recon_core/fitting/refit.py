"""A fitted surface moved onto its scan points, with itself as the prior.

The skinning route (:mod:`.skinning`) builds a blade through the sections of the mesh;
where the mesh is not the scan the skin is not either: on sparse scans a side seen at
grazing incidence is trimmed from the Poisson mesh and its sections gap-filled by
straight lines, the blade–hub corner is rounded by the solve, a thin edge thickened
(on the sparse demo propeller the skins stood up to 2 mm off their own points).
:func:`refit_surface` keeps the surface's knots and solves its control net again by
least squares on the points, the smoothing acting on the departure from the given
surface (:func:`.surface.lsq_surface` with a prior: the thin plate and a weak
zero-order term on ``P − P₀``, Weiss et al. 2002 §3 with the base as the rest state):
where there are points the surface is theirs, where there are none it stays as it was.

Steps: foot points on the surface (tessellation seed + Gauss-Newton,
:func:`.project.project_to_surface`); points farther than ``trim_sigma`` robust
standard deviations of the distances (at least ``min_trim_mm``) are left out (another
patch's points, outliers), and so are points whose foot is on an edge across v (they lie
beyond it: the hub round a blade's root); ``rounds`` of
(solve, re-project); with ``seam_u`` the first and last control columns (a closed
section's seam, the trailing edge of a blade loop) are made one again, their mean.
"""

from __future__ import annotations

import numpy as np

from ..bspline import SurfaceArrays, surface_to_geomdl
from ..errors import FittingError
from .evaluate import surface_eval
from .knots import KnotLayout
from .parametrize import check_points
from .project import project_to_surface
from .results import SurfaceFit
from .surface import lsq_surface


def _net_lengths(ctrl: np.ndarray) -> tuple[float, float]:
    """Mean control-polygon lengths along u and v (the thin plate's physical scale)."""
    lu = float(np.linalg.norm(np.diff(ctrl, axis=0), axis=-1).sum(axis=0).mean())
    lv = float(np.linalg.norm(np.diff(ctrl, axis=1), axis=-1).sum(axis=1).mean())
    return max(lu, 1e-9), max(lv, 1e-9)


def refit_surface(
    surface: SurfaceArrays, points: np.ndarray, *, smoothing: float = 1e-3,
    trim_sigma: float = 4.0, min_trim_mm: float = 1.0, rounds: int = 2, gn_steps: int = 5,
    seam_u: bool = False, min_points: int = 100,
) -> SurfaceFit:
    """``surface`` (clamped, non-rational) refitted to ``points`` (N, 3) mm (module doc).

    Returns a :class:`SurfaceFit` on the same knots; ``u, v`` and the residuals are
    those of the points kept. Raises :class:`FittingError` with fewer than
    ``min_points`` points kept.
    """
    pts = check_points(points, (3,), 1)
    if surface.weights is not None:
        raise FittingError("refit_surface: rational surfaces are not supported")
    (ulo, uhi), (vlo, vhi) = surface.domain
    u, v, d = project_to_surface(surface, pts, n_iter=gn_steps)
    scale = 1.4826 * float(np.median(d))
    keep = d < max(min_trim_mm, trim_sigma * scale)
    # a foot on the v edges (a blade's root and tip) is no foot: the point lies beyond
    # the edge (the hub round a blade root), and would drag the edge after it
    eps = 1e-6 * (vhi - vlo)
    keep &= (v > vlo + eps) & (v < vhi - eps)
    if int(keep.sum()) < min_points:
        raise FittingError(f"refit_surface: only {int(keep.sum())} points near the surface")
    pts, u, v = pts[keep], (u[keep] - ulo) / (uhi - ulo), (v[keep] - vlo) / (vhi - vlo)
    lay_u = KnotLayout(surface.degree_u, False, (surface.knots_u - ulo) / (uhi - ulo))
    lay_v = KnotLayout(surface.degree_v, False, (surface.knots_v - vlo) / (vhi - vlo))

    def prior(uu: np.ndarray, vv: np.ndarray) -> np.ndarray:
        return surface_eval(surface, ulo + uu * (uhi - ulo), vlo + vv * (vhi - vlo))[:, 0]

    lengths = _net_lengths(surface.ctrl)
    history = []
    lam = 0.0
    for _ in range(max(1, int(rounds))):
        ctrl, lam = lsq_surface(pts, u, v, lay_u, lay_v, smoothing, lengths, prior)
        if seam_u:
            ctrl[0] = ctrl[-1] = 0.5 * (ctrl[0] + ctrl[-1])
        arr = SurfaceArrays(lay_u.degree, lay_v.degree, lay_u.knots, lay_v.knots, ctrl)
        u, v, d = project_to_surface(arr, pts, u, v, gn_steps)
        history.append((lay_u.n_ctrl, lay_v.n_ctrl, float(np.sqrt(np.mean(d * d))),
                        float(d.max())))
    return SurfaceFit(
        surface=surface_to_geomdl(arr), arrays=arr, u=u, v=v, rms_mm=history[-1][2],
        max_mm=history[-1][3], history=tuple(history), converged=True, periodic_u=False,
        smoothing_weight=lam,
    )
