"""Registration benchmark: ours against a tutorial-style Open3D multiway pipeline.

    .venv/bin/python bench/bench_registration.py [--repeats 3] [--skip-1m | --only-1m] [--quick]

Cases (each timed in this process, medians of repeats, ratios against the baseline):

1. the 10 Stanford bunny scans, end to end (``register_views``) vs the baseline;
2. 5 simulated propeller views of 100 k points each, vs the baseline;
3. 6 simulated propeller views of 1 M points: each step's wall time (prepare, pairs,
   solve) and the relative-pose errors, and the same pairs through bare Open3D calls
   (voxel thinning, normals, FPFH, RANSAC, point-to-plane ICP) for our overhead.

The baseline is the Open3D multiway-registration tutorial extended to unordered views:
FPFH + RANSAC on every pair, point-to-plane ICP coarse to fine, information from
``get_information_matrix_from_point_clouds``, a pose graph (odometry along a spanning
chain, every other pair an uncertain loop closure), ``global_optimization`` with the
line process. Writes ``bench/results/registration.json``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import open3d as o3d

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from recon_core.registration import register_views  # noqa: E402
from recon_core.registration.features import choose_voxel_sizes  # noqa: E402
from tests.core.registration_helpers import all_pair_errors, bunny_views  # noqa: E402

_reg = o3d.pipelines.registration
SHARED = (REPO / ".." / "shared" / "data").resolve()


def _cloud(p: np.ndarray) -> o3d.geometry.PointCloud:
    return o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p))


def baseline(views, voxel: float) -> list[np.ndarray]:
    """Tutorial-style multiway registration (see the module docstring)."""
    down, feats = [], []
    for v in views:
        pc = _cloud(v.points).voxel_down_sample(voxel)
        pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2 * voxel, max_nn=30))
        down.append(pc)
        feats.append(_reg.compute_fpfh_feature(
            pc, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * voxel, max_nn=100)))
    n = len(views)
    pg = _reg.PoseGraph()
    odometry = np.eye(4)
    pg.nodes.append(_reg.PoseGraphNode(odometry))
    for s in range(n):
        for t in range(s + 1, n):
            ransac = _reg.registration_ransac_based_on_feature_matching(
                down[s], down[t], feats[s], feats[t], True, 1.5 * voxel,
                _reg.TransformationEstimationPointToPoint(False), 3,
                [_reg.CorrespondenceCheckerBasedOnEdgeLength(0.9),
                 _reg.CorrespondenceCheckerBasedOnDistance(1.5 * voxel)],
                _reg.RANSACConvergenceCriteria(100000, 0.999))
            T = ransac.transformation
            for dist in (15 * voxel, 1.5 * voxel):
                T = _reg.registration_icp(down[s], down[t], dist, T,
                                          _reg.TransformationEstimationPointToPlane()).transformation
            info = _reg.get_information_matrix_from_point_clouds(down[s], down[t], 1.5 * voxel, T)
            if t == s + 1:
                odometry = T @ odometry
                pg.nodes.append(_reg.PoseGraphNode(np.linalg.inv(odometry)))
                pg.edges.append(_reg.PoseGraphEdge(s, t, T, info, uncertain=False))
            else:
                pg.edges.append(_reg.PoseGraphEdge(s, t, T, info, uncertain=True))
    with o3d.utility.VerbosityContextManager(o3d.utility.VerbosityLevel.Error):
        _reg.global_optimization(
            pg, _reg.GlobalOptimizationLevenbergMarquardt(),
            _reg.GlobalOptimizationConvergenceCriteria(),
            _reg.GlobalOptimizationOption(max_correspondence_distance=1.5 * voxel,
                                          edge_prune_threshold=0.25, reference_node=0))
    return [np.asarray(node.pose).copy() for node in pg.nodes]


def _errors(truth, est, views, n_turns=1, failed=()) -> dict:
    """Pair errors over the registered views (failed views are reported, not scored)."""
    M = all_pair_errors(truth, est, views, n_turns, skip=tuple(failed))
    if np.all(np.isnan(M)):
        return {"max_mm": float("nan"), "median_mm": float("nan")}
    return {"max_mm": float(np.nanmax(M)), "median_mm": float(np.nanmedian(M))}


def _time(fn, repeats: int):
    out, times = None, []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, statistics.median(times), times


def case_multiview(name, views, truth, repeats, n_turns=1, voxel_baseline=None) -> dict:
    res, t_ours, all_t = _time(lambda: register_views(views), repeats)
    vb = voxel_baseline or choose_voxel_sizes(views)[0]
    est_b, t_base, _ = _time(lambda: baseline(views, vb), 1)
    row = {
        "case": name,
        "ours_s_median": t_ours,
        "ours_s_all": all_t,
        "baseline_s": t_base,
        "speedup": t_base / t_ours,
        "ours_errors": _errors(truth, res.T_world_view, views, n_turns, res.failed),
        "baseline_errors": _errors(truth, est_b, views, n_turns),
        "ours_timings": res.timings,
        "failed_views": res.failed,
    }
    return row


def _propeller(n_views: int, points: int, seed: int = 0):
    from recon_core.synthetic import propeller_scan_setup, simulate_scans

    V, F, S = propeller_scan_setup(n_views=n_views, seed=seed)
    scans = simulate_scans(V, F, S, points_per_view=points, noise_sigma_mm=0.5,
                           outlier_fraction=0.01, seed=seed, random_frames=True)
    return [s.view for s in scans], [s.T_world_view for s in scans]


def case_steps_1m(repeats: int) -> dict:
    raw, truth = _propeller(6, 1_000_000)
    # ours: the product's path (register_views), its own per-step timings
    t0 = time.perf_counter()
    res = register_views(raw)
    t3 = time.perf_counter()
    tm = res.timings
    coarse, fine = res.voxels_mm
    pairs = [(p.i, p.j) for p in res.pairs]
    # the same pairs through bare Open3D calls
    b0 = time.perf_counter()
    down, feats = [], []
    for v in raw:
        pc = _cloud(v.points).voxel_down_sample(coarse)
        pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2.5 * coarse, max_nn=30))
        down.append(pc)
        feats.append(_reg.compute_fpfh_feature(
            pc, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * coarse, max_nn=100)))
    b1 = time.perf_counter()
    for i, j in pairs:
        r = _reg.registration_ransac_based_on_feature_matching(
            down[j], down[i], feats[j], feats[i], True, 1.5 * coarse,
            _reg.TransformationEstimationPointToPoint(False), 3,
            [_reg.CorrespondenceCheckerBasedOnEdgeLength(0.9)],
            _reg.RANSACConvergenceCriteria(100000, 0.999))
        _reg.registration_icp(down[j], down[i], 1.5 * coarse, r.transformation,
                              _reg.TransformationEstimationPointToPlane())
    b2 = time.perf_counter()
    return {
        "case": "propeller 6 x 1M steps",
        "points": [len(v) for v in raw],
        "voxels_mm": [coarse, fine],
        "despiked": [v.despiked for v in res.views],
        "despike_s": tm["despike_s"],
        "prepare_s": tm["prepare_s"],
        "pairs_s": tm["pairs_s"],
        "solve_s": tm["graph_s"] + tm["refine_s"],
        "total_s": t3 - t0,
        "open3d_prepare_s": b1 - b0,
        "open3d_pairs_s": b2 - b1,
        "overhead_prepare": tm["prepare_s"] / (b1 - b0),
        "overhead_pairs": tm["pairs_s"] / (b2 - b1),
        "errors_mod_blades": _errors(truth, res.T_world_view, raw, 4, res.failed),
        "failed_views": res.failed,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--skip-1m", action="store_true")
    ap.add_argument("--quick", action="store_true", help="bunny only, one repeat")
    ap.add_argument("--only-1m", action="store_true", help="the 6 x 1 M case only")
    args = ap.parse_args()
    rows = []
    if args.only_1m:
        rows.append(case_steps_1m(1))
        _print_and_save(rows)
        return
    views, truth = bunny_views(SHARED)
    rows.append(case_multiview("bunny 10 scans", views, truth, 1 if args.quick else args.repeats))
    if not args.quick:
        pv, pt = _propeller(5, 100_000)
        rows.append(case_multiview("propeller 5 x 100k", pv, pt, args.repeats, n_turns=4))
        if not args.skip_1m:
            rows.append(case_steps_1m(1))
    _print_and_save(rows)


def _print_and_save(rows: list[dict]) -> None:
    print(f"{'case':28s} {'ours s':>8s} {'base s':>8s} {'ratio':>6s} {'ours max/med mm':>16s} "
          f"{'base max/med mm':>16s}")
    for r in rows:
        if "baseline_s" in r:
            o, b = r["ours_errors"], r["baseline_errors"]
            print(f"{r['case']:28s} {r['ours_s_median']:8.1f} {r['baseline_s']:8.1f} "
                  f"{r['speedup']:6.2f} {o['max_mm']:7.3f}/{o['median_mm']:<8.3f} "
                  f"{b['max_mm']:7.3f}/{b['median_mm']:<8.3f}")
        else:
            print(f"{r['case']:28s} total {r['total_s']:.1f} s (prepare {r['prepare_s']:.1f}, "
                  f"pairs {r['pairs_s']:.1f}, solve {r['solve_s']:.1f}); bare Open3D prepare "
                  f"{r['open3d_prepare_s']:.1f}, pairs {r['open3d_pairs_s']:.1f}; errors "
                  f"{r['errors_mod_blades']}")
    out = REPO / "bench" / "results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "registration.json").write_text(json.dumps(
        {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
