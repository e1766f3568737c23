"""Typed results of the client: frozen dataclasses built from the API's JSON."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

TERMINAL = frozenset({"succeeded", "failed", "cancelled"})


def _t(d: dict[str, Any], k: str) -> Any:
    return d.get(k)


@dataclass(frozen=True)
class UploadInfo:
    """A resumable upload (``UploadPublic``): ``received`` bytes have arrived."""

    id: str
    filename: str
    size: int
    sha256: str
    status: str
    received: int
    chunk_min_bytes: int
    chunk_max_bytes: int
    unit: str | None = None
    error: str | None = None
    scan: dict[str, Any] | None = None
    job_id: str | None = None

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> UploadInfo:
        return cls(id=d["id"], filename=d["filename"], size=int(d["size"]), sha256=d["sha256"],
                   status=d["status"], received=int(d["received"]),
                   chunk_min_bytes=int(d.get("chunk_min_bytes", 1)),
                   chunk_max_bytes=int(d.get("chunk_max_bytes", 1 << 29)), unit=_t(d, "unit"),
                   error=_t(d, "error"), scan=_t(d, "scan"), job_id=_t(d, "job_id"))


@dataclass(frozen=True)
class StageInfo:
    name: str
    status: str
    progress: float
    message: str | None = None
    seconds: float | None = None


@dataclass(frozen=True)
class ArtifactInfo:
    """An output file of a job; ``url`` is relative to the service's base URL."""

    name: str
    size: int
    sha256: str
    media_type: str
    stage: str
    url: str


@dataclass(frozen=True)
class JobInfo:
    """A job (``JobPublic``)."""

    id: str
    status: str
    run: int
    current_stage: str | None
    progress: float
    error_code: str | None
    error_message: str | None
    stages: tuple[StageInfo, ...]
    artifacts: tuple[ArtifactInfo, ...]
    params: dict[str, Any] = field(default_factory=dict)
    links: dict[str, str] = field(default_factory=dict)
    created_at: str | None = None
    finished_at: str | None = None

    @property
    def done(self) -> bool:
        """True once the job is succeeded, failed or cancelled."""
        return self.status in TERMINAL

    def artifact(self, name: str) -> ArtifactInfo | None:
        return next((a for a in self.artifacts if a.name == name), None)

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> JobInfo:
        err = d.get("error") or {}
        return cls(
            id=d["id"], status=d["status"], run=int(d.get("run", 1)),
            current_stage=d.get("current_stage"), progress=float(d.get("progress", 0.0)),
            error_code=err.get("code"), error_message=err.get("message"),
            stages=tuple(StageInfo(s["name"], s["status"], float(s.get("progress", 0.0)),
                                   s.get("message"), s.get("seconds"))
                         for s in d.get("stages", [])),
            artifacts=tuple(ArtifactInfo(a["name"], int(a["size"]), a["sha256"],
                                         a.get("media_type", "application/octet-stream"),
                                         a.get("stage", ""), a["url"])
                            for a in d.get("artifacts", [])),
            params=d.get("params") or {}, links=d.get("links") or {},
            created_at=d.get("created_at"), finished_at=d.get("finished_at"))


@dataclass(frozen=True)
class JobEvent:
    """One server-sent event of ``/v1/jobs/{id}/events`` (``job``, ``status``, ``stage``,
    ``progress``, ``end``, ``timeout``, ``deleted``)."""

    event: str
    data: dict[str, Any]
    id: str | None = None


@dataclass(frozen=True)
class JobProgress:
    """What a ``wait`` progress callback receives after every event."""

    job_id: str
    status: str
    progress: float
    stage: str | None
    stage_progress: float | None
    message: str | None
    event: str
