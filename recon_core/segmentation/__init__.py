"""Segmentation (DESIGN §1, the paper's "the mesh gives boundaries"): a propeller cloud
into hub and blades with its axis, radii, blade count and handedness; a hull into named
regions, with its axes and an automatic bulbous-bow detector.

    axis        inertia-tensor start, robust hub-cylinder fit, tip-radius edge fit
    blades      blade count (angular occupancy harmonics), blade point sets, handedness
    propeller   segment_propeller → PropellerSegmentation (frame T_world_prop)
    hull        detect_hull_axes → HullFrame, detect_bulb → Bulb | None, split_hull
"""

from .blades import HUB, UNASSIGNED
from .hull import Bulb, HullFrame, HullSplit, detect_bulb, detect_hull_axes, sample_mesh, split_hull
from .propeller import PropellerSegmentation, segment_propeller

__all__ = [
    "HUB", "UNASSIGNED", "Bulb", "HullFrame", "HullSplit", "PropellerSegmentation",
    "detect_bulb", "detect_hull_axes", "sample_mesh", "segment_propeller", "split_hull",
]
