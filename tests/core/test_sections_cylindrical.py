"""Cylindrical sections: exact crossings, analytic sphere, the VP1304 design sections."""

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import ParameterError
from recon_core.sections import (
    cylindrical_section,
    cylindrical_sections,
    split_by_blade,
    unroll,
    wrap,
)
from recon_core.synthetic import blade_section_3d, propeller_mesh, vp1304_design
from recon_core.types import Mesh


@pytest.fixture(scope="module")
def vp1304(shared_data):
    return vp1304_design(shared_data / "propeller_pptc_vp1304" / "case2_PPTC.PFF")


@pytest.fixture(scope="module")
def vp_mesh(vp1304):
    return Mesh(*propeller_mesh(vp1304))


def _segment_distance(q: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(Q,) distance of points to a polyline (K, 3)."""
    a, b = poly[:-1], poly[1:]
    keep = np.linalg.norm(b - a, axis=1) > 0
    a, b = a[keep], b[keep]
    ab = b - a
    t = np.clip(np.einsum("qkj,kj->qk", q[:, None, :] - a[None], ab) / np.einsum("kj,kj->k", ab, ab), 0, 1)
    foot = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(q[:, None, :] - foot, axis=2).min(axis=1)


def test_sphere_cut_by_a_cylinder_gives_two_circles():
    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=100.0, resolution=80)
    m = Mesh(np.asarray(sphere.vertices), np.asarray(sphere.triangles, dtype=np.int64))
    r = 60.0
    s = cylindrical_section(m, r, (0, 0, 0), (1, 0, 0))
    assert len(s.polylines) == 2 and s.closed == [True, True]
    for p in s.polylines:
        np.testing.assert_allclose(np.hypot(p[:, 1], p[:, 2]), r, atol=1e-9)  # exact on the cylinder
        # on the sphere up to the tessellation's chordal error (edge ~ 4 mm, R = 100)
        x_true = np.sqrt(100.0**2 - r**2)
        assert np.abs(np.abs(p[:, 0]) - x_true).max() < 0.15
        th = np.unwrap(np.arctan2(p[:, 2], p[:, 1]))
        assert abs(abs(th[-1] - th[0]) - 2 * np.pi) < 1e-9  # once round, ordered
        assert np.all(np.sign(np.diff(th)) == np.sign(th[-1] - th[0]))


def test_axis_point_and_direction_are_honoured():
    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=100.0, resolution=60)
    V = np.asarray(sphere.vertices)
    Rm = o3d.geometry.get_rotation_matrix_from_xyz((0.3, -0.5, 0.2))
    m = Mesh(V @ Rm.T + [10.0, -20.0, 5.0], np.asarray(sphere.triangles, dtype=np.int64))
    axis = Rm @ np.array([1.0, 0.0, 0.0])
    s = cylindrical_section(m, 50.0, (10.0, -20.0, 5.0), axis)
    for p in s.polylines:
        rel = p - [10.0, -20.0, 5.0]
        rho = np.linalg.norm(rel - np.outer(rel @ axis, axis), axis=1)
        np.testing.assert_allclose(rho, 50.0, atol=1e-9)


def test_vp1304_mesh_sections_pass_through_the_design_points(vp1304, vp_mesh):
    """At a design radius the mesh holds the design section's points exactly, so the
    section loop must pass through every one of them."""
    R = vp1304.radius_mm
    for x in (0.4, 0.5, 0.7, 0.9, 0.95):
        s = cylindrical_section(vp_mesh, x * R)
        assert len(s.polylines) == 5 and all(s.closed)
        blade0 = split_by_blade(s, np.eye(4), 5, 0.0)[0]
        assert len(blade0) == 1
        suc, pre = blade_section_3d(vp1304, x)
        gt = np.concatenate([suc, pre])
        assert _segment_distance(gt, blade0[0]).max() < 1e-6
        # and every loop point lies on the design section polyline
        loop_gt = np.concatenate([suc, pre[::-1]])
        assert _segment_distance(blade0[0], loop_gt).max() < 1e-6


def test_open3d_agrees_the_points_are_on_the_mesh(vp_mesh):
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vp_mesh.vertices.astype(np.float32)),
                        o3d.core.Tensor(vp_mesh.triangles.astype(np.uint32)))
    secs = cylindrical_sections(vp_mesh, [47.3, 80.1, 121.0])
    pts = np.concatenate([p for s in secs for p in s.polylines])
    assert scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy().max() < 1e-4
    for s in secs:
        for p in s.polylines:
            np.testing.assert_allclose(np.hypot(p[:, 1], p[:, 2]), s.value_mm, atol=1e-9)


def test_unroll_is_an_isometry_and_wrap_inverts_it(vp_mesh):
    T = np.eye(4)
    Rz = o3d.geometry.get_rotation_matrix_from_xyz((0.1, 0.2, -0.3))
    T[:3, :3], T[:3, 3] = Rz, [5.0, 6.0, -7.0]
    V = vp_mesh.vertices @ Rz.T + T[:3, 3]
    s = cylindrical_section(Mesh(V, vp_mesh.triangles), 90.0, T[:3, 3], T[:3, 0])
    p = s.polylines[0]
    ux = unroll(p, T, 90.0, theta_ref_rad=0.7)
    np.testing.assert_allclose(wrap(ux, T, 90.0, theta_ref_rad=0.7), p, atol=1e-9)
    # an arc of the cylinder and its unrolled chord: lengths agree to the chord-arc error
    arc = np.linalg.norm(np.diff(p, axis=0), axis=1).sum()
    flat = np.linalg.norm(np.diff(ux, axis=0), axis=1).sum()
    assert flat == pytest.approx(arc, rel=1e-4)


def test_bad_radii_are_refused(vp_mesh):
    with pytest.raises(ParameterError):
        cylindrical_sections(vp_mesh, [0.0])
    with pytest.raises(ParameterError):
        cylindrical_sections(vp_mesh, [50.0], axis_dir=(0, 0, 0))
    assert cylindrical_section(vp_mesh, 500.0).polylines == []
