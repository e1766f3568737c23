"""geomdl's JSON exchange format (``geomdl.exchange.export_json`` / ``import_json``).

geomdl's exporter drops surface names (its importer reads a ``"name"`` key); we
write with ``export_json`` and then add each patch's name to its entry, so the file
stays readable by plain ``geomdl.exchange.import_json`` and the names come back.
Floats are written by ``json`` (shortest round-trip repr), so the round trip is
exact.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
from geomdl import NURBS, exchange, multi
from geomdl.exceptions import GeomdlException

from ..bspline import SurfaceArrays, surface_from_geomdl, surface_to_geomdl
from ..errors import ExportError, ParameterError
from ._atomic import atomic_target
from ._checks import Patches, check_patches

__all__ = ["write_geomdl_json", "read_geomdl_json"]


def write_geomdl_json(path: str | os.PathLike, patches: Patches) -> None:
    """All patches in one geomdl JSON file (a surface container), names included."""
    items = check_patches(patches)
    if Path(path).suffix.lower() != ".json":
        raise ParameterError(f"{path}: write_geomdl_json needs a .json path")
    # geomdl containers refuse to mix BSpline (dimension 3) and NURBS (4) surfaces:
    # when any patch is rational, all go out as NURBS (unit weights read back as None).
    rational = any(surf.weights is not None for _, surf in items)
    container = multi.SurfaceContainer(
        [_to_geomdl_nurbs(s) if rational else surface_to_geomdl(s) for _, s in items]
    )
    with atomic_target(path) as tmp:
        try:
            exchange.export_json(container, tmp)
        except GeomdlException as exc:
            raise ExportError(f"{path}: geomdl export failed: {exc}") from exc
        with open(tmp, encoding="utf-8") as fh:
            data = json.load(fh)
        entries = data["shape"]["data"]
        if len(entries) != len(items):
            raise ExportError(f"{path}: geomdl wrote {len(entries)} surfaces for {len(items)}")
        for entry, (name, _) in zip(entries, items, strict=True):
            entry["name"] = name
        with open(tmp, "w", encoding="utf-8") as fh:
            json.dump(data, fh, indent=1)


def _to_geomdl_nurbs(surf: SurfaceArrays):
    """A ``geomdl.NURBS.Surface`` (unit weights for a non-rational patch).

    Set through ``ctrlptsw`` (homogeneous ``(w x, w y, w z, w)``, v fastest): geomdl's
    NURBS ``set_ctrlpts`` takes weighted points, so setting Euclidean points there
    and the weights afterwards would drop a coordinate.
    """
    nu, nv, _ = surf.ctrl.shape
    w = np.ones((nu, nv)) if surf.weights is None else np.asarray(surf.weights, dtype=float)
    out = NURBS.Surface()
    out.degree_u, out.degree_v = int(surf.degree_u), int(surf.degree_v)
    homog = np.concatenate([surf.ctrl * w[..., None], w[..., None]], axis=2)
    out.set_ctrlpts(homog.reshape(nu * nv, 4).tolist(), nu, nv)
    out.knotvector_u = np.asarray(surf.knots_u, dtype=float).tolist()
    out.knotvector_v = np.asarray(surf.knots_v, dtype=float).tolist()
    return out


def read_geomdl_json(path: str | os.PathLike) -> list[tuple[str, SurfaceArrays]]:
    """(name, surface) of every surface of a geomdl JSON file."""
    if not Path(path).is_file():
        raise ExportError(f"{path}: no such file")
    try:
        surfaces = exchange.import_json(str(path))
    except (GeomdlException, ValueError, KeyError) as exc:
        raise ExportError(f"{path}: not a geomdl JSON surface file: {exc}") from exc
    return [(str(s.name), surface_from_geomdl(s)) for s in surfaces]
