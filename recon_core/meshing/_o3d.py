"""Conversions between our arrays and Open3D objects (Open3D stays inside meshing)."""

from __future__ import annotations

import numpy as np
import open3d as o3d

from ..types import Mesh


def o3d_cloud(points: np.ndarray, normals: np.ndarray | None = None) -> o3d.geometry.PointCloud:
    pcd = o3d.geometry.PointCloud(
        o3d.utility.Vector3dVector(np.ascontiguousarray(points, dtype=np.float64))
    )
    if normals is not None:
        pcd.normals = o3d.utility.Vector3dVector(np.ascontiguousarray(normals, dtype=np.float64))
    return pcd


def o3d_mesh(mesh: Mesh) -> o3d.geometry.TriangleMesh:
    m = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(np.ascontiguousarray(mesh.vertices, dtype=np.float64)),
        o3d.utility.Vector3iVector(np.ascontiguousarray(mesh.triangles, dtype=np.int32)),
    )
    if mesh.vertex_normals is not None:
        m.vertex_normals = o3d.utility.Vector3dVector(
            np.ascontiguousarray(mesh.vertex_normals, dtype=np.float64)
        )
    return m


def mesh_arrays(m: o3d.geometry.TriangleMesh) -> tuple[np.ndarray, np.ndarray]:
    """(V, 3) float64 vertices and (F, 3) int64 triangles, copied out of Open3D."""
    return np.asarray(m.vertices, dtype=np.float64).copy(), np.asarray(
        m.triangles, dtype=np.int64
    ).copy()
