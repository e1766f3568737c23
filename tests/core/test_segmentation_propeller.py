"""Propeller segmentation on simulated scans: axis, radii, blade count, blade membership."""

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import FittingError, ParameterError
from recon_core.filtering.normals import estimate_normals
from recon_core.meshing import triangle_components
from recon_core.segmentation import HUB, segment_propeller
from recon_core.synthetic import (
    default_propeller,
    propeller_scan_setup,
    simulate_scans,
    vp1304_design,
)
from recon_core.types import transform_normals, transform_points


def _scan(design, n_views, points_per_view, seed):
    """Merged world points, normals (PCA, facing each scanner), inlier mask and the
    ground-truth label of every point: blade k (blade 0 on +y) or HUB, from the mesh
    triangle nearest the point."""
    V, F, S = propeller_scan_setup(design, n_views=n_views, seed=seed)
    scans = simulate_scans(V, F, S, points_per_view=points_per_view, noise_sigma_mm=0.5,
                           seed=seed, random_frames=False)
    P, N, inl = [], [], []
    for s in scans:
        n = estimate_normals(s.view.points, k=20, towards=np.zeros(3))
        P.append(transform_points(s.T_world_view, s.view.points))
        N.append(transform_normals(s.T_world_view, n))
        inl.append(~s.outlier_mask)
    P, N, inl = np.concatenate(P), np.concatenate(N), np.concatenate(inl)
    comp, _ = triangle_components(F)
    n_comp = comp.max() + 1
    cen = np.array([V[F[comp == c].ravel()].mean(axis=0) for c in range(n_comp)])
    ang = np.arctan2(cen[:, 2], cen[:, 1])
    z = design.blade_count
    blade_of = np.where(np.hypot(cen[:, 1], cen[:, 2]) < 1.0, HUB,
                        np.round((ang % (2 * np.pi)) / (2 * np.pi / z)).astype(int) % z)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(V.astype(np.float32)), o3d.core.Tensor(F.astype(np.uint32)))
    tri = scene.compute_closest_points(o3d.core.Tensor(P.astype(np.float32)))["primitive_ids"].numpy()
    return P, N, inl, blade_of[comp[tri]]


@pytest.fixture(scope="module")
def default4():
    return default_propeller(blade_count=4), *_scan(default_propeller(blade_count=4), 5, 60_000, 11)


@pytest.fixture(scope="module")
def vp1304_scans(shared_data):
    d = vp1304_design(shared_data / "propeller_pptc_vp1304" / "case2_PPTC.PFF")
    return d, *_scan(d, 6, 60_000, 12)


def _check(seg, design, P, inl, gt, T=np.eye(4)):
    axis_true = T[:3, 0]
    ang = np.degrees(np.arccos(min(1.0, abs(seg.axis_dir @ axis_true))))
    assert ang < 0.2, f"axis off by {ang:.3f} deg"
    assert seg.blade_count == design.blade_count
    assert seg.hub_radius_mm == pytest.approx(design.hub_radius_mm, abs=0.2)
    assert seg.diameter_mm == pytest.approx(design.diameter_mm, abs=0.5)
    assert seg.right_handed == design.right_handed
    # the axis passes through the hub centre
    c = T[:3, 3]
    off = (seg.axis_point - c) - ((seg.axis_point - c) @ axis_true) * axis_true
    assert np.linalg.norm(off) < 0.2
    agreement = []
    for k in range(design.blade_count):
        mine = inl & (gt == k)
        agreement.append(np.mean(seg.labels[mine] == k))
    assert min(agreement) >= 0.99, agreement
    return agreement


def test_default_propeller_four_blades(default4):
    design, P, N, inl, gt = default4
    seg = segment_propeller(P, N)
    agreement = _check(seg, design, P, inl, gt)
    assert len(seg.blade_indices) == 4
    # the hub points are hub points
    assert np.mean(seg.labels[inl & (gt == HUB)] == HUB) > 0.98  # 98.8 %: the junction is ambiguous
    assert seg.pitch_estimate_mm == pytest.approx(250.0, rel=0.1)
    assert min(agreement) > 0.995


def test_vp1304_five_blades(vp1304_scans):
    design, P, N, inl, gt = vp1304_scans
    seg = segment_propeller(P, N)
    _check(seg, design, P, inl, gt)
    assert seg.pitch_estimate_mm == pytest.approx(400.0, rel=0.1)


def test_vp1304_in_an_arbitrary_world_frame_without_normals(vp1304_scans):
    design, P, N, inl, gt = vp1304_scans
    T = np.eye(4)
    T[:3, :3] = o3d.geometry.get_rotation_matrix_from_xyz((0.9, -0.4, 2.1))
    T[:3, 3] = [1200.0, -350.0, 80.0]
    Pw = transform_points(T, P)
    # blade 0 is the one nearest the hint: the world image of +y
    seg = segment_propeller(Pw, None, blade0_hint=T[:3, 1], axis_hint=T[:3, 0])
    _check(seg, design, Pw, inl, gt, T)
    assert seg.axis_dir @ T[:3, 0] > 0  # the hint fixes the sign


def test_a_given_blade_count_is_used(default4):
    design, P, N, inl, gt = default4
    seg = segment_propeller(P, N, blade_count=4)
    assert seg.blade_count == 4 and int(np.argmax(seg.harmonics[2:])) + 2 == 4
    with pytest.raises(FittingError):
        segment_propeller(P, N, blade_count=7)  # seven separate blades are not there


def test_bad_clouds_are_refused():
    rng = np.random.default_rng(0)
    with pytest.raises(ParameterError):
        segment_propeller(rng.normal(size=(10, 3)))
    with pytest.raises(ParameterError):
        segment_propeller(rng.normal(size=(5000, 3)), blade_count=1)
    # a bare cylinder: a hub but no blades
    th = rng.uniform(0, 2 * np.pi, 20_000)
    x = rng.uniform(-30, 30, 20_000)
    cyl = np.stack([x, 40 * np.cos(th), 40 * np.sin(th)], 1)
    with pytest.raises(FittingError):
        segment_propeller(cyl)


def test_a_mirrored_propeller_is_left_handed(default4):
    """The mirror image (y → −y) of a right-handed propeller is left-handed. Blade k at θ
    goes to π − θ, so the new blade 0 (nearest +y) is the old blade 2 and new blade j
    is old blade (2 − j) mod 4."""
    design, P, N, inl, gt = default4
    M = np.diag([1.0, -1.0, 1.0])
    seg = segment_propeller(P @ M, N @ M)
    assert not seg.right_handed and seg.blade_count == 4
    gt_m = np.where(gt >= 0, (2 - gt) % 4, gt)
    for k in range(4):
        mine = inl & (gt_m == k)
        assert np.mean(seg.labels[mine] == k) >= 0.99
