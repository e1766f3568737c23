"""Our vectorised B-spline evaluation against geomdl's own (The NURBS Book A2.3, A3.6, A4.4)."""

import numpy as np
import pytest
from geomdl import BSpline, NURBS

from recon_core.bspline import (
    CurveArrays,
    curve_from_geomdl,
    curve_to_geomdl,
    find_spans,
    surface_from_geomdl,
    surface_to_geomdl,
)


def _knots(n_ctrl: int, p: int, rng) -> list[float]:
    inner = np.sort(rng.uniform(0, 1, n_ctrl - p - 1))
    return [0.0] * (p + 1) + inner.tolist() + [1.0] * (p + 1)


def _geomdl_surface(rational: bool, rng, pu=3, pv=2, nu=7, nv=6):
    s = NURBS.Surface() if rational else BSpline.Surface()
    s.degree_u, s.degree_v = pu, pv
    pts = rng.normal(size=(nu * nv, 3)) * 10
    s.set_ctrlpts(pts.tolist(), nu, nv)
    if rational:
        s.weights = rng.uniform(0.5, 2.0, nu * nv).tolist()
    s.knotvector_u = _knots(nu, pu, rng)
    s.knotvector_v = _knots(nv, pv, rng)
    return s


@pytest.mark.parametrize("rational", [False, True])
def test_surface_points_and_derivatives_match_geomdl(rational):
    rng = np.random.default_rng(1)
    gs = _geomdl_surface(rational, rng)
    arr = surface_from_geomdl(gs)
    uv = rng.uniform(0, 1, size=(50, 2))
    uv[0] = (0.0, 0.0)
    uv[1] = (1.0, 1.0)
    ours = arr.derivatives(uv[:, 0], uv[:, 1], n_ders=2)
    for k, (u, v) in enumerate(uv):
        ref = np.asarray(gs.derivatives(u, v, order=2))
        for a in range(3):
            for b in range(3 - a):
                np.testing.assert_allclose(ours[k, a, b], ref[a][b], rtol=1e-9, atol=1e-8)


def test_surface_roundtrip_through_geomdl():
    rng = np.random.default_rng(2)
    arr = surface_from_geomdl(_geomdl_surface(False, rng))
    back = surface_from_geomdl(surface_to_geomdl(arr))
    np.testing.assert_array_equal(back.ctrl, arr.ctrl)
    np.testing.assert_array_equal(back.knots_u, arr.knots_u)


@pytest.mark.parametrize("rational", [False, True])
def test_curve_matches_geomdl(rational):
    rng = np.random.default_rng(3)
    c = NURBS.Curve() if rational else BSpline.Curve()
    c.degree = 3
    c.ctrlpts = (rng.normal(size=(9, 3)) * 5).tolist()
    if rational:
        c.weights = rng.uniform(0.5, 2, 9).tolist()
    c.knotvector = _knots(9, 3, rng)
    arr = curve_from_geomdl(c)
    u = np.linspace(0, 1, 41)
    ours = arr.evaluate(u, n_ders=2)
    for k, uk in enumerate(u):
        ref = np.asarray(c.derivatives(uk, order=2))
        np.testing.assert_allclose(ours[:, k], ref, rtol=1e-9, atol=1e-8)
    again = curve_from_geomdl(curve_to_geomdl(arr))
    np.testing.assert_array_equal(again.ctrl, arr.ctrl)


def test_find_spans_clamps_last_knot():
    knots = np.array([0, 0, 0, 0, 0.5, 1, 1, 1, 1], float)
    spans = find_spans(3, knots, np.array([0.0, 0.25, 0.5, 0.99, 1.0]))
    np.testing.assert_array_equal(spans, [3, 3, 4, 4, 4])


def test_partition_of_unity():
    rng = np.random.default_rng(4)
    knots = np.array(_knots(12, 3, rng))
    c = CurveArrays(3, knots, np.ones((12, 1)))
    np.testing.assert_allclose(c.evaluate(rng.uniform(0, 1, 100))[0], 1.0, rtol=1e-12)


def test_rational_surface_roundtrip_through_geomdl_evaluates_the_same():
    rng = np.random.default_rng(5)
    arr = surface_from_geomdl(_geomdl_surface(True, rng))
    g = surface_to_geomdl(arr)
    back = surface_from_geomdl(g)
    np.testing.assert_allclose(back.ctrl, arr.ctrl, rtol=1e-12)
    np.testing.assert_allclose(back.weights, arr.weights, rtol=1e-12)
    uv = rng.uniform(0, 1, (20, 2))
    ref = np.array([g.evaluate_single(tuple(t)) for t in uv])
    np.testing.assert_allclose(arr.evaluate(uv[:, 0], uv[:, 1]), ref, rtol=1e-10, atol=1e-10)
