"""Per-view preparation: spacing, voxel pyramid, oriented normals, FPFH.

Everything a pair registration needs from one view is computed once here
(:func:`prepare_view`) and carried as plain arrays in :class:`PreparedView`, so the
service can compute it on one worker and ship it (``to_npz`` / ``from_npz``) to the
workers that register pairs.

Scales are **derived from the data**, never tuned per data set:

* ``spacing_mm``: median nearest-neighbour distance of the raw view;
* the coarse voxel (:func:`choose_voxel_size`) is the edge that leaves about
  ``coarse_points`` occupied voxels per view (occupied voxels ~ area / voxel^2, solved
  from a trial count), at least 3 spacings; the fine voxel leaves about
  ``fine_points``, at least 1.5 spacings (voxel centroids average the scanner noise);
* normal radius 2.5 voxels, FPFH radius 5 voxels (Rusu, Blodow & Beetz 2009, the
  usual 2x / 5x of the Open3D global registration tutorial).

Normals are oriented consistently (FPFH depends on their sign): towards the scanner
when its position in the view's frame is known (:func:`.scanner.scanner_position`:
``meta["scanner_position_mm"]``, the alias ``meta["viewpoint_mm"]``, or the frame
origin of a structured view that passes the spherical-grid test), on every level:
the outward normal, reliably (``oriented_by = "scanner"``, :attr:`PreparedView.signed`);
else from the view's own normals if it has them, else by consistent tangent-plane
propagation (Hoppe et al. 1992, Open3D ``orient_normals_consistent_tangent_plane``)
with the global sign chosen so that most normals point away from the view's centroid
(outward on the closed or convex objects we scan). These two are guesses: finer
levels copy the orientation of the nearest coarse normal, and the pair and joint
steps compare such normals without their sign.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import open3d as o3d
from scipy.spatial import cKDTree

from ..errors import ParameterError
from ..types import View
from .parallel import map_ordered
from .quadric import roughness
from .scanner import scanner_position

#: minimum points a view must keep after thinning to be registered at all
MIN_POINTS = 30


def _as_points(points: np.ndarray, name: str = "points") -> np.ndarray:
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ParameterError(f"{name} must be (N, 3), got {p.shape}")
    if p.shape[0] < MIN_POINTS:
        raise ParameterError(f"{name}: {p.shape[0]} points, need at least {MIN_POINTS}")
    if not np.all(np.isfinite(p)):
        raise ParameterError(f"{name} contains NaN or infinite coordinates")
    return p


def estimate_spacing(points: np.ndarray, sample: int = 4000, seed: int = 0) -> float:
    """Median nearest-neighbour distance (mm) of ``sample`` random points of the cloud."""
    p = _as_points(points)
    rng = np.random.default_rng(seed)
    idx = rng.choice(p.shape[0], size=min(sample, p.shape[0]), replace=False)
    d, _ = cKDTree(p).query(p[idx], k=2)
    s = float(np.median(d[:, 1]))
    if not s > 0:
        raise ParameterError("points coincide: the spacing is zero")
    return s


def bbox_diagonal(points: np.ndarray) -> float:
    """Length (mm) of the axis-aligned bounding box diagonal."""
    p = np.asarray(points, dtype=np.float64)
    return float(np.linalg.norm(p.max(0) - p.min(0)))


def _occupied_voxels(points: np.ndarray, voxel: float) -> int:
    ijk = np.floor((points - points.min(0)) / voxel).astype(np.int64)
    dims = ijk.max(axis=0) + 1
    key = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]  # one int64 per voxel
    return int(np.unique(key).shape[0])


def voxel_for_count(points: np.ndarray, n_target: int, min_voxel: float = 0.0) -> float:
    """Voxel edge (mm) leaving about ``n_target`` occupied voxels (surface ~ area / v^2).

    Two fixed-point steps from a trial size; clamped below by ``min_voxel``.
    """
    p = _as_points(points)
    if n_target < 10:
        raise ParameterError("n_target must be >= 10")
    rng = np.random.default_rng(0)
    sub = p if p.shape[0] <= 200_000 else p[rng.choice(p.shape[0], 200_000, replace=False)]
    v = max(bbox_diagonal(sub) / np.sqrt(n_target), 1e-9)
    for _ in range(3):
        occ = _occupied_voxels(sub, v)
        v = v * np.sqrt(occ / n_target)
    return float(max(v, min_voxel))


def choose_voxel_sizes(
    views: list[View], coarse_points: int = 2500, fine_points: int = 20000, threads: int = 1
) -> tuple[float, float]:
    """The (coarse, fine) voxel edges (mm) shared by all views: medians over views
    (each view's on one of ``threads`` threads, :func:`.parallel.map_ordered`)."""
    if not views:
        raise ParameterError("no views")

    def sizes(v: View) -> tuple[float, float]:
        s = estimate_spacing(v.points)
        return (voxel_for_count(v.points, coarse_points, 3.0 * s),
                voxel_for_count(v.points, fine_points, 1.5 * s))

    coarse, fine = zip(*map_ordered(sizes, views, threads), strict=True)
    c, f = float(np.median(coarse)), float(np.median(fine))
    return c, min(f, c / 2.0)


def choose_voxel_size(views: list[View], coarse_points: int = 2500) -> float:
    """The coarse voxel edge (mm) for the global stage, shared by all views."""
    return choose_voxel_sizes(views, coarse_points)[0]


@dataclass(frozen=True, eq=False)
class PreparedView:
    """One view thinned for registration (plain arrays, in the view's own frame).

    Attributes:
        name: the view's name.
        spacing_mm: median nearest-neighbour spacing of the raw points.
        diameter_mm: bounding-box diagonal of the raw points.
        n_raw: number of raw points.
        voxels_mm: voxel edge of each level, coarse to fine.
        points: per level (N_l, 3) float64 voxel centroids.
        normals: per level (N_l, 3) float64 unit normals, consistently oriented.
        fpfh: (N_0, 33) float64 FPFH descriptors of the coarse level.
        noise_mm: robust RMS distance of fine points from their local plane (roughness).
        oriented_by: "scanner" | "view_normals" | "propagation".
        boundary: (N_fine,) bool, fine points within 2.5 fine voxels of the scan's
            boundary (silhouettes, holes): see :func:`boundary_band`.
        scanner_mm: (3,) scanner position in the view's frame, or None (unknown).
    """

    name: str
    spacing_mm: float
    diameter_mm: float
    n_raw: int
    voxels_mm: tuple[float, ...]
    points: tuple[np.ndarray, ...]
    normals: tuple[np.ndarray, ...]
    fpfh: np.ndarray
    noise_mm: float
    oriented_by: str
    boundary: np.ndarray
    meta: dict = field(default_factory=dict)
    scanner_mm: np.ndarray | None = None

    @property
    def n_levels(self) -> int:
        return len(self.voxels_mm)

    @property
    def signed(self) -> bool:
        """The normals point towards the scanner: their sign is trustworthy."""
        return self.oriented_by == "scanner"

    @property
    def centroid(self) -> np.ndarray:
        return self.points[-1].mean(axis=0)

    def tree(self, level: int = -1) -> cKDTree:
        """k-d tree of ``points[level]`` (default the fine level), built on first use and
        kept: the pair, support and joint steps query the same levels again and again.
        Not part of the shipped arrays (``to_npz_dict``); threads that ask at once may
        each build one, identical."""
        lvl = range(self.n_levels)[level]
        cache = self._trees()
        if lvl not in cache:
            cache[lvl] = cKDTree(self.points[lvl])
        return cache[lvl]

    def _trees(self) -> dict[int, cKDTree]:
        """The cache of :meth:`tree` (frozen: the fields stay as they are)."""
        return self.__dict__.setdefault("_tree_cache", {})

    def to_npz_dict(self) -> dict[str, np.ndarray]:
        """Arrays for ``numpy.savez`` (the service ships prepared views between workers)."""
        out: dict[str, np.ndarray] = {
            "name": np.array(self.name),
            "scalars": np.array([self.spacing_mm, self.diameter_mm, self.n_raw, self.noise_mm]),
            "voxels_mm": np.array(self.voxels_mm),
            "fpfh": self.fpfh,
            "oriented_by": np.array(self.oriented_by),
            "boundary": self.boundary,
            "scanner_mm": (np.full(3, np.nan) if self.scanner_mm is None
                           else np.asarray(self.scanner_mm, dtype=np.float64)),
        }
        for i, (p, n) in enumerate(zip(self.points, self.normals, strict=True)):
            out[f"points_{i}"] = p
            out[f"normals_{i}"] = n
        return out

    @classmethod
    def from_npz_dict(cls, d) -> PreparedView:
        vox = tuple(float(x) for x in np.asarray(d["voxels_mm"]))
        s = np.asarray(d["scalars"], dtype=np.float64)
        sc = np.asarray(d["scanner_mm"], dtype=np.float64) if "scanner_mm" in d else None
        return cls(
            name=str(d["name"]),
            spacing_mm=float(s[0]),
            diameter_mm=float(s[1]),
            n_raw=int(s[2]),
            voxels_mm=vox,
            points=tuple(np.asarray(d[f"points_{i}"]) for i in range(len(vox))),
            normals=tuple(np.asarray(d[f"normals_{i}"]) for i in range(len(vox))),
            fpfh=np.asarray(d["fpfh"]),
            noise_mm=float(s[3]),
            oriented_by=str(d["oriented_by"]),
            boundary=np.asarray(d["boundary"], dtype=bool),
            scanner_mm=sc if sc is not None and np.all(np.isfinite(sc)) else None,
        )


def _pcd(points: np.ndarray, normals: np.ndarray | None = None) -> o3d.geometry.PointCloud:
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    if normals is not None:
        pc.normals = o3d.utility.Vector3dVector(normals)
    return pc


def _tcloud(points: np.ndarray, normals: np.ndarray | None = None) -> o3d.t.geometry.PointCloud:
    """Open3D's tensor cloud: its normals and their orientation give the legacy API's
    (normals to 1e-9 and up to sign; the same orientation from the same normals), the
    normals in 2/3 of the time (33 against 46 ms for 20 k points), and it releases the
    GIL, so that views prepared on threads overlap."""
    pc = o3d.t.geometry.PointCloud(o3d.core.Tensor(np.ascontiguousarray(points, np.float64)))
    if normals is not None:
        pc.point.normals = o3d.core.Tensor(np.ascontiguousarray(normals, np.float64))
    return pc


def _normals(points: np.ndarray, radius: float, legacy: bool = False) -> np.ndarray:
    """Unit normals (unoriented) over the neighbours within ``radius`` (at most 30).

    ``legacy``: Open3D's legacy API. Its normals differ from the tensor API's in the last
    bits, and FPFH histograms are not continuous in the normals (a neighbour crosses a
    bin): the coarse level, which the features are computed on, keeps them.
    """
    if legacy:
        pc = _pcd(points)
        pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius, max_nn=30))
        return np.asarray(pc.normals).copy()
    tpc = _tcloud(points)
    tpc.estimate_normals(max_nn=30, radius=radius)
    return tpc.point.normals.numpy().copy()


def _towards(pts: np.ndarray, nrm: np.ndarray, scanner: np.ndarray) -> np.ndarray:
    """Normals turned to face the scanner (the outward side of a scanned surface)."""
    return np.where((np.sum(nrm * (scanner - pts), 1) < 0)[:, None], -nrm, nrm)


def _orient_coarse(view: View, pts: np.ndarray, nrm: np.ndarray) -> tuple[np.ndarray, str]:
    """Consistently oriented coarse normals (no scanner position) and how."""
    if view.normals is not None:
        _, idx = cKDTree(view.points).query(pts, k=1)
        ref = np.asarray(view.normals, dtype=np.float64)[idx]
        return np.where((np.sum(nrm * ref, 1) < 0)[:, None], -nrm, nrm), "view_normals"
    tpc = _tcloud(pts, nrm)
    tpc.orient_normals_consistent_tangent_plane(10)
    n2 = tpc.point.normals.numpy().copy()
    if np.mean(np.sum(n2 * (pts - pts.mean(0)), 1) > 0) < 0.5:
        n2 = -n2
    return n2, "propagation"


def _fpfh(points: np.ndarray, normals: np.ndarray, radius: float) -> np.ndarray:
    # the legacy API: the tensor one's features differed on one bunny view by a bin
    feat = o3d.pipelines.registration.compute_fpfh_feature(
        _pcd(points, normals), o3d.geometry.KDTreeSearchParamHybrid(radius=radius, max_nn=100)
    )
    return np.asarray(feat.data).T.copy()


#: neighbours of a fine point in the boundary test (:func:`boundary_band`)
BAND_K = 16


def boundary_band(points: np.ndarray, normals: np.ndarray, width_mm: float, k: int = BAND_K,
                  neighbours: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """(N,) bool: points within ``width_mm`` of the cloud's boundary (silhouette, holes).

    A point is on the boundary when the centroid of its k neighbours, projected on its
    tangent plane, is shifted by more than 0.3 of their mean distance (an interior
    point is surrounded on all sides). Range data near silhouettes is the least
    reliable (grazing incidence, edge curl), and nearest-plane pairs that end on the
    other view's boundary are biased: Turk & Levoy (1994, "Zippered polygon meshes from
    range images", section 4) drop such pairs from ICP, and so does :mod:`.joint`.
    ``neighbours``: (distances, indices) of every point's k + 1 nearest points (itself
    first), if known.
    """
    kk = min(k, points.shape[0] - 1)
    if neighbours is not None and neighbours[1].shape[1] == kk + 1:
        d, idx = neighbours
    else:
        d, idx = cKDTree(points).query(points, k=kk + 1)
    shift = points[idx[:, 1:]].mean(axis=1) - points
    shift -= np.sum(shift * normals, axis=1)[:, None] * normals
    edge = np.linalg.norm(shift, axis=1) > 0.3 * d[:, 1:].mean(axis=1)
    if not edge.any():
        return edge
    dist, _ = cKDTree(points[edge]).query(points, k=1, distance_upper_bound=width_mm)
    return np.isfinite(dist)


def prepare_view(
    view: View,
    voxel_mm: float,
    fine_voxel_mm: float | None = None,
    n_levels: int = 3,
) -> PreparedView:
    """Thin one view into a voxel pyramid with oriented normals and coarse FPFH.

    Args:
        view: the scan in its own frame (mm).
        voxel_mm: the coarse voxel edge (from :func:`choose_voxel_size`).
        fine_voxel_mm: the finest level's voxel (default: voxel_mm / 4, at least
            1.5 spacings).
        n_levels: pyramid levels from coarse to fine (>= 2), geometric in between.

    Raises:
        ParameterError: bad sizes, or too few points left after thinning.
    """
    pts = _as_points(view.points, f"view {view.name!r}")
    if not (np.isfinite(voxel_mm) and voxel_mm > 0):
        raise ParameterError(f"voxel_mm must be > 0, got {voxel_mm}")
    if n_levels < 2:
        raise ParameterError("n_levels must be >= 2")
    spacing = estimate_spacing(pts)
    fine = fine_voxel_mm if fine_voxel_mm is not None else max(voxel_mm / 4.0, 1.5 * spacing)
    if not (np.isfinite(fine) and 0 < fine <= voxel_mm):
        raise ParameterError(f"fine_voxel_mm must be in (0, {voxel_mm}], got {fine}")
    voxels = tuple(float(v) for v in np.geomspace(voxel_mm, fine, n_levels))
    scanner, _ = scanner_position(view)
    full = _pcd(pts)
    lvl_pts, lvl_nrm = [], []
    how = "scanner"
    for i, v in enumerate(voxels):
        p = np.asarray(full.voxel_down_sample(v).points).copy()
        if p.shape[0] < MIN_POINTS:
            raise ParameterError(
                f"view {view.name!r}: only {p.shape[0]} points left at voxel {v:.3g} mm"
            )
        n = _normals(p, 2.5 * v, legacy=i == 0)
        if scanner is not None:
            n = _towards(p, n, scanner)
        elif i == 0:
            n, how = _orient_coarse(view, p, n)
        else:
            _, idx = cKDTree(lvl_pts[0]).query(p, k=1)
            n = np.where((np.sum(n * lvl_nrm[0][idx], 1) < 0)[:, None], -n, n)
        lvl_pts.append(p)
        lvl_nrm.append(n)
    fpfh = _fpfh(lvl_pts[0], lvl_nrm[0], 5.0 * voxels[0])
    # the fine level's tree and neighbours, shared by the noise level, the boundary band
    # and (cached) the pair and joint steps
    fine_tree = cKDTree(lvl_pts[-1])
    near = fine_tree.query(lvl_pts[-1], k=min(BAND_K, lvl_pts[-1].shape[0] - 1) + 1)
    prepared = PreparedView(
        name=view.name,
        spacing_mm=spacing,
        diameter_mm=bbox_diagonal(pts),
        n_raw=pts.shape[0],
        voxels_mm=voxels,
        points=tuple(lvl_pts),
        normals=tuple(lvl_nrm),
        fpfh=fpfh,
        noise_mm=roughness(lvl_pts[-1], lvl_nrm[-1], m=None, neighbours=near[1]),
        oriented_by=how,
        boundary=boundary_band(lvl_pts[-1], lvl_nrm[-1], 2.5 * voxels[-1], BAND_K, near),
        scanner_mm=scanner,
    )
    prepared._trees()[len(voxels) - 1] = fine_tree
    return prepared
