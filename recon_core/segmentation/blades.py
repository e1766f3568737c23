"""Blade count, blade point sets and handedness of a propeller cloud in its axis frame.

* **Blade count Z**: the occupancy of an (r, θ) grid over the mid-radius band (a cell
  is 1 if any point falls in it, so uneven scan density does not count), averaged over
  r, is a periodic pulse train of period 2π/Z; its dominant Fourier harmonic in 2..12
  is Z (for a pulse train the fundamental always beats its overtones).
* **Blade cores**: the points beyond ``r_hub + margin`` are voxelised and the occupied
  voxels labelled by 26-connectivity (``scipy.ndimage.label``): away from the hub the
  blades do not touch, so the Z largest components are the blades (where wide blades
  overlap at the root, beyond the first larger radius where they separate; the root
  points then join their nearest labelled neighbour's blade). Smaller components
  (a blade split by an occlusion, a tip seen alone) join the blade whose angular
  centre line θ_k(r) (circular mean per radius bin, interpolated, so it follows the
  skew) is nearest at their radius.
* **Blade roots and the hub's noise tail**: with normals, the points near the hub
  cylinder are hub points if their normal is radial and blade points (their nearest
  blade point's blade) otherwise, on either side of ``r_hub + margin`` (the radial noise
  of grazing rays reaches beyond any margin that keeps the roots); without normals,
  points inside the margin join a blade when nearer to it than to the hub cylinder.
* **Handedness**: in the expanded plane (u = r θ, x) of a thin band at mid radius, the
  blade section's principal direction has slope ``dx/du = tan φ`` with the sign of the
  helix: positive for a right-handed propeller in a right-handed frame (the sign does not
  depend on which way x points, see :mod:`recon_core.synthetic.blade`).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from ..errors import FittingError

HUB, UNASSIGNED = -1, -2


def detect_blade_count(r: np.ndarray, theta: np.ndarray, r_lo: float, r_hi: float,
                       n_theta: int = 720, r_bin_mm: float = 2.0) -> tuple[int, np.ndarray]:
    """Z and the (13,) harmonic amplitudes 0..12 of the mid-band angular occupancy."""
    sel = (r >= r_lo) & (r <= r_hi)
    if sel.sum() < 100:
        raise FittingError(f"blade count: only {int(sel.sum())} points between r = {r_lo:.1f} "
                           f"and {r_hi:.1f} mm")
    n_r = max(1, int(np.ceil((r_hi - r_lo) / r_bin_mm)))
    ir = np.minimum(((r[sel] - r_lo) / r_bin_mm).astype(np.int64), n_r - 1)
    it = ((theta[sel] % (2 * np.pi)) / (2 * np.pi) * n_theta).astype(np.int64) % n_theta
    occ = np.zeros((n_r, n_theta), dtype=bool)
    occ[ir, it] = True
    rows = occ[occ.any(axis=1)]
    signal = rows.mean(axis=0) - rows.mean()
    amp = np.abs(np.fft.rfft(signal))[:13]
    z = int(np.argmax(amp[2:13])) + 2
    return z, amp


def circular_mean(theta: np.ndarray, period: float = 2 * np.pi) -> float:
    k = 2 * np.pi / period
    return float(np.angle(np.mean(np.exp(1j * k * theta))) / k)


def voxel_components(points: np.ndarray, voxel_mm: float) -> np.ndarray:
    """(N,) component label (0..C-1) of every point; occupied voxels, 26-connected."""
    lo = points.min(axis=0)
    idx = np.floor((points - lo) / voxel_mm).astype(np.int64)
    shape = idx.max(axis=0) + 1
    if int(np.prod(shape)) > 400_000_000:
        raise FittingError(f"blade labelling: a {shape.tolist()} voxel grid is too large; "
                           f"raise the voxel size ({voxel_mm:.3g} mm)")
    occ = np.zeros(tuple(shape), dtype=bool)
    occ[idx[:, 0], idx[:, 1], idx[:, 2]] = True
    lab, _ = ndimage.label(occ, structure=np.ones((3, 3, 3), dtype=bool))
    return lab[idx[:, 0], idx[:, 1], idx[:, 2]] - 1


def centre_lines(r: np.ndarray, theta: np.ndarray, labels: np.ndarray, z: int,
                 r_lo: float, r_hi: float, bin_mm: float = 4.0):
    """Per blade, θ_k at radius bin centres (Z, B) (NaN-free, interpolated) and the bins."""
    n_b = max(2, int(np.ceil((r_hi - r_lo) / bin_mm)))
    centres = r_lo + bin_mm * (np.arange(n_b) + 0.5)
    out = np.zeros((z, n_b))
    for k in range(z):  # per blade: vectorised over its points
        m = labels == k
        ib = np.clip(((r[m] - r_lo) / bin_mm).astype(np.int64), 0, n_b - 1)
        ref = circular_mean(theta[m])
        d = np.angle(np.exp(1j * (theta[m] - ref)))
        cnt = np.bincount(ib, minlength=n_b)
        s = np.bincount(ib, weights=d, minlength=n_b)
        ok = cnt > 0
        vals = np.where(ok, s / np.maximum(cnt, 1), 0.0)
        out[k] = ref + np.interp(centres, centres[ok], vals[ok])
    return out, centres


def assign_by_sector(r: np.ndarray, theta: np.ndarray, lines: np.ndarray,
                     centres: np.ndarray) -> np.ndarray:
    """(N,) index of the blade whose centre line is angularly nearest at each radius."""
    th_k = np.stack([np.interp(r, centres, lines[k]) for k in range(lines.shape[0])], 1)
    d = np.abs(np.angle(np.exp(1j * (theta[:, None] - th_k))))
    return np.argmin(d, axis=1)


def _separate_blades(points_f, core, z, voxel_mm):
    """Component labels of the core points and the indices of the Z largest, or None if
    the Z-th largest is under a tenth of the mean of the first Z (blades touching)."""
    comp = voxel_components(points_f[core], voxel_mm)
    sizes = np.bincount(comp)
    order = np.argsort(-sizes, kind="stable")
    if order.size < z or sizes[order[z - 1]] < 0.1 * sizes[order[:z]].mean():
        return None, int((sizes >= 0.1 * sizes.max()).sum())
    rank = np.full(sizes.shape[0], -1, dtype=np.int64)
    rank[order[:z]] = np.arange(z)
    return rank[comp], z


def label_blades(points_f: np.ndarray, r: np.ndarray, theta: np.ndarray, z: int,
                 r_core: float, r_tip: float, voxel_mm: float) -> np.ndarray:
    """(N,) blade labels 0..Z-1 (unordered) of the core points (r > r_core), UNASSIGNED
    for core points far from every blade, HUB elsewhere (module doc).

    Wide blades can overlap near the root (the default 4-blade design leaves gaps of
    under a voxel at the hub): the components are then taken beyond the first radius
    ``r_split`` (r_core + 0 .. 30 % of the span) at which Z separate blades appear, and
    the points between r_core and r_split join the blade of their nearest labelled point.
    """
    labels = np.full(r.shape[0], HUB, dtype=np.int64)
    span = r_tip - r_core
    found = 0
    for frac in (0.0, 0.03, 0.06, 0.1, 0.15, 0.2, 0.3):  # split radius, outwards
        r_split = r_core + frac * span
        core = np.flatnonzero(r > r_split)
        if core.size < 10 * z:
            raise FittingError(f"only {core.size} points beyond r = {r_split:.1f} mm for {z} blades")
        lab_core, found = _separate_blades(points_f, core, z, voxel_mm)
        if lab_core is not None:
            break
    else:
        raise FittingError(f"expected {z} separate blades beyond r = {r_core:.1f} mm, found "
                           f"{found} large components (blades touching or missing)")
    labels[core] = lab_core
    good = core[lab_core >= 0]
    tree = cKDTree(points_f[good])
    root = np.flatnonzero((r > r_core) & (r <= r_split))
    if root.size:
        _, j = tree.query(points_f[root])
        labels[root] = labels[good[j]]
    rest = core[lab_core < 0]
    if rest.size:
        lines, centres = centre_lines(r, theta, labels, z, r_core, r_tip)
        labels[rest] = assign_by_sector(r[rest], theta[rest], lines, centres)
        far = np.isinf(tree.query(points_f[rest], distance_upper_bound=5.0 * voxel_mm)[0])
        labels[rest[far]] = UNASSIGNED
    return labels


def attach_roots(points_f: np.ndarray, r: np.ndarray, radial_dirs: np.ndarray,
                 normals: np.ndarray | None, labels: np.ndarray, r_hub: float,
                 r_core: float, spacing: float) -> np.ndarray:
    """Labels with the blade roots and the hub surface's noise tail sorted out (module
    doc). With normals: blade points just beyond r_core whose normal is within 30 deg of
    radial are the hub's noise tail and go to the hub; hub points near the hub cylinder
    whose normal is not radial join the blade whose core points they are linked to
    through a chain of such neighbours (radius graph, 2 spacings). Without normals,
    points between r_hub and r_core join a blade when nearer to it than to the hub
    cylinder."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    out = labels.copy()
    margin = r_core - r_hub
    if normals is None:
        blade = np.flatnonzero((labels >= 0) & (r < r_core + 3.0 * margin))
        cand = np.flatnonzero((labels == HUB) & (r > r_hub) & (r <= r_core))
        if blade.size == 0 or cand.size == 0:
            return out
        d_blade, j = cKDTree(points_f[blade]).query(points_f[cand])
        to_blade = d_blade < np.abs(r[cand] - r_hub)
        out[cand[to_blade]] = labels[blade[j[to_blade]]]
        return out
    e_dot = np.abs(np.einsum("ij,ij->i", normals, radial_dirs))
    radial_n = e_dot > np.cos(np.radians(30.0))
    # the hub's noise tail beyond the clearance: radial normals, just outside r_core
    tail = (labels >= 0) & radial_n & (r > r_core) & (r < r_core + 2.0 * margin)
    out[tail] = HUB
    low = np.flatnonzero((labels == HUB) & ~radial_n & (r > r_hub - 0.5 * margin) & (r <= r_core))
    seeds = np.flatnonzero((out >= 0) & (r > r_core) & (r < r_core + 4.0 * margin))
    if low.size == 0 or seeds.size == 0:
        return out
    nodes = np.concatenate([low, seeds])
    pairs = cKDTree(points_f[nodes]).query_pairs(2.0 * spacing, output_type="ndarray")
    n = nodes.size
    g = coo_matrix((np.ones(len(pairs), np.int8), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, comp = connected_components(g, directed=False)
    z = int(labels.max()) + 1
    votes = np.zeros((comp.max() + 1, z), dtype=np.int64)
    np.add.at(votes, (comp[low.size:], out[seeds]), 1)
    comp_lab = np.where(votes.sum(axis=1) > 0, np.argmax(votes, axis=1), HUB)
    out[low] = comp_lab[comp[: low.size]]
    return out


def handedness(r: np.ndarray, theta: np.ndarray, x: np.ndarray, labels: np.ndarray, z: int,
               r_mid: float, band_mm: float) -> tuple[bool, float]:
    """(right_handed, pitch estimate in mm) from the mid-radius band (module doc)."""
    slopes = []
    for k in range(z):  # per blade: a 2x2 PCA of its band points
        m = (labels == k) & (np.abs(r - r_mid) < band_mm)
        if m.sum() < 20:
            continue
        th = theta[m]
        u = r_mid * np.angle(np.exp(1j * (th - circular_mean(th))))
        c = np.cov(np.stack([u, x[m]]))
        w, v = np.linalg.eigh(c)
        d = v[:, 1]
        if abs(d[0]) > 1e-12:
            slopes.append(d[1] / d[0])
    if not slopes:
        raise FittingError(f"handedness: no blade points near r = {r_mid:.1f} mm")
    s = float(np.median(slopes))
    return s > 0, float(2 * np.pi * r_mid * abs(s))
