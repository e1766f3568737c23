"""Least-squares B-spline curves through ordered section points, refined to a tolerance.

The method (NURBS Book §9.4.1, "least squares curve approximation"):

1. parameters ``ū_k``: centripetal, eq. 9.6 (:func:`~.parametrize.centripetal_params`);
2. knots by averaging for approximation, eq. 9.68-9.69 (:func:`~.knots.approximation_knots`);
3. least squares ``(NᵀN) P = R`` (eq. 9.63-9.67). *Fixed ends* (the book's form):
   ``P_0 = Q_0``, ``P_n = Q_m``, the inner control points solve
   ``R_k = Q_k - N_0(ū_k) Q_0 - N_n(ū_k) Q_m``. *Free ends* (our option): all
   control points are unknowns, so noise in the two end points is averaged out
   like any other point's; the end points' parameters stay at 0 and 1 through
   parameter correction (else the curve's ends drift past the data, unconstrained);
4. parameter correction (Hoschek 1988): project every point onto the curve
   (Newton, :func:`~.project.project_to_curve`) and solve again, a few rounds;
5. refinement by knot insertion: every span whose residual (max, or RMS) exceeds
   ``tol_mm`` is split at the median parameter of its points; back to 3, until the
   tolerance or ``max_ctrl`` is reached. A split span that holds fewer than
   ``2 (p + 1)`` points is not split (the system would lose the Schoenberg-Whitney
   condition); the fit then reports ``converged=False``.

Closed sections (a hub's waterline): a *periodic* fit. The parameters include the
closing chord, breakpoints come from eq. 9.69 over one period, the ``m + p``
extended basis functions act on control points ``i mod m`` (so the fit is
``C^(p-1)`` across the seam at the first point), and the result is clamped at the
seam by knot insertion (A5.1, :func:`~.knots.clamp_periodic`) for geomdl/STEP.
Our departure from the book: the fit may carry an optional bending energy
``λ ∫ C_ss² ds`` (``smoothing``, relative to the data term; default 0).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ..bspline import CurveArrays, curve_to_geomdl
from ..errors import FittingError, ParameterError
from .design import curve_design_matrix, second_difference_matrix, solve_spd
from .evaluate import curve_eval
from .knots import (
    KnotLayout,
    approximation_knots,
    clamp_periodic,
    common_approximation_knots,
    periodic_breaks,
    span_split_points,
    split_spans,
)
from .parametrize import centripetal_params, check_points
from .project import project_to_curves
from .results import CurveFit


def _wrap_rows(lay: KnotLayout, ctrl: np.ndarray) -> np.ndarray:
    """(K, n_ext, d): periodic control points wrapped onto the extended basis."""
    if lay.closed:
        return ctrl[:, np.arange(lay.n_ctrl + lay.degree) % lay.n_ctrl]
    return ctrl


def _solve_all(Q: np.ndarray, sec: np.ndarray, u: np.ndarray, K: int, lay: KnotLayout,
               fixed_ends: bool, smoothing: float, ends: np.ndarray) -> np.ndarray:
    """Control points (K, n, d) of all sections' least-squares fits at once.

    One block-diagonal system (section k owns columns ``k n .. k n + n - 1``, so the
    bandwidth stays ``p`` and the banded Cholesky solves all sections together),
    eq. 9.63-9.67. Fixed ends: the columns of ``P_0 = Q_0`` and ``P_n = Q_m`` are
    eliminated (``ends`` (K, 2, d): first and last point of every section).
    The bending term per section is ``smoothing · tr(A_kᵀA_k) / tr(G2) · G2``: relative
    to the data term, so the section's length scale cancels.
    """
    n = lay.n_ctrl
    Al = curve_design_matrix(lay.degree, lay.work_knots, u, n if lay.closed else None)
    cols = Al.indices + np.repeat(sec, np.diff(Al.indptr)) * n
    A = sp.csr_matrix((Al.data, cols, Al.indptr), shape=(Q.shape[0], K * n))
    M = (A.T @ A).tocsr()
    rhs = A.T @ Q
    if smoothing > 0.0:
        G2 = sp.csr_matrix(second_difference_matrix(lay.degree, lay.work_knots, 1.0, n if lay.closed else None))
        tr = M.diagonal().reshape(K, n).sum(axis=1)
        M = M + sp.kron(sp.diags(smoothing * tr / G2.diagonal().sum()), G2)
    if not (fixed_ends and not lay.closed):
        return solve_spd(M, rhs).reshape(K, n, -1)
    fixed = np.zeros(K * n, bool)
    fixed[np.arange(K) * n] = True
    fixed[np.arange(K) * n + n - 1] = True
    P = np.zeros((K * n, Q.shape[1]))
    P[fixed] = ends.reshape(2 * K, -1)
    if n > 2:
        M = M.tocsc()
        free = ~fixed
        Mff = M[free][:, free]
        P[free] = solve_spd(Mff, rhs[free] - M[free][:, fixed] @ P[fixed])
    return P.reshape(K, n, -1)


def _check_knots(knots: np.ndarray, p: int, closed: bool) -> np.ndarray:
    k = np.asarray(knots, dtype=float)
    ok = bool(k.ndim == 1 and np.all(np.isfinite(k)) and np.all(np.diff(k) >= 0))
    if closed:
        ok = ok and k.size >= p + 2 and k[0] == 0.0 and k[-1] == 1.0 and bool(np.all(np.diff(k) > 0))
    else:
        ok = ok and k.size >= 2 * p + 2
        ok = ok and bool(np.all(k[: p + 1] == 0.0) and np.all(k[-p - 1 :] == 1.0))
        ok = ok and (k.size == 2 * p + 2
                     or int(np.max(np.unique(k[p + 1 : -p - 1], return_counts=True)[1])) <= p)
    if not ok:
        raise ParameterError("knots must be clamped on [0, 1] (closed: breakpoints 0 < ... < 1)")
    return k


def _check_params(u: np.ndarray, n: int, closed: bool) -> np.ndarray:
    u = np.asarray(u, dtype=float)
    ok = u.shape == (n,) and np.all(np.isfinite(u)) and np.all(np.diff(u) >= 0)
    ok = ok and u[0] == 0.0 and (u[-1] < 1.0 if closed else u[-1] == 1.0)
    if not ok:
        raise ParameterError("params must be (N,) non-decreasing from 0 to 1 (closed: below 1)")
    return u.copy()


def _span_stats(span_of: np.ndarray, d: np.ndarray, n_spans: int, measure: str):
    count = np.bincount(span_of, minlength=n_spans)
    if measure == "max":
        stat = np.zeros(n_spans)
        np.maximum.at(stat, span_of, d)
    else:
        ss = np.bincount(span_of, weights=d * d, minlength=n_spans)
        stat = np.sqrt(np.divide(ss, count, out=np.zeros(n_spans), where=count > 0))
    return stat, count


def _prepare(points: np.ndarray, closed: bool) -> tuple[np.ndarray, bool]:
    """Points to fit; a closed polyline given with its first point repeated at the end
    is fitted without the repeat (its parameter is then 1)."""
    Q = check_points(points, (2, 3), 2)
    repeated = bool(
        closed and Q.shape[0] > 2
        and np.linalg.norm(Q[0] - Q[-1]) <= 1e-9 * max(np.ptp(Q, axis=0).max(), 1e-300)
    )
    return (Q[:-1] if repeated else Q), repeated


def fit_curves_common(
    sections: list[np.ndarray], *, degree: int = 3, tol_mm: float = 0.1,
    n_ctrl: int | None = None, max_ctrl: int = 100, closed: bool = False,
    fixed_ends: bool = True, param_correction: int = 2, newton_steps: int = 2,
    max_iterations: int = 50, tol_measure: str = "max", smoothing: float = 0.0,
    knots: np.ndarray | None = None, params: list[np.ndarray] | None = None,
) -> list[CurveFit]:
    """Fit every section with one common knot vector, refined until all meet ``tol_mm``.

    The common vector starts from eq. 9.69 averaged over the sections
    (:func:`~.knots.common_approximation_knots`) and is refined where *any* section's
    residual exceeds the tolerance, so the curves come out compatible (same degree,
    same knots), as skinning needs (NURBS Book §10.3). One section = :func:`fit_curve`.
    Parameters as in :func:`fit_curve`; returns one :class:`CurveFit` per section.
    """
    p = int(degree)
    if not 1 <= p <= 7:
        raise ParameterError(f"degree must be 1..7, got {degree}")
    if not tol_mm > 0.0:
        raise ParameterError(f"tol_mm must be > 0, got {tol_mm}")
    if tol_measure not in ("max", "rms"):
        raise ParameterError(f"tol_measure must be 'max' or 'rms', got {tol_measure!r}")
    if not sections:
        raise FittingError("no sections to fit")
    prepared = [_prepare(s, closed) for s in sections]
    Qs = [q for q, _ in prepared]
    n_min = min(q.shape[0] for q in Qs)
    n0 = n_ctrl if n_ctrl is not None else max(p + 1, 4 if closed else p + 2)
    n0 = int(min(n0, n_min, max_ctrl))
    if n0 < p + 1 or max_ctrl < p + 1:
        raise FittingError(f"{n_min} points / max_ctrl {max_ctrl} cannot carry a degree-{p} curve")
    if params is None:
        us = [centripetal_params(q, closed) for q in Qs]
    else:
        us = [_check_params(u, q.shape[0], closed) for u, q in zip(params, Qs, strict=True)]
    if knots is not None:
        lay = KnotLayout(p, closed, _check_knots(knots, p, closed))
    elif closed:
        lay = KnotLayout(p, True, np.mean([periodic_breaks(u, n0) for u in us], axis=0))
    elif len(Qs) == 1:
        lay = KnotLayout(p, False, approximation_knots(us[0], p, n0))
    else:
        lay = KnotLayout(p, False, common_approximation_knots(us, p, n0))
    sizes = [q.shape[0] for q in Qs]
    K = len(Qs)
    sec = np.repeat(np.arange(K), sizes)
    Q = np.vstack(Qs)
    u = np.concatenate(us)
    ends = np.stack([np.stack([q[0], q[-1]]) for q in Qs])
    fixed = None  # open curves keep their end parameters at 0 and 1 (also with free ends)
    if not closed:
        fixed = np.zeros(Q.shape[0], bool)
        first = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        fixed[first] = True
        fixed[first + np.asarray(sizes) - 1] = True

    history: list[tuple[int, float, float]] = []
    converged = False
    it = 0
    last = None  # the last solved (layout, net, parameters, distances)
    for it in range(1, max_iterations + 1):
        # solve, project; param_correction more times: solve again at the foot points
        try:
            for _ in range(param_correction + 1):
                P = _solve_all(Q, sec, u, K, lay, fixed_ends, smoothing, ends)
                u, d = project_to_curves(
                    p, lay.work_knots, _wrap_rows(lay, P), sec, Q, u, newton_steps, closed, fixed
                )
        except FittingError:
            # a refined span left one section without data (its parameters moved in the
            # projection after the split was checked): keep the last solvable knots
            if last is None:
                raise
            lay, P, u, d = last
            break
        last = (lay, P, u, d)
        history.append((lay.n_ctrl, float(np.sqrt(np.mean(d**2))), float(d.max())))
        brk = lay.breaks
        span_of = lay.span_of(u)
        stat, count = _span_stats(span_of, d, lay.n_spans, tol_measure)
        bad = np.flatnonzero(stat > tol_mm)
        if bad.size == 0:
            converged = True
            break
        budget = max_ctrl - lay.n_ctrl
        # every section is solved on its own with the common knots, so each section
        # must keep data on both sides of a new knot (Schoenberg-Whitney per section)
        per_section = np.bincount(sec * lay.n_spans + span_of,
                                  minlength=K * lay.n_spans).reshape(K, lay.n_spans).min(axis=0)
        split = bad[(count[bad] >= 2 * (p + 1)) & (per_section[bad] >= 2)]
        split = split[np.argsort(-stat[split], kind="stable")][:budget]
        if split.size == 0 or it == max_iterations:
            break
        # where to split: the median of the parameters of all sections in the span
        new = span_split_points(brk[:-1], brk[1:], u, split)
        lay = KnotLayout(p, closed, split_spans(lay.knots, new))

    bounds = np.concatenate([[0], np.cumsum(sizes)])
    out = []
    for k, (_, repeated) in enumerate(prepared):
        uk, dk, Pk = u[bounds[k] : bounds[k + 1]], d[bounds[k] : bounds[k + 1]], P[k]
        if closed:
            knots_c, ctrl_c = clamp_periodic(p, lay.work_knots, Pk)
            arr = CurveArrays(p, knots_c, ctrl_c)
        else:
            arr = CurveArrays(p, lay.knots.copy(), Pk)
        if repeated:
            uk = np.append(uk, 1.0)
            dk = np.append(dk, dk[0])
        out.append(CurveFit(
            curve=curve_to_geomdl(arr), arrays=arr, u=uk,
            rms_mm=float(np.sqrt(np.mean(dk**2))), max_mm=float(dk.max()),
            n_ctrl=lay.n_ctrl, iterations=it, converged=converged, closed=closed,
            history=tuple(history),
        ))
    return out


def fit_curve(
    points: np.ndarray, *, degree: int = 3, tol_mm: float = 0.1, n_ctrl: int | None = None,
    max_ctrl: int = 100, closed: bool = False, fixed_ends: bool = True,
    param_correction: int = 2, newton_steps: int = 2, max_iterations: int = 50,
    tol_measure: str = "max", smoothing: float = 0.0, knots: np.ndarray | None = None,
    params: np.ndarray | None = None,
) -> CurveFit:
    """Fit an ordered polyline (N, 2|3) mm with a B-spline refined to ``tol_mm`` (module doc).

    Args:
        degree: polynomial degree p (1..7).
        tol_mm: residual tolerance per knot span, measured by ``tol_measure``:
            ``"max"`` (largest point distance, the default for sections) or ``"rms"``.
        n_ctrl: initial control points (closed: distinct ones); default ``p + 2``.
        max_ctrl: cap on control points reached by refinement.
        closed: periodic fit through the seam at the first point (``fixed_ends`` ignored).
        fixed_ends: interpolate the first and last point (NURBS Book §9.4.1) or not.
        param_correction: rounds of (project points, solve again) per iteration.
        newton_steps: Newton steps per projection.
        smoothing: bending-energy weight relative to the data term (0 = none).
        knots: initial knots instead of eq. 9.69 (open: a clamped vector on [0, 1];
            closed: breakpoints ``0 = t_0 < ... < t_m = 1``); ``n_ctrl`` is then ignored.
        params: (N,) starting parameters instead of eq. 9.6 (0 to 1; closed: below 1),
            e.g. known ones; a closed polyline's repeated end point is not counted.

    Returns:
        :class:`CurveFit`; ``converged`` tells whether ``tol_mm`` was met.
    """
    return fit_curves_common(
        [points], degree=degree, tol_mm=tol_mm, n_ctrl=n_ctrl, max_ctrl=max_ctrl, closed=closed,
        fixed_ends=fixed_ends, param_correction=param_correction, newton_steps=newton_steps,
        max_iterations=max_iterations, tol_measure=tol_measure, smoothing=smoothing, knots=knots,
        params=None if params is None else [params],
    )[0]


def evaluate_curve(fit: CurveFit, u: np.ndarray) -> np.ndarray:
    """(N, d) points of a fitted curve at ``u`` (vectorised)."""
    return curve_eval(fit.arrays, np.asarray(u, dtype=float))[0]
