"""Stage ``register``: despike (per view) → voxel sizes → prepared views (per view) →
pairs (per pair) → graph.

The same steps as :func:`recon_core.registration.register_views`, split at the points
where the work can spread over workers: each view's despike, each view's pyramid and
features, each pair's hypotheses and verification. The result is ``work/register/registration.json``
(``MultiViewResult.to_dict()``), the poses every later stage uses.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..params import PipelineParams
from ..types import ProgressFn
from .ingest import load_views, view_index
from .stages import Phase, register_stage
from .store import from_jsonable, load_view, save_view, to_jsonable
from .workspace import Workspace

REGISTRATION = "work/register/registration.json"
_SCALE = "work/register/scale.json"
_PAIRS = "work/register/pairs.json"


def _despiked_rel(k: int) -> str:
    return f"work/register/despiked_{k:03d}"


def _prepared_rel(k: int) -> str:
    return f"work/register/prepared_{k:03d}.npz"


def _pair_rel(i: int, j: int) -> str:
    return f"work/register/pair_{i:03d}_{j:03d}.json"


def _hints(views) -> list[np.ndarray] | None:
    if all(v.T_world_view_hint is not None for v in views):
        return [np.asarray(v.T_world_view_hint, dtype=np.float64) for v in views]
    return None


# ---------------------------------------------------------------- phase 1: despike, scale

def _despike_units(ws: Workspace, params: PipelineParams) -> list[str]:
    n = len(view_index(ws))
    return [str(k) for k in range(n)] if n >= 2 else []


def _despike(ws: Workspace, params: PipelineParams, unit: str, progress: ProgressFn | None) -> None:
    """A dense structured view loses its spikes (registration.despike): the copy and
    the count, for the voxel sizes and the prepare units."""
    from ..registration.despike import despike, wants_despike

    k = int(unit)
    view = load_view(ws, view_index(ws)[k]["file"])
    n = 0
    if wants_despike(view, params.registration):
        view, n = despike(view)
        if n:
            save_view(ws, _despiked_rel(k) + ".npz", view)
    ws.write_json(_despiked_rel(k) + ".json", {"despiked": n})


def _despiked_view(ws: Workspace, k: int, n_despiked: int):
    return load_view(ws, _despiked_rel(k) + ".npz" if n_despiked else view_index(ws)[k]["file"])


def _scale(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..registration import choose_voxel_sizes

    prm = params.registration
    n = len(view_index(ws))
    if n < 2:
        ws.write_json(_SCALE, {"single_view": True})
        return
    # the voxel sizes are chosen on the despiked views
    counts = [int(ws.read_json(_despiked_rel(k) + ".json")["despiked"]) for k in range(n)]
    views = [_despiked_view(ws, k, c) for k, c in enumerate(counts)]
    coarse, fine = choose_voxel_sizes(views, prm.coarse_points, prm.fine_points)
    hints = _hints(views) if prm.use_hints != "never" else None
    ws.write_json(_SCALE, {"single_view": False, "coarse_mm": coarse, "fine_mm": fine,
                           "use_hints": hints is not None, "despiked": counts})


def _single(ws: Workspace) -> bool:
    return bool(ws.read_json(_SCALE)["single_view"])


# ---------------------------------------------------------------- phase 2: prepare

def _view_units(ws: Workspace, params: PipelineParams) -> list[str]:
    return [] if _single(ws) else [str(k) for k in range(len(view_index(ws)))]


def _prepare(ws: Workspace, params: PipelineParams, unit: str, progress: ProgressFn | None) -> None:
    from ..registration import prepare_view

    k = int(unit)
    scale = ws.read_json(_SCALE)
    view = _despiked_view(ws, k, scale["despiked"][k])
    prepared = prepare_view(view, scale["coarse_mm"], scale["fine_mm"], params.registration.n_levels)
    ws.write_arrays(_prepared_rel(k), **prepared.to_npz_dict())


def _load_prepared(ws: Workspace, k: int):
    from ..registration import PreparedView

    return PreparedView.from_npz_dict(ws.read_arrays(_prepared_rel(k)))


def _choose_pairs(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..registration import candidate_pairs

    if _single(ws):
        ws.write_json(_PAIRS, [])
        return
    n = len(view_index(ws))
    prepared = [_load_prepared(ws, k) for k in range(n)]
    hints = _hints(load_views(ws)) if ws.read_json(_SCALE)["use_hints"] else None
    pairs = candidate_pairs(prepared, hints, params.registration.max_views_all_pairs)
    ws.write_json(_PAIRS, [list(p) for p in pairs])


# ---------------------------------------------------------------- phase 3: pairs

def _pair_units(ws: Workspace, params: PipelineParams) -> list[str]:
    return [f"{i}-{j}" for i, j in ws.read_json(_PAIRS)]


def _register_pair(ws: Workspace, params: PipelineParams, unit: str,
                   progress: ProgressFn | None) -> None:
    from ..registration.multiview import register_candidate_pair
    from ..types import invert_rigid

    i, j = (int(s) for s in unit.split("-"))
    n_pair = [tuple(p) for p in ws.read_json(_PAIRS)].index((i, j))
    T0 = None
    if ws.read_json(_SCALE)["use_hints"]:
        hi, hj = (load_view(ws, view_index(ws)[k]["file"]).T_world_view_hint for k in (i, j))
        T0 = invert_rigid(hi) @ hj
    result = register_candidate_pair(_load_prepared(ws, i), _load_prepared(ws, j), T0, i, j,
                                     params.registration, n_pair)
    save_pair_result(ws, i, j, result)


def _solve(ws: Workspace, params: PipelineParams, progress: ProgressFn | None) -> None:
    from ..registration import solve_multiview
    from ..registration.despike import with_despiked

    entries = view_index(ws)
    if _single(ws):
        view = load_view(ws, entries[0]["file"])
        T = view.T_world_view_hint if view.T_world_view_hint is not None else np.eye(4)
        ws.write_json(REGISTRATION, {
            "views": [{"name": view.name, "T_world_view": T.tolist(), "converged": True,
                       "fitness": 1.0, "inlier_rmse_mm": 0.0, "failed": False,
                       "reason": "single view: nothing to register"}],
            "pairs": [], "reference": 0, "warnings": [], "timings": {}, "voxels_mm": [0.0, 0.0]})
        return
    n = len(entries)
    prepared = [_load_prepared(ws, k) for k in range(n)]
    results = [load_pair_result(ws, i, j) for i, j in ws.read_json(_PAIRS)]
    scale = ws.read_json(_SCALE)
    hints = _hints(load_views(ws)) if scale["use_hints"] else None
    res = solve_multiview(n, results, prepared, params.registration, hints, progress)
    out = replace(res, views=with_despiked(res.views, scale["despiked"])).to_dict()
    for v, e in zip(out["views"], entries, strict=True):
        v["name"] = e["name"]
    ws.write_json(REGISTRATION, out)


def registration_poses(ws: Workspace) -> tuple[list[np.ndarray], list[bool]]:
    """Per view: ``T_world_view`` and whether it registered (after ``register``)."""
    reg = ws.read_json(REGISTRATION)
    return ([np.asarray(v["T_world_view"], dtype=np.float64) for v in reg["views"]],
            [not v["failed"] for v in reg["views"]])


# ---------------------------------------------------------------- (de)serialisation

def save_pair_result(ws: Workspace, i: int, j: int, result) -> None:
    ws.write_json(_pair_rel(i, j), to_jsonable(result))


def load_pair_result(ws: Workspace, i: int, j: int):
    from ..registration import PairResult

    return from_jsonable(PairResult, ws.read_json(_pair_rel(i, j)))


register_stage(
    "register",
    Phase("register", "scale", _despike_units, _despike, _scale),
    Phase("register", "prepare", _view_units, _prepare, _choose_pairs),
    Phase("register", "pairs", _pair_units, _register_pair, _solve),
)
