"""Bilateral filter for point clouds (Fleishman, Drori & Cohen-Or 2003, for points).

Each point p with unit normal n moves along n by the weighted mean of its neighbours'
offsets along the normal::

    p' = p + n · Σ_q w_d(|q − p|) w_n(⟨n, q − p⟩) ⟨n, q − p⟩ / Σ_q w_d w_n
    w_d(t) = exp(−t² / 2σ_d²),   w_n(h) = exp(−h² / 2σ_n²)

Fleishman et al. (eq. in their §3, "Bilateral mesh denoising") take the neighbours of a
mesh vertex within a radius 2σ_c; we take the ``k`` nearest neighbours of each point
from a k-d tree (a fixed-shape (N, k) array, vectorised in blocks), without the point
itself. The displacement does not depend on the sign of n, so unoriented normals do.
The normals stay fixed across iterations (Fleishman recomputes them on the mesh; on
noisy points re-estimated normals are no better). A surface of curvature κ moves
inwards by about κ·E_w[t²]/2 (≈ σ_d² κ in the plane limit), the price of any
neighbourhood average; keep σ_d at a couple of spacings.

Defaults: σ_d = 2 × spacing; σ_n = 2 × σ̂, with σ̂ a robust noise scale: the median
over points of the MAD of their neighbours' normal offsets, / 0.6745.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError
from .report import FilterStepReport, Timer, check_normals, check_points
from .spacing import estimate_spacing

_CHUNK = 100_000


def _offsets(tree: cKDTree, P: np.ndarray, N: np.ndarray, lo: int, hi: int, k: int):
    d, nb = tree.query(P[lo:hi], k=k + 1)
    d, nb = d[:, 1:], nb[:, 1:]
    h = np.einsum("ckj,cj->ck", P[nb] - P[lo:hi, None, :], N[lo:hi])
    return d, h


def normal_noise_scale(
    points: np.ndarray, normals: np.ndarray, k: int = 24, sample: int = 20_000, seed: int = 0
) -> float:
    """Robust noise scale σ̂ along the normals (module docstring), from a seeded sample."""
    pts = check_points(points, min_points=4)
    nrm = check_normals(normals, pts.shape[0])
    k = min(k, pts.shape[0] - 1)
    idx = np.random.default_rng(seed).choice(pts.shape[0], min(sample, pts.shape[0]), replace=False)
    tree = cKDTree(pts)
    d, nb = tree.query(pts[idx], k=k + 1)
    h = np.einsum("ckj,cj->ck", pts[nb[:, 1:]] - pts[idx, None, :], nrm[idx])
    mad = np.median(np.abs(h - np.median(h, axis=1, keepdims=True)), axis=1)
    return float(np.median(mad) / 0.6744897501960817)


def bilateral_filter(
    points: np.ndarray,
    normals: np.ndarray,
    k: int = 24,
    sigma_d_mm: float | None = None,
    sigma_n_mm: float | None = None,
    iterations: int = 1,
) -> tuple[np.ndarray, FilterStepReport]:
    """(N, 3) float64 filtered points (module docstring) and the step report."""
    with Timer() as timer:
        pts = check_points(points, min_points=4)
        nrm = check_normals(normals, pts.shape[0])
        if k < 3 or iterations < 1:
            raise ParameterError(
                f"bilateral: need k >= 3 and iterations >= 1, got {k}, {iterations}"
            )
        for name, value in (("sigma_d_mm", sigma_d_mm), ("sigma_n_mm", sigma_n_mm)):
            if value is not None and not value > 0:
                raise ParameterError(f"bilateral: {name} must be > 0, got {value}")
        k = min(k, pts.shape[0] - 1)
        spacing = estimate_spacing(pts) if sigma_d_mm is None else float("nan")
        sd = 2.0 * spacing if sigma_d_mm is None else float(sigma_d_mm)
        noise = normal_noise_scale(pts, nrm, k) if sigma_n_mm is None else float("nan")
        sn = 2.0 * noise if sigma_n_mm is None else float(sigma_n_mm)
        if not sn > 0:
            raise ParameterError(
                "bilateral: the estimated noise scale is 0 (noise-free input?); give sigma_n_mm"
            )
        cur = pts.copy()
        for _ in range(iterations):
            tree = cKDTree(cur)
            delta = np.empty(cur.shape[0])
            for lo in range(0, cur.shape[0], _CHUNK):
                hi = min(lo + _CHUNK, cur.shape[0])
                d, h = _offsets(tree, cur, nrm, lo, hi, k)
                w = np.exp(-0.5 * (d / sd) ** 2 - 0.5 * (h / sn) ** 2)
                wsum = w.sum(axis=1)
                delta[lo:hi] = np.where(
                    wsum > 0, (w * h).sum(axis=1) / np.where(wsum > 0, wsum, 1.0), 0.0
                )
            cur = cur + delta[:, None] * nrm
        moved = np.linalg.norm(cur - pts, axis=1)
    return cur, FilterStepReport(
        name="bilateral",
        n_in=int(pts.shape[0]),
        n_removed=0,
        params={
            "k": k,
            "sigma_d_mm": sd,
            "sigma_n_mm": sn,
            "spacing_mm": spacing,
            "noise_scale_mm": noise,
            "iterations": iterations,
            "rms_displacement_mm": float(np.sqrt(np.mean(moved**2))),
        },
        seconds=timer.seconds,
    )
