"""write_scans through recon_core.io, read back with read_scan (round trip)."""

import json

import numpy as np
import pytest

from recon_core.errors import ParameterError
from recon_core.synthetic import propeller_scan_setup, simulate_scans, write_scans

io = pytest.importorskip("recon_core.io")


@pytest.fixture(scope="module")
def scans():
    V, F, stations = propeller_scan_setup(n_views=3, seed=0)
    return simulate_scans(V, F, stations, points_per_view=4_000, seed=3, with_normals=True,
                          pose_hint_error=(2.0, 5.0))


def test_ply_round_trip(scans, tmp_path):
    files = write_scans(scans, tmp_path, fmt="ply", with_pose_hints=True, truth_json=True)
    assert [f.name for f in files] == ["station_0.ply", "station_1.ply", "station_2.ply"]
    for f, s in zip(files, scans, strict=True):
        (v,) = io.read_scan(f)
        np.testing.assert_array_equal(v.points, s.view.points)  # doubles, mm
        np.testing.assert_array_equal(v.row, s.view.row)
        np.testing.assert_array_equal(v.col, s.view.col)
        np.testing.assert_allclose(v.normals, s.view.normals, atol=1e-12)
    poses = json.loads((tmp_path / "poses.json").read_text())
    np.testing.assert_allclose(poses["station_1.ply"], scans[1].view.T_world_view_hint, atol=1e-12)
    truth = json.loads((tmp_path / "ground_truth.json").read_text())
    v0 = truth["views"][0]
    np.testing.assert_allclose(v0["T_world_view"], scans[0].T_world_view, atol=1e-12)
    assert v0["outlier_indices"] == np.flatnonzero(scans[0].outlier_mask).tolist()


def test_e57_round_trip_with_and_without_poses(scans, tmp_path):
    (path,) = write_scans(scans, tmp_path / "a", fmt="e57", with_pose_hints=True)
    views = io.read_scan(path)
    assert len(views) == 3
    for v, s in zip(views, scans, strict=True):
        np.testing.assert_allclose(v.points, s.view.points, atol=1e-6)  # metres in the file
        np.testing.assert_array_equal(v.row, s.view.row)
        np.testing.assert_array_equal(v.col, s.view.col)
        np.testing.assert_allclose(v.T_world_view_hint, s.view.T_world_view_hint, atol=1e-6)
    (path,) = write_scans(scans, tmp_path / "b", fmt="e57", with_pose_hints=False)
    for v in io.read_scan(path):
        assert v.T_world_view_hint is None or np.allclose(v.T_world_view_hint, np.eye(4))


def test_write_scans_rejects_bad_requests(scans, tmp_path):
    with pytest.raises(ParameterError):
        write_scans([], tmp_path)
    with pytest.raises(ParameterError):
        write_scans(scans, tmp_path, fmt="las")
