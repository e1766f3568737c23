"""Validation of the export inputs (no OpenCASCADE import here)."""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..bspline import SurfaceArrays
from ..errors import ParameterError

#: ``[(name, SurfaceArrays), ...]``, millimetres: the fitting stage's output.
Patches = Sequence[tuple[str, SurfaceArrays]]


def check_patches(patches: Patches) -> list[tuple[str, SurfaceArrays]]:
    """Validate ``[(name, SurfaceArrays), ...]``: non-empty, unique non-empty names."""
    items = list(patches)
    if not items:
        raise ParameterError("no patches to export")
    names: set[str] = set()
    for k, item in enumerate(items):
        if not (isinstance(item, tuple) and len(item) == 2):
            raise ParameterError(f"patch {k}: expected (name, SurfaceArrays), got {type(item)}")
        name, surf = item
        if not isinstance(name, str) or not name.strip():
            raise ParameterError(f"patch {k}: name must be a non-empty string")
        if name in names:
            raise ParameterError(f"patch name {name!r} is used twice")
        if not isinstance(surf, SurfaceArrays):
            raise ParameterError(f"patch {name!r}: expected SurfaceArrays, got {type(surf)}")
        names.add(name)
    return items


def check_tolerance(tolerance_mm: float) -> float:
    tol = float(tolerance_mm)
    if not (math.isfinite(tol) and 0.0 < tol <= 10.0):
        raise ParameterError(f"tolerance_mm must be in (0, 10] mm, got {tolerance_mm}")
    return tol
