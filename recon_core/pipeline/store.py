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
    (floats survive JSON's repr round trip), nested dataclasses and tuples of them.

    The workspace writes strict JSON (a non-finite float becomes null), so infinities and
    NaNs are kept explicitly: a float as ``{"__float__": "inf"}``, an array's as
    ``"__nonfinite__": [[flat index, "inf" | "-inf" | "nan"], ...]`` beside its list (a
    failed pair's residual is +inf, and must read back as +inf, not as None)."""
    import dataclasses

    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_jsonable(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, np.ndarray):
        out = {"__array__": obj.tolist(), "dtype": str(obj.dtype)}
        if obj.dtype.kind == "f" and not np.isfinite(obj).all():
            flat = obj.ravel()
            bad = np.flatnonzero(~np.isfinite(flat))
            out["__nonfinite__"] = [[int(i), repr(float(flat[i]))] for i in bad]
        return out
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not np.isfinite(obj):
        return {"__float__": repr(obj)}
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
        if isinstance(value, dict) and "__float__" in value:
            return float(value["__float__"])
        if isinstance(value, dict) and "__array__" in value:
            bad = value.get("__nonfinite__") or []
            if not bad:
                return np.asarray(value["__array__"], dtype=value["dtype"])
            a = np.asarray(value["__array__"], dtype=object)
            a[a == None] = 0.0  # noqa: E711 (elementwise): the nulls, set from the index below
            a = a.astype(value["dtype"])
            flat = a.reshape(-1)
            for i, text in bad:
                flat[int(i)] = float(text)
            return a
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
