"""Design matrices, normal equations, smoothing energies and the SPD solve.

Least squares (NURBS Book §9.4.1, eq. 9.63-9.67; §9.4.2 for surfaces): with the
collocation (design) matrix ``A[k, i] = N_i(u_k)`` (surfaces: ``N_i(u_k) N_j(v_k)``,
column ``i * n_v + j``, geomdl's order), the control points solve
``(AᵀA + λE) P = AᵀZ``.

Direct assembly (:func:`assemble_normal_equations`): a row of a tensor-product ``A``
has ``(p+1)(q+1)`` non-zeros (16 for bicubic) whose column indices depend only on
the knot cell ``(span_u, span_v)`` of the point. Points are grouped by cell (one
radix sort of 16-bit cell keys); per cell, ``B_cᵀ[B_c | Z_c]`` is one dense
(16 × n_c)(n_c × 19) product, and the cell blocks are scattered into the
(n_u n_v)² matrix. The work is the same 256 multiply-adds per point as ``A.T @ A``,
but as a few hundred BLAS calls instead of a sparse-sparse product
(bench/bench_fitting.py, 1 M points, 30 × 30: ~10x faster, same solution to 1e-9 mm).

Periodic ``u`` (a closed hub): the extended basis ``m + p`` functions act on control
rows ``i mod m``; the column indices wrap, the assembly is otherwise the same.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..bspline import basis_funs_fast, find_spans
from ..errors import FittingError


def n_basis(degree: int, knots: np.ndarray) -> int:
    return len(knots) - degree - 1


def _local_columns(spans: np.ndarray, degree: int, n_wrap: int | None) -> np.ndarray:
    cols = (spans - degree)[:, None] + np.arange(degree + 1)[None, :]
    return cols % n_wrap if n_wrap else cols


def curve_design_matrix(
    degree: int, knots: np.ndarray, u: np.ndarray, n_wrap: int | None = None
) -> sp.csr_matrix:
    """(N, n) sparse ``A[k, i] = N_i(u_k)``; ``n_wrap = m`` folds a periodic basis mod m."""
    spans = find_spans(degree, knots, u)
    vals = basis_funs_fast(degree, knots, spans, u)[:, 0]
    cols = _local_columns(spans, degree, n_wrap)
    n = n_wrap or n_basis(degree, knots)
    N = u.shape[0]
    A = sp.csr_matrix(
        (vals.ravel(), cols.ravel(), np.arange(0, (degree + 1) * N + 1, degree + 1)), shape=(N, n)
    )
    if n_wrap:
        A.sum_duplicates()
    return A


def surface_design_matrix(
    degree_u: int, degree_v: int, knots_u: np.ndarray, knots_v: np.ndarray,
    u: np.ndarray, v: np.ndarray, n_wrap_u: int | None = None,
) -> sp.csr_matrix:
    """(N, n_u n_v) sparse ``A[k, i n_v + j] = N_i(u_k) N_j(v_k)`` (the plain route)."""
    su = find_spans(degree_u, knots_u, u)
    sv = find_spans(degree_v, knots_v, v)
    Nu = basis_funs_fast(degree_u, knots_u, su, u)[:, 0]
    Nv = basis_funs_fast(degree_v, knots_v, sv, v)[:, 0]
    nu = n_wrap_u or n_basis(degree_u, knots_u)
    nv = n_basis(degree_v, knots_v)
    iu = _local_columns(su, degree_u, n_wrap_u)
    iv = _local_columns(sv, degree_v, None)
    cols = (iu[:, :, None] * nv + iv[:, None, :]).reshape(u.shape[0], -1)
    vals = (Nu[:, :, None] * Nv[:, None, :]).reshape(u.shape[0], -1)
    k = cols.shape[1]
    A = sp.csr_matrix(
        (vals.ravel(), cols.ravel(), np.arange(0, k * u.shape[0] + 1, k)), shape=(u.shape[0], nu * nv)
    )
    if n_wrap_u:
        A.sum_duplicates()
    return A


@dataclass(frozen=True, eq=False)
class NormalEquations:
    """``matrix`` = AᵀA (n, n) csr, ``rhs`` = AᵀZ (n, d), ``zz`` = ZᵀZ diagonal (d,)."""

    matrix: sp.csr_matrix
    rhs: np.ndarray
    zz: np.ndarray
    n_points: int


def assemble_normal_equations(
    degree_u: int, degree_v: int, knots_u: np.ndarray, knots_v: np.ndarray,
    u: np.ndarray, v: np.ndarray, z: np.ndarray, n_wrap_u: int | None = None,
    weights: np.ndarray | None = None,
) -> NormalEquations:
    """AᵀA and AᵀZ of a tensor-product fit, assembled cell by cell (module docstring).

    ``z`` (N, d) data; ``weights`` (N,) optional per-point weights (AᵀWA, AᵀWZ).
    """
    z = np.asarray(z, dtype=float)
    pu, pv = int(degree_u), int(degree_v)
    su = find_spans(pu, knots_u, u)
    sv = find_spans(pv, knots_v, v)
    nsu = n_basis(pu, knots_u) - pu  # spans (cells) in u, in v
    nsv = n_basis(pv, knots_v) - pv
    cell = (su - pu) * nsv + (sv - pv)
    # a stable sort of 16-bit keys is numpy's radix sort: ~6x faster than on int64
    key = cell.astype(np.uint16) if nsu * nsv <= np.iinfo(np.uint16).max else cell
    order = np.argsort(key, kind="stable")
    counts = np.bincount(cell, minlength=nsu * nsv)
    cu_s, cv_s = np.divmod(np.repeat(np.arange(nsu * nsv), counts), nsv)  # sorted cells
    Nu = basis_funs_fast(pu, knots_u, cu_s + pu, u[order])[:, 0]
    Nv = basis_funs_fast(pv, knots_v, cv_s + pv, v[order])[:, 0]
    kk = (pu + 1) * (pv + 1)
    dz = z.shape[1]
    # one buffer [B | Z] (N, kk + d) in cell order, so each cell is one (kk × n_c)(n_c × (kk + d)) product
    BZ = np.empty((u.shape[0], kk + dz))
    np.multiply(Nu[:, :, None], Nv[:, None, :], out=BZ[:, :kk].reshape(-1, pu + 1, pv + 1))
    BZ[:, kk:] = z[order]
    Z = BZ[:, kk:]
    if weights is not None:
        w = np.asarray(weights, dtype=float)[order]
        BW = BZ[:, :kk] * w[:, None]
        zz = np.einsum("nd,nd,n->d", Z, Z, w)
    else:
        BW = BZ[:, :kk]
        zz = np.einsum("nd,nd->d", Z, Z)
    starts = np.concatenate([[0], np.cumsum(counts)])
    occupied = np.flatnonzero(counts)
    GR = np.empty((occupied.size, kk, kk + dz))
    for t, c in enumerate(occupied):
        a, b = starts[c], starts[c + 1]
        GR[t] = BW[a:b].T @ BZ[a:b]
    G, R = GR[:, :, :kk], GR[:, :, kk:]
    # global indices of each occupied cell's kk basis functions
    nu = n_wrap_u or n_basis(pu, knots_u)
    nv = n_basis(pv, knots_v)
    cu, cv = np.divmod(occupied, nsv)
    iu = cu[:, None] + np.arange(pu + 1)[None, :]
    if n_wrap_u:
        iu = iu % n_wrap_u
    iv = cv[:, None] + np.arange(pv + 1)[None, :]
    idx = (iu[:, :, None] * nv + iv[:, None, :]).reshape(-1, kk)
    rows = np.repeat(idx, kk, axis=1).ravel()
    cols = np.tile(idx, (1, kk)).ravel()
    n = nu * nv
    M = sp.coo_matrix((G.ravel(), (rows, cols)), shape=(n, n)).tocsr()
    rhs = np.zeros((n, dz))
    np.add.at(rhs, idx.ravel(), R.reshape(-1, dz))
    return NormalEquations(matrix=M, rhs=rhs, zz=zz, n_points=int(u.shape[0]))


# ------------------------------------------------------------------ smoothing energy


def gram_matrix(degree: int, knots: np.ndarray, order: int, n_wrap: int | None = None) -> np.ndarray:
    """(n, n) dense ``G[i, j] = ∫ N_i^(order) N_j^(order) du`` over the domain.

    Gauss-Legendre with ``p + 1`` nodes per non-empty span (exact: the integrand is a
    polynomial of degree ``2(p - order) <= 2p + 1`` on each span). ``n_wrap`` folds a
    periodic basis (integrated over one period) onto ``m`` control points.
    """
    p = int(degree)
    knots = np.asarray(knots, dtype=float)
    lo, hi = knots[p], knots[-p - 1]
    brk = np.unique(knots[(knots >= lo) & (knots <= hi)])
    xg, wg = np.polynomial.legendre.leggauss(p + 1)
    a, b = brk[:-1, None], brk[1:, None]
    x = (0.5 * (b - a) * xg[None, :] + 0.5 * (a + b)).ravel()
    w = (0.5 * (b - a) * wg[None, :]).ravel()
    spans = find_spans(p, knots, x)
    ders = basis_funs_fast(p, knots, spans, x, order)[:, order]  # (Q, p+1)
    n_ext = n_basis(p, knots)
    cols = (spans - p)[:, None] + np.arange(p + 1)[None, :]
    G = np.zeros((n_ext, n_ext))
    vals = (w[:, None, None] * ders[:, :, None] * ders[:, None, :]).ravel()
    np.add.at(G, (np.repeat(cols, p + 1, axis=1).ravel(), np.tile(cols, (1, p + 1)).ravel()), vals)
    if n_wrap:
        F = np.zeros((n_ext, n_wrap))
        F[np.arange(n_ext), np.arange(n_ext) % n_wrap] = 1.0
        G = F.T @ G @ F
    return G


def thin_plate_matrix(
    degree_u: int, degree_v: int, knots_u: np.ndarray, knots_v: np.ndarray,
    lengths_mm: tuple[float, float] = (1.0, 1.0), n_wrap_u: int | None = None,
) -> sp.csr_matrix:
    """Thin-plate energy ``∫∫ S_xx² + 2 S_xy² + S_yy² dx dy`` as a quadratic form on the net.

    With ``x = L_u u``, ``y = L_v v`` (``lengths_mm``: the patch's extents) the energy
    in physical units is ``L_u L_v [G2u⊗G0v / L_u⁴ + 2 G1u⊗G1v / (L_u² L_v²) +
    G0u⊗G2v / L_v⁴]`` with the 1-D Gram matrices ``Gk`` of :func:`gram_matrix`
    (Kronecker products in the ``i n_v + j`` ordering), so a long thin patch is not
    stiffened along its long side by the parameter scaling. Exact (no sampling).
    """
    Lu, Lv = float(lengths_mm[0]), float(lengths_mm[1])
    gu = [sp.csr_matrix(gram_matrix(degree_u, knots_u, k, n_wrap_u)) for k in range(3)]
    gv = [sp.csr_matrix(gram_matrix(degree_v, knots_v, k)) for k in range(3)]
    E = (
        sp.kron(gu[2], gv[0]) / Lu**4
        + 2.0 * sp.kron(gu[1], gv[1]) / (Lu**2 * Lv**2)
        + sp.kron(gu[0], gv[2]) / Lv**4
    ) * (Lu * Lv)
    return E.tocsr()


def second_difference_matrix(degree: int, knots: np.ndarray, length_mm: float = 1.0,
                             n_wrap: int | None = None) -> np.ndarray:
    """Curve bending energy ``∫ C_ss² ds`` with ``s = L u``: ``G2 / L³`` (dense (n, n))."""
    return gram_matrix(degree, knots, 2, n_wrap) / float(length_mm) ** 3


def relative_weight(data: sp.spmatrix | np.ndarray, energy: sp.spmatrix | np.ndarray, smoothing: float) -> float:
    """λ = smoothing × trace(AᵀA) / trace(E): the smoothing relative to the data term.

    ``smoothing`` is dimensionless: the ratio of the mean diagonal of λE to the mean
    diagonal of AᵀA. As knots are inserted trace(E) grows faster than trace(AᵀA), so
    the same ``smoothing`` means a weaker absolute λ on a finer net: it regularises
    empty cells and damps wiggles of the size of a knot span, and fades with refinement.
    """
    td = float(data.diagonal().sum())
    te = float(energy.diagonal().sum())
    if smoothing <= 0.0 or te <= 0.0:
        return 0.0
    return smoothing * td / te


# -------------------------------------------------------------------------- solve


def solve_spd(matrix: sp.spmatrix | np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve the SPD system ``M x = rhs`` (rhs (n,) or (n, d)).

    Banded Cholesky (``scipy.linalg.solveh_banded``) when the bandwidth is small
    (tensor-product nets in ``i n_v + j`` order have bandwidth ``p n_v + q``); sparse
    LU (``spsolve``) otherwise, e.g. the wrapped corners of a periodic net. A matrix
    that is not positive definite (too few points in too many spans, no smoothing)
    raises :class:`FittingError`.
    """
    M = sp.csr_matrix(matrix)
    n = M.shape[0]
    coo = M.tocoo()
    bw = int(np.max(np.abs(coo.row - coo.col))) if coo.nnz else 0
    with np.errstate(all="ignore"):
        if (bw + 1) * n <= max(4 * coo.nnz, 10 * n):
            low = coo.row >= coo.col
            ab = np.zeros((bw + 1, n))
            ab[(coo.row - coo.col)[low], coo.col[low]] = coo.data[low]
            try:
                return sla.solveh_banded(ab, rhs, lower=True, check_finite=False)
            except sla.LinAlgError as err:
                raise FittingError(
                    "normal equations are singular (spans without data; add smoothing or "
                    f"fewer control points): {err}"
                ) from err
        with warnings.catch_warnings():
            warnings.simplefilter("error", spla.MatrixRankWarning)
            try:
                x = spla.spsolve(M.tocsc(), rhs)
            except (spla.MatrixRankWarning, RuntimeError) as err:
                raise FittingError(
                    f"normal equations are singular (spans without data; add smoothing): {err}"
                ) from err
    x = np.asarray(x).reshape(rhs.shape)
    if not np.all(np.isfinite(x)):
        raise FittingError("normal equations are singular (spans without data; add smoothing)")
    return x
