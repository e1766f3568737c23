"""Chord deviation on scan lines (DESIGN §1, formula (8) corrected): heights, lines,
spike removal on ray-cast grids and simulated scans, simplification."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import griddata

from recon_core.errors import ParameterError
from recon_core.filtering import (
    ScanLines,
    chord_heights,
    estimate_spacing,
    remove_chord_noise,
    simplify_chord,
    sliced_line_sets,
    structured_lines,
)

# --------------------------------------------------------------------------------------
# a ray-cast-like structured scan of analytic surfaces, scanner at the origin looking +x


def ray_grid(n_rows=200, n_cols=300, fov_az=0.6, fov_el=0.4):
    az = np.linspace(-fov_az / 2, fov_az / 2, n_cols)
    el = np.linspace(-fov_el / 2, fov_el / 2, n_rows)
    E, A = np.meshgrid(el, az, indexing="ij")
    u = np.stack([np.cos(E) * np.cos(A), np.cos(E) * np.sin(A), np.sin(E)], -1).reshape(-1, 3)
    row, col = np.meshgrid(np.arange(n_rows), np.arange(n_cols), indexing="ij")
    return u, row.ravel().astype(np.int32), col.ravel().astype(np.int32)


def ray_hit(u, shape, dist=1000.0, R=400.0, a=800.0):
    """Range along unit rays u to a sphere / cylinder (axis z) / saddle in front of the scanner."""
    if shape == "sphere":
        c = np.array([dist + R, 0.0, 0.0])
        uc = u @ c
        disc = uc**2 - c @ c + R * R
        return uc - np.sqrt(np.maximum(disc, 0)), disc > 0
    if shape == "cylinder":
        c = np.array([dist + R, 0.0])
        uxy = u[:, :2]
        A, B, C = (uxy**2).sum(1), -2 * uxy @ c, c @ c - R * R
        disc = B * B - 4 * A * C
        return (-B - np.sqrt(np.maximum(disc, 0))) / (2 * A), disc > 0
    if shape == "saddle":  # x = dist + (y^2 - z^2) / (2a)
        q = (u[:, 1] ** 2 - u[:, 2] ** 2) / (2 * a)
        disc = u[:, 0] ** 2 - 4 * q * dist
        small = np.abs(q) < 1e-12
        t = np.where(
            small,
            dist / u[:, 0],
            (u[:, 0] - np.sqrt(np.maximum(disc, 0))) / np.where(small, 1.0, 2 * q),
        )
        return t, disc > 0
    raise ValueError(shape)


def ray_scan(shape, sigma=0.5, spike_frac=0.01, spike_mm=(5.0, 50.0), drop_frac=0.0, seed=0, **kw):
    """(points, true points, row, col, spike mask): range noise sigma along the ray, spikes of
    +-spike_mm along the ray (10-100 sigma), a fraction of missing returns."""
    rng = np.random.default_rng(seed)
    u, row, col = ray_grid(**{k: v for k, v in kw.items() if k in ("n_rows", "n_cols")})
    t, ok = ray_hit(u, shape)
    keep = ok & (rng.random(t.size) >= drop_frac)
    u, row, col, t = u[keep], row[keep], col[keep], t[keep]
    r = t + rng.normal(0, sigma, t.size)
    spike = rng.random(t.size) < spike_frac
    r[spike] += rng.uniform(*spike_mm, spike.sum()) * rng.choice([-1.0, 1.0], spike.sum())
    return u * r[:, None], u * t[:, None], row, col, spike


def both_lines(row, col):
    return [structured_lines(row, col, "rows"), structured_lines(row, col, "cols")]


# --------------------------------------------------------------------------------------
# the formula


def test_chord_height_is_distance_from_the_chord_not_the_papers_literal_formula():
    # p_i one unit above the chord p_{i-1} p_{i+1} along x: h = 1 exactly
    P = np.array([[0.0, 0, 0], [1.0, 1.0, 0], [4.0, 0, 0]])
    ch = chord_heights(P, np.zeros(3, dtype=np.int64))
    assert ch.h[1] == pytest.approx(1.0, abs=1e-12)
    assert np.isnan(ch.h[0]) and np.isnan(ch.h[2])
    assert ch.chord[1] == pytest.approx(4.0)
    # formula (8) as printed, chord direction p_{i+1} - p_i: 4 / sqrt(10), not the distance
    a, b, c = P
    literal = np.linalg.norm(np.cross(b - a, c - b)) / np.linalg.norm(c - b)
    assert literal == pytest.approx(4 / np.sqrt(10))
    assert abs(literal - ch.h[1]) > 0.2


def test_chord_heights_match_projection_and_respect_line_breaks():
    rng = np.random.default_rng(3)
    P = rng.normal(size=(50, 3)) * 10
    line_id = np.repeat([0, 1, 2, 3], [20, 2, 3, 25])
    ch = chord_heights(P, line_id)
    # brute force: distance from the chord's line by explicit projection
    for i in range(1, 49):
        inner = line_id[i - 1] == line_id[i] == line_id[i + 1]
        assert ch.interior[i] == inner
        if inner:
            d = P[i + 1] - P[i - 1]
            foot = P[i - 1] + d * ((P[i] - P[i - 1]) @ d) / (d @ d)
            assert ch.h[i] == pytest.approx(np.linalg.norm(P[i] - foot), rel=1e-9)
        else:
            assert np.isnan(ch.h[i])
    assert not ch.interior[[0, 19, 20, 21, 22, 24, 25, 49]].any()
    # line of 2 points: no interior, no end test; line of 3: both ends tested
    assert np.isnan(ch.end_h[20:22]).all()
    assert np.isfinite(ch.end_h[[22, 24]]).all()


def test_structured_lines_break_at_missing_returns_and_reject_duplicates():
    row = np.array([0, 0, 0, 0, 0, 1, 1, 1], dtype=np.int32)
    col = np.array([0, 1, 2, 4, 5, 0, 1, 2], dtype=np.int32)  # column 3 of row 0 missing
    perm = np.random.default_rng(0).permutation(8)
    ls = structured_lines(row[perm], col[perm], "rows")
    assert np.array_equal(row[perm][ls.order], [0, 0, 0, 0, 0, 1, 1, 1])
    assert np.array_equal(col[perm][ls.order], [0, 1, 2, 4, 5, 0, 1, 2])
    assert np.array_equal(ls.line_id, [0, 0, 0, 1, 1, 2, 2, 2])
    # a gap of 2 bridged when allowed
    assert structured_lines(row, col, "rows", max_gap=2).n_lines == 2
    cols = structured_lines(row, col, "cols")
    assert cols.n_lines == 5  # columns 0, 1, 2 have two rows each; 4, 5 one
    with pytest.raises(ParameterError, match="duplicate"):
        structured_lines(np.array([0, 0]), np.array([3, 3]))
    with pytest.raises(ParameterError):
        structured_lines(row, col, "diagonal")


def test_restrict_bridges_removed_points():
    row = np.zeros(6, dtype=np.int32)
    col = np.arange(6, dtype=np.int32)
    keep = np.array([1, 1, 0, 1, 1, 1], dtype=bool)
    ls = structured_lines(row, col).restrict(keep)
    assert isinstance(ls, ScanLines)
    assert np.array_equal(ls.order, [0, 1, 2, 3, 4]) and ls.n_lines == 1


# --------------------------------------------------------------------------------------
# spikes


def test_a_single_spike_goes_and_its_neighbours_stay():
    x = 5.0 * np.arange(40)
    P = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])
    P[20, 1] = 6.0  # one spike, 6 mm off a straight line of 5 mm spacing
    # a neighbour's chord ends at the spike: h = 5 * 6 / sqrt(10^2 + 6^2) = 2.57
    ls = [ScanLines(np.arange(40), np.zeros(40, dtype=np.int64), "rows")]
    ch = chord_heights(P, ls[0].line_id)
    eps = 2.0
    # the paper's rule taken literally (h >= eps) would mark the spike and both neighbours
    assert np.flatnonzero(ch.h >= eps).tolist() == [19, 20, 21]
    keep, rep = remove_chord_noise(P, ls, tol_mm=eps)
    assert np.flatnonzero(~keep).tolist() == [20]
    assert rep.n_removed == 1 and rep.params["chord_tol_mm"] == eps


def test_spike_at_a_line_end_is_caught_by_the_end_test():
    x = np.arange(30, dtype=float)
    P = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])
    P[0, 2] = 8.0
    P[29, 2] = -8.0
    ls = [ScanLines(np.arange(30), np.zeros(30, dtype=np.int64), "rows")]
    keep, _ = remove_chord_noise(P, ls, tol_mm=2.0)
    assert np.flatnonzero(~keep).tolist() == [0, 29]


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "saddle"])
@pytest.mark.parametrize("lines", ["structured", "sliced"])
@pytest.mark.parametrize("drop_frac", [0.0, 0.05])
def test_spikes_removed_on_ray_cast_grids(shape, lines, drop_frac):
    """Bar: >= 95 % of the spikes removed, <= 1 % of true surface points removed.
    Range noise sigma 0.5 mm, 1 % spikes of 5-50 mm along the ray, 0 or 5 % missing
    returns; the same data with row/col dropped for the sliced lines."""
    P, _, row, col, spike = ray_scan(shape, drop_frac=drop_frac, seed=1)
    ls = both_lines(row, col) if lines == "structured" else sliced_line_sets(P)
    keep, rep = remove_chord_noise(P, ls)
    caught = (~keep[spike]).mean()
    false = (~keep[~spike]).mean()
    assert caught >= 0.95, (caught, false, rep.params)
    assert false <= 0.01, (caught, false, rep.params)
    assert rep.n_removed == (~keep).sum() and rep.name == "chord_noise"
    assert 1.5 < rep.params["chord_tol_mm"] < 4.5  # about 5 x 1.22 sigma


def test_depth_step_between_surfaces_is_not_noise():
    """A sphere in front of a wall, no spikes: the lines cross a 450 mm depth step; the
    chord guard leaves the step untested, so nearly nothing goes."""
    rng = np.random.default_rng(0)
    u, row, col = ray_grid()
    ts, on_sphere = ray_hit(u, "sphere", dist=1000, R=150)
    t = np.where(on_sphere, ts, 1600.0 / u[:, 0]) + rng.normal(0, 0.5, u.shape[0])
    P = u * t[:, None]
    keep, _ = remove_chord_noise(P, both_lines(row, col))
    assert (~keep).mean() <= 0.001
    keep, _ = remove_chord_noise(P, sliced_line_sets(P))
    assert (~keep).mean() <= 0.002
    assert (~keep[on_sphere]).sum() <= 0.005 * on_sphere.sum()


def test_chord_noise_bad_input():
    P = np.zeros((5, 3))
    ls = [ScanLines(np.arange(5), np.zeros(5, dtype=np.int64), "rows")]
    with pytest.raises(ParameterError):
        remove_chord_noise(P, [])
    with pytest.raises(ParameterError):
        remove_chord_noise(P, ls, tol_mm=-1.0)
    with pytest.raises(ParameterError):
        remove_chord_noise(P[:3], ls)  # lines index past the points
    with pytest.raises(ParameterError):
        remove_chord_noise(np.full((5, 3), np.nan), ls)


# --------------------------------------------------------------------------------------
# simulated scans (recon_core.synthetic): Wigley hull and propeller, 5 stations each


@pytest.fixture(scope="module")
def simulated():
    syn = pytest.importorskip("recon_core.synthetic")
    out = {}
    V, F, st = syn.hull_scan_setup(n_views=5, seed=0)
    out["hull"] = syn.simulate_scans(V, F, st, points_per_view=100_000, seed=0)
    V, F, st = syn.propeller_scan_setup(n_views=5, seed=0)
    out["propeller"] = syn.simulate_scans(V, F, st, points_per_view=100_000, seed=0)
    return out


@pytest.mark.parametrize("obj", ["hull", "propeller"])
def test_spikes_removed_on_simulated_scans_structured(simulated, obj):
    """Bar per view: >= 95 % of the injected outliers (+-2.5 ... 25 mm along the ray),
    <= 1 % of the true points. Measured: hull caught 96.5-98.1 %, false 0.07-0.35 %;
    propeller 97.1-97.9 %, false 0.03-0.21 %."""
    for scan in simulated[obj]:
        v, m = scan.view, scan.outlier_mask
        keep, _ = remove_chord_noise(v.points, both_lines(v.row, v.col))
        assert (~keep[m]).mean() >= 0.95, (v.name, (~keep[m]).mean())
        assert (~keep[~m]).mean() <= 0.01, (v.name, (~keep[~m]).mean())


@pytest.mark.slow
@pytest.mark.xfail(
    reason="sliced lines (row/col dropped) on simulated scans, measured per view: hull caught "
    "91.7-96.9 %, false 0.10-0.12 % except station 4 (under the keel, looking up near the "
    "scan's pole) 3.8 %; propeller caught 92.2-96.1 %, false 0.2-1.6 %. Outliers moved "
    "along grazing rays stay near the surface; the scan order is what shows them.",
    strict=False,
)
@pytest.mark.parametrize("obj", ["hull", "propeller"])
def test_spikes_removed_on_simulated_scans_sliced(simulated, obj):
    for scan in simulated[obj]:
        v, m = scan.view, scan.outlier_mask
        keep, _ = remove_chord_noise(v.points, sliced_line_sets(v.points))
        assert (~keep[m]).mean() >= 0.95, (v.name, (~keep[m]).mean())
        assert (~keep[~m]).mean() <= 0.01, (v.name, (~keep[~m]).mean())


# --------------------------------------------------------------------------------------
# simplification


def plane_cylinder_scan(spacing=2.0, R=20.0, sigma=0.01, seed=0):
    """Height field z(x): a plane for x < 0 joined tangentially to a cylinder of radius R
    (axis along y) for 0 <= x <= R sin 70°; grid rows along x, columns along y."""
    xs = np.arange(-120.0, R * np.sin(np.radians(70)), spacing)
    ys = np.arange(0.0, 120.0, spacing)
    X, Y = np.meshgrid(xs, ys)

    def z_true(x):
        xc = np.clip(x, 0.0, None)
        return np.where(x < 0, 0.0, R - np.sqrt(R * R - xc * xc))

    Z = z_true(X) + np.random.default_rng(seed).normal(0, sigma, X.shape)
    row, col = np.meshgrid(np.arange(ys.size), np.arange(xs.size), indexing="ij")
    P = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    return P, row.ravel(), col.ravel(), z_true


@pytest.mark.parametrize("lines", ["structured", "sliced"])
def test_simplification_thins_flat_keeps_curved_within_tolerance(lines):
    """Bar: flat points drop >= 50 %, the curved region keeps >= 90 %, and the surface
    interpolated from the kept points stays within the tolerance of the true one."""
    tol = 0.2
    P, row, col, z_true = plane_cylinder_scan()
    ls = both_lines(row, col) if lines == "structured" else sliced_line_sets(P, 2.0)
    keep, rep = simplify_chord(P, ls, tol_mm=tol, ratio=0.2, max_spacing_mm=6 * 2.0)
    flat, curved = P[:, 0] < -2.0, P[:, 0] > 0.0
    assert (~keep[flat]).mean() >= 0.5
    assert keep[curved].mean() >= 0.9
    assert rep.params["reduction"] == pytest.approx((~keep).mean())
    z = griddata(P[keep, :2], P[keep, 2], P[:, :2], method="linear")
    err = np.abs(z - z_true(P[:, 0]))
    assert np.nanmax(err) <= tol
    assert np.isnan(err).mean() < 0.01  # the kept hull covers the domain (line ends stay)


def test_simplification_never_drops_two_neighbours_in_one_pass():
    x = np.arange(100, dtype=float)
    P = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])  # straight, h = 0
    ls = [ScanLines(np.arange(100), np.zeros(100, dtype=np.int64), "rows")]
    keep, rep = simplify_chord(P, ls, tol_mm=1.0, max_spacing_mm=np.inf, max_passes=1)
    dropped = np.flatnonzero(~keep)
    assert dropped.size >= 33 and np.diff(dropped).min() >= 2
    assert keep[0] and keep[-1]
    # with the chord cap the kept points stay at most 4 apart, over as many passes as needed
    keep, _ = simplify_chord(P, ls, tol_mm=1.0, max_spacing_mm=4.0, max_passes=20)
    kept = np.flatnonzero(keep)
    assert np.diff(kept).max() <= 4 and kept.size <= 100 / 2


def test_spacing_estimate_on_a_grid():
    g = np.stack(np.meshgrid(np.arange(50.0), np.arange(40.0)), -1).reshape(-1, 2) * 1.5
    P = np.column_stack([g, np.zeros(len(g))])
    assert estimate_spacing(P) == pytest.approx(1.5)
    with pytest.raises(ParameterError):
        estimate_spacing(np.zeros((10, 3)))
