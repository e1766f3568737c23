"""STEP AP214 and IGES 5.3 through OpenCASCADE (write, and read back).

Writing: the patches become a sewn shell (:mod:`.shell`) or come trimmed and joined
(:func:`.trimming.trim_and_join`); the shell is put into an XCAF document with the
product name on the shape and each patch name on its face, and written by
``STEPCAFControl_Writer`` (schema ``AP214IS``, ``write.step.unit = MM``, face names
with ``write.stepcaf.subshapes.name``) or ``IGESCAFControl_Writer`` (``MM``,
``write.iges.brep.mode = 1``: faces in MSBO shells, type 514/510, so the reader
gets the shared edges back; mode 0 writes loose trimmed surfaces (type 144) that
read back unsewn), printing reals with 15 significant digits (OCCT's default
IGES printer keeps 10). Surfaces go out as B_SPLINE_SURFACE_WITH_KNOTS (STEP, rational
as the complex entity) and type 128 (IGES): exact, no approximation.

Writes are atomic: the file is written next to its target under a temporary name
and moved into place with ``os.replace``; a failed write leaves no partial file.

The translators' parameters are process-wide (``Interface_Static``); we set them
before every write and read, so concurrent writers in *one* process (threads) are
not supported; worker processes are independent.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass
from pathlib import Path

from OCP.BRep import BRep_Builder
from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher, Sequence_TDF_Label
from OCP.IFSelect import IFSelect_ReturnStatus
from OCP.IGESCAFControl import IGESCAFControl_Writer
from OCP.IGESControl import IGESControl_Controller, IGESControl_Reader
from OCP.IGESData import IGESData_IGESWriter
from OCP.IGESSelect import IGESSelect_WorkLibrary
from OCP.Interface import Interface_Static
from OCP.STEPCAFControl import (
    STEPCAFControl_Controller,
    STEPCAFControl_Reader,
    STEPCAFControl_Writer,
)
from OCP.STEPControl import STEPControl_Controller, STEPControl_StepModelType
from OCP.TCollection import TCollection_ExtendedString
from OCP.TDataStd import TDataStd_Name
from OCP.TDocStd import TDocStd_Document
from OCP.TopAbs import TopAbs_FACE
from OCP.TopExp import TopExp
from OCP.TopoDS import TopoDS_Compound, TopoDS_Face, TopoDS_Shape
from OCP.XCAFDoc import XCAFDoc_DocumentTool

from ..errors import ExportError, ParameterError
from ._atomic import atomic_target
from ._checks import Patches
from .occ import faces_of, occ_errors
from .shell import AssembledShape, build_shell
from .trimming import JoinedModel, assembled_from_model

__all__ = ["CadExportReport", "write_step", "write_iges", "read_shape", "cad_format"]

_STEP_SUFFIXES = {".step", ".stp"}
_IGES_SUFFIXES = {".iges", ".igs"}


@dataclass(frozen=True)
class CadExportReport:
    """What was written.

    Attributes:
        path: the file written.
        format: ``"step"`` or ``"iges"``.
        n_faces: faces in the file (one per patch, or per kept piece when trimmed).
        n_shells: shells (1 when all patches are connected through sewn edges).
        sewn: the faces were sewn (neighbours share edges).
        trimmed: the faces were trimmed and joined where patches intersect.
        free_edges: boundary edges used by one face only (the open shell's rim).
        shared_edges: edges used by two faces (sewn neighbours, seams).
        shell_valid: ``BRepCheck_Analyzer`` verdict on the shape written.
        face_names: the name written on each face, in file order.
    """

    path: str
    format: str
    n_faces: int
    n_shells: int
    sewn: bool
    trimmed: bool
    free_edges: int
    shared_edges: int
    shell_valid: bool
    face_names: tuple[str, ...]


def _init_translators() -> None:
    STEPControl_Controller.Init_s()
    STEPCAFControl_Controller.Init_s()
    IGESControl_Controller.Init_s()


def _set(name: str, value: str | int) -> None:
    ok = (
        Interface_Static.SetIVal_s(name, value)
        if isinstance(value, int)
        else Interface_Static.SetCVal_s(name, value)
    )
    if not ok:
        raise ExportError(f"OpenCASCADE translator parameter {name!r} cannot be set")


def cad_format(path: str | os.PathLike) -> str:
    """``"step"`` or ``"iges"`` from the suffix (.step/.stp, .iges/.igs)."""
    suffix = Path(path).suffix.lower()
    if suffix in _STEP_SUFFIXES:
        return "step"
    if suffix in _IGES_SUFFIXES:
        return "iges"
    raise ParameterError(f"{path}: unknown CAD suffix {suffix!r} (use .step/.stp or .iges/.igs)")


def _assembled(
    patches: Patches | JoinedModel, sew: bool, tolerance_mm: float
) -> tuple[AssembledShape, bool]:
    if isinstance(patches, JoinedModel):
        return assembled_from_model(patches), True
    return build_shell(patches, sew=sew, tolerance_mm=tolerance_mm), False


def _document(assembled: AssembledShape, product_name: str) -> TDocStd_Document:
    """An XCAF document: the shape named ``product_name``, each face its patch name."""
    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    XCAFDoc_DocumentTool.SetLengthUnit_s(doc, 0.001)  # the document is in millimetres
    tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    label = tool.AddShape(assembled.shape, False)
    TDataStd_Name.Set_s(label, TCollection_ExtendedString(product_name))
    for name, face in assembled.faces:
        sub = tool.AddSubShape(label, face)
        if sub.IsNull():
            raise ExportError(f"face {name!r} is not part of the shape to write")
        TDataStd_Name.Set_s(sub, TCollection_ExtendedString(name))
    return doc


def _report(path, fmt: str, assembled: AssembledShape, trimmed: bool) -> CadExportReport:
    return CadExportReport(
        path=str(path),
        format=fmt,
        n_faces=len(assembled.faces),
        n_shells=assembled.n_shells,
        sewn=assembled.sewn,
        trimmed=trimmed,
        free_edges=assembled.free_edges,
        shared_edges=assembled.shared_edges,
        shell_valid=assembled.valid,
        face_names=tuple(name for name, _ in assembled.faces),
    )


def write_step(
    path: str | os.PathLike,
    patches: Patches | JoinedModel,
    sew: bool = True,
    tolerance_mm: float = 0.1,
    *,
    product_name: str = "hullscan",
) -> CadExportReport:
    """Write the patches as B-spline faces of one (or more) open shells to STEP AP214.

    ``patches`` is ``[(name, SurfaceArrays), ...]`` in millimetres, or a
    :class:`JoinedModel` from :func:`trim_and_join` (then ``sew`` and
    ``tolerance_mm`` were applied already). Raises ParameterError on bad patches and
    ExportError when OpenCASCADE cannot build or write the shape.
    """
    if cad_format(path) != "step":
        raise ParameterError(f"{path}: write_step needs a .step or .stp path")
    assembled, trimmed = _assembled(patches, sew, tolerance_mm)
    _init_translators()
    with occ_errors(f"writing {path}"):
        _set("write.step.schema", "AP214IS")
        _set("write.step.unit", "MM")
        _set("write.stepcaf.subshapes.name", 1)
        _set("write.step.product.name", product_name)
        doc = _document(assembled, product_name)
        writer = STEPCAFControl_Writer()
        writer.SetNameMode(True)
        if not writer.Transfer(doc, STEPControl_StepModelType.STEPControl_AsIs):
            raise ExportError(f"{path}: STEP translation failed")
        with atomic_target(path) as tmp:
            status = writer.Write(tmp)
            if status != IFSelect_ReturnStatus.IFSelect_RetDone:
                raise ExportError(f"{path}: STEP write failed ({status.name})")
    return _report(path, "step", assembled, trimmed)


def write_iges(
    path: str | os.PathLike,
    patches: Patches | JoinedModel,
    sew: bool = True,
    tolerance_mm: float = 0.1,
    *,
    product_name: str = "hullscan",
) -> CadExportReport:
    """Write the patches to IGES 5.3 as B-spline faces in MSBO shells (BRep mode 1).

    Same arguments and result as :func:`write_step`; the face names go into the
    entities' name fields (property 406).
    """
    if cad_format(path) != "iges":
        raise ParameterError(f"{path}: write_iges needs a .iges or .igs path")
    assembled, trimmed = _assembled(patches, sew, tolerance_mm)
    _init_translators()
    with occ_errors(f"writing {path}"):
        _set("write.iges.unit", "MM")
        _set("write.iges.brep.mode", 1)
        doc = _document(assembled, product_name)
        writer = IGESCAFControl_Writer()
        writer.SetNameMode(True)
        if not writer.Transfer(doc):
            raise ExportError(f"{path}: IGES translation failed")
        writer.ComputeModel()
        # IGESControl_Writer::Write prints reals with 10 significant digits (1e-5 mm
        # at 100 m from the origin); we print the 15 the global section declares.
        printer = IGESData_IGESWriter(writer.Model())
        printer.FloatWriter().SetFormat("%.14E")
        printer.FloatWriter().SetZeroSuppress(False)
        printer.SendModel(IGESSelect_WorkLibrary.DefineProtocol_s())
        buf = io.BytesIO()
        if not printer.Print(buf):
            raise ExportError(f"{path}: IGES write failed")
        with atomic_target(path) as tmp, open(tmp, "wb") as fh:
            fh.write(buf.getvalue())
    return _report(path, "iges", assembled, trimmed)


# ----------------------------------------------------------------- reading


def _doc_shape_and_names(doc: TDocStd_Document) -> tuple[TopoDS_Shape, list[str | None]]:
    """The document's shape (its free shapes, in a compound if several) and the name
    of each of its faces (``None`` where the file has none), in face order."""
    tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    labels = Sequence_TDF_Label()
    tool.GetFreeShapes(labels)
    tops = [labels.Value(i) for i in range(1, labels.Length() + 1)]
    if not tops:
        return TopoDS_Shape(), []
    if len(tops) == 1:
        shape = tool.GetShape_s(tops[0])
    else:
        builder = BRep_Builder()
        shape = TopoDS_Compound()
        builder.MakeCompound(shape)
        for label in tops:
            builder.Add(shape, tool.GetShape_s(label))
    face_map = IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()
    TopExp.MapShapes_s(shape, TopAbs_FACE, face_map)
    names: list[str | None] = [None] * face_map.Extent()
    stack = list(tops)
    while stack:
        label = stack.pop()
        subs = Sequence_TDF_Label()
        tool.GetSubShapes_s(label, subs)
        for j in range(1, subs.Length() + 1):
            sub = subs.Value(j)
            stack.append(sub)
            attr = TDataStd_Name()
            idx = face_map.FindIndex(tool.GetShape_s(sub))
            if idx > 0 and sub.FindAttribute(TDataStd_Name.GetID_s(), attr):
                names[idx - 1] = attr.Get().ToExtString()
    return shape, names


def read_shape(
    path: str | os.PathLike,
) -> tuple[TopoDS_Shape, list[tuple[str | None, TopoDS_Face]]]:
    """Read a STEP or IGES file: (shape, [(face name or None, face), ...]).

    STEP is read through XCAF so the face names written by :func:`write_step` come
    back; IGES through ``IGESControl_Reader`` (names are written but not read back)
    with ``read.iges.bspline.continuity = 0`` so that C0 surfaces are not split into
    extra faces. Faces are in ``TopExp_Explorer`` order. Raises ExportError if the
    file is missing, unreadable or holds no face.
    """
    p = Path(path)
    fmt = cad_format(p)
    if not p.is_file():
        raise ExportError(f"{p}: no such file")
    _init_translators()
    with occ_errors(f"reading {p}"):
        if fmt == "step":
            _set("read.stepcaf.subshapes.name", 1)
            doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
            reader = STEPCAFControl_Reader()
            reader.SetNameMode(True)
            status = reader.ReadFile(str(p))
            if status != IFSelect_ReturnStatus.IFSelect_RetDone:
                raise ExportError(f"{p}: not a readable STEP file ({status.name})")
            if not reader.Transfer(doc):
                raise ExportError(f"{p}: STEP transfer failed")
            shape, names = _doc_shape_and_names(doc)
        else:
            _set("read.iges.bspline.continuity", 0)
            reader = IGESControl_Reader()
            status = reader.ReadFile(str(p))
            if status != IFSelect_ReturnStatus.IFSelect_RetDone:
                raise ExportError(f"{p}: not a readable IGES file ({status.name})")
            reader.TransferRoots()
            shape = reader.OneShape()
            names = []
        if shape.IsNull():
            raise ExportError(f"{p}: the file holds no shape")
        faces = faces_of(shape)
    if not faces:
        raise ExportError(f"{p}: the file holds no face")
    if len(names) != len(faces):
        names = [None] * len(faces)
    return shape, list(zip(names, faces, strict=True))
