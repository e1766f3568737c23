"""Trimming and joining intersecting patches (the paper's "trim and join" step).

Where a blade root is sunk into the hub, the two untrimmed patches cross each other
along a curve. We follow the usual CAD sequence:

1. faces from the patches, sewn where their boundaries meet (:mod:`.shell`);
2. the General Fuse of all faces (``BRepAlgoAPI_BuilderAlgo``, OCCT's Boolean
   component, with a fuzzy value of the sewing tolerance): every face is split
   along its intersection curves with the others, and the pieces on both sides of a
   cut share the new intersection edges;
3. for every patch that was split, each piece is classified against the other
   patches: sample points inside the piece (the centroids of its coarse
   triangulation) are projected onto each other patch (:mod:`.project`); a piece
   lies *behind* a patch when most of its samples project into that patch's
   interior with a negative signed distance ``(P - S) . n`` (``n = S_u x S_v``).
   Behind pieces are removed (the blade root inside the hub; the hub's footprint
   inside the blade), the outer parts are kept. A sunk-in part is the smaller part
   of its patch: if more than half of a patch's area would go, we raise instead
   (the sign of the rule depends on the normals, see below);
4. the kept faces are sewn into a shell again.

The rule needs every patch's normal ``S_u x S_v`` to point out of the material
(away from the hub axis, out of the blade), the convention of the fitting and
deviation stages; with an inward hub the blade root would be kept as well as the
blade, leaving the intersection edge with three faces, which we refuse (as we
refuse removing more than half of a patch, or kept pieces that sewing has to
orient against their patch). A patch that is not cut by any other is
kept whole; nothing is dropped silently (``JoinedModel.removed`` lists every piece).

The result is a :class:`JoinedModel`: plain data (OCCT's native BRep text plus
names and topology counts) that :func:`write_step` / :func:`write_iges` accept in
place of the patch list.
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
from OCP.BRep import BRep_Builder
from OCP.BRepAlgoAPI import BRepAlgoAPI_BuilderAlgo
from OCP.BRepTools import BRepTools
from OCP.collections import List_TopoDS_Shape
from OCP.TopAbs import TopAbs_FACE
from OCP.TopoDS import TopoDS, TopoDS_Face, TopoDS_Shape
from OCP.TopTools import TopTools_FormatVersion

from ..bspline import SurfaceArrays
from ..errors import ExportError
from ._checks import Patches, check_patches, check_tolerance
from .occ import edge_face_counts, faces_of, make_face, occ_errors, triangulate_faces
from .project import closest_points
from .shell import AssembledShape, assemble, sew_faces

__all__ = ["JoinedModel", "trim_and_join", "assembled_from_model"]


@dataclass(frozen=True)
class JoinedModel:
    """Trimmed and joined patches, ready to write.

    Attributes:
        brep: the shell(s) in OCCT's ASCII BRep format (exact geometry and topology).
        face_names: the name of every face, in the shape's face order; pieces of one
            patch are ``name``, ``name#2``, ...
        removed: a description of every removed piece ("blade piece 2 behind hub").
        cut_pairs: the pairs of patch names that intersect.
        n_faces, n_shells, free_edges, shared_edges, shell_valid: as in
            :class:`CadExportReport`.
        tolerance_mm: the sewing / fuzzy tolerance used.
    """

    brep: str
    face_names: tuple[str, ...]
    removed: tuple[str, ...]
    cut_pairs: tuple[tuple[str, str], ...]
    n_faces: int
    n_shells: int
    free_edges: int
    shared_edges: int
    shell_valid: bool
    tolerance_mm: float


def _to_brep(shape: TopoDS_Shape) -> str:
    buf = io.BytesIO()
    with occ_errors("BRepTools::Write"):
        BRepTools.Write_s(
            shape, buf, False, False, TopTools_FormatVersion.TopTools_FormatVersion_CURRENT
        )
    return buf.getvalue().decode("ascii")


def _from_brep(text: str) -> TopoDS_Shape:
    shape = TopoDS_Shape()
    with occ_errors("BRepTools::Read"):
        BRepTools.Read_s(shape, io.BytesIO(text.encode("ascii")), BRep_Builder())
    if shape.IsNull():
        raise ExportError("JoinedModel.brep holds no shape")
    return shape


def assembled_from_model(model: JoinedModel) -> AssembledShape:
    """The model's shape with its face names (for the writers)."""
    shape = _from_brep(model.brep)
    faces = faces_of(shape)
    if len(faces) != len(model.face_names):
        raise ExportError(
            f"JoinedModel: {len(faces)} faces in the BRep for {len(model.face_names)} names"
        )
    return AssembledShape(
        shape=shape,
        faces=list(zip(model.face_names, faces, strict=True)),
        sewn=True,
        n_shells=model.n_shells,
        free_edges=model.free_edges,
        shared_edges=model.shared_edges,
        valid=model.shell_valid,
    )


def _behind_fraction(samples: np.ndarray, other: SurfaceArrays, tol: float) -> float:
    """Share of samples lying behind ``other`` (interior foot, signed distance < -tol)
    among the samples clearly off it (|signed| > tol)."""
    proj = closest_points(other, samples, n_starts=2)
    off = np.abs(proj.signed) > tol
    if not off.any():
        return 0.0
    behind = off & ~proj.on_boundary & (proj.signed < -tol)
    return float(behind.sum() / off.sum())


def _general_fuse(faces: list[TopoDS_Face], fuzzy_mm: float) -> BRepAlgoAPI_BuilderAlgo:
    args = List_TopoDS_Shape()
    for face in faces:
        args.Append(face)
    with occ_errors("General Fuse (BRepAlgoAPI_BuilderAlgo)"):
        gf = BRepAlgoAPI_BuilderAlgo()
        gf.SetArguments(args)
        gf.SetFuzzyValue(fuzzy_mm)
        gf.SetRunParallel(False)
        gf.SetNonDestructive(True)
        gf.Build()
        if not gf.IsDone():
            raise ExportError("General Fuse of the patches failed")
    return gf


def trim_and_join(patches: Patches, tolerance_mm: float = 0.1) -> JoinedModel:
    """Split intersecting patches along their intersections, keep the outer parts and
    sew everything into a shell (see the module docstring for the method)."""
    items = check_patches(patches)
    tol = check_tolerance(tolerance_mm)
    faces = [make_face(surf, tol) for _, surf in items]
    if len(faces) > 1:
        _, sewing = sew_faces(faces, tol)
        with occ_errors("sewing result"):
            faces = [_as_face(sewing.Modified(f)) if sewing.IsModified(f) else f for f in faces]
    gf = _general_fuse(faces, tol)
    with occ_errors("General Fuse history"):
        pieces = []
        for face in faces:
            mod = gf.Modified(face)
            if mod.Size() == 0:
                pieces.append([] if gf.IsDeleted(face) else [face])
            else:
                pieces.append([_as_face(s) for s in mod])
    surfaces = [surf for _, surf in items]
    names = [name for name, _ in items]
    # a B-spline patch lies in the box of its control points (convex hull property)
    boxes = [
        (s.ctrl.reshape(-1, 3).min(axis=0) - tol, s.ctrl.reshape(-1, 3).max(axis=0) + tol)
        for s in surfaces
    ]
    kept: list[tuple[str, TopoDS_Face]] = []
    removed: list[str] = []
    cut_pairs: set[tuple[str, str]] = set()
    for k, (name, face_pieces) in enumerate(zip(names, pieces, strict=True)):
        if not face_pieces:
            raise ExportError(f"patch {name!r} vanished in the General Fuse")
        if len(face_pieces) == 1:
            kept.append((name, face_pieces[0]))
            continue
        meshes = triangulate_faces(face_pieces, _sample_deflection(surfaces[k]))
        keep_here, area_removed, area_total = [], 0.0, 0.0
        for j, mesh in enumerate(meshes, start=1):
            corners = mesh.nodes[mesh.triangles]
            area = 0.5 * float(
                np.linalg.norm(
                    np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1
                ).sum()
            )
            area_total += area
            centres = corners.mean(axis=1)
            lo, hi = centres.min(axis=0), centres.max(axis=0)
            behind = [
                other_name
                for m, other_name in enumerate(names)
                if m != k
                and np.all(lo <= boxes[m][1])
                and np.all(hi >= boxes[m][0])
                and _behind_fraction(centres, surfaces[m], tol) > 0.5
            ]
            for other_name in behind:
                cut_pairs.add((min(name, other_name), max(name, other_name)))
            if behind:
                removed.append(f"{name} piece {j} behind {', '.join(behind)}")
                area_removed += area
            else:
                keep_here.append(face_pieces[j - 1])
        if not keep_here or area_removed > 0.5 * area_total:
            raise ExportError(
                f"patch {name!r}: trimming would remove {100 * area_removed / area_total:.0f} % "
                "of it (more than half: are the normals S_u x S_v pointing out of the material?)"
            )
        for j, piece in enumerate(keep_here, start=1):
            kept.append((name if j == 1 else f"{name}#{j}", piece))
    assembled = assemble(kept, sew=True, tolerance_mm=tol)
    if len(set(assembled.flipped)) > 1:
        turned = [n for (n, _), f in zip(assembled.faces, assembled.flipped, strict=True) if f]
        raise ExportError(
            f"the kept pieces cannot be oriented alike (sewing reversed {', '.join(turned)}): "
            "the patches' normals S_u x S_v must all point out of the material"
        )
    n_multiple = int(np.sum(edge_face_counts(assembled.shape) >= 3))
    if n_multiple:
        raise ExportError(
            f"trimming left {n_multiple} edges shared by three or more faces (both sides of "
            "a cut kept): the patches' normals S_u x S_v must all point out of the material"
        )
    brep = _to_brep(assembled.shape)
    order = faces_of(_from_brep(brep))
    by_index = _names_in_order(assembled, order)
    return JoinedModel(
        brep=brep,
        face_names=tuple(by_index),
        removed=tuple(removed),
        cut_pairs=tuple(sorted(cut_pairs)),
        n_faces=len(assembled.faces),
        n_shells=assembled.n_shells,
        free_edges=assembled.free_edges,
        shared_edges=assembled.shared_edges,
        shell_valid=assembled.valid,
        tolerance_mm=tol,
    )


def _sample_deflection(surf: SurfaceArrays) -> float:
    """A coarse deflection for classification samples: 1 % of the control box size."""
    extent = np.ptp(surf.ctrl.reshape(-1, 3), axis=0).max()
    return float(max(0.01 * extent, 1e-3))


def _names_in_order(assembled: AssembledShape, order: list[TopoDS_Face]) -> list[str]:
    """Face names in the explorer order of the shape as re-read from its BRep text
    (faces in the text keep the writer's order, which is the explorer order)."""
    original = faces_of(assembled.shape)
    if len(original) != len(order):
        raise ExportError("BRep round trip changed the number of faces")
    name_of = {}
    for name, face in assembled.faces:
        for i, f in enumerate(original):
            if f.IsSame(face):
                name_of[i] = name
                break
    if len(name_of) != len(original):
        raise ExportError("a face of the joined shell has no patch name")
    return [name_of[i] for i in range(len(original))]


def _as_face(shape: TopoDS_Shape) -> TopoDS_Face:
    if shape.ShapeType() != TopAbs_FACE:
        raise ExportError(f"expected a face, OpenCASCADE returned a {shape.ShapeType().name}")
    return TopoDS.Face(shape)
