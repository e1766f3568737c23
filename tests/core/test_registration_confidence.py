"""Registration confidence: a cylinder / plane strip is flagged with its axis, a bunny pair is not."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.errors import ParameterError
from recon_core.registration import choose_voxel_sizes, prepare_view
from recon_core.registration.confidence import (
    DEFAULT_THRESHOLD,
    confidence_from_matrix,
    normal_matrix,
    pair_confidence,
    surface_confidence,
)

from .registration_helpers import bunny_views


def _cylinder_patch(axis: np.ndarray, rng: np.random.Generator, n: int = 4000):
    """A 120 degree patch of a radius-50 cylinder, 300 mm long, along ``axis``."""
    axis = axis / np.linalg.norm(axis)
    u = np.cross(axis, [0.3, 0.5, 0.8])
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    a = rng.uniform(-np.pi / 3, np.pi / 3, n)
    s = rng.uniform(-150, 150, n)
    radial = np.cos(a)[:, None] * u + np.sin(a)[:, None] * w
    pts = 50.0 * radial + s[:, None] * axis + [10.0, -20.0, 5.0]
    return pts, radial


def test_cylinder_patch_is_flagged_with_its_axis():
    rng = np.random.default_rng(0)
    axis = np.array([0.2, 0.9, -0.4])
    pts, nrm = _cylinder_patch(axis, rng)
    c = surface_confidence(pts, nrm)
    assert c.weak and c.ratio < DEFAULT_THRESHOLD
    assert c.n_weak == 2  # slide along the axis and turn about it
    assert abs(c.axis @ axis / np.linalg.norm(axis)) > 0.99
    assert "weakly constrained" in c.description
    # the weak subspace is "slide along the axis" + "turn about the axis line": its
    # rotation parts are parallel to the axis, and a turn's axis passes through the line
    M, centroid, rho = normal_matrix(pts, nrm)
    _, V = np.linalg.eigh(M)
    ax = axis / np.linalg.norm(axis)
    for k in range(2):
        assert np.linalg.norm(np.cross(V[:3, k], ax)) < 1e-6
    if c.rotation_share > 0.5:
        off = c.axis_point - np.array([10.0, -20.0, 5.0])
        assert np.linalg.norm(off - (off @ ax) * ax) < 1.0  # on the cylinder's axis line


def test_plane_strip_is_flagged_with_in_plane_motions():
    rng = np.random.default_rng(1)
    pts = np.column_stack([rng.uniform(-500, 500, 3000), rng.uniform(-30, 30, 3000),
                           rng.normal(scale=0.05, size=3000)])
    nrm = np.tile([0.0, 0.0, 1.0], (3000, 1))
    c = surface_confidence(pts, nrm)
    assert c.weak and c.n_weak >= 3  # 2 slides + turn about the normal (+ roll of a thin strip)
    # the weakest motion is a slide in the plane or the turn about its normal
    if c.rotation_share > 0.5:
        assert abs(c.axis[2]) > 0.99
    else:
        assert abs(c.axis[2]) < 0.01


def test_curved_strake_slides_along_itself():
    """A long, gently curved strip (a strake): flagged, the weak motion along its length."""
    rng = np.random.default_rng(2)
    x = rng.uniform(-2000, 2000, 5000)
    z = rng.uniform(-100, 100, 5000)
    y = 0.002 * z**2 + 1e-6 * x**2  # curved across, nearly straight along
    pts = np.column_stack([x, y, z])
    nrm = np.column_stack([-2e-6 * x, np.ones_like(x), -0.004 * z])
    nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    c = surface_confidence(pts, nrm)
    assert c.weak
    assert abs(c.axis[0]) > 0.95


def test_bunny_pair_is_well_constrained(shared_data):
    views, truth = bunny_views(shared_data)
    coarse, fine = choose_voxel_sizes(views[:2])
    a, b = (prepare_view(v, coarse, fine) for v in views[:2])
    T_a_b = np.linalg.inv(truth[0]) @ truth[1]
    c = pair_confidence(a.points[-1], a.normals[-1], b.points[-1], T_a_b, 2 * fine)
    assert not c.weak, c.description
    assert c.ratio > 3 * DEFAULT_THRESHOLD
    assert np.all(np.diff(c.eigenvalues) >= 0) and c.eigenvalues[-1] <= 1.0 + 1e-9
    d = c.to_dict()
    assert len(d["eigenvalues"]) == 6 and isinstance(d["description"], str)


def test_bad_input():
    with pytest.raises(ParameterError):
        normal_matrix(np.zeros((3, 3)), np.zeros((3, 3)))
    with pytest.raises(ParameterError):
        confidence_from_matrix(np.eye(6), np.zeros(3), 1.0, threshold=2.0)


def _plane_block(pts: np.ndarray, nrm: np.ndarray) -> np.ndarray:
    a = np.hstack([np.cross(pts, nrm), nrm])
    return a.T @ a


def test_view_constraints_see_a_group_sliding_on_a_strip():
    """Views 1 and 2 are rigid among themselves (a full box overlap) but meet the
    reference 0 only on a plane strip: both are flagged with the in-plane slide, and a
    view on a full box overlap with the reference is not."""
    from recon_core.registration.confidence import view_constraints

    rng = np.random.default_rng(3)
    box = rng.uniform(-100, 100, (3000, 3))
    axis = rng.integers(0, 3, 3000)
    box_n = np.eye(3)[axis]
    box[np.arange(3000), axis] = np.sign(box[np.arange(3000), axis]) * 100.0
    strip = np.column_stack([rng.uniform(-100, 100, 3000), rng.uniform(-5, 5, 3000),
                             np.zeros(3000)])
    strip_n = np.tile([0.0, 0.0, 1.0], (3000, 1))
    n = 4
    H = np.zeros((6 * n, 6 * n))

    def link(i, j, A):
        si, sj = slice(6 * i, 6 * i + 6), slice(6 * j, 6 * j + 6)
        H[si, si] += A
        H[sj, sj] += A
        H[si, sj] -= A
        H[sj, si] -= A

    link(0, 1, _plane_block(strip, strip_n))
    link(1, 2, _plane_block(box, box_n))
    link(0, 3, _plane_block(box, box_n))
    W = np.array([6000.0, 6000.0, 3000.0, 3000.0])
    cen = np.zeros((n, 3))
    rad = np.full(n, 150.0)
    out = view_constraints(H, W, np.zeros(3), cen, rad, 0, [0, 1, 2, 3], 0.5)
    assert set(out) == {1, 2, 3}
    assert out[1].weak and out[2].weak and not out[3].weak
    for k in (1, 2):
        c = out[k].confidence
        # an in-plane motion (turn about z, slides in x, y): no tilt, no lift
        assert out[k].slip_mm > 1e3 and np.all(np.abs(c.weakest[[0, 1, 5]]) < 1e-6)
        assert "weakly constrained" in out[k].note("ref")
    assert out[3].note("ref") == ""
    assert out[3].slip_mm < 0.5 and out[3].information > 4.0
    assert set(out[1].to_dict()) >= {"weak", "slip_mm", "bias_slip_mm", "threshold_mm",
                                      "information", "confidence"}
