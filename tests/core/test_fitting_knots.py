"""Parameters, knot vectors and knot insertion against The NURBS Book and geomdl."""

import math

import numpy as np
import pytest
from geomdl import BSpline, operations

from recon_core.bspline import CurveArrays, basis_funs_ders, basis_funs_fast, find_spans
from recon_core.errors import FittingError, ParameterError
from recon_core.fitting import centripetal_params, chord_params
from recon_core.fitting.evaluate import curve_eval
from recon_core.fitting.knots import (
    approximation_knots,
    averaging_knots,
    clamp_periodic,
    common_approximation_knots,
    insert_knot,
    periodic_breaks,
    periodic_knots,
)

# NURBS Book Example 9.1: Q0..Q4, chords 5, 4, 5, 3
Q_EX91 = np.array([[0, 0], [3, 4], [-1, 4], [-4, 0], [-4, -3]], float)


def test_chord_params_match_nurbs_book_example_9_1():
    np.testing.assert_allclose(chord_params(Q_EX91), [0, 5 / 17, 9 / 17, 14 / 17, 1], rtol=0, atol=1e-15)


def test_centripetal_params_eq_9_6_hand_computed():
    # d = sqrt5 + sqrt4 + sqrt5 + sqrt3; u_k = u_{k-1} + sqrt|Q_k - Q_{k-1}| / d
    r5, r3 = math.sqrt(5), math.sqrt(3)
    d = 2 * r5 + 2 + r3
    expected = [0, r5 / d, (r5 + 2) / d, (2 * r5 + 2) / d, 1]
    np.testing.assert_allclose(centripetal_params(Q_EX91), expected, rtol=0, atol=1e-15)
    # by hand: d = 8.2041868; 2.2360680 / d, 4.2360680 / d, 6.4721360 / d
    np.testing.assert_allclose(centripetal_params(Q_EX91), [0, 0.272552, 0.516330, 0.788882, 1], atol=1e-6)


def test_centripetal_params_closed_include_closing_chord():
    sq = np.array([[0, 0], [4, 0], [4, 1], [0, 1]], float)  # chords 4, 1, 4, closing 1
    d = 2 + 1 + 2 + 1
    np.testing.assert_allclose(centripetal_params(sq, closed=True), [0, 2 / d, 3 / d, 5 / d], atol=1e-15)


def test_averaging_knots_match_example_9_1():
    # U = {0, 0, 0, 0, 28/51, 1, 1, 1, 1} (eq. 9.8 with the chord parameters)
    U = averaging_knots(chord_params(Q_EX91), 3)
    np.testing.assert_allclose(U, [0, 0, 0, 0, 28 / 51, 1, 1, 1, 1], atol=1e-15)


def test_approximation_knots_eq_9_69_hand_computed():
    ub = np.array([0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.6, 0.8, 0.9, 1.0])  # m = 9
    # n + 1 = 6, p = 3: d = 10/3; j=1: i=3, a=1/3 -> 2/3*u2 + 1/3*u3; j=2: i=6, a=2/3 -> 1/3*u5 + 2/3*u6
    U = approximation_knots(ub, 3, 6)
    np.testing.assert_allclose(U, [0, 0, 0, 0, 0.4 / 3, 1.7 / 3, 1, 1, 1, 1], atol=1e-15)
    # a common vector of identical sections is that vector
    np.testing.assert_allclose(common_approximation_knots([ub, ub], 3, 6), U, atol=1e-15)


def test_knot_helpers_refuse_bad_input():
    with pytest.raises(FittingError):
        approximation_knots(np.linspace(0, 1, 5), 3, 6)  # fewer points than control points
    with pytest.raises(ParameterError):
        approximation_knots(np.array([0.0, 0.5, 0.4, 1.0]), 1, 3)  # not sorted
    with pytest.raises(ParameterError):
        chord_params(np.array([[0.0, np.nan], [1.0, 1.0]]))
    with pytest.raises(FittingError):
        chord_params(np.zeros((4, 3)))


def test_insert_knot_matches_geomdl_and_keeps_the_shape():
    rng = np.random.default_rng(4)
    ctrl = rng.normal(size=(7, 3)) * 10
    knots = [0, 0, 0, 0, 0.3, 0.55, 0.8, 1, 1, 1, 1]
    for u, r in ((0.42, 1), (0.55, 2), (0.9, 3)):
        c = BSpline.Curve()
        c.degree = 3
        c.ctrlpts = ctrl.tolist()
        c.knotvector = knots
        operations.insert_knot(c, [u], [r])
        K, P = insert_knot(3, np.array(knots, float), ctrl, u, r)
        np.testing.assert_allclose(K, c.knotvector, atol=1e-15)
        np.testing.assert_allclose(P, c.ctrlpts, atol=1e-12)
        s = np.linspace(0, 1, 101)
        before = curve_eval(CurveArrays(3, np.array(knots, float), ctrl), s)[0]
        after = curve_eval(CurveArrays(3, K, P), s)[0]
        np.testing.assert_allclose(after, before, atol=1e-10)
    with pytest.raises(ParameterError):
        insert_knot(3, np.array(knots, float), ctrl, 0.55, 3)  # multiplicity 4 > p


def test_clamp_periodic_keeps_the_closed_curve():
    rng = np.random.default_rng(5)
    p, m = 3, 9
    breaks = np.concatenate([[0], np.sort(rng.uniform(0.05, 0.95, m - 1)), [1]])
    U = periodic_knots(breaks, p)
    P = rng.normal(size=(m, 2)) * 20
    periodic = CurveArrays(p, U, P[np.arange(m + p) % m])
    Kc, Pc = clamp_periodic(p, U, P)
    assert Pc.shape == (m + p, 2) and Kc.size == m + 2 * p + 1
    np.testing.assert_allclose(Pc[0], Pc[-1], atol=1e-12)
    s = np.linspace(0, 1, 301)
    np.testing.assert_allclose(curve_eval(CurveArrays(p, Kc, Pc), s)[0], curve_eval(periodic, s)[0], atol=1e-10)
    # the periodic curve is C2 across the seam, so the clamped one is too
    d = curve_eval(CurveArrays(p, Kc, Pc), np.array([0.0, 1.0]), 2)
    np.testing.assert_allclose(d[:, 0], d[:, 1], rtol=1e-9, atol=1e-8)


def test_periodic_breaks_follow_eq_9_69_over_one_period():
    u = np.arange(12) / 12.0
    np.testing.assert_allclose(periodic_breaks(u, 4), [0, 2 / 12, 5 / 12, 8 / 12, 1], atol=1e-15)


@pytest.mark.parametrize("p", [1, 2, 3, 4, 5])
def test_basis_funs_fast_equals_a2_3(p):
    """The column-wise kernel added to recon_core.bspline equals basis_funs_ders (A2.3)."""
    rng = np.random.default_rng(p)
    knots = np.concatenate([np.zeros(p + 1), np.sort(rng.uniform(0, 1, 9)), np.ones(p + 1)])
    knots[p + 3] = knots[p + 4]  # a double interior knot
    u = np.concatenate([rng.uniform(0, 1, 500), [0.0, 1.0, knots[p + 3]]])
    spans = find_spans(p, knots, u)
    for n_ders in range(p + 2):
        fast = basis_funs_fast(p, knots, spans, u, n_ders)
        ref = basis_funs_ders(p, knots, spans, u, n_ders)
        scale = np.abs(ref).max(axis=(0, 2), keepdims=True) + 1.0
        np.testing.assert_allclose(fast / scale, ref / scale, rtol=0, atol=1e-13)
