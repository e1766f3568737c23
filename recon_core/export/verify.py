"""Reading CAD files back: surfaces, a reference mesh, and the export check.

``verify_cad_file`` is the acceptance test of every STEP / IGES file we write: read
it back with OpenCASCADE, count the faces, run ``BRepCheck_Analyzer`` on the shell,
and sample each read-back face in its own parameter domain (``n_samples`` points,
seeded, uniformly in the face's UV bounds) to measure how far the carried geometry
moved from our own surface (closest points by vectorised Newton, :mod:`.project`).
Trimmed faces carry the untrimmed surface of their patch, so their UV box is
sampled whole (the points are still on the patch; the trim itself is checked by
the face count and ``BRepCheck``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from ..bspline import SurfaceArrays
from ..errors import ExportError, ParameterError
from ..types import Mesh
from ._checks import Patches, check_patches
from .occ import face_surface, face_uv_bounds, shape_valid, triangulate_faces
from .project import closest_points
from .shell import topology_counts
from .step_iges import read_shape
from .trimming import JoinedModel

__all__ = [
    "CadVerification",
    "read_cad_faces",
    "read_cad_surfaces",
    "read_cad_mesh",
    "verify_cad_file",
]


@dataclass(frozen=True)
class CadVerification:
    """The read-back check of one CAD file.

    Attributes:
        n_faces: faces read back.
        expected_faces: faces we wrote (patches, or the trimmed model's faces).
        same_face_count: ``n_faces == expected_faces``.
        n_shells, free_edges, shared_edges: topology of the read-back shape.
        shell_valid: ``BRepCheck_Analyzer`` verdict on the read-back shape.
        max_sample_error_mm: largest distance of a sample on a read-back face to the
            patch it came from (over all faces).
        face_errors_mm: the same per read-back face, in file order.
        matched: for each read-back face, the patch name it was compared with.
        names_read: the file carried the face names (STEP) and they were used.
    """

    n_faces: int
    expected_faces: int
    same_face_count: bool
    n_shells: int
    free_edges: int
    shared_edges: int
    shell_valid: bool
    max_sample_error_mm: float
    face_errors_mm: tuple[float, ...]
    matched: tuple[str, ...]
    names_read: bool

    @property
    def ok(self) -> bool:
        """Same face count, valid shell, and every sample within 1e-4 mm."""
        return self.same_face_count and self.shell_valid and self.max_sample_error_mm <= 1e-4


def read_cad_faces(path: str | os.PathLike) -> list[tuple[str | None, SurfaceArrays]]:
    """(face name or None, surface) of every face of a STEP / IGES file, in file order.

    Each face's surface is returned as B-spline arrays (converted if the file holds
    another surface type); for a trimmed face it is the untrimmed carrier surface.
    """
    _, faces = read_shape(path)
    return [(name, face_surface(face)) for name, face in faces]


def read_cad_surfaces(path: str | os.PathLike) -> list[SurfaceArrays]:
    """One :class:`SurfaceArrays` per face of a STEP / IGES file (see :func:`read_cad_faces`)."""
    return [surf for _, surf in read_cad_faces(path)]


def read_cad_mesh(path: str | os.PathLike, deflection_mm: float = 0.05) -> Mesh:
    """A triangle mesh of a CAD model, for inspection against a reference design.

    ``BRepMesh_IncrementalMesh`` with linear deflection ``deflection_mm`` (the
    largest distance of a triangle from the surface) and 0.5 rad angular
    deflection. Nodes shared by neighbouring faces (sewn edges, seams) are merged
    (closer than 1e-7 mm, found with a KD-tree), so a sewn shell gives one connected
    mesh. Vertex normals are the exact surface normals at the nodes' UVs, flipped
    for reversed faces; triangles are oriented to agree with them.
    """
    step = float(deflection_mm)
    if not (np.isfinite(step) and step > 0):
        raise ParameterError(f"deflection_mm must be > 0, got {deflection_mm}")
    _, faces = read_shape(path)
    parts = triangulate_faces([f for _, f in faces], step)
    nodes, normals, tris, offset = [], [], [], 0
    for (_, face), part in zip(faces, parts, strict=True):
        surf = face_surface(face)
        nrm = surf.normals(part.uv[:, 0], part.uv[:, 1])
        nodes.append(part.nodes)
        normals.append(-nrm if part.reversed else nrm)
        tris.append(part.triangles + offset)
        offset += len(part.nodes)
    verts = np.vstack(nodes)
    tri = np.vstack(tris)
    nrm = np.vstack(normals)
    pairs = cKDTree(verts).query_pairs(1e-7, output_type="ndarray").reshape(-1, 2)
    n = len(verts)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, new_index = connected_components(graph, directed=False)  # labels 0..k-1
    _, keep = np.unique(new_index, return_index=True)  # first node of each label
    summed = np.zeros((len(keep), 3))
    np.add.at(summed, new_index, nrm)
    length = np.linalg.norm(summed, axis=1, keepdims=True)
    vnormals = np.divide(summed, length, out=np.zeros_like(summed), where=length > 0)
    tri = new_index[tri]
    tri = tri[(tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])]
    return Mesh(vertices=verts[keep], triangles=tri, vertex_normals=vnormals)


def _sample_uv(bounds, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    u0, u1, v0, v1 = bounds
    return rng.uniform(u0, u1, n), rng.uniform(v0, v1, n)


def verify_cad_file(
    path: str | os.PathLike,
    patches: Patches,
    n_samples: int = 1000,
    *,
    model: JoinedModel | None = None,
    seed: int = 0,
) -> CadVerification:
    """Read a written STEP / IGES file back and compare it with the patches written.

    ``patches`` are the patches given to the writer, or to :func:`trim_and_join`
    when the file was written from its ``model`` (then the expected face count is
    the model's, and every trimmed piece is compared with the patch it was cut
    from). Each read-back face is compared with the patch of its name (STEP) or,
    where the file carries no names (IGES), with the patch nearest to 25 of its
    samples.
    """
    return _verify(path, check_patches(patches), model, n_samples, seed)


def _verify(path, items, model: JoinedModel | None, n_samples: int, seed: int):
    if not 1 <= int(n_samples) <= 1_000_000:
        raise ParameterError(f"n_samples must be in 1..1e6, got {n_samples}")
    shape, faces = read_shape(path)
    by_name = dict(items)
    rng = np.random.default_rng(seed)
    names_read = all(_patch_of(name, by_name) is not None for name, _ in faces)
    errors, matched = [], []
    for name, face in faces:
        surf = face_surface(face)
        u, v = _sample_uv(face_uv_bounds(face), int(n_samples), rng)
        pts = surf.evaluate(u, v)
        target = (_patch_of(name, by_name) if names_read else None) or _nearest_patch(
            pts[:: max(1, len(pts) // 25)], items
        )
        proj = closest_points(by_name[target], pts, seeds_uv=(u, v))
        errors.append(float(proj.distance.max()))
        matched.append(target)
    n_shells, free, shared = topology_counts(shape)
    expected = model.n_faces if model is not None else len(items)
    return CadVerification(
        n_faces=len(faces),
        expected_faces=expected,
        same_face_count=len(faces) == expected,
        n_shells=n_shells,
        free_edges=free,
        shared_edges=shared,
        shell_valid=shape_valid(shape),
        max_sample_error_mm=max(errors),
        face_errors_mm=tuple(errors),
        matched=tuple(matched),
        names_read=names_read,
    )


def _patch_of(name: str | None, by_name: dict) -> str | None:
    """The patch a face name refers to: the name itself, or for a trimmed piece
    ``<patch>#<k>`` the patch; None if the name is unknown."""
    if name is None:
        return None
    if name in by_name:
        return name
    base = name.rsplit("#", 1)[0]
    return base if base in by_name else None


def _nearest_patch(points: np.ndarray, items) -> str:
    """The patch with the smallest median distance to ``points``."""
    best, best_d = None, np.inf
    for name, surf in items:
        d = float(np.median(closest_points(surf, points, n_starts=2).distance))
        if d < best_d:
            best, best_d = name, d
    if best is None:
        raise ExportError("no patch to compare the read-back faces with")
    return best
