"""Skinning (lofting) through section curves: the route for blades and a hull's side.

NURBS Book §10.3 ("skinned surfaces"):

1. compatible section curves: instead of fitting each section on its own and merging
   knot vectors afterwards (A5.4 knot refinement, which multiplies the control
   points), every section is fitted with *one common knot vector*
   (:func:`~.curve.fit_curves_common`): eq. 9.69 averaged across sections, refined by
   knot insertion until every section meets ``tol_mm``. The sections must run the
   same way (e.g. keel to waterline); reversed ones are refused, not flipped;
2. v-parameters by averaging across the control-point columns: for every column
   ``i`` the chord-length parameters of ``P_{i,0..K-1}`` (eq. 9.5), then the mean over
   ``i`` (§10.3);
3. v-knots by averaging (eq. 9.8) and the control net by interpolating every
   control-point column through the K sections (the K×K system of A9.1, solved once
   for all columns). With ``n_ctrl_v`` fewer than K the columns are approximated
   instead (eq. 9.68-9.69 knots, least squares): this is our option for many noisy
   stations, where interpolation would pass each station's noise on to the surface.

The reported residuals are point-to-surface distances: every point starts at its
section's ``(u_k, v_s)`` and is projected onto the skinned surface (Gauss-Newton).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..bspline import SurfaceArrays, surface_to_geomdl
from ..errors import FittingError, ParameterError
from .curve import fit_curves_common
from .design import curve_design_matrix, solve_spd
from .knots import approximation_knots, averaging_knots
from .parametrize import check_points
from .project import project_to_surface
from .results import SurfaceFit


def _loop_normal(points: np.ndarray) -> np.ndarray:
    """Vector area of a closed polyline (Σ p_i × p_{i+1}): its turning sense."""
    return np.cross(points, np.roll(points, -1, axis=0)).sum(axis=0)


def _is_loop(points: np.ndarray) -> bool:
    """An open polyline whose ends meet (within 1e-6 of its extent)."""
    extent = float(np.ptp(points, axis=0).max())
    return bool(np.linalg.norm(points[-1] - points[0]) <= 1e-6 * max(extent, 1e-12))


def skin_v_params(section_ctrl: np.ndarray) -> np.ndarray:
    """(K,) v-parameters from (K, n_u, d) section control points: the chord-length
    parameters of each control column, averaged over the columns (§10.3)."""
    chords = np.linalg.norm(np.diff(section_ctrl, axis=0), axis=2)  # (K-1, n_u)
    total = chords.sum(axis=0)
    if not np.all(total > 0):
        raise FittingError("two sections coincide: no v-parameters")
    cum = np.vstack([np.zeros((1, chords.shape[1])), np.cumsum(chords, axis=0)]) / total
    v = cum.mean(axis=1)
    v[0], v[-1] = 0.0, 1.0
    return v


def skin_sections(
    sections: Sequence[np.ndarray], *, degree_u: int = 3, degree_v: int = 3, tol_mm: float = 0.1,
    n_ctrl_u: int | None = None, max_ctrl_u: int = 60, n_ctrl_v: int | None = None,
    fixed_ends: bool = False, tol_measure: str = "max", param_correction: int = 2,
    newton_steps: int = 2, projection_steps: int = 3, max_iterations: int = 30,
    closed: bool = False, params: list[np.ndarray] | None = None,
) -> SurfaceFit:
    """A B-spline surface through ordered sections (K of (N_k, 3) mm), u along them.

    Args:
        sections: K ≥ 2 ordered section polylines, in order across the surface and
            all running the same way.
        degree_u, degree_v: degrees along and across the sections
            (``degree_v`` is lowered to ``K - 1`` for few sections).
        tol_mm, tol_measure, n_ctrl_u, max_ctrl_u, fixed_ends, param_correction,
            newton_steps, max_iterations: the common section fit
            (:func:`~.curve.fit_curves_common`). ``fixed_ends`` is off by default:
            on scanned sections it would pin the surface to two noisy points each.
        n_ctrl_v: ``None`` = interpolate the K sections; fewer = approximate them.
        projection_steps: Gauss-Newton steps of the final point-to-surface distances.
        closed: closed sections (blade profiles, a hub's waterlines): periodic section
            fits with common breakpoints, each clamped at its seam (its first point),
            so the surface is closed in ``u`` and C^(p-1) across the seam; the seams
            should lie on one edge (e.g. the trailing edge) and the loops turn alike.
        params: per section, the points' initial parameters along it (default
            centripetal); sections resampled on one common layout (blade loops) do
            best with one common parameter vector, so that no knot span of the common
            knot vector is empty in any section.

    Returns:
        :class:`SurfaceFit`; ``u, v`` of the points in section order (concatenated),
        ``history`` the common fit's ``(n_ctrl_u, n_ctrl_v, rms, max)`` per iteration,
        ``converged`` whether every section met ``tol_mm``.
    """
    K = len(sections)
    if K < 2:
        raise FittingError(f"skinning needs at least 2 sections, got {K}")
    secs = [check_points(s, (3,), 2) for s in sections]
    # a loop given as an open curve with its seam point repeated (a blade profile,
    # TE first and last) has no end-to-end direction: compare how the loops turn
    dirs = [_loop_normal(s) if closed or _is_loop(s) else s[-1] - s[0] for s in secs]
    for k in range(1, K):
        if float(dirs[k] @ dirs[0]) < 0.0:
            what = "turns" if closed else "runs"
            raise ParameterError(f"section {k} {what} the other way from section 0: orient the sections alike")
    q = int(min(degree_v, K - 1))
    if n_ctrl_v is not None and not q + 1 <= n_ctrl_v <= K:
        raise ParameterError(f"n_ctrl_v must be in {q + 1}..{K} (sections), got {n_ctrl_v}")
    fits = fit_curves_common(
        secs, degree=degree_u, tol_mm=tol_mm, n_ctrl=n_ctrl_u, max_ctrl=max_ctrl_u,
        fixed_ends=fixed_ends, param_correction=param_correction, newton_steps=newton_steps,
        max_iterations=max_iterations, tol_measure=tol_measure, closed=closed, params=params,
    )
    ctrl = np.stack([f.arrays.ctrl for f in fits])  # (K, n_u, 3)
    knots_u = fits[0].arrays.knots
    vk = skin_v_params(ctrl)
    flat = ctrl.reshape(K, -1)
    if n_ctrl_v is None or n_ctrl_v == K:
        knots_v = averaging_knots(vk, q)
        A = curve_design_matrix(q, knots_v, vk).toarray()  # (K, K), A9.1
        try:
            net = np.linalg.solve(A, flat)
        except np.linalg.LinAlgError as err:
            raise FittingError(f"sections cannot be interpolated across (coincident sections?): {err}") from err
    else:
        knots_v = approximation_knots(vk, q, n_ctrl_v)
        A = curve_design_matrix(q, knots_v, vk)
        net = solve_spd((A.T @ A).toarray(), A.T @ flat)
    net = net.reshape(-1, ctrl.shape[1], 3).transpose(1, 0, 2)  # (n_u, n_v, 3)
    arr = SurfaceArrays(degree_u, q, knots_u.copy(), knots_v, np.ascontiguousarray(net))

    pts = np.vstack(secs)
    u0 = np.concatenate([f.u for f in fits])
    v0 = np.repeat(vk, [s.shape[0] for s in secs])
    u, v, d = project_to_surface(arr, pts, u0, v0, projection_steps, periodic_u=closed)
    history = tuple((n_u, arr.ctrl.shape[1], rms, mx) for n_u, rms, mx in fits[0].history)
    return SurfaceFit(
        surface=surface_to_geomdl(arr), arrays=arr, u=u, v=v, rms_mm=float(np.sqrt(np.mean(d * d))),
        max_mm=float(d.max()), history=history, converged=bool(fits[0].converged),
        periodic_u=closed,
    )
