"""The filtering stage: per-view steps and merged-cloud steps, each with its report.

Per view, in the view's own frame (scanner at the origin), where the scan order still
exists (DESIGN §1, §6):

1. chord-deviation noise on scan lines (rows and columns of a structured view, else
   lines built by slicing);
2. statistical outliers (k neighbours, std ratio);
3. radius outliers (optional);
4. chord simplification (optional), on the same scan lines restricted to the survivors
   (a chord bridges the removed points);
5. normals (Open3D PCA, scan order), oriented towards the scanner (by default at the
   view's origin).

On the merged cloud: voxel thinning (indices, so normals follow), then the bilateral
filter. ``View.row`` / ``col`` / ``intensity`` / ``normals`` follow every removal.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import ParameterError
from ..params.filtering import FilterParams
from ..types import View
from .bilateral import bilateral_filter
from .chord import remove_chord_noise, simplify_chord
from .normals import estimate_normals
from .outliers import radius_outliers, statistical_outliers
from .report import FilterStepReport, Timer, check_normals, check_points
from .scanlines import ScanLines, sliced_line_sets, structured_lines
from .spacing import estimate_spacing
from .thinning import voxel_thin


def view_line_sets(view: View, params: FilterParams) -> list[ScanLines]:
    """The scan lines of a view for ``params.chord_lines`` (see FilterParams)."""
    mode = params.chord_lines
    if mode == "auto":
        mode = "both" if view.is_structured else "sliced"
    if mode in ("rows", "cols", "both"):
        if view.row is None or view.col is None:
            raise ParameterError(
                f"{view.name}: chord_lines={mode!r} needs View.row/col (an unstructured view)"
            )
        kinds = ["rows", "cols"] if mode == "both" else [mode]
        return [
            structured_lines(view.row, view.col, along=k, max_gap=params.max_index_gap)
            for k in kinds
        ]
    return sliced_line_sets(view.points, params.slice_thickness_mm, normals=view.normals)


def filter_view(
    view: View, params: FilterParams | None = None, scanner_position_mm: np.ndarray | None = None
) -> tuple[View, list[FilterStepReport]]:
    """Per-view filtering (module docstring): the filtered view and one report per step.

    ``scanner_position_mm``: (3,) the scanner in the view's own frame, which the normals
    are turned to face; default ``view.meta["scanner_position_mm"]`` if present, else the
    frame's origin (where E57 and other scanner-frame files put the scanner: a view in
    another frame must say where its scanner is)."""
    params = FilterParams() if params is None else params
    if scanner_position_mm is None:
        scanner_position_mm = view.meta.get("scanner_position_mm", np.zeros(3))
    scanner = np.asarray(scanner_position_mm, dtype=np.float64)
    if scanner.shape != (3,) or not np.isfinite(scanner).all():
        raise ParameterError(f"{view.name}: scanner_position_mm must be a finite (3,) vector")
    check_points(view.points, f"{view.name}: points", min_points=3)
    if view.normals is not None:
        check_normals(view.normals, len(view))
    reports: list[FilterStepReport] = []
    cur = view
    spacing: float | None = None

    def get_spacing() -> float:
        nonlocal spacing
        if spacing is None:
            spacing = estimate_spacing(cur.points)
        return spacing

    lines: list[ScanLines] | None = None
    if params.chord_noise or params.simplify:
        lines = view_line_sets(cur, params)

    def apply(keep: np.ndarray) -> None:
        nonlocal cur, lines
        if keep.all():
            return
        cur = cur.subset(keep)
        if lines is not None:
            lines = [ls.restrict(keep) for ls in lines]

    if params.chord_noise and lines is not None:
        keep, rep = remove_chord_noise(
            cur.points,
            lines,
            tol_mm=params.chord_tol_mm,
            k=params.chord_noise_k,
            tol_min_mm=params.chord_tol_min_mm,
            guard_ratio=params.chord_guard_ratio,
            max_iterations=params.chord_max_iterations,
            end_factor=params.chord_end_factor,
            window=params.chord_window,
            floor=params.chord_noise_floor,
        )
        reports.append(rep)
        apply(keep)
    if params.statistical and len(cur) > params.stat_k:
        keep, rep = statistical_outliers(
            cur.points, params.stat_k, params.stat_std_ratio, local=params.stat_local
        )
        reports.append(rep)
        apply(keep)
    if params.radius_outliers:
        radius = params.radius_mm if params.radius_mm is not None else 3.0 * get_spacing()
        keep, rep = radius_outliers(cur.points, radius, params.radius_min_neighbors)
        reports.append(rep)
        apply(keep)
    if params.simplify and lines is not None:
        max_spacing = params.simplify_max_spacing_mm
        if max_spacing is None:
            max_spacing = 6.0 * get_spacing()
        keep, rep = simplify_chord(
            cur.points,
            lines,
            tol_mm=params.simplify_tol_mm,
            ratio=params.simplify_ratio,
            max_spacing_mm=max_spacing,
            max_passes=params.simplify_max_passes,
        )
        reports.append(rep)
        apply(keep)
    if len(cur) < 3:
        raise ParameterError(f"{view.name}: filtering left {len(cur)} of {len(view)} points")
    if params.estimate_normals and cur.normals is None:
        with Timer() as timer:
            normals = estimate_normals(cur.points, params.normals_k, towards=scanner)
        cur = replace(cur, normals=normals)
        reports.append(
            FilterStepReport(
                "normals",
                len(cur),
                0,
                {"k": params.normals_k, "towards_mm": scanner.tolist()},
                timer.seconds,
            )
        )
    return cur, reports


def filter_merged(
    points: np.ndarray, normals: np.ndarray | None, params: FilterParams | None = None
) -> tuple[np.ndarray, np.ndarray | None, list[FilterStepReport]]:
    """Merged-cloud filtering (module docstring): (points, normals, reports).

    ``normals`` (N, 3) or None; if None and the bilateral filter runs, they are estimated
    (unoriented: the filter does not need a sign, but meshing does)."""
    params = FilterParams() if params is None else params
    pts = check_points(points, "merged points", min_points=4)
    nrm = None if normals is None else check_normals(normals, pts.shape[0])
    reports: list[FilterStepReport] = []
    if params.voxel_mm > 0:
        idx, rep = voxel_thin(pts, params.voxel_mm)
        reports.append(rep)
        pts = pts[idx]
        nrm = None if nrm is None else nrm[idx]
    if params.bilateral and pts.shape[0] >= 4:
        if nrm is None:
            with Timer() as timer:
                nrm = estimate_normals(pts, params.normals_k)
            reports.append(
                FilterStepReport(
                    "normals",
                    pts.shape[0],
                    0,
                    {"k": params.normals_k, "oriented": False},
                    timer.seconds,
                )
            )
        pts, rep = bilateral_filter(
            pts,
            nrm,
            k=params.bilateral_k,
            sigma_d_mm=params.bilateral_sigma_d_mm,
            sigma_n_mm=params.bilateral_sigma_n_mm,
            iterations=params.bilateral_iterations,
        )
        reports.append(rep)
    return pts, nrm, reports
