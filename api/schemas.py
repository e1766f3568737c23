"""Request and response schemas of the HTTP API (``/v1``), with OpenAPI examples."""

from __future__ import annotations

import datetime as dt
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

StageName = Literal["ingest", "register", "filter", "mesh", "fit", "deviation", "export",
                    "report"]
JobStatus = Literal["queued", "running", "succeeded", "failed", "cancelled"]
StageStatus = Literal["pending", "queued", "running", "succeeded", "failed", "cancelled",
                      "skipped"]
Unit = Literal["mm", "cm", "m", "in", "ft"]

SHA = "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08"


class ErrorPublic(BaseModel):
    """Every 4xx/5xx answer: a stable code and a message naming the file and the problem."""

    code: str = Field(examples=["scan_unreadable"])
    message: str = Field(examples=["station3.e57: bad E57 signature"])
    detail: Any = None
    file: str | None = None
    offset: int | None = Field(None, description="bytes of the upload that have arrived")
    errors: list[dict[str, Any]] | None = None


# --------------------------------------------------------------------------- uploads


class UploadCreate(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [
        {"filename": "station1.e57", "size": 734003200, "sha256": SHA, "unit": "m"}]})

    filename: str = Field(min_length=1, max_length=1024,
                          description="display name; its extension selects the reader")
    size: int = Field(ge=0, description="bytes")
    sha256: str = Field(min_length=64, max_length=64, pattern="^[0-9a-fA-F]{64}$")
    unit: Unit | None = Field(None, description="length unit of the coordinates; default: "
                              "metres for E57 and LAS/LAZ, millimetres otherwise")


class UploadPublic(BaseModel):
    id: str
    filename: str
    size: int
    sha256: str
    unit: str | None
    status: Literal["receiving", "complete", "failed"]
    received: int = Field(description="bytes stored so far: the next chunk starts here")
    chunk_min_bytes: int = Field(description="smallest chunk except the last")
    chunk_max_bytes: int
    error: str | None = None
    scan: dict[str, Any] | None = Field(None, description="the header as probed on completion")
    job_id: str | None = None
    created_at: dt.datetime
    completed_at: dt.datetime | None = None
    expires_at: dt.datetime


# --------------------------------------------------------------------------- jobs


class JobInputRef(BaseModel):
    model_config = ConfigDict(extra="forbid")

    upload_id: str = Field(min_length=1, max_length=64)
    unit: Unit | None = None


class JobCreate(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [{
        "inputs": [{"upload_id": "5f0c9d0e4b7a4c61a1d9e3b0f3d0c2a1"},
                   {"upload_id": "0c1d2e3f405162738495a6b7c8d9e0f1", "unit": "mm"}],
        "params": {"object": {"kind": "propeller"}, "until": "report"},
        "callback_url": "https://example.com/hooks/hullscan"}]})

    inputs: list[JobInputRef] = Field(min_length=1, max_length=64,
                                      description="completed uploads, one per scanner station")
    params: dict[str, Any] = Field(default_factory=dict,
                                   description="job parameters; schema: GET /v1/options")
    callback_url: str | None = Field(None, max_length=2048,
                                     description="POSTed (signed) on success and failure")


class JobRestart(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [
        {"from_stage": "fit", "params": {"object": {"kind": "propeller"}}}]})

    from_stage: StageName | None = Field(None, description="default: the first unfinished")
    params: dict[str, Any] | None = Field(None, description="new parameters (replace the "
                                          "old ones); default: keep them")


class StagePublic(BaseModel):
    name: StageName
    status: StageStatus
    progress: float = Field(ge=0, le=1)
    message: str | None = None
    started_at: dt.datetime | None = None
    finished_at: dt.datetime | None = None
    seconds: float | None = None


class InputPublic(BaseModel):
    name: str
    sha256: str
    size: int
    unit: str | None = None


class ArtifactPublic(BaseModel):
    name: str = Field(examples=["surface.step"])
    size: int
    sha256: str
    media_type: str = Field(examples=["model/step"])
    stage: StageName
    url: str


class JobError(BaseModel):
    code: str = Field(examples=["registration_failed"])
    message: str


class JobPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [{
        "id": "4b1f0f6a0e2c4a57b1b3c9d1e2f30405", "status": "running", "run": 1,
        "current_stage": "register", "progress": 0.19, "error": None,
        "created_at": "2026-01-05T10:00:00Z", "started_at": "2026-01-05T10:00:01Z",
        "finished_at": None, "updated_at": "2026-01-05T10:00:09Z",
        "params": {"until": "report"}, "callback_url": None, "stages": [], "inputs": [],
        "artifacts": [], "links": {"self": "/v1/jobs/4b1f0f6a0e2c4a57b1b3c9d1e2f30405"}}]})

    id: str
    status: JobStatus
    run: int = Field(description="1, then + 1 on every restart")
    current_stage: StageName | None
    progress: float = Field(ge=0, le=1)
    error: JobError | None
    created_at: dt.datetime
    started_at: dt.datetime | None
    finished_at: dt.datetime | None
    updated_at: dt.datetime
    params: dict[str, Any]
    callback_url: str | None
    stages: list[StagePublic]
    inputs: list[InputPublic]
    artifacts: list[ArtifactPublic]
    links: dict[str, str]


class JobsPublic(BaseModel):
    items: list[JobPublic]
    next_cursor: str | None = Field(None, description="pass as ?cursor= for the next page")


class ArtifactsPublic(BaseModel):
    items: list[ArtifactPublic]


class WebhookDeliveryPublic(BaseModel):
    id: str
    event: str
    url: str
    status: Literal["pending", "delivered", "failed"]
    attempts: int
    log: list[dict[str, Any]]
    created_at: dt.datetime
    delivered_at: dt.datetime | None
    next_attempt_at: dt.datetime | None


class WebhookDeliveriesPublic(BaseModel):
    items: list[WebhookDeliveryPublic]


class TenantPublic(BaseModel):
    name: str
    webhook_secret: str = Field(description="HMAC-SHA256 key of X-Hullscan-Signature")


class Health(BaseModel):
    status: str
    checks: dict[str, str] = Field(default_factory=dict)
