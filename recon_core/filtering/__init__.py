"""Filtering: chord deviation on scan lines, outliers, voxel thinning, bilateral filter.

One module per step of the method (DESIGN §1); every step returns a keep-mask (or
indices, or new points) and a :class:`FilterStepReport`:

    scanlines   structured lines (row/col) and lines built by slicing
    chord       chord deviation: spike removal and simplification (formula (8), corrected)
    outliers    statistical and radius outlier removal
    thinning    voxel thinning (indices of kept points)
    normals     PCA normals (Open3D) oriented towards the scanner
    bilateral   bilateral filter for points (Fleishman et al. 2003)
    chain       filter_view (per view, own frame) and filter_merged (merged cloud)
"""

from .bilateral import bilateral_filter, normal_noise_scale
from .chain import filter_merged, filter_view, view_line_sets
from .chord import chord_heights, estimate_chord_noise, remove_chord_noise, simplify_chord
from .normals import estimate_normals
from .outliers import radius_outliers, statistical_outliers
from .report import FilterStepReport
from .scanlines import ScanLines, sliced_line_sets, sliced_lines, slicing_axes, structured_lines
from .spacing import estimate_spacing
from .thinning import voxel_keys, voxel_thin

__all__ = [
    "FilterStepReport",
    "ScanLines",
    "bilateral_filter",
    "chord_heights",
    "estimate_chord_noise",
    "estimate_normals",
    "estimate_spacing",
    "filter_merged",
    "filter_view",
    "normal_noise_scale",
    "radius_outliers",
    "remove_chord_noise",
    "simplify_chord",
    "sliced_line_sets",
    "sliced_lines",
    "slicing_axes",
    "statistical_outliers",
    "structured_lines",
    "view_line_sets",
    "voxel_keys",
    "voxel_thin",
]
