"""Offsets table, body plan DXF / PNG of the Wigley hull."""

import ezdxf
import numpy as np
import pytest

from recon_core.errors import ParameterError
from recon_core.sections import (
    offsets_table,
    read_offsets_csv,
    stations,
    waterlines,
    write_body_plan_dxf,
    write_body_plan_png,
    write_offsets_csv,
)
from recon_core.synthetic import wigley_half_breadth, wigley_hull_mesh
from recon_core.types import Mesh

from .test_sections_planar import B, L, T, wigley_bound_mm

X = np.array([-1900.0, -1500.0, -1000.0, -500.0, -1.0, 500.0, 1000.0, 1500.0, 1900.0])
Z = np.array([-240.0, -200.0, -150.0, -100.0, -50.0, -10.0])


@pytest.fixture(scope="module")
def wigley():
    return Mesh(*wigley_hull_mesh(L, B, T, 0.0, 401, 61))


@pytest.fixture(scope="module")
def table(wigley):
    return offsets_table(stations(wigley, X), Z)


def test_offsets_match_the_wigley_formula(table):
    exact = wigley_half_breadth(X[:, None], Z[None, :], L, B, T)
    assert np.isfinite(table.half_breadth_mm).all()
    err = np.abs(table.half_breadth_mm - exact)
    assert err.max() <= wigley_bound_mm()  # the mesh's interpolation error, 0.032 mm


def test_offsets_are_empty_where_there_is_no_surface(wigley):
    t = offsets_table(stations(wigley, [0.0, 2100.0]), [-260.0, -100.0, 30.0])
    assert np.isnan(t.half_breadth_mm[0, 0]) and np.isnan(t.half_breadth_mm[0, 2])
    assert t.half_breadth_mm[0, 1] == pytest.approx(wigley_half_breadth(0.0, -100.0), abs=0.04)
    assert np.isnan(t.half_breadth_mm[1]).all()  # a station past the bow


def test_offsets_csv_round_trip(table, tmp_path):
    path = write_offsets_csv(table, tmp_path / "offsets.csv")
    lines = path.read_text().splitlines()
    assert lines[0] == "station_x_mm,waterline_z_mm,half_breadth_mm"
    assert len(lines) == 1 + X.size * Z.size
    back = read_offsets_csv(path)
    np.testing.assert_allclose(back.x_mm, X)
    np.testing.assert_allclose(back.z_mm, Z)
    exact = wigley_half_breadth(X[:, None], Z[None, :], L, B, T)
    np.testing.assert_allclose(back.half_breadth_mm, exact, atol=wigley_bound_mm() + 1e-4)
    # empty cells stay empty
    t = offsets_table(stations(Mesh(*wigley_hull_mesh(L, B, T, 0.0, 101, 21)), [0.0]), [-300.0, -100.0])
    p = write_offsets_csv(t, tmp_path / "holes.csv")
    assert p.read_text().splitlines()[1].endswith(",")
    assert np.isnan(read_offsets_csv(p).half_breadth_mm[0, 0])


def test_body_plan_dxf(wigley, tmp_path):
    secs = stations(wigley, X)
    path = write_body_plan_dxf(secs, Z, tmp_path / "body_plan.dxf")
    doc = ezdxf.readfile(path)
    msp = doc.modelspace()
    fwd = msp.query('LWPOLYLINE[layer=="STATIONS_FWD"]')
    aft = msp.query('LWPOLYLINE[layer=="STATIONS_AFT"]')
    assert len(fwd) + len(aft) == X.size  # one polyline per station
    assert len(fwd) == int((X > 0).sum()) and len(aft) == int((X <= 0).sum())
    for e in fwd:
        pts = np.array(e.get_points("xy"))
        assert pts[:, 0].min() >= -1e-9  # forebody on the right
    for e, x in zip(aft, X[X <= 0], strict=True):
        pts = np.array(e.get_points("xy"))
        assert pts[:, 0].max() <= 1e-9  # afterbody mirrored to the left
        # the drawn curve is the station: |y| = half-breadth at its z
        err = np.abs(-pts[:, 0] - wigley_half_breadth(x, pts[:, 1], L, B, T))
        assert err.max() <= wigley_bound_mm()
    assert len(msp.query('LINE[layer=="WATERLINES"]')) == Z.size
    labels = [t.dxf.text for t in msp.query("TEXT")]
    assert "x=500" in labels and "WL z=-100" in labels
    assert doc.units == ezdxf.units.MM


def test_body_plan_png(wigley, tmp_path):
    from matplotlib.image import imread

    path = write_body_plan_png(stations(wigley, X), Z, tmp_path / "body_plan.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = imread(path)
    assert img.shape[0] > 100 and img.shape[1] > 100
    assert img[..., :3].std() > 0.05  # something is drawn


def test_bad_offsets_input(wigley, tmp_path):
    with pytest.raises(ParameterError):
        offsets_table([], Z)
    with pytest.raises(ParameterError):
        offsets_table(waterlines(wigley, [-100.0]), Z)
    with pytest.raises(ParameterError):
        offsets_table(stations(wigley, [0.0]), [])
    with pytest.raises(ParameterError):
        write_body_plan_dxf(stations(wigley, [2500.0]), Z, tmp_path / "empty.dxf")
