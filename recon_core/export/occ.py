"""SurfaceArrays <-> OpenCASCADE B-spline surfaces, faces and shape queries.

The bridge between our array form (:class:`recon_core.bspline.SurfaceArrays`) and
OCCT's ``Geom_BSplineSurface`` (OCCT 8 through ``cadquery-ocp-novtk``; the TColgp /
TColStd arrays of OCCT 7 are ``OCP.collections.Array2_gp_Pnt``, ``Array1_double``,
``Array1_int``, ``Array2_double`` there). OCP objects never leave this package.

A clamped knot vector of *The NURBS Book* (eq. 2.13, ``m + 1 = n + p + 2`` values with
the end values repeated ``p + 1`` times) is OCCT's pair *(distinct knots,
multiplicities)* with ``sum(mults) = n_poles + p + 1`` (non-periodic). Poles and
weights are 1-based 2-D arrays, ``Poles(i, j)`` = our ``ctrl[i - 1, j - 1]`` (i along
u). Filling them is a loop over control points (OCCT offers no bulk setter); that is
a few thousand calls for a fitted patch, never a loop over scan points.
"""

from __future__ import annotations

import contextlib
import importlib
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from OCP.BRep import BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace, BRepBuilderAPI_NurbsConvert
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.BRepTools import BRepTools
from OCP.collections import (
    Array1_double,
    Array1_int,
    Array2_double,
    Array2_gp_Pnt,
    IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher,
    IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher,
)
from OCP.Geom import Geom_BSplineSurface, Geom_Surface
from OCP.GeomConvert import GeomConvert
from OCP.gp import gp_Pnt
from OCP.Message import Message, Message_Gravity
from OCP.TopAbs import (
    TopAbs_EDGE,
    TopAbs_FACE,
    TopAbs_REVERSED,
    TopAbs_ShapeEnum,
    TopAbs_SHELL,
)
from OCP.TopExp import TopExp, TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Face, TopoDS_Shape

from ..bspline import SurfaceArrays
from ..errors import ExportError, ParameterError

__all__ = [
    "OCC_ERRORS",
    "occ_errors",
    "to_geom_surface",
    "from_geom_surface",
    "make_face",
    "face_surface",
    "face_uv_bounds",
    "faces_of",
    "count_shapes",
    "edge_face_counts",
    "shape_valid",
    "FaceTriangulation",
    "triangulate_faces",
]


def _collect_occ_errors() -> tuple[type[BaseException], ...]:
    """Every exception class OCP maps OCCT's Standard_Failure family to.

    pybind11 exposes each OCCT exception as its own Python class deriving directly
    from ``Exception`` (not from ``Standard_Failure``), so we gather them by module.
    """
    found: list[type[BaseException]] = [RuntimeError]
    for name in ("OCP.Standard", "OCP.StdFail", "OCP.Geom", "OCP.gp", "OCP.BRepBuilderAPI"):
        with contextlib.suppress(ImportError):
            mod = importlib.import_module(name)
            for attr in dir(mod):
                obj = getattr(mod, attr)
                if isinstance(obj, type) and issubclass(obj, Exception):
                    found.append(obj)
    return tuple(dict.fromkeys(found))


OCC_ERRORS = _collect_occ_errors()


@contextlib.contextmanager
def occ_errors(what: str) -> Iterator[None]:
    """Re-raise OCCT failures inside the block as :class:`ExportError` naming ``what``."""
    try:
        yield
    except OCC_ERRORS as exc:  # mapped at the boundary, see recon_core.errors
        raise ExportError(f"{what}: OpenCASCADE failed: {type(exc).__name__}: {exc}") from exc


def _quiet_occt() -> None:
    """Keep OCCT's translators from printing statistics to stdout (library code is silent).

    Raises the trace level of the default messenger's printers to ``Message_Fail``;
    this is process-wide, which is what every OCCT user in this process wants.
    """
    printers = Message.DefaultMessenger_s().Printers()
    for i in range(1, printers.Length() + 1):
        printers.Value(i).SetTraceLevel(Message_Gravity.Message_Fail)


_quiet_occt()


# ----------------------------------------------------------------- knots


def _knots_and_mults(knots: np.ndarray, degree: int, n_ctrl: int, axis: str):
    """OCCT's (distinct knots, multiplicities) of a clamped flat knot vector.

    Validates what OCCT would otherwise reject with an opaque construction error:
    length ``n + p + 1``, non-decreasing, clamped ends, interior multiplicity <= p.
    """
    k = np.asarray(knots, dtype=float)
    if k.ndim != 1 or k.shape[0] != n_ctrl + degree + 1:
        raise ParameterError(
            f"knots_{axis}: {k.shape[0] if k.ndim == 1 else k.shape} values for {n_ctrl} "
            f"control points of degree {degree}; need {n_ctrl + degree + 1}"
        )
    if not np.all(np.isfinite(k)) or np.any(np.diff(k) < 0):
        raise ParameterError(f"knots_{axis} must be finite and non-decreasing")
    vals, mults = np.unique(k, return_counts=True)
    if len(vals) < 2:
        raise ParameterError(f"knots_{axis}: empty parameter range")
    if mults[0] != degree + 1 or mults[-1] != degree + 1:
        raise ParameterError(
            f"knots_{axis} must be clamped (end values repeated degree + 1 = {degree + 1} times)"
        )
    if len(mults) > 2 and mults[1:-1].max() > degree:
        raise ParameterError(f"knots_{axis}: interior multiplicity above the degree {degree}")
    span = vals[-1] - vals[0]
    if np.min(np.diff(vals)) <= 1e-12 * max(span, 1.0):
        raise ParameterError(f"knots_{axis}: distinct knots closer than 1e-12 of the range")
    a_k = Array1_double(1, len(vals))
    a_m = Array1_int(1, len(vals))
    for i, (val, mult) in enumerate(zip(vals.tolist(), mults.tolist(), strict=True), start=1):
        a_k.SetValue(i, val)
        a_m.SetValue(i, mult)
    return a_k, a_m


def to_geom_surface(surf: SurfaceArrays) -> Geom_BSplineSurface:
    """An OCCT ``Geom_BSplineSurface`` with the same poles, weights and knots.

    Rational when ``surf.weights`` is set (homogeneous form of *The NURBS Book*
    eq. 4.15 in both libraries: poles are Euclidean, weights separate).
    """
    ctrl = np.asarray(surf.ctrl, dtype=float)
    if ctrl.ndim != 3 or ctrl.shape[2] != 3:
        raise ParameterError(f"ctrl must be (n_u, n_v, 3), got {ctrl.shape}")
    nu, nv, _ = ctrl.shape
    pu, pv = int(surf.degree_u), int(surf.degree_v)
    max_deg = Geom_BSplineSurface.MaxDegree_s()
    for deg, n, axis in ((pu, nu, "u"), (pv, nv, "v")):
        if not 1 <= deg <= max_deg:
            raise ParameterError(f"degree_{axis} = {deg} outside 1..{max_deg}")
        if n < deg + 1:
            raise ParameterError(f"{n} control points along {axis} for degree {deg}")
    if not np.all(np.isfinite(ctrl)):
        raise ParameterError("ctrl has non-finite values")
    ku, mu = _knots_and_mults(surf.knots_u, pu, nu, "u")
    kv, mv = _knots_and_mults(surf.knots_v, pv, nv, "v")
    poles = Array2_gp_Pnt(1, nu, 1, nv)
    for i, row in enumerate(ctrl.tolist(), start=1):
        for j, (x, y, z) in enumerate(row, start=1):
            poles.SetValue(i, j, gp_Pnt(x, y, z))
    with occ_errors("Geom_BSplineSurface"):
        if surf.weights is None:
            return Geom_BSplineSurface(poles, ku, kv, mu, mv, pu, pv, False, False)
        w = np.asarray(surf.weights, dtype=float)
        if w.shape != (nu, nv) or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ParameterError(f"weights must be ({nu}, {nv}) positive, got {w.shape}")
        weights = Array2_double(1, nu, 1, nv)
        for i, row in enumerate(w.tolist(), start=1):
            for j, val in enumerate(row, start=1):
                weights.SetValue(i, j, val)
        return Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, pu, pv, False, False)


def from_geom_surface(geom: Geom_Surface) -> SurfaceArrays:
    """:class:`SurfaceArrays` of any OCCT surface.

    A ``Geom_BSplineSurface`` is read exactly; anything else (plane, cylinder,
    trimmed or offset surface, Bezier) is converted first with
    ``GeomConvert::SurfaceToBSplineSurface`` (exact for elementary surfaces of a
    bounded range). Periodic B-splines are made non-periodic (clamped) on a copy.
    Weights that are all 1 are returned as ``None`` (like the geomdl bridge).
    """
    with occ_errors("converting a surface to B-spline"):
        if not isinstance(geom, Geom_BSplineSurface):
            geom = GeomConvert.SurfaceToBSplineSurface_s(geom)
        if geom.IsUPeriodic() or geom.IsVPeriodic():
            geom = geom.Copy()  # the binding returns the most derived type
            if not isinstance(geom, Geom_BSplineSurface):
                raise ExportError("copying a periodic B-spline surface failed")
            if geom.IsUPeriodic():
                geom.SetUNotPeriodic()
            if geom.IsVPeriodic():
                geom.SetVNotPeriodic()
        nu, nv = geom.NbUPoles(), geom.NbVPoles()
        # Out-parameter forms only: the by-value getters (Poles(), Weights()) of this
        # OCP build free their arrays twice (observed: "double free detected").
        poles = Array2_gp_Pnt(1, nu, 1, nv)
        geom.Poles(poles)
        ctrl = np.array(
            [[poles.Value(i, j).Coord() for j in range(1, nv + 1)] for i in range(1, nu + 1)],
            dtype=float,
        )
        knots = []
        for n_knots, getter in (
            (nu + geom.UDegree() + 1, geom.UKnotSequence),
            (nv + geom.VDegree() + 1, geom.VKnotSequence),
        ):
            seq = Array1_double(1, n_knots)
            getter(seq)
            knots.append(np.array([seq.Value(i) for i in range(1, n_knots + 1)]))
        knots_u, knots_v = knots
        weights = None
        if geom.IsURational() or geom.IsVRational():
            wa = Array2_double(1, nu, 1, nv)
            geom.Weights(wa)
            weights = np.array(
                [[wa.Value(i, j) for j in range(1, nv + 1)] for i in range(1, nu + 1)]
            )
            if np.allclose(weights, 1.0, rtol=0.0, atol=1e-15):
                weights = None
    return SurfaceArrays(
        degree_u=int(geom.UDegree()),
        degree_v=int(geom.VDegree()),
        knots_u=knots_u,
        knots_v=knots_v,
        ctrl=ctrl,
        weights=weights,
    )


# ----------------------------------------------------------------- faces


def make_face(surf: SurfaceArrays, tolerance_mm: float = 1e-6) -> TopoDS_Face:
    """A face bounded by the natural boundary of the patch (``BRepBuilderAPI_MakeFace``).

    ``tolerance_mm`` is the degeneracy tolerance: a boundary whose 3-D length is
    below it becomes a degenerated edge (a blade tip collapsed to a point).
    """
    geom = to_geom_surface(surf)
    with occ_errors("BRepBuilderAPI_MakeFace"):
        maker = BRepBuilderAPI_MakeFace(geom, float(tolerance_mm))
        if not maker.IsDone():
            raise ExportError(f"BRepBuilderAPI_MakeFace failed: error {maker.Error()}")
        return maker.Face()


def face_surface(face: TopoDS_Face) -> SurfaceArrays:
    """The face's surface as B-spline arrays, with the face's location applied.

    ``BRep_Tool::Surface(F)`` (location applied); surfaces that are not B-splines are
    converted by :func:`from_geom_surface`, falling back to
    ``BRepBuilderAPI_NurbsConvert`` on the face when the direct conversion fails.
    """
    with occ_errors("reading a face surface"):
        geom = BRep_Tool.Surface_s(face)
    try:
        return from_geom_surface(geom)
    except ExportError:
        with occ_errors("BRepBuilderAPI_NurbsConvert"):
            conv = BRepBuilderAPI_NurbsConvert(face, True)
            nurbs_face = TopoDS.Face(conv.Shape())
            return from_geom_surface(BRep_Tool.Surface_s(nurbs_face))


def face_uv_bounds(face: TopoDS_Face) -> tuple[float, float, float, float]:
    """(u_min, u_max, v_min, v_max) of the face's boundary in its surface's parameters."""
    with occ_errors("BRepTools::UVBounds"):
        return BRepTools.UVBounds_s(face)


# ----------------------------------------------------------------- shape queries


def faces_of(shape: TopoDS_Shape) -> list[TopoDS_Face]:
    """The faces of a shape in ``TopExp_Explorer`` order."""
    out = []
    exp = TopExp_Explorer(shape, TopAbs_FACE)
    while exp.More():
        out.append(TopoDS.Face(exp.Current()))
        exp.Next()
    return out


def count_shapes(shape: TopoDS_Shape, kind: TopAbs_ShapeEnum = TopAbs_SHELL) -> int:
    """Number of distinct sub-shapes of a type (``TopExp::MapShapes``)."""
    seen = IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()
    TopExp.MapShapes_s(shape, kind, seen)
    return int(seen.Extent())


def edge_face_counts(shape: TopoDS_Shape) -> np.ndarray:
    """For every non-degenerated edge, how many faces use it (1: free boundary edge,
    2: an edge shared by two faces; a seam counts as shared)."""
    ancestors = IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher()
    TopExp.MapShapesAndUniqueAncestors_s(shape, TopAbs_EDGE, TopAbs_FACE, ancestors)
    counts = []
    for i in range(1, ancestors.Extent() + 1):
        edge = TopoDS.Edge(ancestors.FindKey(i))
        if BRep_Tool.Degenerated_s(edge):
            continue
        faces = ancestors.FindFromIndex(i)
        n_faces = faces.Size()
        if n_faces == 1 and BRep_Tool.IsClosed_s(edge, TopoDS.Face(faces.First())):
            n_faces = 2  # a seam: both sides belong to the same face
        counts.append(n_faces)
    return np.asarray(counts, dtype=np.int64)


def shape_valid(shape: TopoDS_Shape) -> bool:
    """``BRepCheck_Analyzer(shape).IsValid()`` (geometry and topology checks)."""
    with occ_errors("BRepCheck_Analyzer"):
        return bool(BRepCheck_Analyzer(shape).IsValid())


# ----------------------------------------------------------------- triangulation


@dataclass(frozen=True, eq=False)
class FaceTriangulation:
    """One face's ``BRepMesh`` triangulation as arrays.

    Attributes:
        nodes: (N, 3) float64 millimetres (face location applied).
        uv: (N, 2) float64 parameters of the nodes on the face's surface.
        triangles: (M, 3) int64, 0-based, counter-clockwise seen along the face's
            outward normal (flipped for REVERSED faces).
        reversed: the face is REVERSED in its shell (its normal is -S_u x S_v).
    """

    nodes: np.ndarray
    uv: np.ndarray
    triangles: np.ndarray
    reversed: bool


def triangulate_faces(
    faces: list[TopoDS_Face], deflection_mm: float, angular_rad: float = 0.5
) -> list[FaceTriangulation]:
    """``BRepMesh_IncrementalMesh`` of each face (linear deflection ``deflection_mm``,
    angular deflection ``angular_rad``) and its nodes, UVs and triangles.

    OCCT gives no bulk access to ``Poly_Triangulation``: nodes are read one call
    each (about 3 us per node on this machine), the only per-node loop in the
    package, confined to this bridge.
    """
    out = []
    with occ_errors("BRepMesh_IncrementalMesh"):
        for face in faces:
            mesher = BRepMesh_IncrementalMesh(face, float(deflection_mm), False, angular_rad, False)
            if not mesher.IsDone():
                raise ExportError("BRepMesh could not triangulate a face")
            loc = TopLoc_Location()
            tri = BRep_Tool.Triangulation_s(face, loc)
            if tri is None or tri.NbNodes() == 0:
                raise ExportError("a face has no triangulation after BRepMesh")
            n_nodes, n_tris = tri.NbNodes(), tri.NbTriangles()
            nodes = np.array([tri.Node(i).Coord() for i in range(1, n_nodes + 1)], dtype=float)
            uv = np.array([tri.UVNode(i).Coord() for i in range(1, n_nodes + 1)], dtype=float)
            tris = np.array([tri.Triangle(i).Get() for i in range(1, n_tris + 1)], dtype=np.int64)
            tris = tris.reshape(-1, 3) - 1
            if not loc.IsIdentity():
                trsf = loc.Transformation()
                rot = np.array([[trsf.Value(r, c) for c in range(1, 5)] for r in range(1, 4)])
                nodes = nodes @ rot[:, :3].T + rot[:, 3]
            rev = face.Orientation() == TopAbs_REVERSED
            if rev:
                tris = tris[:, ::-1].copy()
            out.append(FaceTriangulation(nodes=nodes, uv=uv, triangles=tris, reversed=rev))
    return out
