"""Small dataclasses shared by several stages.

Each stage module defines its own result types; only what crosses stages lives here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from .errors import CancelledError

#: progress(fraction in 0..1, message) -> None; raise CancelledError (or return
#: False) to stop. Stages call it between and inside long steps.
ProgressFn = Callable[[float, str], "bool | None"]


def no_progress(fraction: float, message: str) -> None:
    """The default progress callback: does nothing."""


def report_progress(progress: ProgressFn | None, fraction: float, message: str) -> None:
    """Call ``progress`` and turn an explicit ``False`` into :class:`CancelledError`."""
    if progress is None:
        return
    if progress(min(max(fraction, 0.0), 1.0), message) is False:
        raise CancelledError(message)


@dataclass(frozen=True, eq=False)
class View:
    """One scanner station (one scan) in its own frame.

    Attributes:
        name: the input file name, with ``#<index>`` for a multi-scan E57.
        points: (N, 3) float64, millimetres, in the view's own frame.
        normals: (N, 3) float64 unit vectors or None.
        intensity: (N,) float64 or None.
        row, col: (N,) int32 scan-line order (structured grids) or None.
        T_world_view_hint: (4, 4) float64 pose from the file (E57 pose) or None;
            translation in millimetres.
        source: the path the view was read from ("" for generated views).
    """

    name: str
    points: np.ndarray
    normals: np.ndarray | None = None
    intensity: np.ndarray | None = None
    row: np.ndarray | None = None
    col: np.ndarray | None = None
    T_world_view_hint: np.ndarray | None = None
    source: str = ""
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.points.shape[0])

    @property
    def is_structured(self) -> bool:
        return self.row is not None and self.col is not None

    def subset(self, mask_or_index: np.ndarray) -> View:
        """The same view restricted to a boolean mask or an index array."""

        def take(a: np.ndarray | None) -> np.ndarray | None:
            return None if a is None else a[mask_or_index]

        meta = self.meta
        scalars = meta.get("scalars") if isinstance(meta, dict) else None
        if isinstance(scalars, dict):  # the file's extra per-point properties
            meta = {**meta, "scalars": {k: np.asarray(v)[mask_or_index] for k, v in scalars.items()}}
        return replace(
            self,
            points=self.points[mask_or_index],
            normals=take(self.normals),
            intensity=take(self.intensity),
            row=take(self.row),
            col=take(self.col),
            meta=meta,
        )


def transform_points(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a (4, 4) rigid transform to (N, 3) points (column-vector convention)."""
    return points @ T[:3, :3].T + T[:3, 3]


def transform_normals(T: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Rotate (N, 3) normals by the rotation part of a rigid transform."""
    return normals @ T[:3, :3].T


def dot_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot products of (..., 3) arrays, shape (...): ``np.sum(a * b, axis=-1)``
    to the last bit (the same rounded products, added left to right), 4-7 times faster
    on (N, 3) arrays, where NumPy's reduction over the short last axis is slow."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def invert_rigid(T: np.ndarray) -> np.ndarray:
    """Inverse of a rigid (4, 4) transform without a general matrix inverse."""
    R = T[:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ T[:3, 3]
    return out


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh in millimetres.

    Attributes:
        vertices: (V, 3) float64.
        triangles: (F, 3) int64 vertex indices, counter-clockwise seen from outside
            (where an outside exists; hull and blade shells may be open).
        vertex_normals: (V, 3) float64 unit vectors or None.
        vertex_scalars: named (V,) float64 arrays (densities, deviation, ...).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    vertex_normals: np.ndarray | None = None
    vertex_scalars: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_triangles(self) -> int:
        return int(self.triangles.shape[0])
