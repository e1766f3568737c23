"""Screened Poisson in a child process.

``python -m recon_core.meshing._poisson_child IN OUT DEPTH SCALE THREADS``: IN is an
npz with ``points`` and ``normals``; OUT receives ``vertices``, ``triangles`` and
``density``. See :func:`recon_core.meshing.poisson.run_poisson` for why the solver
runs out of process.
"""

from __future__ import annotations

import sys

import numpy as np


def main(src: str, dst: str, depth: int, scale: float, n_threads: int) -> int:
    import open3d as o3d

    from ._o3d import mesh_arrays, o3d_cloud

    with np.load(src) as z:
        pts, nrm = z["points"], z["normals"]
    raw, dens = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
        o3d_cloud(pts, nrm), depth=depth, scale=scale, n_threads=n_threads)
    V, F = mesh_arrays(raw)
    with open(dst, "wb") as f:
        np.savez(f, vertices=V, triangles=F, density=np.asarray(dens, dtype=np.float64))
    return 0


if __name__ == "__main__":
    a = sys.argv
    sys.exit(main(a[1], a[2], int(a[3]), float(a[4]), int(a[5])))
