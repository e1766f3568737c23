"""Parameters of segmentation (``recon_core.segmentation``) and sections
(``recon_core.sections``). Lengths in millimetres, angles in degrees, radii as r/R."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

MM = 1.0e6  # upper bound for lengths in millimetres (a kilometre)
Vec3 = tuple[float, float, float]


class HalfSpace(BaseModel):
    """``normal · p > offset_mm`` (hull frame when ``hull_frame`` is set on the region set)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    normal: Vec3 = Field(..., description="plane normal (any length, not zero)")
    offset_mm: float = Field(..., ge=-MM, le=MM, description="plane offset along the normal (mm)")

    @model_validator(mode="after")
    def _check(self) -> HalfSpace:
        if all(v == 0 for v in self.normal):
            raise ValueError("a half-space normal must not be zero")
        return self


class Box(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    lo_mm: Vec3 = Field(..., description="lower corner (mm)")
    hi_mm: Vec3 = Field(..., description="upper corner (mm)")

    @model_validator(mode="after")
    def _check(self) -> Box:
        if any(a > b for a, b in zip(self.lo_mm, self.hi_mm, strict=True)):
            raise ValueError("box: lo_mm must be <= hi_mm on every axis")
        return self


class SegmentationParams(BaseModel):
    """Propeller segmentation and hull regions."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    # -- propeller ------------------------------------------------------------------------
    blade_count: int | None = Field(None, ge=2, le=12, description="Z; None = detected (count)")
    axis_hint: Vec3 | None = Field(
        None, description="world direction the propeller frame's +x should point along (downstream)")
    blade0_hint: Vec3 | None = Field(
        None, description="world direction blade 0 should be nearest; None = world +y")
    voxel_mm: float | None = Field(
        None, gt=0.0, le=1000.0, description="voxel edge for the blade components (mm); None = 3 spacings")
    margin_mm: float | None = Field(
        None, gt=0.0, le=1000.0, description="radial clearance above the hub for blade cores (mm)")

    # -- hull -------------------------------------------------------------------------------
    up_hint: Vec3 | None = Field(None, description="world up direction of the hull; None = detected")
    bow_sign: Literal[1, -1] | None = Field(
        None, description="bow towards +x (1) or -x (-1) of the hull frame; None = detected")
    waterline_z_mm: float | None = Field(
        None, ge=-MM, le=MM, description="design waterline in the hull frame (mm); None = top 15 % out")
    detect_bulb: bool = Field(True, description="look for a bulbous bow")
    bulb_min_prominence: float = Field(
        0.01, gt=0.0, le=0.2, description="least bulb protrusion ahead of its neck (fraction of length)")
    regions_in_hull_frame: bool = Field(True, description="planes and boxes are in the hull frame")
    planes: dict[str, list[HalfSpace]] = Field(
        default_factory=dict, description="named regions: intersections of half-spaces")
    boxes: dict[str, Box] = Field(default_factory=dict, description="named box regions")


class SectionParams(BaseModel):
    """Planar hull sections, offsets and body plan; propeller blade sections."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    # -- hull -------------------------------------------------------------------------------
    station_spacing_mm: float | None = Field(
        None, gt=0.0, le=MM, description="station spacing (mm); None = station_count over the length")
    station_count: int = Field(21, ge=2, le=1000, description="stations over the length (count)")
    stations_x_mm: list[float] | None = Field(None, max_length=10000, description="explicit stations (mm)")
    waterline_spacing_mm: float | None = Field(
        None, gt=0.0, le=MM, description="waterline spacing (mm); None = waterline_count over the depth")
    waterline_count: int = Field(9, ge=1, le=1000, description="waterlines over the depth (count)")
    waterlines_z_mm: list[float] | None = Field(None, max_length=10000, description="explicit waterlines (mm)")
    buttocks_y_mm: list[float] = Field(default_factory=list, max_length=10000, description="buttocks (mm)")
    midship_x_mm: float | None = Field(
        None, ge=-MM, le=MM, description="midship for the body plan (mm); None = mid-length")

    # -- propeller ------------------------------------------------------------------------
    r_over_R: list[float] = Field(
        default_factory=lambda: [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95], min_length=1,
        max_length=200, description="blade-section radii (fractions of the tip radius)")
    radial_offsets: list[float] = Field(
        default_factory=lambda: [-0.01, -0.005, 0.0, 0.005, 0.01], min_length=1, max_length=21,
        description="offsets (fractions of R) of the extra sections of the local radial fit; holds 0")
    radial_fit_degree: int = Field(2, ge=0, le=4, description="degree of that fit")
    te_fit: tuple[float, float] = Field(
        (0.8, 0.95), description="chord fractions of the camber-line fit that places the TE")
    edge_fit: bool = Field(True, description="place the TE on the fitted camber line")
    chord_grid: int = Field(200, ge=20, le=5000, description="chordwise stations for the sides (count)")
    loop_points_per_side: int = Field(
        80, ge=8, le=2000, description="points per side of the resampled section loops (count)")
    curve_tol_mm: float = Field(0.05, gt=0.0, le=100.0, description="section curve fit tolerance (mm)")

    @model_validator(mode="after")
    def _check(self) -> SectionParams:
        if any(not 0.0 < x < 1.0 for x in self.r_over_R):
            raise ValueError("r_over_R values must lie in (0, 1)")
        if 0.0 not in self.radial_offsets:
            raise ValueError("radial_offsets must contain 0")
        if any(abs(o) > 0.1 for o in self.radial_offsets):
            raise ValueError("radial_offsets must lie within +-0.1")
        a, b = self.te_fit
        if not 0.0 < a < b <= 1.0:
            raise ValueError(f"te_fit must be 0 < a < b <= 1, got {self.te_fit}")
        return self
