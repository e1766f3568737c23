"""Outliers, voxel thinning, normals, bilateral filter, the per-view / merged chains and
FilterParams; cross-checked against Open3D where it has the same operation."""

from __future__ import annotations

from dataclasses import replace

import annotated_types
import numpy as np
import open3d as o3d
import pydantic
import pytest

from recon_core.errors import ParameterError
from recon_core.filtering import (
    bilateral_filter,
    estimate_normals,
    filter_merged,
    filter_view,
    radius_outliers,
    statistical_outliers,
    voxel_keys,
    voxel_thin,
)
from recon_core.params.filtering import FilterParams
from recon_core.params.meshing import MeshParams
from recon_core.types import View, invert_rigid
from tests.core.test_filtering_chord import ray_scan


def _o3d_keep(P, ind):
    keep = np.zeros(len(P), dtype=bool)
    keep[np.asarray(ind, dtype=int)] = True
    return keep


@pytest.fixture(scope="module")
def blob():
    rng = np.random.default_rng(0)
    P = rng.normal(size=(20_000, 3))
    P[:200] *= 8.0
    return P


@pytest.mark.parametrize("k, ratio", [(8, 2.0), (16, 1.0), (30, 3.0)])
def test_statistical_outliers_match_open3d(blob, k, ratio):
    keep, rep = statistical_outliers(blob, k, ratio)
    _, ind = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(blob)).remove_statistical_outlier(
        k, ratio
    )
    assert np.array_equal(keep, _o3d_keep(blob, ind))
    assert rep.n_removed == (~keep).sum() > 0 and rep.name == "statistical_outliers"


@pytest.mark.parametrize("m, r", [(5, 0.3), (2, 0.15)])
def test_radius_outliers_match_open3d(blob, m, r):
    keep, rep = radius_outliers(blob, r, m)
    _, ind = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(blob)).remove_radius_outlier(m, r)
    assert np.array_equal(keep, _o3d_keep(blob, ind))
    assert rep.params == {"radius_mm": r, "min_neighbors": m}


def test_statistical_outliers_remove_points_floating_off_a_plane():
    rng = np.random.default_rng(1)
    g = np.stack(np.meshgrid(np.arange(150.0), np.arange(150.0)), -1).reshape(-1, 2)
    P = np.column_stack([g, rng.normal(0, 0.05, len(g))])
    out = rng.choice(len(P), 200, replace=False)
    # far off (20-200 mm): nearer ones inflate the std and are left to the chord test
    P[out, 2] += rng.uniform(20, 200, 200) * rng.choice([-1, 1], 200)
    keep, _ = statistical_outliers(P, 16, 3.0)
    is_out = np.zeros(len(P), dtype=bool)
    is_out[out] = True
    assert (~keep[is_out]).mean() >= 0.99
    assert (~keep[~is_out]).mean() <= 0.01


def test_local_statistical_test_keeps_the_sparse_end_of_a_scan():
    """A ray-cast cylinder: the spacing grows towards the grazing side. The global test
    (PCL / Open3D) cuts that side once the outliers no longer inflate the std; the local
    one keeps it and still removes isolated points floating 10-50 mm off the surface.
    (Not tested here, and not caught by the local test: a cluster of outliers that are
    each other's neighbours.)"""
    P, _, _, _, _ = ray_scan("cylinder", spike_frac=0.0, seed=7)
    rng = np.random.default_rng(7)
    far = rng.choice(len(P), 50, replace=False)
    P = P.copy()
    normal = P[far] - np.array([1400.0, 0.0, 0.0])  # the cylinder's axis: z through x = 1400
    normal[:, 2] = 0.0
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    P[far] += normal * (rng.uniform(10, 50, 50) * rng.choice([-1, 1], 50))[:, None]
    good = np.ones(len(P), dtype=bool)
    good[far] = False
    keep_l, rep = statistical_outliers(P, 16, 3.0, local=True)
    # measured: 48 of 50 (the two kept sit 10-12 mm off where the spacing is 5-8 mm)
    assert (~keep_l[far]).mean() >= 0.95 and (~keep_l[good]).mean() <= 0.002
    assert rep.params["local"] and rep.params["limit"] >= 2.0
    keep_g, _ = statistical_outliers(P[good], 16, 3.0)  # outliers gone: the global test
    keep_lg, _ = statistical_outliers(P[good], 16, 3.0, local=True)
    assert (~keep_g).mean() > 0.01 and (~keep_lg).mean() <= 0.002


def test_outlier_parameters_are_checked(blob):
    with pytest.raises(ParameterError):
        statistical_outliers(blob, 1, 2.0)
    with pytest.raises(ParameterError):
        radius_outliers(blob, 0.0, 3)
    with pytest.raises(ParameterError):
        statistical_outliers(np.zeros((4, 2)))


def test_voxel_thinning_matches_open3d_and_keeps_the_point_nearest_the_voxel_mean():
    rng = np.random.default_rng(2)
    P = rng.uniform(0, 50, size=(30_000, 3))
    idx, rep = voxel_thin(P, 2.5)
    down = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P)).voxel_down_sample(2.5)
    assert idx.size == len(down.points) == rep.n_out
    assert np.all(np.diff(idx) > 0)
    keys = voxel_keys(P, 2.5, origin=P.min(axis=0) - 1.25)
    assert np.unique(keys[idx]).size == idx.size  # one per voxel
    # brute force on a few voxels: the kept point is the one nearest the voxel's mean
    for key in np.unique(keys)[:: max(1, idx.size // 40)]:
        members = np.flatnonzero(keys == key)
        mean = P[members].mean(axis=0)
        nearest = members[np.argmin(((P[members] - mean) ** 2).sum(1))]
        assert nearest in set(idx.tolist())
    with pytest.raises(ParameterError):
        voxel_thin(P, 0.0)


def test_normals_face_the_scanner():
    P, _, _, _, _ = ray_scan("sphere", sigma=0.1, spike_frac=0.0)
    N = estimate_normals(P, 20, towards=np.zeros(3))
    assert (np.einsum("ij,ij->i", N, -P) > 0).all()
    # against the sphere's true normals (centre (1400, 0, 0)), facing out, towards the origin
    true = P - np.array([1400.0, 0, 0])
    true /= np.linalg.norm(true, axis=1, keepdims=True)
    assert np.median(np.einsum("ij,ij->i", N, true)) > 0.999


def sphere_cap(n=60_000, R=150.0, sigma=0.5, seed=0, cap_deg=60.0):
    rng = np.random.default_rng(seed)
    z = rng.uniform(np.cos(np.radians(cap_deg)), 1, n)
    phi = rng.uniform(0, 2 * np.pi, n)
    U = np.column_stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z])
    return U * (R + rng.normal(0, sigma, n))[:, None], U, z


def test_bilateral_filter_reduces_noise_without_shrinking_a_sphere():
    """Bar: noise RMS to the true sphere down by >= 30 %, the radius not shrunk by more
    than 0.2 sigma. Measured: RMS 0.50 -> 0.18 mm, mean radial shift -0.01 mm."""
    R, sigma = 150.0, 0.5
    P, _, z = sphere_cap(R=R, sigma=sigma)
    N = estimate_normals(P, 20, towards=np.zeros(3))
    Q, rep = bilateral_filter(P, N)
    inner = z > np.cos(np.radians(50))  # away from the cap's open rim
    before = np.linalg.norm(P, axis=1)[inner] - R
    after = np.linalg.norm(Q, axis=1)[inner] - R
    rms_b, rms_a = np.sqrt(np.mean(before**2)), np.sqrt(np.mean(after**2))
    assert rms_a <= 0.7 * rms_b, (rms_b, rms_a)
    assert abs(after.mean()) <= 0.2 * sigma
    assert rep.n_removed == 0 and rep.params["sigma_n_mm"] > 0
    assert 0.3 < rep.params["noise_scale_mm"] < 0.7  # the estimated scale is about sigma
    # the sign of the normals does not matter
    Q1, _ = bilateral_filter(P[:5000], N[:5000])
    Q2, _ = bilateral_filter(P[:5000], -N[:5000])
    assert np.allclose(Q1, Q2)


def test_bilateral_filter_checks_its_input():
    P, U, _ = sphere_cap(n=2000)
    with pytest.raises(ParameterError):
        bilateral_filter(P, U[:-1])
    with pytest.raises(ParameterError):
        bilateral_filter(P, np.zeros_like(U))
    with pytest.raises(ParameterError):
        bilateral_filter(P, U, sigma_d_mm=-1.0)


def _indexed_view(P, row=None, col=None):
    """A view whose intensity is the point index, so removals can be traced."""
    return View(name="v", points=P, intensity=np.arange(len(P), dtype=np.float64), row=row, col=col)


@pytest.mark.parametrize("structured", [True, False])
def test_filter_view_chains_steps_and_keeps_attributes_aligned(structured):
    P, _, row, col, spike = ray_scan("cylinder", seed=4)
    rng = np.random.default_rng(4)
    far = rng.choice(np.flatnonzero(~spike), 50, replace=False)
    P = P.copy()
    P[far] += rng.normal(0, 200.0, (50, 3))  # gross outliers for the statistical step
    bad = spike.copy()
    bad[far] = True
    view = _indexed_view(P, row, col) if structured else _indexed_view(P)
    out, reports = filter_view(view)
    assert [r.name for r in reports] == ["chord_noise", "statistical_outliers", "normals"]
    kept = out.intensity.astype(int)
    assert np.array_equal(out.points, P[kept])
    if structured:
        assert np.array_equal(out.row, row[kept]) and np.array_equal(out.col, col[kept])
    assert sum(r.n_removed for r in reports) == len(P) - len(out)
    removed = np.ones(len(P), dtype=bool)
    removed[kept] = False
    assert removed[bad].mean() >= 0.95
    assert removed[~bad].mean() <= 0.01
    assert (np.einsum("ij,ij->i", out.normals, -out.points) > 0).all()


def test_filter_view_on_a_simulated_scan_in_a_shifted_frame():
    """A simulated hull station (its frame has the scanner at the origin), then moved so
    that the scanner is not: with its position in the view's meta, outliers go (bars as
    for the chord step) and the estimated normals face the scanner like the true ones."""
    syn = pytest.importorskip("recon_core.synthetic")
    V, F, st = syn.hull_scan_setup(n_views=3, seed=1)
    scan = syn.simulate_scans(V, F, st, points_per_view=30_000, seed=1, with_normals=True)[0]
    v = scan.view
    scanner = (invert_rigid(scan.T_world_view) @ np.r_[scan.station_world, 1.0])[:3]
    shift = np.array([3000.0, -2000.0, 500.0])
    view = replace(
        v,
        points=v.points + shift,
        normals=None,
        intensity=np.arange(len(v), dtype=float),
        meta={**v.meta, "scanner_position_mm": scanner + shift},
    )
    out, reports = filter_view(view)
    kept = out.intensity.astype(int)
    removed = np.ones(len(v), dtype=bool)
    removed[kept] = False
    m = scan.outlier_mask
    assert removed[m].mean() >= 0.95 and removed[~m].mean() <= 0.01
    agree = np.einsum("ij,ij->i", out.normals, v.normals[kept])
    assert (agree > 0).mean() >= 0.99 and np.median(agree) > 0.99
    assert reports[-1].params["towards_mm"] == pytest.approx((scanner + shift).tolist())
    # the meta is what made it right: facing the frame's origin instead flips many
    wrong, _ = filter_view(view, scanner_position_mm=np.zeros(3))
    assert (np.einsum("ij,ij->i", wrong.normals, v.normals[kept]) < 0).mean() > 0.05


def test_filter_view_with_simplification_and_radius_outliers():
    P, _, row, col, _ = ray_scan("saddle", sigma=0.05, spike_frac=0.0, seed=5)
    params = FilterParams(
        simplify=True, simplify_tol_mm=1.0, radius_outliers=True, estimate_normals=False
    )
    out, reports = filter_view(_indexed_view(P, row, col), params)
    names = [r.name for r in reports]
    assert names == ["chord_noise", "statistical_outliers", "radius_outliers", "chord_simplify"]
    simp = reports[-1]
    assert simp.n_removed > 0.3 * simp.n_in and out.normals is None
    assert np.array_equal(out.points, P[out.intensity.astype(int)])


def test_filter_view_rejects_row_lines_without_rows():
    P, *_ = ray_scan("sphere", spike_frac=0.0)
    with pytest.raises(ParameterError, match="row/col"):
        filter_view(_indexed_view(P), FilterParams(chord_lines="rows"))
    with pytest.raises(ParameterError):
        filter_view(_indexed_view(P), scanner_position_mm=np.array([0.0, np.nan, 0.0]))


def test_filter_merged_thins_and_smooths_with_normals_following():
    R, sigma = 150.0, 0.5
    P, U, z = sphere_cap(R=R, sigma=sigma, seed=6)
    pts, nrm, reports = filter_merged(P, U, FilterParams(voxel_mm=2.0))
    assert [r.name for r in reports] == ["voxel_thinning", "bilateral"]
    assert reports[0].n_removed > 0 and len(pts) == reports[0].n_out == len(nrm)
    # the kept normals are the input's (exact radial unit vectors of the kept points' rays)
    radial = pts / np.linalg.norm(pts, axis=1, keepdims=True)
    assert np.median(np.einsum("ij,ij->i", radial, nrm)) > 1 - 1e-9
    r_after = np.linalg.norm(pts, axis=1) - R
    assert np.sqrt(np.mean(r_after**2)) < 0.7 * sigma
    # without normals they are estimated (unoriented) and reported
    _, nrm2, reports2 = filter_merged(P[:5000], None)
    assert [r.name for r in reports2] == ["normals", "bilateral"] and nrm2.shape == (5000, 3)


def _numeric_bounds_ok(field) -> bool:
    kinds = (annotated_types.Ge, annotated_types.Gt, annotated_types.Le, annotated_types.Lt)
    return any(isinstance(m, kinds) for m in field.metadata)


@pytest.mark.parametrize("model", [FilterParams, MeshParams])
def test_params_have_defaults_descriptions_and_ranges(model):
    inst = model()
    for name, field in model.model_fields.items():
        assert not field.is_required(), name
        assert field.description, name
        value = getattr(inst, name)
        if (
            isinstance(value, (int, float))
            and not isinstance(value, bool)
            or field.annotation
            in (
                int | None,
                float | None,
            )
        ):
            assert _numeric_bounds_ok(field), f"{model.__name__}.{name} has no range"
    with pytest.raises(pydantic.ValidationError):
        model(not_a_field=1)


def test_params_reject_out_of_range():
    with pytest.raises(pydantic.ValidationError):
        FilterParams(chord_tol_mm=-1.0)
    with pytest.raises(pydantic.ValidationError):
        FilterParams(simplify_ratio=1.5)
    with pytest.raises(pydantic.ValidationError):
        MeshParams(depth=30)
    with pytest.raises(pydantic.ValidationError):
        MeshParams(depth_min=10, depth_max=8)
    with pytest.raises(pydantic.ValidationError):
        MeshParams(taubin_lambda=0.6, taubin_mu=-0.5)


def test_filter_view_on_a_real_structured_scan(shared_data):
    """The libE57 'pumpA' terrestrial scan (real, 1074 x 345 grid, ranges 2-5.4 m, in the
    scanner's frame): no ground truth, so the checks are bounds. Measured: chord 2.3 %
    (mostly mixed pixels on pipe edges, ε about 13 mm), local statistical 0.4 %."""
    from recon_core.io import read_scan

    path = shared_data / "e57_samples" / "pye57" / "pumpAVisualReferenceImage.e57"
    view = read_scan(path)[0]
    assert view.is_structured
    out, reports = filter_view(view)
    by_name = {r.name: r for r in reports}
    assert 0.001 < by_name["chord_noise"].removed_fraction < 0.05
    assert by_name["statistical_outliers"].removed_fraction < 0.02
    assert 1.0 < by_name["chord_noise"].params["chord_tol_mm"] < 50.0
    assert (np.einsum("ij,ij->i", out.normals, -out.points) > 0).all()
    assert len(out) == len(view) - sum(r.n_removed for r in reports)
