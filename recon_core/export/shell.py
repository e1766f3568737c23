"""Faces from patches and the sewn shell (the paper's "joined" patches, untrimmed).

Every patch becomes a B-spline face bounded by its natural boundary
(``BRepBuilderAPI_MakeFace``); neighbouring faces whose boundaries coincide within
the sewing tolerance are sewn into one shell (``BRepBuilderAPI_Sewing``: edges
closer than the tolerance are merged into one shared edge). Faces that touch
nothing stay in a shell of their own, so the written file is always a set of
``OPEN_SHELL`` / MSBO shells, never loose faces.

The tolerance should come from the fit (the boundary mismatch the fitting module
reports, typically 0.05-0.5 mm): too small and edges stay free, too large and
distinct boundaries (a narrow slot) are merged.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from OCP.BRep import BRep_Builder
from OCP.BRepBuilderAPI import BRepBuilderAPI_Sewing
from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher
from OCP.TopAbs import TopAbs_FACE, TopAbs_SHELL
from OCP.TopExp import TopExp, TopExp_Explorer
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Face, TopoDS_Shape, TopoDS_Shell

from ..errors import ExportError
from ._checks import Patches, check_patches, check_tolerance
from .occ import count_shapes, edge_face_counts, make_face, occ_errors, shape_valid


@dataclass(eq=False)
class AssembledShape:
    """A shape ready for a CAD writer (internal: holds OCCT objects).

    Attributes:
        shape: a shell, or a compound of shells.
        faces: (name, face) for every face of ``shape``, in patch order; a patch
            split by trimming contributes several faces named ``name``, ``name#2``...
        sewn: sewing was run over the faces.
        n_shells, free_edges, shared_edges: topology counts (see
            :func:`topology_counts`).
        valid: ``BRepCheck_Analyzer`` verdict on ``shape``.
        flipped: per face, sewing reversed it relative to its patch (S_u x S_v) to
            orient the shell consistently; mixed values mean the patches' normals
            disagree across a sewn edge.
    """

    shape: TopoDS_Shape
    faces: list[tuple[str, TopoDS_Face]]
    sewn: bool
    n_shells: int
    free_edges: int
    shared_edges: int
    valid: bool
    flipped: tuple[bool, ...] = ()


def topology_counts(shape: TopoDS_Shape) -> tuple[int, int, int]:
    """(n_shells, free_edges, shared_edges) of a shape.

    A free edge bounds one face only (the outer boundary of an open shell); a shared
    edge bounds two (sewn neighbours, or a seam of a closed face). An edge used by
    three or more faces (non-manifold) counts as shared.
    """
    counts = edge_face_counts(shape)
    return count_shapes(shape, TopAbs_SHELL), int(np.sum(counts == 1)), int(np.sum(counts >= 2))


def shells_of(shape: TopoDS_Shape) -> TopoDS_Shape:
    """The shape as one shell or a compound of shells; loose faces get a shell each."""
    builder = BRep_Builder()
    shells: list[TopoDS_Shell] = []
    exp = TopExp_Explorer(shape, TopAbs_SHELL)
    while exp.More():
        shells.append(TopoDS.Shell(exp.Current()))
        exp.Next()
    loose = TopExp_Explorer(shape, TopAbs_FACE, TopAbs_SHELL)
    while loose.More():
        shell = TopoDS_Shell()
        builder.MakeShell(shell)
        builder.Add(shell, loose.Current())
        shells.append(shell)
        loose.Next()
    if len(shells) == 1:
        return shells[0]
    comp = TopoDS_Compound()
    builder.MakeCompound(comp)
    for shell in shells:
        builder.Add(comp, shell)
    return comp


def sew_faces(faces: Sequence[TopoDS_Face], tolerance_mm: float):
    """``BRepBuilderAPI_Sewing`` over the faces; returns (sewn shape, sewing object)."""
    with occ_errors("BRepBuilderAPI_Sewing"):
        sewing = BRepBuilderAPI_Sewing(tolerance_mm, True, True, True, False)
        for face in faces:
            sewing.Add(face)
        sewing.Perform()
        return sewing.SewedShape(), sewing


def assemble(
    named_faces: Sequence[tuple[str, TopoDS_Face]], sew: bool, tolerance_mm: float
) -> AssembledShape:
    """Sew (optionally) named faces into shells and map the names to the result."""
    faces = [f for _, f in named_faces]
    if sew and len(faces) > 1:
        sewn_shape, sewing = sew_faces(faces, tolerance_mm)
        with occ_errors("sewing result"):
            result = [sewing.Modified(f) if sewing.IsModified(f) else f for f in faces]
    else:
        sewn_shape, result = None, list(faces)
        if sew:  # a single face: nothing to sew, still "sewn" (no neighbour left apart)
            sewn_shape = faces[0]
    if sewn_shape is None:
        builder = BRep_Builder()
        comp = TopoDS_Compound()
        builder.MakeCompound(comp)
        for face in faces:
            builder.Add(comp, face)
        sewn_shape = comp
    with occ_errors("building shells"):
        shape = shells_of(sewn_shape)
        final = IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()
        TopExp.MapShapes_s(shape, TopAbs_FACE, final)
    if final.Extent() != len(faces):
        raise ExportError(
            f"sewing returned {final.Extent()} faces for {len(faces)} patches "
            f"(a patch degenerate at tolerance {tolerance_mm} mm?)"
        )
    mapped: list[tuple[str, TopoDS_Face]] = []
    flipped: list[bool] = []
    for (name, before), face in zip(named_faces, result, strict=True):
        idx = final.FindIndex(face) if face.ShapeType() == TopAbs_FACE else 0
        if idx == 0:
            raise ExportError(f"patch {name!r}: its face was lost while sewing")
        after = TopoDS.Face(final.FindKey(idx))
        mapped.append((name, after))
        flipped.append(after.Orientation() != before.Orientation())
    n_shells, free, shared = topology_counts(shape)
    return AssembledShape(
        shape=shape,
        faces=mapped,
        sewn=bool(sew),
        n_shells=n_shells,
        free_edges=free,
        shared_edges=shared,
        valid=shape_valid(shape),
        flipped=tuple(flipped),
    )


def build_shell(patches: Patches, sew: bool = True, tolerance_mm: float = 0.1) -> AssembledShape:
    """Faces of all patches, sewn into shells where they meet (untrimmed)."""
    items = check_patches(patches)
    tol = check_tolerance(tolerance_mm)
    named = [(name, make_face(surf, tol)) for name, surf in items]
    return assemble(named, sew, tol)
