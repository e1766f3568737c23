"""Parameters of the deviation analysis (``recon_core.deviation``). Only pydantic here."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class DeviationParams(BaseModel):
    """Signed point-to-surface deviation: projection, statistics, pictures.

    Every length is in millimetres.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    tolerance_mm: float = Field(
        default=1.0,
        gt=0,
        le=1000,
        description="Surface tolerance: share of points within ±tolerance_mm",
    )
    required_share: float = Field(
        default=0.95, gt=0.0, le=1.0,
        description="verdict: the share of points (fraction) that must lie within ±tolerance_mm")
    histogram_bins: int = Field(default=41, ge=2, le=2000, description="Number of histogram bins")
    histogram_range: Literal["symmetric", "data"] = Field(
        default="symmetric",
        description="symmetric: ±max|d| (or ±histogram_limit_mm); data: [min d, max d]",
    )
    histogram_limit_mm: float | None = Field(
        default=None,
        gt=0,
        description="Fixed histogram range ±limit (points beyond are counted apart)",
    )
    color_range_mm: tuple[float, float] | None = Field(
        default=None, description="Colour scale (low, high) in mm; default ±max(|p1|, |p99|)"
    )
    colormap: str = Field(
        default="RdBu_r", min_length=1, description="matplotlib diverging colormap"
    )
    outside_margin_mm: float = Field(
        default=1.0,
        ge=0,
        description="A point whose foot point is held on a patch edge and that lies more than "
        "this beyond the edge is 'outside' (not covered by the surface), not a deviation",
    )
    seed_triangles: int = Field(
        default=200_000, ge=1_000, le=20_000_000, description="Triangles of the seed tessellation"
    )
    newton_tol_mm: float = Field(
        default=1e-4,
        gt=0,
        le=1.0,
        description="Newton stops when its step on the surface is below this",
    )
    newton_foot_tol_mm: float = Field(
        default=1e-3,
        gt=0,
        le=1.0,
        description="Foot points along the surface to this; a Newton step whose error bounds "
        "guarantee it (and 1e-10 mm in the distance) ends the iteration",
    )
    newton_max_iter: int = Field(default=20, ge=1, le=200, description="Newton iterations at most")
    image_width_px: int = Field(
        default=1600, ge=200, le=8000, description="Deviation picture width"
    )
    image_height_px: int = Field(
        default=1000, ge=200, le=8000, description="Deviation picture height"
    )
    view_direction: tuple[float, float, float] | None = Field(
        default=None,
        description="Viewing direction of the picture; default: the axis of least extent",
    )
    point_size_px: int = Field(
        default=1,
        ge=0,
        le=8,
        description="Gap filling in the picture: empty pixels within this radius "
        "take the nearest point's colour",
    )
    reference_unit: Literal["mm", "cm", "m", "in"] = Field(
        default="mm", description="Unit of a reference mesh file (STL / OBJ carry none)"
    )
    cad_deflection_mm: float = Field(
        default=0.05,
        gt=0,
        le=100,
        description="Tessellation deflection for a STEP / IGES reference",
    )

    @model_validator(mode="after")
    def _check(self) -> DeviationParams:
        if self.color_range_mm is not None and not self.color_range_mm[0] < self.color_range_mm[1]:
            raise ValueError("color_range_mm must be (low, high) with low < high")
        if self.view_direction is not None and all(c == 0 for c in self.view_direction):
            raise ValueError("view_direction must not be the zero vector")
        return self
