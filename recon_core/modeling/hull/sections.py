"""One side of a station, keel to deck edge, as an ordered run fit for skinning.

A station x = const of the mesh (``recon_core.sections.stations``) comes as ordered
chains, in pieces where the mesh has holes. For one side (``side`` +1 port, -1
starboard) the chains are clipped at the centre plane y = 0 (the crossing points
interpolated on the segments), and every piece is oriented by its angle
``a = atan2(z - z_c, side·y)`` about the point (y = 0, z = ``z_c``), keel (-90°) → side
→ deck (+90°). A hull section is *star-shaped* from there in the body of the ship; the
run is then the pieces in angular order, the holes bridged by straight lines.

Where it is not (a skeg, a sonar dome, a bulb, a rudder: a second sheet the ray from
the centre meets again), a piece turns back in angle or two pieces overlap: the station
is refused, not repaired (:func:`station_run` returns None), and that part of the hull
is left to the least-squares charts (:mod:`.charts`).

The deck lid: a closed hull's station runs on over the deck to the centreline. The
trailing part whose outward normal points up (``n_z > DECK_NZ``) is the deck, fitted as
its own patch; the side stops at the deck edge. Poisson meshing rounds that corner
(over about one octree cell), so the run is cut back to where its curvature falls to
that of the side and continued along the side's tangent up to the deck's height: the
side patch then reaches the sharp edge the scan saw. The lengths of that step are in
units of the mesh's scale ``h`` (its median edge length, about one octree cell): the
rounding is searched back at most :data:`CORNER_REACH` h from the deck, where the
curvature exceeds 1 / (:data:`CORNER_RADIUS` h), and the side's tangent is taken over
the last h before it.
"""

from __future__ import annotations

import numpy as np

SECTION_POINTS = 150
DECK_NZ = 0.9  # outward normal within ~25° of up: deck
CORNER_RADIUS = 7.0  # mesh scales: bends tighter than this near the deck edge are the rounding
CORNER_REACH = 5.0  # mesh scales: the rounding is searched back at most this far
ANGLE_TOL = 0.01  # rad a piece may turn back in angle (mesh noise)


def resample(run: np.ndarray, n: int) -> np.ndarray:
    """(n, d) points evenly spaced by arc length along a polyline (K, d)."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(run, axis=0), axis=1))])
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, run[:, k]) for k in range(run.shape[1])], axis=1)


def clip_side(poly: np.ndarray, side: int) -> list[np.ndarray]:
    """The pieces of a polyline (K, 3) with ``side · y >= 0``, crossing points added (a
    closed polyline repeats its first point last: a piece across its seam is one)."""
    s = side * poly[:, 1]
    inside = s >= 0.0
    if inside.all():
        return [poly]
    if not inside.any():
        return []
    a, b = s[:-1], s[1:]
    cross = np.flatnonzero((a >= 0.0) != (b >= 0.0))
    t = a[cross] / (a[cross] - b[cross])
    xp = poly[cross] + t[:, None] * (poly[cross + 1] - poly[cross])
    xp[:, 1] = 0.0
    pieces = []
    # walk the crossings: an inside stretch runs from an entry crossing to an exit one
    bounds = np.concatenate([[-1], cross, [poly.shape[0] - 1]])
    for k in range(bounds.size - 1):  # per stretch between crossings (a few per polyline)
        lo, hi = bounds[k] + 1, bounds[k + 1]
        if not inside[lo]:
            continue
        body = poly[lo:hi + 1]
        head = xp[k - 1][None] if k >= 1 else np.zeros((0, 3))
        tail = xp[k][None] if k < cross.size else np.zeros((0, 3))
        pieces.append(np.vstack([head, body, tail]))
    closed = bool(np.array_equal(poly[0], poly[-1]))
    if closed and inside[0] and len(pieces) > 1:  # the seam of a loop lies inside: rejoin
        pieces[0] = np.vstack([pieces.pop(), pieces[0][1:]])
    return [p for p in pieces if p.shape[0] >= 2]


def _angle(p: np.ndarray, side: int, zc: float) -> np.ndarray:
    return np.arctan2(p[:, 2] - zc, side * p[:, 1])


def ordered_run(polylines: list[np.ndarray], side: int, zc: float) -> np.ndarray | None:
    """The side's pieces in angular order (module doc), or None if not star-shaped."""
    pieces = []
    for poly in polylines:
        for p in clip_side(poly, side):
            a = _angle(p, side, zc)
            if a[-1] < a[0]:
                p, a = p[::-1], a[::-1]
            if np.max(np.maximum.accumulate(a) - a) > ANGLE_TOL:
                return None  # turns back: a second sheet (skeg, dome, bulb)
            pieces.append((float(a[0]), float(a[-1]), p))
    if not pieces:
        return None
    pieces.sort(key=lambda t: t[0])
    for (_, e0, _), (s1, _, _) in zip(pieces[:-1], pieces[1:], strict=True):
        if s1 < e0 - ANGLE_TOL:
            return None  # two pieces cover the same angles
    run = np.vstack([p for _, _, p in pieces])
    keep = np.concatenate([[True], np.linalg.norm(np.diff(run, axis=0), axis=1) > 1e-9])
    run = run[keep]
    return run if run.shape[0] >= 4 else None


def _normals_2d(run: np.ndarray, side: int, window: int) -> tuple[np.ndarray, np.ndarray]:
    """Outward in-plane normals (n_y·side, n_z) of a run ordered keel → deck, and the
    turning angle of the tangent (rad), both from differences over ``window`` samples."""
    q = np.column_stack([side * run[:, 1], run[:, 2]])
    k = max(1, window)
    pad = np.vstack([np.repeat(q[:1], k, 0), q, np.repeat(q[-1:], k, 0)])
    t = pad[2 * k:] - pad[:-2 * k]
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    phi = np.unwrap(np.arctan2(t[:, 1], t[:, 0]))
    return np.column_stack([t[:, 1], -t[:, 0]]), phi


def cut_deck(run: np.ndarray, side: int, scale_mm: float) -> tuple[np.ndarray, np.ndarray | None]:
    """(side run to the deck edge, deck part or None) of a run sampled finely
    and evenly (a quarter of ``scale_mm``, the mesh's scale: module doc).

    The deck is the trailing stretch whose outward normal points up; before it the
    corner's rounding is dropped and the side continued along its tangent to the
    deck's height (module doc).
    """
    step = float(np.linalg.norm(np.diff(run, axis=0), axis=1).mean())
    n, phi = _normals_2d(run, side, 1)
    up = n[:, 1] > DECK_NZ
    if not up[-1]:
        return run, None
    first = run.shape[0] - int(np.argmin(up[::-1])) if not up.all() else 0
    deck = run[first:]
    if first < 8 or deck.shape[0] < 4:
        return run, None
    kappa = np.abs(np.gradient(phi, step))
    c = first
    lim = max(0, first - int(CORNER_REACH * scale_mm / step))
    while c > lim and kappa[c - 1] > 1.0 / (CORNER_RADIUS * scale_mm):  # back over the rounding
        c -= 1
    c = max(c, 4)
    d = run[c] - run[max(0, c - 4)]
    d /= max(np.linalg.norm(d), 1e-12)
    z_deck = float(np.median(deck[:, 2]))
    if d[2] <= 0.2:  # the side does not rise to the deck: no corner to restore
        return run[:first], deck
    reach = min((z_deck - run[c, 2]) / d[2], 2.0 * CORNER_REACH * scale_mm)
    if reach <= 0.0:
        return run[:c + 1], deck
    ext = run[c] + np.linspace(0.0, reach, max(2, int(reach / step)))[1:, None] * d
    return np.vstack([run[:c + 1], ext]), deck


def station_run(section, side: int, zc: float, scale_mm: float, n: int = SECTION_POINTS,
                keel_tol_mm: float = 0.0) -> np.ndarray | None:
    """(n, 3) one side of a station, keel to deck edge (module doc), or None.

    ``scale_mm``: the mesh's scale (module doc); ``keel_tol_mm``: the run must start
    within this of the centre plane (at the keel); 0 = not checked.
    """
    run = ordered_run(section.polylines, side, zc)
    if run is None:
        return None
    if keel_tol_mm > 0 and abs(run[0, 1]) > keel_tol_mm:
        return None
    length = float(np.linalg.norm(np.diff(run, axis=0), axis=1).sum())
    side_run, _ = cut_deck(resample(run, max(8, int(4.0 * length / scale_mm))), side, scale_mm)
    if side_run.shape[0] < 8:
        return None
    return resample(side_run, n)


def consistent_stations(runs: list[np.ndarray | None], tol: float = 0.05) -> np.ndarray:
    """(K,) bool: the stations whose run agrees with its neighbours'.

    A mesh hole at the turn of the bilge or the deck edge can cut a station's run
    short: skinning through it would fold the surface. A run is kept when its length
    and its end point lie within ``tol`` (of the median run length) of the running
    median of the five nearest stations.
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


def longest_block(valid: np.ndarray, max_gap: int = 2) -> np.ndarray:
    """Indices of the longest run of valid stations, bridging gaps of ``max_gap``."""
    idx = np.flatnonzero(valid)
    if idx.size == 0:
        return idx
    breaks = np.flatnonzero(np.diff(idx) > max_gap + 1)
    blocks = np.split(idx, breaks + 1)
    return max(blocks, key=len)
