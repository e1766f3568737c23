"""Hull axes, bulbous-bow detection (KCS, KVLCC2, a Wigley with and without a bulb) and
region splitting."""

import numpy as np
import open3d as o3d
import pytest

from recon_core.errors import ParameterError
from recon_core.segmentation import detect_bulb, detect_hull_axes, sample_mesh, split_hull
from recon_core.synthetic import load_mesh, wigley_hull_mesh
from recon_core.types import Mesh, transform_points


def _bulbed_wigley(nose_ahead=130.0, centre_z=-150.0, a=150.0, b=40.0, c=60.0):
    """Wigley (L 4000, T 250, freeboard 100) plus an ellipsoid bulb at the bow (+x)."""
    V, F = wigley_hull_mesh(freeboard_mm=100.0)
    s = o3d.geometry.TriangleMesh.create_sphere(radius=1.0, resolution=40)
    E = np.asarray(s.vertices) * [a, b, c] + [2000.0 + nose_ahead - a, 0.0, centre_z]
    Fe = np.asarray(s.triangles, dtype=np.int64) + V.shape[0]
    return Mesh(np.concatenate([V, E]), np.concatenate([F, Fe]))


@pytest.fixture(scope="module")
def kcs(shared_data):
    return Mesh(*load_mesh(shared_data / "hull_kcs_model_obj" / "KCS_ship.obj", "m"))


@pytest.fixture(scope="module")
def kvlcc2(shared_data):
    return Mesh(*load_mesh(shared_data / "hull_kvlcc2_model_obj" / "KVLCC2_ship.obj", "m"))


def test_axes_of_a_rotated_wigley():
    V, F = wigley_hull_mesh(freeboard_mm=50.0)
    R = o3d.geometry.get_rotation_matrix_from_xyz((0.4, -0.7, 1.1))
    t = np.array([300.0, -200.0, 50.0])
    fr = detect_hull_axes(Mesh(V @ R.T + t, F))
    Rf = fr.T_world_hull[:3, :3]
    assert abs(abs(Rf[:, 0] @ R[:, 0]) - 1) < 1e-5  # length axis within 0.3 deg
    assert Rf[:, 2] @ R[:, 2] > 0.99999  # up, with its sign (the open deck side)
    assert fr.length_mm == pytest.approx(4000.0, abs=2.0)
    assert fr.beam_mm == pytest.approx(400.0, abs=2.0)
    assert fr.depth_mm == pytest.approx(300.0, abs=2.0)


def test_wigley_has_no_bulb():
    V, F = wigley_hull_mesh(freeboard_mm=100.0)
    assert detect_bulb(Mesh(V, F)) is None


def _world(fr, b, x, z):
    """A point of the bulb's (bow-signed x, z) in the hull frame, in world coordinates."""
    return transform_points(fr.T_world_hull, np.array([[b.bow_sign * x, 0.0, z]]))[0]


def test_a_synthetic_bulb_is_found_with_its_extent():
    m = _bulbed_wigley()
    fr = detect_hull_axes(m)
    b = detect_bulb(m, fr)
    assert b is not None and b.bow_sign == 1
    assert b.prominence_mm == pytest.approx(130.0, abs=8.0)
    neck = _world(fr, b, b.x_range_mm[0], b.neck_z_mm)
    nose = _world(fr, b, b.x_range_mm[1], b.nose_z_mm)
    assert neck[0] == pytest.approx(2000.0, abs=8.0)  # the neck: the stem
    assert nose[0] == pytest.approx(2130.0, abs=3.0)  # the nose
    assert nose[2] == pytest.approx(-150.0, abs=12.0)
    lo = _world(fr, b, 0.0, b.z_range_mm[0])[2]
    hi = _world(fr, b, 0.0, b.z_range_mm[1])[2]
    assert lo == pytest.approx(-210.0, abs=8.0) and -95.0 <= hi <= 60.0
    assert b.half_breadth_mm == pytest.approx(40.0, abs=3.0)


def test_kcs_bulb(kcs):
    """KCS: x aft, z = 0 the waterline; the bulb nose at x = -3918 mm, z = -160 mm."""
    fr = detect_hull_axes(kcs)
    b = detect_bulb(kcs, fr)
    assert b is not None and b.bow_sign == -1  # the bow lies towards -x
    nose = _world(fr, b, b.x_range_mm[1], b.nose_z_mm)
    assert nose[0] == pytest.approx(-3918.0, abs=15.0)
    assert nose[2] == pytest.approx(-160.0, abs=40.0)
    neck = _world(fr, b, b.neck_x_mm, b.neck_z_mm)
    assert -120.0 < neck[2] < 0.0  # below the waterline
    assert 150.0 < b.prominence_mm < 320.0  # 3 % of L
    assert b.half_breadth_mm < 0.2 * fr.beam_mm


def test_kvlcc2_bulb(kvlcc2):
    fr = detect_hull_axes(kvlcc2)
    b = detect_bulb(kvlcc2, fr)
    assert b is not None and b.bow_sign == -1
    nose = _world(fr, b, b.x_range_mm[1], b.nose_z_mm)
    assert nose[0] == pytest.approx(-2936.5, abs=15.0)
    assert -250.0 < nose[2] < -100.0
    assert 80.0 < b.prominence_mm < 200.0
    assert b.half_breadth_mm < 0.3 * fr.beam_mm


def test_split_hull_regions():
    P = sample_mesh(_bulbed_wigley(), 50_000, seed=2)
    split = split_hull(P, planes={"bulb": [((1, 0, 0), 2000.0), ((0, 0, -1), 80.0)]},
                       boxes={"stern": ((-2100.0, -300.0, -300.0), (-1800.0, 300.0, 200.0))})
    assert split.names == ("bulb", "stern", "hull")
    bulb = P[split.indices("bulb")]
    assert bulb.size and (bulb[:, 0] > 2000.0).all() and (bulb[:, 2] < -80.0).all()
    stern = P[split.indices("stern")]
    assert stern.size and (stern[:, 0] <= -1800.0).all()
    rest = P[split.indices("hull")]
    assert not ((rest[:, 0] > 2000.0) & (rest[:, 2] < -80.0)).any()
    assert len(bulb) + len(stern) + len(rest) == len(P)
    with pytest.raises(ParameterError):
        split_hull(P, boxes={"hull": ((0, 0, 0), (1, 1, 1))})
    with pytest.raises(ParameterError):
        split_hull(P, boxes={"b": ((1, 0, 0), (0, 1, 1))})
