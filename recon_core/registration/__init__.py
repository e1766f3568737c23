"""Multi-view registration: pose hints or global matching, ICP, pose graph, joint LS.

The steps, each with plain-array inputs and outputs so the service can spread them
over workers (see :mod:`.multiview` for the method)::

    choose_voxel_size(views) -> float                       # coarse voxel (mm)
    prepare_view(view, voxel_mm, fine_voxel_mm) -> PreparedView
    candidate_pairs(prepared) -> list[(i, j)]
    register_pair(a, b, T_init=None, ...) -> PairResult      # T_a_b maps b into a
    solve_multiview(n_views, pair_results, prepared, params) -> MultiViewResult
    register_views(views, params=None, progress=None) -> MultiViewResult
    merge_views(views, result) -> (points, normals | None, view_index)

and the pieces: :func:`best_fit_transform` / :func:`icp_point_to_point` (the paper's
Besl-McKay SVD form, ours), :func:`pair_confidence` (weak-geometry check).
"""

from .confidence import Confidence, normal_matrix, pair_confidence
from .features import PreparedView, choose_voxel_size, choose_voxel_sizes, prepare_view
from .multiview import candidate_pairs, merge_views, register_views, solve_multiview
from .pairwise import Hypothesis, PairResult, register_pair
from .results import MultiViewResult, PairRegistration, ViewRegistration
from .svd_icp import PointToPointResult, best_fit_transform, icp_point_to_point

__all__ = [
    "Confidence",
    "Hypothesis",
    "MultiViewResult",
    "PairRegistration",
    "PairResult",
    "PointToPointResult",
    "PreparedView",
    "ViewRegistration",
    "best_fit_transform",
    "candidate_pairs",
    "choose_voxel_size",
    "choose_voxel_sizes",
    "icp_point_to_point",
    "merge_views",
    "normal_matrix",
    "pair_confidence",
    "prepare_view",
    "register_pair",
    "register_views",
    "solve_multiview",
]
