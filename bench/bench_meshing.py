"""Poisson meshing: our trimmed reconstruction against bare Open3D, and Poisson's memory.

    .venv/bin/python bench/bench_meshing.py            # timings, 1 M points (about 1-2 min)
    .venv/bin/python bench/bench_meshing.py --memory   # peak RSS, depths 6-10 (a few min)

Timings: 1 M points on an open Wigley hull shell (both sides, no deck), normals
analytic. For the depth our spacing rule chooses, and for depths 9 and 10 (DESIGN §6:
1.6 s and 4.8 s), bare ``create_from_point_cloud_poisson`` and our
``poisson_reconstruct`` (Poisson + density and distance trimming) run alternately in one
process, ``--repeats`` times each; the table gives medians and the ratio ours / bare
(the trimming overhead). Results: bench/results/meshing.json.

Memory: each (n_points, depth) runs ``poisson_reconstruct`` in a fresh subprocess, which
reports its resident memory just before (the cloud in numpy) and its peak (VmHWM,
reset just before) after; the extra peak is fitted to
a + b · n + c · 4^depth by least squares (the model in recon_core.meshing.poisson).
Results: bench/results/meshing_memory.json.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import platform
import statistics
import subprocess
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
RESULTS = REPO / "bench" / "results"


def wigley_shell(n: int, seed: int = 0, L: float = 4000.0, B: float = 400.0, T: float = 250.0):
    """(n, 3) points and outward normals on both sides of a Wigley hull, uniform in (x, z)."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-L / 2, L / 2, n)
    z = rng.uniform(-T, 0.0, n)
    side = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    xi, zeta = 2 * x / L, z / T
    y = side * 0.5 * B * (1 - xi**2) * (1 - zeta**2)
    dy_dx = side * 0.5 * B * (-2 * xi * 2 / L) * (1 - zeta**2)
    dy_dz = side * 0.5 * B * (1 - xi**2) * (-2 * zeta / T)
    # surface F = side * (y - f(x, z)) = 0, gradient outward
    nrm = np.column_stack([-dy_dx, np.ones(n), -dy_dz]) * side[:, None]
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return np.column_stack([x, y, z]), nrm


def _status_kb(field: str) -> int:
    with open("/proc/self/status", encoding="ascii") as fh:
        for line in fh:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise RuntimeError(field)


def one_memory_run(n: int, depth: int) -> dict:
    """Peak extra RSS of our poisson_reconstruct (Open3D's copies of the cloud, Poisson,
    the trimming's k-d tree) over the resident memory with the cloud in numpy."""
    from recon_core.meshing.poisson import poisson_reconstruct

    P, N = wigley_shell(n)
    # hand freed heap back to the OS (glibc), then reset the peak-RSS mark (Linux >= 4.0),
    # so neither the generation's temporaries nor reusable free memory count
    ctypes.CDLL("libc.so.6").malloc_trim(0)
    with open("/proc/self/clear_refs", "w", encoding="ascii") as fh:
        fh.write("5")
    before = _status_kb("VmRSS")
    t0 = time.perf_counter()
    res = poisson_reconstruct(P, N, depth=depth, memory_limit_bytes=1e15)
    seconds = time.perf_counter() - t0
    peak = _status_kb("VmHWM")
    return {
        "n_points": n,
        "depth": depth,
        "rss_before_kb": before,
        "peak_kb": peak,
        "extra_bytes": (peak - before) * 1024,
        "seconds": seconds,
        "n_triangles": res.mesh.n_triangles,
    }


def memory(args) -> None:
    from recon_core.meshing.poisson import poisson_memory_estimate

    rows = []
    for n in (100_000, 1_000_000, 2_000_000):
        for depth in range(6, 11):
            out = subprocess.run(
                [sys.executable, __file__, "--one", str(n), str(depth)],
                capture_output=True,
                text=True,
                check=True,
            )
            rows.append(json.loads(out.stdout.strip().splitlines()[-1]))
            r = rows[-1]
            print(
                f"n={n:>8} depth={depth:>2} extra={r['extra_bytes'] / 1e6:8.1f} MB "
                f"model={poisson_memory_estimate(depth, n) / 1e6:8.1f} MB {r['seconds']:6.2f} s"
            )
    A = np.array([[1.0, r["n_points"], 4.0 ** r["depth"]] for r in rows])
    y = np.array([r["extra_bytes"] for r in rows], dtype=float)
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    print(f"fit: base={coef[0]:.4g} B, per_point={coef[1]:.4g} B, per_4_depth={coef[2]:.4g} B")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "meshing_memory.json").write_text(
        json.dumps(
            {
                "when": datetime.now(UTC).isoformat(),
                "machine": platform.platform(),
                "runs": rows,
                "fit": {"base": coef[0], "per_point": coef[1], "per_4_depth": coef[2]},
            },
            indent=2,
        )
    )


def timings(args) -> None:
    import open3d as o3d

    from recon_core.filtering.spacing import estimate_spacing
    from recon_core.meshing.poisson import choose_poisson_depth, poisson_reconstruct

    P, N = wigley_shell(args.points)
    spacing = estimate_spacing(P)
    chosen = choose_poisson_depth(P, spacing)
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P))
    pcd.normals = o3d.utility.Vector3dVector(N)
    rows = []
    for depth in sorted({chosen, 9, 10}):
        bare, ours, trim = [], [], []
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pcd, depth=depth)
            bare.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            res = poisson_reconstruct(P, N, depth=depth, spacing_mm=spacing)
            ours.append(time.perf_counter() - t0)
            trim.append(res.seconds_trim)
        row = {
            "depth": depth,
            "chosen": depth == chosen,
            "bare_median_s": statistics.median(bare),
            "ours_median_s": statistics.median(ours),
            "trim_median_s": statistics.median(trim),
            "ratio": statistics.median(ours) / statistics.median(bare),
            "bare_s": bare,
            "ours_s": ours,
            "n_triangles": res.mesh.n_triangles,
        }
        rows.append(row)
    print(
        f"{args.points} points, spacing {spacing:.3f} mm, chosen depth {chosen}, {args.repeats} repeats"
    )
    print(f"{'depth':>5} {'bare s':>8} {'ours s':>8} {'trim s':>8} {'ratio':>6} {'triangles':>10}")
    for r in rows:
        mark = "*" if r["chosen"] else " "
        print(
            f"{r['depth']:>4}{mark} {r['bare_median_s']:8.2f} {r['ours_median_s']:8.2f} "
            f"{r['trim_median_s']:8.2f} {r['ratio']:6.2f} {r['n_triangles']:>10}"
        )
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "meshing.json").write_text(
        json.dumps(
            {
                "when": datetime.now(UTC).isoformat(),
                "machine": platform.platform(),
                "n_points": args.points,
                "spacing_mm": spacing,
                "chosen_depth": chosen,
                "repeats": args.repeats,
                "rows": rows,
            },
            indent=2,
        )
    )


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--memory", action="store_true", help="measure Poisson peak RSS, depths 6-10")
    ap.add_argument("--one", nargs=2, type=int, metavar=("N", "DEPTH"), help=argparse.SUPPRESS)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    if args.one:
        print(json.dumps(one_memory_run(*args.one)))
    elif args.memory:
        memory(args)
    else:
        timings(args)


if __name__ == "__main__":
    main()
