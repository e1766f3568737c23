"""Traditional modelling (DESIGN §1, point → line → surface): the fitted patches of a
propeller (hub + skinned blades), a hull (skinned sides, least-squares bulb and ends)
or any other object (least-squares height-field patches).

    propeller   segmentation, blade sections and table, skinned blades, hub
    hull        hull frame, stations / waterlines / offsets, skinned sides, bulb, ends
    generic     patches by normal direction, each a least-squares height field
    detect      which of the three an unlabelled cloud is
"""

from __future__ import annotations

import numpy as np

from ..params.fitting import FitParams
from ..params.sections import SectionParams, SegmentationParams
from ..types import Mesh, ProgressFn
from .detect import detect_kind
from .result import ModelResult, Patch

__all__ = ["ModelResult", "Patch", "detect_kind", "model_object"]


def model_object(kind: str, points: np.ndarray, normals: np.ndarray | None, mesh: Mesh,
                 segmentation: SegmentationParams, sections: SectionParams, fitting: FitParams,
                 spacing_mm: float, progress: ProgressFn | None = None) -> ModelResult:
    """The traditional model of a registered, filtered cloud and its mesh.

    ``kind``: "propeller", "hull", "generic" or "auto" (:func:`detect_kind`).
    """
    if kind == "auto":
        kind = detect_kind(points, normals)
    if kind == "propeller":
        from .propeller import model_propeller

        return model_propeller(points, normals, mesh, segmentation, sections, fitting, progress)
    if kind == "hull":
        from .hull import model_hull

        return model_hull(points, normals, mesh, segmentation, sections, fitting, progress)
    from .generic import model_generic

    return model_generic(points, normals, fitting, spacing_mm, progress)
