"""Blade-section parameters from an expanded cylindrical section (shipyard definitions).

Conventions (those of :mod:`recon_core.synthetic.blade` and the PFF): the propeller frame
has x along the shaft pointing downstream, θ from +y towards +z; the section at radius r
is unrolled to ``(u, x) = (r θ, x)`` (:func:`.cylindrical.unroll`), an isometry, so
lengths and angles are those of the expanded section.

* **Nose and tail**: the leading edge (LE) is the section's extreme point along the
  nose–tail direction (offsets are measured normal to that line, so the station s = 0
  is the extreme one); the trailing edge (TE) is the point of the camber line at the
  other extreme. Which end is the LE: the rounder one, i.e. the thicker over 2-8 % of
  the chord from the end (a round nose against a thin tail); ``le_upstream`` records
  whether it lies upstream (smaller x), which is how the frame's x sign is checked.
  Start: the two points farthest apart (on the convex hull); then three rounds of
  (chord frame → both sides as functions of s → new LE, TE).
* **Both sides** on a cosine-spaced chord grid: every polyline segment crossing the line
  ``s = s_j`` gives a y; the largest is the back (suction side), the smallest the face.
  The section may come in pieces (a Poisson mesh trimmed by density has holes at the
  thin edges): the sides are built from all pieces together, gaps interpolated.
* **Smoothed-mesh edges** (``edge_fit=True``, the default): on a mesh of noisy scans the
  thin trailing edge is rounded, thickened and often holed (a Poisson surface cannot
  bring the two sides of a sub-millimetre edge together), so its end point moves off
  the camber line by a few tenths of a millimetre, which tilts the nose–tail line by
  about 1 % of pitch. The TE keeps the data's chordwise extreme but takes its offset
  from a straight-line fit of the camber line over s/c ∈ [0.8, 0.95], extrapolated to
  the tail (the a = 0.8 and VP1304 mean lines are close to straight there: on the exact
  VP1304 mesh the fit moves the TE by 0.1 mm). The nose is round and well resolved and
  keeps its extreme point: camber-line fits near the LE (quadratic in √(s/c), an
  ``s ln s`` term) were tried and were worse on both exact and Poisson meshes.
  Per-blade scatter on Poisson meshes stays at ±1-2 % of pitch; the propeller table
  (:mod:`.propeller`) takes the median over the blades and a local fit over radii.
* **chord** = |LE − TE|; **pitch angle** φ = the angle of the nose–tail line to the
  u axis, ``P = 2 π r tan φ``; **handedness** = the sign of ``Δx/Δu`` along the line
  (positive: right-handed, in a right-handed frame, whatever way x points).
* **skew** = the angle of the mid-chord point, positive against the rotation:
  ``skew = h θ_mid`` (h = +1 right-handed), as blade.py places the reference point at
  ``θ = h · skew``; **rake** = the mid-chord point's x (downstream positive). For a
  design whose reference line is not at mid-chord (the PFF's DistLeaEdge) the
  expected values follow from :func:`design_mid_chord`.
* **max thickness**: the largest back − face distance normal to the nose–tail line;
  **max camber**: the largest camber-line offset towards the back (positive for the
  usual camber towards the suction side, which faces upstream); **mean camber**: its
  mean over s/c ∈ [0.2, 0.8], offsets measured towards −x whichever end is the LE, so
  its sign says which way x points without the nose–tail decision (see
  :mod:`.propeller`, step 5).
* ``le_upstream=True`` (or False) takes the LE at the upstream (downstream) end instead
  of by roundness, once the frame's direction is known.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from ..errors import FittingError, ParameterError


@dataclass(frozen=True)
class BladeSectionParams:
    """Parameters of one blade section (lengths mm, angles degrees; module doc).

    ``le_ux``, ``te_ux``, ``mid_ux``: (2,) points in the expanded (u, x) plane.
    """

    r_mm: float
    r_over_R: float
    chord_mm: float
    pitch_mm: float
    pitch_angle_deg: float
    rake_mm: float
    skew_deg: float
    max_thickness_mm: float
    max_camber_mm: float
    right_handed: bool
    le_upstream: bool
    le_ux: np.ndarray
    te_ux: np.ndarray
    mid_ux: np.ndarray
    n_points: int
    mean_camber_mm: float = float("nan")

    def to_dict(self) -> dict:
        out = {k: getattr(self, k) for k in (
            "r_mm", "r_over_R", "chord_mm", "pitch_mm", "pitch_angle_deg", "rake_mm",
            "skew_deg", "max_thickness_mm", "max_camber_mm", "right_handed", "le_upstream",
            "n_points", "mean_camber_mm")}
        for k in ("le_ux", "te_ux", "mid_ux"):
            out[k] = [float(v) for v in getattr(self, k)]
        return {k: (float(v) if isinstance(v, (float, np.floating)) else v) for k, v in out.items()}


def _segments(pieces: list[np.ndarray]) -> np.ndarray:
    """(M, 2, 2) segments of the pieces (closed ones must repeat their first point)."""
    segs = [np.stack([p[:-1], p[1:]], axis=1) for p in pieces if p.shape[0] >= 2]
    if not segs:
        raise FittingError("blade section: no segments")
    return np.concatenate(segs)


def _farthest_pair(P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    try:
        hull = P[ConvexHull(P).vertices]
    except QhullError as err:
        raise FittingError(f"blade section: degenerate point set ({err})") from err
    d2 = ((hull[:, None, :] - hull[None, :, :]) ** 2).sum(-1)
    i, j = np.unravel_index(int(np.argmax(d2)), d2.shape)
    return hull[i], hull[j]


def side_curves(segs: np.ndarray, origin: np.ndarray, e_t: np.ndarray, e_n: np.ndarray,
                s_grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Back and face offsets (G,) along ``e_n`` at chord positions ``s_grid`` along
    ``e_t`` from ``origin`` (NaN where no segment crosses)."""
    a = (segs[:, 0] - origin) @ np.stack([e_t, e_n], 1)
    b = (segs[:, 1] - origin) @ np.stack([e_t, e_n], 1)
    sa, sb = a[:, 0][:, None], b[:, 0][:, None]
    lo, hi = np.minimum(sa, sb), np.maximum(sa, sb)
    g = s_grid[None, :]
    hit = (lo <= g) & (g < hi)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (g - sa) / (sb - sa)
        y = a[:, 1][:, None] + t * (b[:, 1] - a[:, 1])[:, None]
    up = np.where(hit, y, -np.inf).max(axis=0)
    dn = np.where(hit, y, np.inf).min(axis=0)
    one = hit.sum(axis=0) < 2
    up[one | ~np.isfinite(up)] = np.nan
    dn[one | ~np.isfinite(dn)] = np.nan
    return up, dn


def _fill(s: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``v`` (G,) with its NaN gaps linearly interpolated over increasing ``s`` (G,)."""
    ok = np.isfinite(v)
    if ok.sum() < 2:
        raise FittingError("blade section: the two sides could not be separated")
    return np.interp(s, s[ok], v[ok])


def _chord_frame(le: np.ndarray, te: np.ndarray):
    e_t = (le - te) / np.linalg.norm(le - te)  # towards the LE
    e_n = np.array([-e_t[1], e_t[0]])
    if e_n[1] > 0:  # the normal towards upstream (-x): the back
        e_n = -e_n
    return e_t, e_n


#: chord fractions (from the LE) of the camber-line fit that places the TE
TE_FIT = (0.8, 0.95)


def _analyse(segs, verts, le, te, n_grid, edge_fit, te_fit=TE_FIT, le_upstream=None):
    """One round: sides in the frame of (le, te) → new LE, TE, the sides and the grid;
    ``le_upstream`` (bool) picks the LE end by its x instead of by roundness."""
    e_t, e_n = _chord_frame(le, te)
    proj = (verts - te) @ e_t
    s_min, s_max = float(proj.min()), float(proj.max())
    c = s_max - s_min
    k = np.arange(n_grid)
    frac = 0.5 * (1.0 - np.cos(np.pi * (k + 0.5) / n_grid))  # from the tail end to the LE end
    s_grid = s_min + c * frac
    up, dn = side_curves(segs, te, e_t, e_n, s_grid)
    up, dn = _fill(s_grid, up), _fill(s_grid, dn)
    # which end is round: the thicker over 2-8 % of the chord from each end
    thick = up - dn
    near_lo = (frac >= 0.02) & (frac <= 0.08)
    near_hi = (frac >= 0.92) & (frac <= 0.98)
    le_at_max = float(thick[near_hi].mean()) >= float(thick[near_lo].mean())
    if le_upstream is not None:  # the known flow direction decides, not the roundness
        x_hi, x_lo = float(verts[int(np.argmax(proj)), 1]), float(verts[int(np.argmin(proj)), 1])
        le_at_max = (x_hi < x_lo) == bool(le_upstream)
    sf = (s_max - s_grid) / c if le_at_max else (s_grid - s_min) / c  # from the LE
    cam = 0.5 * (up + dn)
    i_le = int(np.argmax(proj)) if le_at_max else int(np.argmin(proj))
    le_new = verts[i_le].copy()
    s_te = s_min if le_at_max else s_max
    if edge_fit:
        m = (sf >= te_fit[0]) & (sf <= te_fit[1])
        y_te = float(np.polyval(np.polyfit(sf[m], cam[m], 1), 1.0))
    else:
        y_te = float(cam[int(np.argmax(sf))])
    te_new = te + s_te * e_t + y_te * e_n
    return le_new, te_new, sf, up, dn, e_n


def blade_parameters(
    pieces: list[np.ndarray] | np.ndarray,
    r_mm: float,
    tip_radius_mm: float | None = None,
    *,
    n_grid: int = 200,
    edge_fit: bool = True,
    te_fit: tuple[float, float] = TE_FIT,
    rounds: int = 3,
    le_upstream: bool | None = None,
) -> BladeSectionParams:
    """Parameters of one blade section from its expanded polylines (module doc).

    Args:
        pieces: the section of one blade in the (u, x) plane: one closed (K, 2) loop
            (first point repeated) or a list of open / closed pieces of it.
        r_mm: the section radius.
        tip_radius_mm: R, for ``r_over_R`` (NaN when None).
        n_grid: chordwise stations for the sides.
        edge_fit: take the TE's offset from the fitted camber line (module doc).
        te_fit: chord fractions from the LE of that fit.
        rounds: refinement rounds of the nose–tail line.
        le_upstream: the frame's x is known to point downstream (True) or upstream
            (False): the LE is the end on that side, not the rounder one.

    Raises:
        ParameterError: bad arrays; FittingError: a section with no usable shape.
    """
    if isinstance(pieces, np.ndarray):
        pieces = [pieces]
    pcs = [np.asarray(p, dtype=np.float64).reshape(-1, 2) for p in pieces]
    if not pcs or any(not np.isfinite(p).all() for p in pcs):
        raise ParameterError("blade section: need finite (K, 2) polylines")
    if not (np.isfinite(r_mm) and r_mm > 0):
        raise ParameterError(f"blade section: radius must be > 0, got {r_mm}")
    verts = np.concatenate(pcs)
    if verts.shape[0] < 8:
        raise FittingError(f"blade section at r = {r_mm:.2f} mm has only {verts.shape[0]} points")
    segs = _segments(pcs)
    a, b = _farthest_pair(verts)
    le, te = a, b
    le, te, sf, up, dn, _ = _analyse(segs, verts, le, te, int(n_grid), edge_fit, te_fit,
                                     le_upstream)
    for _ in range(max(1, int(rounds)) - 1):
        le, te, sf, up, dn, _ = _analyse(segs, verts, le, te, int(n_grid), edge_fit, te_fit,
                                         le_upstream)
    chord = float(np.linalg.norm(le - te))
    d = le - te
    phi = float(np.arctan2(abs(d[1]), abs(d[0])))
    right = bool(d[0] * d[1] > 0)
    h = 1.0 if right else -1.0
    mid = 0.5 * (le + te)
    theta_mid = mid[0] / r_mm  # from the blade's reference direction (u = 0)
    thick = up - dn
    inner = (sf > 0.0) & (sf < 1.0)
    R = float("nan") if tip_radius_mm is None else float(tip_radius_mm)
    return BladeSectionParams(
        r_mm=float(r_mm),
        r_over_R=float(r_mm / R) if tip_radius_mm else float("nan"),
        chord_mm=chord,
        pitch_mm=float(2.0 * np.pi * r_mm * np.tan(phi)),
        pitch_angle_deg=float(np.degrees(phi)),
        rake_mm=float(mid[1]),
        skew_deg=float(np.degrees(h * theta_mid)),
        max_thickness_mm=float(thick[inner].max()),
        max_camber_mm=float((0.5 * (up + dn))[inner].max()),
        right_handed=right,
        le_upstream=bool(le[1] < te[1]),
        le_ux=le,
        te_ux=te,
        mid_ux=mid,
        n_points=int(verts.shape[0]),
        mean_camber_mm=float(np.mean((0.5 * (up + dn))[(sf >= 0.2) & (sf <= 0.8)])),
    )


def design_mid_chord(design, r_over_R) -> dict[str, np.ndarray]:
    """Expected chord, pitch, mid-chord skew (deg) and rake (mm) of a
    :class:`~recon_core.synthetic.PropellerDesign` at radii r/R, by the construction of
    :mod:`recon_core.synthetic.blade` (PCHIP in r/R between the design radii): the
    mid-chord point sits at ``xi = le − chord/2`` along the nose–tail line, so
    ``skew_mid = skew − xi cos φ / r`` and ``rake_mid = rake − xi sin φ``."""
    from scipy.interpolate import PchipInterpolator

    x = np.asarray(r_over_R, dtype=np.float64).reshape(-1)
    xr = design.r_over_R

    def radial(v):
        return PchipInterpolator(xr, v)(x)

    chord, pitch = radial(design.chord_mm), radial(design.pitch_mm)
    le = radial(design.le_offset_mm) if design.le_offset_mm is not None else 0.5 * chord
    r = x * design.radius_mm
    phi = np.arctan2(pitch, 2 * np.pi * r)
    xi = le - 0.5 * chord
    skew = radial(design.skew_deg) - np.degrees(xi * np.cos(phi) / r)
    rake = radial(design.rake_mm) - xi * np.sin(phi)
    return {"chord_mm": chord, "pitch_mm": pitch, "skew_deg": skew, "rake_mm": rake,
            "pitch_angle_deg": np.degrees(phi)}
