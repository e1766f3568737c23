"""Multi-view registration: candidate pairs -> pair registrations -> graph -> joint LS.

The orchestrator of the registration stage (DESIGN.md section 2), one step per
function so the service can spread the per-view and per-pair work over workers:

1. :func:`.despike.despike_views` (dense structured views lose their spikes first),
   then :func:`choose_voxel_sizes` / :func:`prepare_view` per view (:mod:`.features`);
2. :func:`candidate_pairs`: every pair (or, with pose hints, the pairs whose hinted
   extents meet);
3. :func:`register_pair` per pair (:mod:`.pairwise`), stopped at the middle pyramid
   level: its job is the right basin, not the last micrometre;
4. :func:`solve_multiview`: a cycle-consistent spanning tree plus loop closures over
   all verified hypotheses (:mod:`.graph`), a pose graph (:mod:`.posegraph`), then the
   joint point-to-plane least squares over every overlapping pair at the fine level
   (:mod:`.joint`); views that end up on no other view are reported failed, and views
   whose overlaps together leave a motion nearly free are flagged weakly constrained
   (:func:`.confidence.view_constraints`, from the joint system's marginal information);
   a merge that puts one view where another's scanner saw through is solved again
   without the views that contradict it, which are reported failed (:mod:`.freespace`).

:func:`register_views` chains them; :func:`merge_views` concatenates the registered
views (never the failed ones).
"""

from __future__ import annotations

import time

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError, RegistrationError
from ..params.registration import RegistrationParams
from ..types import ProgressFn, View, invert_rigid, report_progress, transform_points
from .confidence import pair_confidence, view_constraints
from .despike import despike_views, with_despiked
from .features import PreparedView, choose_voxel_sizes, prepare_view
from .freespace import conflict_drops
from .graph import search_configurations
from .joint import CONVERGED_STEP
from .matching import PairStats
from .pairwise import PairResult, register_pair
from .parallel import map_ordered
from .refine import Support, finish_selection, probe, start_selection
from .results import MultiViewResult, PairRegistration, ViewRegistration

#: a pair hypothesis whose quality is below this share of its overlap is contradicted by
#: its near misses (:func:`.verify.evaluate`) and joins nothing. On the 6-view simulated
#: propeller (100 k or 1 M points per view), whose two halves share only thin edges, no
#: pair found the right placement between them (true overlaps 0.00-0.22), and wrong
#: hypotheses with quality 0.14-0.37 of their overlap merged the halves 230-250 mm apart
#: with every view reported converged; the right placements of the same pairs score
#: 0.64-0.88 of their overlap, well-overlapping pairs 0.8-0.9. Now the half that cannot
#: be joined is reported failed. Once the spikes are gone (:mod:`.despike`) wrong joins of
#: that layout score 0.41-0.71: no ratio separates them, the free-space check does
#: (:mod:`.freespace`)
CONTRADICTED = 0.4


def candidate_pairs(
    prepared: list[PreparedView],
    hints: list[np.ndarray] | None = None,
    max_views_all_pairs: int = 30,
) -> list[tuple[int, int]]:
    """Pairs (i, j), i < j, worth registering.

    Without hints every pair (up to ``max_views_all_pairs`` views; beyond that, each
    view's 8 most similar views by mean FPFH descriptor). With hints, the pairs whose
    hinted world bounding boxes, grown by two coarse voxels, intersect.
    """
    n = len(prepared)
    if hints is not None:
        boxes = []
        for p, T in zip(prepared, hints, strict=True):
            w = transform_points(np.asarray(T, dtype=np.float64), p.points[0])
            g = 2.0 * p.voxels_mm[0]
            boxes.append((w.min(0) - g, w.max(0) + g))
        return [
            (i, j) for i in range(n) for j in range(i + 1, n)
            if np.all(boxes[i][0] <= boxes[j][1]) and np.all(boxes[j][0] <= boxes[i][1])
        ]
    if n <= max_views_all_pairs:
        return [(i, j) for i in range(n) for j in range(i + 1, n)]
    desc = np.array([p.fpfh.mean(0) for p in prepared])
    _, nb = cKDTree(desc).query(desc, k=min(9, n))
    return sorted({(min(i, int(j)), max(i, int(j))) for i in range(n) for j in nb[i, 1:]})


def solve_multiview(
    n_views: int,
    pair_results: list[PairResult],
    prepared: list[PreparedView],
    params: RegistrationParams | None = None,
    hints: list[np.ndarray] | None = None,
    progress: ProgressFn | None = None,
) -> MultiViewResult:
    """Poses of all views from the pair results (module docstring, step 4).

    Args:
        n_views: number of views (``prepared`` has one entry per view).
        pair_results: results with ``i``, ``j`` set (any order).
        hints: per view (4, 4) ``T_world_view`` hints; the world is then the hints'.
    """
    prm = params or RegistrationParams()
    if len(prepared) != n_views:
        raise ParameterError("prepared must have one entry per view")
    t0 = time.perf_counter()
    warnings: list[str] = []
    for pr in pair_results:
        if not (0 <= pr.i < n_views and 0 <= pr.j < n_views) or pr.i == pr.j:
            raise ParameterError(f"pair result with bad indices ({pr.i}, {pr.j})")
    v0 = max(p.voxels_mm[0] for p in prepared)
    vf = max(p.voxels_mm[-1] for p in prepared)
    probes = [probe(p) for p in prepared]
    support = Support(prepared, v0, prm.threads)
    inlier_mm = 2.5 * float(np.median([p.noise_mm for p in prepared]))
    t_graph = time.perf_counter() - t0
    # a merge that puts one view where another's scanner saw through is solved again
    # without the views that contradict it (.freespace), which are reported failed
    excluded: dict[int, str] = {}
    while True:
        kept = [pr for pr in pair_results if pr.i not in excluded and pr.j not in excluded]
        tg = time.perf_counter()
        configs = search_configurations(n_views, _candidates(kept, prm), probes, 2.0 * v0,
                                        support, placement=support.placement)[:2]
        t_graph += time.perf_counter() - tg
        best = None
        starts = map_ordered(lambda sel: start_selection(sel, prepared, prm, hints, v0, vf,
                                                         inlier_mm),
                             [sel for _, sel in configs], prm.threads)
        for k_cfg, sts in enumerate(starts):  # the selections compared after pass 1, in order
            for st in sts:
                if best is None or st.score > best.score * 1.01:
                    best = st
            # a solve again after a free-space conflict stays at the progress reached
            done = 1.0 if excluded else (k_cfg + 1) / len(configs)
            report_progress(progress, 0.5 * done, "joint refinement")
        T, members, reasons, jr, ref = finish_selection(best, prepared, prm, hints, v0, vf,
                                                        inlier_mm)
        registered = [k for k in range(n_views) if k not in reasons and k not in excluded]
        drops = conflict_drops(prepared, T, registered, prm.threads)
        if not drops:
            break
        excluded.update(drops)
    reasons = {**reasons, **excluded}
    t1 = t0 + t_graph
    report_progress(progress, 1.0, "joint refinement done")
    t3 = time.perf_counter()
    cons = {}
    if jr is not None and jr.information is not None and len(members) > 1:
        cons = view_constraints(jr.information, jr.info_weight, jr.centre, jr.view_centroid,
                                jr.view_radius, ref, [k for k in members if k not in reasons],
                                float(jr.scale_mm))
    if jr is not None and not jr.converged:
        warnings.append(f"joint refinement stopped after {jr.iterations} steps still moving "
                        f"({jr.last_step_mm:.3g} mm in the last step; it converges below "
                        f"{CONVERGED_STEP * jr.scale_mm:.2g} mm): the registered views are reported "
                        "as not converged")
    views_out = []
    for k in range(n_views):
        failed = k in reasons
        if failed:
            warnings.append(f"view {prepared[k].name!r} failed: {reasons[k]}")
        fit = float(jr.view_fitness[k]) if jr is not None and not failed else 0.0
        rmse = float(jr.view_rmse_mm[k]) if jr is not None and not failed else float("inf")
        vc = cons.get(k) if not failed else None
        note = "" if vc is None else vc.note(prepared[ref].name)
        if note:
            warnings.append(f"view {prepared[k].name!r} {note}")
        views_out.append(ViewRegistration(
            prepared[k].name, T[k] if not failed else np.eye(4),
            bool(not failed and (jr is None or jr.converged)),
            fit, rmse, failed, reasons.get(k, ""),
            bool(vc is not None and vc.weak), None if vc is None else vc.slip_mm,
            None if vc is None else vc.to_dict(), note,
        ))
    pairs_out = _pair_report(pair_results, jr, T, reasons, prepared, vf, warnings, prm.threads)
    timings = {"graph_s": t1 - t0, "refine_s": t3 - t1}
    return MultiViewResult(tuple(views_out), tuple(pairs_out), ref, tuple(warnings), timings,
                           (v0, vf))


def _candidates(pair_results: list[PairResult], prm: RegistrationParams) -> list[tuple]:
    """The verified hypotheses that may join views, each stored as (i, j), i < j."""
    cands = []
    for pr in pair_results:
        for h_idx, h in enumerate(pr.alternatives):
            if (h.overlap < prm.min_overlap or h.quality < 0.5 * prm.min_overlap
                    or h.quality < CONTRADICTED * h.overlap):
                continue  # too small, or contradicted by near misses (verify.evaluate)
            if pr.i < pr.j:
                cands.append((h.quality, pr.i, pr.j, h_idx, h.T_a_b, h.information))
            else:  # store as (j, i): invert the transform, move the information
                Ti = invert_rigid(h.T_a_b)
                Ad = _adjoint(h.T_a_b)
                cands.append((h.quality, pr.j, pr.i, h_idx, Ti, Ad.T @ h.information @ Ad))
    return cands


def _adjoint(T: np.ndarray) -> np.ndarray:
    """Adjoint of a rigid motion for (omega, v) twists: moves an information matrix."""
    R, t = T[:3, :3], T[:3, 3]
    tx = np.array([[0.0, -t[2], t[1]], [t[2], 0.0, -t[0]], [-t[1], t[0], 0.0]])
    A = np.zeros((6, 6))
    A[:3, :3] = R
    A[3:, 3:] = R
    A[3:, :3] = tx @ R
    return A


def _pair_report(pair_results, jr, T, reasons, prepared, vf, warnings,
                 threads: int = 1) -> list[PairRegistration]:
    """Per pair: final overlap / residual, and the confidence of the pairs used."""
    out: dict[tuple[int, int], PairRegistration] = {}

    def confidence(s: PairStats):
        T_ij = invert_rigid(T[s.i]) @ T[s.j]
        try:
            return T_ij, pair_confidence(prepared[s.i].points[-1], prepared[s.i].normals[-1],
                                         prepared[s.j].points[-1], T_ij, 2.0 * vf,
                                         tree_a=prepared[s.i].tree())
        except ParameterError:
            return T_ij, None  # too few correspondences to judge

    used = [s for s in (jr.pairs if jr is not None else ())
            if s.i not in reasons and s.j not in reasons]
    for s, (T_ij, c) in zip(used, map_ordered(confidence, used, threads), strict=True):
        if c is not None and c.weak:
            warnings.append(f"pair {prepared[s.i].name!r}-{prepared[s.j].name!r}: "
                            f"{c.description}")
        out[(s.i, s.j)] = PairRegistration(
            s.i, s.j, s.overlap, s.residual_mm, s.overlap, True, T_ij,
            None if c is None else c.to_dict())
    for pr in pair_results:
        i, j = min(pr.i, pr.j), max(pr.i, pr.j)
        if (i, j) in out:
            continue
        T_ij = pr.T_a_b if pr.i == i else invert_rigid(pr.T_a_b)
        out[(i, j)] = PairRegistration(i, j, pr.overlap, pr.inlier_rmse_mm, pr.fitness, False, T_ij)
    return [out[k] for k in sorted(out)]


def register_candidate_pair(a: PreparedView, b: PreparedView, T_init: np.ndarray | None,
                            i: int, j: int, params: RegistrationParams, n: int = 0) -> PairResult:
    """:func:`register_pair` of candidate pair number ``n`` with the job's parameters
    (the per-pair unit of work the service spreads over workers)."""
    prm = params
    return register_pair(
        a, b, T_init, i=i, j=j, method=prm.method,
        kernel=prm.robust_kernel, finest_level=max(prm.n_levels - 2, 0),
        n_samples=prm.ransac_samples, top_k=prm.ransac_top_k, use_fgr=prm.use_fgr,
        use_pca=prm.use_pca,
        keep=prm.hypotheses_kept, min_overlap=prm.min_overlap, seed=prm.seed + n,
    )


def register_views(
    views: list[View],
    params: RegistrationParams | None = None,
    progress: ProgressFn | None = None,
) -> MultiViewResult:
    """All views into one frame: the steps of the module docstring chained.

    Raises:
        ParameterError: fewer than two views, or a view too small to register.
        RegistrationError: no pair of views overlaps at all.
    """
    prm = params or RegistrationParams()
    if len(views) < 2:
        raise ParameterError(f"need at least two views to register, got {len(views)}")
    t0 = time.perf_counter()
    report_progress(progress, 0.0, "choosing voxel sizes")
    despiked = despike_views(views, prm)
    views = [v for v, _ in despiked]
    t_despike = time.perf_counter() - t0
    coarse, fine = choose_voxel_sizes(views, prm.coarse_points, prm.fine_points, prm.threads)
    prepared = []
    for k, p in enumerate(map_ordered(lambda v: prepare_view(v, coarse, fine, prm.n_levels),
                                      views, prm.threads)):
        prepared.append(p)
        report_progress(progress, 0.15 * (k + 1) / len(views), f"prepared view {p.name!r}")
    t1 = time.perf_counter()
    hints = None
    if prm.use_hints == "auto" and all(v.T_world_view_hint is not None for v in views):
        hints = [np.asarray(v.T_world_view_hint, dtype=np.float64) for v in views]
    pairs = candidate_pairs(prepared, hints, prm.max_views_all_pairs)
    def one_pair(n_ij: tuple[int, tuple[int, int]]) -> PairResult:
        n, (i, j) = n_ij
        T0 = invert_rigid(hints[i]) @ hints[j] if hints is not None else None
        return register_candidate_pair(prepared[i], prepared[j], T0, i, j, prm, n)

    results = []
    for n, pr in enumerate(map_ordered(one_pair, enumerate(pairs), prm.threads)):
        results.append(pr)
        report_progress(progress, 0.15 + 0.6 * (n + 1) / len(pairs),
                        f"registered pair {pr.i}-{pr.j} ({n + 1}/{len(pairs)})")
    t2 = time.perf_counter()

    def sub_progress(f: float, msg: str) -> bool | None:
        report_progress(progress, 0.75 + 0.25 * f, msg)
        return None

    res = solve_multiview(len(views), results, prepared, prm, hints, sub_progress)
    timings = {"despike_s": t_despike, "prepare_s": t1 - t0, "pairs_s": t2 - t1, **res.timings,
               "total_s": time.perf_counter() - t0}
    return MultiViewResult(with_despiked(res.views, [n for _, n in despiked]), res.pairs,
                           res.reference, res.warnings, timings, res.voxels_mm)


def merge_views(
    views: list[View], result: MultiViewResult
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Registered views in the world frame, failed views left out.

    Returns (points (N, 3) float64, normals (N, 3) or None when any kept view has
    none, view_index (N,) int32 index of the input view of each point).
    """
    if len(views) != len(result.views):
        raise ParameterError("result does not belong to these views")
    keep = [k for k, r in enumerate(result.views) if not r.failed]
    if not keep:
        raise RegistrationError("every view failed: nothing to merge")
    pts = [transform_points(result.views[k].T_world_view, views[k].points) for k in keep]
    idx = [np.full(len(views[k]), k, dtype=np.int32) for k in keep]
    if all(views[k].normals is not None for k in keep):
        nrm = np.vstack([views[k].normals @ result.views[k].T_world_view[:3, :3].T for k in keep])
    else:
        nrm = None
    return np.vstack(pts), nrm, np.concatenate(idx)
