"""The OpenCASCADE bridge and the closest-point projection, against OCCT itself."""

from __future__ import annotations

import numpy as np
import pytest
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.gp import gp_Pnt

from recon_core.bspline import SurfaceArrays
from recon_core.errors import ExportError, ParameterError
from recon_core.export import occ
from recon_core.export.project import closed_directions, closest_points

from .test_export_geometry import HUB_R, bicubic_patch, blade, cylinder


def _occ_points(geom, u, v):
    return np.array([geom.Value(a, b).Coord() for a, b in zip(u, v, strict=True)])


@pytest.mark.parametrize("make", [bicubic_patch, lambda: cylinder(full=False), cylinder, blade])
def test_geom_surface_round_trip_and_evaluation(make):
    surf = make()
    geom = occ.to_geom_surface(surf)
    back = occ.from_geom_surface(geom)
    assert back.degree_u == surf.degree_u and back.degree_v == surf.degree_v
    assert np.array_equal(back.knots_u, surf.knots_u) and np.array_equal(back.knots_v, surf.knots_v)
    assert np.array_equal(back.ctrl, surf.ctrl)
    if surf.weights is None:
        assert back.weights is None
    else:
        assert np.array_equal(back.weights, surf.weights)
    rng = np.random.default_rng(5)
    (u0, u1), (v0, v1) = surf.domain
    u, v = rng.uniform(u0, u1, 1000), rng.uniform(v0, v1, 1000)
    scale = np.ptp(surf.ctrl.reshape(-1, 3), axis=0).max()
    assert np.abs(_occ_points(geom, u, v) - surf.evaluate(u, v)).max() < 1e-12 * scale


def test_elementary_surface_converted_to_bspline():
    """A Geom_CylindricalSurface (not a B-spline) is converted exactly."""
    from OCP.Geom import Geom_CylindricalSurface, Geom_RectangularTrimmedSurface
    from OCP.gp import gp_Ax3

    cyl = Geom_CylindricalSurface(gp_Ax3(), HUB_R)
    trimmed = Geom_RectangularTrimmedSurface(cyl, 0.0, 1.5, -10.0, 25.0)
    surf = occ.from_geom_surface(trimmed)
    assert surf.weights is not None
    rng = np.random.default_rng(2)
    (u0, u1), (v0, v1) = surf.domain
    p = surf.evaluate(rng.uniform(u0, u1, 500), rng.uniform(v0, v1, 500))
    assert np.abs(np.hypot(p[:, 0], p[:, 1]) - HUB_R).max() < 1e-9
    assert p[:, 2].min() >= -10.0 - 1e-9 and p[:, 2].max() <= 25.0 + 1e-9


def test_invalid_surfaces_are_refused():
    good = bicubic_patch()
    cases = {
        "knots_u": SurfaceArrays(3, 3, good.knots_u[:-1], good.knots_v, good.ctrl),
        "clamped": SurfaceArrays(
            3, 3, np.linspace(0, 1, len(good.knots_u)), good.knots_v, good.ctrl
        ),
        "non-decreasing": SurfaceArrays(3, 3, good.knots_u[::-1], good.knots_v, good.ctrl),
        "non-finite": SurfaceArrays(
            3, 3, good.knots_u, good.knots_v, np.where(good.ctrl > 10, np.nan, good.ctrl)
        ),
        "weights": SurfaceArrays(
            3, 3, good.knots_u, good.knots_v, good.ctrl, -np.ones(good.ctrl.shape[:2])
        ),
        "degree_u": SurfaceArrays(0, 3, good.knots_u, good.knots_v, good.ctrl),
        r"\(n_u, n_v, 3\)": SurfaceArrays(3, 3, good.knots_u, good.knots_v, good.ctrl[..., :2]),
    }
    for match, bad in cases.items():
        with pytest.raises(ParameterError, match=match):
            occ.to_geom_surface(bad)


def test_occt_failures_become_export_errors():
    from OCP.Standard import Standard_ConstructionError

    with pytest.raises(ExportError, match="demo: OpenCASCADE failed"):
        with occ.occ_errors("demo"):
            raise Standard_ConstructionError("boom")


def test_face_topology_of_closed_and_open_patches():
    open_face = occ.make_face(bicubic_patch())
    assert list(occ.edge_face_counts(open_face)) == [1, 1, 1, 1]
    hub_face = occ.make_face(cylinder())
    counts = sorted(occ.edge_face_counts(hub_face))
    assert counts == [1, 1, 2]  # two rims and the seam
    assert occ.shape_valid(hub_face)


# ------------------------------------------------------------------ projection


def test_closed_directions():
    assert closed_directions(cylinder()) == (True, False)
    assert closed_directions(blade()) == (True, False)
    assert closed_directions(bicubic_patch()) == (False, False)


@pytest.mark.parametrize("make", [bicubic_patch, cylinder, blade])
def test_points_on_the_surface_project_onto_themselves(make):
    surf = make()
    rng = np.random.default_rng(8)
    (u0, u1), (v0, v1) = surf.domain
    u, v = rng.uniform(u0, u1, 2000), rng.uniform(v0, v1, 2000)
    proj = closest_points(surf, surf.evaluate(u, v))
    assert proj.distance.max() < 1e-9


@pytest.mark.parametrize("make", [bicubic_patch, cylinder, blade])
def test_projection_agrees_with_occt(make):
    """Off-surface points: our distance is never above GeomAPI_ProjectPointOnSurf's
    (both find the global minimum; ours may win where OCCT stops in a local one)."""
    surf = make()
    rng = np.random.default_rng(9)
    (u0, u1), (v0, v1) = surf.domain
    u, v = rng.uniform(u0, u1, 150), rng.uniform(v0, v1, 150)
    pts = surf.evaluate(u, v) + rng.normal(0.0, 2.0, (150, 3))
    proj = closest_points(surf, pts)
    geom = occ.to_geom_surface(surf)
    ref = []
    for p in pts:
        solver = GeomAPI_ProjectPointOnSurf(gp_Pnt(*p), geom)
        ref.append(solver.LowerDistance() if solver.NbPoints() else np.inf)
    ref = np.array(ref)
    assert np.all(proj.distance <= ref + 1e-9)
    assert np.median(np.abs(proj.distance - ref)) < 1e-9
    # the foot is a stationary point: the residual is normal to the surface
    d = surf.derivatives(proj.u, proj.v, 1)
    r = pts - proj.foot
    interior = ~proj.on_boundary
    tangential = np.abs(np.einsum("nd,nd->n", r, d[:, 1, 0])) / np.linalg.norm(d[:, 1, 0], axis=1)
    assert tangential[interior].max() < 1e-6


def test_signed_distance_inside_the_closed_blade():
    """Points on the blade's axis line are inside the tube (negative), points pushed
    out along the normal are outside (positive), also at the trailing-edge seam."""
    surf = blade()
    v = np.linspace(0.2, 0.8, 7)
    axis_pts = surf.evaluate(np.full(7, 0.5), v) * 0.0
    axis_pts[:, 0] = surf.evaluate(np.full(7, 0.5), v)[:, 0]
    assert np.all(closest_points(surf, axis_pts).signed < 0)
    for u in (0.0, 0.25, 0.6):
        on = surf.evaluate(np.full(7, u), v)
        seam_out = on + 3.0 * _outward(surf, on)
        assert np.all(closest_points(surf, seam_out).signed > 0)


def _outward(surf, pts):
    """Unit vectors from the tube's axis (the x axis) to the points."""
    radial = pts.copy()
    radial[:, 0] = 0.0
    return radial / np.linalg.norm(radial, axis=1, keepdims=True)
