"""Benchmark: signed deviation of 1 M points against a fitted 30 x 30 bicubic surface.

The surface is a least-squares 30 x 30 bicubic fit of a Wigley hull side (L = 100 m,
B = 10 m, T = 6.25 m, placed at shipyard coordinates x + 200 m); the points are
sampled on it in scan order (a jittered raster) and moved along the exact normal by
known offsets d ~ N(0, 2 mm), so d_exact is known for every point. In one process:

* ours: :func:`recon_core.deviation.project_points` (tessellation seed, Newton on the
  per-span polynomial form, exact foot points);
* seed only: the same 200 k-triangle tessellation and Open3D's
  ``compute_closest_points``, distance signed by the triangle normal (what a
  mesh-based tool reports);
* baseline: a cKDTree on a 300 x 300 sample grid for the seed, then 5 Gauss-Newton
  steps with the generic evaluator ``SurfaceArrays.derivatives`` (A2.3 + A3.6).

Each runs ``--repeats`` times, interleaved (one run of each per round, so that the
load of a shared machine hits all alike), the baseline in the first
``--baseline-repeats`` rounds only (~10 s each). Reported: medians of wall time and
of process CPU time (steadier when other jobs share the cores; Open3D's query uses
both), the speed-up (of the medians and per round), and max |d - d_exact|. Also one
run of ours on the points in random order (worked in voxel order inside).

Usage::

    .venv/bin/python bench/bench_deviation.py [--points 1000000] [--repeats 5]
        [--baseline-repeats 1]

Writes bench/results/deviation.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def fitted_wigley(np, n_ctrl: int = 30):
    """Least-squares bicubic (n_ctrl x n_ctrl) through a 200 x 120 grid of the hull side."""
    from recon_core.bspline import SurfaceArrays, basis_funs_ders, find_spans

    L, B, T, x0 = 100_000.0, 10_000.0, 6_250.0, 200_000.0
    p = 3
    knots = np.r_[[0.0] * p, np.linspace(0, 1, n_ctrl - p + 1), [1.0] * p]

    def basis_matrix(t):
        spans = find_spans(p, knots, t)
        vals = basis_funs_ders(p, knots, spans, t, 0)[:, 0]
        M = np.zeros((len(t), n_ctrl))
        cols = spans[:, None] - p + np.arange(p + 1)
        np.put_along_axis(M, cols, vals, axis=1)
        return M

    su, sv = np.linspace(0, 1, 200), np.linspace(0, 1, 120)
    U, V = np.meshgrid(su, sv, indexing="ij")
    x = (U - 0.5) * L
    z = -T * (1.0 - V)
    y = 0.5 * B * (1 - (2 * x / L) ** 2) * (1 - (z / T) ** 2)
    X = np.stack([x + x0, y, z], -1)  # (200, 120, 3)
    Bu, Bv = np.linalg.pinv(basis_matrix(su)), np.linalg.pinv(basis_matrix(sv))
    ctrl = np.einsum("iu,uvd,jv->ijd", Bu, X, Bv)
    return SurfaceArrays(p, p, knots, knots.copy(), ctrl)


def scan_points(np, surf, n: int, rng):
    """A jittered raster over the patch (scan order), offset along the exact normal."""
    side = int(np.sqrt(n))
    g = (np.arange(side) + 0.5) / side
    U, V = np.meshgrid(g, g, indexing="ij")
    u = np.clip(U.ravel() + rng.normal(0, 0.2 / side, side * side), 0, 1)
    v = np.clip(V.ravel() + rng.normal(0, 0.2 / side, side * side), 0, 1)
    d = surf.derivatives(u, v, 1)
    nrm = np.cross(d[:, 1, 0], d[:, 0, 1])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    off = rng.normal(0, 2.0, len(u))
    return d[:, 0, 0] + off[:, None] * nrm, off


def baseline_kdtree_gauss_newton(np, surf, P, grid=300, steps=5, chunk=100_000):
    """cKDTree seed on a grid, then Gauss-Newton with the generic evaluator."""
    from scipy.spatial import cKDTree

    g = np.linspace(0, 1, grid)
    GU, GV = np.meshgrid(g, g, indexing="ij")
    S0 = surf.evaluate(GU.ravel(), GV.ravel())
    shift = S0.mean(axis=0)
    _, idx = cKDTree(S0 - shift).query(P - shift, workers=-1)
    u, v = GU.ravel()[idx], GV.ravel()[idx]
    d_out = np.empty(len(P))
    for i in range(0, len(P), chunk):
        sl = slice(i, i + chunk)
        uu, vv, pp = u[sl].copy(), v[sl].copy(), P[sl]
        for _ in range(steps):
            D = surf.derivatives(uu, vv, 1)
            r = D[:, 0, 0] - pp
            Su, Sv = D[:, 1, 0], D[:, 0, 1]
            a, b, c = (Su * Su).sum(1), (Su * Sv).sum(1), (Sv * Sv).sum(1)
            f, gg = (r * Su).sum(1), (r * Sv).sum(1)
            det = a * c - b * b
            uu = np.clip(uu - (c * f - b * gg) / det, 0, 1)
            vv = np.clip(vv - (a * gg - b * f) / det, 0, 1)
        D = surf.derivatives(uu, vv, 1)
        n = np.cross(D[:, 1, 0], D[:, 0, 1])
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        d_out[sl] = ((pp - D[:, 0, 0]) * n).sum(1)
    return d_out


def seed_only(np, surf, P, budget=200_000):
    """Open3D closest point on the tessellation, signed by the triangle normal."""
    import open3d as o3d

    from recon_core.deviation.evaluate import PatchEvaluator
    from recon_core.deviation.seed import tessellate_all

    shift = 0.5 * (surf.ctrl.reshape(-1, 3).min(0) + surf.ctrl.reshape(-1, 3).max(0))
    ev = PatchEvaluator.from_surface(surf, shift)
    tess = tessellate_all([ev], budget)[0]
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(
        o3d.core.Tensor(tess.vertices.astype(np.float32)),
        o3d.core.Tensor(tess.triangles.astype(np.uint32)),
    )
    ans = scene.compute_closest_points(o3d.core.Tensor((P - shift).astype(np.float32)))
    q = ans["points"].numpy().astype(float)
    n = ans["primitive_normals"].numpy().astype(float)
    return ((P - shift - q) * n).sum(1), len(tess.triangles), tess.chord_error_mm


def _run(fn, wall: list, cpu: list):
    c, t = time.process_time(), time.perf_counter()
    out = fn()
    wall.append(time.perf_counter() - t)
    cpu.append(time.process_time() - c)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--baseline-repeats", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "deviation.json"))
    args = ap.parse_args(argv)

    import numpy as np

    sys.path.insert(0, str(ROOT))
    from recon_core.deviation import project_points

    load0 = os.getloadavg()
    rng = np.random.default_rng(20261214)
    surf = fitted_wigley(np)
    P, d_exact = scan_points(np, surf, args.points, rng)
    N = len(P)
    perm = rng.permutation(N)
    project_points(P[:1000], surf)  # warm-up: imports, Open3D initialisation

    # interleaved rounds, so that the load of a shared machine hits every method alike
    keys = ("ours", "shuffled", "seed", "baseline")
    wall: dict[str, list[float]] = {k: [] for k in keys}
    cpu: dict[str, list[float]] = {k: [] for k in keys}
    ratios = []
    for k in range(args.repeats):
        pr = _run(lambda: project_points(P, surf), wall["ours"], cpu["ours"])
        d_seed, n_tri, chord = _run(lambda: seed_only(np, surf, P), wall["seed"], cpu["seed"])
        if k == 0:
            pr_s = _run(lambda: project_points(P[perm], surf), wall["shuffled"], cpu["shuffled"])
        if k < args.baseline_repeats:
            d_base = _run(
                lambda: baseline_kdtree_gauss_newton(np, surf, P), wall["baseline"], cpu["baseline"]
            )
            ratios.append(wall["baseline"][-1] / wall["ours"][-1])
    err = {
        "ours": float(np.abs(pr.distance - d_exact).max()),
        "shuffled": float(np.abs(pr_s.distance - d_exact[perm]).max()),
        "seed": float(np.abs(d_seed - d_exact).max()),
        "baseline": float(np.abs(d_base - d_exact).max()),
    }
    load1 = os.getloadavg()
    med = {k: statistics.median(v) for k, v in wall.items()}
    med_cpu = {k: statistics.median(v) for k, v in cpu.items()}
    names = {
        "ours": "ours: seed + Newton (exact)",
        "shuffled": "ours, points in random order",
        "seed": f"Open3D closest point, {n_tri} triangles",
        "baseline": "baseline: cKDTree + 5 Gauss-Newton",
    }
    print(f"deviation of {N} points against a 30 x 30 bicubic (Wigley hull side, x + 200 m)")
    print(f"{'method':42s} {'wall s':>8s} {'cpu s':>8s} {'max |d - d_exact| mm':>21s} {'runs':>5s}")
    for k in keys:
        print(f"{names[k]:42s} {med[k]:8.3f} {med_cpu[k]:8.3f} {err[k]:21.3e} {len(wall[k]):5d}")
    print(
        f"speed-up over the baseline: {med['baseline'] / med['ours']:.1f}x (medians), "
        f"{statistics.median(ratios):.1f}x (median of paired rounds); "
        f"target <= 2 s: {'met' if med['ours'] <= 2.0 else 'NOT met'} (wall)"
    )
    print(
        f"evaluations per point: {np.bincount(pr.evaluations).tolist()}; "
        f"converged {pr.converged.mean():.6f}; seed chord error {chord:.3f} mm; "
        f"load average {load0[0]:.2f} -> {load1[0]:.2f} on {os.cpu_count()} cores"
    )

    out = {
        "benchmark": "deviation",
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "cpus": os.cpu_count(),
            "load_average_start": load0,
            "load_average_end": load1,
        },
        "points": N,
        "surface": "30x30 bicubic least-squares fit of a Wigley hull side, x + 200 m",
        "wall_s": wall,
        "cpu_s": cpu,
        "median_wall_s": med,
        "median_cpu_s": med_cpu,
        "max_abs_error_mm": err,
        "speedup_vs_baseline_medians": med["baseline"] / med["ours"],
        "speedup_paired_rounds": ratios,
        "target_s": 2.0,
        "target_met": med["ours"] <= 2.0,
        "evaluations_histogram": np.bincount(pr.evaluations).tolist(),
        "converged_share": float(pr.converged.mean()),
        "seed_triangles": n_tri,
        "seed_chord_error_mm": chord,
    }
    path = Path(args.out)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(out, indent=2))
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
