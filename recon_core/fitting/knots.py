"""Knot vectors: placement (NURBS Book §9.2.1, §9.4.1), refinement, knot insertion (A5.1).

Clamped knot vectors are ``[a]*(p+1) + interior + [b]*(p+1)`` on the parameter domain
``[0, 1]``. Closed (periodic) fits use *breakpoints* ``t_0 = 0 < t_1 < ... < t_m = 1``
(one period, ``m`` spans = ``m`` distinct control points) extended periodically by
``p`` knots at each end (:func:`periodic_knots`); :func:`clamp_periodic` turns such a
curve into an ordinary clamped B-spline of the same shape by knot insertion.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..bspline import find_spans
from ..errors import FittingError, ParameterError


def _check_params(params: np.ndarray) -> np.ndarray:
    params = np.asarray(params, dtype=float)
    if params.ndim != 1 or params.size < 2:
        raise ParameterError("parameters must be a 1-D array of at least 2 values")
    if not np.all(np.isfinite(params)) or np.any(np.diff(params) < 0):
        raise ParameterError("parameters must be finite and non-decreasing")
    return params


def averaging_knots(params: np.ndarray, degree: int) -> np.ndarray:
    """Knots for interpolation by averaging, NURBS Book eq. 9.8.

    ``u_{j+p} = (1/p) sum_{i=j}^{j+p-1} ū_i`` for ``j = 1..n-p`` with ``n + 1`` the
    number of parameters ``ū`` (= control points); ends clamped at ``ū_0``, ``ū_n``.
    """
    ub = _check_params(params)
    p = int(degree)
    n = ub.size - 1
    if p < 1 or n < p:
        raise ParameterError(f"averaging knots need at least degree + 1 = {p + 1} parameters, got {n + 1}")
    if n > p:
        csum = np.concatenate([[0.0], np.cumsum(ub)])
        j = np.arange(1, n - p + 1)
        interior = (csum[j + p] - csum[j]) / p
    else:
        interior = np.empty(0)
    return np.concatenate([np.full(p + 1, ub[0]), interior, np.full(p + 1, ub[-1])])


def _averaged_positions(ub: np.ndarray, n_spans: int) -> np.ndarray:
    """Interior knots of eq. 9.69 for ``n_spans`` spans over the parameters ``ub``.

    ``d = len(ub) / n_spans``; for ``j = 1..n_spans-1``: ``i = int(j d)``,
    ``α = j d - i``, ``u_j = (1 - α) ū_{i-1} + α ū_i``.
    """
    j = np.arange(1, n_spans)
    jd = j * (ub.size / n_spans)
    i = np.floor(jd).astype(np.int64)
    alpha = jd - i
    return (1.0 - alpha) * ub[i - 1] + alpha * ub[i]


def approximation_knots(params: np.ndarray, degree: int, n_ctrl: int) -> np.ndarray:
    """Knots for least-squares approximation, NURBS Book eq. 9.68-9.69.

    With ``m + 1`` parameters and ``n + 1 = n_ctrl`` control points,
    ``d = (m + 1) / (n - p + 1)`` and for ``j = 1..n-p``: ``i = int(j d)``,
    ``α = j d - i``, ``u_{p+j} = (1 - α) ū_{i-1} + α ū_i`` (eq. 9.69), which puts a
    knot span over roughly every ``d`` data points, so every span holds data.
    """
    ub = _check_params(params)
    p, n_ctrl = int(degree), int(n_ctrl)
    if p < 1 or n_ctrl < p + 1:
        raise ParameterError(f"need n_ctrl >= degree + 1 = {p + 1}, got {n_ctrl}")
    if ub.size < n_ctrl:
        raise FittingError(f"{ub.size} points cannot determine {n_ctrl} control points")
    interior = _averaged_positions(ub, n_ctrl - p)
    return np.concatenate([np.full(p + 1, ub[0]), interior, np.full(p + 1, ub[-1])])


def common_approximation_knots(params_list: list[np.ndarray], degree: int, n_ctrl: int) -> np.ndarray:
    """One knot vector for several sections: eq. 9.69 per section, averaged knot by knot.

    This is the "fit every section with one common knot vector" route to compatible
    section curves (NURBS Book §10.3 makes fitted curves compatible afterwards by
    knot merging, A5.4; a common vector avoids the growth in control points).
    """
    knots = np.array([approximation_knots(u, degree, n_ctrl) for u in params_list])
    return knots.mean(axis=0)


def periodic_breaks(params: np.ndarray, n_spans: int) -> np.ndarray:
    """Breakpoints ``t_0 = 0 < ... < t_m = 1`` of a closed fit: eq. 9.69 on one period.

    ``params`` are the closed-curve parameters in ``[0, 1)`` (the closing chord makes
    the period 1); ``m = n_spans`` spans give ``m`` distinct control points.
    """
    ub = _check_params(params)
    if n_spans < 2 or ub.size < n_spans:
        raise FittingError(f"{ub.size} points cannot determine {n_spans} periodic control points")
    return np.concatenate([[0.0], _averaged_positions(ub, n_spans), [1.0]])


def periodic_knots(breaks: np.ndarray, degree: int) -> np.ndarray:
    """The unclamped knot vector of a periodic B-spline with period 1 (length m + 2p + 1).

    ``U = [t_{m-p} - 1, ..., t_{m-1} - 1, t_0, ..., t_m, t_1 + 1, ..., t_p + 1]``;
    its ``m + p`` basis functions over the domain ``[t_0, t_m]`` act on control
    points ``P_{i mod m}``.
    """
    t = np.asarray(breaks, dtype=float)
    p = int(degree)
    m = t.size - 1
    if m < p + 1:
        raise FittingError(f"a periodic degree-{p} spline needs at least {p + 1} spans, got {m}")
    return np.concatenate([t[m - p : m] - 1.0, t, t[1 : p + 1] + 1.0])


def insert_knot(degree: int, knots: np.ndarray, ctrl: np.ndarray, u: float, times: int = 1):
    """Insert ``u`` into a curve ``times`` times (Boehm; NURBS Book A5.1 CurveKnotIns).

    ``ctrl`` is (n, D): D may stack many curves (a surface's control columns), which
    is how a surface is refined in one direction (A5.3). Returns (knots, ctrl).
    """
    p = int(degree)
    U = np.asarray(knots, dtype=float)
    P = np.asarray(ctrl, dtype=float)
    k = int(np.searchsorted(U, u, side="right") - 1)
    s = int(np.count_nonzero(U == u))
    r = int(times)
    if r <= 0:
        return U.copy(), P.copy()
    if r + s > p:
        raise ParameterError(f"knot {u} would exceed multiplicity {p} (has {s}, insert {r})")
    if not (U[p] <= u <= U[-p - 1]):
        raise ParameterError(f"knot {u} outside the domain [{U[p]}, {U[-p - 1]}]")
    n = P.shape[0] - 1
    Q = np.zeros((n + 1 + r,) + P.shape[1:])
    Q[: k - p + 1] = P[: k - p + 1]
    Q[k - s + r :] = P[k - s :]
    R = P[k - p : k - s + 1].copy()
    L = k - p
    for j in range(1, r + 1):
        L = k - p + j
        for i in range(p - j - s + 1):
            alpha = (u - U[L + i]) / (U[i + k + 1] - U[L + i])
            R[i] = alpha * R[i + 1] + (1.0 - alpha) * R[i]
        Q[L] = R[0]
        Q[k + r - j - s] = R[p - j - s]
    for i in range(L + 1, k - s):
        Q[i] = R[i - L]
    new_knots = np.concatenate([U[: k + 1], np.full(r, u), U[k + 1 :]])
    return new_knots, Q


def clamp_periodic(degree: int, knots: np.ndarray, ctrl: np.ndarray):
    """A periodic spline (:func:`periodic_knots`, ``ctrl`` (m, D) unwrapped) as a clamped one.

    Inserting the seam ``u = 0`` and ``u = 1`` until multiplicity ``p`` (A5.1) makes
    the curve pass through a control point there without changing its shape; the
    knots and control points outside ``[0, 1]`` are then dropped. The result has
    ``m + p`` control points, the first equal to the last, and clamped knots
    ``[0]*(p+1) + t_1..t_{m-1} + [1]*(p+1)``: a closed curve that is C^(p-1) across
    the seam, which a clamped representation (geomdl, STEP) does not record.
    """
    p = int(degree)
    P = np.asarray(ctrl, dtype=float)
    m = P.shape[0]
    U = np.asarray(knots, dtype=float)
    Pw = P[np.arange(m + p) % m]
    for end in (0.0, 1.0):
        s = int(np.count_nonzero(U == end))
        U, Pw = insert_knot(p, U, Pw, end, p - s)
    f = int(np.flatnonzero(U == 0.0)[0])
    n_c = m + p
    Pc = Pw[f - 1 : f - 1 + n_c]
    interior = U[(U > 0.0) & (U < 1.0)]
    Kc = np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
    return Kc, Pc


def split_spans(knots: np.ndarray, new_knots: np.ndarray) -> np.ndarray:
    """The knot vector (clamped or periodic breakpoints) with ``new_knots`` merged in."""
    return np.sort(np.concatenate([np.asarray(knots, float), np.asarray(new_knots, float)]))


def span_split_points(
    span_lo: np.ndarray, span_hi: np.ndarray, params: np.ndarray, spans: np.ndarray,
    at: str = "median",
) -> np.ndarray:
    """Where to split each span in ``spans``: the median data parameter or the midpoint.

    ``span_lo/hi`` (S,) are the span ends of every span index, ``params`` (N,) the
    data parameters (any order). The median keeps data on both sides of the new knot
    (the Schoenberg-Whitney condition of unregularised least squares); a median on or
    too near a span end falls back to the midpoint.
    """
    lo, hi = span_lo[spans], span_hi[spans]
    mid = 0.5 * (lo + hi)
    if at == "midpoint" or params.size == 0:
        return mid
    s = np.sort(params)  # spans are intervals of the parameter: one sort serves all
    first = np.searchsorted(s, lo, side="left")
    count = np.searchsorted(s, hi, side="left") - first
    med = np.where(count > 0, s[np.clip(first + count // 2, 0, s.size - 1)], mid)
    margin = 0.1 * (hi - lo)
    ok = (med > lo + margin) & (med < hi - margin)
    return np.where(ok, med, mid)


@dataclass(frozen=True, eq=False)
class KnotLayout:
    """The knot state of one direction: a clamped knot vector (open) or the breakpoints
    ``t_0..t_m`` of a periodic spline (``closed``). ``work_knots`` is the vector to
    evaluate with (the extended one when closed); spans are numbered ``0..n_spans-1``."""

    degree: int
    closed: bool
    knots: np.ndarray  # clamped knot vector, or breakpoints t_0..t_m when closed

    @property
    def work_knots(self) -> np.ndarray:
        return periodic_knots(self.knots, self.degree) if self.closed else self.knots

    @property
    def n_ctrl(self) -> int:
        return self.knots.size - 1 if self.closed else self.knots.size - self.degree - 1

    @property
    def breaks(self) -> np.ndarray:
        return self.knots if self.closed else np.unique(self.knots)

    @property
    def n_spans(self) -> int:
        return self.breaks.size - 1

    def span_of(self, u: np.ndarray) -> np.ndarray:
        return find_spans(self.degree, self.work_knots, u) - self.degree
