"""The :class:`Section` result type and the mesh checks shared by the section cutters."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from ..types import Mesh

#: section kinds: planes x = const, z = const, y = const, a general plane, a cylinder
KINDS = ("station", "waterline", "buttock", "plane", "cylinder")


@dataclass(frozen=True, eq=False)
class Section:
    """One section of a mesh: ordered polylines on one plane or cylinder.

    Attributes:
        kind: one of :data:`KINDS`.
        value_mm: the plane's offset along ``direction`` (station x, waterline z,
            buttock y) or the cylinder's radius.
        polylines: (K, 3) float64 mm each, in mesh coordinates, consecutive points joined
            by a mesh-triangle chord; a closed polyline repeats its first point at the
            end (``p[0] == p[-1]``).
        closed: one flag per polyline.
        direction: (3,) unit plane normal or cylinder axis.
        origin: (3,) a point of the reference plane (offset 0) or of the axis.
    """

    kind: str
    value_mm: float
    polylines: list[np.ndarray]
    closed: list[bool]
    direction: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))
    origin: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ParameterError(f"section kind must be one of {KINDS}, got {self.kind!r}")
        if len(self.polylines) != len(self.closed):
            raise ParameterError(
                f"{len(self.polylines)} polylines but {len(self.closed)} closed flags"
            )

    @property
    def n_points(self) -> int:
        return int(sum(p.shape[0] for p in self.polylines))

    def lengths_mm(self) -> np.ndarray:
        """(n_polylines,) arc length of every polyline."""
        return np.array([float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
                         for p in self.polylines])

    def to_dict(self) -> dict:
        """JSON-ready description (lists of floats; millimetres)."""
        return {
            "kind": self.kind,
            "value_mm": float(self.value_mm),
            "direction": [float(v) for v in self.direction],
            "origin": [float(v) for v in self.origin],
            "polylines": [
                {"closed": bool(c), "points_mm": np.asarray(p, dtype=float).round(6).tolist()}
                for p, c in zip(self.polylines, self.closed, strict=True)
            ],
        }


def check_section_mesh(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """The mesh's vertices (V, 3) float64 and triangles (F, 3) int64, validated."""
    if not isinstance(mesh, Mesh):
        raise ParameterError(f"expected a recon_core.types.Mesh, got {type(mesh).__name__}")
    V = np.asarray(mesh.vertices, dtype=np.float64)
    F = np.asarray(mesh.triangles)
    if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3:
        raise ParameterError(f"mesh arrays must be (V, 3) and (F, 3), got {V.shape}, {F.shape}")
    if F.shape[0] == 0:
        raise ParameterError("the mesh has no triangles")
    if not np.issubdtype(F.dtype, np.integer):
        raise ParameterError(f"triangles must be integer indices, got {F.dtype}")
    if F.min() < 0 or F.max() >= V.shape[0]:
        raise ParameterError(f"triangle indices outside the {V.shape[0]} vertices")
    if not np.isfinite(V).all():
        raise ParameterError("mesh vertices contain NaN or infinite coordinates")
    return V, F.astype(np.int64, copy=False)


def unit_vector(v, what: str) -> np.ndarray:
    """(3,) unit vector of a finite non-zero 3-vector, else ParameterError."""
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    n = float(np.linalg.norm(a)) if a.shape == (3,) else 0.0
    if a.shape != (3,) or not np.isfinite(a).all() or n == 0.0:
        raise ParameterError(f"{what} must be a finite non-zero 3-vector, got {v!r}")
    return a / n


def point3(v, what: str) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,) or not np.isfinite(a).all():
        raise ParameterError(f"{what} must be a finite 3-vector, got {v!r}")
    return a
