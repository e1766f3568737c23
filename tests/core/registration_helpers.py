"""Shared helpers of the registration tests: ground truth and the error measure."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from recon_core.types import View

BUNNY_NAMES = ["bun000", "bun045", "bun090", "bun180", "bun270", "bun315",
               "chin", "ear_back", "top2", "top3"]


def quat_matrix(qx: float, qy: float, qz: float, qw: float) -> np.ndarray:
    """Hamilton rotation matrix of a unit quaternion, scalar last."""
    x, y, z, w = qx, qy, qz, qw
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def bunny_poses(data_dir: Path) -> dict[str, np.ndarray]:
    """True T_world_view (mm) from bun.conf: p_world = R(q)^T p_scan + t (SOURCE.md)."""
    out = {}
    for line in (data_dir / "bun.conf").read_text().splitlines():
        tok = line.split()
        if tok and tok[0] == "bmesh":
            tx, ty, tz, qx, qy, qz, qw = map(float, tok[2:9])
            T = np.eye(4)
            T[:3, :3] = quat_matrix(qx, qy, qz, qw).T
            T[:3, 3] = np.array([tx, ty, tz]) * 1000.0
            out[tok[1].removesuffix(".ply")] = T
    return out


def bunny_views(shared_data: Path) -> tuple[list[View], list[np.ndarray]]:
    """The 10 bunny scans (mm, own frames) and their true poses, via recon_core.io."""
    from recon_core.io import read_scan

    d = shared_data / "stanford_bunny_scans" / "data"
    poses = bunny_poses(d)
    views = [read_scan(d / f"{n}.ply", unit="m")[0] for n in BUNNY_NAMES]
    return views, [poses[n] for n in BUNNY_NAMES]


def pair_error(Ti, Tj, Ei, Ej, points_j: np.ndarray) -> float:
    """max over p in scan j of |E p - p|, E = inv(Ti^-1 Tj) (Ei^-1 Ej)  (the brief's bar)."""
    E = np.linalg.inv(np.linalg.inv(Ti) @ Tj) @ (np.linalg.inv(Ei) @ Ej)
    return float(np.max(np.linalg.norm(points_j @ E[:3, :3].T + E[:3, 3] - points_j, axis=1)))


def turn(axis: np.ndarray, angle: float, point: np.ndarray | None = None) -> np.ndarray:
    """(4, 4) rotation by ``angle`` about the line through ``point`` along ``axis``."""
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    R = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
    T = np.eye(4)
    T[:3, :3] = R
    p = np.zeros(3) if point is None else np.asarray(point, dtype=float)
    T[:3, 3] = p - R @ p
    return T


def pair_error_symmetric(Ti, Tj, Ei, Ej, points_j, n_turns: int, axis=(1.0, 0.0, 0.0)) -> float:
    """:func:`pair_error` modulo turns of 360/n about the world shaft axis (through 0)."""
    return min(
        pair_error(Ti, turn(axis, 2 * np.pi * k / n_turns) @ Tj, Ei, Ej, points_j)
        for k in range(n_turns)
    )


def all_pair_errors(true_T, est_T, views, n_turns: int = 1, skip=()) -> np.ndarray:
    """(n, n) matrix of pair errors (i row, j column), NaN on the diagonal / skipped views."""
    n = len(views)
    M = np.full((n, n), np.nan)
    for i in range(n):
        for j in range(n):
            if i == j or i in skip or j in skip:
                continue
            if n_turns > 1:
                M[i, j] = pair_error_symmetric(true_T[i], true_T[j], est_T[i], est_T[j],
                                               views[j].points, n_turns)
            else:
                M[i, j] = pair_error(true_T[i], true_T[j], est_T[i], est_T[j], views[j].points)
    return M
