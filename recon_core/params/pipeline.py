"""The job parameters: one sub-model per stage, composed."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

Stage = Literal["ingest", "register", "filter", "mesh", "fit", "deviation", "export", "report"]


class ObjectParams(BaseModel):
    """What was scanned; decides how the surfaces are modelled."""

    model_config = ConfigDict(extra="forbid")

    kind: Literal["auto", "propeller", "hull", "generic"] = Field(
        "auto", description="propeller: hub + blades from cylindrical sections; hull: stations/"
        "waterlines and a skinned side; generic: least-squares patches; auto: detected")


class PipelineParams(BaseModel):
    """Every parameter of a job. Unknown keys are refused (HTTP 422)."""

    model_config = ConfigDict(extra="forbid", json_schema_extra={
        "examples": [{"object": {"kind": "propeller"}, "until": "report"}]})

    object: ObjectParams = Field(default_factory=ObjectParams)
    until: Stage = Field("report", description="stop after this stage (a partial job)")
