"""Hull modelling, step by step: station runs (clipping, star-shaped order, the deck cut
that restores a rounded corner), the skinned side's gate, the least-squares charts, and
model_hull on the analytic Wigley hull. Ground truth is analytic throughout."""

import numpy as np
import pytest

from recon_core.bspline import SurfaceArrays
from recon_core.errors import FittingError, ParameterError
from recon_core.fitting import project_to_surface
from recon_core.modeling.hull import model_hull
from recon_core.modeling.hull.charts import fit_graph, normal_classes, voxel_components
from recon_core.modeling.hull.sections import clip_side, ordered_run, station_run
from recon_core.modeling.hull.sides import distance_to_base, skin_side
from recon_core.params import PipelineParams
from recon_core.params.fitting import FitParams
from recon_core.sections.section import Section
from recon_core.segmentation import sample_mesh
from recon_core.synthetic import WigleySurface, wigley_hull_mesh
from recon_core.types import Mesh

B2, D, RB = 300.0, 200.0, 40.0  # half-breadth, depth, bilge radius of the box section (mm)


def _arc(c, r, a0, a1, n):
    a = np.linspace(a0, a1, n)
    return np.column_stack([c[0] + r * np.cos(a), c[1] + r * np.sin(a)])


def box_half(corner_r: float, flare_deg: float = 0.0, h: float = 1.0) -> np.ndarray:
    """(K, 2) port half of a box section (y, z), keel (0, 0) → bilge → side → deck
    edge (rounded by ``corner_r``) → deck centre (0, D); the side leans out by
    ``flare_deg`` above the bilge; about one point per ``h`` mm."""
    t = np.radians(flare_deg)
    bottom = np.column_stack([np.linspace(0, B2 - RB, int((B2 - RB) / h)), np.zeros(int((B2 - RB) / h))])
    bilge = _arc((B2 - RB, RB), RB, -np.pi / 2, -t, int(RB * (np.pi / 2 - t) / h))
    start = bilge[-1]
    # the sharp corner where the (flared) side meets the deck z = D
    top = start + (D - start[1]) * np.array([np.tan(t), 1.0])
    d_side = np.array([np.sin(t), np.cos(t)])
    # a fillet of radius r tangent to the side and to the deck
    half = 0.5 * (np.pi / 2 + t)  # half the turn from the side's direction to the deck's
    back = corner_r * np.tan(half)
    p0 = top - back * d_side
    p1 = top + back * np.array([-1.0, 0.0])
    side = start + np.linspace(0, 1, int(np.linalg.norm(p0 - start) / h))[:, None] * (p0 - start)
    centre = p1 + np.array([0.0, -corner_r])
    fillet = _arc(centre, corner_r, -t, np.pi / 2, max(4, int(corner_r * 2 * half / h)))
    deck = np.column_stack([np.linspace(p1[0], 0, int(p1[0] / h)), np.full(int(p1[0] / h), D)])
    return np.vstack([bottom, bilge[1:], side[1:], fillet[1:], deck[1:]]), top


def station(half_yz: np.ndarray, x: float = 0.0) -> Section:
    """A closed station (both sides) from a port half (y, z), keel first."""
    port = np.column_stack([np.full(len(half_yz), x), half_yz])
    stbd = port[::-1].copy()
    stbd[:, 1] *= -1
    loop = np.vstack([port, stbd[1:]])
    return Section("station", x, [loop], [True])


def test_clip_side_adds_the_centre_plane_crossings():
    yz, _ = box_half(10.0)
    loop = station(yz).polylines[0]
    loop = np.roll(loop[:-1], 100, axis=0)  # start half-way along the bottom
    loop = np.vstack([loop, loop[:1]])
    pieces = clip_side(loop, -1)
    assert len(pieces) == 1
    p = pieces[0]
    assert np.all(p[:, 1] <= 1e-12)
    assert np.abs(p[[0, -1], 1]).max() == 0.0  # ends exactly on y = 0
    assert sorted(np.round(p[[0, -1], 2], 9).tolist()) == [0.0, D]


@pytest.mark.parametrize("flare_deg", [0.0, 30.0])
def test_station_run_stops_at_the_sharp_deck_edge(flare_deg):
    h = 8.0  # mesh scale: the corner is rounded over about one cell, as Poisson does
    yz, corner = box_half(1.2 * h, flare_deg)
    run = station_run(station(yz), 1, 0.5 * D, h)
    assert run is not None and run.shape == (150, 3)
    assert np.hypot(*run[0, 1:]) < 1e-9  # the keel
    err = np.linalg.norm(run[-1, 1:] - corner)
    assert err < 0.5, f"deck edge restored {err:.2f} mm from the sharp corner"
    assert run[:, 2].max() <= D + 0.5  # nothing of the deck left on the side


def test_station_run_of_an_open_shell_keeps_its_top():
    yz, _ = box_half(10.0)
    top = yz[:, 0] > B2 - 1e-6  # cut the deck off: an open shell ending at the sheer
    end = int(np.flatnonzero(top)[-1])
    port = np.column_stack([np.zeros(end + 1), yz[: end + 1]])
    stbd = port * np.array([1.0, -1.0, 1.0])
    shell = np.vstack([port[::-1], stbd[1:]])  # sheer → keel → sheer, open
    run = station_run(Section("station", 0.0, [shell], [False]), 1, 0.5 * D, 8.0)
    assert run is not None
    assert np.allclose(run[-1, 1:], yz[end], atol=1e-6)


def test_station_run_bridges_a_mesh_hole():
    yz, corner = box_half(10.0)
    port = np.column_stack([np.zeros(len(yz)), yz])
    hole = (yz[:, 1] > 60) & (yz[:, 1] < 90) & (yz[:, 0] > 100)  # a hole in the side
    k = np.flatnonzero(hole)
    pieces = [port[: k[0]], port[k[-1] + 1:]]
    run = station_run(Section("station", 0.0, pieces, [False, False]), 1, 0.5 * D, 8.0)
    assert run is not None
    assert np.linalg.norm(run[-1, 1:] - corner) < 0.5
    # the bridge is the straight chord over the hole: the side stays at y = B2
    on_side = (run[:, 2] > 60) & (run[:, 2] < 90)
    assert on_side.any() and np.allclose(run[on_side, 1], B2, atol=1e-6)


def test_sections_that_are_not_star_shaped_are_refused():
    yz, _ = box_half(10.0)
    # a sonar dome under the keel: the section bulges out and comes back to the neck
    dome = np.vstack([[0.0, -120.0], [60.0, -120.0], [60.0, -80.0], [10.0, -60.0], [10.0, 0.0]])
    domed = np.vstack([dome, yz[np.flatnonzero(yz[:, 0] > 10.0)[0]:]])
    assert ordered_run(station(domed).polylines, 1, 0.5 * D) is None
    # a rudder: a separate loop on the centre plane under the hull
    a = np.linspace(0, 2 * np.pi, 60)
    rudder = np.column_stack([np.zeros(60), 15 * np.cos(a), -60 + 40 * np.sin(a)])
    sec = station(yz)
    sec = Section("station", 0.0, sec.polylines + [rudder], [True, True])
    assert ordered_run(sec.polylines, 1, 0.5 * D) is None
    assert ordered_run(station(yz).polylines, 1, 0.5 * D) is not None


def test_distance_to_base_matches_the_exact_projection():
    rng = np.random.default_rng(4)
    # a bent sheet 1000 x 400 mm: bicubic Bézier, z = bulge in both directions
    gu, gv = np.meshgrid(np.linspace(0, 400, 4), np.linspace(0, 1000, 4), indexing="ij")
    ctrl = np.stack([gu, gv, 40 * np.sin(np.pi * gu / 400) + 30 * np.cos(np.pi * gv / 1000)], axis=-1)
    k = np.array([0, 0, 0, 0, 1, 1, 1, 1.0])
    base = SurfaceArrays(3, 3, k, k, ctrl)
    u, v = rng.uniform(0.05, 0.95, 2000), rng.uniform(0.05, 0.95, 2000)
    n = base.normals(u, v)
    off = rng.uniform(-5, 5, 2000)
    pts = base.evaluate(u, v) + off[:, None] * n
    d, us, vs = distance_to_base(base, pts)
    _, _, exact = project_to_surface(base, pts, us, vs, n_iter=8)
    assert np.abs(exact - np.abs(off)).max() < 1e-3  # the exact projection recovers the offsets
    assert np.abs(d - exact).max() < 0.05
    # 30 mm beyond the edge v = 1, on the surface's continuation: the full distance
    far = base.evaluate(np.array([0.5]), np.array([1.0])) + np.array([0.0, 30.0, 0.0])
    assert distance_to_base(base, far)[0][0] > 25.0


def test_normal_classes_and_components():
    N = np.array([[0.1, 0.9, 0.2], [0, -1, 0], [0.2, 0, -0.9], [0, 0.3, 0.8], [0.9, 0.1, 0], [-1, 0, 0.5]])
    assert normal_classes(N).tolist() == [0, 1, 2, 3, 4, 5]
    rng = np.random.default_rng(1)
    a = np.column_stack([rng.uniform(0, 100, 3000), rng.uniform(0, 100, 3000), np.zeros(3000)])
    b = a + np.array([0.0, 0.0, 20.0])  # a parallel sheet 20 mm away
    lab = voxel_components(np.vstack([a, b]), 3.0)
    assert len(np.unique(lab[:3000])) == 1 and len(np.unique(lab[3000:])) == 1
    assert lab[0] != lab[3000]
    assert len(np.unique(voxel_components(np.vstack([a, b]), 25.0))) == 1


def test_chart_fits_a_graph_over_its_plane():
    rng = np.random.default_rng(2)
    x, z = rng.uniform(-500, 500, 40_000), rng.uniform(-200, 0, 40_000)

    def f(x, z):  # a side: half-breadth y(x, z)
        return 300.0 * (1 - (x / 600.0) ** 2) * (1 - (z / 250.0) ** 2)

    pts = np.column_stack([x, f(x, z) + rng.normal(0, 0.1, x.size), z])
    fit = FitParams()
    g = fit_graph(pts, 0, fit, 30_000, np.random.default_rng(0))
    assert g.u.size == 30_000  # a seeded sample of the points
    (u0, u1), (v0, v1) = g.arrays.domain
    uu, vv = np.meshgrid(np.linspace(u0, u1, 60), np.linspace(v0, v1, 60))
    S = g.arrays.evaluate(uu.ravel(), vv.ravel())
    err = S[:, 1] - f(S[:, 0], S[:, 2])
    assert np.sqrt(np.mean(err**2)) < 0.1 and np.abs(err).max() < 0.5


@pytest.fixture(scope="module")
def wigley_model():
    """model_hull on points sampled from the analytic Wigley mesh (noise 0.2 mm)."""
    V, F = wigley_hull_mesh()
    mesh = Mesh(V, F)
    P = sample_mesh(mesh, 150_000, seed=5)
    surf = WigleySurface()
    g = surf.gradient(P)
    n = g / np.linalg.norm(g, axis=1, keepdims=True)
    P = P + np.random.default_rng(5).normal(0, 0.2, (P.shape[0], 1)) * n
    p = PipelineParams()
    return model_hull(P, n, mesh, p.segmentation, p.sections, p.fitting), P


def test_wigley_sides_are_skinned_and_within_the_bars(wigley_model):
    res, P = wigley_model
    patches = {p.name: p for p in res.patches}
    assert {"port_side", "starboard_side"} <= set(patches)
    assert "deck" not in patches  # an open shell
    surf = WigleySurface()
    for name in ("port_side", "starboard_side"):
        p = patches[name]
        assert p.route == "skinned" and p.converged
        (u0, u1), (v0, v1) = p.arrays.domain
        u, v = np.meshgrid(np.linspace(u0, u1, 100), np.linspace(v0, v1, 100))
        S = p.arrays.evaluate(u.ravel(), v.ravel())
        d = surf.residual(S) / np.linalg.norm(surf.gradient(S), axis=1)
        assert np.sqrt(np.mean(d**2)) <= 0.2 and np.abs(d).max() <= 1.0, name
        lo, hi = res.summary["skinned_x_mm"][name]
        assert lo < -1500 and hi > 1500  # nearly the whole length
    assert res.summary["points_not_covered"] < 0.01 * P.shape[0]
    assert set(res.summary) >= {"length_mm", "beam_mm", "depth_mm", "bulb", "regions",
                                "stations_x_mm", "waterlines_z_mm"}
    assert abs(res.summary["length_mm"] - 4000) < 5 and res.summary["bulb"] is None
    assert len(res.sections["stations"]) == 21 and "offsets" in res.tables


def test_model_hull_refuses_bad_input():
    V, F = wigley_hull_mesh(n_x=41, n_z=11)
    mesh = Mesh(V, F)
    P = sample_mesh(mesh, 2000)
    p = PipelineParams()
    bad = P.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ParameterError):
        model_hull(bad, None, mesh, p.segmentation, p.sections, p.fitting)
    with pytest.raises(ParameterError):
        model_hull(P, np.ones((10, 3)), mesh, p.segmentation, p.sections, p.fitting)


@pytest.mark.parametrize("error", [ParameterError("section 3 runs the other way from section 0"),
                                   FittingError("normal equations are singular"),
                                   np.linalg.LinAlgError("singular matrix")])
def test_a_side_that_cannot_be_skinned_falls_back_to_charts(monkeypatch, error):
    """A skinning failure (as at the Wigley pipeline test of 76edca6) must not fail the
    model: that side's points are fitted as least-squares charts, with a warning."""
    import recon_core.modeling.hull as hull

    V, F = wigley_hull_mesh()
    mesh = Mesh(V, F)
    P = sample_mesh(mesh, 30_000, seed=7)
    surf = WigleySurface()
    g = surf.gradient(P)
    n = g / np.linalg.norm(g, axis=1, keepdims=True)
    calls = []

    def failing(runs, fit):
        calls.append(len(runs))
        if len(calls) == 1:  # the port side
            raise error
        return skin_side(runs, fit)

    monkeypatch.setattr(hull, "skin_side", failing)
    p = PipelineParams()
    res = model_hull(P, n, mesh, p.segmentation, p.sections, p.fitting)
    names = {q.name for q in res.patches}
    assert "port_side" not in names and "starboard_side" in names
    assert any(w.startswith("port_side: not skinned") for w in res.warnings), res.warnings
    # the charts' thin tails (here the keel's knife edge) are left uncovered
    assert res.summary["points_not_covered"] < 0.025 * P.shape[0]
    for q in res.patches:  # the charts that took the port side stand on its points (and
        if q.name != "starboard_side":  # their seam bands, across the knife-edge keel too)
            assert q.rms_mm < 0.3, (q.name, q.rms_mm)
