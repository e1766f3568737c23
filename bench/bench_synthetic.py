"""Speed of the scan simulator (recon_core.synthetic.simulate_scans).

Cases: 5 Wigley hull views x 100 k points (exact analytic refinement) and 6 propeller
views x 1 M points (default design, mesh hits). Baseline, in the same process: Open3D's
``RaycastingScene.cast_rays`` alone on the full ray grids of the same scans (what a
naive simulator casting every grid ray pays at least; the simulator casts only near its
coarse pre-scan's hits, column "cast"). Prints medians of repeats and the ratio;
writes ``bench/results/bench_synthetic.json``.

    .venv/bin/python bench/bench_synthetic.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
import open3d as o3d

from recon_core.synthetic import (
    WigleySurface,
    hull_scan_setup,
    propeller_scan_setup,
    simulate_scans,
)
from recon_core.synthetic.rays import grid_directions


def _grid_rays(scan):
    m = scan.view.meta
    step = np.radians(m["angular_step_deg"])
    n_rows, n_cols = m["grid_shape"]
    az = np.radians(m["azimuth_range_deg"][0]) + step * np.arange(n_cols)
    el = np.radians(m["elevation_range_deg"][1]) - step * np.arange(n_rows)
    d = grid_directions(el, az)
    return np.concatenate([np.broadcast_to(scan.station_world, d.shape), d], 1).astype(np.float32)


def _baseline(V, F, scans) -> float:
    t0 = time.perf_counter()
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor.from_numpy(V.astype(np.float32)),
                        o3d.core.Tensor.from_numpy(F.astype(np.uint32)))
    elapsed = time.perf_counter() - t0
    for s in scans:
        rays = _grid_rays(s)
        t0 = time.perf_counter()
        scene.cast_rays(o3d.core.Tensor.from_numpy(rays))
        elapsed += time.perf_counter() - t0
    return elapsed


def _case(name, V, F, stations, repeats, **kw):
    times, base = [], []
    scans = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        scans = simulate_scans(V, F, stations, **kw)
        times.append(time.perf_counter() - t0)
        base.append(_baseline(V, F, scans))
    n_pts = sum(len(s.view) for s in scans)
    n_rays = sum(int(np.prod(s.view.meta["grid_shape"])) for s in scans)
    n_cast = sum(int(s.view.meta["rays_cast"]) for s in scans)
    return {
        "case": name,
        "views": len(scans),
        "points": n_pts,
        "rays": n_rays,
        "rays_cast": n_cast,
        "triangles": int(F.shape[0]),
        "simulate_s_median": float(np.median(times)),
        "simulate_s_all": times,
        "cast_rays_only_s_median": float(np.median(base)),
        "ratio_to_cast_rays": float(np.median(times) / np.median(base)),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    V, F, st = hull_scan_setup(n_views=5, seed=0)
    rows = [_case("hull 5 x 100k (analytic refinement)", V, F, st, args.repeats,
                  points_per_view=100_000, seed=1, surface=WigleySurface())]
    rows.append(_case("hull 5 x 100k (mesh hits)", V, F, st, args.repeats,
                      points_per_view=100_000, seed=1))
    V, F, st = propeller_scan_setup(n_views=6, seed=0)
    rows.append(_case("propeller 6 x 1M", V, F, st, args.repeats,
                      points_per_view=1_000_000, seed=1))
    print(f"{'case':38s} {'points':>9s} {'grid rays':>10s} {'cast':>9s} {'simulate s':>11s} "
          f"{'grid cast s':>12s} {'ratio':>6s}")
    for r in rows:
        print(f"{r['case']:38s} {r['points']:9d} {r['rays']:10d} {r['rays_cast']:9d} "
              f"{r['simulate_s_median']:11.2f} {r['cast_rays_only_s_median']:12.2f} "
              f"{r['ratio_to_cast_rays']:6.2f}")
    out = Path(__file__).resolve().parent / "results"
    out.mkdir(exist_ok=True)
    meta = {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "machine": platform.platform(),
            "cpus": __import__("os").cpu_count(), "open3d": o3d.__version__,
            "repeats": args.repeats}
    (out / "bench_synthetic.json").write_text(json.dumps({"meta": meta, "cases": rows}, indent=1))


if __name__ == "__main__":
    main()
