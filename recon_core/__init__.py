"""recon_core: the geometry library of hullscan.

A pure library: numpy arrays, 4x4 transforms and small frozen dataclasses in and
out; no web, queue or database. One module per stage of the method
(../shared/DESIGN.md):

    io            scan readers (PLY, PCD, XYZ/PTS/CSV, LAS/LAZ, E57) and writers
    synthetic     scan simulator: Wigley hull, parametric propeller, ray-cast stations
    registration  coarse (pose hints / FPFH+RANSAC / FGR), ICP, multi-view pose graph
    filtering     chord deviation, statistical / radius outliers, voxel, bilateral
    meshing       Poisson / ball pivoting, Taubin smoothing, repair
    segmentation  propeller hub / blades, hull regions
    sections      stations, waterlines, buttocks, cylindrical sections, blade parameters
    fitting       B-spline curves, skinned surfaces, least-squares surfaces
    deviation     signed point-to-surface distances and their statistics
    export        STEP / IGES (OpenCASCADE), STL / PLY, 3DM, geomdl JSON
    pipeline      the orchestrator that chains the stages

Conventions: millimetres, float64; `T_world_view` is a (4, 4) float64 matrix for
column vectors, ``p_world = R @ p_view + t``.
"""

__version__ = "0.1.0"
