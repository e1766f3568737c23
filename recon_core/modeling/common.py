"""Shared helpers of the modelling routes."""

from __future__ import annotations

import numpy as np

from ..fitting import SurfaceFit, fit_surface
from ..params.fitting import FitParams


def lsq_fit(points: np.ndarray, fit: FitParams, base=None, periodic_u: bool | None = None,
            n_ctrl_u: int | None = None, n_ctrl_v: int | None = None,
            base_prior: bool = False, smoothing: float | None = None) -> SurfaceFit:
    """:func:`recon_core.fitting.fit_surface` with the job's surface parameters
    (``smoothing`` overrides the job's)."""
    s = fit.surface
    return fit_surface(points, base=base, periodic_u=periodic_u, degree_u=s.degree_u,
                       degree_v=s.degree_v, n_ctrl_u=n_ctrl_u or s.n_ctrl_u_init,
                       n_ctrl_v=n_ctrl_v or s.n_ctrl_v_init, max_ctrl_u=s.max_ctrl_u,
                       max_ctrl_v=s.max_ctrl_v, tol_mm=s.tol_mm, tol_measure=s.tol_measure,
                       smoothing=s.smoothing if smoothing is None else smoothing,
                       param_correction=s.param_correction, gn_steps=s.gn_steps, max_iterations=s.max_iterations,
                       min_cell_points=s.min_cell_points, base_prior=base_prior)


def transform_surface(arr, T: np.ndarray):
    """A B-spline surface moved by a rigid transform (exact: control points move)."""
    from dataclasses import replace

    return replace(arr, ctrl=arr.ctrl @ T[:3, :3].T + T[:3, 3])
