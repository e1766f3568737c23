"""Signed distances of scan points to B-spline / NURBS patches, with exact foot points.

The method, step by step (the helpers cite their sources):

1. shift everything to a local origin (the control points' bounding-box centre):
   shipyard coordinates of 1e5 mm would otherwise cost five digits of S - P;
   points that come in no spatial order are worked in voxel order (restored at
   the end), which halves the time of the closest-triangle queries;
2. convert every patch to per-span polynomials (:mod:`.evaluate`);
3. tessellate all patches, find each point's closest triangle with Open3D, and
   interpolate (u, v) from the triangle's vertices (:mod:`.seed`);
4. Newton's method on the exact patch (NURBS Book §6.1, :mod:`.newton`); on a
   polynomial patch its error bounds usually end it after the first step;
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

_BLOCK = 1 << 17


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
    foot_tol_mm: float,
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
                foot_tol_mm=foot_tol_mm,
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
    foot_tol_mm: float = 1e-3,
    progress: ProgressFn | None = None,
) -> Projection:
    """Closest points and signed distances of ``points`` (N, 3) mm on one or more patches.

    ``triangle_budget`` sizes the seed tessellation (all patches together),
    ``tol_mm`` is Newton's step-length test on the surface, ``foot_tol_mm`` the foot
    point accuracy for the one-evaluation acceptance of polynomial patches (distances
    are then within 1e-10 mm, see :func:`.newton._bounded_step_ok`), ``max_iter`` caps the
    iterations (points that hit it come back with ``converged`` False).
    """
    pts = _check_points(points)
    surfs = [surfaces] if isinstance(surfaces, SurfaceArrays) else list(surfaces)
    if not surfs:
        raise ParameterError("no surfaces to project on")
    if not (tol_mm > 0 and foot_tol_mm > 0 and max_iter >= 1):
        raise ParameterError(
            f"need tol_mm > 0, foot_tol_mm > 0, max_iter >= 1; got {tol_mm}, {foot_tol_mm}, {max_iter}"
        )
    shift = _shift_of(surfs)
    evs = [PatchEvaluator.from_surface(s, shift) for s in surfs]
    closed = [closed_directions(e) for e in evs]
    local = pts - shift
    order = spatial_order(local)
    if order is not None:  # scattered input: work in voxel order, restore at the end
        local = local[order]
    report_progress(progress, 0.0, "deviation: tessellating the surfaces")
    tess = tessellate_all(evs, triangle_budget)
    seeds = closest_on_tessellations(local, tess)
    report_progress(progress, 0.2, "deviation: seeds from the tessellation")

    n = len(pts)
    res = _empty(n)
    for k, ev in enumerate(evs):
        one = len(evs) == 1
        sel = np.arange(n) if one else np.flatnonzero(seeds.patch == k)
        if sel.size == 0:
            continue
        lo = 0.2 + 0.7 * k / len(evs)
        parts = _newton_blocks(
            ev,
            local if one else local[sel],
            seeds.uv if one else seeds.uv[sel],
            closed[k],
            tol_mm,
            max_iter,
            foot_tol_mm,
            progress,
            (lo, lo + 0.7 / len(evs)),
        )
        _store(res, sel, _concat(parts), k)

    if len(evs) > 1:
        _recheck_boundary(res, local, evs, closed, tess, tol_mm, max_iter, foot_tol_mm)
    report_progress(progress, 1.0, "deviation: projected")
    res["foot"] = res["foot"] + shift
    if order is not None:
        for key, val in res.items():
            back = np.empty_like(val)
            back[order] = val
            res[key] = back
    return Projection(
        distance=res["distance"],
        patch=res["patch"],
        uv=res["uv"],
        foot=res["foot"],
        normal=res["normal"],
        on_boundary=res["on_boundary"],
        tangential_mm=res["tangential_mm"],
        converged=res["converged"],
        evaluations=res["evaluations"],
        seed_chord_error_mm=max(t.chord_error_mm for t in tess),
    )


def spatial_order(points: np.ndarray, min_points: int = 50_000) -> np.ndarray | None:
    """A voxel order for points that come in no spatial order, else None.

    Open3D's closest-point queries and the span-table gathers run about twice as fast
    on spatially coherent input (scan order). Coherence test: the median distance
    between consecutive points (10 k samples) against the mean spacing
    sqrt(area / N), area ~ the two largest bounding-box extents; above 10 spacings the
    points are sorted by the index of a grid of ~N / 16 voxels (one argsort).
    """
    n = len(points)
    if n < min_points:
        return None
    ext = np.sort(np.ptp(points, axis=0))
    spacing = np.sqrt(max(ext[1] * ext[2], 1e-12) / n)
    i = np.linspace(0, n - 2, 10_000).astype(np.int64)
    step = float(np.median(np.linalg.norm(points[i + 1] - points[i], axis=1)))
    if step <= 10.0 * spacing:
        return None
    cell = max(float(ext[2]) / np.cbrt(n / 16.0), 4.0 * spacing, 1e-9)
    lo = points.min(axis=0)
    g = ((points - lo) / cell).astype(np.int64)
    dims = g.max(axis=0) + 1
    key = (g[:, 0] * dims[1] + g[:, 1]) * dims[2] + g[:, 2]
    return np.argsort(key, kind="stable")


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
    if sel.size == len(res["patch"]) and np.all(sel[1:] > sel[:-1]):  # all points, in order
        for key in NewtonResult.__dataclass_fields__:
            res[key] = getattr(nr, key)
        res["patch"][:] = k
        return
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
    foot_tol_mm: float,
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
            ev,
            local[mine],
            seeds.uv,
            tol_mm=tol_mm,
            max_iter=max_iter,
            closed=closed[k],
            foot_tol_mm=foot_tol_mm,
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
