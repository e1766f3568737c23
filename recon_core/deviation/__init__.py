"""Deviation analysis: signed distances of a scan to the fitted surfaces or a reference.

The modules follow the method's steps:

    evaluate       per-span polynomial form of a patch: bulk S and derivatives to order 2
    seed           tessellation + Open3D closest triangles -> starting (patch, u, v)
    newton         point inversion by Newton's method (NURBS Book §6.1), vectorised
    project        the driver: shift, seed, Newton, closest of several patches
    mesh_distance  closest points on a triangle mesh, sign by angle-weighted pseudo-normal
    stats          min / max / mean / std / RMS, percentiles, main range, histogram
    report         DeviationReport over named patches or a mesh
    reference      inspection against an STL / OBJ / STEP / IGES reference model
    pictures       colour-mapped cloud (z-buffered raster) and histogram PNGs
    ply            per-point binary PLY with a ``deviation`` scalar field
    outputs        everything of one report into a directory

Sign convention: d = (P - S) . n with n = S_u x S_v / |S_u x S_v| for patches, the
face normal (right-hand rule) for meshes. Shells are open: there is no inside test.
"""

from .mesh_distance import MeshProjection, project_on_mesh
from .outputs import write_deviation_outputs
from .pictures import (
    DeviationImage,
    plot_deviation_histogram,
    plot_deviation_image,
    rasterize_deviation,
    render_deviation_picture,
)
from .ply import read_deviation_ply, write_deviation_ply
from .project import Projection, project_points
from .reference import cad_deviation_report, load_reference_mesh, reference_deviation_report
from .report import DeviationReport, deviation_report, mesh_deviation_report
from .stats import DeviationStats, deviation_stats

__all__ = [
    "DeviationImage",
    "DeviationReport",
    "DeviationStats",
    "MeshProjection",
    "Projection",
    "cad_deviation_report",
    "deviation_report",
    "deviation_stats",
    "load_reference_mesh",
    "mesh_deviation_report",
    "plot_deviation_histogram",
    "plot_deviation_image",
    "project_on_mesh",
    "project_points",
    "rasterize_deviation",
    "read_deviation_ply",
    "reference_deviation_report",
    "render_deviation_picture",
    "write_deviation_outputs",
    "write_deviation_ply",
]
