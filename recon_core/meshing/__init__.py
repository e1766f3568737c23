"""Fast modelling (DESIGN §1): triangulate the cloud, then repair and smooth the mesh.

    poisson    screened Poisson (Kazhdan & Hoppe 2013) with density and distance trimming,
               depth from the spacing, a memory estimate that refuses oversized jobs
    pivoting   ball pivoting (Bernardini et al. 1999) with radii from the spacing
    cleanup    Taubin smoothing, small components, repair (numpy: vertex scalars follow)
    ops        sub-meshes, vertex normals, triangle areas, edges
    build      build_mesh: the stage, driven by MeshParams

Numpy arrays and :class:`recon_core.types.Mesh` in and out; Open3D stays inside.
"""

from .build import MeshResult, build_mesh
from .cleanup import remove_small_components, repair, taubin_smooth, triangle_components
from .ops import submesh, triangle_areas, vertex_normals
from .pivoting import ball_pivoting_mesh, ball_pivoting_radii
from .poisson import (
    PoissonResult,
    available_memory_bytes,
    check_poisson_memory,
    choose_poisson_depth,
    poisson_memory_estimate,
    poisson_mesh,
    poisson_reconstruct,
)

__all__ = [
    "MeshResult",
    "PoissonResult",
    "available_memory_bytes",
    "ball_pivoting_mesh",
    "ball_pivoting_radii",
    "build_mesh",
    "check_poisson_memory",
    "choose_poisson_depth",
    "poisson_memory_estimate",
    "poisson_mesh",
    "poisson_reconstruct",
    "remove_small_components",
    "repair",
    "submesh",
    "taubin_smooth",
    "triangle_areas",
    "triangle_components",
    "vertex_normals",
]
