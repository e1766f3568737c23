"""Direct least-squares surfaces: the Wigley hull, knot insertion, a hub on a cylinder base."""

import numpy as np
import pytest

from recon_core.bspline import surface_from_geomdl
from recon_core.errors import CancelledError, FittingError, ParameterError
from recon_core.fitting import (
    CylinderBase,
    PlaneBase,
    fit_cylinder,
    fit_surface,
    fit_surface_uv,
    parametrize_on_base,
)
from recon_core.fitting.evaluate import surface_eval
from recon_core.synthetic import wigley_half_breadth  # y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2)

L, B, T = 4000.0, 400.0, 250.0


def wigley_grad(x, z):
    fx = B / 2 * (-8 * x / L**2) * (1 - (z / T) ** 2)
    fz = B / 2 * (1 - (2 * x / L) ** 2) * (-2 * z / T**2)
    return fx, fz


def wigley_side_scan(n, sigma, seed):
    """(n, 3) points on the port side, uniform in (x, z), Gaussian noise along the normal."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-L / 2, L / 2, n)
    z = rng.uniform(-T, 0, n)
    fx, fz = wigley_grad(x, z)
    nrm = np.c_[-fx, np.ones(n), -fz]
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return np.c_[x, wigley_half_breadth(x, z), z] + sigma * rng.normal(size=(n, 1)) * nrm


def wigley_deviation(points):
    """First-order normal distance of surface points (N, 3) from the analytic side."""
    fx, fz = wigley_grad(points[:, 0], points[:, 2])
    return (points[:, 1] - wigley_half_breadth(points[:, 0], points[:, 2])) / np.sqrt(1 + fx**2 + fz**2)


def dense_grid(n=300, lo=0.0, hi=1.0):
    g = np.linspace(lo, hi, n)
    return [a.ravel() for a in np.meshgrid(g, g, indexing="ij")]


XZ_PLANE = PlaneBase(np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 0, 1.0]))


def test_wigley_direct_least_squares_meets_the_bars():
    sigma = 0.3
    pts = wigley_side_scan(150_000, sigma, seed=30)
    fit = fit_surface(pts, base=XZ_PLANE, tol_mm=0.35, n_ctrl_u=12, n_ctrl_v=6)
    assert fit.converged
    # a dense grid over the data's domain: the hull's x-z rectangle (noise along the
    # normal spreads the points a little past it, where the analytic hull is not defined)
    S = surface_eval(fit.arrays, *dense_grid())[:, 0]
    S = S[(np.abs(S[:, 0]) <= L / 2) & (S[:, 2] >= -T) & (S[:, 2] <= 0)]
    assert S.shape[0] > 0.95 * 300**2
    dev = wigley_deviation(S)
    rms, mx = float(np.sqrt(np.mean(dev**2))), float(np.abs(dev).max())
    assert rms <= 0.2 and mx <= 1.0, (rms, mx)  # measured 0.008 / 0.05
    assert abs(fit.rms_mm / sigma - 1.0) <= 0.2  # measured 0.998
    # the geomdl surface of the result evaluates the same
    arr = surface_from_geomdl(fit.surface)
    np.testing.assert_array_equal(arr.ctrl, fit.arrays.ctrl)
    uv = [(0.0, 0.0), (0.3, 0.7), (1.0, 1.0), (0.55, 0.05)]
    np.testing.assert_allclose(
        np.asarray(fit.surface.evaluate_list(uv)),
        surface_eval(fit.arrays, np.array([a for a, _ in uv]), np.array([b for _, b in uv]))[:, 0],
        atol=1e-9,
    )


def bump_patch(n, sigma, seed):
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0, 200, n), rng.uniform(0, 150, n)
    z = 0.002 * x * y + 3.0 * np.exp(-((x - 120) ** 2 + (y - 60) ** 2) / 10.0**2)
    return np.c_[x, y, z + sigma * rng.normal(size=n)]


def bump_height(x, y):
    return 0.002 * x * y + 3.0 * np.exp(-((x - 120) ** 2 + (y - 60) ** 2) / 10.0**2)


@pytest.mark.parametrize("measure,tol", [("rms", 0.07), ("max", 0.3)])
def test_knot_insertion_refines_to_tolerance_where_needed(measure, tol):
    sigma = 0.05
    pts = bump_patch(60_000, sigma, seed=31)
    fit = fit_surface(pts, tol_mm=tol, tol_measure=measure, n_ctrl_u=6, n_ctrl_v=6)  # PCA plane
    assert fit.converged and len(fit.history) > 1
    nets = [(h[0], h[1]) for h in fit.history]
    assert nets[-1][0] > 6 and nets[-1][1] > 6 and nets[-1][0] <= 60
    assert fit.history[0][2] > 3 * fit.history[-1][2]  # the bump was missing at first
    if measure == "max":
        assert fit.max_mm <= tol
    # against the true surface, over the data's domain (the PCA plane is tilted to the
    # x-y rectangle, so corners of the parameter square lie outside the data)
    S = surface_eval(fit.arrays, *dense_grid(300))[:, 0]
    S = S[(S[:, 0] > 2) & (S[:, 0] < 198) & (S[:, 1] > 2) & (S[:, 1] < 148)]
    assert S.shape[0] > 50_000
    dev = S[:, 2] - bump_height(S[:, 0], S[:, 1])
    assert np.sqrt(np.mean(dev**2)) < 0.02 and np.abs(dev).max() < 0.25
    # refinement went to the bump: knots are denser around it than elsewhere
    ku = fit.arrays.knots_u[3:-3]
    assert np.min(np.diff(ku)) < 0.5 * np.max(np.diff(ku))


def _hub(n, sigma, seed, R=200.0, H=300.0, amp=10.0):
    """A cylinder with a bulge (360°), axis tilted and offset; also returns the frame."""
    rng = np.random.default_rng(seed)
    th, z = rng.uniform(0, 2 * np.pi, n), rng.uniform(0, H, n)

    def radius(th, z):
        dth = np.angle(np.exp(1j * (th - 1.0)))
        return R + amp * np.exp(-((dth / 0.4) ** 2) - ((z - 150) / 60) ** 2)

    r = radius(th, z) + sigma * rng.normal(size=n)
    ax = np.array([0.1, 0.2, 1.0]) / np.linalg.norm([0.1, 0.2, 1.0])
    e1 = np.cross(ax, [1.0, 0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(ax, e1)
    c = np.array([50.0, -20.0, 10.0])
    pts = c + np.outer(r * np.cos(th), e1) + np.outer(r * np.sin(th), e2) + np.outer(z, ax)
    return pts, (c, ax, e1, e2, radius)


def test_cylinder_fit_recovers_the_axis():
    rng = np.random.default_rng(32)
    for R, H in ((200.0, 300.0), (200.0, 900.0)):  # a short hub and a long band
        ax = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])
        e1 = np.cross(ax, [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(ax, e1)
        th, z = rng.uniform(0, 2 * np.pi, 20000), rng.uniform(0, H, 20000)
        c = np.array([10.0, 20.0, 30.0])
        pts = c + np.outer(R * np.cos(th), e1) + np.outer(R * np.sin(th), e2) + np.outer(z, ax)
        pts += rng.normal(0, 0.1, pts.shape)
        cyl = fit_cylinder(pts)
        assert abs(abs(cyl.axis_dir @ ax) - 1) < 1e-6 and abs(cyl.radius - R) < 0.01
        d = cyl.axis_point - c
        assert np.linalg.norm(d - (d @ ax) * ax) < 0.05


def test_hub_on_a_cylinder_base_periodic_within_tolerance():
    sigma, tol = 0.05, 0.1
    pts, (c, ax, e1, e2, radius) = _hub(120_000, sigma, seed=33)
    cyl = fit_cylinder(pts)
    fit = fit_surface(pts, base=cyl, tol_mm=tol, n_ctrl_u=12, n_ctrl_v=6, max_ctrl_u=80)
    assert fit.periodic_u and fit.converged
    # against the true hub: radial deviation over the whole turn
    uu, vv = dense_grid(300, 0.0, 1.0)
    vv = 0.01 + 0.98 * vv
    S = surface_eval(fit.arrays, uu, vv)[:, 0]
    d = S - c
    zz, x, y = d @ ax, d @ e1, d @ e2
    dev = np.hypot(x, y) - radius(np.arctan2(y, x), zz)
    assert np.sqrt(np.mean(dev**2)) <= tol / 2 and np.abs(dev).max() <= 2 * tol  # measured 0.025 / 0.15
    assert fit.rms_mm <= tol
    # the seam: closed and C2 (periodic fit clamped by knot insertion)
    a = fit.arrays
    np.testing.assert_allclose(a.ctrl[0], a.ctrl[-1], atol=1e-9)
    v = np.linspace(0.05, 0.95, 7)
    D0 = a.derivatives(np.zeros(7), v, 2)
    D1 = a.derivatives(np.ones(7), v, 2)
    np.testing.assert_allclose(D0[:, 1, 0], D1[:, 1, 0], rtol=1e-7, atol=1e-6)
    np.testing.assert_allclose(D0[:, 2, 0], D1[:, 2, 0], rtol=1e-6, atol=1e-4)


def test_open_sector_on_a_cylinder_is_not_periodic():
    pts, _ = _hub(30_000, 0.05, seed=34)
    cyl = fit_cylinder(pts)
    theta = np.mod(np.arctan2((pts - cyl.axis_point) @ np.cross(cyl.axis_dir, cyl.ref_dir),
                              (pts - cyl.axis_point) @ cyl.ref_dir), 2 * np.pi)
    sector = pts[theta < np.deg2rad(200)]
    bp = parametrize_on_base(sector, cyl)
    assert not bp.periodic_u and bp.u.min() == 0.0 and bp.u.max() == 1.0
    assert abs(bp.lengths_mm[0] - np.deg2rad(200) * cyl.radius) < 0.02 * cyl.radius


def test_refit_on_a_coarse_surface_base():
    pts = bump_patch(30_000, 0.05, seed=35)
    coarse = fit_surface(pts, n_ctrl_u=5, n_ctrl_v=5, max_iterations=1)
    fit = fit_surface(pts, base=coarse.arrays, tol_mm=0.07)
    assert fit.converged and fit.rms_mm < 0.07


def test_smoothing_keeps_a_hole_determined():
    """A 60 x 50 mm hole in a noisy twisted patch z = 0.002 xy + 0.1 x (biharmonic, so the
    thin-plate fill reproduces it up to the noise passed on from the hole's fringe)."""
    rng = np.random.default_rng(36)
    x, y = rng.uniform(0, 200, 40_000), rng.uniform(0, 150, 40_000)
    pts = np.c_[x, y, 0.002 * x * y + 0.1 * x + rng.normal(0, 0.05, x.size)]
    pts = pts[~((x > 20) & (x < 80) & (y > 20) & (y < 70))]
    with pytest.raises(FittingError):
        fit_surface(pts, smoothing=0.0, n_ctrl_u=20, n_ctrl_v=20, max_iterations=1)
    fit = fit_surface(pts, n_ctrl_u=20, n_ctrl_v=20, max_iterations=1)
    S = surface_eval(fit.arrays, *dense_grid(200))[:, 0]
    err = np.abs(S[:, 2] - 0.002 * S[:, 0] * S[:, 1] - 0.1 * S[:, 0])
    hole = (S[:, 0] > 20) & (S[:, 0] < 80) & (S[:, 1] > 20) & (S[:, 1] < 70)
    assert hole.sum() > 1000
    assert err[hole].max() < 0.5  # measured 0.17-0.26 on three seeds (smoothing 1e-5: up to 1.7)
    data = ~hole & (S[:, 0] > 2) & (S[:, 0] < 198) & (S[:, 1] > 2) & (S[:, 1] < 148)
    assert np.sqrt(np.mean(err[data] ** 2)) < 0.02 and abs(fit.rms_mm / 0.05 - 1) < 0.1


def test_progress_is_reported_and_can_cancel():
    pts = bump_patch(20_000, 0.05, seed=37)
    seen = []
    fit_surface(pts, tol_mm=0.07, progress=lambda f, m: seen.append((f, m)))
    assert seen and all(0 < f <= 1 for f, _ in seen) and "rms" in seen[0][1]
    with pytest.raises(CancelledError):
        fit_surface(pts, tol_mm=0.01, progress=lambda f, m: False)


def test_bad_input_is_refused():
    pts = bump_patch(1000, 0.05, seed=38)
    with pytest.raises(ParameterError):
        fit_surface(pts[:, :2])
    with pytest.raises(ParameterError):
        fit_surface_uv(pts, np.full(1000, 0.5), np.full(1000, 1.5))
    with pytest.raises(ParameterError):
        fit_surface(pts, tol_mm=-1)
    with pytest.raises(ParameterError):
        fit_surface(pts, base="plane")
    with pytest.raises(FittingError):
        fit_surface(np.c_[np.arange(100.0), np.zeros(100), np.zeros(100)])  # collinear
    with pytest.raises(ParameterError):
        fit_cylinder(pts, axis_dir=np.zeros(3))
    assert isinstance(fit_cylinder(_hub(5000, 0.1, 39)[0]), CylinderBase)


def test_noise_alone_does_not_drive_refinement():
    """Tolerance just above the noise: the significance test stops at the first net, the
    plain comparison chases the noise (some of 400 cell RMS values exceed 1.03σ)."""
    rng = np.random.default_rng(40)
    x, y = rng.uniform(0, 1000, 100_000), rng.uniform(0, 800, 100_000)
    pts = np.c_[x, y, 0.05 * x + 20 * np.sin(y / 300) + rng.normal(0, 0.3, x.size)]
    kw = dict(base=PlaneBase(np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0])),
              tol_mm=0.31, n_ctrl_u=23, n_ctrl_v=23, max_iterations=2)
    fit = fit_surface(pts, **kw)
    assert fit.converged and len(fit.history) == 1
    plain = fit_surface(pts, significance=0.0, **kw)
    assert not plain.converged and plain.history[-1][0] > 23
