"""Parameters of the export stage (``recon_core.export``).

The CAD files (STEP AP214, IGES 5.3) carry the fitted patches as B-spline faces,
sewn into open shells (optionally trimmed and joined where patches intersect); the
mesh files carry the fast-modelling mesh with its deviation scalars.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

CadFormat = Literal["step", "iges", "3dm", "geomdl_json"]
MeshFormat = Literal["ply", "stl", "obj"]


class ExportParams(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    cad_formats: tuple[CadFormat, ...] = Field(
        ("step", "iges", "3dm", "geomdl_json"),
        max_length=4,
        description="surface files to write: STEP AP214, IGES 5.3, Rhino 3DM, geomdl JSON",
    )
    mesh_formats: tuple[MeshFormat, ...] = Field(
        ("ply", "stl"), max_length=3, description="mesh files to write (PLY binary, STL, OBJ)"
    )
    sew: bool = Field(True, description="sew neighbouring patches into one shell")
    sew_tolerance_mm: float = Field(
        0.1,
        gt=0.0,
        le=10.0,
        description="edges closer than this are merged (mm); take it from the fit (0.05-0.5)",
    )
    trim: bool = Field(
        False,
        description="split intersecting patches (blade roots in the hub) and keep the outer parts",
    )
    stl_binary: bool = Field(True, description="binary STL (float32) rather than ASCII")
    product_name: str = Field(
        "hullscan", min_length=1, max_length=200, description="STEP product / IGES shape name"
    )
    verify: bool = Field(True, description="read every CAD file back and check it")
    verify_samples: int = Field(
        1000, ge=10, le=100_000, description="points sampled on each read-back face"
    )
    verify_tolerance_mm: float = Field(
        1e-4, gt=0.0, le=1.0, description="largest accepted sample deviation on read-back (mm)"
    )
    reference_deflection_mm: float = Field(
        0.05,
        gt=0.0,
        le=10.0,
        description="chordal deflection when a CAD reference model is tessellated (mm)",
    )
