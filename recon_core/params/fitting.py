"""Parameters of the fitting stage (``recon_core.fitting``).

Three routes: section curves (``curve``), skinning through sections (``skin``; its
section fit takes the ``curve`` values) and direct least-squares patches
(``surface``). Tolerances are point-to-fit distances in millimetres, judged per knot
span (curves) or knot cell (surfaces) by the ``*_measure`` statistic.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

MM = 1.0e6  # upper bound for lengths in millimetres (a kilometre)


class CurveFitParams(BaseModel):
    """Least-squares section curves refined by knot insertion (NURBS Book §9.4.1)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    degree: int = Field(3, ge=1, le=7, description="polynomial degree p")
    tol_mm: float = Field(0.1, gt=0.0, le=MM, description="residual tolerance per knot span (mm)")
    tol_measure: Literal["max", "rms"] = Field(
        "max", description="span statistic compared with tol_mm: largest or RMS point distance"
    )
    n_ctrl_init: int | None = Field(
        None, ge=2, le=10000, description="initial control points (count); None = degree + 2"
    )
    max_ctrl: int = Field(100, ge=2, le=10000, description="cap on control points (count)")
    fixed_ends: bool = Field(
        True, description="interpolate the first and last point of open sections"
    )
    param_correction: int = Field(
        2, ge=0, le=20, description="(project points, solve again) rounds per iteration (count)"
    )
    newton_steps: int = Field(2, ge=0, le=20, description="Newton steps per projection (count)")
    max_iterations: int = Field(50, ge=1, le=1000, description="knot-insertion iterations (count)")
    smoothing: float = Field(
        0.0, ge=0.0, le=1.0, description="bending energy relative to the data term (dimensionless)"
    )


class SkinParams(BaseModel):
    """Skinning through compatible sections (NURBS Book §10.3)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    degree_v: int = Field(3, ge=1, le=7, description="degree across the sections")
    n_ctrl_v: int | None = Field(
        None,
        ge=2,
        le=10000,
        description="control points across (count); None = interpolate the sections",
    )
    fixed_ends: bool = Field(
        False,
        description="interpolate the end points of every section (pins the surface to noisy points)",
    )
    projection_steps: int = Field(
        3, ge=0, le=20, description="Gauss-Newton steps of the final point-to-surface distances"
    )


class SurfaceFitParams(BaseModel):
    """Direct least-squares patches with thin-plate smoothing (Weiss et al. 2002)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    base: Literal["auto", "plane", "cylinder"] = Field(
        "auto",
        description="parameter base: PCA plane, fitted cylinder, or chosen by the segment kind",
    )
    periodic_u: bool | None = Field(
        None,
        description="cylinder base: closed in the angle; None = when the data go all the way round",
    )
    degree_u: int = Field(3, ge=1, le=5, description="degree in u")
    degree_v: int = Field(3, ge=1, le=5, description="degree in v")
    n_ctrl_u_init: int = Field(8, ge=2, le=1000, description="initial control points in u (count)")
    n_ctrl_v_init: int = Field(8, ge=2, le=1000, description="initial control points in v (count)")
    max_ctrl_u: int = Field(60, ge=2, le=1000, description="cap on control points in u (count)")
    max_ctrl_v: int = Field(60, ge=2, le=1000, description="cap on control points in v (count)")
    tol_mm: float = Field(0.5, gt=0.0, le=MM, description="residual tolerance per knot cell (mm)")
    tol_measure: Literal["rms", "max"] = Field(
        "rms", description="cell statistic compared with tol_mm (rms: robust to scan noise)"
    )
    min_cell_points: int = Field(
        20,
        ge=1,
        le=100000,
        description="cells with fewer points are not judged (rms measure; count)",
    )
    significance: float = Field(
        3.0, ge=0.0, le=10.0,
        description="rms measure: a cell is over tol_mm only if its RMS minus this many standard "
        "errors (rms / sqrt(2 n)) is (dimensionless; 0 = plain comparison)",
    )
    smoothing: float = Field(
        1e-3,
        ge=0.0,
        le=1.0,
        description="thin-plate weight relative to the data term (dimensionless)",
    )
    param_correction: int = Field(
        1, ge=0, le=20, description="(project points, solve again) rounds per iteration (count)"
    )
    gn_steps: int = Field(2, ge=0, le=20, description="Gauss-Newton steps per projection (count)")
    max_iterations: int = Field(10, ge=1, le=100, description="knot-insertion iterations (count)")

    @model_validator(mode="after")
    def _caps(self) -> SurfaceFitParams:
        if self.n_ctrl_u_init > self.max_ctrl_u or self.n_ctrl_v_init > self.max_ctrl_v:
            raise ValueError("initial control points exceed max_ctrl_u / max_ctrl_v")
        return self


class FitParams(BaseModel):
    """The fitting stage: one sub-model per route."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    curve: CurveFitParams = Field(default_factory=CurveFitParams)
    skin: SkinParams = Field(default_factory=SkinParams)
    surface: SurfaceFitParams = Field(default_factory=SurfaceFitParams)

    @model_validator(mode="after")
    def _curve_caps(self) -> FitParams:
        if self.curve.n_ctrl_init is not None and self.curve.n_ctrl_init > self.curve.max_ctrl:
            raise ValueError("curve.n_ctrl_init exceeds curve.max_ctrl")
        return self
