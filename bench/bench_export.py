"""Export: our numpy writers and projection against the library calls they replace.

    .venv/bin/python bench/bench_export.py [--repeats 5]

Rows (each pair runs alternately in this process, medians of ``--repeats``):

* ``ply``: ``write_mesh_ply`` (numpy records, float64, normals) vs Open3D's
  ``write_triangle_mesh`` (binary PLY) on a 1 M-triangle sphere.
* ``stl``: ``write_stl`` (binary) vs Open3D's binary STL writer, same mesh.
* ``project``: ``closest_points`` (vectorised Newton, 3 starts) vs a Python loop of
  ``GeomAPI_ProjectPointOnSurf`` on the twisted blade, 20 k points 2 mm off it.
* ``step``: ``write_step`` + ``verify_cad_file`` (1,000 samples per face) for a
  4-patch sewn shell and for the trimmed 4-blade propeller (no baseline: absolute).
* ``cad_mesh``: ``read_cad_mesh`` at 0.05 mm on the propeller (per-node bridge).

Results: bench/results/export.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import tempfile
import time
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
RESULTS = REPO / "bench" / "results"


def _median_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _pair(ours, base, repeats: int) -> tuple[float, float]:
    """Alternate ours / baseline ``repeats`` times; medians."""
    t_ours, t_base = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        ours()
        t_ours.append(time.perf_counter() - t)
        t = time.perf_counter()
        base()
        t_base.append(time.perf_counter() - t)
    return statistics.median(t_ours), statistics.median(t_base)


def main() -> None:
    import open3d as o3d
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    from recon_core.bspline import SurfaceArrays
    from recon_core.export import (
        read_cad_mesh,
        trim_and_join,
        verify_cad_file,
        write_mesh_ply,
        write_step,
        write_stl,
    )
    from recon_core.export.occ import to_geom_surface
    from recon_core.export.project import closest_points
    from recon_core.types import Mesh
    from tests.core.test_export_geometry import bicubic_patch, blade, cylinder, split_patches

    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    rows = []
    tmp = Path(tempfile.mkdtemp(prefix="bench_export_"))

    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=1000.0, resolution=710)
    sphere.compute_vertex_normals()
    mesh = Mesh(
        np.asarray(sphere.vertices).copy(),
        np.asarray(sphere.triangles).astype(np.int64),
        np.asarray(sphere.vertex_normals).copy(),
    )
    n_tri = mesh.n_triangles
    for name, ours, base in (
        (
            "ply",
            lambda: write_mesh_ply(tmp / "a.ply", mesh),
            lambda: o3d.io.write_triangle_mesh(str(tmp / "b.ply"), sphere, write_ascii=False),
        ),
        (
            "stl",
            lambda: write_stl(tmp / "a.stl", mesh),
            lambda: o3d.io.write_triangle_mesh(str(tmp / "b.stl"), sphere, write_ascii=False),
        ),
    ):
        t_o, t_b = _pair(ours, base, args.repeats)
        rows.append(dict(case=name, size=f"{n_tri} triangles", ours_s=t_o, baseline_s=t_b))

    surf = blade()
    rng = np.random.default_rng(0)
    n_pts = 20_000
    u, v = rng.uniform(0, 1, n_pts), rng.uniform(0, 1, n_pts)
    pts = surf.evaluate(u, v) + rng.normal(0.0, 2.0, (n_pts, 3))
    geom = to_geom_surface(surf)

    def occ_loop():
        for p in pts:
            GeomAPI_ProjectPointOnSurf(gp_Pnt(*p), geom).LowerDistance()

    t_o, t_b = _pair(lambda: closest_points(surf, pts), occ_loop, max(1, args.repeats // 2))
    rows.append(dict(case="project", size=f"{n_pts} points", ours_s=t_o, baseline_s=t_b))

    four = split_patches(bicubic_patch(), 4)

    def step_four():
        write_step(tmp / "four.step", four)
        verify_cad_file(tmp / "four.step", four)

    rows.append(
        dict(
            case="step+verify",
            size="4 sewn patches",
            ours_s=_median_time(step_four, args.repeats),
            baseline_s=None,
        )
    )

    def turned(s, angle):
        c, sn = np.cos(angle), np.sin(angle)
        rot = np.array([[c, -sn, 0.0], [sn, c, 0.0], [0.0, 0.0, 1.0]])
        return SurfaceArrays(
            s.degree_u, s.degree_v, s.knots_u, s.knots_v, s.ctrl @ rot.T, s.weights
        )

    prop = [("hub", cylinder())] + [
        (f"blade_{k}", turned(blade(), 0.3 + k * np.pi / 2)) for k in range(4)
    ]

    def trimmed():
        model = trim_and_join(prop)
        write_step(tmp / "prop.step", model)
        verify_cad_file(tmp / "prop.step", prop, model=model)

    rows.append(
        dict(
            case="trim+step+verify",
            size="hub + 4 blades",
            ours_s=_median_time(trimmed, max(1, args.repeats // 2)),
            baseline_s=None,
        )
    )
    cad_mesh = {}

    def tessellate():
        cad_mesh["m"] = read_cad_mesh(tmp / "prop.step", deflection_mm=0.05)

    t = _median_time(tessellate, max(1, args.repeats // 2))
    rows.append(
        dict(
            case="read_cad_mesh 0.05 mm",
            size=f"{cad_mesh['m'].n_vertices} nodes",
            ours_s=t,
            baseline_s=None,
        )
    )

    print(f"{'case':24s} {'size':>20s} {'ours s':>9s} {'baseline s':>11s} {'ratio':>7s}")
    for r in rows:
        base = r["baseline_s"]
        ratio = f"{r['ours_s'] / base:7.3f}" if base else "      -"
        base_s = f"{base:11.4f}" if base else "          -"
        print(f"{r['case']:24s} {r['size']:>20s} {r['ours_s']:9.4f} {base_s} {ratio}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = dict(
        date=datetime.now(UTC).isoformat(timespec="seconds"),
        machine=platform.platform(),
        python=platform.python_version(),
        repeats=args.repeats,
        rows=rows,
    )
    (RESULTS / "export.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
