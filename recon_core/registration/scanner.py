"""Where the scanner stood, in a view's own frame (normals are oriented towards it).

A terrestrial laser scanner measures from one point: every surface point it returns
faces it, so the normal that points towards the scanner is the *outward* normal of
the surface at that point, reliably, on any object. Two views of the same surface
point see it from the same side, so with normals oriented this way their normals at a
true correspondence agree in sign; a hypothesis that lays the front of one scan
against the back of another (a propeller flipped about a radial axis, a hull twin)
is then visibly wrong (:mod:`.verify`, :mod:`.joint`).

The position comes from, in order:

1. ``view.meta["scanner_position_mm"]`` ((3,) in the view's frame; the simulator and
   the E57 reader set it: E57 points are in the scan's own frame, the scanner at its
   origin), or its alias ``view.meta["viewpoint_mm"]``;
2. for a structured view (row/col) without it, the frame origin *if* the points look
   like a spherical scan from there (:func:`origin_is_scanner`): a shipyard PLY export
   from a TLS is usually in the scanner's frame.

Otherwise there is none, and the orientation stays a guess (:mod:`.features`).
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..types import View

#: residual (RMS, in angular grid steps) below which a structured view counts as a
#: spherical scan seen from its frame origin (the simulator's grids give ~1e-12 steps;
#: the Stanford bunny's Cyberware range grids, which are not spherical scans, 23-600)
SPHERICAL_TOL_STEPS = 0.05


def _affine_residual(idx: np.ndarray, ang: np.ndarray) -> tuple[float, float]:
    """(slope, RMS residual) of the least-squares line ang ~ a + b idx."""
    A = np.column_stack([np.ones_like(ang), idx.astype(np.float64)])
    coef, *_ = np.linalg.lstsq(A, ang, rcond=None)
    r = ang - A @ coef
    return float(coef[1]), float(np.sqrt(np.mean(r**2)))


def _spherical_fit(u: np.ndarray, line: np.ndarray, across: np.ndarray) -> float:
    """Residual (in grid steps) of the spherical-grid model with ``line`` the index
    along which elevation is constant and ``across`` the elevation index.

    Model: directions ``u = R (cos e cos a, cos e sin a, sin e)`` with e affine in
    ``across`` and a affine in ``line``, for some rotation R (the frame may be turned
    against the head's axes). The head's axis z minimises the spread of ``u . z``
    within each line of constant elevation: the smallest eigenvector of the pooled
    within-line covariance of u.
    """
    _, inv = np.unique(across, return_inverse=True)
    n_lines = int(inv.max()) + 1
    if n_lines < 3 or np.unique(line).size < 3:
        return np.inf
    cnt = np.bincount(inv, minlength=n_lines).astype(np.float64)
    mean = np.stack([np.bincount(inv, u[:, k], n_lines) for k in range(3)], 1) / cnt[:, None]
    d = u - mean[inv]
    _, vec = np.linalg.eigh(d.T @ d)
    z = vec[:, 0]
    el = np.arcsin(np.clip(u @ z, -1.0, 1.0))
    step, res_e = _affine_residual(across, el)
    if not abs(step) > 1e-9:
        return np.inf
    e1 = np.cross(z, [1.0, 0.0, 0.0])
    if np.linalg.norm(e1) < 0.1:
        e1 = np.cross(z, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(z, e1)
    az = np.arctan2(u @ e2, u @ e1)
    # azimuth affine in ``line`` modulo 2 pi (a panorama wraps): the slope from
    # neighbours along each line, the offset as a circular mean
    o = np.lexsort((line, across))
    same = (across[o][1:] == across[o][:-1]) & (line[o][1:] != line[o][:-1])
    if not same.any():
        return np.inf
    d_az = _wrap(np.diff(az[o])[same])
    slope = float(np.median(d_az / np.diff(line[o]).astype(np.float64)[same]))
    phase = az - slope * line
    off = float(np.arctan2(np.mean(np.sin(phase)), np.mean(np.cos(phase))))
    res_a = float(np.sqrt(np.mean(_wrap(phase - off) ** 2)))
    return max(res_e, res_a) / abs(step)


def _wrap(a: np.ndarray) -> np.ndarray:
    """Angles into [-pi, pi)."""
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def origin_is_scanner(view: View, sample: int = 20000, seed: int = 0) -> bool:
    """Whether a structured view looks like a spherical scan taken from its frame origin.

    The ray directions ``p / |p|`` from the origin (range noise and mixed pixels move
    points along their rays and leave directions exact) must form a spherical grid in
    (row, col): one index at constant elevation about some axis, elevation affine in
    the other index and azimuth affine in the first, to ``SPHERICAL_TOL_STEPS`` grid
    steps (both index roles are tried). Unstructured views return False.
    """
    if not view.is_structured or len(view) < 100:
        return False
    p = np.asarray(view.points, dtype=np.float64)
    rng = np.random.default_rng(seed)
    idx = rng.choice(p.shape[0], min(sample, p.shape[0]), replace=False)
    p = p[idx]
    r = np.linalg.norm(p, axis=1)
    ok = r > 1e-9
    if ok.sum() < 100:
        return False
    u = p[ok] / r[ok, None]
    row = np.asarray(view.row)[idx][ok]
    col = np.asarray(view.col)[idx][ok]
    res = min(_spherical_fit(u, col, row), _spherical_fit(u, row, col))
    return bool(res < SPHERICAL_TOL_STEPS)


def scanner_position(view: View) -> tuple[np.ndarray | None, str]:
    """(scanner position (3,) in the view's frame or None, where it came from).

    The source is "meta" (``scanner_position_mm`` or ``viewpoint_mm``), "origin test"
    (:func:`origin_is_scanner`) or "" (unknown).

    Raises:
        ParameterError: a meta position that is not a finite 3-vector.
    """
    meta = view.meta or {}
    for key in ("scanner_position_mm", "viewpoint_mm"):
        if meta.get(key) is not None:
            s = np.asarray(meta[key], dtype=np.float64).reshape(-1)
            if s.shape != (3,) or not np.all(np.isfinite(s)):
                raise ParameterError(
                    f"view {view.name!r}: meta[{key!r}] must be a finite 3-vector, got {meta[key]!r}"
                )
            return s, "meta"
    if origin_is_scanner(view):
        return np.zeros(3), "origin test"
    return None, ""
