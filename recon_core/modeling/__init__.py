"""Traditional modelling (DESIGN §1, point → line → surface): the fitted patches of a
propeller (hub + skinned blades), a hull (skinned sides, least-squares bulb and ends)
or any other object (least-squares height-field patches).

    propeller   segmentation, blade sections and table, skinned blades, hub
    hull        hull frame, stations / waterlines / offsets, skinned sides, bulb, ends
    generic     patches by normal direction, each a least-squares height field
    detect      which of the three an unlabelled cloud is
"""

from .result import ModelResult, Patch

__all__ = ["ModelResult", "Patch"]
