"""Propeller blade sections and the blade-parameter table (one row per r/R).

1. Cylindrical sections about the frame's x axis (:mod:`.cylindrical`) at every
   requested radius and, for a local fit, at a few radii around it
   (``radial_offsets``, fractions of R).
2. Pieces to blades: each polyline's angular centre (circular mean of θ in the
   propeller frame); at each radius the blades' common offset ψ(r) is the Z-fold
   circular mean of the pieces' centres weighted by their length, unwrapped from the
   radius nearest mid-span outwards (so a skew beyond π/Z does not renumber the blades);
   blade k takes the pieces nearest ``ψ(r) + 2πk/Z``.
3. :func:`.blade.blade_parameters` per blade and radius, unrolled about ``2πk/Z`` (so
   skew is measured from the frame's blade-k direction).
4. Per blade, a quadratic fit over the offset radii gives the value at each
   requested radius; the table holds the **median over the blades** (robust to one
   blade's mesh defect; for the chord the upper quartile, :data:`CHORD_QUANTILE`) and
   the spread (max − min) between blades.
5. Orientation: the back (suction side, convex) of a cambered section faces upstream,
   so the sign of the sections' mean camber measured towards −x (:mod:`.blade`) tells
   which way x points, whichever end each section took for its LE; where it does not
   decide (under :data:`CAMBER_DECISIVE` of the sections agree: uncambered blades),
   the majority of the LEs found by roundness does. If x points upstream, the frame is
   turned 180° about its y axis (blade 0 stays on +y); ``frame_flipped`` says so. The
   table is then computed with every LE at its section's upstream end: on a sparse
   scan's mesh (the demo propeller, 5 × 20 k points) the roundness test picked the TE
   on half the sections and the camber sign was right on all of them.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ExportError, FittingError, ParameterError
from ..types import Mesh
from .blade import BladeSectionParams, blade_parameters
from .cylindrical import cylindrical_sections, polar_coordinates, unroll
from .section import Section

#: the chord is the upper quartile over the blades, not the median: a smoothed mesh only
#: erodes the edges (on Poisson meshes of VP1304 scans the median chord ran 0.2-0.9 %
#: short, the upper quartile -0.5 ... +0.6 %)
CHORD_QUANTILE = 0.75
#: the share of sections whose mean-camber sign must agree for it to orient the frame
CAMBER_DECISIVE = 0.75

FIELDS = ("chord_mm", "pitch_mm", "pitch_angle_deg", "rake_mm", "skew_deg",
          "max_thickness_mm", "max_camber_mm")


def _piece_angles(section: Section, T_world_prop: np.ndarray):
    """Circular-mean angle (P,) and length (P,) of every polyline of a section."""
    ang, length = [], []
    for p in section.polylines:
        th = polar_coordinates(p, T_world_prop)[:, 2]
        ang.append(float(np.angle(np.mean(np.exp(1j * th)))))
        length.append(float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()))
    return np.array(ang), np.array(length)


def blade_offsets(sections: list[Section], T_world_prop: np.ndarray, blade_count: int,
                  r_start_mm: float) -> np.ndarray:
    """ψ(r) (S,) per section, unwrapped in the Z-fold sense outwards from the section
    nearest ``r_start_mm`` (step 2); NaN for a section that met nothing."""
    z = blade_count
    period = 2 * np.pi / z
    psi = np.full(len(sections), np.nan)
    for i, s in enumerate(sections):
        if s.polylines:
            a, w = _piece_angles(s, T_world_prop)
            psi[i] = np.angle(np.sum(w * np.exp(1j * z * a))) / z
    if not np.isfinite(psi).any():
        raise FittingError("no section met the blades")
    radii = np.array([s.value_mm for s in sections])
    order = np.argsort(radii, kind="stable")
    start = int(np.argmin(np.abs(radii[order] - r_start_mm)))
    for step in (1, -1):  # outwards, then inwards, from the start
        ref = np.nan
        idx = order[start::step] if step == 1 else order[start::-1]
        for i in idx:
            if not np.isfinite(psi[i]):
                continue
            if np.isfinite(ref):
                psi[i] += period * np.round((ref - psi[i]) / period)
            ref = psi[i]
    return psi


def split_by_blade(section: Section, T_world_prop: np.ndarray, blade_count: int,
                   psi: float) -> list[list[np.ndarray]]:
    """The section's polylines (K, 3) grouped by blade 0..Z-1 (step 2)."""
    z = blade_count
    groups: list[list[np.ndarray]] = [[] for _ in range(z)]
    if not section.polylines:
        return groups
    a, _ = _piece_angles(section, T_world_prop)
    k = np.round((a - psi) / (2 * np.pi / z)).astype(np.int64) % z
    for p, kk in zip(section.polylines, k.tolist(), strict=True):
        groups[kk].append(p)
    return groups


@dataclass(frozen=True, eq=False)
class BladeTable:
    """Blade parameters per r/R (module doc).

    Attributes:
        r_over_R: (M,) requested radii.
        tip_radius_mm, blade_count: R and Z used.
        values: field → (M,) median over the blades (chord: upper quartile; NaN where
            no blade gave a value).
        spread: field → (M,) max − min over the blades.
        per_blade: field → (M, Z) per-blade values (after the local radial fit).
        n_blades: (M,) blades that gave a value.
        right_handed: majority vote of the sections.
        T_world_prop: the frame used (possibly flipped, see ``frame_flipped``).
        frame_flipped: the given frame's x pointed upstream and was turned.
        sections: field-free raw results, ``raw[i][k]`` per section radius i and blade k
            (``BladeSectionParams`` or None), with ``radii_mm`` (S,).
    """

    r_over_R: np.ndarray
    tip_radius_mm: float
    blade_count: int
    values: dict[str, np.ndarray]
    spread: dict[str, np.ndarray]
    per_blade: dict[str, np.ndarray]
    n_blades: np.ndarray
    right_handed: bool
    T_world_prop: np.ndarray
    frame_flipped: bool
    radii_mm: np.ndarray
    raw: list[list[BladeSectionParams | None]]

    def rows(self) -> list[dict]:
        out = []
        for i, x in enumerate(self.r_over_R):
            row = {"r_over_R": float(x), "r_mm": float(x * self.tip_radius_mm)}
            for f in FIELDS:
                row[f] = float(self.values[f][i])
                row[f"{f}_spread"] = float(self.spread[f][i])
            row["n_blades"] = int(self.n_blades[i])
            out.append(row)
        return out


def _raw_params(sections, T, z, R, psi, bp_kwargs=None):
    raw = []
    for s, ps in zip(sections, psi, strict=True):  # per radius
        per = []
        for k, pieces in enumerate(split_by_blade(s, T, z, float(ps))):  # per blade
            th = 2 * np.pi * k / z
            if not pieces:
                per.append(None)
                continue
            ux = [unroll(p, T, s.value_mm, th) for p in pieces]
            try:
                per.append(blade_parameters(ux, s.value_mm, R, **(bp_kwargs or {})))
            except FittingError:
                per.append(None)
        raw.append(per)
    return raw


def x_points_upstream(found: list[BladeSectionParams]) -> bool:
    """Step 5: the camber sign if decisive, else the roundness majority."""
    cam = np.array([p.mean_camber_mm for p in found])
    cam = cam[np.isfinite(cam)]
    if cam.size and max(np.mean(cam > 0), np.mean(cam < 0)) >= CAMBER_DECISIVE:
        return bool(np.mean(cam > 0) < 0.5)
    return bool(np.mean([p.le_upstream for p in found]) < 0.5)


def blade_table(
    mesh: Mesh,
    T_world_prop: np.ndarray,
    blade_count: int,
    tip_radius_mm: float,
    r_over_R,
    *,
    radial_offsets=(-0.01, -0.005, 0.0, 0.005, 0.01),
    orient: bool = True,
    fit_degree: int = 2,
    section_kwargs: dict | None = None,
) -> BladeTable:
    """Blade parameters at each r/R from the cylindrical sections of ``mesh`` (module doc).

    Args:
        mesh: propeller mesh (world frame, mm).
        T_world_prop: (4, 4) propeller frame (x along the shaft, blade 0 on +y).
        blade_count: Z.
        tip_radius_mm: R.
        r_over_R: (M,) radii in (0, 1).
        radial_offsets: fractions of R around each radius for the local fit (must hold 0).
        orient: turn the frame if its x points upstream (step 5).
        fit_degree: degree of the local fit over the offset radii (2: a chord that
            bends near the tip is not biased; needs 3 offsets or more).
        section_kwargs: passed on to :func:`.blade.blade_parameters`.
    """
    T = np.asarray(T_world_prop, dtype=np.float64)
    if T.shape != (4, 4) or not np.isfinite(T).all():
        raise ParameterError("T_world_prop must be a finite (4, 4) matrix")
    z = int(blade_count)
    if not 2 <= z <= 12:
        raise ParameterError(f"blade_count must be 2..12, got {blade_count}")
    R = float(tip_radius_mm)
    x = np.asarray(r_over_R, dtype=np.float64).reshape(-1)
    offs = np.asarray(radial_offsets, dtype=np.float64).reshape(-1)
    if not (R > 0 and np.isfinite(x).all() and ((x > 0) & (x < 1)).all()):
        raise ParameterError(f"need R > 0 and 0 < r/R < 1, got R={R}, r/R={x}")
    if not np.any(offs == 0.0):
        raise ParameterError("radial_offsets must contain 0")
    xx = np.clip(x[:, None] + offs[None, :], 1e-3, 0.999)  # (M, O)
    radii = xx.ravel() * R
    sections = cylindrical_sections(mesh, radii, T[:3, 3], T[:3, 0])
    psi = blade_offsets(sections, T, z, 0.65 * R)
    raw = _raw_params(sections, T, z, R, psi, section_kwargs)
    found = [p for per in raw for p in per if p is not None]
    if not found:
        raise FittingError("no blade section could be analysed")
    flipped = False
    if orient:
        if x_points_upstream(found):
            T = T @ np.diag([-1.0, 1.0, -1.0, 1.0])
            flipped = True
            psi = blade_offsets(sections, T, z, 0.65 * R)
        kw = {**(section_kwargs or {}), "le_upstream": True}
        raw = _raw_params(sections, T, z, R, psi, kw)
    m, o = xx.shape
    per_blade, values, spread = {}, {}, {}
    d = xx - x[:, None]
    for f in FIELDS:
        v = np.array([[np.nan if p is None else getattr(p, f) for p in per] for per in raw])
        v = v.reshape(m, o, z)
        fit = np.full((m, z), np.nan)
        for i in range(m):  # local straight-line fit per radius and blade
            for k in range(z):
                ok = np.isfinite(v[i, :, k])
                n_ok = int(ok.sum())
                if n_ok >= 2:
                    deg = min(int(fit_degree), n_ok - 1)
                    fit[i, k] = np.polyval(np.polyfit(d[i, ok], v[i, ok, k], deg), 0.0)
                elif n_ok == 1:
                    fit[i, k] = v[i, ok, k][0]
        per_blade[f] = fit
        values[f], spread[f] = np.full(m, np.nan), np.full(m, np.nan)
        for i in range(m):
            ok = np.isfinite(fit[i])
            if ok.any():
                q = CHORD_QUANTILE if f == "chord_mm" else 0.5
                values[f][i] = float(np.quantile(fit[i, ok], q))
                spread[f][i] = float(np.ptp(fit[i, ok]))
    hands = [p.right_handed for per in raw for p in per if p is not None]
    return BladeTable(
        r_over_R=x, tip_radius_mm=R, blade_count=z, values=values, spread=spread,
        per_blade=per_blade, n_blades=np.isfinite(per_blade["chord_mm"]).sum(axis=1),
        right_handed=bool(np.mean(hands) >= 0.5), T_world_prop=T, frame_flipped=flipped,
        radii_mm=radii, raw=raw,
    )


def write_blade_table_csv(table: BladeTable, path: str | Path) -> Path:
    """``blade_parameters.csv``: one row per r/R, the median over blades and the spread."""
    path = Path(path)
    rows = table.rows()
    try:
        with path.open("w", newline="", encoding="utf-8") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            for row in rows:
                w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})
    except OSError as err:
        raise ExportError(f"{path}: cannot write the blade table: {err}") from err
    return path
