"""Database rows → response schemas."""

from __future__ import annotations

from typing import Any
from urllib.parse import quote

from services.jobs import JobRows, job_progress
from services.models import Upload, WebhookDelivery
from services.settings import Settings
from services.storage import Storage
from services.uploads import chunk_min_bytes

from .schemas import (
    ArtifactPublic,
    InputPublic,
    JobError,
    JobPublic,
    StagePublic,
    UploadPublic,
    WebhookDeliveryPublic,
)


def upload_public(up: Upload, settings: Settings, storage: Storage) -> UploadPublic:
    return UploadPublic(
        id=up.id, filename=up.filename, size=up.size, sha256=up.sha256, unit=up.unit,
        status="complete" if up.status == "complete" else up.status,  # type: ignore[arg-type]
        received=up.received, chunk_min_bytes=chunk_min_bytes(settings, storage, up.size),
        chunk_max_bytes=settings.chunk_max_bytes, error=up.error, scan=up.scan_info,
        job_id=up.job_id, created_at=up.created_at, completed_at=up.completed_at,
        expires_at=up.expires_at)


def artifact_public(job_id: str, a: Any) -> ArtifactPublic:
    return ArtifactPublic(name=a.name, size=a.size, sha256=a.sha256, media_type=a.media_type,
                          stage=a.stage, url=f"/v1/jobs/{job_id}/artifacts/{quote(a.name)}")


def job_public(rows: JobRows) -> JobPublic:
    job = rows.job
    base = f"/v1/jobs/{job.id}"
    return JobPublic(
        id=job.id, status=job.status, run=job.run, current_stage=job.current_stage,
        progress=job_progress(job, rows.stages),
        error=JobError(code=job.error_code, message=job.error_message or "")
        if job.error_code else None,
        created_at=job.created_at, started_at=job.started_at, finished_at=job.finished_at,
        updated_at=job.updated_at, params=job.params, callback_url=job.callback_url,
        stages=[StagePublic(name=st.name, status=st.status,
                            progress=1.0 if st.status == "succeeded" else
                            min(max(st.progress, 0.0), 1.0),
                            message=st.message, started_at=st.started_at,
                            finished_at=st.finished_at, seconds=st.seconds)
                for st in rows.stages],
        inputs=[InputPublic(name=i.name, sha256=i.sha256, size=i.size, unit=i.unit)
                for i in rows.inputs],
        artifacts=[artifact_public(job.id, a) for a in rows.artifacts],
        links={"self": base, "events": f"{base}/events", "report": f"{base}/report",
               "artifacts": f"{base}/artifacts", "cancel": f"{base}/cancel",
               "restart": f"{base}/restart"})


def delivery_public(d: WebhookDelivery) -> WebhookDeliveryPublic:
    return WebhookDeliveryPublic(
        id=d.id, event=d.event, url=d.url, status=d.status,  # type: ignore[arg-type]
        attempts=d.attempts, log=list(d.log or []), created_at=d.created_at,
        delivered_at=d.delivered_at,
        next_attempt_at=d.next_attempt_at if d.status == "pending" else None)
