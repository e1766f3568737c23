"""A terrestrial laser scanner simulated by ray casting: one structured view per station.

Model (what a phase-shift / time-of-flight TLS does, simplified):

1. the head at a station sweeps a regular spherical grid: rows = elevation (row 0 at
   the top), columns = azimuth about world +z (increasing counter-clockwise seen from
   above), one common angular step, over the window that covers the object's vertices
   seen from the station plus a margin; the step is chosen from a coarse pre-cast so
   that about ``points_per_view`` rays return;
2. every ray is cast at once with Open3D's ``RaycastingScene`` (Embree, float32); the
   hit is then recomputed in float64 on the hit triangle's plane, and optionally moved
   onto an exact analytic surface by Newton steps along the ray. With the automatic
   step, a coarse pre-scan (~40 k rays) sets the step and the fine scan casts only
   within 2 coarse cells of a coarse hit (about 1.5 x fewer rays on a propeller; a
   feature narrower than a coarse cell and farther than 2 cells from any other surface
   would be missed);
3. first returns only: rays that miss, return beyond ``max_range_mm`` or meet the
   surface at an incidence above ``max_incidence_deg`` (85 deg: grazing) are dropped;
4. range noise: Gaussian, sigma along the ray; outliers ("mixed pixels"): a given
   fraction of the points moved along their ray by a random +-(5 ... 50) sigma (or a
   given range in mm) instead of the Gaussian noise, flagged in ``outlier_mask``;
5. points are kept in scan order (row-major over the grid) with ``row``/``col``, then
   expressed in the view's own frame: a seeded random rigid frame (rotation uniform on
   SO(3); origin at the scanner, as a real scanner's own frame has it, or with
   ``scanner_at_origin=False`` a random translation of the order of the object size) or
   the scanner frame (origin at the station, axes of the world). The station in the
   view's frame is ``view.meta["scanner_position_mm"]`` (the origin unless
   ``scanner_at_origin=False``), which registration and filtering orient normals to.

Rotation sampling: a normalised 4-D Gaussian quaternion (Muller 1959), uniform on SO(3).

Deterministic for a given seed: each station draws from its own child of
``numpy.random.SeedSequence(seed)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d

from ..errors import ParameterError
from ..types import ProgressFn, View, report_progress
from .meshes import check_mesh, triangle_normals
from .rays import angular_window, newton_along_rays, pose_hint, random_rotation


@dataclass(frozen=True, eq=False)
class SimulatedScan:
    """One simulated station.

    Attributes:
        view: the scan in its OWN frame (mm), structured (row/col), ``name`` =
            ``station_<k>``; ``intensity`` is the cosine of the incidence angle;
            ``meta`` holds the grid and noise parameters.
        T_world_view: (4, 4) float64 true pose, ``p_world = T @ p_view``.
        outlier_mask: (N,) bool, True for the injected outliers.
        station_world: (3,) scanner position in the world frame (mm).
    """

    view: View
    T_world_view: np.ndarray
    outlier_mask: np.ndarray
    station_world: np.ndarray


class _Caster:
    """The Open3D scene of one mesh, centred to keep float32 precision, plus the
    float64 planes of its triangles for exact hits."""

    def __init__(self, V: np.ndarray, T: np.ndarray) -> None:
        self.V, self.T = V, T
        self.centre = 0.5 * (V.min(axis=0) + V.max(axis=0))
        self.scene = o3d.t.geometry.RaycastingScene()
        self._v32 = np.ascontiguousarray(V - self.centre, dtype=np.float32)
        self._t32 = np.ascontiguousarray(T, dtype=np.uint32)
        self.scene.add_triangles(o3d.core.Tensor.from_numpy(self._v32),
                                 o3d.core.Tensor.from_numpy(self._t32))
        self.normals, _ = triangle_normals(V, T)  # (F, 3) unit, float64
        self.offsets = np.einsum("ij,ij->i", self.normals, V[T[:, 0]])  # n . p0

    def hit_ids(self, origin: np.ndarray, el: np.ndarray, az: np.ndarray,
                sel: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """First-hit triangle of the rays of an (el x az) grid, or of its cells where
        ``sel`` (len(el), len(az)) is True. Returns the flat row-major grid index of
        each ray that hit and its triangle id. Rays are built directly in float32."""
        n_c = az.shape[0]
        if sel is None:
            r, c = np.divmod(np.arange(el.shape[0] * n_c), n_c)
        else:
            r, c = np.nonzero(sel)
        ce = np.cos(el).astype(np.float32)[r]
        rays = np.empty((r.shape[0], 6), dtype=np.float32)
        rays[:, :3] = (origin - self.centre).astype(np.float32)
        rays[:, 3] = ce * np.cos(az).astype(np.float32)[c]
        rays[:, 4] = ce * np.sin(az).astype(np.float32)[c]
        rays[:, 5] = np.sin(el).astype(np.float32)[r]
        ans = self.scene.cast_rays(o3d.core.Tensor.from_numpy(rays))
        ids = ans["primitive_ids"].numpy()
        hit = np.flatnonzero(ids != o3d.t.geometry.RaycastingScene.INVALID_ID)
        return r[hit] * n_c + c[hit], ids[hit].astype(np.int64)

    def exact_t(self, origin: np.ndarray, d: np.ndarray, tri: np.ndarray) -> np.ndarray:
        """Float64 ray parameter on the hit triangles' planes, ``t = (c - n.o) / (n.d)``
        (the t of Moller & Trumbore 1997; the float32 hit only selects the triangle)."""
        n = self.normals[tri]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (self.offsets[tri] - n @ origin) / np.einsum("ij,ij->i", n, d)
        return t


def _check_inputs(stations, points_per_view, noise_sigma_mm, outlier_fraction,
                  angular_step_deg, max_range_mm, max_incidence_deg):
    S = np.asarray(stations, dtype=np.float64)
    if S.ndim == 1:
        S = S.reshape(1, -1)
    if S.ndim != 2 or S.shape[1] != 3 or S.shape[0] < 1 or not np.isfinite(S).all():
        raise ParameterError(f"stations must be finite (S, 3), got shape {np.shape(stations)}")
    if int(points_per_view) < 1:
        raise ParameterError(f"points_per_view must be >= 1, got {points_per_view}")
    if not np.isfinite(noise_sigma_mm) or noise_sigma_mm < 0:
        raise ParameterError(f"noise_sigma_mm must be >= 0, got {noise_sigma_mm}")
    if not 0.0 <= outlier_fraction < 0.5:
        raise ParameterError(f"outlier_fraction must be in [0, 0.5), got {outlier_fraction}")
    if angular_step_deg is not None and not (0 < angular_step_deg < 10):
        raise ParameterError(f"angular_step_deg must be in (0, 10), got {angular_step_deg}")
    if max_range_mm is not None and not max_range_mm > 0:
        raise ParameterError(f"max_range_mm must be positive, got {max_range_mm}")
    if not 0 < max_incidence_deg <= 90:
        raise ParameterError(f"max_incidence_deg must be in (0, 90], got {max_incidence_deg}")
    return S


def _grid(window: tuple[float, float, float, float], step: float):
    """Elevations of the rows (top first) and azimuths of the columns of a window,
    kept half a step off the zenith / nadir, where all azimuths meet in one ray."""
    az0, az1, el0, el1 = window
    el1 = min(el1, 0.5 * np.pi - 0.5 * step)
    el0 = max(el0, -0.5 * np.pi + 0.5 * step)
    n_cols = max(1, int(np.floor((az1 - az0) / step)) + 1)
    n_rows = max(1, int(np.floor((el1 - el0) / step)) + 1)
    return el1 - step * np.arange(n_rows), az0 + step * np.arange(n_cols)


class _Region:
    """Where a coarse pre-scan found surface, dilated by ``pad`` coarse cells: the fine
    scan casts only there (a ray between coarse rays more than ``pad`` cells from any
    coarse hit cannot meet a surface wider than the coarse step)."""

    def __init__(self, el: np.ndarray, az: np.ndarray, step: float, hits: np.ndarray,
                 pad: int = 2) -> None:
        from scipy.ndimage import binary_dilation

        mask = np.zeros(el.shape[0] * az.shape[0], dtype=bool)
        mask[hits] = True
        mask = mask.reshape(el.shape[0], az.shape[0])
        self.mask = binary_dilation(mask, np.ones((2 * pad + 1, 2 * pad + 1), bool))
        self.el_top, self.az0, self.step = float(el[0]), float(az[0]), step

    def select(self, el: np.ndarray, az: np.ndarray) -> np.ndarray:
        rc = np.clip(np.rint((self.el_top - el) / self.step), 0, self.mask.shape[0] - 1)
        cc = np.clip(np.rint((az - self.az0) / self.step), 0, self.mask.shape[1] - 1)
        return self.mask[rc.astype(np.int64)[:, None], cc.astype(np.int64)[None, :]]


def _returns(caster, origin, el, az, max_range, cos_min, surface, region=None,
             chunk_rays=2_000_000):
    """Cast the (el x az) grid of one station; keep valid returns in scan order.

    Returns flat grid index (N,), unit directions (N, 3), float64 range t (N,),
    unit normals (N, 3), cos incidence (N,), number dropped by the refinement, and the
    flat index of every ray that hit anything (before the incidence / range cuts).
    """
    n_cols = az.shape[0]
    rows_per_chunk = max(1, chunk_rays // n_cols)
    keep_idx, keep_tri = [], []
    for r0 in range(0, el.shape[0], rows_per_chunk):  # chunks of rows, each cast at once
        el_c = el[r0:r0 + rows_per_chunk]
        sel = None if region is None else region.select(el_c, az)
        idx_c, tri_c = caster.hit_ids(origin, el_c, az, sel)
        keep_idx.append(idx_c + r0 * n_cols)
        keep_tri.append(tri_c)
    idx = np.concatenate(keep_idx)
    tri = np.concatenate(keep_tri)
    er, ac = el[idx // n_cols], az[idx % n_cols]
    ce = np.cos(er)
    d = np.stack([ce * np.cos(ac), ce * np.sin(ac), np.sin(er)], 1)
    t = caster.exact_t(origin, d, tri)
    n = caster.normals[tri]
    dropped = 0
    if surface is not None:
        t, ok, n = newton_along_rays(surface, origin, d, t)
        dropped = int((~ok).sum())
    else:
        ok = np.isfinite(t) & (t > 0)
    cos_inc = np.abs(np.einsum("ij,ij->i", n, d))
    ok &= cos_inc >= cos_min
    if max_range is not None:
        ok &= t <= max_range
    return idx[ok], d[ok], t[ok], n[ok], cos_inc[ok], dropped, idx


def simulate_scans(
    vertices: np.ndarray,
    triangles: np.ndarray,
    stations: np.ndarray,
    *,
    target: np.ndarray | None = None,
    angular_step_deg: float | None = None,
    points_per_view: int = 100_000,
    noise_sigma_mm: float = 0.5,
    outlier_fraction: float = 0.01,
    seed: int = 0,
    random_frames: bool = True,
    scanner_at_origin: bool = True,
    max_range_mm: float | None = None,
    max_incidence_deg: float = 85.0,
    outlier_range_mm: tuple[float, float] | None = None,
    surface=None,
    with_normals: bool = False,
    pose_hint_error: tuple[float, float] | None = None,
    margin_deg: float = 1.0,
    progress: ProgressFn | None = None,
) -> list[SimulatedScan]:
    """Simulate one structured laser scan per station of a triangle mesh (see module doc).

    Args:
        vertices, triangles: (V, 3) float64 mm, (F, 3) int mesh in the world frame.
        stations: (S, 3) scanner positions, world frame, mm.
        target: (M, 3) points whose angular extent (seen from each station) sets the
            scan window (default: all mesh vertices); a single point gives a window of
            ``margin_deg`` around it.
        angular_step_deg: grid step; default chosen per station for ``points_per_view``.
        points_per_view: wanted number of returns per station (about: +-5 %).
        noise_sigma_mm: Gaussian range noise sigma along the ray.
        outlier_fraction: fraction of the returns turned into outliers (exact count
            ``round(fraction * N)``).
        seed: seeds noise, outliers and frames.
        random_frames: random view frames (True) or scanner frames (False).
        scanner_at_origin: with random frames, keep the scanner at the origin of its
            view frame (True: a real scanner's frame) or move it randomly (False).
        max_range_mm: drop returns farther than this.
        max_incidence_deg: drop grazing returns (angle between ray and normal).
        outlier_range_mm: (lo, hi) outlier displacement range; default (5 sigma, 50
            sigma), or (2, 20) mm when sigma = 0.
        surface: optional exact surface with ``residual(P) -> (N,)`` and
            ``gradient(P) -> (N, 3)`` (e.g. :class:`WigleySurface`): hits are refined
            onto it; rays whose refinement does not converge are dropped (counted in
            ``view.meta["refine_dropped"]``).
        with_normals: set ``view.normals`` (true surface normals facing the scanner).
        pose_hint_error: None (no hint) or (deg, mm): ``view.T_world_view_hint`` is the
            true pose perturbed by a rotation of exactly ``deg`` about a random axis
            through the view's centroid and a translation of exactly ``mm``.
        margin_deg: angular margin added around the window.
        progress: optional progress callback, called once per station.

    Returns:
        one :class:`SimulatedScan` per station, in order.

    Raises:
        ParameterError: bad mesh, stations or parameters; a station that sees nothing.
    """
    V, T = check_mesh(vertices, triangles)
    S = _check_inputs(stations, points_per_view, noise_sigma_mm, outlier_fraction,
                      angular_step_deg, max_range_mm, max_incidence_deg)
    tgt = V if target is None else np.asarray(target, dtype=np.float64).reshape(-1, 3)
    if not np.isfinite(tgt).all():
        raise ParameterError("target contains NaN or infinite values")
    sigma = float(noise_sigma_mm)
    if outlier_range_mm is None:
        lo, hi = (5.0 * sigma, 50.0 * sigma) if sigma > 0 else (2.0, 20.0)
    else:
        lo, hi = (float(v) for v in outlier_range_mm)
        if not 0 < lo <= hi:
            raise ParameterError(f"outlier_range_mm must be 0 < lo <= hi, got {outlier_range_mm}")
    caster = _Caster(V, T)
    cos_min = float(np.cos(np.radians(max_incidence_deg)))
    extent = float(np.linalg.norm(np.ptp(V, axis=0)))
    children = np.random.SeedSequence(int(seed)).spawn(S.shape[0])
    scans = []
    for k, (station, child) in enumerate(zip(S, children, strict=True)):  # per station
        report_progress(progress, k / S.shape[0], f"simulating station {k}")
        rng = np.random.default_rng(child)
        window = angular_window(station, tgt, margin_deg)
        region = None
        if angular_step_deg is not None:
            step = float(np.radians(angular_step_deg))
        else:
            # Coarse pre-scan (~40 k rays): the share of returns sets the step, and the
            # fine scan casts only near the coarse hits.
            coarse = float(np.sqrt((window[1] - window[0]) * (window[3] - window[2]) / 40_000.0))
            el_c, az_c = _grid(window, coarse)
            valid, *_, hits = _returns(caster, station, el_c, az_c, max_range_mm, cos_min, None)
            if valid.size == 0:
                raise ParameterError(f"station {k} at {station.tolist()} sees no surface")
            step = coarse * float(np.sqrt(valid.size / int(points_per_view)))
            if step < coarse:
                region = _Region(el_c, az_c, coarse, hits)
        el, az = _grid(window, step)
        shape = (el.shape[0], az.shape[0])
        idx, d, t, n, cos_inc, dropped, _ = _returns(
            caster, station, el, az, max_range_mm, cos_min, surface, region)
        rays_cast = shape[0] * shape[1] if region is None else int(region.select(el, az).sum())
        el_top = float(el[0])
        N = t.shape[0]
        if N == 0:
            raise ParameterError(f"station {k} at {station.tolist()} sees no surface")
        r = t + (rng.normal(0.0, sigma, N) if sigma > 0 else 0.0)
        n_out = int(round(outlier_fraction * N))
        mask = np.zeros(N, dtype=bool)
        if n_out:
            pick = rng.choice(N, n_out, replace=False)
            spike = rng.uniform(lo, hi, n_out) * rng.choice([-1.0, 1.0], n_out)
            r[pick] = np.maximum(t[pick] + spike, 1e-3 * t[pick])
            mask[pick] = True
        p_world = station + r[:, None] * d
        if random_frames:
            R = random_rotation(rng)
            offset = rng.uniform(-0.5, 0.5, 3) * extent
            trans = station + (0.0 if scanner_at_origin else offset)
        else:
            R, trans = np.eye(3), station.copy()
        T_wv = np.eye(4)
        T_wv[:3, :3], T_wv[:3, 3] = R, trans
        p_view = (p_world - trans) @ R
        normals = None
        if with_normals:
            n_facing = np.where((np.einsum("ij,ij->i", n, d) > 0)[:, None], -n, n)
            normals = n_facing @ R
        hint = None
        if pose_hint_error is not None:
            hint = pose_hint(T_wv, p_world.mean(axis=0), pose_hint_error, rng)
        view = View(
            name=f"station_{k}",
            points=p_view,
            normals=normals,
            intensity=cos_inc,
            row=(idx // shape[1]).astype(np.int32),
            col=(idx % shape[1]).astype(np.int32),
            T_world_view_hint=hint,
            source="",
            meta={
                "station_index": k,
                "grid_shape": shape,
                "rays_cast": rays_cast,
                "angular_step_deg": float(np.degrees(step)),
                "azimuth_range_deg": (float(np.degrees(window[0])), float(np.degrees(window[1]))),
                "elevation_range_deg": (float(np.degrees(window[2])), float(np.degrees(el_top))),
                "noise_sigma_mm": sigma,
                "n_outliers": n_out,
                "refine_dropped": dropped,
                "seed": int(seed),
                # the station in the view's own frame (the origin with scanner_at_origin)
                "scanner_position_mm": [float(c) for c in (station - trans) @ R],
            },
        )
        scans.append(SimulatedScan(view=view, T_world_view=T_wv, outlier_mask=mask,
                                   station_world=station.copy()))
    report_progress(progress, 1.0, "simulation done")
    return scans
