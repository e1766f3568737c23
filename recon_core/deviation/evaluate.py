"""Fast bulk evaluation of one B-spline / NURBS patch with derivatives up to order 2.

Closest-point projection evaluates S, S_u, S_v, S_uu, S_uv, S_vv at a million
parameters two or three times; :func:`recon_core.bspline.surface_derivatives`
(A2.3 + A3.6, checked against geomdl) spends most of its time recomputing basis
functions, ~2.4 s per million points here. Since the knots do not change, we
convert each knot-span cell once into a tensor-product polynomial in local
coordinates t, s in [0, 1] (the power-basis form, *The NURBS Book* §1.4 / §6.2
"Bezier decomposition", done here by Taylor expansion instead of knot insertion):

    N_{s-p+r,p}(u) = sum_k  N^{(k)}_{s-p+r,p}(u_s) h^k / k!  t^k,   t = (u - u_s) / h,

with the derivatives at the span start u_s from A2.3 (``basis_funs_ders``). A
surface cell then is ``S(t, s) = sum_ab C_ab t^a s^b`` and evaluation is a table
gather plus nested Horner schemes (with the derivative recurrences), ~0.3 s per
million points with all second derivatives. Rational patches are evaluated in
homogeneous coordinates (w P, w) and divided with the quotient rule of A4.4 (eq.
4.20 up to order 2). Cross-checked against ``surface_derivatives`` in the tests.

Arrays are "structure of arrays" inside: results are (n_out, 3, N) so that dot
products along the coordinate axis are contiguous row operations.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import factorial
from typing import Literal, overload

import numpy as np

from ..bspline import SurfaceArrays, basis_funs_ders, find_spans
from ..errors import ParameterError

#: order -> number of derivative rows returned: S | S_u, S_v | S_uu, S_uv, S_vv
N_OUT = {0: 1, 1: 3, 2: 6}
_CHUNK = 4096


def _span_taylor(degree: int, knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(widths (S,), M (S, p+1 powers, p+1 basis)) of every span p..n-1.

    ``M[s, k, r]`` is the t^k coefficient of the r-th non-zero basis function of
    span ``p + s``; empty spans (repeated knots) get zeros and are never selected
    by :func:`find_spans`.
    """
    p = degree
    n_ctrl = len(knots) - p - 1
    spans = np.arange(p, n_ctrl)
    starts = knots[spans]
    widths = knots[spans + 1] - starts
    ders = basis_funs_ders(p, knots, spans, starts, p)  # (S, p+1 derivative, p+1 basis)
    scale = np.array([1.0 / factorial(k) for k in range(p + 1)])
    powers = np.where(widths[:, None] > 0, widths[:, None], 0.0) ** np.arange(p + 1)
    M = ders * (powers * scale)[:, :, None]
    M[widths <= 0] = 0.0
    return widths, M


@dataclass(frozen=True, eq=False)
class PatchEvaluator:
    """A patch prepared for bulk evaluation (build with :meth:`from_surface`).

    ``shift`` (3,) is subtracted from the control points (a B-spline is affine
    invariant): evaluations are in the shifted frame, which keeps shipyard
    coordinates (1e5 mm) from eating the float64 precision of S - P.
    """

    pu: int
    pv: int
    knots_u: np.ndarray
    knots_v: np.ndarray
    inv_hu: np.ndarray  # (spans_u,) 1 / span width (0 for empty spans)
    inv_hv: np.ndarray
    n_cells_v: int
    table: np.ndarray  # (pv+1, (pu+1)*dim, n_cells): coefficient of s^b, rows (a, coord)
    dim: int  # 3, or 4 for rational (homogeneous)
    shift: np.ndarray
    domain: tuple[tuple[float, float], tuple[float, float]]
    #: (3, n_cells) bounds on the cell of max |S'|, |S''|, |S'''| (all partials of that
    #: order, global parameter units), or None for rational patches
    cell_bounds: np.ndarray | None = None

    @classmethod
    def from_surface(cls, surf: SurfaceArrays, shift: np.ndarray | None = None) -> PatchEvaluator:
        ctrl = np.asarray(surf.ctrl, dtype=float)
        if ctrl.ndim != 3 or ctrl.shape[2] != 3:
            raise ParameterError(f"surface control net must be (n_u, n_v, 3), got {ctrl.shape}")
        pu, pv = int(surf.degree_u), int(surf.degree_v)
        ku = np.asarray(surf.knots_u, dtype=float)
        kv = np.asarray(surf.knots_v, dtype=float)
        nu, nv = ctrl.shape[:2]
        if pu < 1 or pv < 1 or len(ku) != nu + pu + 1 or len(kv) != nv + pv + 1:
            raise ParameterError(
                f"inconsistent surface: degrees ({pu}, {pv}), control net {nu}x{nv}, "
                f"knot vectors of length {len(ku)} and {len(kv)}"
            )
        if np.any(np.diff(ku) < 0) or np.any(np.diff(kv) < 0):
            raise ParameterError("knot vectors must be non-decreasing")
        if not np.all(np.isfinite(ctrl)):
            raise ParameterError("surface control points contain NaN or infinity")
        shift = np.zeros(3) if shift is None else np.asarray(shift, dtype=float)
        pts = ctrl - shift
        if surf.weights is not None:
            w = np.asarray(surf.weights, dtype=float)
            if w.shape != (nu, nv) or np.any(w <= 0):
                raise ParameterError("NURBS weights must be positive, one per control point")
            pts = np.concatenate([pts * w[..., None], w[..., None]], axis=2)
        dim = pts.shape[2]
        hu, Mu = _span_taylor(pu, ku)
        hv, Mv = _span_taylor(pv, kv)
        su = np.arange(len(hu))[:, None] + np.arange(pu + 1)  # ctrl index of (span, r)
        sv = np.arange(len(hv))[:, None] + np.arange(pv + 1)
        P = pts[su[:, None, :, None], sv[None, :, None, :]]  # (Su, Sv, pu+1, pv+1, dim)
        C = np.einsum("xar,ybq,xyrqd->xyabd", Mu, Mv, P)  # (Su, Sv, a, b, dim)
        table = C.transpose(3, 2, 4, 0, 1).reshape(pv + 1, (pu + 1) * dim, -1)
        bounds = None if dim == 4 else _derivative_bounds(C, hu, hv)
        with np.errstate(divide="ignore"):
            inv_hu = np.where(hu > 0, 1.0 / np.where(hu > 0, hu, 1.0), 0.0)
            inv_hv = np.where(hv > 0, 1.0 / np.where(hv > 0, hv, 1.0), 0.0)
        return cls(
            pu=pu,
            pv=pv,
            knots_u=ku,
            knots_v=kv,
            inv_hu=inv_hu,
            inv_hv=inv_hv,
            n_cells_v=len(hv),
            table=np.ascontiguousarray(table),
            dim=dim,
            cell_bounds=bounds,
            shift=shift,
            domain=surf.domain,
        )

    def cells(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(N,) cell index of each parameter pair (the knot span pair)."""
        su = find_spans(self.pu, self.knots_u, u)
        sv = find_spans(self.pv, self.knots_v, v)
        return (su - self.pu) * self.n_cells_v + (sv - self.pv)

    @overload
    def evaluate(
        self, u: np.ndarray, v: np.ndarray, order: int = ..., return_cells: Literal[False] = ...
    ) -> np.ndarray: ...

    @overload
    def evaluate(
        self, u: np.ndarray, v: np.ndarray, order: int, return_cells: Literal[True]
    ) -> tuple[np.ndarray, np.ndarray]: ...

    def evaluate(self, u, v, order=2, return_cells=False):
        """(N_OUT[order], 3, N) rows S, S_u, S_v, S_uu, S_uv, S_vv in the shifted frame.

        ``u`` and ``v`` (N,) must lie in the domain (the caller clamps). With
        ``return_cells`` also the (N,) cell index of every point.
        """
        if order not in N_OUT:
            raise ParameterError(f"derivative order must be 0, 1 or 2, got {order}")
        u = np.ascontiguousarray(u, dtype=float)
        v = np.ascontiguousarray(v, dtype=float)
        n = u.shape[0]
        su = find_spans(self.pu, self.knots_u, u)
        sv = find_spans(self.pv, self.knots_v, v)
        t = (u - self.knots_u[su]) * self.inv_hu[su - self.pu]
        s = (v - self.knots_v[sv]) * self.inv_hv[sv - self.pv]
        cell = (su - self.pu) * self.n_cells_v + (sv - self.pv)
        out = np.empty((N_OUT[order], self.dim, n))
        for i in range(0, n, _CHUNK):
            sl = slice(i, min(i + _CHUNK, n))
            self._poly_chunk(cell[sl], t[sl], s[sl], order, out[:, :, sl])
        # chain rule for the local coordinates: d/du = (1/h_u) d/dt
        if order >= 1:
            iu = self.inv_hu[su - self.pu]
            iv = self.inv_hv[sv - self.pv]
            out[1] *= iu
            out[2] *= iv
            if order == 2:
                out[3] *= iu * iu
                out[4] *= iu * iv
                out[5] *= iv * iv
        if self.dim == 4:
            out = _rational(out, order)
        return (out, cell) if return_cells else out

    def _poly_chunk(
        self, cell: np.ndarray, t: np.ndarray, s: np.ndarray, order: int, out: np.ndarray
    ) -> None:
        """Nested Horner in s then t, with the derivative recurrences (A1.1 extended)."""
        pu, pv, d = self.pu, self.pv, self.dim
        # a[k] = (1/k!) d^k/ds^k of sum_b C[:, b] s^b, shape ((pu+1)*d, n)
        a = _horner(
            [lambda b=b: np.take(self.table[b], cell, axis=1) for b in range(pv + 1)],
            s,
            min(order, pv),
        )
        rows = {0: (0, 1, 3), 1: (2, 4), 2: (5,)}  # s-derivative -> out rows by t-order
        for k_s in range(order + 1):
            targets = rows[k_s][: order - k_s + 1]
            if k_s >= len(a):  # identically zero (degree in v too low)
                for row in targets:
                    out[row] = 0.0
                continue
            A = a[k_s].reshape(pu + 1, d, -1)
            r = _horner([A[ai] for ai in range(pu + 1)], t, min(order - k_s, pu))
            for k_t, row in enumerate(targets):
                if k_t >= len(r):
                    out[row] = 0.0
                else:
                    fac = factorial(k_t) * factorial(k_s)
                    if fac == 1:
                        out[row] = r[k_t]
                    else:
                        np.multiply(r[k_t], float(fac), out=out[row])


def _derivative_bounds(C: np.ndarray, hu: np.ndarray, hv: np.ndarray) -> np.ndarray:
    """(3, cells): per cell, bounds of max_{i+j=k} |d^k S / du^i dv^j| for k = 1, 2, 3.

    On the cell, t, s in [0, 1], so |sum_ab c_ab d^i/dt^i d^j/ds^j t^a s^b| is at most
    sum_ab a!/(a-i)! b!/(b-j)! |c_ab|; the chain rule adds (1/h_u)^i (1/h_v)^j.
    """
    n_u, n_v, A, B, _ = C.shape
    norm = np.linalg.norm(C, axis=4)  # (Su, Sv, a, b)
    iu = np.where(hu > 0, 1.0 / np.where(hu > 0, hu, 1.0), 0.0)
    iv = np.where(hv > 0, 1.0 / np.where(hv > 0, hv, 1.0), 0.0)

    def falling(n: int, k: int) -> np.ndarray:
        return np.array([factorial(a) / factorial(a - k) if a >= k else 0.0 for a in range(n)])

    out = np.zeros((3, n_u * n_v))
    for k in (1, 2, 3):
        for i in range(k + 1):
            j = k - i
            w = falling(A, i)[:, None] * falling(B, j)[None, :]
            b = np.einsum("xyab,ab->xy", norm, w) * (iu[:, None] ** i) * (iv[None, :] ** j)
            out[k - 1] = np.maximum(out[k - 1], b.reshape(-1))
    return out


def _horner(coeffs: list, x: np.ndarray, n_ders: int) -> list[np.ndarray]:
    """p(x) = sum_b c_b x^b and its scaled derivatives p^(k)(x) / k!, k <= n_ders.

    Horner's scheme with the derivative recurrences r_k <- r_k x + r_(k-1); each
    coefficient is an (..., n) array or a callable returning it (gathered on demand). The
    derivative accumulators start when they become non-zero (no multiplications by 0).
    """

    def get(c):
        return c() if callable(c) else c

    p = len(coeffs) - 1
    r = [np.array(get(coeffs[p]), copy=True)]
    for step, b in enumerate(range(p - 1, -1, -1), start=1):
        for k in range(min(n_ders, step), 0, -1):
            if k == step:
                r.append(r[k - 1].copy())
            else:
                r[k] *= x
                r[k] += r[k - 1]
        r[0] *= x
        r[0] += get(coeffs[b])
    return r


def _rational(h: np.ndarray, order: int) -> np.ndarray:
    """Quotient rule (A4.4, eq. 4.20) on homogeneous rows (n_out, 4, N) -> (n_out, 3, N)."""
    w = h[:, 3]
    out = np.empty((h.shape[0], 3, h.shape[2]))
    inv_w = 1.0 / w[0]
    out[0] = h[0, :3] * inv_w
    if order >= 1:
        out[1] = (h[1, :3] - w[1] * out[0]) * inv_w
        out[2] = (h[2, :3] - w[2] * out[0]) * inv_w
    if order == 2:
        out[3] = (h[3, :3] - 2.0 * w[1] * out[1] - w[3] * out[0]) * inv_w
        out[4] = (h[4, :3] - w[1] * out[2] - w[2] * out[1] - w[4] * out[0]) * inv_w
        out[5] = (h[5, :3] - 2.0 * w[2] * out[2] - w[5] * out[0]) * inv_w
    return out
