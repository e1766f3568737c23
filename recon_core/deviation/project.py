"""Signed distances of scan points to B-spline / NURBS patches, with exact foot points.

The method, step by step (the helpers cite their sources):

1. shift everything to a local origin (the control points' bounding-box centre):
   shipyard coordinates of 1e5 mm would otherwise cost five digits of S - P;
2. convert every patch to per-span polynomials (:mod:`.evaluate`);
3. tessellate all patches, find each point's closest triangle with Open3D, and
   interpolate (u, v) from the triangle's vertices (:mod:`.seed`);
4. Newton's method on the exact patch (NURBS Book §6.1, :mod:`.newton`);
5. several patches: each point first takes the patch of its closest triangle.
   Where its foot point lands on that patch's boundary (a seam, or beyond the
   surface), it is projected on every other patch as well (seeded from that
   patch's own tessellation) and keeps the smallest |P - S|. Points whose closest
   foot point is interior to a patch are not re-checked: another patch can then be
   closer only by less than the tessellation's chord error (reported as
   ``seed_chord_error_mm``), which matters only for overlapping patches.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..bspline import SurfaceArrays
from ..errors import ParameterError
from ..types import ProgressFn, report_progress
from .evaluate import PatchEvaluator
from .newton import NewtonResult, closed_directions, newton_project
from .seed import Tessellation, closest_on_tessellations, tessellate_all

_BLOCK = 1 << 18


@dataclass(frozen=True, eq=False)
class Projection:
    """Closest points of N scan points on a set of patches (world frame, mm).

    Attributes:
        distance: (N,) float64 signed distance (P - S) . n, n = S_u x S_v normalised;
            for feet on a patch edge sign((P - S) . n) |P - S|.
        patch: (N,) int64 index of the patch that is closest.
        uv: (N, 2) float64 foot-point parameters on that patch.
        foot: (N, 3) float64 foot points S(u, v).
        normal: (N, 3) float64 unit normals at the foot points.
        on_boundary: (N,) bool, the foot point lies on the patch's boundary.
        tangential_mm: (N,) float64, how far P lies beyond the boundary (0 inside).
        converged: (N,) bool, Newton met its tolerance and the normal is defined.
        evaluations: (N,) int32 surface evaluations per point (seed excluded).
        seed_chord_error_mm: the tessellation's largest chord error.
    """

    distance: np.ndarray
    patch: np.ndarray
    uv: np.ndarray
    foot: np.ndarray
    normal: np.ndarray
    on_boundary: np.ndarray
    tangential_mm: np.ndarray
    converged: np.ndarray
    evaluations: np.ndarray
    seed_chord_error_mm: float


def _check_points(points: np.ndarray) -> np.ndarray:
    pts = np.asarray(points)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ParameterError(f"points must be an (N, 3) array, got shape {pts.shape}")
    if pts.shape[0] == 0:
        raise ParameterError("no points to project")
    pts = pts.astype(np.float64, copy=False)
    if not np.all(np.isfinite(pts)):
        raise ParameterError("points contain NaN or infinity")
    return pts


def _shift_of(surfaces: Sequence[SurfaceArrays]) -> np.ndarray:
    lo = np.min([np.asarray(s.ctrl).reshape(-1, 3).min(axis=0) for s in surfaces], axis=0)
    hi = np.max([np.asarray(s.ctrl).reshape(-1, 3).max(axis=0) for s in surfaces], axis=0)
    return 0.5 * (lo + hi)


def _newton_blocks(
    ev: PatchEvaluator,
    pts: np.ndarray,
    uv: np.ndarray,
    closed: tuple[bool, bool],
    tol_mm: float,
    max_iter: int,
    progress: ProgressFn | None,
    frac: tuple[float, float],
) -> list[NewtonResult]:
    out = []
    n = len(pts)
    for i in range(0, n, _BLOCK):
        out.append(
            newton_project(
                ev,
                pts[i : i + _BLOCK],
                uv[i : i + _BLOCK],
                tol_mm=tol_mm,
                max_iter=max_iter,
                closed=closed,
            )
        )
        report_progress(
            progress,
            frac[0] + (frac[1] - frac[0]) * min(1.0, (i + _BLOCK) / n),
            "deviation: Newton projection",
        )
    return out


def _concat(parts: list[NewtonResult]) -> NewtonResult:
    if len(parts) == 1:
        return parts[0]
    fields = NewtonResult.__dataclass_fields__
    return NewtonResult(**{k: np.concatenate([getattr(p, k) for p in parts]) for k in fields})


def project_points(
    points: np.ndarray,
    surfaces: SurfaceArrays | Sequence[SurfaceArrays],
    *,
    triangle_budget: int = 200_000,
    tol_mm: float = 1e-4,
    max_iter: int = 20,
    progress: ProgressFn | None = None,
) -> Projection:
    """Closest points and signed distances of ``points`` (N, 3) mm on one or more patches.

    ``triangle_budget`` sizes the seed tessellation (all patches together),
    ``tol_mm`` is Newton's step-length test on the surface, ``max_iter`` caps the
    iterations (points that hit it come back with ``converged`` False).
    """
    pts = _check_points(points)
    surfs = [surfaces] if isinstance(surfaces, SurfaceArrays) else list(surfaces)
    if not surfs:
        raise ParameterError("no surfaces to project on")
    if not (tol_mm > 0 and max_iter >= 1):
        raise ParameterError(f"need tol_mm > 0 and max_iter >= 1, got {tol_mm}, {max_iter}")
    shift = _shift_of(surfs)
    evs = [PatchEvaluator.from_surface(s, shift) for s in surfs]
    closed = [closed_directions(e) for e in evs]
    local = pts - shift
    report_progress(progress, 0.0, "deviation: tessellating the surfaces")
    tess = tessellate_all(evs, triangle_budget)
    seeds = closest_on_tessellations(local, tess)
    report_progress(progress, 0.2, "deviation: seeds from the tessellation")

    n = len(pts)
    res = _empty(n)
    for k, ev in enumerate(evs):
        sel = np.flatnonzero(seeds.patch == k)
        if sel.size == 0:
            continue
        lo = 0.2 + 0.7 * k / len(evs)
        parts = _newton_blocks(
            ev,
            local[sel],
            seeds.uv[sel],
            closed[k],
            tol_mm,
            max_iter,
            progress,
            (lo, lo + 0.7 / len(evs)),
        )
        _store(res, sel, _concat(parts), k)

    if len(evs) > 1:
        _recheck_boundary(res, local, evs, closed, tess, tol_mm, max_iter)
    report_progress(progress, 1.0, "deviation: projected")
    return Projection(
        distance=res["distance"],
        patch=res["patch"],
        uv=res["uv"],
        foot=res["foot"] + shift,
        normal=res["normal"],
        on_boundary=res["on_boundary"],
        tangential_mm=res["tangential_mm"],
        converged=res["converged"],
        evaluations=res["evaluations"],
        seed_chord_error_mm=max(t.chord_error_mm for t in tess),
    )


def _empty(n: int) -> dict[str, np.ndarray]:
    return {
        "distance": np.zeros(n),
        "patch": np.full(n, -1, dtype=np.int64),
        "uv": np.zeros((n, 2)),
        "foot": np.zeros((n, 3)),
        "normal": np.zeros((n, 3)),
        "on_boundary": np.zeros(n, dtype=bool),
        "tangential_mm": np.zeros(n),
        "converged": np.zeros(n, dtype=bool),
        "evaluations": np.zeros(n, dtype=np.int32),
    }


def _store(res: dict[str, np.ndarray], sel: np.ndarray, nr: NewtonResult, k: int) -> None:
    for key in NewtonResult.__dataclass_fields__:
        res[key][sel] = getattr(nr, key)
    res["patch"][sel] = k


def _recheck_boundary(
    res: dict[str, np.ndarray],
    local: np.ndarray,
    evs: list[PatchEvaluator],
    closed: list[tuple[bool, bool]],
    tess: list[Tessellation],
    tol_mm: float,
    max_iter: int,
) -> None:
    """Step 5: feet on a patch boundary are projected on the other patches too."""
    cand = np.flatnonzero(res["on_boundary"])
    if cand.size == 0:
        return
    best = np.linalg.norm(local[cand] - res["foot"][cand], axis=1)
    for k, ev in enumerate(evs):
        mine = cand[res["patch"][cand] != k]
        if mine.size == 0:
            continue
        seeds = closest_on_tessellations(local[mine], [tess[k]])
        nr = newton_project(
            ev, local[mine], seeds.uv, tol_mm=tol_mm, max_iter=max_iter, closed=closed[k]
        )
        dist = np.linalg.norm(local[mine] - nr.foot, axis=1)
        pos = np.searchsorted(cand, mine)
        better = nr.converged & (dist < best[pos])
        if np.any(better):
            sub = NewtonResult(
                **{key: getattr(nr, key)[better] for key in NewtonResult.__dataclass_fields__}
            )
            _store(res, mine[better], sub, k)
            best[pos[better]] = dist[better]
