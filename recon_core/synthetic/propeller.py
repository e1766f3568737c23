"""Propeller design tables: :class:`PropellerDesign`, a parametric default, section profiles.

A propeller blade is defined, as in shipyard practice and in the PFF file of
:mod:`.vp1304`, by its *expanded cylindrical sections*: at each radius r/R a 2-D
section (chord, thickness and camber, or explicit suction / pressure offsets measured
from the nose–tail line) placed on the helix of pitch P through the blade reference
line, shifted by skew (angle) and rake (axial). :mod:`.blade` turns a design into 3-D
geometry.

Section profile of the parametric design (:func:`section_offsets`):

* thickness: NACA 66 (DTRC modified), t/t_max tabulated against x/c (Brockett 1966,
  DTMB report 1780, as tabulated in OpenProp), with a finite trailing edge of
  0.0666 t_max; interpolated by PCHIP in sqrt(x/c) so that the nose is round;
* camber: the NACA a = 0.8 mean line (Abbott & von Doenhoff, *Theory of Wing
  Sections*, 1959, eq. 4.26), scaled to the section's maximum camber.

Offsets are ``y_suction = f + t/2`` and ``y_pressure = f - t/2``, measured normal to the
nose–tail line, as the PFF defines them (departure from the NACA construction, which
lays the thickness off normal to the mean line: the difference is of order
``t * slope(f)^2`` and immaterial for a simulator).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import PchipInterpolator

from ..errors import ParameterError

# NACA 66 (DTRC modified) thickness form, t / t_max at x / c.
_NACA66_X = np.array([0.0, 0.00125, 0.0025, 0.005, 0.0075, 0.0125, 0.025, 0.05, 0.075, 0.1,
                      0.15, 0.2, 0.3, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0])
_NACA66_T = np.array([0.0, 0.0750, 0.1000, 0.1428, 0.1750, 0.2088, 0.2932, 0.4132, 0.5050,
                      0.5814, 0.7042, 0.8000, 0.9274, 0.9904, 1.0000, 0.9924, 0.9306, 0.8070,
                      0.6220, 0.3754, 0.2286, 0.0666])
_NACA66_PCHIP = PchipInterpolator(np.sqrt(_NACA66_X), _NACA66_T)


def naca66_thickness(x: np.ndarray) -> np.ndarray:
    """NACA 66 (DTRC modified) thickness form t / t_max at chord fractions x in [0, 1]."""
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)
    return np.clip(_NACA66_PCHIP(np.sqrt(x)), 0.0, None)


def a08_meanline(x: np.ndarray, a: float = 0.8, cli: float = 1.0) -> np.ndarray:
    """NACA a-series mean line y/c at chord fractions x (Abbott & von Doenhoff eq. 4.26).

    ``y/c = cli / (2 pi (a + 1)) * [ 1/(1-a) (1/2 (a-x)^2 ln|a-x| - 1/2 (1-x)^2 ln(1-x)
    + 1/4 (1-x)^2 - 1/4 (a-x)^2) - x ln x + g - h x ]`` with the constants g, h of the
    book; ``0 ln 0`` is taken as 0. For a = 0.8, cli = 1 the maximum is 0.0679 at x = 0.5.
    """
    if not 0.0 < a < 1.0:
        raise ParameterError(f"a-series mean line needs 0 < a < 1, got {a}")
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)

    def xlogx(u: np.ndarray) -> np.ndarray:
        u = np.abs(u)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(u > 0, u * np.log(np.where(u > 0, u, 1.0)), 0.0)

    def sq_log(u: np.ndarray) -> np.ndarray:  # u^2 ln|u|
        return np.abs(u) * xlogx(u)

    g = -1.0 / (1.0 - a) * (a * a * (0.5 * np.log(a) - 0.25) + 0.25)
    h = 1.0 / (1.0 - a) * (0.5 * (1.0 - a) ** 2 * np.log(1.0 - a) - 0.25 * (1.0 - a) ** 2) + g
    bracket = (
        1.0 / (1.0 - a) * (0.5 * sq_log(a - x) - 0.5 * sq_log(1.0 - x)
                           + 0.25 * (1.0 - x) ** 2 - 0.25 * (a - x) ** 2)
        - xlogx(x) + g - h * x
    )
    return cli / (2.0 * np.pi * (a + 1.0)) * bracket


_A08_MAX = float(a08_meanline(np.linspace(0.0, 1.0, 20001)).max())


def section_offsets(
    stations: np.ndarray,
    chord_mm: float | np.ndarray,
    max_thickness_mm: float | np.ndarray,
    max_camber_mm: float | np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Suction and pressure offsets (mm) from the nose–tail line at chord fractions.

    NACA 66 (mod) thickness and a = 0.8 camber scaled to ``max_thickness_mm`` and
    ``max_camber_mm`` (see the module docstring); ``chord_mm`` is unused by the shape
    (both maxima are absolute) and kept for the signature's clarity.
    """
    del chord_mm
    s = np.asarray(stations, dtype=np.float64)
    t = max_thickness_mm * naca66_thickness(s)
    f = max_camber_mm * a08_meanline(s) / _A08_MAX
    return f + 0.5 * t, f - 0.5 * t


def _as_float_array(name: str, value, n: int | None = None) -> np.ndarray:
    a = np.array(value, dtype=np.float64).reshape(-1)
    if n is not None and a.shape[0] != n:
        raise ParameterError(f"PropellerDesign.{name} has {a.shape[0]} values, r_over_R has {n}")
    if not np.isfinite(a).all():
        raise ParameterError(f"PropellerDesign.{name} contains NaN or infinite values")
    return a


@dataclass(frozen=True, eq=False)
class PropellerDesign:
    """A fixed-pitch propeller defined by its radial distributions (all lengths mm).

    Attributes:
        diameter_mm, hub_diameter_mm, hub_length_mm: D, hub diameter and length.
        blade_count: Z.
        r_over_R: (n,) strictly increasing radii of the sections, the last one 1.0.
        chord_mm, pitch_mm: chord length and (nose–tail line) pitch at each radius.
        skew_deg: angular shift of the blade reference line, positive against the
            direction of rotation (back-skew).
        rake_mm: axial shift of the section reference point along +x (downstream).
        max_thickness_mm, max_camber_mm: section maxima (used when
            ``section_offsets`` is None, informative otherwise).
        le_offset_mm: distance of the leading edge from the reference line, measured
            along the nose–tail line towards the leading edge (PFF "DistLeaEdge");
            None puts the reference line at mid-chord.
        section_offsets: per radius ``(station (K,), suction (K,), pressure (K,))``,
            stations as chord fractions from the leading edge, offsets in mm from the
            nose–tail line (suction side positive), as in the PFF; None uses the
            NACA 66 (mod) / a = 0.8 profile of :func:`section_offsets`.
        right_handed: clockwise rotation seen from aft (from +x, looking upstream).
    """

    diameter_mm: float
    hub_diameter_mm: float
    hub_length_mm: float
    blade_count: int
    r_over_R: np.ndarray
    chord_mm: np.ndarray
    pitch_mm: np.ndarray
    skew_deg: np.ndarray
    rake_mm: np.ndarray
    max_thickness_mm: np.ndarray
    max_camber_mm: np.ndarray
    le_offset_mm: np.ndarray | None = None
    section_offsets: tuple | None = None
    right_handed: bool = True

    def __post_init__(self) -> None:
        for name in ("diameter_mm", "hub_diameter_mm", "hub_length_mm"):
            v = float(getattr(self, name))
            if not np.isfinite(v) or v <= 0:
                raise ParameterError(f"PropellerDesign.{name} must be positive, got {v!r}")
            object.__setattr__(self, name, v)
        if self.hub_diameter_mm >= self.diameter_mm:
            raise ParameterError(
                f"hub diameter {self.hub_diameter_mm} mm must be below the diameter {self.diameter_mm} mm"
            )
        if int(self.blade_count) != self.blade_count or int(self.blade_count) < 1:
            raise ParameterError(f"blade_count must be a positive integer, got {self.blade_count!r}")
        object.__setattr__(self, "blade_count", int(self.blade_count))
        x = _as_float_array("r_over_R", self.r_over_R)
        n = x.shape[0]
        if n < 2 or (np.diff(x) <= 0).any() or x[0] <= 0 or abs(x[-1] - 1.0) > 1e-9:
            raise ParameterError(
                "r_over_R must hold >= 2 strictly increasing radii in (0, 1] ending at 1.0, "
                f"got {x.tolist()}"
            )
        x[-1] = 1.0
        object.__setattr__(self, "r_over_R", x)
        for name in ("chord_mm", "pitch_mm", "skew_deg", "rake_mm", "max_thickness_mm",
                     "max_camber_mm"):
            object.__setattr__(self, name, _as_float_array(name, getattr(self, name), n))
        if (self.chord_mm <= 0).any():
            raise ParameterError(f"chord_mm must be positive at every radius, got {self.chord_mm}")
        if (self.pitch_mm <= 0).any():
            raise ParameterError(f"pitch_mm must be positive at every radius, got {self.pitch_mm}")
        if (self.max_thickness_mm < 0).any():
            raise ParameterError("max_thickness_mm must be >= 0")
        if self.le_offset_mm is not None:
            object.__setattr__(self, "le_offset_mm", _as_float_array("le_offset_mm", self.le_offset_mm, n))
        if self.section_offsets is not None:
            object.__setattr__(self, "section_offsets", self._check_offsets(n))
        object.__setattr__(self, "right_handed", bool(self.right_handed))

    def _check_offsets(self, n: int) -> tuple:
        offs = tuple(self.section_offsets or ())
        if len(offs) != n:
            raise ParameterError(f"section_offsets has {len(offs)} radii, r_over_R has {n}")
        out = []
        for i, item in enumerate(offs):
            if len(item) != 3:
                raise ParameterError(f"section_offsets[{i}] must be (station, suction, pressure)")
            s, ys, yp = (np.asarray(a, dtype=np.float64).reshape(-1) for a in item)
            if not (s.shape == ys.shape == yp.shape) or s.shape[0] < 4:
                raise ParameterError(f"section_offsets[{i}]: need >= 4 stations of equal length")
            if not (np.isfinite(s).all() and np.isfinite(ys).all() and np.isfinite(yp).all()):
                raise ParameterError(f"section_offsets[{i}] contains NaN or infinite values")
            if (np.diff(s) <= 0).any():
                raise ParameterError(f"section_offsets[{i}]: stations must increase strictly")
            if (ys - yp < -1e-9).any():
                raise ParameterError(f"section_offsets[{i}]: suction offset below pressure offset")
            out.append((s, ys, yp))
        return tuple(out)

    @property
    def radius_mm(self) -> float:
        return 0.5 * self.diameter_mm

    @property
    def hub_radius_mm(self) -> float:
        return 0.5 * self.hub_diameter_mm


# Wageningen-B-like chord distribution c/D * Z / (AE/A0) (Kuiper 1992, B-series shape),
# with a finite rounded-off tip chord instead of the series' zero.
_DEFAULT_X = np.array([0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0])
_DEFAULT_CHORD_SHAPE = np.array([1.662, 1.882, 2.050, 2.152, 2.187, 2.144, 1.970, 1.582, 1.20, 0.55])


def default_propeller(blade_count: int = 4, diameter_mm: float = 250.0) -> PropellerDesign:
    """A realistic parametric fixed-pitch propeller (all lengths scale with D).

    * hub: diameter 0.2 D, length 0.3 D; sections from r/R = 0.2 (the hub) to 1.0;
    * chord: Wageningen-B-like shape for expanded area ratio AE/A0 = 0.55, so the
      chords shrink as the blade count grows; tip chord 0.55 / 2.144 of the 0.7R chord;
    * pitch: P/D = 1.0 at 0.7R, unloaded towards the hub (0.85 at the root) and
      slightly at the tip (0.973);
    * skew: back-skew growing as ((r - r_hub) / (R - r_hub))^2, 20 deg at the tip;
    * rake: 3 deg aft (rake = (r - r_hub) tan 3 deg);
    * thickness: t/D from 0.040 at the root to 0.004 at the tip; camber 2 % of chord;
    * profile: NACA 66 (mod) thickness, a = 0.8 mean line; reference line at mid-chord.
    """
    if int(blade_count) != blade_count or blade_count < 2 or blade_count > 9:
        raise ParameterError(f"default_propeller: blade_count must be 2..9, got {blade_count!r}")
    if not np.isfinite(diameter_mm) or diameter_mm <= 0:
        raise ParameterError(f"default_propeller: diameter_mm must be positive, got {diameter_mm!r}")
    D = float(diameter_mm)
    x = _DEFAULT_X.copy()
    ear = 0.55
    chord = _DEFAULT_CHORD_SHAPE * ear / blade_count * D
    pitch = D * (1.0 - 0.15 * (x - 0.7) ** 2 / 0.25 * np.where(x < 0.7, 1.0, 0.5))
    u = (x - x[0]) / (1.0 - x[0])
    skew = 20.0 * u**2
    rake = (x - x[0]) * 0.5 * D * np.tan(np.radians(3.0))
    thickness = D * (0.040 + (0.004 - 0.040) * u)
    camber = 0.02 * chord
    return PropellerDesign(
        diameter_mm=D,
        hub_diameter_mm=0.2 * D,
        hub_length_mm=0.3 * D,
        blade_count=int(blade_count),
        r_over_R=x,
        chord_mm=chord,
        pitch_mm=pitch,
        skew_deg=skew,
        rake_mm=rake,
        max_thickness_mm=thickness,
        max_camber_mm=camber,
        le_offset_mm=None,
        section_offsets=None,
        right_handed=True,
    )
