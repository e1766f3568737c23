"""Benchmark: least-squares B-spline surface, 1 M scattered points, 30 x 30 bicubic.

Baseline and ours run in the same process on the same data and the same knots:

* baseline: the plain normal equations through scipy.sparse — build the (N, 900)
  design matrix A (16 non-zeros per row), ``A.T @ A`` and ``A.T @ Z``, then the
  banded Cholesky solve;
* ours: :func:`recon_core.fitting.design.assemble_normal_equations` (AᵀA and AᵀZ
  assembled per knot cell from the 16 non-zeros) and the same solve.

Both solutions are compared (max control-point difference, RMS of the residuals at
the points). Then the whole :func:`recon_core.fitting.fit_surface` loop (PCA base
plane, knot insertion, parameter correction) runs on the same 1 M points.

Usage::

    .venv/bin/python bench/bench_fitting.py [--points 1000000] [--ctrl 30] [--repeats 5]
        [--blas-threads N] [--no-loop] [--lsqr]

``--blas-threads`` sets OPENBLAS/OMP_NUM_THREADS before numpy is imported (on a
shared 2-core machine a threaded BLAS can stall a small banded solve for ~0.4 s).
Writes bench/results/fitting.json.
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


def _timed(fn, repeats):
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return times, out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--ctrl", type=int, default=30)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--loop-repeats", type=int, default=1)
    ap.add_argument("--blas-threads", type=int, default=None)
    ap.add_argument("--no-loop", action="store_true")
    ap.add_argument("--lsqr", action="store_true", help="also time scipy LSQR once (~50 s)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "fitting.json"))
    args = ap.parse_args(argv)
    if args.blas_threads:
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ[var] = str(args.blas_threads)

    import numpy as np
    import scipy

    sys.path.insert(0, str(ROOT))
    from recon_core.bspline import SurfaceArrays
    from recon_core.fitting import fit_surface
    from recon_core.fitting.design import (
        assemble_normal_equations,
        solve_spd,
        surface_design_matrix,
    )
    from recon_core.fitting.evaluate import surface_eval
    from recon_core.fitting.knots import approximation_knots

    rng = np.random.default_rng(20261214)
    N, n, p = args.points, args.ctrl, 3
    u = rng.uniform(0.0, 1.0, N)
    v = rng.uniform(0.0, 1.0, N)
    # a hull-plating-like patch, 3 m x 1.5 m, with a dent-like local bump (5 mm, ~50 mm
    # wide) that the fit_surface loop must refine for; 0.3 mm noise
    bump = 5.0 * np.exp(-(((u - 0.6) * 3000.0) ** 2 + ((v - 0.4) * 1500.0) ** 2) / 50.0**2)
    Z = np.column_stack([
        3000.0 * u, 1500.0 * v,
        80.0 * np.sin(2.5 * u) * np.cos(1.7 * v) + 40.0 * u * v + bump + rng.normal(0.0, 0.3, N),
    ])
    ku = approximation_knots(np.sort(u), p, n)
    kv = approximation_knots(np.sort(v), p, n)

    def baseline():
        A = surface_design_matrix(p, p, ku, kv, u, v)
        M = (A.T @ A).tocsr()
        R = A.T @ Z
        return solve_spd(M, R)

    def ours():
        ne = assemble_normal_equations(p, p, ku, kv, u, v, Z)
        return solve_spd(ne.matrix, ne.rhs)

    # interleave repeats so both see the same machine load
    t_base, t_ours = [], []
    P_base = P_ours = None
    for _ in range(args.repeats):
        tb, P_base = _timed(baseline, 1)
        to, P_ours = _timed(ours, 1)
        t_base += tb
        t_ours += to

    def rms_of(P):
        S = SurfaceArrays(p, p, ku, kv, P.reshape(n, n, 3))
        r = surface_eval(S, u, v)[:, 0] - Z
        return float(np.sqrt(np.mean(np.einsum("nd,nd->n", r, r))))

    rms_base, rms_ours = rms_of(P_base), rms_of(P_ours)
    ctrl_diff = float(np.abs(P_base - P_ours).max())
    res = {
        "benchmark": "fitting",
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                    "python": platform.python_version(), "numpy": np.__version__,
                    "scipy": scipy.__version__, "blas_threads": args.blas_threads},
        "points": N, "ctrl": [n, n], "degree": [p, p], "repeats": args.repeats,
        "normal_equations": {
            "baseline_scipy_s": t_base, "ours_s": t_ours,
            "baseline_median_s": statistics.median(t_base), "ours_median_s": statistics.median(t_ours),
            "ratio": statistics.median(t_base) / statistics.median(t_ours),
            "rms_baseline_mm": rms_base, "rms_ours_mm": rms_ours,
            "rms_difference_mm": abs(rms_base - rms_ours), "ctrl_max_difference_mm": ctrl_diff,
        },
    }
    print(f"{N} points, {n}x{n} bicubic, median of {args.repeats} (interleaved)")
    print(f"{'method':<32}{'median s':>10}{'min s':>9}{'rms mm':>14}")
    print(f"{'scipy A.T@A + banded solve':<32}{statistics.median(t_base):>10.3f}{min(t_base):>9.3f}{rms_base:>14.9f}")
    print(f"{'direct cell assembly + solve':<32}{statistics.median(t_ours):>10.3f}{min(t_ours):>9.3f}{rms_ours:>14.9f}")
    print(f"ratio {res['normal_equations']['ratio']:.1f}x, |rms diff| {abs(rms_base - rms_ours):.2e} mm, "
          f"max |ctrl diff| {ctrl_diff:.2e} mm")

    if args.lsqr:
        import scipy.sparse.linalg as spla

        A = surface_design_matrix(p, p, ku, kv, u, v)
        t = time.perf_counter()
        P_lsqr = np.column_stack([spla.lsqr(A, Z[:, k], atol=1e-12, btol=1e-12)[0] for k in range(3)])
        t_lsqr = time.perf_counter() - t
        res["lsqr"] = {"s": t_lsqr, "rms_mm": rms_of(P_lsqr)}
        print(f"{'scipy LSQR (3 columns)':<32}{t_lsqr:>10.3f}{'':>9}{res['lsqr']['rms_mm']:>14.9f}")

    if not args.no_loop:
        t_loop, fit = _timed(
            lambda: fit_surface(Z, n_ctrl_u=8, n_ctrl_v=8, max_ctrl_u=60, max_ctrl_v=60, tol_mm=0.33),
            args.loop_repeats,
        )
        res["fit_surface_loop"] = {
            "s": t_loop, "median_s": statistics.median(t_loop), "history": fit.history,
            "converged": fit.converged, "rms_mm": fit.rms_mm, "max_mm": fit.max_mm,
            "settings": "PCA plane, 8x8 start, max 60x60, tol 0.33 mm cell RMS (noise 0.3, significance 3), "
                        "defaults: 1 parameter-correction round x 2 Gauss-Newton steps per iteration",
        }
        print(f"fit_surface loop on {N} points: {statistics.median(t_loop):.2f} s, "
              f"{len(fit.history)} iterations, net {fit.history[-1][0]}x{fit.history[-1][1]}, "
              f"rms {fit.rms_mm:.3f} mm, max {fit.max_mm:.3f} mm, converged {fit.converged}")

    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
