"""Chord deviation on scan lines: de-noising and simplification (DESIGN §1).

For three consecutive points p_{i−1}, p_i, p_{i+1} of one scan line the chord height is
the distance of p_i from the chord p_{i−1}p_{i+1}::

    h_i = |(p_i − p_{i−1}) × (p_{i+1} − p_{i−1})| / |p_{i+1} − p_{i−1}|

The paper's formula (8) writes the chord direction as p_{i+1} − p_i; with that vector
the expression is not the distance it describes in words (it is the distance of p_{i−1}
from the line through p_i and p_{i+1}, scaled by a ratio of lengths). We implement the
distance from the chord p_{i−1}p_{i+1}, as its text describes. The heights are computed
for all lines at once: the lines are concatenated and a triple counts only where all
three entries carry the same line number.

**Noise** (the paper: h_i ≥ ε marks p_i as noise). Taken literally, a single spike of
height D also marks its two neighbours: their chords end at the spike, so they sit
δD/√(4δ² + D²) from them (about D/2 for a small spike, up to the spacing δ). We
therefore remove, in each round, only points that are

* tested: interior to their line and with a chord at most ``guard_ratio`` times the
  mean of the two segments just outside it (a spike's chord is short, two spacings,
  while a depth step between two surfaces makes a long chord and no evidence of noise;
  the guard also keeps the spike's neighbours, whose chords end at the spike, untested),
* at or above ε, and
* the local maximum of h along the line (strictly above the predecessor, at least the
  successor).

A line end (at a missing return or the edge of the field of view) has no chord; it is
tested by its distance from the line through the next two points (an extrapolation,
whose noise is about twice that of h) against ``end_factor · ε``, and must exceed the h
of its neighbour. Then h is recomputed over the survivors (a chord now bridges the
removed point) and the round repeats, up to ``max_iterations`` rounds per line set; the
line sets (rows, then columns, or two slicing directions) are processed in turn.

ε is given (``chord_tol_mm``) or estimated as ``k · σ̂`` with σ̂ = median(h)/0.6745 over
the tested points (h of pure normal noise is half-normal; the median is unmoved by a
few per cent of spikes), floored at ``tol_min_mm`` for noise-free input. The median is
taken locally, over a window of consecutive entries of each line, but not below
``floor`` × the global σ̂: range noise seen at grazing incidence has a small component
across the surface, so one scan holds regions of very different h scale (a hull's
bottom seen from a low tripod: one global ε removed 1.5 % of its true points, the
local one 0.4 %).

**Simplification** (the paper: where h_i is far below the surface tolerance, p_i adds no
shape). A point is dropped when, in *every* line set it belongs to, it is interior,
h_i < ``ratio · tol`` and the chord that would replace it is at most ``max_spacing``
long. A cylinder is straight along its axis, so requiring flatness in both crossing
directions keeps curved regions. In one pass no two neighbours (in any line set) are
dropped, which keeps chords short: the pass drops a maximal independent set of the
candidates, lowest h first (ties broken by a seeded permutation); a candidate none of
whose neighbours goes keeps its chord, so its test stays valid. Passes repeat with
recomputed heights until none drops. Line ends are never dropped (they carry the
boundary). Each drop is exact to ``ratio · tol`` against the chord at the time; later
passes may lengthen that chord, so with ``ratio × passes ≤ 1`` the accumulated
deviation along a line stays below ``tol``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.ndimage import median_filter

from ..errors import ParameterError
from .report import FilterStepReport, Timer, check_points
from .scanlines import ScanLines

#: median of |X| for X ~ N(0, 1): converts a median chord height to a noise scale
HALF_NORMAL_MEDIAN = 0.6744897501960817


class ChordHeights(NamedTuple):
    """Per entry of a line order, (M,) float64; NaN where the entry is not interior."""

    h: np.ndarray  # distance of p_i from the chord p_{i−1}p_{i+1}
    chord: np.ndarray  # |p_{i+1} − p_{i−1}|
    outer: np.ndarray  # mean length of the segments p_{i−2}p_{i−1} and p_{i+1}p_{i+2}
    interior: np.ndarray  # (M,) bool: both neighbours on the same line
    end_h: np.ndarray  # at a line end: distance from the line through the next two points


def chord_heights(P: np.ndarray, line_id: np.ndarray) -> ChordHeights:
    """Chord heights of concatenated lines (module docstring, corrected formula (8)).

    Args:
        P: (M, 3) float64 points in line order.
        line_id: (M,) line number of each entry (entries of a line are contiguous).
    """
    M = P.shape[0]
    h = np.full(M, np.nan)
    chord = np.full(M, np.nan)
    outer = np.full(M, np.nan)
    interior = np.zeros(M, dtype=bool)
    end_h = np.full(M, np.nan)
    if M < 3:
        return ChordHeights(h, chord, outer, interior, end_h)
    same = line_id[1:] == line_id[:-1]  # entries j and j+1 on one line
    interior[1:-1] = same[:-1] & same[1:]
    a, b, c = P[:-2], P[1:-1], P[2:]
    length = _norm(c - a)
    hb = _line_distance(b, a, c)
    seg = _norm(P[1:] - P[:-1])
    # outer segments of interior entry i (k = i − 1): left seg[i−2], right seg[i+1]
    left_ok = np.zeros(M - 2, dtype=bool)
    right_ok = np.zeros(M - 2, dtype=bool)
    left = np.zeros(M - 2)
    right = np.zeros(M - 2)
    left_ok[1:] = same[: M - 3]
    left[1:] = seg[: M - 3]
    right_ok[:-1] = same[2:]
    right[:-1] = seg[2:]
    n_ok = left_ok.astype(np.int64) + right_ok
    total = np.where(left_ok, left, 0.0) + np.where(right_ok, right, 0.0)
    mean_outer = np.where(n_ok > 0, total / np.maximum(n_ok, 1), np.nan)
    inner = interior[1:-1]
    h[1:-1] = np.where(inner, hb, np.nan)
    chord[1:-1] = np.where(inner, length, np.nan)
    outer[1:-1] = np.where(inner, mean_outer, np.nan)
    # line ends with two more points on the line: distance from the line through them
    first = np.ones(M, dtype=bool)
    first[1:] = ~same
    last = np.ones(M, dtype=bool)
    last[:-1] = ~same
    start = first[:-2] & same[:-1] & same[1:]  # entry k starts a line of >= 3
    stop = last[2:] & same[:-1] & same[1:]  # entry k + 2 ends a line of >= 3
    ks = np.flatnonzero(start)
    end_h[ks] = _line_distance(P[ks], P[ks + 1], P[ks + 2])
    ke = np.flatnonzero(stop) + 2
    end_h[ke] = _line_distance(P[ke], P[ke - 1], P[ke - 2])
    return ChordHeights(h, chord, outer, interior, end_h)


def _line_distance(q: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of q from the line through a and b (|a − b| = 0: distance from a).

    |(q − a) × (b − a)| / |b − a| evaluated as √(|q − a|² − ((q − a)·(b − a))² / |b − a|²)
    (the same quantity, without the cross product's temporaries)."""
    qa = q - a
    ab = b - a
    ab2 = np.einsum("ij,ij->i", ab, ab)
    qa2 = np.einsum("ij,ij->i", qa, qa)
    dot = np.einsum("ij,ij->i", qa, ab)
    proj2 = np.where(ab2 > 0, dot * dot / np.where(ab2 > 0, ab2, 1.0), 0.0)
    return np.sqrt(np.maximum(qa2 - proj2, 0.0))


def _norm(x: np.ndarray) -> np.ndarray:
    return np.sqrt(np.einsum("ij,ij->i", x, x))


def _tested(ch: ChordHeights, guard_ratio: float) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return ch.interior & (ch.chord <= guard_ratio * ch.outer)


def _alive_lines(points: np.ndarray, lines: ScanLines, alive: np.ndarray):
    entry = alive[lines.order]
    coords = lines.line_coords(points)[entry]
    return lines.order[entry], lines.line_id[entry], coords


def _check_lines(points: np.ndarray, line_sets: list[ScanLines]) -> None:
    if not line_sets:
        raise ParameterError("chord deviation needs at least one line set")
    for ls in line_sets:
        if len(ls) and (ls.order.max() >= len(points) or ls.order.min() < 0):
            raise ParameterError(f"{ls.kind} lines index past the {len(points)} points")


def estimate_chord_noise(
    points: np.ndarray, line_sets: list[ScanLines], guard_ratio: float = 5.0
) -> tuple[float, int]:
    """Robust noise scale σ̂ = median(h)/0.6745 over the tested entries, and their count."""
    pts = check_points(points)
    _check_lines(pts, line_sets)
    hs = []
    for ls in line_sets:
        ch = chord_heights(ls.line_coords(pts), ls.line_id)
        hs.append(ch.h[_tested(ch, guard_ratio)])
    h = np.concatenate(hs)
    if h.size == 0:
        return float("nan"), 0
    return float(np.median(h) / HALF_NORMAL_MEDIAN), int(h.size)


def local_noise_scale(
    points: np.ndarray, lines: ScanLines, guard_ratio: float = 5.0, window: int = 51
) -> np.ndarray:
    """(N,) noise scale per point along one line set: the running median, over ``window``
    consecutive entries, of the tested chord heights, / 0.6745 (untested entries count as
    the global median). NaN for points not in the line set or with nothing tested."""
    pts = check_points(points)
    ch = chord_heights(lines.line_coords(pts), lines.line_id)
    tested = _tested(ch, guard_ratio)
    out = np.full(pts.shape[0], np.nan)
    if not tested.any():
        return out
    filled = np.where(tested, ch.h, np.median(ch.h[tested]))
    if window > 1:
        filled = median_filter(filled, size=int(window), mode="nearest")
    out[lines.order] = filled / HALF_NORMAL_MEDIAN
    return out


def remove_chord_noise(
    points: np.ndarray,
    line_sets: list[ScanLines],
    tol_mm: float | None = None,
    k: float = 5.0,
    tol_min_mm: float = 0.05,
    guard_ratio: float = 5.0,
    max_iterations: int = 3,
    end_factor: float = 2.0,
    window: int = 51,
    floor: float = 0.5,
) -> tuple[np.ndarray, FilterStepReport]:
    """Spike removal by chord deviation (module docstring). Returns ``keep`` (N,) bool.

    ``tol_mm`` None: ε per point = max(k · σ̂_local, tol_min_mm), σ̂_local from
    :func:`local_noise_scale` over ``window`` entries of each line set (``window`` ≤ 1:
    one global σ̂ from :func:`estimate_chord_noise`)."""
    with Timer() as timer:
        pts = check_points(points)
        _check_lines(pts, line_sets)
        if tol_mm is not None and not tol_mm > 0:
            raise ParameterError(f"chord_tol_mm must be > 0, got {tol_mm}")
        if max_iterations < 1 or guard_ratio < 1 or k <= 0 or end_factor < 1 or window < 0:
            raise ParameterError(
                "chord noise: need max_iterations >= 1, guard_ratio >= 1, k > 0, "
                "end_factor >= 1, window >= 0"
            )
        sigma, n_tested = estimate_chord_noise(pts, line_sets, guard_ratio)
        keep = np.ones(pts.shape[0], dtype=bool)
        removed_by_set: list[int] = []
        eps_all: list[np.ndarray] = []
        rounds = 0
        for ls in line_sets:
            n_before = int((~keep).sum())
            if tol_mm is not None:
                eps_pt = np.full(pts.shape[0], float(tol_mm))
            elif window > 1:
                local = np.maximum(local_noise_scale(pts, ls, guard_ratio, window), floor * sigma)
                eps_pt = np.maximum(k * local, tol_min_mm)
            else:
                eps_pt = np.full(pts.shape[0], max(k * sigma, tol_min_mm) if n_tested else np.nan)
            eps_all.append(eps_pt[ls.order])
            for _ in range(max_iterations):
                idx, lid, P = _alive_lines(pts, ls, keep)
                ch = chord_heights(P, lid)
                eps = eps_pt[idx]
                h0 = np.nan_to_num(ch.h)
                same = lid[1:] == lid[:-1]
                h_prev = np.zeros_like(h0)
                h_next = np.zeros_like(h0)
                h_prev[1:] = np.where(same, h0[:-1], 0.0)
                h_next[:-1] = np.where(same, h0[1:], 0.0)
                with np.errstate(invalid="ignore"):
                    spike = (
                        _tested(ch, guard_ratio) & (ch.h >= eps) & (h0 > h_prev) & (h0 >= h_next)
                    )
                    # a line end: above end_factor·ε and above its (interior) neighbour
                    spike |= (ch.end_h >= end_factor * eps) & (
                        ch.end_h > np.maximum(h_prev, h_next)
                    )
                rounds += 1
                if not spike.any():
                    break
                keep[idx[spike]] = False
            removed_by_set.append(int((~keep).sum()) - n_before)
    eps_cat = np.concatenate(eps_all) if eps_all else np.array([np.nan])
    eps_cat = eps_cat[np.isfinite(eps_cat)]
    eps_q = np.percentile(eps_cat, [5, 50, 95]) if eps_cat.size else np.full(3, np.nan)
    report = FilterStepReport(
        name="chord_noise",
        n_in=int(pts.shape[0]),
        n_removed=int((~keep).sum()),
        params={
            "chord_tol_mm": float(eps_q[1]),
            "chord_tol_p5_p95_mm": [float(eps_q[0]), float(eps_q[2])],
            "estimated": tol_mm is None,
            "window": window,
            "noise_scale_mm": sigma,
            "k": k,
            "guard_ratio": guard_ratio,
            "end_factor": end_factor,
            "lines": [ls.kind for ls in line_sets],
            "n_lines": [ls.n_lines for ls in line_sets],
            "n_tested": n_tested,
            "removed_by_line_set": removed_by_set,
            "rounds": rounds,
        },
        seconds=timer.seconds,
    )
    return keep, report


def _independent_set(
    cand: np.ndarray, prio: np.ndarray, pairs: list[tuple[np.ndarray, np.ndarray]]
) -> np.ndarray:
    """A maximal set of candidates no two of which are neighbours (Luby-style rounds:
    take the active candidates of lowest priority among their active neighbours, then
    retire their neighbours; repeat until none is active)."""
    active = cand.copy()
    chosen = np.zeros_like(cand)
    while active.any():
        pick = active.copy()
        for a, b in pairs:
            pick[b[active[a] & (prio[a] < prio[b])]] = False
            pick[a[active[b] & (prio[b] < prio[a])]] = False
        chosen |= pick
        active &= ~pick
        for a, b in pairs:
            active[b[pick[a]]] = False
            active[a[pick[b]]] = False
    return chosen


def simplify_chord(
    points: np.ndarray,
    line_sets: list[ScanLines],
    tol_mm: float,
    ratio: float = 0.2,
    max_spacing_mm: float = np.inf,
    max_passes: int = 6,
    seed: int = 0,
) -> tuple[np.ndarray, FilterStepReport]:
    """Chord-height simplification (module docstring). Returns ``keep`` (N,) bool."""
    with Timer() as timer:
        pts = check_points(points)
        _check_lines(pts, line_sets)
        if not (tol_mm > 0 and 0 < ratio <= 1 and max_spacing_mm > 0 and max_passes >= 1):
            raise ParameterError(
                f"simplify: need tol_mm > 0, 0 < ratio <= 1, max_spacing_mm > 0, max_passes >= 1; "
                f"got {tol_mm}, {ratio}, {max_spacing_mm}, {max_passes}"
            )
        n = pts.shape[0]
        thr = ratio * tol_mm
        keep = np.ones(n, dtype=bool)
        tiebreak = np.random.default_rng(seed).permutation(n)
        dropped_per_pass: list[int] = []
        for _ in range(max_passes):
            cand = keep.copy()
            key = np.zeros(n)
            alive_sets = []
            for ls in line_sets:
                idx, lid, P = _alive_lines(pts, ls, keep)
                ch = chord_heights(P, lid)
                with np.errstate(invalid="ignore"):
                    ok = ch.interior & (ch.h < thr) & (ch.chord <= max_spacing_mm)
                cand[idx[~ok]] = False
                np.maximum.at(key, idx, np.nan_to_num(ch.h))
                alive_sets.append((idx, lid))
            if not cand.any():
                break
            prio = np.empty(n, dtype=np.int64)
            prio[np.lexsort((tiebreak, key))] = np.arange(n)
            pairs = []
            for idx, lid in alive_sets:
                same = lid[1:] == lid[:-1]
                pairs.append((idx[:-1][same], idx[1:][same]))
            drop = _independent_set(cand, prio, pairs)
            n_drop = int(drop.sum())
            if n_drop == 0:
                break
            keep &= ~drop
            dropped_per_pass.append(n_drop)
    report = FilterStepReport(
        name="chord_simplify",
        n_in=int(n),
        n_removed=int((~keep).sum()),
        params={
            "simplify_tol_mm": tol_mm,
            "ratio": ratio,
            "threshold_mm": thr,
            "max_spacing_mm": float(max_spacing_mm),
            "lines": [ls.kind for ls in line_sets],
            "dropped_per_pass": dropped_per_pass,
            "reduction": float((~keep).sum() / n),
        },
        seconds=timer.seconds,
    )
    return keep, report
