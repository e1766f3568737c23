"""Views and clouds in the workspace: npz arrays plus a small JSON sidecar."""

from __future__ import annotations

import json

import numpy as np

from ..types import View
from .workspace import Workspace

_ARRAYS = ("points", "normals", "intensity", "row", "col", "T_world_view_hint")


def save_view(ws: Workspace, rel: str, view: View) -> None:
    """Write a View as ``rel`` (npz) with name, source and meta inside."""
    header = {"name": view.name, "source": view.source, "meta": view.meta}
    ws.write_arrays(rel, header=np.frombuffer(json.dumps(header, default=str).encode(), np.uint8),
                    **{k: getattr(view, k) for k in _ARRAYS})


def load_view(ws: Workspace, rel: str) -> View:
    a = ws.read_arrays(rel)
    header = json.loads(a.pop("header").tobytes().decode())
    return View(name=header["name"], source=header["source"], meta=header["meta"],
                **{k: a.get(k) for k in _ARRAYS})
