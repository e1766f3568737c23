"""Planar sections: chaining, Wigley stations / waterlines against the analytic hull."""

import json

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import ParameterError
from recon_core.sections import (
    Section,
    buttocks,
    plane_sections,
    read_sections_json,
    section_offsets,
    stations,
    waterlines,
    write_sections_csv,
    write_sections_json,
)
from recon_core.sections.chain import chain_segments, crossed_edges
from recon_core.synthetic import wigley_half_breadth, wigley_hull_mesh
from recon_core.types import Mesh

L, B, T = 4000.0, 400.0, 250.0
N_X, N_Z = 401, 61
HX, HZ = L / (N_X - 1), T / (N_Z - 1)


def wigley_bound_mm() -> float:
    """Linear interpolation error bound on the mesh triangles, (h_x² |y_xx| + 2 h_x h_z
    |y_xz| + h_z² |y_zz|) / 8 with the Wigley second derivatives' maxima."""
    yxx = 0.5 * B * 8.0 / L**2
    yzz = 0.5 * B * 2.0 / T**2
    yxz = 0.5 * B * (8.0 * 0.5 * L / L**2) * (2.0 * T / T**2)
    return (HX**2 * yxx + 2 * HX * HZ * yxz + HZ**2 * yzz) / 8.0


@pytest.fixture(scope="module")
def wigley():
    V, F = wigley_hull_mesh(L, B, T, 0.0, N_X, N_Z)
    return Mesh(V, F)


def _max_step(p):
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).max())


# ----------------------------------------------------------------------------- chaining


def test_chain_orders_a_shuffled_path_and_a_cycle():
    rng = np.random.default_rng(3)
    path = np.stack([np.arange(9), np.arange(1, 10)], 1)  # 0-1-...-9
    cycle = 20 + np.stack([np.arange(6), (np.arange(6) + 1) % 6], 1)  # 20..25 closed
    segs = np.concatenate([path, cycle])[rng.permutation(15)]
    segs = np.where(rng.random((15, 1)) < 0.5, segs, segs[:, ::-1])
    chains = sorted(chain_segments(segs, 30), key=lambda c: c[0].min())
    assert len(chains) == 2
    nodes, closed = chains[0]
    assert not closed and sorted(nodes.tolist()) == list(range(10))
    assert np.all(np.abs(np.diff(nodes)) == 1)  # consecutive along the path
    nodes, closed = chains[1]
    assert closed and sorted(nodes.tolist()) == list(range(20, 26))
    d = np.diff(np.concatenate([nodes, nodes[:1]]))
    assert np.all((np.abs(d) == 1) | (np.abs(d) == 5))


def test_chain_splits_a_non_manifold_node():
    # a "Y": three segments meeting at node 0 must not be walked through as one chain
    segs = np.array([[0, 1], [0, 2], [0, 3], [1, 4]])
    chains = chain_segments(segs, 5)
    for nodes, closed in chains:
        assert not closed
        # no chain passes through 0 from one arm to another
        inner = nodes[1:-1].tolist()
        assert 0 not in inner
    covered = {tuple(sorted((int(a), int(b)))) for nodes, _ in chains
               for a, b in zip(nodes[:-1], nodes[1:], strict=True)}
    assert covered == {(0, 1), (0, 2), (0, 3), (1, 4)}


def test_crossed_edges_shares_the_point_of_an_edge():
    # two triangles sharing edge (1, 2); the plane crosses both
    F = np.array([[0, 1, 2], [2, 1, 3]])
    above = np.array([True, False, True, False])
    edges, segs = crossed_edges(F, above, 4)
    assert edges.tolist() == [[0, 1], [1, 2], [2, 3]]
    assert sorted(map(sorted, segs.tolist())) == [[0, 1], [1, 2]]


# ----------------------------------------------------------------------------- Wigley


def test_wigley_stations_match_the_analytic_half_breadth(wigley):
    x = np.array([-1987.3, -1503.7, -755.5, -3.3, 512.25, 1244.4, 1876.1])  # off the grid
    secs = stations(wigley, x)
    bound = wigley_bound_mm()
    assert bound < 0.05  # 0.032 mm for the 401 x 61 grid
    for s in secs:
        assert s.kind == "station" and len(s.polylines) == 1 and s.closed == [False]
        p = s.polylines[0]
        np.testing.assert_allclose(p[:, 0], s.value_mm, atol=1e-9)
        err = np.abs(np.abs(p[:, 1]) - wigley_half_breadth(p[:, 0], p[:, 2], L, B, T))
        assert err.max() <= bound, (s.value_mm, err.max())
        # ordered: port deck edge → keel → starboard deck edge, steps of one mesh cell
        assert _max_step(p) <= np.hypot(HZ, 2 * 0.5 * B * (1 - (2 * s.value_mm / L) ** 2) * 2 / T * HZ) + 1e-9
        k = int(np.argmin(p[:, 2]))
        assert np.all(np.diff(p[: k + 1, 2]) <= 1e-9) and np.all(np.diff(p[k:, 2]) >= -1e-9)
        assert np.sign(p[0, 1]) == -np.sign(p[-1, 1])
        np.testing.assert_allclose(sorted([p[0, 2], p[-1, 2]]), [0.0, 0.0], atol=1e-9)
        np.testing.assert_allclose(p[k, 2], -T, atol=1e-9)


def test_wigley_waterlines_are_closed_loops_on_the_hull(wigley):
    z = np.array([-247.9, -180.2, -101.0, -33.3, -1.7])
    bound = wigley_bound_mm()
    for s in waterlines(wigley, z):
        assert len(s.polylines) == 1 and s.closed == [True]
        p = s.polylines[0]
        np.testing.assert_array_equal(p[0], p[-1])
        err = np.abs(np.abs(p[:, 1]) - wigley_half_breadth(p[:, 0], p[:, 2], L, B, T))
        assert err.max() <= bound
        assert _max_step(p) <= 1.01 * HX * np.sqrt(2)
        # the loop runs once round: x goes end to end on each side
        assert np.ptp(p[:, 0]) > 0.99 * L and len(np.unique(np.sign(p[:, 1][np.abs(p[:, 1]) > 1e-6]))) == 2
        # its length: twice the analytic waterline arc, within the chord error
        xs = np.linspace(-L / 2, L / 2, 20001)
        ys = wigley_half_breadth(xs, s.value_mm, L, B, T)
        arc = 2 * np.hypot(np.diff(xs), np.diff(ys)).sum()
        assert s.lengths_mm()[0] == pytest.approx(arc, rel=1e-4)


def test_sections_lie_on_the_mesh_by_open3d(wigley):
    """Cross-check: Open3D's point-to-mesh distance of every section point is ~0."""
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(wigley.vertices.astype(np.float32)),
                        o3d.core.Tensor(wigley.triangles.astype(np.uint32)))
    secs = plane_sections(wigley, (1.0, 0.3, 0.7), [-500.0, 0.0, 800.0])
    pts = np.concatenate([p for s in secs for p in s.polylines])
    d = scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy()
    assert d.max() < 2e-3  # float32 on a 4 m hull
    n = np.array([1.0, 0.3, 0.7]) / np.linalg.norm([1.0, 0.3, 0.7])
    for s in secs:
        for p in s.polylines:
            np.testing.assert_allclose(p @ n, s.value_mm, atol=1e-8)


def test_a_plane_through_mesh_vertices_has_no_duplicate_points(wigley):
    s = stations(wigley, [500.0])[0]  # x = 500 is a grid column: the cut passes through vertices
    p = s.polylines[0]
    assert len(s.polylines) == 1
    assert np.linalg.norm(np.diff(p, axis=0), axis=1).min() > 1e-6
    err = np.abs(np.abs(p[:, 1]) - wigley_half_breadth(p[:, 0], p[:, 2], L, B, T))
    assert err.max() < 1e-9  # the vertices lie on the analytic surface


def test_spacing_buttocks_and_empty_planes(wigley):
    secs = stations(wigley, spacing_mm=500.0)
    assert [s.value_mm for s in secs] == [-1500.0, -1000.0, -500.0, 0.0, 500.0, 1000.0, 1500.0]
    np.testing.assert_allclose(section_offsets(-1000.0, 1000.0, 500.0), [-500.0, 0.0, 500.0])
    assert stations(wigley, [2500.0])[0].polylines == []
    b = buttocks(wigley, [100.0])[0]
    assert len(b.polylines) == 1 and b.closed == [False]
    np.testing.assert_allclose(b.polylines[0][:, 1], 100.0, atol=1e-9)
    p = b.polylines[0]
    err = np.abs(p[:, 1] - wigley_half_breadth(p[:, 0], p[:, 2], L, B, T))
    assert err.max() <= wigley_bound_mm()


def test_bad_input_is_refused(wigley):
    with pytest.raises(ParameterError):
        plane_sections(wigley, (0.0, 0.0, 0.0), [0.0])
    with pytest.raises(ParameterError):
        plane_sections(wigley, (1.0, 0.0, 0.0))
    with pytest.raises(ParameterError):
        stations(Mesh(wigley.vertices, wigley.triangles + 10**7), [0.0])
    with pytest.raises(ParameterError):
        stations(wigley, [np.nan])
    with pytest.raises(ParameterError):
        stations(wigley, spacing_mm=1e-6)  # too many sections
    with pytest.raises(ParameterError):
        Section("nonsense", 0.0, [], [])


def test_section_files_round_trip(wigley, tmp_path):
    secs = stations(wigley, [-1000.0, 0.0]) + waterlines(wigley, [-100.0])
    js = write_sections_json(secs, tmp_path / "sections.json")
    back = read_sections_json(js)
    assert json.loads(js.read_text())["units"] == "mm"
    for a, b in zip(secs, back, strict=True):
        assert a.kind == b.kind and a.value_mm == b.value_mm and a.closed == b.closed
        for p, q in zip(a.polylines, b.polylines, strict=True):
            np.testing.assert_allclose(p, q, atol=1e-6)
    csv_path = write_sections_csv(secs, tmp_path / "sections.csv")
    rows = csv_path.read_text().strip().splitlines()
    assert rows[0].startswith("kind,value_mm,polyline,point,closed")
    assert len(rows) - 1 == sum(s.n_points for s in secs)
