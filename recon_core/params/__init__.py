"""Typed parameters of every stage (pydantic), composed into :class:`PipelineParams`.

Only pydantic here: the API imports this package for ``/v1/options`` and must not
pull in the geometry stack. One file per stage; every field has a default, a unit
(in its name or description) and a range. Algorithms take plain values; the
pipeline reads these models and passes the values on.
"""

from __future__ import annotations

from .pipeline import PipelineParams

__all__ = ["PipelineParams"]
