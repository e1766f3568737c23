"""A propeller: hub and blades from the registered cloud and its mesh.

The paper's route (DESIGN §1): the mesh gives the feature and section curves; each
blade is skinned through its cylindrical sections r = const (section → B-spline curve
→ surface, NURBS Book §10.3), the hub is fitted directly by least squares on a base
cylinder about the shaft axis. The blade parameters (chord, pitch from the nose–tail
line, rake, skew, thickness) come from the same sections (``recon_core.sections``).
"""

from __future__ import annotations

import numpy as np

from ..errors import FittingError
from ..fitting import CylinderBase, centripetal_params, skin_sections
from ..fitting.refit import refit_surface
from ..params.fitting import FitParams
from ..params.sections import SectionParams, SegmentationParams
from ..sections import blade_loops, blade_table
from ..segmentation import segment_propeller
from ..types import Mesh, ProgressFn, invert_rigid, report_progress, transform_points
from .common import lsq_fit
from .result import ModelResult, Patch

#: sections skinned per blade, from just above the hub to ``SKIN_TIP`` of R
SKIN_SECTIONS = 16
SKIN_TIP = 0.97
#: the hub's smoothing, on its departure from the base cylinder (the fitting module's
#: prior): stiff, since that departure is small and smooth on any hub; at the job's
#: 1e-3 the few points of a sparsely seen sector passed their noise on and the unseen
#: far side of the sparse demo hub stood up to 1 mm off, at 0.1 0.1 mm (data RMS 0.142
#: against 0.144 mm)
HUB_SMOOTHING = 0.1


def _hub_patch(points: np.ndarray, seg, fit: FitParams) -> Patch | None:
    """Least-squares hub surface: r(θ, x) over the cylindrical part of the hub.

    The base cylinder is also the fit's prior (:func:`recon_core.fitting.fit_surface`,
    ``base_prior``): a sector no station saw (the far side of a hub behind its blades)
    follows the cylinder, not the thin plate's chord across it."""
    T = seg.T_world_prop
    idx = np.asarray(seg.hub_indices)
    if idx.size < 200:
        return None
    local = transform_points(invert_rigid(T), points[idx])
    r = np.hypot(local[:, 1], local[:, 2])
    lo, hi = (float(v) for v in seg.hub_x_range_mm)
    span = hi - lo
    # the cylindrical part: near the hub radius, away from the rounded ends
    keep = (np.abs(r - seg.hub_radius_mm) < 0.15 * seg.hub_radius_mm) & \
        (local[:, 0] > lo + 0.08 * span) & (local[:, 0] < hi - 0.08 * span)
    if keep.sum() < 200:
        return None
    base = CylinderBase(axis_point=T[:3, 3], axis_dir=T[:3, 0], radius=seg.hub_radius_mm,
                        ref_dir=T[:3, 1])
    f = lsq_fit(points[idx[keep]], fit, base, periodic_u=True,
                n_ctrl_u=max(fit.surface.n_ctrl_u_init, 12), base_prior=True,
                smoothing=max(fit.surface.smoothing, HUB_SMOOTHING))
    return Patch("hub", f.arrays, "lsq", f.rms_mm, f.max_mm, int(keep.sum()), f.converged,
                 idx[keep])


def _loop_area(loop: np.ndarray) -> np.ndarray:
    """Vector area of a closed polyline (Σ p_i × p_{i+1} / 2): its turning sense."""
    c = loop.mean(axis=0)
    return 0.5 * np.cross(loop - c, np.roll(loop, -1, axis=0) - c).sum(axis=0)


def orient_blade_loops(loops: np.ndarray, T_world_prop: np.ndarray) -> np.ndarray:
    """Loops (M, K, 3) of one blade made alike: the trailing edge first and last, all
    turning the same way.

    Each section's nose and tail are found on its own (by roundness, in
    ``recon_core.sections``); on a noisy mesh a few sections get them swapped, which
    starts their loop at the leading edge. The majority decides which end is the
    leading edge (the one ahead in the direction of rotation, measured as the angle
    about the shaft) and which way the loops turn; the others are rolled by half a
    loop and, if need be, reversed; a loop turning about another axis altogether is
    dropped (NaN). NaN loops are passed through.
    """
    out = loops.copy()
    ok = ~np.isnan(loops).any(axis=(1, 2))
    if ok.sum() == 0:
        return out
    Tinv = invert_rigid(T_world_prop)
    K = loops.shape[1]
    mid = (K - 1) // 2  # the nose's index in the sections' layout

    def lead(loop: np.ndarray) -> float:  # + when point `mid` is ahead of point 0
        q = transform_points(Tinv, loop[[0, mid]])
        a = np.arctan2(q[:, 2], q[:, 1])
        return float(np.sign(np.angle(np.exp(1j * (a[1] - a[0])))))

    leads = np.array([lead(loops[i]) if ok[i] else 0.0 for i in range(len(loops))])
    want_lead = 1.0 if leads.sum() >= 0 else -1.0
    for i in np.flatnonzero(ok & (leads != want_lead)):
        closed = loops[i, :-1]
        out[i] = np.concatenate([np.roll(closed, -mid, axis=0), closed[mid:mid + 1]])
    # turning sense: as the loop of largest area; a loop at a wide angle to it (a
    # section folded by a mesh defect) is unusable
    areas = np.array([_loop_area(out[i]) if ok[i] else np.zeros(3) for i in range(len(out))])
    ref = areas[int(np.argmax(np.linalg.norm(areas, axis=1)))]
    for i in np.flatnonzero(ok):
        cos = float(areas[i] @ ref) / (np.linalg.norm(areas[i]) * np.linalg.norm(ref) + 1e-300)
        if abs(cos) < 0.5:
            out[i] = np.nan
        elif cos < 0:
            out[i] = out[i, ::-1]
    return out


def _rotate_about_axis(loop: np.ndarray, T_world_prop: np.ndarray, angle: float) -> np.ndarray:
    """World points (K, 3) turned by ``angle`` about the frame's x axis (the shaft)."""
    c, s = np.cos(angle), np.sin(angle)
    Rx = np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])
    return transform_points(T_world_prop @ Rx @ invert_rigid(T_world_prop), loop)


def fill_from_other_blades(loops: np.ndarray, T_world_prop: np.ndarray,
                           min_own: int = 4) -> tuple[np.ndarray, list[list[int]]]:
    """Loops (Z, M, K, 3), each blade's oriented (:func:`orient_blade_loops`), with a
    blade's unusable sections (NaN) taken from the blade with the most usable sections
    that has one at that radius, turned by 2π (k − j) / Z about the shaft.

    At a sparse scan's blade root the mesh often holds one side of a blade only (the
    face seen at grazing incidence, its few points trimmed off by density) or nothing:
    the section cannot be analysed, the skin then starts higher up and the root's
    points are left to the hub (on the sparse demo propeller 1.8 k points, 6 mm off
    the hub). The blades of a propeller share one design, so the other blades'
    section at that radius is the best model there is. Only blades with at least
    ``min_own`` usable sections of their own are filled. Returns the loops and, per
    blade, the section indices taken from another blade.
    """
    out = loops.copy()
    z = loops.shape[0]
    ok = ~np.isnan(loops).any(axis=(2, 3))  # (Z, M)
    donors = np.argsort(-ok.sum(axis=1), kind="stable")
    taken: list[list[int]] = [[] for _ in range(z)]
    for k in range(z):
        if ok[k].sum() < min_own:
            continue
        for i in np.flatnonzero(~ok[k]):
            j = next((int(d) for d in donors if d != k and ok[d, i]), None)
            if j is None:
                continue
            out[k, i] = _rotate_about_axis(loops[j, i], T_world_prop, 2 * np.pi * (k - j) / z)
            taken[k].append(int(i))
        if taken[k]:  # the donated loops made alike with the blade's own
            out[k] = orient_blade_loops(out[k], T_world_prop)
    return out, taken


def _segmented_blade(seg, T_world_prop: np.ndarray, k: int) -> int:
    """The segmentation's number of blade k of the frame ``T_world_prop``: the blade
    table turns a frame whose x points upstream 180° about y, which takes θ to −θ."""
    flipped = float(T_world_prop[:3, 0] @ seg.T_world_prop[:3, 0]) < 0.0
    return (-k) % seg.blade_count if flipped else k


def _blade_patches(mesh: Mesh, points: np.ndarray, seg, T: np.ndarray, sec: SectionParams,
                   fit: FitParams, warnings: list[str]) -> list[Patch]:
    """Each blade skinned through its section loops (TE first and last); sections a
    blade lacks are taken from the others (:func:`fill_from_other_blades`)."""
    R, z = seg.tip_radius_mm, seg.blade_count
    x0 = min((seg.hub_radius_mm + max(1.0, 0.015 * R)) / R, 0.5)
    radii = np.linspace(x0, SKIN_TIP, SKIN_SECTIONS)
    # T is the blade table's frame, x downstream: every LE is its section's upstream end
    loops, _ = blade_loops(mesh, T, z, R, radii, sec.loop_points_per_side, le_upstream=True)
    loops = np.stack([orient_blade_loops(loops[k], T) for k in range(z)])
    loops, taken = fill_from_other_blades(loops, T)
    c = fit.curve
    out = []
    for k in range(z):  # per blade
        blade = loops[k]
        ok = ~np.isnan(blade).any(axis=(1, 2))
        secs = [blade[i] for i in np.flatnonzero(ok)]
        if len(secs) < 4:
            warnings.append(f"blade {k}: only {len(secs)} usable sections, not skinned")
            continue
        # the loops share one layout (cosine chordwise grid, TE-LE-TE): one parameter
        # vector, the mean of their centripetal parameters, fits them all alike
        u_common = np.mean([centripetal_params(q) for q in secs], axis=0)
        if taken[k]:
            warnings.append(f"blade {k}: {len(taken[k])} of {ok.size} sections unusable, "
                            f"taken from the other blades (r/R "
                            f"{', '.join(f'{radii[i]:.2f}' for i in taken[k])})")
        if ok.sum() < ok.size:
            warnings.append(f"blade {k}: {ok.size - ok.sum()} of {ok.size} sections unusable")
        try:
            # at most a control point per 3 loop points: more leaves spans without data
            f = skin_sections(secs, degree_u=c.degree, degree_v=fit.skin.degree_v,
                              tol_mm=max(sec.curve_tol_mm, c.tol_mm),
                              max_ctrl_u=min(c.max_ctrl, len(secs[0]) // 3), fixed_ends=True,
                              tol_measure=c.tol_measure, param_correction=c.param_correction,
                              newton_steps=c.newton_steps, params=[u_common] * len(secs),
                              projection_steps=fit.skin.projection_steps)
        except FittingError as e:
            warnings.append(f"blade {k}: skinning failed: {e}")
            continue
        idx = np.asarray(seg.blade_indices[_segmented_blade(seg, T, k)])
        try:  # the skin moved onto the blade's own points (it is the mesh's, not theirs)
            g = refit_surface(f.arrays, points[idx], smoothing=fit.surface.smoothing,
                              seam_u=True)
        except FittingError as e:
            warnings.append(f"blade {k}: the skin could not be refitted to its points: {e}")
            out.append(Patch(f"blade_{k}", f.arrays, "skinned", f.rms_mm, f.max_mm,
                             int(sum(len(s) for s in secs)), f.converged, idx))
            continue
        out.append(Patch(f"blade_{k}", g.arrays, "skinned+refit", g.rms_mm, g.max_mm,
                         int(g.u.size), f.converged, idx))
    return out


def model_propeller(points: np.ndarray, normals: np.ndarray | None, mesh: Mesh,
                    seg_params: SegmentationParams, sec_params: SectionParams,
                    fit_params: FitParams, progress: ProgressFn | None = None) -> ModelResult:
    """Hub + Z blades of a registered propeller cloud (N, 3) mm and its mesh."""
    report_progress(progress, 0.0, "propeller: segmentation")
    sp = seg_params
    seg = segment_propeller(points, normals, sp.blade_count, axis_hint=sp.axis_hint,
                            blade0_hint=sp.blade0_hint, voxel_mm=sp.voxel_mm,
                            margin_mm=sp.margin_mm)
    report_progress(progress, 0.2, "propeller: blade sections")
    table = blade_table(mesh, seg.T_world_prop, seg.blade_count, seg.tip_radius_mm,
                        sec_params.r_over_R, radial_offsets=sec_params.radial_offsets,
                        fit_degree=sec_params.radial_fit_degree)
    T = table.T_world_prop
    warnings: list[str] = []
    report_progress(progress, 0.4, "propeller: skinning the blades")
    patches = _blade_patches(mesh, points, seg, T, sec_params, fit_params, warnings)
    report_progress(progress, 0.8, "propeller: hub")
    hub = _hub_patch(points, seg, fit_params)
    if hub is None:
        warnings.append("hub: too few points on its cylindrical part; not fitted")
    else:
        patches.insert(0, hub)
    if not patches:
        raise FittingError("propeller: no patch could be fitted")
    summary = {
        "blade_count": seg.blade_count,
        "diameter_mm": seg.diameter_mm,
        "hub_diameter_mm": 2.0 * seg.hub_radius_mm,
        "right_handed": bool(table.right_handed),
        "axis_point_mm": T[:3, 3].tolist(),
        "axis_dir": T[:3, 0].tolist(),
        "hub_residual_mm": seg.hub_residual_mm,
        "blade_parameters": table.rows(),
    }
    report_progress(progress, 1.0, "propeller modelled")
    return ModelResult("propeller", tuple(patches), summary, {}, T, {"blade_table": table},
                       tuple(warnings))
