"""What traditional modelling produces: named B-spline patches and the object's figures."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..bspline import SurfaceArrays


@dataclass(frozen=True, eq=False)
class Patch:
    """One fitted surface patch.

    Attributes:
        name: "hub", "blade_0", "port_side", "bulb", ...
        arrays: the surface (mm) as :class:`SurfaceArrays`.
        route: "skinned" (through section curves) or "lsq" (direct least squares).
        rms_mm, max_mm: achieved deviation of the fitted data (section points for a
            skinned patch, scattered points for a least-squares one).
        n_points: data points the fit used.
        converged: the fit met its tolerance.
        point_index: (K,) indices into the modelled cloud of the points the patch
            stands for (its region), or None.
    """

    name: str
    arrays: SurfaceArrays
    route: str
    rms_mm: float
    max_mm: float
    n_points: int
    converged: bool
    point_index: np.ndarray | None = None

    def to_dict(self) -> dict:
        a = self.arrays
        return {
            "name": self.name, "route": self.route,
            "degree": [a.degree_u, a.degree_v],
            "n_ctrl": [int(a.ctrl.shape[0]), int(a.ctrl.shape[1])],
            "rational": a.weights is not None,
            "rms_mm": float(self.rms_mm), "max_mm": float(self.max_mm),
            "n_points": int(self.n_points), "converged": bool(self.converged),
        }


@dataclass(frozen=True, eq=False)
class ModelResult:
    """The traditional model of one object.

    Attributes:
        kind: "propeller", "hull" or "generic".
        patches: the fitted patches.
        summary: JSON-ready figures of the object (propeller: Z, D, hub radius,
            handedness, the blade table; hull: main dimensions, bulb).
        sections: :class:`recon_core.sections.Section` lists by name ("stations",
            "waterlines", "blade_sections", ...), in the world frame.
        frame: (4, 4) the object frame in the world (``T_world_prop`` / ``T_world_hull``).
        tables: extra results for files (``BladeTable``, ``OffsetsTable``).
        warnings: human-readable notes.
    """

    kind: str
    patches: tuple[Patch, ...]
    summary: dict
    sections: dict = field(default_factory=dict)
    frame: np.ndarray = field(default_factory=lambda: np.eye(4))
    tables: dict = field(default_factory=dict)
    warnings: tuple[str, ...] = ()
