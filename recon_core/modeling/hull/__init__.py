"""A hull: its frame, stations / waterlines / offsets, skinned sides, bulb and ends.

The traditional route (DESIGN §1): the mesh is cut at stations x = const (hull frame:
x along the length, y to port, z up); each side's half-section, keel to sheer, is
resampled and the sections are skinned into one surface per side (NURBS Book §10.3).
Where the sections stop being simple (a bulbous bow, the ends of the hull), the
points are fitted directly by least squares: the bulb on a base cylinder along the
length, each end on its own best-fit plane.
"""

from __future__ import annotations

import numpy as np

from ...errors import FittingError
from ...fitting import CylinderBase, fit_plane, skin_sections
from ...params.fitting import FitParams
from ...params.sections import SectionParams, SegmentationParams
from ...sections import offsets_table, stations, waterlines
from ...segmentation import detect_bulb, detect_hull_axes, split_hull
from ...types import Mesh, ProgressFn, invert_rigid, report_progress, transform_points
from ..common import lsq_fit, transform_surface
from ..result import ModelResult, Patch

SKIN_STATIONS = 41
SECTION_POINTS = 150
END_MARGIN = 0.01  # of the length, kept off the hull's ends for the cuts


def _positions(values, spacing, count, lo: float, hi: float) -> np.ndarray:
    if values:
        return np.asarray(values, dtype=np.float64)
    m = END_MARGIN * (hi - lo)
    if spacing:
        return np.arange(np.ceil((lo + m) / spacing), np.floor((hi - m) / spacing) + 1) * spacing
    return np.linspace(lo + m, hi - m, count)


def _resample(run: np.ndarray, n: int) -> np.ndarray:
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(run, axis=0), axis=1))])
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, run[:, k]) for k in range(3)], axis=1)


def half_section(section, side: int, centre_z_mm: float, n: int = SECTION_POINTS) -> np.ndarray | None:
    """One side of a station (``side`` +1 port, -1 starboard), keel to deck, as n points.

    A scanned hull's mesh has holes (the flat of bottom seen at grazing angles, the
    deck edge), so a station comes in pieces. All its points on that side are ordered
    by their angle about the point (y = 0, z = ``centre_z_mm``) inside the section —
    a ship section is star-shaped from there, from the keel (-90°) up the side to the
    deck or sheer (+90°) — and resampled by arc length along that order; holes are
    bridged by straight lines. None if the side has too few points.
    """
    pts = [p[side * p[:, 1] >= -1e-6] for p in section.polylines]
    P = np.concatenate([p for p in pts if p.shape[0]] or [np.zeros((0, 3))])
    if P.shape[0] < 8:
        return None
    ang = np.arctan2(P[:, 2] - centre_z_mm, side * P[:, 1])
    P = P[np.argsort(ang, kind="stable")]
    keep = np.concatenate([[True], np.linalg.norm(np.diff(P, axis=0), axis=1) > 1e-9])
    P = P[keep]
    return _resample(P, n) if P.shape[0] >= 4 else None


def consistent_stations(runs: list[np.ndarray | None], tol: float = 0.05) -> np.ndarray:
    """(K,) bool: the stations whose half-section agrees with its neighbours'.

    A mesh hole at the turn of the bilge or the deck edge cuts a station's run short,
    and the longest remaining piece is then another part of the section: skinning
    through it would fold the surface. A run is kept when its length and its end
    point lie within ``tol`` (of the median run length) of the running median of the
    five nearest stations.
    """
    n = len(runs)
    ok = np.array([r is not None for r in runs])
    feats = np.full((n, 4), np.nan)
    for i, r in enumerate(runs):
        if r is not None:
            feats[i] = [np.linalg.norm(np.diff(r, axis=0), axis=1).sum(), *r[-1]]
    if ok.sum() < 3:
        return ok
    scale = float(np.nanmedian(feats[:, 0]))
    keep = ok.copy()
    for i in np.flatnonzero(ok):
        lo, hi = max(0, i - 2), min(n, i + 3)
        med = np.nanmedian(feats[lo:hi], axis=0)
        if np.abs(feats[i, 0] - med[0]) > tol * scale or \
                np.linalg.norm(feats[i, 2:] - med[2:]) > tol * scale:
            keep[i] = False
    return keep


def _longest_block(valid: np.ndarray, max_gap: int = 2) -> np.ndarray:
    """Indices of the longest run of valid stations, bridging gaps of ``max_gap``."""
    idx = np.flatnonzero(valid)
    if idx.size == 0:
        return idx
    breaks = np.flatnonzero(np.diff(idx) > max_gap + 1)
    blocks = np.split(idx, breaks + 1)
    return max(blocks, key=len)


def _skin_side(mesh_h: Mesh, xs: np.ndarray, side: int, fit: FitParams, warnings: list[str]):
    """(SurfaceFit in the hull frame, x range) of one side, or None."""
    secs = stations(mesh_h, xs)
    zc = 0.5 * float(mesh_h.vertices[:, 2].min() + mesh_h.vertices[:, 2].max())
    runs = [half_section(s, side, zc) for s in secs]
    chosen_idx = _longest_block(consistent_stations(runs))
    chosen = [runs[i] for i in chosen_idx]
    name = "port" if side > 0 else "starboard"
    if len(chosen) < 4:
        warnings.append(f"{name} side: only {len(chosen)} usable stations, not skinned")
        return None
    c = fit.curve
    u = np.linspace(0.0, 1.0, SECTION_POINTS)
    try:
        f = skin_sections(chosen, degree_u=c.degree, degree_v=fit.skin.degree_v, tol_mm=c.tol_mm,
                          max_ctrl_u=min(c.max_ctrl, SECTION_POINTS // 3), fixed_ends=False,
                          tol_measure=c.tol_measure, param_correction=c.param_correction,
                          newton_steps=c.newton_steps, params=[u] * len(chosen),
                          projection_steps=fit.skin.projection_steps)
    except FittingError as e:
        warnings.append(f"{name} side: skinning failed: {e}")
        return None
    return f, (float(xs[chosen_idx[0]]), float(xs[chosen_idx[-1]]))


def model_hull(points: np.ndarray, normals: np.ndarray | None, mesh: Mesh,
               seg_params: SegmentationParams, sec_params: SectionParams, fit_params: FitParams,
               progress: ProgressFn | None = None) -> ModelResult:
    """Skinned sides, least-squares bulb and ends of a registered hull cloud and its mesh."""
    sp = seg_params
    report_progress(progress, 0.0, "hull: frame")
    frame = detect_hull_axes(mesh, up_hint=sp.up_hint)
    T = frame.T_world_hull
    Tinv = invert_rigid(T)
    mesh_h = Mesh(transform_points(Tinv, mesh.vertices), mesh.triangles)
    P = transform_points(Tinv, points)
    lo, hi = mesh_h.vertices.min(axis=0), mesh_h.vertices.max(axis=0)
    warnings: list[str] = []

    bulb = None
    if sp.detect_bulb:
        bulb = detect_bulb(mesh, frame, bow_sign=sp.bow_sign, waterline_z_mm=sp.waterline_z_mm,
                           min_prominence=sp.bulb_min_prominence)
    report_progress(progress, 0.1, "hull: stations and waterlines")
    sc = sec_params
    xs = _positions(sc.stations_x_mm, sc.station_spacing_mm, sc.station_count, lo[0], hi[0])
    zs = _positions(sc.waterlines_z_mm, sc.waterline_spacing_mm, sc.waterline_count, lo[2], hi[2])
    st, wl = stations(mesh_h, xs), waterlines(mesh_h, zs)
    table = offsets_table(st, zs)

    # regions fitted on their own: the user's (planes / boxes), then the detected bulb
    split = split_hull(points, planes={k: [(h.normal, h.offset_mm) for h in v]
                                       for k, v in sp.planes.items()},
                       boxes={k: (b.lo_mm, b.hi_mm) for k, b in sp.boxes.items()},
                       T_world_hull=T if sp.regions_in_hull_frame else None)
    regions = {n: split.labels == k for k, n in enumerate(split.names[:-1])}
    if bulb is not None and "bulb" not in regions:
        # the bulb's x values are bow-signed (``recon_core.segmentation.Bulb``)
        regions["bulb"] = (P[:, 0] * bulb.bow_sign > bulb.neck_x_mm) & (P[:, 2] < bulb.neck_z_mm)
    in_region = np.zeros(P.shape[0], dtype=bool)
    for m in regions.values():
        in_region |= m
    patches: list[Patch] = []
    report_progress(progress, 0.3, "hull: skinning the sides")
    xs_skin = _positions(None, None, SKIN_STATIONS, lo[0], hi[0])
    if bulb is not None:  # the sides stop at the bulb's neck
        xs_skin = xs_skin[xs_skin * bulb.bow_sign < bulb.neck_x_mm]
    covered = np.zeros(P.shape[0], dtype=bool)
    for side, name in ((1, "port_side"), (-1, "starboard_side")):
        got = _skin_side(mesh_h, xs_skin, side, fit_params, warnings)
        on_side = side * P[:, 1] > 0
        if got is None:
            continue
        f, (x0, x1) = got
        region = on_side & (P[:, 0] >= x0) & (P[:, 0] <= x1) & ~in_region
        covered |= region
        patches.append(Patch(name, transform_surface(f.arrays, T), "skinned", f.rms_mm, f.max_mm,
                             int(f.u.size), f.converged, np.flatnonzero(region)))
        # the ends beyond the skinned stations, per side, on their own planes
        for end, sel in (("aft", P[:, 0] < x0), ("fore", P[:, 0] > x1)):
            m = on_side & sel & ~in_region
            if m.sum() < 500:
                continue
            g = lsq_fit(points[m], fit_params, fit_plane(points[m]))
            patches.append(Patch(f"{name}_{end}", g.arrays, "lsq", g.rms_mm, g.max_mm,
                                 int(m.sum()), g.converged, np.flatnonzero(m)))
    report_progress(progress, 0.8, "hull: regions")
    for name, m in regions.items():
        if m.sum() < 500:
            warnings.append(f"region {name!r}: {int(m.sum())} points, not fitted")
            continue
        if name == "bulb":  # a tube along the length: r(angle, x) on a base cylinder
            c = points[m].mean(axis=0)
            q = transform_points(Tinv, points[m]) - transform_points(Tinv, c[None])[0]
            base = CylinderBase(axis_point=c, axis_dir=T[:3, 0],
                                radius=float(np.median(np.hypot(q[:, 1], q[:, 2]))),
                                ref_dir=-T[:3, 2])
        else:
            base = fit_plane(points[m])
        g = lsq_fit(points[m], fit_params, base)
        patches.append(Patch(name, g.arrays, "lsq", g.rms_mm, g.max_mm, int(m.sum()),
                             g.converged, np.flatnonzero(m)))
    if not patches:
        raise FittingError("hull: no patch could be fitted")
    summary = {
        "length_mm": frame.length_mm, "beam_mm": frame.beam_mm, "depth_mm": frame.depth_mm,
        "bulb": None if bulb is None else {
            "bow_sign": bulb.bow_sign, "x_range_mm": np.asarray(bulb.x_range_mm).tolist(),
            "z_range_mm": np.asarray(bulb.z_range_mm).tolist(),
            "half_breadth_mm": bulb.half_breadth_mm, "prominence_mm": bulb.prominence_mm},
        "regions": {name: int(m.sum()) for name, m in regions.items()},
        "stations_x_mm": xs.tolist(), "waterlines_z_mm": zs.tolist(),
        "points_not_covered": int((~covered & ~in_region).sum()),
    }
    report_progress(progress, 1.0, "hull modelled")
    return ModelResult("hull", tuple(patches), summary, {"stations": st, "waterlines": wl}, T,
                       {"offsets": table}, tuple(warnings))
