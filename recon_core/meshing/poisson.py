"""Screened Poisson reconstruction (Kazhdan & Hoppe 2013, Open3D) with trimming.

Poisson solves for an indicator function whose gradient matches the oriented normals
and extracts its level set: a *closed* (watertight) surface. Hull and blade shells are
open, so the solver invents surface across holes and a lid beyond the open boundaries.
We trim it in two steps:

1. density: Open3D returns, per vertex, the octree depth of its samples' support
   ("density"); vertices below the ``density_quantile`` go (sparsely supported surface);
2. distance: vertices farther than ``trim_distance_mm`` from every input point go, and
   so do triangles whose centroid is that far (a long triangle spanning a hole). The
   default is the larger of 2 spacings and one finest octree cell (a coarse depth
   smooths the surface by up to a cell). The lid lies far from the samples, so it goes
   whatever its density.

Depth from the spacing: the finest cell, (scale · bounding-cube edge) / 2^depth, should
be about ``cell_spacings`` point spacings::

    depth = ceil(log2(scale · L / (cell_spacings · spacing))), clamped to [min, max]

Memory: the peak resident memory of :func:`poisson_reconstruct` grows with the octree
(≈ 4^depth nodes for a surface) and with the number of samples (Open3D's copy of the
cloud, the trimming's k-d tree). Measured here (``bench/bench_meshing.py --memory``,
Open3D 0.20, an open Wigley shell, peak RSS over the RSS with the cloud in numpy)::

    n_points   depth 6   depth 8   depth 9   depth 10     (MB)
    100 000       25        47        84       219
    1 000 000     99       112       152       298
    2 000 000    228       228       228       359

:func:`poisson_memory_estimate` is the upper envelope a + b·n + c·4^depth with
a = 25 MB, b = 115 B per point, c = 200 B (least squares gives 22 MB, 91 B, 167 B; the
per-point and octree phases peak at different times, so the sum over-estimates by up to
~40 %: a refusal errs on the safe side). A job whose estimate exceeds the limit
(default: ``memory_fraction`` of MemAvailable in /proc/meminfo) is refused with
ResourceLimitError before Open3D starts. For depths above 10 the model extrapolates
the octree term (×4 per level, as the measured ratios approach: 2.7, 3.3).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..errors import MeshingError, ParameterError, ResourceLimitError
from ..filtering.report import check_normals, check_points
from ..filtering.spacing import estimate_spacing
from ..types import Mesh
from .ops import submesh, vertex_normals

#: peak-RSS model coefficients (bytes): constant, per input point, per 4^depth
MEMORY_MODEL = {"base": 25e6, "per_point": 115.0, "per_4_depth": 200.0}


def choose_poisson_depth(
    points: np.ndarray,
    spacing_mm: float | None = None,
    cell_spacings: float = 1.0,
    scale: float = 1.1,
    min_depth: int = 6,
    max_depth: int = 11,
) -> int:
    """Octree depth whose finest cell is about ``cell_spacings`` point spacings (module doc)."""
    pts = check_points(points, min_points=2)
    if not (cell_spacings > 0 and scale >= 1 and 1 <= min_depth <= max_depth):
        raise ParameterError(
            f"depth choice: need cell_spacings > 0, scale >= 1, 1 <= min <= max; got {cell_spacings}, {scale}, {min_depth}, {max_depth}"
        )
    spacing = estimate_spacing(pts) if spacing_mm is None else float(spacing_mm)
    if not spacing > 0:
        raise ParameterError(f"spacing must be > 0 mm, got {spacing}")
    edge = float(np.ptp(pts, axis=0).max()) * scale
    if edge <= 0:
        raise ParameterError("points span no volume: all coincide")
    depth = math.ceil(math.log2(edge / (cell_spacings * spacing)))
    return int(min(max(depth, min_depth), max_depth))


def poisson_memory_estimate(depth: int, n_points: int) -> float:
    """Estimated peak resident memory of Open3D's Poisson, in bytes (module docstring)."""
    if depth < 1 or n_points < 0:
        raise ParameterError(f"need depth >= 1 and n_points >= 0, got {depth}, {n_points}")
    m = MEMORY_MODEL
    return m["base"] + m["per_point"] * n_points + m["per_4_depth"] * 4.0**depth


def available_memory_bytes() -> int:
    """MemAvailable from /proc/meminfo, else free physical pages from os.sysconf."""
    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return int(os.sysconf("SC_AVPHYS_PAGES")) * int(os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError) as err:
        raise ResourceLimitError(f"cannot read the available memory: {err}") from err


def check_poisson_memory(
    depth: int, n_points: int, limit_bytes: float | None = None, fraction: float = 0.5
) -> float:
    """Raise ResourceLimitError if the estimate exceeds ``limit_bytes`` (default:
    ``fraction`` of the available memory); return the estimate in bytes."""
    estimate = poisson_memory_estimate(depth, n_points)
    if limit_bytes is None:
        if not 0 < fraction <= 1:
            raise ParameterError(f"memory fraction must be in (0, 1], got {fraction}")
        available = available_memory_bytes()
        limit = fraction * available
        source = f"{fraction:.0%} of {available / 1e9:.2f} GB available"
    else:
        limit = float(limit_bytes)
        source = "the given limit"
    if estimate > limit:
        raise ResourceLimitError(
            f"Poisson depth {depth} on {n_points} points needs about {estimate / 1e9:.2f} GB, "
            f"over {limit / 1e9:.2f} GB ({source}); lower the depth or thin the cloud"
        )
    return estimate


@dataclass(frozen=True, eq=False)
class PoissonResult:
    """A trimmed Poisson mesh and what the trimming did.

    ``mesh.vertex_scalars["density"]`` holds Open3D's per-vertex density."""

    mesh: Mesh
    depth: int
    spacing_mm: float
    n_removed_by_density: int
    n_removed_by_distance: int
    memory_estimate_bytes: float
    seconds_poisson: float
    seconds_trim: float


def poisson_reconstruct(
    points: np.ndarray,
    normals: np.ndarray,
    depth: int | None = None,
    density_quantile: float = 0.02,
    trim_distance_mm: float | None = None,
    *,
    spacing_mm: float | None = None,
    trim_distance_spacings: float = 2.0,
    cell_spacings: float = 1.0,
    scale: float = 1.1,
    min_depth: int = 6,
    max_depth: int = 11,
    memory_limit_bytes: float | None = None,
    memory_fraction: float = 0.5,
    n_threads: int = 1,
) -> PoissonResult:
    """Screened Poisson, then density and distance trimming (module docstring).

    ``normals`` must be oriented consistently (outwards, or towards the scanners).
    The solver runs in a child process (:func:`run_poisson`)."""
    pts = check_points(points, min_points=10)
    nrm = check_normals(normals, pts.shape[0])
    if not 0 <= density_quantile < 1:
        raise ParameterError(f"density_quantile must be in [0, 1), got {density_quantile}")
    spacing = estimate_spacing(pts) if spacing_mm is None else float(spacing_mm)
    if depth is None:
        depth = choose_poisson_depth(pts, spacing, cell_spacings, scale, min_depth, max_depth)
    elif not 1 <= depth <= 16:
        raise ParameterError(f"Poisson depth must be in 1..16, got {depth}")
    cell = float(np.ptp(pts, axis=0).max()) * scale / 2.0**depth
    if trim_distance_mm is None:
        trim = max(trim_distance_spacings * spacing, cell)
    else:
        trim = float(trim_distance_mm)
    if not trim > 0:
        raise ParameterError(f"trim distance must be > 0 mm, got {trim}")
    estimate = check_poisson_memory(depth, pts.shape[0], memory_limit_bytes, memory_fraction)

    t0 = time.perf_counter()
    V, F, density = run_poisson(pts, nrm, int(depth), float(scale), int(n_threads))
    t1 = time.perf_counter()
    if F.shape[0] == 0:
        raise MeshingError(f"Poisson at depth {depth} gave no triangles for {pts.shape[0]} points")

    keep_v = np.ones(V.shape[0], dtype=bool)
    if density_quantile > 0:
        keep_v = density >= np.quantile(density, density_quantile)
    n_density = int((~keep_v).sum())
    tree = cKDTree(pts)
    far_v = np.isinf(tree.query(V, k=1, distance_upper_bound=trim)[0])
    centroid = V[F].mean(axis=1)
    far_t = np.isinf(tree.query(centroid, k=1, distance_upper_bound=trim)[0])
    n_distance = int((far_v & keep_v).sum())
    mesh = submesh(
        Mesh(V, F, vertex_scalars={"density": density}),
        keep_vertices=keep_v & ~far_v,
        keep_triangles=~far_t,
    )
    if mesh.n_triangles == 0:
        raise MeshingError(
            f"trimming removed the whole Poisson mesh (depth {depth}, trim {trim:.3g} mm)"
        )
    mesh = Mesh(
        mesh.vertices,
        mesh.triangles,
        vertex_normals(mesh.vertices, mesh.triangles),
        mesh.vertex_scalars,
    )
    return PoissonResult(
        mesh=mesh,
        depth=int(depth),
        spacing_mm=spacing,
        n_removed_by_density=n_density,
        n_removed_by_distance=n_distance,
        memory_estimate_bytes=estimate,
        seconds_poisson=t1 - t0,
        seconds_trim=time.perf_counter() - t1,
    )


def run_poisson(points: np.ndarray, normals: np.ndarray, depth: int, scale: float,
                n_threads: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Open3D's screened Poisson in a child process: (vertices, triangles, density).

    Two reasons to leave the process: Kazhdan's multi-threaded solver inside Open3D
    segfaults at random (isl-org/Open3D#6828, mkazhdan/PoissonRecon#298; seen here in
    the test suite), which must not take a service worker down with it; and the
    binding holds the GIL for the whole solve (tens of seconds on a large cloud), which
    would starve every other thread of the caller (a worker's lease heartbeat). A
    crashed solve is retried on one thread; a second crash is a MeshingError.

    One thread by default: the parallel solver is not deterministic (the same 25 k-point
    cloud gave meshes of 70 963 and 70 985 vertices in two runs, so a service job could
    not reproduce a direct run), and on this 2-core machine one thread measured as fast
    (3.7-4.3 s against 4.2-4.4 s at depth 9). ``n_threads=-1`` uses every core.
    """
    import subprocess
    import sys
    import tempfile

    attempts = (n_threads, 1)
    with tempfile.TemporaryDirectory(prefix="hullscan-poisson-") as tmp:
        src, dst = os.path.join(tmp, "in.npz"), os.path.join(tmp, "out.npz")
        with open(src, "wb") as f:
            np.savez(f, points=points, normals=normals)
        errors = []
        for threads in attempts:
            cmd = [sys.executable, "-m", "recon_core.meshing._poisson_child", src, dst,
                   str(depth), repr(scale), str(threads)]
            proc = subprocess.run(cmd, capture_output=True, text=True, check=False)  # noqa: S603
            if proc.returncode == 0 and os.path.exists(dst):
                with np.load(dst) as z:
                    return z["vertices"], z["triangles"], z["density"]
            tail = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else ""
            errors.append(f"{threads} thread(s): exit code {proc.returncode} {tail}".strip())
        raise MeshingError(f"the Poisson solver crashed at depth {depth}: {'; '.join(errors)}")


def poisson_mesh(
    points: np.ndarray,
    normals: np.ndarray,
    depth: int | None = None,
    density_quantile: float = 0.02,
    trim_distance_mm: float | None = None,
    **kwargs,
) -> Mesh:
    """The trimmed screened-Poisson mesh of oriented points (see :func:`poisson_reconstruct`)."""
    return poisson_reconstruct(
        points, normals, depth, density_quantile, trim_distance_mm, **kwargs
    ).mesh
