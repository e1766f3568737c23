"""The propeller model from sparse scans (the demo's 5 stations × 20 000 points, no poses).

Ground truth from the simulator: the hub is the cylinder r = 25 mm about the x axis of
the design frame, and the Z blades are one design turned by 2π/Z.

* A hub seen over part of its turn only: the fit follows its base cylinder where no
  station saw it (the plate's chord across the gap sagged the demo hub by 11 mm).
* A blade whose root sections the mesh lacks takes them from the other blades, so its
  root points are not left to the hub (which then read +1 mm biased, 80 % within ±1 mm).
"""

import json

import numpy as np
import pytest

from recon_core import synthetic as syn
from recon_core.fitting import CylinderBase, fit_surface
from recon_core.fitting.evaluate import surface_eval
from recon_core.modeling.propeller import (
    HUB_SMOOTHING,
    fill_from_other_blades,
    orient_blade_loops,
)
from recon_core.sections import blade_loops
from recon_core.types import Mesh, invert_rigid, transform_points


def _cylinder_cloud(theta_lo_deg, theta_hi_deg, radius, sigma, n=8000, seed=0):
    rng = np.random.default_rng(seed)
    th = rng.uniform(np.radians(theta_lo_deg), np.radians(theta_hi_deg), n)
    x = rng.uniform(-27.0, 27.0, n)
    r = radius + rng.normal(0.0, sigma, n)
    return np.stack([x, r * np.cos(th), r * np.sin(th)], 1)


def _radial_error(fit, radius):
    u, v = np.meshgrid(np.linspace(0, 1, 180), np.linspace(0, 1, 40), indexing="ij")
    S = surface_eval(fit.arrays, u.ravel(), v.ravel())[:, 0]
    return np.hypot(S[:, 1], S[:, 2]) - radius


BASE = CylinderBase(axis_point=np.zeros(3), axis_dir=np.array([1.0, 0.0, 0.0]), radius=25.0,
                    ref_dir=np.array([0.0, 1.0, 0.0]))


def test_hub_fit_follows_its_base_cylinder_across_an_unseen_sector():
    # 190 deg seen, σ 0.2 mm: the plate alone bridges the other 170 deg by its chord
    pts = _cylinder_cloud(-80.0, 110.0, 25.0, 0.2)
    f = fit_surface(pts, base=BASE, periodic_u=True, n_ctrl_u=12, n_ctrl_v=8, tol_mm=0.5,
                    smoothing=HUB_SMOOTHING, base_prior=True)
    e = _radial_error(f, 25.0)
    assert np.abs(e).max() < 0.15, (e.min(), e.max())
    assert abs(e.mean()) < 0.02, e.mean()


def test_hub_prior_does_not_hold_the_data_to_the_base():
    # the data 0.3 mm outside the base all the way round: the fit is the data's
    pts = _cylinder_cloud(-180.0, 180.0, 25.3, 0.2, seed=1)
    f = fit_surface(pts, base=BASE, periodic_u=True, n_ctrl_u=12, n_ctrl_v=8, tol_mm=0.5,
                    smoothing=HUB_SMOOTHING, base_prior=True)
    e = _radial_error(f, 25.3)
    assert abs(e.mean()) < 0.01 and np.abs(e).max() < 0.1, (e.mean(), np.abs(e).max())


def test_missing_root_sections_are_taken_from_the_other_blades():
    design = syn.default_propeller()
    V, F = syn.propeller_mesh(design)
    T = np.eye(4)
    R, z = design.radius_mm, design.blade_count
    radii = np.linspace(0.22, 0.97, 8)
    loops, _ = blade_loops(Mesh(V, F), T, z, R, radii, 40)
    loops = np.stack([orient_blade_loops(loops[k], T) for k in range(z)])
    assert not np.isnan(loops).any()
    holed = loops.copy()
    holed[2, :3] = np.nan  # blade 2's root: one-sided / empty in the mesh
    holed[1, :2] = np.nan
    filled, taken = fill_from_other_blades(holed, T)
    assert taken[2] == [0, 1, 2] and taken[1] == [0, 1] and taken[0] == taken[3] == []
    # the blades are one design: the donated loops are the blade's own
    err = np.linalg.norm(filled - loops, axis=-1)
    assert err.max() < 0.2, err.max()


def _flat_patch(n=10, size=100.0):
    from recon_core.bspline import SurfaceArrays

    g = np.linspace(0.0, size, n)
    ctrl = np.stack([*np.meshgrid(g, g, indexing="ij"), np.zeros((n, n))], axis=-1)
    k = np.concatenate([np.zeros(4), np.linspace(0, 1, n - 2)[1:-1], np.ones(4)])
    return SurfaceArrays(3, 3, k, k, ctrl)


def test_refit_moves_a_surface_onto_its_points_and_keeps_it_where_there_are_none():
    from recon_core.fitting.refit import refit_surface

    base = _flat_patch()
    rng = np.random.default_rng(0)
    xy = rng.uniform([2.0, 2.0], [45.0, 98.0], (6000, 2))  # points over x < 45 only
    pts = np.column_stack([xy, 0.8 + rng.normal(0.0, 0.1, len(xy))])  # 0.8 mm off
    f = refit_surface(base, pts)
    u, v = np.meshgrid(np.linspace(0, 1, 60), np.linspace(0, 1, 60), indexing="ij")
    S = surface_eval(f.arrays, u.ravel(), v.ravel())[:, 0]
    seen = (S[:, 0] > 5) & (S[:, 0] < 40) & (S[:, 1] > 5) & (S[:, 1] < 95)
    far = S[:, 0] > 75
    assert np.abs(S[seen, 2] - 0.8).max() < 0.1, np.abs(S[seen, 2] - 0.8).max()
    assert np.abs(S[far, 2]).max() < 0.15, np.abs(S[far, 2]).max()
    assert f.rms_mm < 0.12


def test_frame_direction_from_the_camber_when_the_noses_do_not_tell():
    from recon_core.sections.propeller import x_points_upstream

    class Sec:  # the two cues of a section: its mean camber sign and its LE guess
        def __init__(self, cam, up):
            self.mean_camber_mm, self.le_upstream = cam, up

    coin = [Sec(1.2, i % 2 == 0) for i in range(40)]  # noses: a coin toss
    assert not x_points_upstream(coin)
    assert x_points_upstream([Sec(-s.mean_camber_mm, s.le_upstream) for s in coin])
    flat = [Sec(0.01 * (-1) ** i, i % 4 != 0) for i in range(40)]  # uncambered: noses
    assert not x_points_upstream(flat)


@pytest.fixture(scope="module")
def sparse_demo_job(tmp_path_factory):
    from hullscan.samples import simulate_sample
    from recon_core.params import PipelineParams
    from recon_core.pipeline import Workspace, run_pipeline

    root = tmp_path_factory.mktemp("sparse_prop")
    files = simulate_sample("propeller", root / "scans", n_views=5, points_per_view=20_000,
                            seed=0)
    ws = Workspace(root / "job")
    for f in files:
        if f.suffix == ".ply":
            ws.add_input(f.name, f, copy=False)
    run_pipeline(ws, PipelineParams.model_validate({"object": {"kind": "propeller"}}))
    return root, ws


@pytest.mark.slow
def test_sparse_demo_hub_is_within_the_noise(sparse_demo_job):
    _, ws = sparse_demo_job
    hub = ws.read_json("deviation.json")["per_patch"]["hub"]
    assert abs(hub["mean_mm"]) < 0.1, hub
    assert hub["within_tolerance"] >= 0.94, hub


@pytest.mark.slow
def test_sparse_demo_hub_surface_on_the_true_cylinder(sparse_demo_job):
    from recon_core.pipeline.fit import load_patches

    root, ws = sparse_demo_job
    gt = json.loads((root / "scans" / "ground_truth.json").read_text())
    reg = ws.read_json("work/register/registration.json")
    r = int(reg["reference"])
    T_true_est = (np.asarray(gt["views"][r]["T_world_view"])
                  @ invert_rigid(np.asarray(reg["views"][r]["T_world_view"])))
    hub = dict(load_patches(ws))["hub"]
    u, v = np.meshgrid(np.linspace(0, 1, 180), np.linspace(0, 1, 40), indexing="ij")
    S = transform_points(T_true_est, surface_eval(hub, u.ravel(), v.ravel())[:, 0])
    e = np.hypot(S[:, 1], S[:, 2]) - syn.default_propeller().hub_radius_mm
    assert np.abs(e).max() < 0.3, (e.min(), e.max())


@pytest.mark.slow
def test_sparse_demo_passes_inspection_on_every_patch(sparse_demo_job):
    _, ws = sparse_demo_job
    dev = ws.read_json("deviation.json")
    assert dev["stats"]["within_tolerance"] >= 0.95, dev["stats"]
    per = dev["per_patch"]
    assert sorted(per) == ["blade_0", "blade_1", "blade_2", "blade_3", "hub"], sorted(per)
    for name, st in per.items():
        assert st["within_tolerance"] >= 0.93 and abs(st["mean_mm"]) < 0.15, (name, st)
