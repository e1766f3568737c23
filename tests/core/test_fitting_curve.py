"""Section curve fits: recovery of a known B-spline, refinement to tolerance, closed sections."""

import numpy as np
import pytest

from recon_core.bspline import CurveArrays, curve_from_geomdl
from recon_core.errors import FittingError, ParameterError
from recon_core.fitting import evaluate_curve, fit_curve, fit_curves_common, project_to_curve
from recon_core.fitting.evaluate import curve_eval

TRUE = CurveArrays(
    3,
    np.array([0, 0, 0, 0, 0.2, 0.45, 0.7, 1, 1, 1, 1], float),
    np.array([[0, 0], [20, 40], [60, 50], [100, 10], [140, -20], [180, 30], [200, 60]], float),
)


def _distance_to(curve: CurveArrays, points: np.ndarray) -> np.ndarray:
    """Distances of points to a curve: dense seed + Newton (independent of the fit's u)."""
    s = np.linspace(0, 1, 4001)
    dense = curve_eval(curve, s)[0]
    k = np.argmin(((points[:, None, :] - dense[None, ::4]) ** 2).sum(-1), axis=1) * 4
    _, d = project_to_curve(curve, points, s[k], n_iter=8)
    return d


def test_known_bspline_recovered_from_noisy_samples():
    rng = np.random.default_rng(20)
    sigma = 0.1
    ut = np.sort(rng.uniform(0, 1, 800))
    ut[[0, -1]] = 0.0, 1.0
    Q = curve_eval(TRUE, ut)[0] + rng.normal(0, sigma, (800, 2))
    fit = fit_curve(Q, tol_mm=3.5 * sigma)
    assert fit.converged and fit.max_mm <= 3.5 * sigma
    # the points' residual is the noise
    assert abs(fit.rms_mm / sigma - 1.0) < 0.1
    # the fitted curve lies on the true one: noise-limited (σ sqrt(n/N) ≈ 0.012 mm)
    d = _distance_to(fit.arrays, curve_eval(TRUE, np.linspace(0, 1, 1500))[0])
    assert np.sqrt(np.mean(d**2)) < 0.03 and d.max() < 0.1
    # and the geomdl curve of the result is the same curve
    np.testing.assert_allclose(
        np.asarray(fit.curve.evaluate_list(np.linspace(0, 1, 7).tolist())),
        evaluate_curve(fit, np.linspace(0, 1, 7)), atol=1e-9,
    )
    np.testing.assert_array_equal(curve_from_geomdl(fit.curve).knots, fit.arrays.knots)


def test_known_bspline_exact_data_is_reproduced():
    """Exact samples at the true parameters and the true knots: the control points come back."""
    u = np.linspace(0, 1, 60)
    for fixed_ends in (True, False):
        fit = fit_curve(curve_eval(TRUE, u)[0], tol_mm=1e-6, knots=TRUE.knots, params=u,
                        fixed_ends=fixed_ends)
        assert fit.converged and fit.n_ctrl == 7 and fit.max_mm < 1e-9
        np.testing.assert_allclose(fit.arrays.ctrl, TRUE.ctrl, atol=1e-9)
        np.testing.assert_allclose(fit.u, u, atol=1e-9)


def _rounded_corner(radius=2.0, n_line=400):
    t = np.linspace(0, 1, n_line)
    a = np.c_[t * 100, 0 * t]
    ang = np.linspace(-np.pi / 2, 0, 60)
    c = np.c_[100 + radius * np.cos(ang), radius + radius * np.sin(ang)]
    b = np.c_[100 + radius + 0 * t, radius + t * 100]
    return np.vstack([a[:-1], c, b[1:]])


def test_knot_insertion_meets_tolerance_on_a_sharp_feature():
    Q = _rounded_corner()
    tol = 0.02
    first = fit_curve(Q, tol_mm=tol, max_iterations=1)
    assert not first.converged and first.max_mm > 50 * tol
    fit = fit_curve(Q, tol_mm=tol, max_ctrl=80)
    assert fit.converged and fit.max_mm <= tol
    assert fit.iterations > 1 and fit.n_ctrl <= 60
    # rms/max history shrinks, n_ctrl grows
    assert fit.history[-1][2] < fit.history[0][2] and fit.history[-1][0] > fit.history[0][0]
    # the residual is recomputed independently
    assert _distance_to(fit.arrays, Q).max() <= tol * 1.001
    # knots concentrate at the corner (u of the corner ~ 0.5)
    interior = fit.arrays.knots[4:-4]
    assert np.mean(np.abs(interior - 0.5) < 0.05) > 0.3


def test_max_ctrl_stops_refinement_and_says_so():
    fit = fit_curve(_rounded_corner(), tol_mm=0.001, max_ctrl=12)
    assert not fit.converged and fit.n_ctrl == 12 and fit.max_mm > 0.001


def test_fixed_ends_interpolate_and_free_ends_do_not():
    rng = np.random.default_rng(21)
    u = np.linspace(0, 1, 300)
    Q = curve_eval(TRUE, u)[0] + rng.normal(0, 0.2, (300, 2))
    fixed = fit_curve(Q, tol_mm=0.8, fixed_ends=True)
    np.testing.assert_allclose(evaluate_curve(fixed, [0.0, 1.0]), Q[[0, -1]], atol=1e-9)
    free = fit_curve(Q, tol_mm=0.8, fixed_ends=False)
    ends = evaluate_curve(free, [0.0, 1.0])
    assert np.linalg.norm(ends - Q[[0, -1]], axis=1).max() > 1e-3
    # both are fits to the noise level (σ = 0.2); a free end is only as good as the
    # least-squares end span (measured: 0.1-1 mm off the true end, like the noisy end point)
    assert abs(fixed.rms_mm / 0.2 - 1) < 0.15 and abs(free.rms_mm / 0.2 - 1) < 0.15


def test_closed_section_periodic_fit():
    th = np.linspace(0, 2 * np.pi, 500, endpoint=False)
    Q = np.c_[100 * np.cos(th) + 5 * np.cos(5 * th), 80 * np.sin(th), 10 + 0 * th]  # a waterline
    fit = fit_curve(Q, tol_mm=0.01, closed=True)
    assert fit.closed and fit.converged and fit.max_mm <= 0.01
    a = fit.arrays
    np.testing.assert_allclose(a.ctrl[0], a.ctrl[-1], atol=1e-10)
    assert a.ctrl.shape[0] == fit.n_ctrl + 3
    d = curve_eval(a, np.array([0.0, 1.0]), 2)  # C2 across the seam
    np.testing.assert_allclose(d[:, 0], d[:, 1], rtol=1e-8, atol=1e-6)
    assert _distance_to(a, Q).max() <= 0.01 * 1.001
    # the same polyline with its first point repeated at the end
    again = fit_curve(np.vstack([Q, Q[:1]]), tol_mm=0.01, closed=True)
    assert again.u.shape == (501,) and again.u[-1] == 1.0
    assert abs(again.max_mm - fit.max_mm) < 1e-6


def test_common_knots_for_several_sections():
    rng = np.random.default_rng(22)
    secs = []
    for k in range(5):
        u = np.sort(rng.uniform(0, 1, 300 + 40 * k))
        u[[0, -1]] = 0, 1
        c = CurveArrays(3, TRUE.knots, TRUE.ctrl * (1 + 0.1 * k))
        secs.append(np.c_[curve_eval(c, u)[0], np.full(u.size, 50.0 * k)])
    fits = fit_curves_common(secs, tol_mm=0.05)
    assert all(f.converged and f.max_mm <= 0.05 for f in fits)
    for f in fits[1:]:
        np.testing.assert_array_equal(f.arrays.knots, fits[0].arrays.knots)


def test_bad_input_is_refused():
    with pytest.raises(ParameterError):
        fit_curve(np.zeros((10, 4)))
    with pytest.raises(ParameterError):
        fit_curve(np.array([[0, 0], [1, np.inf], [2, 0], [3, 1]], float))
    with pytest.raises(FittingError):
        fit_curve(np.array([[0, 0], [1, 1]], float), degree=3)
    with pytest.raises(ParameterError):
        fit_curve(TRUE.ctrl, tol_mm=0.0)
    with pytest.raises(ParameterError):
        fit_curve(TRUE.ctrl, knots=np.array([0, 0, 0.5, 1, 1.0]))
