"""A hull: its frame, stations / waterlines / offsets, and its surface as named patches.

The traditional route (DESIGN §1, point → line → surface), in the hull frame (x along
the length, y to port, z up; :func:`recon_core.segmentation.detect_hull_axes`):

1. outputs for the shipyard: stations x = const, waterlines z = const and the offsets
   table, cut from the mesh;
2. regions fitted on their own: the user's (planes / boxes, each on its PCA plane) and
   the bulbous bow (:func:`recon_core.segmentation.detect_bulb`; a tube along the
   length, on a base cylinder);
3. the deck lid: the large connected pieces of up-facing points above mid-depth, each
   the graph z(x, y) (:mod:`.charts`); a separate patch, because the side's section
   turns through a sharp corner onto it that a skinned surface would round;
4. the sides, keel to deck edge, skinned through the stations that are simple and
   refined on the scan points (:mod:`.sides`, :mod:`.sections`);
5. everything else (the ends beyond the skinned stations: stem, forefoot, transom and
   counter, skeg, rudder, sonar dome) as least-squares charts over the planes of the
   hull frame (:mod:`.charts`).

Every patch keeps the indices of the points it stands for (``Patch.point_index``).
"""

from __future__ import annotations

import numpy as np

from ...errors import FittingError
from ...fitting import CylinderBase, fit_plane
from ...params.fitting import FitParams
from ...params.sections import SectionParams, SegmentationParams
from ...sections import offsets_table, stations, waterlines
from ...segmentation import detect_bulb, detect_hull_axes, split_hull
from ...segmentation.blades import voxel_components
from ...types import Mesh, ProgressFn, invert_rigid, report_progress, transform_points
from ..common import lsq_fit, transform_surface
from ..result import ModelResult, Patch
from .charts import FIT_ERRORS, fit_charts, fit_graph
from .sections import DECK_NZ, SECTION_POINTS, consistent_stations, station_run
from .sides import refine_on_points, side_runs, skin_side

__all__ = ["SECTION_POINTS", "consistent_stations", "model_hull", "station_run"]

SKIN_STATIONS = 61
END_MARGIN = 0.01  # of the length, kept off the hull's ends for the cuts
MAX_FIT_POINTS = 60_000  # scan points per least-squares patch (a seeded sample)
MIN_CHART_SHARE = 0.002  # of the cloud: smaller pieces get no chart of their own
DECK_SHARE = 0.01  # of the cloud: an up-facing piece this large above mid-depth is deck
CHART_NAMES = ("port", "starboard", "bottom", "top", "front", "back")


def _positions(values, spacing, count, lo: float, hi: float) -> np.ndarray:
    if values:
        return np.asarray(values, dtype=np.float64)
    m = END_MARGIN * (hi - lo)
    if spacing:
        return np.arange(np.ceil((lo + m) / spacing), np.floor((hi - m) / spacing) + 1) * spacing
    return np.linspace(lo + m, hi - m, count)


def _mesh_scale(mesh: Mesh) -> float:
    """Median edge length of the mesh (mm): the scale of its smoothing."""
    V, F = mesh.vertices, np.asarray(mesh.triangles)
    e = np.linalg.norm(V[F[:, 1]] - V[F[:, 0]], axis=1)
    return float(np.median(e))


def _normals_h(points_h: np.ndarray, normals, mesh_h: Mesh, R: np.ndarray) -> np.ndarray:
    """Unit outward normals in the hull frame: the given ones rotated, or PCA normals
    turned to agree with the nearest mesh vertex's (area-weighted) normal."""
    if normals is not None:
        n = np.asarray(normals, dtype=np.float64) @ R
        return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    from scipy.spatial import cKDTree

    from ...filtering import estimate_normals

    n = estimate_normals(points_h)
    V, F = mesh_h.vertices, np.asarray(mesh_h.triangles)
    fn = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    vn = np.zeros_like(V)
    for k in range(3):
        np.add.at(vn, F[:, k], fn)
    near = cKDTree(V).query(points_h)[1]
    flip = np.einsum("ij,ij->i", n, vn[near]) < 0
    n[flip] *= -1.0
    return n


def _bow_sign(bulb, sp: SegmentationParams, P: np.ndarray, length: float) -> int:
    """+1 / -1: the bow's end of the hull frame's x (the bulb's, the job's, or the end
    whose last 3 % of the length is the narrower: a stem against a transom)."""
    if sp.bow_sign is not None:
        return int(sp.bow_sign)
    if bulb is not None:
        return int(bulb.bow_sign)
    lo, hi = P[:, 0].min(), P[:, 0].max()
    w_hi = np.abs(P[P[:, 0] > hi - 0.03 * length, 1]).mean()
    w_lo = np.abs(P[P[:, 0] < lo + 0.03 * length, 1]).mean()
    return 1 if w_hi <= w_lo else -1


def _deck(P: np.ndarray, N: np.ndarray, voxel: float, zc: float) -> np.ndarray:
    """(N,) bool: the deck lid's points (module doc, step 3)."""
    up = np.flatnonzero(N[:, 2] > DECK_NZ)
    mask = np.zeros(P.shape[0], dtype=bool)
    if up.size < DECK_SHARE * P.shape[0]:
        return mask
    comp = voxel_components(P[up], voxel)
    for cid, count in zip(*np.unique(comp, return_counts=True), strict=True):
        m = up[comp == cid]
        if count >= DECK_SHARE * P.shape[0] and np.median(P[m, 2]) > zc:
            mask[m] = True
    return mask


def model_hull(points: np.ndarray, normals: np.ndarray | None, mesh: Mesh,
               seg_params: SegmentationParams, sec_params: SectionParams, fit_params: FitParams,
               progress: ProgressFn | None = None) -> ModelResult:
    """Named patches (deck, sides, bulb, end charts) of a registered hull cloud (N, 3)
    with normals (N, 3) or None, and its mesh (module doc)."""
    from ...filtering import estimate_spacing
    from ...filtering.report import check_normals, check_points

    points = check_points(points, min_points=100)
    if normals is not None:
        normals = check_normals(normals, points.shape[0])
    sp = seg_params
    report_progress(progress, 0.0, "hull: frame")
    frame = detect_hull_axes(mesh, up_hint=sp.up_hint)
    T = frame.T_world_hull
    Tinv = invert_rigid(T)
    mesh_h = Mesh(transform_points(Tinv, mesh.vertices), mesh.triangles)
    P = transform_points(Tinv, points)
    N = _normals_h(P, normals, mesh_h, T[:3, :3])
    lo, hi = mesh_h.vertices.min(axis=0), mesh_h.vertices.max(axis=0)
    zc = 0.5 * float(lo[2] + hi[2])
    scale = _mesh_scale(mesh_h)
    spacing = estimate_spacing(points)
    rng = np.random.default_rng(0)
    warnings: list[str] = []

    bulb = None
    if sp.detect_bulb:
        try:
            bulb = detect_bulb(mesh, frame, bow_sign=sp.bow_sign, waterline_z_mm=sp.waterline_z_mm,
                               min_prominence=sp.bulb_min_prominence)
        except FIT_ERRORS as e:
            warnings.append(f"bulb: not detected ({type(e).__name__}: {e})")
    bow = _bow_sign(bulb, sp, P, frame.length_mm)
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
    taken = np.zeros(P.shape[0], dtype=bool)
    for m in regions.values():
        taken |= m
    patches: list[Patch] = []

    report_progress(progress, 0.2, "hull: deck")
    voxel = max(3.0 * spacing, float(np.ptp(P, axis=0).max()) / 2048)
    deck = _deck(P, N, voxel, zc) & ~taken
    if deck.any():
        try:
            f = fit_graph(P[deck], 3, fit_params, MAX_FIT_POINTS, rng)
        except FIT_ERRORS as e:
            warnings.append(f"deck: {e}; left to the charts")
        else:
            patches.append(Patch("deck", transform_surface(f.arrays, T), "lsq", f.rms_mm, f.max_mm,
                                 int(f.u.size), f.converged, np.flatnonzero(deck)))
            taken |= deck

    report_progress(progress, 0.3, "hull: skinning the sides")
    xs_skin = _positions(None, None, SKIN_STATIONS, lo[0], hi[0])
    if bulb is not None:  # the sides stop at the bulb's neck
        xs_skin = xs_skin[xs_skin * bulb.bow_sign < bulb.neck_x_mm]
    side_taken = np.zeros(P.shape[0], dtype=bool)
    skinned: dict[str, list[float]] = {}
    for side, name in ((1, "port_side"), (-1, "starboard_side")):
        try:
            runs, block = side_runs(mesh_h, xs_skin, side, scale, keel_tol_mm=0.02 * frame.beam_mm)
        except FIT_ERRORS as e:
            warnings.append(f"{name}: no station runs ({type(e).__name__}: {e}); fitted as charts")
            continue
        if block.size < 4:
            warnings.append(f"{name}: only {block.size} usable stations, not skinned")
            continue
        x0, x1 = float(xs_skin[block[0]]), float(xs_skin[block[-1]])
        cand = np.flatnonzero((side * P[:, 1] >= 0) & (P[:, 0] >= x0) & (P[:, 0] <= x1) & ~taken)
        try:
            base = skin_side([runs[i] for i in block], fit_params)
            f, near = refine_on_points(base.arrays, P[cand], fit_params, MAX_FIT_POINTS, rng, scale)
        except FIT_ERRORS as e:  # that side's points are left to the charts
            warnings.append(f"{name}: not skinned ({type(e).__name__}: {e}); fitted as charts")
            continue
        mine = cand[near]
        side_taken[mine] = True
        skinned[name] = [x0, x1]
        patches.append(Patch(name, transform_surface(f.arrays, T), "skinned", f.rms_mm, f.max_mm,
                             int(f.u.size), f.converged, mine))
    taken |= side_taken

    report_progress(progress, 0.6, "hull: regions")
    for name, m in regions.items():
        if m.sum() < 500:
            warnings.append(f"region {name!r}: {int(m.sum())} points, not fitted")
            continue
        try:
            if name == "bulb":  # a tube along the length: r(angle, x) on a base cylinder
                q = P[m]
                c = q.mean(axis=0)
                base = CylinderBase(axis_point=c, axis_dir=np.array([1.0, 0.0, 0.0]),
                                    radius=float(np.median(np.hypot(q[:, 1] - c[1], q[:, 2] - c[2]))),
                                    ref_dir=np.array([0.0, 0.0, -1.0]))
                g = lsq_fit(q, fit_params, base)
                arrays = transform_surface(g.arrays, T)
            else:
                g = lsq_fit(points[m], fit_params, fit_plane(points[m]))
                arrays = g.arrays
        except FIT_ERRORS as e:  # its points are left to the charts
            warnings.append(f"region {name!r}: {type(e).__name__}: {e}; fitted as charts")
            taken &= ~m
            continue
        patches.append(Patch(name, arrays, "lsq", g.rms_mm, g.max_mm, int(m.sum()),
                             g.converged, np.flatnonzero(m)))

    report_progress(progress, 0.7, "hull: ends")
    xm = 0.5 * float(lo[0] + hi[0])
    patches += fit_charts(
        P, N, ~taken, T, fit_params, spacing_mm=spacing,
        min_points=max(200, int(MIN_CHART_SHARE * P.shape[0])), max_points=MAX_FIT_POINTS,
        names=CHART_NAMES[:4] + ((CHART_NAMES[4], CHART_NAMES[5]) if bow > 0 else
                                 (CHART_NAMES[5], CHART_NAMES[4])),
        end_of=lambda x: "fore" if (x - xm) * bow > 0 else "aft", warnings=warnings)
    if not patches:
        raise FittingError("hull: no patch could be fitted")
    covered = np.zeros(P.shape[0], dtype=bool)
    for p in patches:
        covered[p.point_index] = True
    summary = {
        "length_mm": frame.length_mm, "beam_mm": frame.beam_mm, "depth_mm": frame.depth_mm,
        "bulb": None if bulb is None else {
            "bow_sign": bulb.bow_sign, "x_range_mm": np.asarray(bulb.x_range_mm).tolist(),
            "z_range_mm": np.asarray(bulb.z_range_mm).tolist(),
            "half_breadth_mm": bulb.half_breadth_mm, "prominence_mm": bulb.prominence_mm},
        "bow_sign": bow,
        "regions": {name: int(m.sum()) for name, m in regions.items()},
        "stations_x_mm": xs.tolist(), "waterlines_z_mm": zs.tolist(),
        "skinned_x_mm": skinned,
        "points_not_covered": int((~covered).sum()),
    }
    report_progress(progress, 1.0, "hull modelled")
    return ModelResult("hull", tuple(patches), summary, {"stations": st, "waterlines": wl}, T,
                       {"offsets": table}, tuple(warnings))
