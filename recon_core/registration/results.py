"""Result types of the multi-view registration (frozen dataclasses, JSON via ``to_dict``)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class ViewRegistration:
    """One view's outcome.

    Attributes:
        name: the view's name.
        T_world_view: (4, 4) float64 pose, mm (identity for the reference view unless
            the poses come from hints).
        converged: the view is registered and the joint refinement converged (its last
            step moved no view by more than a hundredth of the noise); False when it
            stopped at its iteration cap still moving (a warning says by how much).
        fitness: share of the view's points lying on some other registered view.
        inlier_rmse_mm: RMS point-to-plane distance of those points.
        failed: the view did not register and is left out of the merge.
        reason: why it failed ("" otherwise).
        weakly_constrained: registered, but all its overlaps together leave a motion
            nearly free (:func:`.confidence.view_constraints`): the pose may be off
            along it by up to about ``slip_mm`` without the residuals showing it.
        slip_mm: the view's slip along its weakest motion at one noise sigma of extra
            RMS residual (None for the reference view, a failed view, or no joint step).
        constraint: :class:`.confidence.ViewConstraint` as a dict (weakest motion,
            eigenvalues, threshold), or None.
        constraint_note: one line saying why it is flagged ("" otherwise).
        despiked: raw points the registration left out as spikes (:mod:`.despike`;
            the scan keeps them: filtering decides what the merged cloud keeps).
    """

    name: str
    T_world_view: np.ndarray
    converged: bool
    fitness: float
    inlier_rmse_mm: float
    failed: bool
    reason: str = ""
    weakly_constrained: bool = False
    slip_mm: float | None = None
    constraint: dict | None = None
    constraint_note: str = ""
    despiked: int = 0

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "T_world_view": np.asarray(self.T_world_view).tolist(),
            "converged": self.converged,
            "fitness": _num(self.fitness),
            "inlier_rmse_mm": _num(self.inlier_rmse_mm),
            "failed": self.failed,
            "reason": self.reason,
            "weakly_constrained": self.weakly_constrained,
            "slip_mm": _num(self.slip_mm) if self.slip_mm is not None else None,
            "constraint": self.constraint,
            "constraint_note": self.constraint_note,
            "despiked": self.despiked,
        }


@dataclass(frozen=True, eq=False)
class PairRegistration:
    """One pair at the final poses.

    Attributes:
        i, j: view indices (i < j).
        overlap: larger of the two inlier shares (of i on j, of j on i).
        residual_mm: RMS point-to-plane distance of the inliers.
        fitness: share of j's points with an inlier on i.
        used: the pair took part in the final (joint) solution.
        T_i_j: (4, 4) relative pose at the final poses, maps j into i.
        confidence: :class:`.confidence.Confidence` as a dict, or None.
    """

    i: int
    j: int
    overlap: float
    residual_mm: float
    fitness: float
    used: bool
    T_i_j: np.ndarray
    confidence: dict | None = None

    def to_dict(self) -> dict:
        return {
            "i": self.i,
            "j": self.j,
            "overlap": _num(self.overlap),
            "residual_mm": _num(self.residual_mm),
            "fitness": _num(self.fitness),
            "used": self.used,
            "T_i_j": np.asarray(self.T_i_j).tolist(),
            "confidence": self.confidence,
        }


@dataclass(frozen=True, eq=False)
class MultiViewResult:
    """Registration of all views into one frame.

    Attributes:
        views: per input view, in input order.
        pairs: the pairs tried or used.
        reference: index of the reference view (its frame is the world unless hints).
        warnings: human-readable notes (failed views, weak geometry, ...).
        timings: wall seconds per step.
        voxels_mm: (coarse, fine) voxel edges used.
    """

    views: tuple[ViewRegistration, ...]
    pairs: tuple[PairRegistration, ...]
    reference: int
    warnings: tuple[str, ...] = ()
    timings: dict[str, float] = field(default_factory=dict)
    voxels_mm: tuple[float, float] = (0.0, 0.0)

    @property
    def T_world_view(self) -> list[np.ndarray]:
        return [v.T_world_view for v in self.views]

    @property
    def failed(self) -> list[int]:
        return [k for k, v in enumerate(self.views) if v.failed]

    def to_dict(self) -> dict:
        return {
            "views": [v.to_dict() for v in self.views],
            "pairs": [p.to_dict() for p in self.pairs],
            "reference": self.reference,
            "warnings": list(self.warnings),
            "timings": dict(self.timings),
            "voxels_mm": list(self.voxels_mm),
        }


def _num(x: float | None) -> float | None:
    """JSON-safe float (inf / nan become None; None, what strict JSON made of them in a
    pair result read back from a workspace, stays None)."""
    if x is None:
        return None
    x = float(x)
    return x if np.isfinite(x) else None
