"""Hull regions: the hull's axes, the bulbous bow, and splitting a cloud into regions.

* **Axes** (:func:`detect_hull_axes`): length along the principal axis of largest
  extent; of the other two, the beam is the axis of mirror symmetry (the median
  nearest-neighbour distance between a sample and its mirror image across the plane
  through the centroid normal to the axis is the smaller), the remaining one is up.
  Up points to the wider end of the cross-section (the mean over stations of the
  half-breadth in the top fifth of the depth against the bottom fifth): a hull narrows
  towards the keel, whether or not its deck is closed. Hints override each choice.
* **Bulb** (:func:`detect_bulb`): the stem contour f(z) = the forward-most x in each
  height bin (the bow towards +x of the hull frame). A bulbous bow is a forward
  protrusion of that contour below the waterline: a peak of f whose topographic
  prominence (``scipy.signal.find_peaks``: the drop to the higher of the two lowest
  points on either side before the contour rises above the peak) exceeds a fraction
  of the length. On the KCS the bulb nose sits 235 mm (3 % L) ahead of the neck, on
  the KVLCC2 130 mm (2.3 % L); the Wigley's stem is a vertical line. Both ends are
  tried unless the bow is given; the more prominent wins. Extent: the bulb lies ahead
  of the neck's x and below the neck's height (the brief's "x > x0 and z < z0").
* **Regions** (:func:`split_hull`): named half-space intersections (planes) and boxes,
  first match wins; the rest is ``"hull"``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import find_peaks
from scipy.spatial import cKDTree

from ..errors import FittingError, ParameterError
from ..filtering.report import check_points
from ..types import Mesh, invert_rigid, transform_points


@dataclass(frozen=True, eq=False)
class HullFrame:
    """``T_world_hull`` (4, 4): hull frame (x along the length, y across, z up; origin
    at the bounding-box centre in that frame) → world; extents in mm."""

    T_world_hull: np.ndarray
    length_mm: float
    beam_mm: float
    depth_mm: float


@dataclass(frozen=True, eq=False)
class Bulb:
    """A detected bulbous bow, in the hull frame (bow towards +x or -x: ``bow_sign``).

    ``x_range_mm``, ``z_range_mm``: (2,) the bulb ahead of the neck (x: the neck's, then
    the nose's bow-signed x; z: from the points more than 5 % of the protrusion ahead of
    the neck); ``half_breadth_mm``:
    its largest |y − y_centre|; ``prominence_mm``: how far the nose stands ahead of the
    neck; ``neck_x_mm``, ``neck_z_mm``: the split (x beyond x0 = neck_x, z below z0)."""

    bow_sign: int
    x_range_mm: np.ndarray
    z_range_mm: np.ndarray
    half_breadth_mm: float
    prominence_mm: float
    neck_x_mm: float
    neck_z_mm: float
    nose_z_mm: float


def sample_mesh(mesh: Mesh, n: int = 200_000, seed: int = 0) -> np.ndarray:
    """(n, 3) points uniform on the mesh surface (area-weighted, seeded)."""
    V, F = np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.triangles)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    if not area.sum() > 0:
        raise ParameterError("mesh has no area to sample")
    rng = np.random.default_rng(seed)
    tri = rng.choice(F.shape[0], int(n), p=area / area.sum())
    u, v = rng.random(int(n)), rng.random(int(n))
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    return a[tri] + u[:, None] * (b[tri] - a[tri]) + v[:, None] * (c[tri] - a[tri])


def _as_points(points_or_mesh, n_sample: int, seed: int) -> np.ndarray:
    if isinstance(points_or_mesh, Mesh):
        return sample_mesh(points_or_mesh, n_sample, seed)
    return check_points(points_or_mesh, min_points=100)


def _mirror_residual(P: np.ndarray, axis: np.ndarray, centre: np.ndarray) -> float:
    d = (P - centre) @ axis
    Q = P - 2.0 * np.outer(d, axis)
    return float(np.median(cKDTree(P).query(Q)[0]))


def _unit(v, what):
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,) or not np.isfinite(a).all() or np.linalg.norm(a) == 0:
        raise ParameterError(f"{what} must be a finite non-zero 3-vector, got {v!r}")
    return a / np.linalg.norm(a)


def _min_area_angle(uv: np.ndarray, max_deg: float = 8.0, step_deg: float = 0.02) -> float:
    """Rotation (rad) in [-max, max] that minimises the bounding-box area of 2-D points
    (evaluated on their convex hull; the calipers' angle grid is fine enough)."""
    from scipy.spatial import ConvexHull

    h = uv[ConvexHull(uv).vertices]
    ang = np.radians(np.arange(-max_deg, max_deg + 0.5 * step_deg, step_deg))
    c, s = np.cos(ang)[:, None], np.sin(ang)[:, None]
    a = c * h[None, :, 0] + s * h[None, :, 1]
    b = -s * h[None, :, 0] + c * h[None, :, 1]
    area = np.ptp(a, axis=1) * np.ptp(b, axis=1)
    return float(ang[int(np.argmin(area))])


def _square_up(q: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Refine trim (about y) and heel (about x) so that the profile (x, z) and the
    cross-section (y, z) have minimal bounding rectangles: keel, deck and the flat of
    the side line up with the axes (the principal axes tilt with the hull's fore-aft
    asymmetry, 0.75 deg on the KCS)."""
    for i, j in ((0, 2), (1, 2)):  # trim, then heel
        loc = q @ R
        t = _min_area_angle(loc[:, [i, j]])
        ci, cj = np.cos(t), np.sin(t)
        ei, ej = R[:, i].copy(), R[:, j].copy()
        R[:, i], R[:, j] = ci * ei + cj * ej, -cj * ei + ci * ej
    return R


def detect_hull_axes(points_or_mesh, *, up_hint=None, length_hint=None, bow_hint=None,
                     n_sample: int = 100_000, seed: int = 0) -> HullFrame:
    """The hull frame of a cloud or mesh (module doc). ``bow_hint``: a world direction
    the frame's +x should point along (else the sign of the principal axis is kept with
    its largest world component positive)."""
    P = _as_points(points_or_mesh, n_sample, seed)
    rng = np.random.default_rng(seed)
    S = P if P.shape[0] <= 20_000 else P[rng.choice(P.shape[0], 20_000, replace=False)]
    c = P.mean(axis=0)
    _, vec = np.linalg.eigh(np.cov((P - c).T))
    ext = np.ptp((P - c) @ vec, axis=0)
    order = np.argsort(-ext)
    ex = _unit(length_hint, "length_hint") if length_hint is not None else vec[:, order[0]]
    if up_hint is not None:
        ez = _unit(up_hint, "up_hint")
        ez = ez - (ez @ ex) * ex
        ez /= np.linalg.norm(ez)
    else:
        a, b = vec[:, order[1]], vec[:, order[2]]
        a, b = a - (a @ ex) * ex, b - (b @ ex) * ex
        a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
        beam = a if _mirror_residual(S, a, c) <= _mirror_residual(S, b, c) else b
        ez = b if beam is a else a
        # up: the wider end of the cross-section
        q = P - c
        x, y, z = q @ ex, q @ beam, q @ ez
        zl, zh = np.quantile(z, [0.02, 0.98])
        xb = np.clip(((x - x.min()) / (np.ptp(x) + 1e-12) * 40).astype(int), 0, 39)
        y0 = np.median(y)

        def mean_width(sel):
            w = np.zeros(40)
            np.maximum.at(w, xb[sel], np.abs(y[sel] - y0))
            return float(w[w > 0].mean()) if (w > 0).any() else 0.0

        top = mean_width(z > zh - 0.2 * (zh - zl))
        bottom = mean_width(z < zl + 0.2 * (zh - zl))
        if bottom > top:
            ez = -ez
    if bow_hint is not None:
        if ex @ _unit(bow_hint, "bow_hint") < 0:
            ex = -ex
    elif ex[int(np.argmax(np.abs(ex)))] < 0:
        ex = -ex
    ey = np.cross(ez, ex)
    R = np.stack([ex, ey, ez], axis=1)
    if up_hint is None and length_hint is None:
        R = _square_up(P - c, R)
    q = (P - c) @ R
    lo, hi = q.min(axis=0), q.max(axis=0)
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = c + R @ (0.5 * (lo + hi))
    return HullFrame(T, float(hi[0] - lo[0]), float(hi[1] - lo[1]), float(hi[2] - lo[2]))


def stem_profile(q: np.ndarray, bow_sign: int, n_bins: int) -> tuple[np.ndarray, np.ndarray]:
    """Bin centres (B,) in z and the forward-most ``bow_sign · x`` per bin (NaN if empty)."""
    z = q[:, 2]
    edges = np.linspace(z.min(), z.max(), n_bins + 1)
    ib = np.clip(np.searchsorted(edges, z, side="right") - 1, 0, n_bins - 1)
    f = np.full(n_bins, -np.inf)
    np.maximum.at(f, ib, bow_sign * q[:, 0])
    f[~np.isfinite(f)] = np.nan
    return 0.5 * (edges[:-1] + edges[1:]), f


def detect_bulb(points_or_mesh, frame: HullFrame | None = None, *, bow_sign: int | None = None,
                waterline_z_mm: float | None = None, min_prominence: float = 0.01,
                n_bins: int = 60, n_sample: int = 300_000, seed: int = 0) -> Bulb | None:
    """The bulbous bow of a hull, or None (module doc).

    Args:
        points_or_mesh: (N, 3) points or a :class:`Mesh` (sampled), world frame.
        frame: the hull frame (default :func:`detect_hull_axes`).
        bow_sign: +1 / -1 if the bow is known to lie towards +x / -x of the frame.
        waterline_z_mm: the design waterline in the hull frame (default: the top 15 %
            of the depth is taken as above it); only peaks below it count.
        min_prominence: least protrusion as a fraction of the length.
        n_bins: height bins of the stem contour.
    """
    P = _as_points(points_or_mesh, n_sample, seed)
    frame = detect_hull_axes(P) if frame is None else frame
    q = transform_points(invert_rigid(frame.T_world_hull), P)
    if bow_sign not in (None, 1, -1):
        raise ParameterError(f"bow_sign must be +1, -1 or None, got {bow_sign!r}")
    z_top = float(q[:, 2].max()) - 0.15 * frame.depth_mm if waterline_z_mm is None else float(waterline_z_mm)
    best = None
    below = q[:, 2] < z_top
    for sign in ([bow_sign] if bow_sign else [1, -1]):  # per end
        zc, f = stem_profile(q[below], sign, int(n_bins))
        # the hull body: the run of bins whose forward-most point is near the bow
        # (bins holding only appendages far aft, e.g. a rudder stock, end it)
        valid = np.isfinite(f) & (f > np.nanmax(f) - 0.25 * frame.length_mm)
        if valid.sum() < 5:
            raise FittingError("bulb detection: too few height bins with points")
        top = int(np.nanargmax(np.where(valid, f, np.nan)))
        lo_i, hi_i = top, top
        while lo_i > 0 and valid[lo_i - 1]:
            lo_i -= 1
        while hi_i < valid.size - 1 and valid[hi_i + 1]:
            hi_i += 1
        zc, fz = zc[lo_i:hi_i + 1], f[lo_i:hi_i + 1]
        peaks, props = find_peaks(fz, prominence=min_prominence * frame.length_mm)
        for j, pk in enumerate(peaks.tolist()):  # per candidate peak
            above = slice(pk, int(props["right_bases"][j]) + 1)
            k_neck = pk + int(np.argmin(fz[above]))
            neck_x, neck_z = float(fz[k_neck]), float(zc[k_neck])
            prom = float(fz[pk] - neck_x)
            if k_neck == pk or prom < min_prominence * frame.length_mm:
                continue
            if best is None or prom > best[0]:
                best = (prom, sign, pk, neck_x, neck_z, zc, fz)
    if best is None:
        return None
    prom, sign, pk, neck_x, neck_z, zc, fz = best
    # points clearly ahead of the neck (5 % of the protrusion: the stem itself runs at
    # the neck's x all the way down on a plumb-stemmed hull)
    sel = (sign * q[:, 0] > neck_x + 0.05 * prom) & (q[:, 2] < neck_z)
    if not sel.any():
        return None
    xs = sign * q[sel, 0]
    y0 = float(np.median(q[:, 1]))
    return Bulb(
        bow_sign=int(sign),
        x_range_mm=np.array([neck_x, float(xs.max())]),
        z_range_mm=np.array([float(q[sel, 2].min()), neck_z]),
        half_breadth_mm=float(np.abs(q[sel, 1] - y0).max()),
        prominence_mm=prom,
        neck_x_mm=neck_x,
        neck_z_mm=neck_z,
        nose_z_mm=float(zc[pk]),
    )


@dataclass(frozen=True, eq=False)
class HullSplit:
    """Per point its region index into ``names`` (the last name is the rest, "hull")."""

    labels: np.ndarray
    names: tuple[str, ...]

    def indices(self, name: str) -> np.ndarray:
        return np.flatnonzero(self.labels == self.names.index(name))


def split_hull(points: np.ndarray, *, planes: dict | None = None, boxes: dict | None = None,
               T_world_hull: np.ndarray | None = None) -> HullSplit:
    """Split points into named regions (module doc).

    Args:
        points: (N, 3) world points (mesh vertices or triangle centroids for a mesh).
        planes: name → list of ``(normal (3,), offset)``: the region where
            ``normal · p > offset`` for every pair (half-space intersection), e.g. the
            bulb ``[((1, 0, 0), x0), ((0, 0, -1), -z0)]`` for x > x0 and z < z0.
        boxes: name → ``(lo (3,), hi (3,))`` axis-aligned boxes.
        T_world_hull: if given, planes and boxes are in the hull frame.
    """
    P = check_points(points, min_points=1)
    if T_world_hull is not None:
        P = transform_points(invert_rigid(np.asarray(T_world_hull, dtype=np.float64)), P)
    regions = []
    for name, pl in (planes or {}).items():
        m = np.ones(P.shape[0], dtype=bool)
        for normal, offset in pl:
            n = np.asarray(normal, dtype=np.float64).reshape(-1)
            if n.shape != (3,) or not np.isfinite(n).all() or not np.isfinite(offset):
                raise ParameterError(f"region {name!r}: bad plane {normal!r}, {offset!r}")
            m &= P @ n > float(offset)
        regions.append((str(name), m))
    for name, (lo, hi) in (boxes or {}).items():
        lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
        if lo.shape != (3,) or hi.shape != (3,) or not (lo <= hi).all():
            raise ParameterError(f"region {name!r}: a box needs lo <= hi (3,) each")
        regions.append((str(name), np.all((P >= lo) & (P <= hi), axis=1)))
    names = tuple(n for n, _ in regions) + ("hull",)
    if len(set(names)) != len(names):
        raise ParameterError(f"region names must be unique and not 'hull': {names}")
    labels = np.full(P.shape[0], len(regions), dtype=np.int64)
    for i in range(len(regions) - 1, -1, -1):  # first match wins
        labels[regions[i][1]] = i
    return HullSplit(labels, names)
