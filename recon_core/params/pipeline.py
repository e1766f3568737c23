"""The job parameters: one sub-model per stage, composed."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from .deviation import DeviationParams
from .export import ExportParams
from .filtering import FilterParams
from .fitting import FitParams
from .io import IngestParams
from .meshing import MeshParams
from .registration import RegistrationParams
from .sections import SectionParams, SegmentationParams

Stage = Literal["ingest", "register", "filter", "mesh", "fit", "deviation", "export", "report"]


class ObjectParams(BaseModel):
    """What was scanned; decides how the surfaces are modelled."""

    model_config = ConfigDict(extra="forbid")

    kind: Literal["auto", "propeller", "hull", "generic"] = Field(
        "auto",
        description="propeller: hub + blades from cylindrical sections; hull: stations/"
        "waterlines and a skinned side; generic: least-squares patches; auto: detected",
    )


class PipelineParams(BaseModel):
    """Every parameter of a job. Unknown keys are refused (HTTP 422)."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "object": {"kind": "propeller"},
                    "deviation": {"tolerance_mm": 0.5},
                    "until": "report",
                }
            ]
        },
    )

    object: ObjectParams = Field(default_factory=ObjectParams)
    ingest: IngestParams = Field(default_factory=IngestParams)
    registration: RegistrationParams = Field(default_factory=RegistrationParams)
    filtering: FilterParams = Field(default_factory=FilterParams)
    meshing: MeshParams = Field(default_factory=MeshParams)
    segmentation: SegmentationParams = Field(default_factory=SegmentationParams)
    sections: SectionParams = Field(default_factory=SectionParams)
    fitting: FitParams = Field(default_factory=FitParams)
    deviation: DeviationParams = Field(default_factory=DeviationParams)
    export: ExportParams = Field(default_factory=ExportParams)
    until: Stage = Field("report", description="stop after this stage (a partial job)")
