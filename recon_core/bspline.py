"""Vectorised B-spline / NURBS evaluation (The NURBS Book, ch. 2-4), shared by
fitting, deviation, sections and export.

geomdl is our representation of record (``geomdl.BSpline.Surface`` and ``NURBS``);
its evaluation is per point in Python, so every bulk operation goes through the
array form here, :class:`SurfaceArrays` / :class:`CurveArrays`, and is checked
against geomdl in the tests.

Array conventions:
    knots        (m + 1,) float64, clamped (first and last value repeated p + 1 times)
    ctrl         curves (n, d); surfaces (n_u, n_v, d), index [i, j] = (u, v)
    weights      None for non-rational, else (n,) / (n_u, n_v)
    geomdl       flattens surface control points with v fastest: k = i * n_v + j
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def find_spans(degree: int, knots: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Knot span index of every parameter (NURBS Book A2.1, vectorised).

    Returns (N,) int64 ``s`` with ``knots[s] <= u < knots[s + 1]``, clamped to
    ``[degree, n - 1]`` where ``n = len(knots) - degree - 1`` control points, so that
    ``u`` at the last knot falls into the last non-empty span.
    """
    knots = np.asarray(knots, dtype=float)
    n_ctrl = len(knots) - degree - 1
    s = np.searchsorted(knots, np.asarray(u, dtype=float), side="right") - 1
    return np.clip(s, degree, n_ctrl - 1)


def basis_funs_ders(
    degree: int, knots: np.ndarray, spans: np.ndarray, u: np.ndarray, n_ders: int = 0
) -> np.ndarray:
    """Non-zero basis functions and their derivatives (NURBS Book A2.3, vectorised).

    Returns (N, n_ders + 1, degree + 1): ``[k, d, r]`` is the d-th derivative of
    ``N_{spans[k] - degree + r, degree}`` at ``u[k]``.
    """
    p = degree
    knots = np.asarray(knots, dtype=float)
    u = np.asarray(u, dtype=float)
    n = u.shape[0]
    ndu = np.zeros((n, p + 1, p + 1))
    ndu[:, 0, 0] = 1.0
    left = np.zeros((n, p + 1))
    right = np.zeros((n, p + 1))
    for j in range(1, p + 1):
        left[:, j] = u - knots[spans + 1 - j]
        right[:, j] = knots[spans + j] - u
        saved = np.zeros(n)
        for r in range(j):
            # lower triangle: knot differences
            ndu[:, j, r] = right[:, r + 1] + left[:, j - r]
            denom = ndu[:, j, r]
            with np.errstate(divide="ignore", invalid="ignore"):
                temp = np.where(denom != 0.0, ndu[:, r, j - 1] / denom, 0.0)
            # upper triangle: basis functions
            ndu[:, r, j] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        ndu[:, j, j] = saved

    n_ders_eff = min(n_ders, p)
    ders = np.zeros((n, n_ders + 1, p + 1))
    ders[:, 0, :] = ndu[:, :, p]
    if n_ders_eff == 0:
        return ders

    a = np.zeros((n, 2, p + 1))
    for r in range(p + 1):
        s1, s2 = 0, 1
        a[:, 0, :] = 0.0
        a[:, 0, 0] = 1.0
        for k in range(1, n_ders_eff + 1):
            d = np.zeros(n)
            rk = r - k
            pk = p - k
            if r >= k:
                with np.errstate(divide="ignore", invalid="ignore"):
                    den = ndu[:, pk + 1, rk]
                    a[:, s2, 0] = np.where(den != 0.0, a[:, s1, 0] / den, 0.0)
                d = a[:, s2, 0] * ndu[:, rk, pk]
            j1 = 1 if rk >= -1 else -rk
            j2 = k - 1 if (r - 1) <= pk else p - r
            for j in range(j1, j2 + 1):
                den = ndu[:, pk + 1, rk + j]
                with np.errstate(divide="ignore", invalid="ignore"):
                    a[:, s2, j] = np.where(den != 0.0, (a[:, s1, j] - a[:, s1, j - 1]) / den, 0.0)
                d = d + a[:, s2, j] * ndu[:, rk + j, pk]
            if r <= pk:
                den = ndu[:, pk + 1, r]
                with np.errstate(divide="ignore", invalid="ignore"):
                    a[:, s2, k] = np.where(den != 0.0, -a[:, s1, k - 1] / den, 0.0)
                d = d + a[:, s2, k] * ndu[:, r, pk]
            ders[:, k, r] = d
            s1, s2 = s2, s1
    fac = p
    for k in range(1, n_ders_eff + 1):
        ders[:, k, :] *= fac
        fac *= p - k
    return ders


def basis_funs_fast(
    degree: int, knots: np.ndarray, spans: np.ndarray, u: np.ndarray, n_ders: int = 0
) -> np.ndarray:
    """Same result as :func:`basis_funs_ders`, computed column-wise for bulk work.

    Values by the triangular scheme of NURBS Book A2.2 and derivatives by the
    degree-lowering recursion of eq. 2.9 (``N'_{i,q} = q N_{i,q-1} / (u_{i+q} - u_i)
    - q N_{i+1,q-1} / (u_{i+q+1} - u_{i+1})``) applied ``n_ders`` times to the
    lower-degree tables of A2.2. Every intermediate is a contiguous (N,) array, which
    is 5-10x faster than the (N, p+1, p+1) tables of A2.3 on a million parameters
    (fitting's design matrices, Gauss-Newton projections). The denominators are knot
    differences that contain the non-empty span ``[knots[s], knots[s+1])``, so they
    are positive for spans from :func:`find_spans` (no division guards needed).

    Returns (N, n_ders + 1, degree + 1), like :func:`basis_funs_ders`.
    """
    p = int(degree)
    knots = np.asarray(knots, dtype=float)
    u = np.asarray(u, dtype=float)
    spans = np.asarray(spans)
    kt = {o: knots[spans + o] for o in range(-p + 1, p + 1)}  # knots[s + o]
    left = [u] + [u - kt[1 - j] for j in range(1, p + 1)]
    right = [u] + [kt[j] - u for j in range(1, p + 1)]
    # stages[q][r] = N_{s-q+r, q}(u): the A2.2 table of every degree q <= p
    stages: list[list[np.ndarray]] = [[np.ones_like(u)]]
    for j in range(1, p + 1):
        prev = stages[-1]
        saved: np.ndarray | float = 0.0
        new = []
        for r in range(j):
            temp = prev[r] / (right[r + 1] + left[j - r])
            new.append(saved + right[r + 1] * temp)
            saved = left[j - r] * temp
        new.append(np.asarray(saved))
        stages.append(new)
    out = np.empty((u.shape[0], n_ders + 1, p + 1))
    for r in range(p + 1):
        out[:, 0, r] = stages[p][r]
    nd = min(n_ders, p)
    if n_ders > nd:
        out[:, nd + 1 :, :] = 0.0
    # ders[q][k] = k-th derivatives of the degree-q table; the n_ders-th derivative of
    # degree p needs the (k)-th of degree p - nd + k only
    ders = {q: [stages[q]] for q in range(p + 1)}
    for k in range(1, nd + 1):
        for q in range(p - nd + k, p + 1):
            lower = ders[q - 1][k - 1]
            cur = []
            for r in range(q + 1):
                if r == 0:
                    val = (-q / (kt[1] - kt[1 - q])) * lower[0]
                elif r == q:
                    val = (q / (kt[r] - kt[r - q])) * lower[r - 1]
                else:
                    val = (q / (kt[r] - kt[r - q])) * lower[r - 1] - (
                        q / (kt[r + 1] - kt[r + 1 - q])
                    ) * lower[r]
                cur.append(val)
            ders[q].append(cur)
        for r in range(p + 1):
            out[:, k, r] = ders[p][k][r]
    return out


@dataclass(frozen=True, eq=False)
class CurveArrays:
    """A B-spline / NURBS curve as arrays. ``ctrl`` (n, d), ``weights`` (n,) or None."""

    degree: int
    knots: np.ndarray
    ctrl: np.ndarray
    weights: np.ndarray | None = None

    @property
    def domain(self) -> tuple[float, float]:
        return float(self.knots[self.degree]), float(self.knots[-self.degree - 1])

    def evaluate(self, u: np.ndarray, n_ders: int = 0) -> np.ndarray:
        """Points and derivatives: (n_ders + 1, N, d); ``[0]`` are the points."""
        return curve_derivatives(self, np.atleast_1d(np.asarray(u, dtype=float)), n_ders)


@dataclass(frozen=True, eq=False)
class SurfaceArrays:
    """A B-spline / NURBS surface as arrays. ``ctrl`` (n_u, n_v, d)."""

    degree_u: int
    degree_v: int
    knots_u: np.ndarray
    knots_v: np.ndarray
    ctrl: np.ndarray
    weights: np.ndarray | None = None

    @property
    def domain(self) -> tuple[tuple[float, float], tuple[float, float]]:
        pu, pv = self.degree_u, self.degree_v
        return (
            (float(self.knots_u[pu]), float(self.knots_u[-pu - 1])),
            (float(self.knots_v[pv]), float(self.knots_v[-pv - 1])),
        )

    def evaluate(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(N, d) points at parameters u, v (each (N,))."""
        return surface_derivatives(self, u, v, 0)[:, 0, 0]

    def derivatives(self, u: np.ndarray, v: np.ndarray, n_ders: int = 1) -> np.ndarray:
        """(N, n_ders + 1, n_ders + 1, d): ``[k, a, b]`` = d^(a+b) S / du^a dv^b."""
        return surface_derivatives(self, u, v, n_ders)

    def normals(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(N, 3) unit normals S_u x S_v (zero where the surface is degenerate)."""
        d = surface_derivatives(self, u, v, 1)
        nrm = np.cross(d[:, 1, 0], d[:, 0, 1])
        length = np.linalg.norm(nrm, axis=1, keepdims=True)
        return np.divide(nrm, length, out=np.zeros_like(nrm), where=length > 0)


def _binom(n: int, k: int) -> int:
    from math import comb

    return comb(n, k)


def curve_derivatives(curve: CurveArrays, u: np.ndarray, n_ders: int = 0) -> np.ndarray:
    """(n_ders + 1, N, d) curve points and derivatives (A3.2; rational: A4.2)."""
    p = curve.degree
    spans = find_spans(p, curve.knots, u)
    ders = basis_funs_ders(p, curve.knots, spans, u, n_ders)  # (N, K, p+1)
    idx = spans[:, None] - p + np.arange(p + 1)[None, :]  # (N, p+1)
    if curve.weights is None:
        P = curve.ctrl[idx]  # (N, p+1, d)
        return np.einsum("nkr,nrd->knd", ders, P)
    w = curve.weights[idx]  # (N, p+1)
    Pw = curve.ctrl[idx] * w[..., None]
    Aders = np.einsum("nkr,nrd->knd", ders, Pw)
    wders = np.einsum("nkr,nr->kn", ders, w)
    CK = np.zeros_like(Aders)
    for k in range(n_ders + 1):
        v = Aders[k].copy()
        for i in range(1, k + 1):
            v -= _binom(k, i) * wders[i][:, None] * CK[k - i]
        CK[k] = v / wders[0][:, None]
    return CK


def surface_derivatives(
    surf: SurfaceArrays, u: np.ndarray, v: np.ndarray, n_ders: int = 0
) -> np.ndarray:
    """(N, n_ders + 1, n_ders + 1, d) surface derivatives (A3.6; rational: A4.4).

    Entries with a + b > n_ders are computed too (cheaply) but are only exact for
    non-rational surfaces.
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    v = np.atleast_1d(np.asarray(v, dtype=float))
    pu, pv = surf.degree_u, surf.degree_v
    su = find_spans(pu, surf.knots_u, u)
    sv = find_spans(pv, surf.knots_v, v)
    Nu = basis_funs_ders(pu, surf.knots_u, su, u, n_ders)  # (N, K, pu+1)
    Nv = basis_funs_ders(pv, surf.knots_v, sv, v, n_ders)  # (N, K, pv+1)
    iu = su[:, None] - pu + np.arange(pu + 1)[None, :]
    iv = sv[:, None] - pv + np.arange(pv + 1)[None, :]
    P = surf.ctrl[iu[:, :, None], iv[:, None, :]]  # (N, pu+1, pv+1, d)
    if surf.weights is None:
        return np.einsum("nar,nbs,nrsd->nabd", Nu, Nv, P, optimize=True)
    w = surf.weights[iu[:, :, None], iv[:, None, :]]  # (N, pu+1, pv+1)
    A = np.einsum("nar,nbs,nrsd->nabd", Nu, Nv, P * w[..., None], optimize=True)
    W = np.einsum("nar,nbs,nrs->nab", Nu, Nv, w, optimize=True)
    SKL = np.zeros_like(A)
    K = n_ders
    for k in range(K + 1):
        for m in range(K - k + 1):
            val = A[:, k, m].copy()
            for j in range(1, m + 1):
                val -= _binom(m, j) * W[:, 0, j][:, None] * SKL[:, k, m - j]
            for i in range(1, k + 1):
                val -= _binom(k, i) * W[:, i, 0][:, None] * SKL[:, k - i, m]
                v2 = np.zeros_like(val)
                for j in range(1, m + 1):
                    v2 += _binom(m, j) * W[:, i, j][:, None] * SKL[:, k - i, m - j]
                val -= _binom(k, i) * v2
            SKL[:, k, m] = val / W[:, 0, 0][:, None]
    return SKL


# ---------------------------------------------------------------- geomdl bridge


def surface_from_geomdl(surf) -> SurfaceArrays:
    """Arrays of a ``geomdl.BSpline.Surface`` or ``geomdl.NURBS.Surface``."""
    nu, nv = surf.ctrlpts_size_u, surf.ctrlpts_size_v
    ctrl = np.asarray(surf.ctrlpts, dtype=float).reshape(nu, nv, -1)
    weights = None
    if getattr(surf, "rational", False):
        weights = np.asarray(surf.weights, dtype=float).reshape(nu, nv)
        if np.allclose(weights, 1.0):
            weights = None
    return SurfaceArrays(
        degree_u=int(surf.degree_u),
        degree_v=int(surf.degree_v),
        knots_u=np.asarray(surf.knotvector_u, dtype=float),
        knots_v=np.asarray(surf.knotvector_v, dtype=float),
        ctrl=ctrl,
        weights=weights,
    )


def surface_to_geomdl(arr: SurfaceArrays):
    """A ``geomdl`` surface (NURBS if ``weights`` is set, else BSpline)."""
    from geomdl import NURBS, BSpline

    nu, nv, _ = arr.ctrl.shape
    surf = NURBS.Surface() if arr.weights is not None else BSpline.Surface()
    surf.degree_u = arr.degree_u
    surf.degree_v = arr.degree_v
    pts = arr.ctrl.reshape(nu * nv, -1)
    if arr.weights is not None:
        # geomdl's NURBS.Surface.set_ctrlpts takes weighted points (w x, w y, w z, w)
        w = arr.weights.reshape(-1, 1)
        pts = np.hstack([pts * w, w])
    surf.set_ctrlpts(pts.tolist(), nu, nv)
    surf.knotvector_u = arr.knots_u.tolist()
    surf.knotvector_v = arr.knots_v.tolist()
    return surf


def curve_from_geomdl(curve) -> CurveArrays:
    weights = None
    if getattr(curve, "rational", False):
        weights = np.asarray(curve.weights, dtype=float)
        if np.allclose(weights, 1.0):
            weights = None
    return CurveArrays(
        degree=int(curve.degree),
        knots=np.asarray(curve.knotvector, dtype=float),
        ctrl=np.asarray(curve.ctrlpts, dtype=float),
        weights=weights,
    )


def curve_to_geomdl(arr: CurveArrays):
    from geomdl import NURBS, BSpline

    curve = NURBS.Curve() if arr.weights is not None else BSpline.Curve()
    curve.degree = arr.degree
    curve.ctrlpts = arr.ctrl.tolist()
    if arr.weights is not None:
        curve.weights = arr.weights.tolist()
    curve.knotvector = arr.knots.tolist()
    return curve
