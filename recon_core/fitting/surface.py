"""Direct least-squares B-spline surfaces from scattered points, refined to a tolerance.

The route for a hub and a bulbous bow (DESIGN §1, "fitted directly from the mesh"),
following Weiss, Andor, Renner & Várady 2002 ("Advanced surface fitting
techniques", CAGD 19) and NURBS Book §9.4.2:

1. parameters by projection onto a base (:func:`~.parametrize.parametrize_on_base`):
   a PCA plane, a cylinder (periodic in the angle when the data go all the way
   round), or a given surface;
2. knots by eq. 9.69 on the sorted marginal parameters (a span per equal share of
   the points) — or breakpoints of a period for periodic ``u``;
3. least squares with a thin-plate term, ``(AᵀA + λE) P = AᵀZ``: ``E`` is the exact
   quadratic form of ``∫∫ S_xx² + 2 S_xy² + S_yy²`` in physical units
   (:func:`~.design.thin_plate_matrix`), ``λ = smoothing · tr(AᵀA) / tr(E)``
   (:func:`~.design.relative_weight`). It keeps cells without data determined and
   damps span-sized wiggles. The default ``smoothing = 1e-3`` was chosen on three
   cases (tests): it biases the Wigley hull by < 0.01 mm RMS (1e-2: 0.055 mm), and
   fills a 60 × 50 mm hole in a noisy (σ 0.05 mm) twisted patch within 0.26 mm of
   the truth (1e-5: 1.7 mm, as the weakly held fringe cells pass their noise on).
   AᵀA and AᵀZ are assembled directly from the 16
   non-zeros per row (:func:`~.design.assemble_normal_equations`);
   With a *prior* (``fit_surface(base_prior=True)``: the base cylinder itself) the
   energy is that of the departure from it, ``λ (P − P₀)ᵀ E (P − P₀)``, ``P₀`` the
   prior's control net in the current knots (least squares on a grid of its samples):
   where the data leave a region unseen (the far side of a hub that no station saw),
   the surface follows the base there instead of the plate's minimum (which, across
   an unseen arc of a cylinder, is its chord: on the sparse demo propeller a hub sagged
   by up to 11 mm there). The initial breakpoints are then uniform in the base's
   parameters, not eq. 9.69 on the data (which leaves one span across such a gap);
4. parameter correction: vectorised Gauss-Newton projection of every point onto the
   current surface (:func:`~.project.project_to_surface`), then solve again
   (``param_correction`` rounds; Hoschek 1988, Weiss et al. §4);
5. knot insertion: every knot cell ``(span_u, span_v)`` whose residual statistic
   exceeds ``tol_mm`` marks its u-span and v-span; the marked spans (worst first, as
   many as the control-point caps allow) are split at the median parameter of their
   points; back to 3.

The residual statistic (``tol_measure``) is the RMS of the point distances in a cell
(default; cells with fewer than ``min_cell_points`` are not judged) or their max.
The RMS is the default for scans because the largest of 10⁵ noise samples is ~4.4σ:
a max-based tolerance below that would refine into the noise. The RMS of ``n``
noise samples itself scatters by ``σ / sqrt(2n)``, and among thousands of cells some
exceed a tolerance just above σ by chance; so a cell counts as over tolerance only
when its RMS minus ``significance`` (default 3) such standard errors still exceeds
``tol_mm`` (a one-sided test; 0 = the plain comparison). Model error (a missing
bump) passes this test easily; noise alone does not, so the loop stops instead of
chasing noise to the control-point cap. A marked cell splits
both of its spans (we do not guess the direction of the error), so the net grows in
both directions; ``max_ctrl_u/v`` cap each.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import scipy.sparse as sp

from ..bspline import SurfaceArrays, surface_to_geomdl
from ..errors import FittingError, ParameterError
from ..types import ProgressFn, report_progress
from .design import assemble_normal_equations, relative_weight, solve_spd, thin_plate_matrix
from .knots import (
    KnotLayout,
    approximation_knots,
    clamp_periodic,
    periodic_breaks,
    span_split_points,
    split_spans,
)
from .parametrize import (
    CylinderBase,
    PlaneBase,
    check_points,
    cylinder_coordinates,
    fit_plane,
    parametrize_on_base,
)
from .project import project_to_surface
from .results import SurfaceFit

#: a function (u, v) (N,) each in [0, 1] → (N, 3) points: the surface a fit falls back to
Prior = Callable[[np.ndarray, np.ndarray], np.ndarray]


def prior_net(prior: Prior, lay_u: KnotLayout, lay_v: KnotLayout) -> np.ndarray:
    """The control net (n_u, n_v, d) of ``prior`` in the layout: least squares on a grid
    of its samples, degree + 2 per knot span each way (step 3)."""
    def grid(lay: KnotLayout) -> np.ndarray:
        b = lay.breaks
        f = (np.arange(lay.degree + 2) + 0.5) / (lay.degree + 2)
        return (b[:-1, None] + f[None, :] * np.diff(b)[:, None]).ravel()

    gu, gv = np.meshgrid(grid(lay_u), grid(lay_v), indexing="ij")
    gu, gv = gu.ravel(), gv.ravel()
    n_wrap = lay_u.n_ctrl if lay_u.closed else None
    ne = assemble_normal_equations(lay_u.degree, lay_v.degree, lay_u.work_knots,
                                   lay_v.work_knots, gu, gv, prior(gu, gv), n_wrap)
    return solve_spd(ne.matrix, ne.rhs).reshape(lay_u.n_ctrl, lay_v.n_ctrl, -1)


def lsq_surface(
    points: np.ndarray, u: np.ndarray, v: np.ndarray, lay_u: KnotLayout, lay_v: KnotLayout,
    smoothing: float = 0.0, lengths_mm: tuple[float, float] = (1.0, 1.0),
    prior: Prior | None = None,
) -> tuple[np.ndarray, float]:
    """One least-squares solve: control net (n_u, n_v, d) (periodic ``u``: the ``m``
    distinct rows) and the absolute smoothing weight λ used; with a ``prior`` the
    energy is that of the departure from it (module doc, step 3)."""
    n_wrap = lay_u.n_ctrl if lay_u.closed else None
    ne = assemble_normal_equations(
        lay_u.degree, lay_v.degree, lay_u.work_knots, lay_v.work_knots, u, v, points, n_wrap
    )
    M, rhs = ne.matrix, ne.rhs
    lam = 0.0
    if smoothing > 0.0:
        E = thin_plate_matrix(
            lay_u.degree, lay_v.degree, lay_u.work_knots, lay_v.work_knots, lengths_mm, n_wrap
        )
        lam = relative_weight(M, E, smoothing)
        M = M + lam * E
        if prior is not None:  # the plate on P − P₀, and P − P₀ itself (module doc)
            P0 = prior_net(prior, lay_u, lay_v)
            P0 = P0.reshape(P0.shape[0] * P0.shape[1], -1)
            mu = smoothing * float(ne.matrix.diagonal().mean())
            M = M + mu * sp.identity(M.shape[0], format="csr")
            rhs = rhs + lam * (E @ P0) + mu * P0
    ctrl = solve_spd(M, rhs)
    return ctrl.reshape(lay_u.n_ctrl, lay_v.n_ctrl, -1), lam


def work_surface(ctrl: np.ndarray, lay_u: KnotLayout, lay_v: KnotLayout) -> SurfaceArrays:
    """The surface to evaluate: for periodic ``u`` the rows wrapped to the extended basis."""
    if lay_u.closed:
        ctrl = ctrl[np.arange(lay_u.n_ctrl + lay_u.degree) % lay_u.n_ctrl]
    return SurfaceArrays(lay_u.degree, lay_v.degree, lay_u.work_knots, lay_v.work_knots, ctrl)


def clamped_surface(ctrl: np.ndarray, lay_u: KnotLayout, lay_v: KnotLayout) -> SurfaceArrays:
    """The clamped :class:`SurfaceArrays` of a fit (periodic ``u`` clamped at the seam, A5.3)."""
    if not lay_u.closed:
        return SurfaceArrays(lay_u.degree, lay_v.degree, lay_u.knots.copy(), lay_v.knots.copy(), ctrl)
    m, nv, d = ctrl.shape
    ku, cu = clamp_periodic(lay_u.degree, lay_u.work_knots, ctrl.reshape(m, nv * d))
    return SurfaceArrays(lay_u.degree, lay_v.degree, ku, lay_v.knots.copy(), cu.reshape(-1, nv, d))


def _initial_layout(params: np.ndarray, degree: int, n_ctrl: int, closed: bool,
                    uniform: bool = False) -> KnotLayout:
    if uniform:  # breakpoints evenly over [0, 1] (a fit with a prior, module doc step 3)
        if closed:
            return KnotLayout(degree, True, np.linspace(0.0, 1.0, n_ctrl + 1))
        inner = np.linspace(0.0, 1.0, n_ctrl - degree + 1)[1:-1]
        return KnotLayout(degree, False, np.concatenate(
            [np.zeros(degree + 1), inner, np.ones(degree + 1)]))
    s = np.sort(params)
    if closed:
        return KnotLayout(degree, True, periodic_breaks(s, n_ctrl))
    return KnotLayout(degree, False, approximation_knots(s, degree, n_ctrl))


def _cell_stats(cell: np.ndarray, d: np.ndarray, n_cells: int, measure: str, min_points: int,
                significance: float = 0.0):
    """Per-cell statistic to compare with the tolerance (0 for cells not judged).

    ``rms``: the cell RMS lowered by ``significance`` standard errors of an RMS of
    ``n`` samples (``rms / sqrt(2 n)``), i.e. a one-sided test that the cell is over
    the tolerance; ``max``: the largest distance.
    """
    count = np.bincount(cell, minlength=n_cells)
    if measure == "max":
        stat = np.zeros(n_cells)
        np.maximum.at(stat, cell, d)
        judged = count >= 1
    else:
        ss = np.bincount(cell, weights=d * d, minlength=n_cells)
        stat = np.sqrt(np.divide(ss, count, out=np.zeros(n_cells), where=count > 0))
        judged = count >= min_points
        stat = stat * (1.0 - significance / np.sqrt(2.0 * np.maximum(count, 1)))
    return np.where(judged, stat, 0.0)


def _refine(lay: KnotLayout, params: np.ndarray, bad_spans: np.ndarray, score: np.ndarray,
            budget: int) -> KnotLayout | None:
    if budget <= 0 or bad_spans.size == 0:
        return None
    pick = bad_spans[np.argsort(-score[bad_spans], kind="stable")][:budget]
    brk = lay.breaks
    new = span_split_points(brk[:-1], brk[1:], params, pick)
    return KnotLayout(lay.degree, lay.closed, split_spans(lay.knots, new))


def _estimate_lengths(points: np.ndarray, u: np.ndarray, v: np.ndarray) -> tuple[float, float]:
    """Extents along u and v from a linear regression ``P ≈ P0 + a u + b v`` (|a|, |b|)."""
    X = np.column_stack([np.ones_like(u), u, v])
    coef, *_ = np.linalg.lstsq(X, points, rcond=None)
    floor = 1e-3 * float(np.linalg.norm(np.ptp(points, axis=0)))
    return max(float(np.linalg.norm(coef[1])), floor), max(float(np.linalg.norm(coef[2])), floor)


def fit_surface_uv(
    points: np.ndarray, u: np.ndarray, v: np.ndarray, *, lengths_mm: tuple[float, float] | None = None,
    periodic_u: bool = False, degree_u: int = 3, degree_v: int = 3, n_ctrl_u: int = 8,
    n_ctrl_v: int = 8, max_ctrl_u: int = 60, max_ctrl_v: int = 60, tol_mm: float = 0.5,
    tol_measure: str = "rms", smoothing: float = 1e-3, param_correction: int = 1, gn_steps: int = 2,
    max_iterations: int = 10, min_cell_points: int = 20, significance: float = 3.0,
    prior: Prior | None = None, progress: ProgressFn | None = None,
) -> SurfaceFit:
    """:func:`fit_surface` from given parameters ``u, v`` (N,) in [0, 1] (steps 2-5).

    ``lengths_mm`` (the patch's extents along u and v, for the smoothing energy)
    default to a linear-regression estimate, which is meaningless for a closed
    direction: pass them for periodic fits. ``prior``: the surface, as a function of
    (u, v), that the smoothing pulls towards instead of a plate (module doc, step 3;
    needs ``smoothing > 0``).
    """
    pts = check_points(points, (3,), 1)
    u = np.asarray(u, dtype=float).copy()
    v = np.asarray(v, dtype=float).copy()
    N = pts.shape[0]
    if u.shape != (N,) or v.shape != (N,) or not (np.all(np.isfinite(u)) and np.all(np.isfinite(v))):
        raise ParameterError("u and v must be finite (N,) arrays matching the points")
    if u.min() < 0 or u.max() > 1 or v.min() < 0 or v.max() > 1:
        raise ParameterError("u and v must lie in [0, 1]")
    for name, val, lo, hi in (("degree_u", degree_u, 1, 5), ("degree_v", degree_v, 1, 5)):
        if not lo <= val <= hi:
            raise ParameterError(f"{name} must be {lo}..{hi}, got {val}")
    if not tol_mm > 0 or smoothing < 0 or significance < 0 or tol_measure not in ("rms", "max"):
        raise ParameterError("need tol_mm > 0, smoothing >= 0, significance >= 0, tol_measure 'rms' or 'max'")
    n_ctrl_u = int(min(max(n_ctrl_u, degree_u + 1), max_ctrl_u))
    n_ctrl_v = int(min(max(n_ctrl_v, degree_v + 1), max_ctrl_v))
    if N < n_ctrl_u * n_ctrl_v and smoothing == 0.0:
        raise FittingError(f"{N} points cannot determine {n_ctrl_u}x{n_ctrl_v} control points without smoothing")
    if N < (degree_u + 1) * (degree_v + 1):
        raise FittingError(f"{N} points are too few for a degree {degree_u}x{degree_v} patch")
    lengths = lengths_mm if lengths_mm is not None else _estimate_lengths(pts, u, v)
    lay_u = _initial_layout(u, degree_u, n_ctrl_u, periodic_u, uniform=prior is not None)
    lay_v = _initial_layout(v, degree_v, n_ctrl_v, False, uniform=prior is not None)

    history: list[tuple[int, int, float, float]] = []
    converged = False
    lam = 0.0
    for it in range(1, max_iterations + 1):
        for _ in range(param_correction + 1):
            ctrl, lam = lsq_surface(pts, u, v, lay_u, lay_v, smoothing, lengths, prior)
            u, v, d = project_to_surface(work_surface(ctrl, lay_u, lay_v), pts, u, v, gn_steps, periodic_u)
        rms, mx = float(np.sqrt(np.mean(d * d))), float(d.max())
        history.append((lay_u.n_ctrl, lay_v.n_ctrl, rms, mx))
        report_progress(progress, it / max_iterations,
                        f"surface fit {lay_u.n_ctrl}x{lay_v.n_ctrl}: rms {rms:.3f} mm, max {mx:.3f} mm")
        su, sv = lay_u.span_of(u), lay_v.span_of(v)
        nsu, nsv = lay_u.n_spans, lay_v.n_spans
        stat = _cell_stats(
            su * nsv + sv, d, nsu * nsv, tol_measure, min_cell_points, significance
        ).reshape(nsu, nsv)
        if not np.any(stat > tol_mm):
            converged = True
            break
        if it == max_iterations:
            break
        score_u, score_v = stat.max(axis=1), stat.max(axis=0)
        new_u = _refine(lay_u, u, np.flatnonzero(score_u > tol_mm), score_u, max_ctrl_u - lay_u.n_ctrl)
        new_v = _refine(lay_v, v, np.flatnonzero(score_v > tol_mm), score_v, max_ctrl_v - lay_v.n_ctrl)
        if new_u is None and new_v is None:
            break
        lay_u = new_u or lay_u
        lay_v = new_v or lay_v

    arr = clamped_surface(ctrl, lay_u, lay_v)
    return SurfaceFit(
        surface=surface_to_geomdl(arr), arrays=arr, u=u, v=v, rms_mm=history[-1][2],
        max_mm=history[-1][3], history=tuple(history), converged=converged,
        periodic_u=periodic_u, smoothing_weight=lam,
    )


def fit_surface(
    points: np.ndarray, *, base: PlaneBase | CylinderBase | SurfaceArrays | None = None,
    periodic_u: bool | None = None, degree_u: int = 3, degree_v: int = 3, n_ctrl_u: int = 8,
    n_ctrl_v: int = 8, max_ctrl_u: int = 60, max_ctrl_v: int = 60, tol_mm: float = 0.5,
    tol_measure: str = "rms", smoothing: float = 1e-3, param_correction: int = 1, gn_steps: int = 2,
    max_iterations: int = 10, min_cell_points: int = 20, significance: float = 3.0,
    base_prior: bool = False, progress: ProgressFn | None = None,
) -> SurfaceFit:
    """Fit scattered points (N, 3) mm with a B-spline surface refined to ``tol_mm`` (module doc).

    Args:
        base: where the parameters come from: ``None`` = a PCA plane
            (:func:`~.parametrize.fit_plane`), a :class:`PlaneBase`, a
            :class:`CylinderBase` (:func:`~.parametrize.fit_cylinder`), or a surface.
        periodic_u: cylinder bases only: closed in the angle (``None``: decided from
            the widest angular gap of the data, closed below 10°).
        n_ctrl_u, n_ctrl_v: the initial net (periodic: distinct control rows);
            ``max_ctrl_u/v`` cap refinement.
        tol_mm, tol_measure, min_cell_points, significance: the refinement criterion per
            knot cell (module docstring); ``converged`` = no cell over it.
        smoothing: thin-plate weight relative to the data term (dimensionless, ≥ 0).
        base_prior: a :class:`CylinderBase` is also the prior: the smoothing acts on the
            departure from it, so unseen regions follow the cylinder (module doc, step 3).
        param_correction: (project, solve) rounds per iteration; ``gn_steps``:
            Gauss-Newton steps per projection.
        progress: called once per iteration; may cancel.

    Returns:
        :class:`SurfaceFit` (``converged``: every judged cell within ``tol_mm``).
    """
    pts = check_points(points, (3,), 16)
    if base is None:
        base = fit_plane(pts)
    bp = parametrize_on_base(pts, base, periodic_u=periodic_u)
    prior = None
    if base_prior:
        if not isinstance(base, CylinderBase):
            raise ParameterError("base_prior needs a CylinderBase")
        prior = cylinder_prior(base, pts, bp)
    return fit_surface_uv(
        pts, bp.u, bp.v, lengths_mm=bp.lengths_mm, periodic_u=bp.periodic_u, degree_u=degree_u,
        degree_v=degree_v, n_ctrl_u=n_ctrl_u, n_ctrl_v=n_ctrl_v, max_ctrl_u=max_ctrl_u,
        max_ctrl_v=max_ctrl_v, tol_mm=tol_mm, tol_measure=tol_measure, smoothing=smoothing,
        param_correction=param_correction, gn_steps=gn_steps, max_iterations=max_iterations,
        min_cell_points=min_cell_points, significance=significance, prior=prior,
        progress=progress,
    )


def cylinder_prior(base: CylinderBase, points: np.ndarray, bp) -> Prior:
    """The base cylinder as a function of the parameters ``bp`` gave ``points``: the angle
    and the axial position are affine in ``u`` and ``v`` (:func:`parametrize_on_base`),
    so one point fixes the offsets."""
    theta, s, _ = cylinder_coordinates(base, points[:1])
    span_u = 2.0 * np.pi if bp.periodic_u else bp.lengths_mm[0] / base.radius
    th0 = float(theta[0] - bp.u[0] * span_u) if not bp.periodic_u else 0.0
    s0 = float(s[0] - bp.v[0] * bp.lengths_mm[1])
    a = np.asarray(base.axis_dir, float)
    e1 = np.asarray(base.ref_dir, float)
    e2 = np.cross(a, e1)
    o = np.asarray(base.axis_point, float)

    def at(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        th = th0 + u * span_u
        return (o + np.outer(s0 + v * bp.lengths_mm[1], a)
                + base.radius * (np.outer(np.cos(th), e1) + np.outer(np.sin(th), e2)))

    return at
