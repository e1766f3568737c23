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


def to_jsonable(obj):
    """A (nested) frozen dataclass as JSON-ready data: arrays as lists, exactly
    (floats survive JSON's repr round trip), nested dataclasses and tuples of them."""
    import dataclasses

    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_jsonable(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, np.ndarray):
        return {"__array__": obj.tolist(), "dtype": str(obj.dtype)}
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(x) for x in obj]
    if isinstance(obj, dict):
        return {k: to_jsonable(v) for k, v in obj.items()}
    return obj


def from_jsonable(cls, data):
    """Inverse of :func:`to_jsonable` for dataclass ``cls`` (field types from its hints)."""
    import dataclasses
    import typing

    hints = typing.get_type_hints(cls)

    def conv(tp, value):
        if isinstance(value, dict) and "__array__" in value:
            return np.asarray(value["__array__"], dtype=value["dtype"])
        origin = typing.get_origin(tp)
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if dataclasses.is_dataclass(tp) and isinstance(value, dict):
            return from_jsonable(tp, value)
        if origin in (tuple, list) and args and isinstance(value, list):
            inner = args[0]
            items = [conv(inner, v) for v in value]
            return tuple(items) if origin is tuple else items
        if origin is typing.Union or origin is getattr(__import__("types"), "UnionType", None):
            for a in args:
                if dataclasses.is_dataclass(a) and isinstance(value, dict):
                    return from_jsonable(a, value)
        return value

    return cls(**{f.name: conv(hints.get(f.name), data[f.name])
                  for f in dataclasses.fields(cls) if f.name in data})
