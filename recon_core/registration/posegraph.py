"""Pose-graph optimisation of the chosen edges (Open3D, line process).

Choi, Zhou & Koltun (CVPR 2015, "Robust reconstruction of indoor scenes"), section 4:
nodes are the views' poses ``T_world_view``; each edge (i, j) carries the measured
``T_i_j`` and its 6x6 information matrix (here the point-to-plane normal matrix of the
pair, see :mod:`.pairwise`); tree edges are certain, loop closures uncertain and may be
switched off by the line process (``edge_prune_threshold``). Open3D's convention: an
edge goes from ``source_node_id`` j to ``target_node_id`` i with
``transformation = T_i_j``. The result seeds :mod:`.joint`, which does the accurate work.
"""

from __future__ import annotations

import numpy as np
import open3d as o3d

from .graph import Edge

_reg = o3d.pipelines.registration


def optimise_pose_graph(
    T_world_view: list[np.ndarray],
    edges: list[Edge],
    ref: int,
    max_corr_mm: float,
    prune: float = 0.25,
) -> list[np.ndarray]:
    """Optimised (4, 4) poses; views without edges keep their input pose."""
    pg = _reg.PoseGraph()
    for T in T_world_view:
        pg.nodes.append(_reg.PoseGraphNode(np.asarray(T, dtype=np.float64)))
    for e in edges:
        info = np.asarray(e.information, dtype=np.float64)
        # keep the graph well posed where a pair leaves a motion free (sliding strakes)
        info = info + 1e-6 * max(np.trace(info) / 6.0, 1e-12) * np.eye(6)
        pg.edges.append(
            _reg.PoseGraphEdge(e.j, e.i, np.asarray(e.T_i_j, dtype=np.float64), info,
                               uncertain=not e.tree)
        )
    if not edges:
        return [np.asarray(T).copy() for T in T_world_view]
    option = _reg.GlobalOptimizationOption(
        max_correspondence_distance=max_corr_mm,
        edge_prune_threshold=prune,
        preference_loop_closure=1.0,
        reference_node=ref,
    )
    with o3d.utility.VerbosityContextManager(o3d.utility.VerbosityLevel.Error):
        _reg.global_optimization(
            pg,
            _reg.GlobalOptimizationLevenbergMarquardt(),
            _reg.GlobalOptimizationConvergenceCriteria(),
            option,
        )
    return [np.asarray(node.pose).copy() for node in pg.nodes]
