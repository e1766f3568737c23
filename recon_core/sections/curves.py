"""Blade sections as closed, gap-free, LE-first loops, and their B-spline curves (the
skinning route of DESIGN §1: sections → curves → a surface through them).

A mesh section may come in pieces (holes at the thin edges), and its points fall
wherever the mesh edges do. :func:`section_loop` resamples it from the two sides
found by :func:`.blade.side_curves` in the section's own nose–tail frame: K points on a
cosine grid along the back from the TE to the LE, then along the face back to the TE, so
every section of every radius has the same layout (point 0 and the last at the TE,
point K − 1 at the LE), which is what compatible curves for skinning want.
:func:`fit_blade_section_curves` fits them with
:func:`recon_core.fitting.fit_curves_common` as *open* curves with fixed ends, one knot
vector for all radii of a blade: the seam sits at the TE, where a sharp edge is a
corner that a periodic (C²) curve could only round off (0.17 mm on the VP1304 at
r/R = 0.9), and the curve closes by interpolating the same TE point at both ends.
"""

from __future__ import annotations

import numpy as np

from ..errors import FittingError, ParameterError
from .blade import BladeSectionParams, _chord_frame, _fill, _segments, blade_parameters, side_curves
from .cylindrical import wrap


def section_loop(pieces_ux: list[np.ndarray], params: BladeSectionParams,
                 n_side: int = 60) -> np.ndarray:
    """(2 n_side − 1, 2) closed loop in the expanded plane, the TE first and last: back
    TE → LE (n_side points), face LE → TE (module doc)."""
    if int(n_side) < 4:
        raise ParameterError(f"n_side must be >= 4, got {n_side}")
    segs = _segments([np.asarray(p, dtype=np.float64).reshape(-1, 2) for p in pieces_ux])
    le, te = params.le_ux, params.te_ux
    e_t, e_n = _chord_frame(le, te)
    c = float(np.linalg.norm(le - te))
    k = np.arange(n_side)
    xi = 0.5 * (1.0 - np.cos(np.pi * k / (n_side - 1)))  # 0 at the LE, 1 at the TE
    s = c * (1.0 - xi)  # along e_t from the TE
    inner = s.copy()
    inner[0], inner[-1] = c * (1 - 1e-4), c * 1e-4  # the ends themselves lie on the line
    up, dn = side_curves(segs, te, e_t, e_n, inner[::-1])  # increasing s for the fill
    up, dn = _fill(inner[::-1], up)[::-1], _fill(inner[::-1], dn)[::-1]
    up[0] = dn[0] = 0.0  # the LE and TE points are on the nose–tail line
    up[-1] = dn[-1] = 0.0
    back = te + s[:, None] * e_t + up[:, None] * e_n
    face = te + s[:, None] * e_t + dn[:, None] * e_n
    return np.concatenate([back[::-1], face[1:]])


def section_loop_3d(pieces_ux: list[np.ndarray], params: BladeSectionParams,
                    T_world_prop: np.ndarray, theta_ref_rad: float = 0.0,
                    n_side: int = 60) -> np.ndarray:
    """The loop of :func:`section_loop` wrapped back onto its cylinder, world frame."""
    return wrap(section_loop(pieces_ux, params, n_side), T_world_prop, params.r_mm,
                theta_ref_rad)


def fit_blade_section_curves(loops: list[np.ndarray], tol_mm: float = 0.05, degree: int = 3,
                             max_ctrl: int = 60):
    """B-spline curves through the loops (TE first and last) of one blade, open with
    fixed ends on one knot vector (module doc); a list of
    :class:`recon_core.fitting.CurveFit`."""
    from ..fitting import fit_curves_common

    if not loops:
        raise FittingError("no section loops to fit")
    return fit_curves_common([np.asarray(p, dtype=np.float64) for p in loops], degree=degree,
                             tol_mm=tol_mm, max_ctrl=max_ctrl, closed=False, fixed_ends=True)


def blade_loops(mesh, T_world_prop: np.ndarray, blade_count: int, tip_radius_mm: float,
                r_over_R, n_side: int = 80, le_upstream: bool | None = None,
                ) -> tuple[np.ndarray, list[list[BladeSectionParams | None]]]:
    """Resampled section loops of every blade for the skinning route.

    Returns ``loops`` (Z, M, 2 n_side − 1, 3) world points (NaN where a section could not
    be analysed) and the per-radius, per-blade parameters used to lay them out.
    ``le_upstream``: the frame's x is known to point downstream (True, as
    :func:`.propeller.blade_table` leaves it) or upstream: every LE is then taken at that
    end (:func:`.blade.blade_parameters`), not by its roundness.
    """
    from .cylindrical import cylindrical_sections, unroll
    from .propeller import blade_offsets, split_by_blade

    T = np.asarray(T_world_prop, dtype=np.float64)
    z, R = int(blade_count), float(tip_radius_mm)
    x = np.asarray(r_over_R, dtype=np.float64).reshape(-1)
    secs = cylindrical_sections(mesh, x * R, T[:3, 3], T[:3, 0])
    psi = blade_offsets(secs, T, z, 0.65 * R)
    loops = np.full((z, x.size, 2 * int(n_side) - 1, 3), np.nan)
    params: list[list[BladeSectionParams | None]] = []
    for i, (s, ps) in enumerate(zip(secs, psi, strict=True)):  # per radius
        row: list[BladeSectionParams | None] = []
        for k, pieces in enumerate(split_by_blade(s, T, z, float(ps))):  # per blade
            th = 2 * np.pi * k / z
            if not pieces:
                row.append(None)
                continue
            ux = [unroll(p, T, s.value_mm, th) for p in pieces]
            try:
                bp = blade_parameters(ux, s.value_mm, R, le_upstream=le_upstream)
                loops[k, i] = section_loop_3d(ux, bp, T, th, n_side)
            except FittingError:  # a section too broken to analyse: left NaN
                row.append(None)
                continue
            row.append(bp)
        params.append(row)
    return loops, params
