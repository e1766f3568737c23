"""Normal equations, smoothing energy, solve, bulk evaluation and projection."""

import numpy as np
import pytest
import scipy.sparse as sp
from geomdl import BSpline

from recon_core.bspline import SurfaceArrays, surface_derivatives, surface_from_geomdl
from recon_core.errors import FittingError
from recon_core.fitting.design import (
    assemble_normal_equations,
    gram_matrix,
    solve_spd,
    surface_design_matrix,
    thin_plate_matrix,
)
from recon_core.fitting.evaluate import PatchPolynomials, surface_eval
from recon_core.fitting.knots import periodic_knots
from recon_core.fitting.project import project_to_surface


def _knots(n_ctrl, p, rng):
    return np.concatenate([np.zeros(p + 1), np.sort(rng.uniform(0, 1, n_ctrl - p - 1)), np.ones(p + 1)])


def _rel(a, b):
    return float(abs(a - b).max() / abs(b).max())


@pytest.mark.parametrize("pu,pv,nu,nv", [(3, 3, 12, 9), (2, 3, 7, 11), (1, 2, 5, 4)])
def test_direct_normal_equations_equal_scipy(pu, pv, nu, nv):
    rng = np.random.default_rng(10 + pu)
    ku, kv = _knots(nu, pu, rng), _knots(nv, pv, rng)
    N = 20000
    u, v = rng.uniform(0, 1, N), rng.uniform(0, 1, N)
    u[:3] = [0.0, 1.0, ku[pu + 1]]  # domain ends and a knot
    Z = rng.normal(size=(N, 3)) * 100
    A = surface_design_matrix(pu, pv, ku, kv, u, v)
    assert A.nnz == N * (pu + 1) * (pv + 1)
    ne = assemble_normal_equations(pu, pv, ku, kv, u, v, Z)
    assert _rel(ne.matrix.toarray(), (A.T @ A).toarray()) < 1e-10
    assert _rel(ne.rhs, A.T @ Z) < 1e-10
    np.testing.assert_allclose(ne.zz, (Z * Z).sum(axis=0), rtol=1e-12)
    w = rng.uniform(0.5, 2.0, N)
    new = assemble_normal_equations(pu, pv, ku, kv, u, v, Z, weights=w)
    W = sp.diags(w)
    assert _rel(new.matrix.toarray(), (A.T @ W @ A).toarray()) < 1e-10
    assert _rel(new.rhs, A.T @ (w[:, None] * Z)) < 1e-10


def test_direct_normal_equations_periodic_equal_scipy():
    rng = np.random.default_rng(11)
    m, p = 10, 3
    breaks = np.concatenate([[0], np.sort(rng.uniform(0.02, 0.98, m - 1)), [1]])
    ku, kv = periodic_knots(breaks, p), _knots(8, 3, rng)
    u, v = rng.uniform(0, 1, 15000), rng.uniform(0, 1, 15000)
    Z = rng.normal(size=(15000, 3))
    A = surface_design_matrix(p, 3, ku, kv, u, v, n_wrap_u=m)
    ne = assemble_normal_equations(p, 3, ku, kv, u, v, Z, n_wrap_u=m)
    assert A.shape == (15000, m * 8)
    assert _rel(ne.matrix.toarray(), (A.T @ A).toarray()) < 1e-10


def test_gram_matrix_is_exact():
    # ∫ N_i N_j over [0,1] for the Bernstein cubic (knots 0000 1111): B_i B_j integrals
    G0 = gram_matrix(3, np.array([0, 0, 0, 0, 1, 1, 1, 1.0]), 0)
    from math import comb

    ref = np.array([[comb(3, i) * comb(3, j) / (comb(6, i + j) * 7) for j in range(4)] for i in range(4)])
    np.testing.assert_allclose(G0, ref, atol=1e-15)
    # the basis is a partition of unity: sum of all entries = ∫ 1 = 1
    rng = np.random.default_rng(12)
    k = _knots(9, 3, rng)
    assert abs(gram_matrix(3, k, 0).sum() - 1.0) < 1e-13
    assert abs(gram_matrix(3, k, 1).sum()) < 1e-9  # ∫ (Σ N_i)' ^2 = 0


def test_thin_plate_energy_matches_quadrature():
    rng = np.random.default_rng(13)
    ku, kv = _knots(7, 3, rng), _knots(6, 3, rng)
    ctrl = rng.normal(size=(7, 6, 3)) * 10
    Lu, Lv = 400.0, 90.0
    E = thin_plate_matrix(3, 3, ku, kv, (Lu, Lv))
    energy = sum(ctrl[:, :, d].ravel() @ (E @ ctrl[:, :, d].ravel()) for d in range(3))
    # brute force: 3-point Gauss-Legendre on 100 uniform panels per direction (not aligned
    # with the knots) of S_xx^2 + 2 S_xy^2 + S_yy^2 with x = Lu u, y = Lv v
    n = 100
    xg, wg = np.polynomial.legendre.leggauss(3)
    g = (np.arange(n)[:, None] / n + (xg[None, :] + 1) / (2 * n)).ravel()
    w = np.tile(wg / (2 * n), n)
    uu, vv = [a.ravel() for a in np.meshgrid(g, g, indexing="ij")]
    D = surface_derivatives(SurfaceArrays(3, 3, ku, kv, ctrl), uu, vv, 2)
    f = ((D[:, 2, 0] / Lu**2) ** 2 + 2 * (D[:, 1, 1] / (Lu * Lv)) ** 2 + (D[:, 0, 2] / Lv**2) ** 2).sum(1)
    brute = (f * np.outer(w, w).ravel()).sum() * Lu * Lv
    assert abs(energy - brute) / brute < 2e-4  # measured 4e-5 (panels straddle the knots)


def test_solve_spd_banded_and_sparse_agree_and_refuse_singular():
    rng = np.random.default_rng(14)
    n = 200
    B = sp.random(n, n, density=0.02, random_state=3) + sp.eye(n)
    M = (B.T @ B).tocsr()  # SPD, wide band -> sparse LU path
    x = rng.normal(size=(n, 2))
    np.testing.assert_allclose(solve_spd(M, M @ x), x, rtol=1e-8, atol=1e-8)
    T = sp.diags([np.full(n - 1, -1.0), np.full(n, 2.5), np.full(n - 1, -1.0)], [-1, 0, 1]).tocsr()
    np.testing.assert_allclose(solve_spd(T, T @ x), x, atol=1e-10)  # banded path
    S = T.tolil()
    S[5, :] = 0.0
    S[:, 5] = 0.0
    with pytest.raises(FittingError):
        solve_spd(S.tocsr(), T @ x)


def _geomdl_surface(rng, pu=3, pv=3, nu=9, nv=7):
    s = BSpline.Surface()
    s.degree_u, s.degree_v = pu, pv
    s.set_ctrlpts((rng.normal(size=(nu * nv, 3)) * 10).tolist(), nu, nv)
    s.knotvector_u = _knots(nu, pu, rng).tolist()
    s.knotvector_v = _knots(nv, pv, rng).tolist()
    return s


@pytest.mark.parametrize("pu,pv", [(3, 3), (2, 4), (1, 3)])
def test_patch_polynomials_match_geomdl(pu, pv):
    rng = np.random.default_rng(15 + pu)
    gs = _geomdl_surface(rng, pu, pv)
    arr = surface_from_geomdl(gs)
    uv = rng.uniform(0, 1, size=(60, 2))
    uv[0], uv[1] = (0.0, 0.0), (1.0, 1.0)
    ours = PatchPolynomials.from_surface(arr).evaluate(uv[:, 0], uv[:, 1], 1)
    for k, (u, v) in enumerate(uv):
        ref = np.asarray(gs.derivatives(u, v, order=1))
        np.testing.assert_allclose(ours[k, 0], ref[0][0], rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(ours[k, 1], ref[1][0], rtol=1e-9, atol=1e-8)
        np.testing.assert_allclose(ours[k, 2], ref[0][1], rtol=1e-9, atol=1e-8)


def test_patch_polynomials_of_a_rational_surface_match_the_nurbs_evaluation():
    """Weights are divided out with the quotient rule: points and first derivatives as
    NURBS Book A4.4 (recon_core.bspline.surface_derivatives)."""
    rng = np.random.default_rng(21)
    arr = surface_from_geomdl(_geomdl_surface(rng, 3, 2))
    w = rng.uniform(0.5, 2.0, size=arr.ctrl.shape[:2])
    nurbs = SurfaceArrays(arr.degree_u, arr.degree_v, arr.knots_u, arr.knots_v, arr.ctrl, w)
    u, v = rng.uniform(0, 1, 200), rng.uniform(0, 1, 200)
    ours = PatchPolynomials.from_surface(nurbs).evaluate(u, v, 1)
    ref = surface_derivatives(nurbs, u, v, 1)
    np.testing.assert_allclose(ours[:, 0], ref[:, 0, 0], rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(ours[:, 1], ref[:, 1, 0], rtol=1e-9, atol=1e-8)
    np.testing.assert_allclose(ours[:, 2], ref[:, 0, 1], rtol=1e-9, atol=1e-8)


def test_projection_recovers_foot_points():
    rng = np.random.default_rng(16)
    ku = kv = np.array([0, 0, 0, 0, 0.5, 1, 1, 1, 1.0])
    g = np.linspace(0, 1, 5)
    X, Y = np.meshgrid(g * 100, g * 80, indexing="ij")
    ctrl = np.dstack([X, Y, 10 * np.sin(X / 30) * np.cos(Y / 25)])
    surf = SurfaceArrays(3, 3, ku, kv, ctrl)
    u0, v0 = rng.uniform(0.05, 0.95, 3000), rng.uniform(0.05, 0.95, 3000)
    D = surface_eval(surf, u0, v0, 1)
    n = np.cross(D[:, 1], D[:, 2])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    h = rng.uniform(-0.5, 0.5, 3000)
    pts = D[:, 0] + h[:, None] * n  # known foot points and distances
    u, v, d = project_to_surface(surf, pts, n_iter=6)  # seeded from a tessellation
    np.testing.assert_allclose(u, u0, atol=1e-7)
    np.testing.assert_allclose(v, v0, atol=1e-7)
    np.testing.assert_allclose(d, np.abs(h), atol=1e-7)
