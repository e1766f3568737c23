"""Bulk evaluation of the fits: curves through the basis, surfaces through per-cell polynomials.

On every knot span a B-spline curve, and on every knot cell a tensor-product
surface, is one polynomial (:class:`CurvePolynomials`, :class:`PatchPolynomials`). We convert once per surface (NURBS Book §6.6 discusses the
power-basis form; we get each span's basis polynomials by interpolating the basis
at ``p + 1`` points of the span): ``S = Σ_ab C[cell, a, b] s^a t^b`` in the cell's
local coordinates ``s, t ∈ [0, 1]``. Evaluating a point is then a gather of one
contiguous coefficient block and two small products, without computing any basis
function — about twice as fast as A3.6 on 10⁶ points, which is what the
Gauss-Newton projections of a fitting loop spend their time on. Results agree with
A3.6 (and geomdl) to ~1e-12 relative (tests).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..bspline import CurveArrays, SurfaceArrays, basis_funs_fast, find_spans

_CHUNK = 1 << 17


def curve_eval(curve: CurveArrays, u: np.ndarray, n_ders: int = 0) -> np.ndarray:
    """(n_ders + 1, N, d) points and derivatives of a non-rational curve (A3.2)."""
    return curves_eval(curve.degree, curve.knots, curve.ctrl[None], np.zeros(len(u), np.int64), u, n_ders)


def curves_eval(
    degree: int, knots: np.ndarray, ctrl: np.ndarray, which: np.ndarray, u: np.ndarray, n_ders: int = 0
) -> np.ndarray:
    """(n_ders + 1, N, d): point k on curve ``which[k]`` of K curves sharing ``knots``.

    ``ctrl`` (K, n, d): compatible curves (the sections of a skinning fit), all
    evaluated in one vectorised pass (:class:`CurvePolynomials`).
    """
    return CurvePolynomials.from_ctrl(degree, knots, ctrl).evaluate(which, u, n_ders)


@dataclass(frozen=True, eq=False)
class _SpanPolys:
    """Power-basis form of the basis on every non-empty span of one direction."""

    degree: int
    knots: np.ndarray
    span_index: np.ndarray  # (S,) knot-span index s of every non-empty span
    to_cell: np.ndarray  # (len(knots),) s -> 0..S-1 (-1 for empty spans)
    lo: np.ndarray  # (S,) span starts
    h: np.ndarray  # (S,) span lengths
    M: np.ndarray  # (S, p+1 [r], p+1 [a]): N_{s-p+r}(lo + h x) = Σ_a M[., r, a] x^a

    @classmethod
    def build(cls, degree: int, knots: np.ndarray) -> _SpanPolys:
        p = int(degree)
        knots = np.asarray(knots, dtype=float)
        n = len(knots) - p - 1
        s = np.arange(p, n)
        s = s[knots[s + 1] > knots[s]]
        lo, h = knots[s], knots[s + 1] - knots[s]
        x = np.linspace(0.0, 1.0, p + 1)
        uu = (lo[:, None] + h[:, None] * x[None, :]).ravel()
        vals = basis_funs_fast(p, knots, np.repeat(s, p + 1), uu)[:, 0].reshape(s.size, p + 1, p + 1)
        V = np.vander(x, p + 1, increasing=True)  # V[k, a] = x_k^a
        M = np.linalg.solve(V[None], vals).transpose(0, 2, 1)  # (S, r, a)
        to_cell = np.full(len(knots), -1, dtype=np.int64)
        to_cell[s] = np.arange(s.size)
        return cls(p, knots, s, to_cell, lo, h, M)

    def local(self, u: np.ndarray, n_ders: int) -> tuple[np.ndarray, np.ndarray]:
        """Cell index (N,) and power rows (N, n_ders + 1, p + 1): ``d^k/du^k x^a``."""
        p = self.degree
        j = self.to_cell[find_spans(p, self.knots, u)]
        x = (u - self.lo[j]) / self.h[j]
        X = np.zeros((u.shape[0], n_ders + 1, p + 1))
        X[:, 0, 0] = 1.0
        for a in range(1, p + 1):
            X[:, 0, a] = X[:, 0, a - 1] * x
        if n_ders:
            inv_h = 1.0 / self.h[j]
            for k in range(1, min(n_ders, p) + 1):
                for a in range(k, p + 1):  # a!/(a-k)! x^(a-k) / h^k
                    X[:, k, a] = a * X[:, k - 1, a - 1] * inv_h
        return j, X


@dataclass(frozen=True, eq=False)
class CurvePolynomials:
    """K compatible non-rational curves as one polynomial per (curve, span).

    ``coef`` (K * S, p + 1, d): curve ``k``, span ``j`` at ``k S + j``.
    """

    spans: _SpanPolys
    coef: np.ndarray

    @classmethod
    def from_ctrl(cls, degree: int, knots: np.ndarray, ctrl: np.ndarray) -> CurvePolynomials:
        """From (K, n, d) control points sharing ``knots``."""
        sp_ = _SpanPolys.build(degree, knots)
        idx = (sp_.span_index - sp_.degree)[:, None] + np.arange(sp_.degree + 1)[None, :]  # (S, p+1)
        C = np.einsum("jra,kjrd->kjad", sp_.M, ctrl[:, idx])
        return cls(sp_, np.ascontiguousarray(C.reshape(-1, sp_.degree + 1, ctrl.shape[2])))

    def evaluate(self, which: np.ndarray, u: np.ndarray, n_ders: int = 0) -> np.ndarray:
        """(n_ders + 1, N, d): point k on curve ``which[k]``."""
        j, X = self.spans.local(np.asarray(u, dtype=float), n_ders)
        Cg = np.take(self.coef, which * self.spans.span_index.size + j, axis=0)  # (N, p+1, d)
        return np.matmul(X, Cg).transpose(1, 0, 2)


@dataclass(frozen=True, eq=False)
class PatchPolynomials:
    """A tensor-product surface as one polynomial per knot cell.

    ``coef`` (cells, p_u + 1, (p_v + 1) d): ``coef[c].reshape(pu+1, pv+1, d)[a, b]``
    multiplies ``s^a t^b``. Works on clamped and on unclamped (periodic) knots. A
    rational surface is kept in homogeneous coordinates (``w P``, ``w``: ``dim`` counts
    the weight) and divided out on evaluation (NURBS Book eq. 4.19, quotient rule).
    """

    pu: _SpanPolys
    pv: _SpanPolys
    coef: np.ndarray
    dim: int
    rational: bool = False

    @classmethod
    def from_surface(cls, surf: SurfaceArrays) -> PatchPolynomials:
        ctrl = surf.ctrl
        if surf.weights is not None:
            w = np.asarray(surf.weights, dtype=float).reshape(ctrl.shape[:2])[..., None]
            ctrl = np.concatenate([ctrl * w, w], axis=2)
        su = _SpanPolys.build(surf.degree_u, surf.knots_u)
        sv = _SpanPolys.build(surf.degree_v, surf.knots_v)
        p, q = su.degree, sv.degree
        iu = (su.span_index - p)[:, None] + np.arange(p + 1)[None, :]  # (Su, p+1)
        iv = (sv.span_index - q)[:, None] + np.arange(q + 1)[None, :]
        blocks = ctrl[iu[:, None, :, None], iv[None, :, None, :]]  # (Su, Sv, p+1, q+1, d)
        C = np.einsum("ira,jsb,ijrsd->ijabd", su.M, sv.M, blocks, optimize=True)
        d = ctrl.shape[2]
        return cls(su, sv, np.ascontiguousarray(C.reshape(-1, p + 1, (q + 1) * d)), d,
                   surf.weights is not None)

    def evaluate(self, u: np.ndarray, v: np.ndarray, n_ders: int = 0) -> np.ndarray:
        """(N, 1, d) points, or (N, 3, d) ``[S, S_u, S_v]`` for ``n_ders=1`` (chunked)."""
        H = self._evaluate_coef(u, v, n_ders)
        if not self.rational:
            return H
        w = H[:, :, -1:]
        out = np.empty((H.shape[0], H.shape[1], self.dim - 1))
        out[:, 0] = H[:, 0, :-1] / w[:, 0]
        for k in range(1, H.shape[1]):  # (A_k - w_k S) / w
            out[:, k] = (H[:, k, :-1] - w[:, k] * out[:, 0]) / w[:, 0]
        return out

    def _evaluate_coef(self, u: np.ndarray, v: np.ndarray, n_ders: int) -> np.ndarray:
        u = np.asarray(u, dtype=float)
        v = np.asarray(v, dtype=float)
        n, d = u.shape[0], self.dim
        q1 = self.pv.degree + 1
        n_cv = self.pv.span_index.size
        out = np.empty((n, 1 + 2 * int(n_ders > 0), d))
        for a in range(0, n, _CHUNK):
            ju, X = self.pu.local(u[a : a + _CHUNK], min(n_ders, 1))
            jv, Y = self.pv.local(v[a : a + _CHUNK], min(n_ders, 1))
            m = ju.shape[0]
            Cg = np.take(self.coef, ju * n_cv + jv, axis=0)  # (m, p+1, (q+1) d)
            T = np.matmul(X, Cg).reshape(m, -1, q1, d)  # (m, 1|2, q+1, d)
            out[a : a + m, 0] = np.einsum("nb,nbd->nd", Y[:, 0], T[:, 0])
            if n_ders:
                out[a : a + m, 1] = np.einsum("nb,nbd->nd", Y[:, 0], T[:, 1])
                out[a : a + m, 2] = np.einsum("nb,nbd->nd", Y[:, 1], T[:, 0])
        return out


def surface_eval(surf: SurfaceArrays, u: np.ndarray, v: np.ndarray, n_ders: int = 0) -> np.ndarray:
    """(N, 1, d) points, or (N, 3, d) ``[S, S_u, S_v]`` for ``n_ders=1``."""
    return PatchPolynomials.from_surface(surf).evaluate(u, v, n_ders)
