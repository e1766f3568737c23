"""Signed distances to B-spline / NURBS patches: exact foot points on analytic surfaces.

Each analytic surface is represented exactly as a B-spline (plane, hyperbolic
paraboloid, paraboloid) or NURBS (cylinder); points are placed at known signed
offsets along the known normal, so the foot point and the distance are known.
Random points on a free-form bicubic are checked against scipy.optimize.
"""

import numpy as np
import pytest
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from recon_core.bspline import SurfaceArrays
from recon_core.deviation import deviation_report, project_points
from recon_core.deviation.evaluate import PatchEvaluator
from recon_core.errors import ParameterError
from recon_core.params.deviation import DeviationParams


def _clamped(n_ctrl: int, p: int, inner=None) -> np.ndarray:
    inner = np.linspace(0, 1, n_ctrl - p + 1)[1:-1] if inner is None else np.asarray(inner)
    return np.r_[[0.0] * (p + 1), inner, [1.0] * (p + 1)]


def bilinear(c00, c10, c01, c11) -> SurfaceArrays:
    ctrl = np.array([[c00, c01], [c10, c11]], dtype=float)
    return SurfaceArrays(1, 1, _clamped(2, 1), _clamped(2, 1), ctrl)


def cylinder(R: float, H: float) -> SurfaceArrays:
    """Full circle (rational quadratic, NURBS Book ex. 7.2 / fig. 7.16) x line."""
    w = np.sqrt(0.5)
    circ = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]])
    wts = np.array([1, w, 1, w, 1, w, 1, w, 1])
    ctrl = np.zeros((9, 2, 3))
    ctrl[:, :, :2] = R * circ[:, None, :]
    ctrl[:, 1, 2] = H
    ku = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1], dtype=float)
    return SurfaceArrays(2, 1, ku, _clamped(2, 1), ctrl, np.repeat(wts[:, None], 2, axis=1))


def frame(surf: SurfaceArrays, u, v):
    d = surf.derivatives(u, v, 1)
    n = np.cross(d[:, 1, 0], d[:, 0, 1])
    return d[:, 0, 0], n / np.linalg.norm(n, axis=1, keepdims=True)


def test_fast_evaluator_matches_shared_derivatives():
    """Per-span polynomial form (ours) against bspline.surface_derivatives (A3.6 / A4.4)."""
    rng = np.random.default_rng(3)
    for pu, pv, rational in [
        (1, 1, False),
        (3, 3, False),
        (2, 1, True),
        (5, 2, True),
        (3, 2, False),
    ]:
        nu, nv = pu + 4, pv + 3
        ku = _clamped(nu, pu, np.sort(rng.uniform(0, 1, nu - pu - 1)))
        ku[pu + 2] = ku[pu + 1]  # a repeated interior knot
        kv = _clamped(nv, pv, np.sort(rng.uniform(0, 1, nv - pv - 1)))
        w = rng.uniform(0.5, 2, (nu, nv)) if rational else None
        s = SurfaceArrays(pu, pv, ku * 3 - 1, kv * 2, rng.normal(size=(nu, nv, 3)) * 10, w)
        (a, b), (c, d) = s.domain
        u, v = rng.uniform(a, b, 400), rng.uniform(c, d, 400)
        u[:2], v[:2] = (a, b), (c, d)
        ref = s.derivatives(u, v, 2)
        ours = PatchEvaluator.from_surface(s).evaluate(u, v, 2)
        for row, (i, j) in enumerate([(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)]):
            scale = max(1.0, np.abs(ref[:, i, j]).max())
            np.testing.assert_allclose(ours[row].T, ref[:, i, j], atol=1e-12 * scale, rtol=0)


def test_plane_far_from_origin_exact():
    """A tilted plane at shipyard coordinates (3e5 mm), bilinear and as a bicubic with an
    uneven (non-linear) parametrisation: distances to 1e-8 mm, foot points to 1e-8 mm."""
    rng = np.random.default_rng(0)
    R = Rotation.from_euler("xyz", [20, -35, 50], degrees=True).as_matrix()
    t = np.array([3.1e5, -1.7e5, 2.2e4])
    lin = bilinear(
        *(R @ np.array(c) + t for c in ([0, 0, 0], [4000, 0, 0], [0, 2500, 0], [4000, 2500, 0]))
    )
    # bicubic: 6 x 5 control points on the plane, unevenly spaced
    gx = np.array([0, 300, 1100, 2000, 3500, 4000.0])
    gy = np.array([0, 900, 1200, 2000, 2500.0])
    X, Y = np.meshgrid(gx, gy, indexing="ij")
    ctrl = np.stack([X, Y, np.zeros_like(X)], -1) @ R.T + t
    cub = SurfaceArrays(3, 3, _clamped(6, 3, [0.3, 0.55]), _clamped(5, 3, [0.6]), ctrl)
    for surf in (lin, cub):
        u, v = rng.uniform(0, 1, 5000), rng.uniform(0, 1, 5000)
        S, n = frame(surf, u, v)
        d = rng.uniform(-50, 50, 5000)
        P = S + d[:, None] * n
        pr = project_points(P, surf)
        assert pr.converged.all()
        assert np.abs(pr.distance - d).max() < 1e-8
        assert np.linalg.norm(pr.foot - S, axis=1).max() < 1e-3  # foot_tol_mm's default
        np.testing.assert_allclose(pr.normal, n, atol=1e-9)
        tight = project_points(P, surf, foot_tol_mm=1e-9)  # exact foot points on request
        assert np.abs(tight.foot - S).max() < 1e-8
        assert np.abs(tight.distance - d).max() < 1e-8


def test_sign_follows_su_cross_sv():
    """d > 0 on the side S_u x S_v points to; swapping u and v flips it."""
    plane = bilinear([0, 0, 0], [1000, 0, 0], [0, 1000, 0], [1000, 1000, 0])  # S_u x S_v = +z
    swapped = SurfaceArrays(
        1, 1, plane.knots_v, plane.knots_u, plane.ctrl.transpose(1, 0, 2).copy()
    )
    P = np.array([[300.0, 400.0, 7.0], [600.0, 100.0, -3.0]])
    np.testing.assert_allclose(project_points(P, plane).distance, [7.0, -3.0], atol=1e-12)
    np.testing.assert_allclose(project_points(P, swapped).distance, [-7.0, 3.0], atol=1e-12)


@pytest.mark.parametrize("kind", ["hyperbolic_paraboloid", "paraboloid"])
def test_curved_polynomial_patches_exact(kind):
    """Bilinear z = h u v and biquadratic z = a (x^2 + y^2), exact as B-splines."""
    rng = np.random.default_rng(1)
    if kind == "hyperbolic_paraboloid":
        surf = bilinear([0, 0, 0], [1000, 0, 0], [0, 1000, 0], [1000, 1000, 200])
    else:
        L, a = 1000.0, 1e-4
        b = np.array([1.0, -1.0, 1.0])  # (2u - 1)^2 in the quadratic Bernstein basis
        g = np.array([-L, 0.0, L])
        X, Y = np.meshgrid(g, g, indexing="ij")
        Z = a * L * L * (b[:, None] + b[None, :])
        surf = SurfaceArrays(2, 2, _clamped(3, 2), _clamped(3, 2), np.stack([X, Y, Z], -1))
        S, _ = frame(surf, np.array([0.5, 0.9]), np.array([0.5, 0.2]))
        x = np.array([0.0, 0.8 * L])
        np.testing.assert_allclose(S[:, 2], a * (x**2 + (np.array([0, -0.6]) * L) ** 2))
    u, v = rng.uniform(0, 1, 4000), rng.uniform(0, 1, 4000)
    S, n = frame(surf, u, v)
    d = rng.uniform(-100, 100, 4000)  # well inside the radii of curvature (>= 5 m)
    P = S + d[:, None] * n
    pr = project_points(P, surf)
    assert pr.converged.all()
    assert np.abs(pr.distance - d).max() < 1e-8
    assert np.linalg.norm(pr.foot - S, axis=1).max() < 1e-3
    tight = project_points(P, surf, foot_tol_mm=1e-9)
    assert np.abs(tight.uv - np.stack([u, v], 1)).max() < 1e-10
    assert np.abs(tight.distance - d).max() < 1e-8


def test_cylinder_nurbs_exact_across_the_seam_and_near_the_axis():
    """Rational cylinder R = 500: d = rho - R (outward normal), including points at the
    u = 0 / 1 seam (closed: never 'on the boundary') and points near the axis, beyond
    the centre of curvature, where Newton's J is not positive definite."""
    rng = np.random.default_rng(2)
    R, H = 500.0, 800.0
    surf = cylinder(R, H)
    n = 6000
    theta = np.r_[rng.uniform(-np.pi, np.pi, n - 1000), rng.uniform(-0.02, 0.02, 1000)]
    rho = np.r_[rng.uniform(R - 200, R + 200, n - 200), rng.uniform(5, 50, 200)]
    z = rng.uniform(1, H - 1, n)
    P = np.stack([rho * np.cos(theta), rho * np.sin(theta), z], 1)
    pr = project_points(P, surf)
    assert pr.converged.all()
    assert not pr.on_boundary.any()
    assert np.abs(pr.distance - (rho - R)).max() < 1e-8
    foot = np.stack([R * np.cos(theta), R * np.sin(theta), z], 1)
    assert np.abs(pr.foot - foot).max() < 1e-8


def test_random_bicubic_matches_scipy_optimize():
    """Foot points of random points near a free-form bicubic against L-BFGS-B started
    from the best of a dense 201 x 201 grid (the shared evaluator as the objective)."""
    rng = np.random.default_rng(4)
    nu, nv = 8, 7
    X, Y = np.meshgrid(np.linspace(0, 2000, nu), np.linspace(0, 1500, nv), indexing="ij")
    Z = 150 * np.sin(X / 500) * np.cos(Y / 400) + rng.normal(0, 20, X.shape)
    surf = SurfaceArrays(3, 3, _clamped(nu, 3), _clamped(nv, 3), np.stack([X, Y, Z], -1))
    P = np.stack(
        [rng.uniform(100, 1900, 80), rng.uniform(100, 1400, 80), rng.uniform(-250, 250, 80)], 1
    )
    pr = project_points(P, surf)
    g = np.linspace(0, 1, 201)
    GU, GV = np.meshgrid(g, g, indexing="ij")
    grid = surf.evaluate(GU.ravel(), GV.ravel())
    for k in range(len(P)):
        j = np.argmin(np.linalg.norm(grid - P[k], axis=1))

        def f(x, p=P[k]):
            d = surf.derivatives(x[:1], x[1:], 1)[0]
            r = d[0, 0] - p
            return float(r @ r), np.array([2 * r @ d[1, 0], 2 * r @ d[0, 1]])

        res = minimize(
            f,
            [GU.ravel()[j], GV.ravel()[j]],
            jac=True,
            method="TNC",
            bounds=[(0, 1), (0, 1)],
            options={"xtol": 1e-13, "gtol": 1e-12},
        )
        assert abs(abs(pr.distance[k]) - np.sqrt(res.fun)) < 1e-6
        assert np.abs(pr.uv[k] - res.x).max() < 1e-5
    # the signs: the normal side
    _, n = frame(surf, pr.uv[:, 0], pr.uv[:, 1])
    assert np.all(np.sign(np.einsum("ij,ij->i", P - pr.foot, n)) == np.sign(pr.distance))


def test_points_beyond_the_edge_are_outside():
    """Feet held on the boundary: distance = |P - S| signed by the normal side,
    tangential offset = how far beyond; 'outside' only past the margin."""
    plane = bilinear([0, 0, 0], [1000, 0, 0], [0, 1000, 0], [1000, 1000, 0])
    P = np.array(
        [
            [1050.0, 500.0, 10.0],  # 50 mm beyond the u = 1 edge
            [1000.5, 200.0, -4.0],  # 0.5 mm beyond: within the 1 mm margin
            [-30.0, -40.0, 0.0],  # beyond the corner, 50 mm away
            [500.0, 500.0, 3.0],  # inside
        ]
    )
    pr = project_points(P, plane)
    np.testing.assert_allclose(
        pr.distance, [np.hypot(50, 10), -np.hypot(0.5, 4), 50.0, 3.0], atol=1e-10
    )
    np.testing.assert_array_equal(pr.on_boundary, [True, True, True, False])
    np.testing.assert_allclose(pr.tangential_mm, [50.0, 0.5, 50.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(pr.foot[2], [0, 0, 0], atol=1e-12)
    rep = deviation_report(P, [("plate", plane)], DeviationParams(outside_margin_mm=1.0))
    np.testing.assert_array_equal(rep.outside, [True, False, True, False])
    assert rep.outside_count == 2 and rep.stats.count == 2


def test_several_patches_each_point_takes_the_closest():
    """A plate split at x = 500 into two patches, plus a raised plate over x 200..300:
    points near the seam are not outside and keep the exact distance; points under the
    raised plate take whichever is closer; points beyond everything are outside."""
    rng = np.random.default_rng(5)
    left = bilinear([0, 0, 0], [500, 0, 0], [0, 1000, 0], [500, 1000, 0])
    right = bilinear([500, 0, 0], [1000, 0, 0], [500, 1000, 0], [1000, 1000, 0])
    raised = bilinear([200, 0, 40], [300, 0, 40], [200, 1000, 40], [300, 1000, 40])
    x = np.r_[rng.uniform(0, 1000, 3000), rng.uniform(499, 501, 1000), rng.uniform(210, 290, 500)]
    y = rng.uniform(0, 1000, len(x))
    z = np.r_[rng.uniform(-15, 15, 4000), rng.uniform(0, 40, 500)]
    P = np.stack([x, y, z], 1)
    P = np.r_[P, [[1200.0, 500.0, 0.0]]]
    rep = deviation_report(P, [("left", left), ("right", right), ("raised", raised)])
    in_raised = (x > 200) & (x < 300)
    expect_patch = np.where(x < 500, 0, 1)
    d_base = z
    d_raised = np.where(in_raised, z - 40, np.inf)
    closer_raised = np.abs(d_raised) < np.abs(d_base)
    expect_patch = np.where(closer_raised, 2, expect_patch)
    expect_d = np.where(closer_raised, d_raised, d_base)
    tie = np.abs(np.abs(d_raised) - np.abs(d_base)) < 1e-9  # points at z = 20 exactly
    sure = ~tie & (np.abs(x - 500) > 1e-9)
    np.testing.assert_array_equal(rep.patch[:-1][sure], expect_patch[sure])
    assert np.abs(rep.distances[:-1] - expect_d).max() < 1e-9
    assert not rep.outside[:-1].any() and rep.outside[-1]
    assert sum(s.count for s in rep.per_patch.values()) == rep.stats.count == len(x)


def test_bad_input_is_rejected():
    plane = bilinear([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0])
    with pytest.raises(ParameterError):
        project_points(np.zeros((5, 2)), plane)
    with pytest.raises(ParameterError):
        project_points(np.array([[0.0, np.nan, 0.0]]), plane)
    with pytest.raises(ParameterError):
        project_points(np.zeros((0, 3)), plane)
    with pytest.raises(ParameterError):
        project_points(np.zeros((3, 3)), [])
    bad = SurfaceArrays(3, 3, _clamped(4, 3), _clamped(4, 3), np.zeros((4, 5, 3)))
    with pytest.raises(ParameterError):
        project_points(np.zeros((3, 3)), bad)
    with pytest.raises(ParameterError):
        deviation_report(np.zeros((3, 3)), [("a", plane), ("a", plane)])


def test_one_evaluation_acceptance_keeps_its_bounds():
    """Polynomial patches: a step accepted by the error bounds (no re-evaluation) gives
    distances within 1e-10 mm and foot points within foot_tol_mm of a tightly
    iterated reference, on a wavy bicubic with points up to 100 mm off."""
    rng = np.random.default_rng(6)
    nu, nv = 12, 10
    X, Y = np.meshgrid(np.linspace(0, 3000, nu), np.linspace(0, 2000, nv), indexing="ij")
    Z = 200 * np.sin(X / 600) * np.cos(Y / 500) + rng.normal(0, 30, X.shape)
    surf = SurfaceArrays(3, 3, _clamped(nu, 3), _clamped(nv, 3), np.stack([X, Y, Z], -1))
    u, v = rng.uniform(0.02, 0.98, 20_000), rng.uniform(0.02, 0.98, 20_000)
    S, n = frame(surf, u, v)
    off = np.r_[rng.uniform(-5, 5, 15_000), rng.uniform(-100, 100, 5_000)]
    P = S + off[:, None] * n
    fast = project_points(P, surf)
    ref = project_points(P, surf, tol_mm=1e-9, foot_tol_mm=1e-12)
    assert fast.converged.all() and ref.converged.all()
    assert np.mean(fast.evaluations[:15_000] == 1) > 0.5  # the bound is what stopped them
    assert ref.evaluations.mean() > fast.evaluations.mean()
    assert np.abs(fast.distance - ref.distance).max() <= 1e-10
    assert np.linalg.norm(fast.foot - ref.foot, axis=1).max() <= 1e-3


def test_scattered_input_order_gives_the_same_result():
    """Points in no spatial order are worked in voxel order and restored: same answers."""
    from recon_core.deviation.project import spatial_order

    rng = np.random.default_rng(7)
    plane = bilinear([0, 0, 0], [4000, 0, 0], [0, 3000, 0], [4000, 3000, 100])
    g = np.linspace(0, 1, 300)
    U, V = np.meshgrid(g, g, indexing="ij")
    S, n = frame(plane, U.ravel(), V.ravel())
    d = rng.normal(0, 2, len(S))
    P = S + d[:, None] * n  # raster (scan) order
    assert spatial_order(P) is None
    perm = rng.permutation(len(P))
    order = spatial_order(P[perm])
    assert order is not None and np.array_equal(np.sort(order), np.arange(len(P)))
    a, b = project_points(P, plane), project_points(P[perm], plane)
    np.testing.assert_allclose(b.distance, a.distance[perm], atol=1e-12)
    np.testing.assert_allclose(b.foot, a.foot[perm], atol=1e-9)
    np.testing.assert_allclose(b.distance, d[perm], atol=1e-8)


def test_progress_is_reported_and_can_cancel():
    from recon_core.errors import CancelledError

    plane = bilinear([0, 0, 0], [1000, 0, 0], [0, 1000, 0], [1000, 1000, 0])
    P = np.random.default_rng(8).uniform(0, 1000, (5000, 3))
    seen = []
    project_points(P, plane, progress=lambda f, msg: seen.append(f))
    assert seen[0] == 0.0 and seen[-1] == 1.0 and seen == sorted(seen)
    with pytest.raises(CancelledError):
        project_points(P, plane, progress=lambda f, msg: f < 0.5)
