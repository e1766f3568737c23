"""Deviation pictures (z-buffered raster, PNGs) and the per-point PLY."""

import json

import numpy as np
import pytest

from recon_core.deviation import (
    deviation_report,
    plot_deviation_histogram,
    rasterize_deviation,
    read_deviation_ply,
    render_deviation_picture,
    write_deviation_outputs,
    write_deviation_ply,
)
from recon_core.deviation.pictures import view_basis
from recon_core.errors import ParameterError
from recon_core.params.deviation import DeviationParams
from tests.core.test_deviation_project import bilinear


def test_default_view_is_along_the_axis_of_least_extent():
    rng = np.random.default_rng(31)
    P = rng.normal(size=(50_000, 3)) * [3000, 800, 40]
    R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    basis = view_basis(P @ R.T)
    assert abs(basis[2] @ R[:, 2]) > 0.999  # towards the viewer: least extent
    assert abs(basis[0] @ R[:, 0]) > 0.999  # image x: largest extent
    assert np.linalg.det(basis) == pytest.approx(1.0)
    given = view_basis(P, np.array([0.0, -1.0, 0.0]))
    np.testing.assert_allclose(given[2], [0, 1, 0], atol=1e-12)


def test_zbuffer_shows_the_front_surface_unbiased():
    """Two plates 500 mm apart seen from above: only the top one shows; its noise is
    zero-mean and the picture stays zero-mean (the front point alone would be biased);
    a region raised by +3 mm shows as such."""
    rng = np.random.default_rng(32)
    n = 500_000
    x, y = rng.uniform(0, 2000, n), rng.uniform(0, 1000, n)
    top = np.r_[np.ones(400_000, bool), np.zeros(n - 400_000, bool)]  # ~5 points a pixel
    dev = rng.normal(0, 1.0, n) + np.where(x > 1500, 3.0, 0.0)
    z = np.where(top, 500.0, 0.0) + dev
    dev = np.where(top, dev, -9.0)  # the hidden plate would show dark blue
    img = rasterize_deviation(
        np.stack([x, y, z], 1),
        dev,
        view_direction=np.array([0, 0, -1.0]),
        width_px=400,
        height_px=200,
        color_range_mm=(-4, 4),
    )
    px = img.deviation_px
    assert img.rgba.shape[:2] == px.shape and 390 <= px.shape[1] <= 400 and px.shape[0] <= 200
    shown = px[np.isfinite(px)]
    # the hidden plate shows only through the rare pixels the top plate's points miss
    assert np.mean(shown < -8.0) < 0.015
    cols = np.linspace(0, 2000, px.shape[1])
    flat = px[:, cols < 1400]
    raised = px[:, cols > 1600]
    flat, raised = flat[flat > -8], raised[raised > -8]
    assert abs(np.mean(flat)) < 0.05 and np.mean(raised) == pytest.approx(3.0, abs=0.05)
    assert img.pixels_drawn == np.isfinite(px).sum() > 0.95 * px.size


def test_pngs_are_written(tmp_path):
    import matplotlib.image as mpimg

    rng = np.random.default_rng(33)
    P = np.stack(
        [rng.uniform(0, 1000, 20_000), rng.uniform(0, 600, 20_000), rng.normal(0, 1, 20_000)], 1
    )
    img = render_deviation_picture(tmp_path / "dev.png", P, P[:, 2], width_px=500, height_px=300)
    pic = mpimg.imread(tmp_path / "dev.png")
    assert pic.shape[0] > 300 and pic.shape[1] > 500  # image plus axes and colour bar
    lo, hi = img.color_range_mm
    assert lo == -hi and hi == pytest.approx(np.abs(np.percentile(P[:, 2], [1, 99])).max())
    plate = bilinear([0, 0, 0], [1000, 0, 0], [0, 600, 0], [1000, 600, 0])
    rep = deviation_report(P, [("plate", plate)], DeviationParams(tolerance_mm=1.0))
    plot_deviation_histogram(tmp_path / "hist.png", rep.stats)
    assert mpimg.imread(tmp_path / "hist.png").shape[:2] == (450, 800)
    with pytest.raises(ParameterError):
        render_deviation_picture(tmp_path / "x.png", P, P[:, 2], colormap="no_such_map")


def test_ply_roundtrip_and_open3d_reads_the_field(tmp_path):
    import open3d as o3d

    rng = np.random.default_rng(34)
    P = rng.normal(size=(1000, 3)) * 1e5
    d = rng.normal(size=1000)
    path = tmp_path / "dev.ply"
    write_deviation_ply(path, P, d)
    P2, d2 = read_deviation_ply(path)
    np.testing.assert_array_equal(P2, P)
    np.testing.assert_array_equal(d2, d)
    pc = o3d.t.io.read_point_cloud(str(path))
    np.testing.assert_allclose(pc.point.positions.numpy(), P)
    np.testing.assert_allclose(pc.point["deviation"].numpy().ravel(), d)
    with pytest.raises(ParameterError):
        write_deviation_ply(path, P, d[:-1])


def test_all_outputs_of_a_report(tmp_path):
    rng = np.random.default_rng(35)
    plate = bilinear([0, 0, 0], [1000, 0, 0], [0, 600, 0], [1000, 600, 0])
    P = np.stack(
        [rng.uniform(-100, 1000, 5000), rng.uniform(0, 600, 5000), rng.normal(0, 0.5, 5000)], 1
    )
    params = DeviationParams(image_width_px=400, image_height_px=300)
    rep = deviation_report(P, [("plate", plate)], params)
    assert rep.outside_count == np.count_nonzero(P[:, 0] < -1.0)
    paths = write_deviation_outputs(tmp_path / "out", P, rep, params)
    doc = json.loads(paths["json"].read_text())
    assert doc["params"]["image_width_px"] == 400 and doc["outside_count"] == rep.outside_count
    _, d = read_deviation_ply(paths["ply"])
    np.testing.assert_array_equal(d, rep.distances)
    assert paths["image"].stat().st_size > 0 and paths["histogram"].stat().st_size > 0
