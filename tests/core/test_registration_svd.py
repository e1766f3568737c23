"""Our Besl-McKay point-to-point ICP (SVD form) against ground truth and Open3D."""

from __future__ import annotations

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import ParameterError, RegistrationError
from recon_core.registration.svd_icp import (
    best_fit_transform,
    best_fit_transform_batch,
    icp_point_to_point,
)


def _random_pose(rng: np.random.Generator, max_angle: float = np.pi, t_scale: float = 50.0):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    ang = rng.uniform(0, max_angle)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    R = np.eye(3) + np.sin(ang) * K + (1 - np.cos(ang)) * K @ K
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = rng.normal(scale=t_scale, size=3)
    return T


def _o3d_estimate(src: np.ndarray, dst: np.ndarray, corr: np.ndarray) -> np.ndarray:
    est = o3d.pipelines.registration.TransformationEstimationPointToPoint(False)
    return est.compute_transformation(
        o3d.geometry.PointCloud(o3d.utility.Vector3dVector(src)),
        o3d.geometry.PointCloud(o3d.utility.Vector3dVector(dst)),
        o3d.utility.Vector2iVector(corr.astype(np.int32)),
    )


def test_exact_recovery_both_ways():
    rng = np.random.default_rng(1)
    P = rng.uniform(-100, 100, size=(500, 3))
    for _ in range(20):
        T = _random_pose(rng)
        Q = P @ T[:3, :3].T + T[:3, 3]
        np.testing.assert_allclose(best_fit_transform(P, Q), T, atol=1e-10)
        np.testing.assert_allclose(best_fit_transform(Q, P), np.linalg.inv(T), atol=1e-10)


def test_single_step_matches_open3d_to_1e9():
    rng = np.random.default_rng(2)
    for trial in range(10):
        P = rng.uniform(-80, 80, size=(2000, 3))
        T = _random_pose(rng)
        Q = P @ T[:3, :3].T + T[:3, 3] + rng.normal(scale=0.5, size=P.shape)
        # a random correspondence subset with outliers: both solvers see the same pairs
        corr = np.column_stack([rng.permutation(2000)[:1500], rng.permutation(2000)[:1500]])
        corr[:1000, 1] = corr[:1000, 0]
        ours = best_fit_transform(P[corr[:, 0]], Q[corr[:, 1]])
        theirs = _o3d_estimate(P, Q, corr)
        np.testing.assert_allclose(ours, theirs, atol=1e-9, err_msg=f"trial {trial}")


def test_full_loop_with_fixed_correspondences_matches_open3d():
    rng = np.random.default_rng(3)
    P = rng.uniform(-50, 50, size=(3000, 3))
    T = _random_pose(rng, 0.5)
    Q = P @ T[:3, :3].T + T[:3, 3] + rng.normal(scale=0.2, size=P.shape)
    corr = np.column_stack([np.arange(3000), np.arange(3000)])
    T0 = _random_pose(rng, 0.3, 5.0)
    ours = icp_point_to_point(P, Q, T0, max_iter=30, correspondences=corr)
    # Open3D's estimator in the same loop: move the source, re-estimate, compose
    theirs = T0.copy()
    for _ in range(ours.iterations):
        moved = P @ theirs[:3, :3].T + theirs[:3, 3]
        theirs = _o3d_estimate(moved, Q, corr) @ theirs
    np.testing.assert_allclose(ours.T_target_source, theirs, atol=1e-9)
    assert ours.converged
    # and both land on the truth up to the noise
    np.testing.assert_allclose(ours.T_target_source[:3, :3], T[:3, :3], atol=1e-3)


def test_nearest_neighbour_loop_converges_from_small_offset():
    rng = np.random.default_rng(4)
    # a bumpy closed blob (random points): all six motions are well fixed
    d = rng.normal(size=(3000, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    r = 40 + 6 * np.sin(3 * d[:, 0]) * np.cos(4 * d[:, 1]) + 4 * d[:, 2] ** 2
    P = d * r[:, None] * [1.0, 0.8, 0.6]
    T = _random_pose(rng, np.radians(5), 2.0)
    Q = P @ T[:3, :3].T + T[:3, 3]
    res = icp_point_to_point(P, Q, None, max_dist_mm=20.0, max_iter=200, tol=1e-10)
    np.testing.assert_allclose(res.T_target_source, T, atol=1e-6)
    assert res.converged and res.fitness == 1.0 and res.inlier_rmse_mm < 1e-6


def test_reflection_fix_on_degenerate_coplanar_points():
    """A coplanar source and its in-plane mirror image: V U^T is a reflection (det -1).

    The fix (flip V's last column) turns it into the 180 degree turn about the mirror
    line, which maps the plane onto its mirror image exactly: a perfect proper fit.
    """
    rng = np.random.default_rng(5)
    P = np.column_stack([rng.uniform(-10, 10, 200), rng.uniform(-10, 10, 200), np.zeros(200)])
    Rz = np.array([[np.cos(0.7), -np.sin(0.7), 0], [np.sin(0.7), np.cos(0.7), 0], [0, 0, 1]])
    Q = (P * [-1.0, 1.0, 1.0]) @ Rz.T + [3.0, -2.0, 1.0] + rng.normal(scale=1e-4, size=P.shape)
    H = (P - P.mean(0)).T @ (Q - Q.mean(0))
    U, _, Vt = np.linalg.svd(H)
    assert np.linalg.det(Vt.T @ U.T) < 0, "the configuration must exercise the reflection case"
    T = best_fit_transform(P, Q)
    assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12)
    moved = P @ T[:3, :3].T + T[:3, 3]
    assert np.sqrt(np.mean(np.sum((moved - Q) ** 2, 1))) < 1e-3
    # without the fix the "rotation" would be a reflection: V U^T has det -1
    np.testing.assert_allclose(T, _o3d_estimate(P, Q, np.column_stack([np.arange(200)] * 2)), atol=1e-9)
    Rb, tb = best_fit_transform_batch(P[None], Q[None])
    np.testing.assert_allclose(Rb[0], T[:3, :3], atol=1e-10)
    np.testing.assert_allclose(tb[0], T[:3, 3], atol=1e-9)


def test_bad_inputs_raise():
    P = np.zeros((5, 3))
    with pytest.raises(ParameterError):
        best_fit_transform(P[:2], P[:2])
    with pytest.raises(ParameterError):
        best_fit_transform(P, P[:4])
    with pytest.raises(ParameterError):
        best_fit_transform(np.full((5, 3), np.nan), P)
    line = np.column_stack([np.arange(10.0), np.zeros(10), np.zeros(10)])
    with pytest.raises(RegistrationError):
        best_fit_transform(line, line + 1.0)
