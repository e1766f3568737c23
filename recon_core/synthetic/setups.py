"""Scan set-ups: an object mesh in the world frame plus overlapping scanner stations.

Each preset returns ``(vertices (V, 3) float64 mm, triangles (F, 3) int64, stations
(S, 3) float64 mm)`` ready for :func:`recon_core.synthetic.simulate_scans`. Stations go
round the object so that neighbouring views share a good part of their surface (the
tests check the overlap graph of the presets) and alternate between a high and a low head
height so that the underside is seen too. ``seed`` jitters the stations a little
(azimuth +-4 deg, +-5 % distance, +-3 % of the object height), so different seeds give
different but equivalent set-ups.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .blade import propeller_mesh
from .hull import wigley_hull_mesh
from .meshes import check_mesh
from .propeller import PropellerDesign, default_propeller


def ring_stations(
    center: np.ndarray, radius_mm: float, n: int, height_mm: float = 0.0, start_deg: float = 0.0
) -> np.ndarray:
    """(n, 3) scanner positions evenly spaced on a horizontal circle.

    Station k is at ``center + (R cos a_k, R sin a_k, height_mm)`` with
    ``a_k = start_deg + 360 k / n`` (degrees, about +z from +x); ``height_mm`` is
    relative to ``center``'s z.
    """
    c = np.asarray(center, dtype=np.float64).reshape(-1)
    if c.shape != (3,) or not np.isfinite(c).all():
        raise ParameterError(f"center must be a finite 3-vector, got {center!r}")
    if int(n) < 1 or not (np.isfinite(radius_mm) and radius_mm > 0):
        raise ParameterError(f"ring_stations needs n >= 1 and radius_mm > 0, got {n}, {radius_mm}")
    a = np.radians(start_deg + 360.0 * np.arange(int(n)) / int(n))
    return c + np.stack([radius_mm * np.cos(a), radius_mm * np.sin(a),
                         np.full(a.shape, float(height_mm))], 1)


def _ellipse_stations(center, semi_x, semi_y, n, z_high, z_low, start_deg, seed, z_jitter):
    """Stations on a horizontal ellipse, alternating high / low, jittered by ``seed``."""
    if int(n) < 2:
        raise ParameterError(f"a scan set-up needs n_views >= 2, got {n}")
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 7_304]))
    k = np.arange(int(n))
    a = np.radians(start_deg + 360.0 * k / n + rng.uniform(-4.0, 4.0, n))
    scale = 1.0 + rng.uniform(-0.05, 0.05, n)
    z = np.where(k % 2 == 0, z_high, z_low) + rng.uniform(-z_jitter, z_jitter, n)
    return np.stack([center[0] + semi_x * scale * np.cos(a),
                     center[1] + semi_y * scale * np.sin(a), z], 1)


def hull_scan_setup(
    n_views: int = 5,
    seed: int = 0,
    *,
    length_mm: float = 4000.0,
    beam_mm: float = 400.0,
    draft_mm: float = 250.0,
    freeboard_mm: float = 0.0,
    distance_mm: float = 2500.0,
    keel_clearance_mm: float = 600.0,
    n_x: int = 401,
    n_z: int = 61,
    asymmetry: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The Wigley hull in a dry dock and stations around and under it.

    World frame = ship frame (:mod:`.hull`): z = 0 the waterline, the keel at -T, the
    dock floor ``keel_clearance_mm`` below the keel (not meshed). Stations 0 .. n-2 lie
    on an ellipse ``distance_mm`` outside the waterplane, starting on the port bow
    quarter (45 deg), alternately at head height 0.4 T below the hull's top edge (the
    shell has no deck: a head above the edge would look inside it) and on low tripods
    half the clearance below the keel. The last station stands under the keel, near
    midship: the Wigley hull's ends are sharp wedges (11 deg half-angle), so no view
    from around it sees both sides; the view from below does, and links the port and
    starboard views (about 20-45 % shared with each). For exact hits pass
    ``surface=WigleySurface(length_mm, beam_mm, draft_mm, freeboard_mm)`` to
    :func:`simulate_scans`.
    """
    if int(n_views) < 3:
        raise ParameterError(f"hull_scan_setup needs n_views >= 3, got {n_views}")
    if not distance_mm > 0 or not keel_clearance_mm > 0:
        raise ParameterError("distance_mm and keel_clearance_mm must be positive")
    V, F = wigley_hull_mesh(length_mm, beam_mm, draft_mm, freeboard_mm, n_x, n_z, asymmetry)
    z_low = -draft_mm - 0.5 * keel_clearance_mm
    ring = _ellipse_stations(
        np.zeros(3), 0.5 * length_mm + distance_mm, 0.5 * beam_mm + distance_mm,
        int(n_views) - 1, z_high=float(freeboard_mm) - 0.4 * draft_mm, z_low=z_low,
        start_deg=45.0, seed=seed, z_jitter=0.03 * draft_mm,
    )
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 1934]))
    keel = np.array([[rng.uniform(-0.05, 0.05) * length_mm, 0.0, z_low]])
    return V, F, np.concatenate([ring, keel])


def propeller_scan_setup(
    design: PropellerDesign | None = None,
    n_views: int = 5,
    seed: int = 0,
    *,
    distance_mm: float = 900.0,
    height_mm: float = 300.0,
    n_chord: int = 60,
    n_radial: int = 40,
    hub_segments: int = 120,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A propeller on a stand (shaft horizontal along world x, z up) and stations round it.

    World frame = propeller frame (:mod:`.blade`), the hub centre at the origin (the
    stand is not meshed). Stations on a circle of radius ``distance_mm`` about the
    vertical through the hub, starting 54 deg off the downstream shaft axis (the start
    that maximised the smallest neighbour overlap, 26-89 % for the default design),
    alternately ``height_mm`` above and below the shaft, so that across the set both
    the pressure faces (from downstream) and the suction faces (from upstream) are seen.
    """
    if not distance_mm > 0:
        raise ParameterError(f"distance_mm must be positive, got {distance_mm}")
    design = default_propeller() if design is None else design
    V, F = propeller_mesh(design, n_chord=n_chord, n_radial=n_radial, hub_segments=hub_segments)
    stations = _ellipse_stations(
        np.zeros(3), distance_mm, distance_mm, n_views, z_high=height_mm, z_low=-height_mm,
        start_deg=54.0, seed=seed, z_jitter=0.03 * design.diameter_mm,
    )
    return V, F, stations


def mesh_scan_setup(
    vertices: np.ndarray,
    triangles: np.ndarray,
    n_views: int = 5,
    seed: int = 0,
    *,
    distance_factor: float = 0.6,
    start_deg: float = 90.0,
    look_down_deg: float = 15.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stations round an arbitrary mesh (z up; e.g. the KCS / KVLCC2 / DTMB OBJ hulls).

    An ellipse about the bounding-box centre, ``distance_factor`` x the larger
    horizontal extent outside the box. Even stations stand high, looking down at the
    box centre at ``look_down_deg`` over its top: a closed hull's deck is then seen at a
    usable incidence and links the two sides (seen from lower, a deck lies beyond the
    85 deg grazing cut-off); odd stations stand a quarter of the box height below its
    bottom. Returns the mesh as validated float64 / int64.
    """
    V, F = check_mesh(vertices, triangles)
    if not distance_factor > 0:
        raise ParameterError(f"distance_factor must be positive, got {distance_factor}")
    if not 0 <= look_down_deg < 80:
        raise ParameterError(f"look_down_deg must be in [0, 80), got {look_down_deg}")
    lo, hi = V.min(axis=0), V.max(axis=0)
    ext = hi - lo
    d = distance_factor * max(ext[0], ext[1])
    centre = 0.5 * (lo + hi)
    stations = _ellipse_stations(
        centre, 0.5 * ext[0] + d, 0.5 * ext[1] + d, n_views, z_high=0.0,
        z_low=lo[2] - 0.25 * ext[2], start_deg=start_deg, seed=seed, z_jitter=0.03 * ext[2],
    )
    high = np.arange(stations.shape[0]) % 2 == 0
    reach = np.hypot(stations[:, 0] - centre[0], stations[:, 1] - centre[1])
    stations[high, 2] += hi[2] + np.tan(np.radians(look_down_deg)) * reach[high]
    return V, F, stations
