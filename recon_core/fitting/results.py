"""Result types of the fitting stage (frozen; explicit success fields)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..bspline import CurveArrays, SurfaceArrays


@dataclass(frozen=True, eq=False)
class CurveFit:
    """A fitted section curve.

    Attributes:
        curve: ``geomdl.BSpline.Curve`` (clamped; a closed fit starts and ends at its seam).
        arrays: the same curve as :class:`CurveArrays` for vectorised evaluation.
        u: (N,) float64 parameter of every input point (its foot point after correction).
        rms_mm, max_mm: distances of the points to the curve at ``u``.
        n_ctrl: control points of the fit (a closed fit: distinct ones, ``m``; its
            clamped form has ``m + degree``).
        iterations: refinement iterations run (1 = the first fit was good enough).
        converged: the tolerance was met (``False``: stopped by ``max_ctrl`` or
            ``max_iterations``; the fit is still returned, with its figures).
        closed: fitted as a closed (periodic) curve.
        history: ``(n_ctrl, rms_mm, max_mm)`` after every iteration.
    """

    curve: Any
    arrays: CurveArrays
    u: np.ndarray
    rms_mm: float
    max_mm: float
    n_ctrl: int
    iterations: int
    converged: bool = True
    closed: bool = False
    history: tuple[tuple[int, float, float], ...] = ()


@dataclass(frozen=True, eq=False)
class SurfaceFit:
    """A fitted B-spline surface patch.

    Attributes:
        surface: ``geomdl.BSpline.Surface`` (clamped in both directions; a periodic
            fit is clamped at its seam by knot insertion, see ``periodic_u``).
        arrays: the same surface as :class:`SurfaceArrays`.
        u, v: (N,) float64 parameters of every input point on ``arrays``.
        rms_mm, max_mm: point-to-surface distances at ``(u, v)``.
        history: ``(n_ctrl_u, n_ctrl_v, rms_mm, max_mm)`` after every iteration.
        converged: the tolerance was met.
        periodic_u: closed in ``u`` (a hub): ``C^(p-1)`` across the seam ``u = 0 = 1``.
        smoothing_weight: the absolute λ of the last solve (0 for none).
    """

    surface: Any
    arrays: SurfaceArrays
    u: np.ndarray
    v: np.ndarray
    rms_mm: float
    max_mm: float
    history: tuple[tuple[int, int, float, float], ...]
    converged: bool
    periodic_u: bool = False
    smoothing_weight: float = 0.0
