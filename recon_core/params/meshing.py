"""Parameters of the fast-modelling stage (``recon_core.meshing``).

Lengths given as multiples of the point spacing (median nearest-neighbour distance of
the merged cloud, estimated by the stage) carry ``_spacings`` in their names.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class MeshParams(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    method: Literal["poisson", "ball_pivoting"] = Field(
        "poisson", description="screened Poisson (Kazhdan & Hoppe 2013) or ball pivoting"
    )

    # -- screened Poisson ---------------------------------------------------------------
    depth: int | None = Field(
        None, ge=4, le=14, description="octree depth; None = chosen from the point spacing"
    )
    depth_min: int = Field(6, ge=4, le=14, description="lowest depth chosen from the spacing")
    depth_max: int = Field(10, ge=4, le=14, description="highest depth chosen from the spacing")
    cell_spacings: float = Field(
        2.0, gt=0.1, le=100.0,
        description="target finest cell edge in point spacings (2: a mesh no denser than the "
                    "scan's noise needs; 1 gives ~4x the triangles, measured on VP1304 no "
                    "more accurate)",
    )
    scale: float = Field(
        1.1, ge=1.0, le=4.0, description="Poisson cube edge / samples' bounding cube edge (ratio)"
    )
    density_quantile: float = Field(
        0.02, ge=0.0, lt=1.0, description="drop vertices below this quantile of Poisson density"
    )
    trim_distance_spacings: float = Field(
        2.0,
        gt=0.0,
        le=1000.0,
        description="drop vertices and triangles farther than this from every input point (spacings)",
    )
    memory_limit_gb: float | None = Field(
        None,
        gt=0.0,
        le=4096.0,
        description="refuse Poisson above this estimate (GB); None = fraction below",
    )
    memory_fraction: float = Field(
        0.5, gt=0.0, le=1.0, description="default limit: this fraction of the available memory"
    )

    # -- ball pivoting ------------------------------------------------------------------
    bpa_radii_spacings: tuple[float, ...] = Field(
        (1.0, 2.0, 4.0), min_length=1, max_length=8, description="ball radii in point spacings"
    )

    # -- clean-up -------------------------------------------------------------------------
    repair: bool = Field(True, description="remove duplicated / degenerate / non-manifold parts")
    min_component_fraction: float = Field(
        0.01, ge=0.0, lt=1.0, description="drop components with fewer triangles than this fraction"
    )
    smooth_iterations: int = Field(0, ge=0, le=1000, description="Taubin iterations (0 = none)")
    taubin_lambda: float = Field(0.5, gt=0.0, lt=1.0, description="Taubin λ (dimensionless)")
    taubin_mu: float = Field(
        -0.53, gt=-1.0, lt=0.0, description="Taubin μ (dimensionless), |μ| > λ"
    )

    @model_validator(mode="after")
    def _check(self) -> MeshParams:
        if self.depth_min > self.depth_max:
            raise ValueError(f"depth_min {self.depth_min} > depth_max {self.depth_max}")
        if -self.taubin_mu <= self.taubin_lambda:
            raise ValueError(
                f"Taubin needs |mu| > lambda, got mu={self.taubin_mu}, lambda={self.taubin_lambda}"
            )
        if any(r <= 0 for r in self.bpa_radii_spacings):
            raise ValueError("ball radii must be positive")
        return self
