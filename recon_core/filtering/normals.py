"""Normals by local PCA (Open3D), oriented towards the scanner.

Open3D's ``estimate_normals`` (k nearest neighbours, smallest eigenvector of the local
covariance) is ~4x faster on points in scan or spatial order than on shuffled points
(DESIGN §6: 7.4 s vs 32 s for 5 M points), so callers keep the scan order. PCA normals
have no sign; a view's normals are flipped to face its scanner, which sits at the
origin of the view's own frame.
"""

from __future__ import annotations

import numpy as np
import open3d as o3d

from ..errors import ParameterError
from .report import check_points


def estimate_normals(
    points: np.ndarray, k: int = 20, towards: np.ndarray | None = None
) -> np.ndarray:
    """(N, 3) float64 unit normals of (N, 3) points from their ``k`` nearest neighbours.

    ``towards``: a (3,) location (the scanner) the normals are turned to face, or None
    to leave the signs as PCA gives them.
    """
    pts = check_points(points, min_points=3)
    if k < 3:
        raise ParameterError(f"normals need k >= 3 neighbours, got {k}")
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=int(min(k, pts.shape[0]))))
    normals = np.asarray(pcd.normals).copy()
    if towards is not None:
        loc = np.asarray(towards, dtype=np.float64)
        if loc.shape != (3,) or not np.isfinite(loc).all():
            raise ParameterError(f"towards must be a finite (3,) location, got {towards!r}")
        flip = np.einsum("ij,ij->i", normals, loc - pts) < 0
        normals[flip] *= -1.0
    return normals
