"""Test shapes for the export tests (and checks that they are what they claim).

The other ``test_export_*`` modules import the builders from here:
a bicubic patch, the same surface split along iso-lines into 2 or 4 patches with
identical boundary curves (geomdl's knot insertion, NURBS Book A5.4), a rational
cylinder (quarter and full, NURBS Book ex. 7.2 / fig. 7.15 construction), and a
propeller-like set (the full hub cylinder and a twisted blade tube whose root is
sunk into the hub).
"""

from __future__ import annotations

import numpy as np
from geomdl import operations

from recon_core.bspline import SurfaceArrays, surface_from_geomdl, surface_to_geomdl

HUB_R = 50.0
HUB_Z = (-60.0, 60.0)


def bicubic_patch(offset=(0.0, 0.0, 0.0), seed: int = 7) -> SurfaceArrays:
    """A 7 x 6 bicubic patch over 300 x 200 mm with non-uniform interior knots."""
    rng = np.random.default_rng(seed)
    nu, nv = 7, 6
    x = np.linspace(0.0, 300.0, nu)
    y = np.linspace(0.0, 200.0, nv)
    ctrl = np.zeros((nu, nv, 3))
    ctrl[..., 0] = x[:, None]
    ctrl[..., 1] = y[None, :]
    ctrl[..., 2] = 20.0 * np.sin(x[:, None] / 90.0) * np.cos(y[None, :] / 70.0)
    ctrl[..., 2] += rng.normal(0.0, 3.0, (nu, nv))
    ctrl += np.asarray(offset, dtype=float)
    ku = np.r_[[0.0] * 4, 0.2, 0.45, 0.7, [1.0] * 4]
    kv = np.r_[[0.0] * 4, 0.3, 0.65, [1.0] * 4]
    return SurfaceArrays(3, 3, ku, kv, ctrl)


def split_patches(surf: SurfaceArrays, n: int) -> list[tuple[str, SurfaceArrays]]:
    """``surf`` split into 2 (along u = 0.55) or 4 (also along v = 0.4) patches."""
    a, b = operations.split_surface_u(surface_to_geomdl(surf), param=0.55)
    if n == 2:
        return [("left", surface_from_geomdl(a)), ("right", surface_from_geomdl(b))]
    out = []
    for name, half in (("left", a), ("right", b)):
        lo, hi = operations.split_surface_v(half, param=0.4)
        out += [(f"{name}_lo", surface_from_geomdl(lo)), (f"{name}_hi", surface_from_geomdl(hi))]
    return out


def cylinder(
    radius: float = HUB_R,
    z0: float = HUB_Z[0],
    z1: float = HUB_Z[1],
    full: bool = True,
    start_angle: float = 0.0,
) -> SurfaceArrays:
    """A rational degree (2, 1) cylinder about z: full (9 points, seam at
    ``start_angle``) or a quarter (3 points); normals point away from the axis."""
    if full:
        k = np.arange(9)
        ang = start_angle + k * np.pi / 4
        w = np.where(k % 2 == 1, np.sqrt(0.5), 1.0)
        rad = np.where(k % 2 == 1, radius / np.sqrt(0.5), radius)
        ku = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1], dtype=float)
    else:
        ang = start_angle + np.array([0.0, np.pi / 4, np.pi / 2])
        w = np.array([1.0, np.sqrt(0.5), 1.0])
        rad = np.array([radius, radius * np.sqrt(2.0), radius])
        ku = np.array([0, 0, 0, 1, 1, 1], dtype=float)
    ctrl = np.zeros((len(ang), 2, 3))
    ctrl[:, :, 0] = (rad * np.cos(ang))[:, None]
    ctrl[:, :, 1] = (rad * np.sin(ang))[:, None]
    ctrl[:, 0, 2], ctrl[:, 1, 2] = z0, z1
    return SurfaceArrays(2, 1, ku, np.array([0, 0, 1, 1.0]), ctrl, np.repeat(w[:, None], 2, 1))


def blade(
    r0: float = 30.0,
    r1: float = 200.0,
    chord: float = 60.0,
    thick: float = 12.0,
    twist_deg: tuple[float, float] = (50.0, 15.0),
    n_sec: int = 9,
) -> SurfaceArrays:
    """A twisted blade tube along +x: bicubic, u around the section (closed, first
    row = last row), v from radius r0 (inside the hub) to r1; normals outward."""
    th = np.linspace(0.0, 2.0 * np.pi, n_sec)
    rs = np.linspace(r0, r1, 4)
    tw = np.radians(np.linspace(*twist_deg, 4))
    ctrl = np.zeros((n_sec, 4, 3))
    y, z = 0.5 * chord * np.cos(th), 0.5 * thick * np.sin(th)
    for j, (r, a) in enumerate(zip(rs, tw, strict=True)):
        ctrl[:, j, 0] = r
        ctrl[:, j, 1] = np.cos(a) * y - np.sin(a) * z
        ctrl[:, j, 2] = np.sin(a) * y + np.cos(a) * z
    ctrl[-1] = ctrl[0]
    ku = np.r_[[0.0] * 4, np.linspace(0.0, 1.0, n_sec - 2)[1:-1], [1.0] * 4]
    kv = np.array([0, 0, 0, 0, 1, 1, 1, 1], dtype=float)
    surf = SurfaceArrays(3, 3, ku, kv, ctrl)
    if _outward_fraction(surf) < 0.5:
        surf = SurfaceArrays(3, 3, ku, kv, ctrl[::-1].copy())
    return surf


def _outward_fraction(surf: SurfaceArrays) -> float:
    """Share of sample normals pointing away from the section centre (x axis)."""
    u, v = np.meshgrid(np.linspace(0.02, 0.98, 25), np.linspace(0.1, 0.9, 5))
    p = surf.evaluate(u.ravel(), v.ravel())
    n = surf.normals(u.ravel(), v.ravel())
    radial = p.copy()
    radial[:, 0] = 0.0
    return float(np.mean(np.einsum("nd,nd->n", n, radial) > 0))


def propeller() -> list[tuple[str, SurfaceArrays]]:
    return [("hub", cylinder()), ("blade", blade())]


# ------------------------------------------------------------ the shapes are right


def test_cylinder_is_exact_and_outward():
    rng = np.random.default_rng(0)
    for surf in (cylinder(), cylinder(full=False), cylinder(start_angle=2.0)):
        u, v = rng.uniform(0, 1, 500), rng.uniform(0, 1, 500)
        p = surf.evaluate(u, v)
        assert np.abs(np.hypot(p[:, 0], p[:, 1]) - HUB_R).max() < 1e-12
        n = surf.normals(u, v)
        radial = p[:, :2] / np.linalg.norm(p[:, :2], axis=1, keepdims=True)
        assert np.einsum("nd,nd->n", n[:, :2], radial).min() > 0.999999


def test_blade_normals_outward_and_root_inside_hub():
    surf = blade()
    assert _outward_fraction(surf) == 1.0
    root = surf.evaluate(np.linspace(0, 1, 50), np.zeros(50))
    assert np.hypot(root[:, 0], root[:, 1]).max() < HUB_R  # sunk into the hub
    tip = surf.evaluate(np.linspace(0, 1, 50), np.ones(50))
    assert np.hypot(tip[:, 0], tip[:, 1]).min() > HUB_R


def test_split_patches_share_boundaries_and_reproduce_the_surface():
    whole = bicubic_patch()
    left, right = (s for _, s in split_patches(whole, 2))
    t = np.linspace(0, 1, 101)
    edge_l = left.evaluate(np.ones(101), t)
    edge_r = right.evaluate(np.zeros(101), t)
    assert np.abs(edge_l - edge_r).max() < 1e-12
    assert np.abs(edge_l - whole.evaluate(np.full(101, 0.55), t)).max() < 1e-9
    four = split_patches(whole, 4)
    assert len(four) == 4 and len({n for n, _ in four}) == 4
