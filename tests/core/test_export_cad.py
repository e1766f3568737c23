"""STEP AP214 / IGES 5.3 export: every file read back by OpenCASCADE.

The bar: same number of faces, a valid sewn shell (BRepCheck), and 1,000 points
sampled on each read-back face within 1e-4 mm of our own surface.
"""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.errors import ExportError, ParameterError
from recon_core.export import (
    read_cad_faces,
    read_cad_mesh,
    read_cad_surfaces,
    trim_and_join,
    verify_cad_file,
    write_iges,
    write_step,
)
from recon_core.export.project import closest_points

from .test_export_geometry import HUB_R, bicubic_patch, blade, cylinder, propeller, split_patches

WRITERS = {"step": write_step, "iges": write_iges}
SUFFIX = {"step": ".step", "iges": ".igs"}
BAR_MM = 1e-4


@pytest.fixture(params=["step", "iges"])
def fmt(request) -> str:
    """Every CAD test runs for both formats."""
    return request.param


def _write_and_verify(tmp_path, fmt, patches, name="model", **kw):
    path = tmp_path / f"{name}{SUFFIX[fmt]}"
    report = WRITERS[fmt](path, patches, **kw)
    check = verify_cad_file(path, patches, n_samples=1000)
    return path, report, check


def test_single_bicubic_patch(tmp_path, fmt):
    patches = [("plate", bicubic_patch())]
    path, report, check = _write_and_verify(tmp_path, fmt, patches)
    assert (report.n_faces, report.n_shells, report.free_edges) == (1, 1, 4)
    assert report.shell_valid and report.format == fmt and report.face_names == ("plate",)
    assert check.n_faces == 1 and check.same_face_count and check.shell_valid
    assert check.max_sample_error_mm < BAR_MM
    assert check.ok
    text = path.read_text(errors="replace")
    if fmt == "step":
        assert "AUTOMOTIVE_DESIGN" in text  # AP214
        assert "SI_UNIT(.MILLI.,.METRE.)" in text
        assert "B_SPLINE_SURFACE_WITH_KNOTS" in text
        assert check.names_read and check.matched == ("plate",)
    else:
        global_section = "".join(line[:72] for line in text.splitlines() if line[72:73] == "G")
        assert ",2HMM," in global_section  # units flag 2 = millimetres
        assert any(
            line[:8].strip() == "128" for line in text.splitlines()
        )  # rational B-spline surface


@pytest.mark.parametrize("n_patches", [2, 4])
def test_split_patches_sewn_into_one_shell(tmp_path, fmt, n_patches):
    patches = split_patches(bicubic_patch(), n_patches)
    _, report, check = _write_and_verify(tmp_path, fmt, patches)
    # 2 patches: 6 rim edges, 1 shared; 2 x 2 patches: 8 rim edges, 4 shared
    rim, shared = {2: (6, 1), 4: (8, 4)}[n_patches]
    assert report.sewn and report.n_shells == 1 and report.shell_valid
    assert (report.free_edges, report.shared_edges) == (rim, shared)
    assert check.n_faces == n_patches and check.same_face_count
    assert check.n_shells == 1 and check.shell_valid
    assert (check.free_edges, check.shared_edges) == (rim, shared)  # no free edge between them
    assert check.max_sample_error_mm < BAR_MM
    assert sorted(check.matched) == sorted(name for name, _ in patches)


def test_unsewn_patches_stay_apart(tmp_path, fmt):
    patches = split_patches(bicubic_patch(), 2)
    _, report, check = _write_and_verify(tmp_path, fmt, patches, sew=False)
    assert not report.sewn and report.n_shells == 2 and report.shared_edges == 0
    assert report.free_edges == 8
    assert check.same_face_count and check.max_sample_error_mm < BAR_MM


def test_rational_cylinder_quarter(tmp_path, fmt):
    patches = [("quarter", cylinder(full=False))]
    path, report, check = _write_and_verify(tmp_path, fmt, patches)
    assert report.n_faces == 1 and report.shell_valid
    assert check.ok and check.max_sample_error_mm < BAR_MM
    (surf,) = read_cad_surfaces(path)
    assert surf.weights is not None  # still rational
    rng = np.random.default_rng(3)
    (u0, u1), (v0, v1) = surf.domain
    p = surf.evaluate(rng.uniform(u0, u1, 1000), rng.uniform(v0, v1, 1000))
    assert np.abs(np.hypot(p[:, 0], p[:, 1]) - HUB_R).max() < 1e-9  # an exact circle


def test_propeller_hub_and_blade_untrimmed(tmp_path, fmt):
    patches = propeller()
    _, report, check = _write_and_verify(tmp_path, fmt, patches)
    assert report.n_faces == 2 and report.shell_valid
    assert report.n_shells == 2  # they cross but share no boundary: nothing to sew
    assert check.same_face_count and check.shell_valid
    assert check.max_sample_error_mm < BAR_MM
    assert sorted(check.matched) == ["blade", "hub"]


def test_shipyard_coordinates_keep_the_bar(tmp_path, fmt):
    """A patch 85 m from the origin (ship coordinates): float64 all the way."""
    patches = split_patches(bicubic_patch(offset=(85_000.0, -12_500.0, 3_000.0)), 2)
    _, report, check = _write_and_verify(tmp_path, fmt, patches)
    assert report.n_shells == 1 and report.shared_edges == 1
    assert check.ok and check.max_sample_error_mm < BAR_MM


def test_blade_with_collapsed_tip(tmp_path, fmt):
    """A blade closed at its tip (the last row of poles one point): the tip becomes a
    degenerated edge, the root the only free edge; trimmed into the hub, the shell's
    only free edges are the hub's rims."""
    from recon_core.bspline import SurfaceArrays

    b = blade()
    ctrl = b.ctrl.copy()
    ctrl[:, -1] = ctrl[:, -1].mean(axis=0)
    tip = SurfaceArrays(3, 3, b.knots_u, b.knots_v, ctrl)
    _, report, check = _write_and_verify(tmp_path, fmt, [("blade", tip)])
    assert (report.free_edges, report.shared_edges) == (1, 1)  # root rim; seam
    assert check.ok
    patches = [("hub", cylinder()), ("blade", tip)]
    model = trim_and_join(patches)
    assert model.n_shells == 1 and model.free_edges == 2 and model.shell_valid
    path = tmp_path / f"closed{SUFFIX[fmt]}"
    WRITERS[fmt](path, model)
    check = verify_cad_file(path, patches, model=model)
    assert check.ok and check.free_edges == 2


# ------------------------------------------------------------------ trimming


@pytest.mark.parametrize("seam_deg, removed", [(0.0, 3), (100.0, 2)])
def test_trim_and_join_propeller(tmp_path, fmt, seam_deg, removed):
    """Blade root sunk into the hub: the root and the hub's footprint go, the rest is
    one valid shell (hub rims and blade tip free; the intersection curve shared)."""
    patches = [("hub", cylinder(start_angle=np.radians(seam_deg))), ("blade", blade())]
    model = trim_and_join(patches, tolerance_mm=0.1)
    # a seam through the footprint cuts it in two pieces
    assert len(model.removed) == removed
    assert model.cut_pairs == (("blade", "hub"),)
    assert model.n_faces == 2 and model.n_shells == 1 and model.shell_valid
    assert model.free_edges == 3  # hub top and bottom rims, blade tip
    path = tmp_path / f"joined{SUFFIX[fmt]}"
    report = WRITERS[fmt](path, model)
    assert report.trimmed and report.n_faces == 2 and report.n_shells == 1
    check = verify_cad_file(path, patches, model=model)
    assert check.same_face_count and check.shell_valid and check.n_shells == 1
    assert check.free_edges == 3
    assert check.max_sample_error_mm < BAR_MM

    mesh = read_cad_mesh(path, deflection_mm=0.2)
    r = np.hypot(mesh.vertices[:, 0], mesh.vertices[:, 1])
    assert r.min() > HUB_R - 1e-3  # nothing left inside the hub
    on_hub = np.abs(r - HUB_R) < 1e-6
    proj = closest_points(blade(), mesh.vertices[on_hub])
    inside_blade = (proj.signed < -1e-2) & ~proj.on_boundary
    assert not inside_blade.any()  # the hub's footprint under the blade is gone
    # the blade root curve lies on the hub: blade vertices reach the hub radius
    assert np.sum(on_hub & (mesh.vertices[:, 0] > 0.7 * HUB_R)) > 10


def test_trim_and_join_four_blades(tmp_path):
    """Four blades round the hub: one shell, every root and footprint removed."""
    from recon_core.bspline import SurfaceArrays

    def turned(surf, angle):
        c, s = np.cos(angle), np.sin(angle)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return SurfaceArrays(
            surf.degree_u,
            surf.degree_v,
            surf.knots_u,
            surf.knots_v,
            surf.ctrl @ rot.T,
            surf.weights,
        )

    patches = [("hub", cylinder())] + [
        (f"blade_{k}", turned(blade(), 0.3 + k * np.pi / 2)) for k in range(4)
    ]
    model = trim_and_join(patches, tolerance_mm=0.1)
    assert model.face_names == ("hub", "blade_0", "blade_1", "blade_2", "blade_3")
    # one footprint per blade; blade_0 (0.3 +- 0.4 rad) straddles the hub's seam at 0,
    # which cuts its footprint in two
    assert sum(r.startswith("hub piece") for r in model.removed) == 5
    assert sum(" behind hub" in r for r in model.removed) == 4  # one root each
    assert model.n_shells == 1 and model.shell_valid and model.free_edges == 2 + 4
    path = tmp_path / "four.step"
    write_step(path, model)
    check = verify_cad_file(path, patches, model=model)
    assert check.ok and check.n_shells == 1 and check.names_read
    assert check.matched == model.face_names


def test_trim_refuses_removing_most_of_a_patch():
    """A plate through the hub, 89 % of it inside: a sunk-in part is the smaller part,
    so this is refused rather than trimmed away."""
    from recon_core.bspline import SurfaceArrays

    ctrl = np.zeros((2, 2, 3))
    ctrl[..., 0] = np.array([-45.0, 60.0])[:, None]
    ctrl[..., 1] = np.array([-20.0, 20.0])[None, :]
    lin = np.array([0.0, 0.0, 1.0, 1.0])
    plate = SurfaceArrays(1, 1, lin, lin, ctrl)
    with pytest.raises(ExportError, match="would remove 89 %"):
        trim_and_join([("hub", cylinder()), ("plate", plate)])


def test_trim_refuses_inward_normals():
    """With the hub's normals pointing at its axis the blade root is not 'behind' it:
    root, blade and hub would all meet at the intersection edge, which is refused."""
    hub = cylinder()
    inward = type(hub)(
        hub.degree_u,
        hub.degree_v,
        hub.knots_u,
        hub.knots_v,
        hub.ctrl[::-1].copy(),
        hub.weights[::-1].copy(),
    )
    flipped = [("hub", inward), ("blade", blade())]
    with pytest.raises(ExportError, match="three or more faces .* normals"):
        trim_and_join(flipped)


# ------------------------------------------------------------------ reading back


def test_read_cad_surfaces_match_occ_evaluation(tmp_path, fmt):
    """Our evaluation of the read-back arrays against OpenCASCADE's own D0."""
    from OCP.BRep import BRep_Tool

    from recon_core.export.step_iges import read_shape

    patches = split_patches(bicubic_patch(), 4) + [("quarter", cylinder(full=False))]
    path = tmp_path / f"mix{SUFFIX[fmt]}"
    WRITERS[fmt](path, patches, sew=True)
    named = read_cad_faces(path)
    assert len(named) == 5
    if fmt == "step":
        assert sorted(n for n, _ in named) == sorted(n for n, _ in patches)
    _, faces = read_shape(path)
    rng = np.random.default_rng(11)
    for (_, surf), (_, face) in zip(named, faces, strict=True):
        geom = BRep_Tool.Surface_s(face)
        (u0, u1), (v0, v1) = surf.domain
        u, v = rng.uniform(u0, u1, 50), rng.uniform(v0, v1, 50)
        occ_pts = np.array([geom.Value(a, b).Coord() for a, b in zip(u, v, strict=True)])
        assert np.abs(surf.evaluate(u, v) - occ_pts).max() < 1e-9


def test_read_cad_mesh_of_sewn_patches(tmp_path, fmt):
    patches = split_patches(bicubic_patch(), 2) + [("quarter", cylinder(full=False))]
    path = tmp_path / f"m{SUFFIX[fmt]}"
    WRITERS[fmt](path, patches)
    mesh = read_cad_mesh(path, deflection_mm=0.05)
    assert mesh.n_triangles > 100 and mesh.vertex_normals is not None
    # nodes lie on the surfaces; triangle centres within the deflection
    plate = bicubic_patch()
    near_plate = mesh.vertices[:, 0] > 0
    quarter = np.abs(np.hypot(mesh.vertices[:, 0], mesh.vertices[:, 1]) - HUB_R) < 1e-6
    on_plate = closest_points(plate, mesh.vertices[near_plate & ~quarter])
    assert on_plate.distance.max() < 1e-6
    centres = mesh.vertices[mesh.triangles].mean(axis=1)
    plate_tris = ~np.any(quarter[mesh.triangles], axis=1)
    dev = closest_points(plate, centres[plate_tris]).distance
    assert dev.max() < 0.05 + 1e-6
    # the two sewn halves form one connected piece of mesh (shared nodes merged)
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    t = mesh.triangles[plate_tris]
    g = coo_matrix(
        (np.ones(2 * len(t)), (np.r_[t[:, 0], t[:, 1]], np.r_[t[:, 1], t[:, 2]])),
        shape=(mesh.n_vertices,) * 2,
    )
    _, label = connected_components(g, directed=False)
    assert len(np.unique(label[np.unique(t)])) == 1
    # normals follow the winding and the surface orientation
    a, b, c = (mesh.vertices[mesh.triangles[:, k]] for k in range(3))
    face_n = np.cross(b - a, c - a)
    avg_n = mesh.vertex_normals[mesh.triangles].mean(axis=1)
    assert np.mean(np.einsum("nd,nd->n", face_n, avg_n) > 0) > 0.999


# ------------------------------------------------------------------ errors


def test_bad_input_raises_and_leaves_no_file(tmp_path, fmt):
    path = tmp_path / f"bad{SUFFIX[fmt]}"
    good = bicubic_patch()
    bad = type(good)(3, 3, good.knots_u[1:], good.knots_v, good.ctrl)  # one knot short
    with pytest.raises(ParameterError, match="knots_u"):
        WRITERS[fmt](path, [("bad", bad)])
    with pytest.raises(ParameterError, match="twice"):
        WRITERS[fmt](path, [("a", good), ("a", good)])
    with pytest.raises(ParameterError):
        WRITERS[fmt](path, [])
    with pytest.raises(ParameterError, match="tolerance"):
        WRITERS[fmt](path, [("a", good)], tolerance_mm=-1)
    with pytest.raises(ParameterError, match="suffix|needs"):
        WRITERS[fmt](tmp_path / "bad.txt", [("a", good)])
    with pytest.raises(ExportError, match="directory"):
        WRITERS[fmt](tmp_path / "missing" / f"x{SUFFIX[fmt]}", [("a", good)])
    assert list(tmp_path.iterdir()) == []


def test_overwrite_is_atomic(tmp_path, fmt):
    path = tmp_path / f"a{SUFFIX[fmt]}"
    WRITERS[fmt](path, [("one", bicubic_patch())])
    first = path.read_bytes()
    WRITERS[fmt](path, split_patches(bicubic_patch(), 2))
    assert path.read_bytes() != first
    assert len(read_cad_surfaces(path)) == 2
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temp file left


def test_reading_garbage_raises(tmp_path, fmt):
    path = tmp_path / f"junk{SUFFIX[fmt]}"
    with pytest.raises(ExportError, match="no such file"):
        read_cad_surfaces(path)
    path.write_text("this is not a CAD file\n")
    with pytest.raises(ExportError):
        read_cad_surfaces(path)
