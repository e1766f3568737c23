"""Scan lines: the ordered point sequences the chord deviation method works on.

The paper's chord test (DESIGN §1) needs three *consecutive* points of one scan line.
Two sources of order:

* **Structured views** (E57 grids, range images, ``View.row`` / ``View.col``): a line is
  one row ordered by column (or one column ordered by row). The line breaks where the
  index jumps by more than ``max_gap`` (missing returns), so a chord never spans a hole.
* **Unordered clouds, lines built by slicing**: the cloud is cut into parallel slabs of
  thickness ``t`` (about the point spacing across the slabs) perpendicular to a
  direction ``d`` that lies in the surface (default: the direction the estimated
  normals least point along, :func:`slicing_axes`; for a patch-like view, its axis of
  largest extent). Within a slab, points are linked into pieces (connected components
  of a k-nearest-neighbour graph cut at a link radius), so two surfaces seen one behind
  the other make two lines. Each piece's points are moved onto the slab's mid-plane,
  sliding within their tangent planes (so neither the zig-zag across the slab nor the
  surface's slope across it counts as chord height), and sorted along the piece's
  principal in-plane direction (the major axis of the 2x2 covariance,
  θ = ½ atan2(2c_uv, c_uu − c_vv)). Slicing along the two directions that lie in the
  surface gives two crossing line sets, like rows and columns.

  Limits: a piece whose section folds back on itself (more than 180° of arc)
  interleaves its two branches, which the chord guard in :mod:`.chord` mostly leaves
  untested; near a silhouette, where the surface turns parallel to ``d``, the slide is
  capped and some slope error remains; a point displaced *along* the surface (an
  outlier on a grazing ray) is, without the scan order, a good surface point. Use the
  structured lines whenever the input has them.

A :class:`ScanLines` is an index order plus a line number per entry; every point appears
at most once per line set. Filters keep a line set for the original cloud and
:meth:`ScanLines.restrict` it to the surviving points, so a chord bridges a removed
point instead of breaking the line there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from ..errors import ParameterError
from .normals import estimate_normals
from .report import check_points
from .spacing import estimate_spacing


@dataclass(frozen=True, eq=False)
class ScanLines:
    """Points arranged as scan lines.

    Attributes:
        order: (M,) int64 point indices, line after line, each line in scan order.
        line_id: (M,) int64 non-decreasing line number of each entry.
        kind: "rows", "cols" or "sliced".
        coords: (M, 3) float64 coordinates to measure chords on (the slab-projected
            points of sliced lines) or None for the points themselves.
    """

    order: np.ndarray
    line_id: np.ndarray
    kind: str
    coords: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.order.shape[0])

    @property
    def n_lines(self) -> int:
        return int(np.unique(self.line_id).size)

    def restrict(self, keep: np.ndarray) -> ScanLines:
        """The same lines over ``points[keep]`` (keep: (N,) bool), indices renumbered."""
        keep = np.asarray(keep, dtype=bool)
        new_index = np.cumsum(keep) - 1
        entry = keep[self.order]
        return ScanLines(
            order=new_index[self.order[entry]],
            line_id=self.line_id[entry],
            kind=self.kind,
            coords=None if self.coords is None else self.coords[entry],
        )

    def line_coords(self, points: np.ndarray) -> np.ndarray:
        """(M, 3) coordinates in line order."""
        return points[self.order] if self.coords is None else self.coords


def structured_lines(
    row: np.ndarray, col: np.ndarray, along: str = "rows", max_gap: int = 1
) -> ScanLines:
    """Lines of a structured scan: each row ordered by column (``along="rows"``) or each
    column ordered by row (``along="cols"``), broken where the index jumps by more than
    ``max_gap`` (missing returns). Duplicate (row, col) pairs raise ParameterError."""
    if along not in ("rows", "cols"):
        raise ParameterError(f"along must be 'rows' or 'cols', got {along!r}")
    row = np.asarray(row, dtype=np.int64)
    col = np.asarray(col, dtype=np.int64)
    if row.shape != col.shape or row.ndim != 1:
        raise ParameterError(
            f"row and col must be (N,) arrays of one length, got {row.shape}, {col.shape}"
        )
    if max_gap < 1:
        raise ParameterError(f"max_gap must be >= 1, got {max_gap}")
    major, minor = (row, col) if along == "rows" else (col, row)
    order = np.lexsort((minor, major))
    maj, mnr = major[order], minor[order]
    same = maj[1:] == maj[:-1]
    step = mnr[1:] - mnr[:-1]
    if (same & (step == 0)).any():
        raise ParameterError(
            f"structured view has {int((same & (step == 0)).sum())} duplicate (row, col) cells"
        )
    new_line = np.ones(order.shape[0], dtype=bool)
    new_line[1:] = ~same | (step > max_gap)
    return ScanLines(order=order.astype(np.int64), line_id=np.cumsum(new_line) - 1, kind=along)


def slicing_axes(
    points: np.ndarray, sample: int = 20_000, k: int = 10, seed: int = 0
) -> np.ndarray:
    """(3, 3) rows = directions ordered from most to least perpendicular to the surface.

    Slabs must cut *across* the surface, so a slicing direction should lie in it. The
    principal axes of the points are not enough (a wall behind an object makes depth an
    axis of large extent); we take the eigenvectors of the normal scatter matrix
    Σ n nᵀ, ascending: the first two are the directions the normals least point along.
    Normals are PCA normals of a seeded sample of at most ``sample`` points (k neighbours).
    """
    pts = check_points(points, min_points=3)
    k = min(k, pts.shape[0])
    rng = np.random.default_rng(seed)
    idx = (
        rng.choice(pts.shape[0], sample, replace=False)
        if pts.shape[0] > sample
        else np.arange(pts.shape[0])
    )
    _, nb = cKDTree(pts).query(pts[idx], k=k)
    Q = pts[nb] - pts[nb].mean(axis=1, keepdims=True)
    _, vecs = np.linalg.eigh(np.einsum("sij,sik->sjk", Q, Q))
    normals = vecs[:, :, 0]
    _, axes = np.linalg.eigh(normals.T @ normals)
    return axes.T.copy()


def sliced_lines(
    points: np.ndarray,
    thickness_mm: float,
    direction: np.ndarray | None = None,
    link_radius_mm: float | None = None,
    min_piece: int = 4,
    normals: np.ndarray | None = None,
) -> ScanLines:
    """Lines built by slicing (module docstring): slabs of ``thickness_mm`` perpendicular
    to ``direction`` (default: the first of :func:`slicing_axes`).

    Within a slab, points closer than ``link_radius_mm`` (default: the larger of 5 ×
    thickness and 3 × the median distance to the 6th neighbour in the slab) are linked
    into pieces (connected components of the k-nearest-neighbour graph, k = 6), so
    a sphere in front of a wall gives two lines, not one that zig-zags between them.
    Pieces of fewer than ``min_piece`` points (a spike far off its surface, a stray
    point) join the piece of their nearest point in the slab, so that they are tested
    against the surface they stand off. Each piece is projected onto its slab's
    mid-plane and sorted along its own principal in-plane direction.

    The move onto the mid-plane slides each point within its tangent plane, along
    w = d_t / |d_t|² with d_t = d − (d·n) n (so w·d = 1 and w ⟂ n): the point lands on
    the section of the surface by the mid-plane, its offset along the normal (the noise
    the chord measures) unchanged. A plain projection along d would add the surface's
    slope times the offset inside the slab (up to ``a · t / 2``) to every chord height.
    Where the surface is nearly perpendicular to d (|d·n| > 0.9) the slide is capped
    at |w| ≤ 1/(1 − 0.9²). ``normals`` (N, 3) default to PCA normals (k = 20).
    """
    pts = check_points(points)
    if not np.isfinite(thickness_mm) or thickness_mm <= 0:
        raise ParameterError(f"slice thickness must be > 0 mm, got {thickness_mm}")
    d = slicing_axes(pts)[0] if direction is None else np.asarray(direction, dtype=np.float64)
    if d.shape != (3,) or np.linalg.norm(d) < 1e-12:
        raise ParameterError(f"slice direction must be a non-zero 3-vector, got {direction!r}")
    d = d / np.linalg.norm(d)
    radius = None if link_radius_mm is None else float(link_radius_mm)
    if radius is not None and not radius > 0:
        raise ParameterError(f"link radius must be > 0 mm, got {link_radius_mm}")
    # in-plane orthonormal basis e1, e2 (perpendicular to d)
    helper = np.eye(3)[int(np.argmin(np.abs(d)))]
    e1 = np.cross(d, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    X = pts - pts.mean(axis=0)
    s = X @ d
    s0 = s.min()
    n_slabs_f = (s.max() - s0) / thickness_mm
    if n_slabs_f > 1e7:
        raise ParameterError(f"slice thickness {thickness_mm} mm gives {n_slabs_f:.3g} slabs")
    slab = np.floor((s - s0) / thickness_mm).astype(np.int64)
    u, v = X @ e1, X @ e2
    if normals is None:
        normals = estimate_normals(pts, k=20)
    elif normals.shape != pts.shape:
        raise ParameterError(f"normals have shape {normals.shape}, points {pts.shape}")
    group = _slab_pieces(u, v, slab, radius, min_piece, thickness_mm)
    theta = _principal_angle(u, v, group)
    t = u * np.cos(theta[group]) + v * np.sin(theta[group])
    order = np.lexsort((t, group))
    g = group[order]
    new_line = np.ones(order.shape[0], dtype=bool)
    new_line[1:] = g[1:] != g[:-1]
    n_o = normals[order]
    dn = n_o @ d
    d_t = d[None, :] - dn[:, None] * n_o
    w = d_t / np.maximum(1.0 - dn * dn, 1.0 - 0.9**2)[:, None]
    mid = s0 + (slab[order] + 0.5) * thickness_mm
    coords = pts[order] - (s[order] - mid)[:, None] * w
    return ScanLines(
        order=order.astype(np.int64), line_id=np.cumsum(new_line) - 1, kind="sliced", coords=coords
    )


def _slab_pieces(
    u: np.ndarray,
    v: np.ndarray,
    slab: np.ndarray,
    radius: float | None,
    min_piece: int,
    thickness: float,
) -> np.ndarray:
    """(N,) dense group number of (slab, piece) for each point (see :func:`sliced_lines`)."""
    n = u.shape[0]
    span = max(float(np.ptp(u)), float(np.ptp(v)), 1.0)
    # slabs stacked far apart on a third axis: a neighbour search never crosses slabs
    Y = np.column_stack([u, v, slab * (20.0 * span)])
    tree = cKDTree(Y)
    k = min(7, n)
    dist, nb = tree.query(Y, k=k)
    if radius is None:
        # anisotropic sampling (grazing incidence) spaces a slab's points far wider than
        # the cloud's median spacing: take the wider of 5 slab thicknesses and 3 median
        # distances to the 6th neighbour within the slab
        far = dist[:, -1][np.isfinite(dist[:, -1]) & (dist[:, -1] < 5.0 * span)]
        radius = max(5.0 * thickness, 3.0 * float(np.median(far)) if far.size else 0.0)
    link = np.isfinite(dist) & (dist <= radius)
    rows = np.repeat(np.arange(n), k)[link.ravel()]
    graph = coo_matrix(
        (np.ones(rows.size, dtype=np.int8), (rows, nb.ravel()[link.ravel()])), shape=(n, n)
    )
    _, comp = connected_components(graph, directed=False)
    size = np.bincount(comp)
    small = size[comp] < min_piece
    if small.any() and (~small).any():
        big_tree = cKDTree(Y[~small])
        _, j = big_tree.query(Y[small], k=1)
        big_index = np.flatnonzero(~small)[j]
        same_slab = slab[big_index] == slab[small]
        comp_small = comp[small]
        comp_small[same_slab] = comp[big_index[same_slab]]
        comp[small] = comp_small
    _, group = np.unique(comp, return_inverse=True)
    return group.astype(np.int64)


def _principal_angle(u: np.ndarray, v: np.ndarray, group: np.ndarray) -> np.ndarray:
    """Per group, the angle of the major axis of the 2x2 covariance of (u, v):
    θ = ½ atan2(2 c_uv, c_uu − c_vv)."""
    n_group = int(group.max()) + 1
    cnt = np.maximum(np.bincount(group, minlength=n_group).astype(np.float64), 1.0)
    du = u - (np.bincount(group, u, n_group) / cnt)[group]
    dv = v - (np.bincount(group, v, n_group) / cnt)[group]
    cuu = np.bincount(group, du * du, n_group)
    cvv = np.bincount(group, dv * dv, n_group)
    cuv = np.bincount(group, du * dv, n_group)
    return 0.5 * np.arctan2(2.0 * cuv, cuu - cvv)


def directional_spacing(
    points: np.ndarray, direction: np.ndarray, sample: int = 20_000, k: int = 12, seed: int = 0
) -> float:
    """Median distance to the nearest neighbour lying within 30° of ±``direction``.

    A scan seen at grazing incidence is sampled anisotropically (rows far apart, points
    in a row close): a slab should be as thick as the spacing *across* it, so that it
    holds about one row. NaN if no sampled point has a neighbour in the cone."""
    pts = check_points(points, min_points=2)
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    rng = np.random.default_rng(seed)
    n = pts.shape[0]
    idx = rng.choice(n, sample, replace=False) if n > sample else np.arange(n)
    dist, nb = cKDTree(pts).query(pts[idx], k=min(k + 1, n))
    off = pts[nb[:, 1:]] - pts[idx, None, :]
    r = dist[:, 1:]
    in_cone = (np.abs(off @ d) >= np.cos(np.radians(30.0)) * r) & (r > 0)
    nearest = np.where(in_cone, r, np.inf).min(axis=1)
    nearest = nearest[np.isfinite(nearest)]
    return float(np.median(nearest)) if nearest.size else float("nan")


def sliced_line_sets(
    points: np.ndarray,
    thickness_mm: float | None = None,
    n_directions: int = 2,
    normals: np.ndarray | None = None,
) -> list[ScanLines]:
    """Crossing line sets: slabs perpendicular to each of the first ``n_directions`` of
    :func:`slicing_axes` (the directions that lie in the surface). ``thickness_mm`` None:
    per direction, :func:`directional_spacing` (at least the median spacing)."""
    if n_directions not in (1, 2):
        raise ParameterError(f"n_directions must be 1 or 2, got {n_directions}")
    pts = check_points(points, min_points=3)
    axes = slicing_axes(pts)
    if normals is None:
        normals = estimate_normals(pts, k=20)
    iso = estimate_spacing(pts) if thickness_mm is None else float(thickness_mm)
    out = []
    for i in range(n_directions):
        t = thickness_mm
        if t is None:
            along = directional_spacing(pts, axes[i])
            t = max(iso, along) if np.isfinite(along) else iso
        out.append(sliced_lines(pts, t, axes[i], normals=normals))
    return out
