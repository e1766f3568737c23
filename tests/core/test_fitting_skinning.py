"""Skinning through stations of the Wigley hull (NURBS Book §10.3)."""

import numpy as np
import pytest

from recon_core.errors import FittingError, ParameterError
from recon_core.fitting import skin_sections
from recon_core.fitting.evaluate import surface_eval
from recon_core.fitting.skinning import skin_v_params

from .test_fitting_surface import B, L, T, dense_grid, wigley_deviation, wigley_half_breadth


def wigley_stations(n_stations, n_per, sigma, seed):
    """Stations x = const, keel to waterline, noise along the section's in-plane normal."""
    rng = np.random.default_rng(seed)
    out = []
    for x in np.linspace(-L / 2, L / 2, n_stations):
        z = np.sort(rng.uniform(-T, 0, n_per + int(rng.integers(0, 200))))
        z[[0, -1]] = -T, 0.0
        y = wigley_half_breadth(x, z)
        dydz = B / 2 * (1 - (2 * x / L) ** 2) * (-2 * z / T**2)
        n = np.c_[np.ones_like(z), -dydz] / np.sqrt(1 + dydz**2)[:, None]  # (y, z) normal
        e = sigma * rng.normal(size=z.size)
        out.append(np.c_[np.full(z.size, x), y + e * n[:, 0], z + e * n[:, 1]])
    return out


def _analytic_errors(fit):
    S = surface_eval(fit.arrays, *dense_grid())[:, 0]
    S = S[(np.abs(S[:, 0]) <= L / 2) & (S[:, 2] >= -T) & (S[:, 2] <= 0)]
    assert S.shape[0] > 0.95 * 300**2
    dev = wigley_deviation(S)
    return float(np.sqrt(np.mean(dev**2))), float(np.abs(dev).max())


def test_wigley_skinned_from_stations_meets_the_bars():
    sigma = 0.3
    secs = wigley_stations(41, 3000, sigma, seed=40)
    assert 120_000 < sum(len(s) for s in secs) < 130_000
    fit = skin_sections(secs, tol_mm=5 * sigma)
    assert fit.converged
    ctrl = fit.arrays.ctrl
    assert ctrl.shape[1] == 41  # interpolates the 41 stations
    rms, mx = _analytic_errors(fit)
    assert rms <= 0.2 and mx <= 1.0, (rms, mx)  # measured 0.037 / 0.25
    assert abs(fit.rms_mm / sigma - 1.0) <= 0.2, fit.rms_mm
    # every station is an iso-v curve of the surface: points are within the section fit
    assert fit.max_mm <= 5 * sigma
    # u along the stations (keel -> waterline), v across (aft -> fore)
    assert fit.arrays.ctrl[0, 0, 2] < fit.arrays.ctrl[-1, 0, 2]
    assert fit.arrays.ctrl[0, 0, 0] < fit.arrays.ctrl[0, -1, 0]


def test_wigley_skinned_approximating_across_stations():
    sigma = 0.3
    secs = wigley_stations(61, 1200, sigma, seed=41)
    fit = skin_sections(secs, tol_mm=5 * sigma, n_ctrl_v=12)
    assert fit.arrays.ctrl.shape[1] == 12 and fit.converged
    rms, mx = _analytic_errors(fit)
    assert rms <= 0.2 and mx <= 1.0, (rms, mx)  # measured 0.052 / 0.28
    assert abs(fit.rms_mm / sigma - 1.0) <= 0.2


def test_v_params_average_chords_over_columns():
    # two control columns: chords (1, 3) and (2, 2) -> params (0, 1/4, 1) and (0, 1/2, 1)
    ctrl = np.array([
        [[0, 0, 0], [0, 0, 0]],
        [[1, 0, 0], [0, 2, 0]],
        [[4, 0, 0], [0, 4, 0]],
    ], float)
    np.testing.assert_allclose(skin_v_params(ctrl), [0, 0.375, 1], atol=1e-15)


def test_skinning_refuses_bad_sections():
    secs = wigley_stations(5, 200, 0.1, seed=42)
    with pytest.raises(ParameterError):
        skin_sections([secs[0], secs[1][::-1], secs[2]])
    with pytest.raises(FittingError):
        skin_sections(secs[:1])
    with pytest.raises(FittingError):
        skin_sections([secs[0], secs[0]])  # coincident sections
    with pytest.raises(ParameterError):
        skin_sections(secs, n_ctrl_v=9)


def test_closed_sections_skin_a_closed_surface():
    """Elliptical sections of a tapering tube (blade-like loft), seams on one edge."""
    rng = np.random.default_rng(43)
    zs = np.linspace(0, 400, 9)

    def ab(z):
        return 120 - 0.15 * z, 30 - 0.03 * z

    secs = []
    for z in zs:
        a, b = ab(z)
        t = np.sort(rng.uniform(0, 2 * np.pi, 800))
        t[0] = 0.0
        secs.append(np.c_[a * np.cos(t), b * np.sin(t), np.full(t.size, z)])
    fit = skin_sections(secs, tol_mm=0.02, closed=True)
    assert fit.periodic_u and fit.converged and fit.max_mm <= 0.02
    S = surface_eval(fit.arrays, *dense_grid(200))[:, 0]
    a, b = ab(S[:, 2])
    # radial-ish error of the loft against the ellipses at the same height
    err = (np.hypot(S[:, 0] / a, S[:, 1] / b) - 1.0) * b
    assert np.abs(err).max() < 0.05
    np.testing.assert_allclose(fit.arrays.ctrl[0], fit.arrays.ctrl[-1], atol=1e-9)
    with pytest.raises(ParameterError):
        skin_sections([secs[0], secs[1][::-1], secs[2]], closed=True)
