"""Which kind of object a cloud is, when the job does not say.

From the principal extents e1 >= e2 >= e3 of the cloud: a hull is long and slender
(e1 > 2.5 e2); a propeller is a disc (e2 > 0.75 e1: its blades spread evenly about the
shaft) whose angular occupancy about the fitted shaft shows a clear Z-fold harmonic.
Anything else is generic.
"""

from __future__ import annotations

import numpy as np

from ..errors import ReconError

HULL_SLENDERNESS = 2.5
DISC_RATIO = 0.75
HARMONIC_RATIO = 0.25


def principal_extents(points: np.ndarray) -> np.ndarray:
    c = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points[:: max(1, points.shape[0] // 50_000)] - c, full_matrices=False)
    return np.sort(np.ptp((points - c) @ vt.T, axis=0))[::-1]


def detect_kind(points: np.ndarray, normals: np.ndarray | None) -> str:
    """"propeller", "hull" or "generic" (module doc)."""
    e = principal_extents(points)
    if e[0] > HULL_SLENDERNESS * e[1]:
        return "hull"
    if e[1] > DISC_RATIO * e[0]:
        from ..segmentation import segment_propeller

        try:
            seg = segment_propeller(points, normals)
        except ReconError:
            return "generic"
        h = np.asarray(seg.harmonics, dtype=float)
        if h[0] > 0 and h[seg.blade_count] >= HARMONIC_RATIO * h[0]:
            return "propeller"
    return "generic"
