"""Jobs: create (JSON with upload ids, or multipart with small scans), list, get,
cancel, restart, delete, webhook deliveries."""

from __future__ import annotations

import base64
import datetime as dt
import json
import shutil
import tempfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Header, Query, Request, Response
from pydantic import ValidationError
from sqlalchemy import select
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile

from services.db import session_scope
from services.errors import (
    BadRequest,
    Conflict,
    Invalid,
    LengthRequired,
    NotFound,
    ServiceError,
    TooLarge,
    UnsupportedFormat,
)
from services.inputs import job_key
from services.jobs import (
    cancel_job,
    delete_job,
    get_job,
    list_jobs,
    load_job_rows,
    restart_job,
)
from services.models import Job, WebhookDelivery
from services.queue import send_steps
from services.settings import Settings
from services.storage import Storage
from services.submit import (
    check_callback,
    request_fingerprint,
    stage_file,
    submit_job,
    validate_params,
)

from ..deps import SettingsDep, StorageDep, TenantCtx, TenantDep
from ..errors import ERROR_RESPONSES
from ..schemas import (
    JobCreate,
    JobPublic,
    JobRestart,
    JobsPublic,
    JobStatus,
    WebhookDeliveriesPublic,
)
from ..views import delivery_public, job_public

router = APIRouter(prefix="/v1/jobs", tags=["jobs"], responses=ERROR_RESPONSES)

MAX_JSON_BYTES = 1 << 20

_MULTIPART_SCHEMA = {
    "type": "object", "required": ["files"],
    "properties": {
        "files": {"type": "array", "items": {"type": "string", "format": "binary"},
                  "description": "scan files (one per station), each at most "
                                 "max_inline_bytes; larger scans: resumable uploads"},
        "params": {"type": "string", "description": "job parameters as JSON",
                   "example": '{"until": "report"}'},
        "units": {"type": "string", "description": "JSON list of units, one per file",
                  "example": '["m"]'},
        "callback_url": {"type": "string"},
    }}


def _load(s: Session, tenant: TenantCtx, job_id: str) -> Job:
    j = get_job(s, tenant.id, job_id)
    if j is None:
        raise NotFound(f"job {job_id} not found")
    return j


def _public(s: Session, job_id: str, tenant_id: str | None = None) -> JobPublic:
    s.flush()
    rows = load_job_rows(s, [job_id], tenant_id).get(job_id)
    if rows is None:
        raise NotFound(f"job {job_id} not found")
    return job_public(rows)


def _check_key(key: str | None) -> str | None:
    if key is not None and not (1 <= len(key) <= 255):
        raise BadRequest("Idempotency-Key must be 1..255 characters")
    return key


async def _create_json(request: Request, settings: Settings, storage: Storage,
                       tenant: TenantCtx, key: str | None) -> tuple[JobPublic, bool]:
    body = bytearray()
    async for piece in request.stream():
        body += piece
        if len(body) > MAX_JSON_BYTES:
            raise TooLarge("JSON body larger than 1 MiB; send scans as uploads")
    try:
        req = JobCreate.model_validate_json(bytes(body) or b"{}")
    except ValidationError as e:
        errs = [{"loc": list(x["loc"]), "msg": x["msg"], "type": x["type"]} for x in e.errors()]
        where = ".".join(str(p) for p in errs[0]["loc"]) or "body"
        raise Invalid(f"{where}: {errs[0]['msg']}", code="invalid_request", errors=errs) from e
    params = validate_params(req.params)
    callback = check_callback(settings, req.callback_url)
    refs = [(r.upload_id, r.unit) for r in req.inputs]
    fp = request_fingerprint(params, callback, [list(r) for r in refs])
    rows, replayed = await run_in_threadpool(
        submit_job, settings, storage, tenant.id, params=params, callback=callback, key=key,
        fingerprint=fp, refs=refs)
    return job_public(rows), replayed


async def _create_multipart(request: Request, settings: Settings, storage: Storage,
                            tenant: TenantCtx, key: str | None) -> tuple[JobPublic, bool]:
    length = request.headers.get("content-length")
    if length is None:
        raise LengthRequired("multipart job requests need a Content-Length")
    limit = settings.max_inline_bytes * settings.max_inputs + (1 << 20)
    if not length.isdigit() or int(length) > limit:
        raise TooLarge(f"request body of {length} bytes is more than {limit}; send large "
                       "scans as resumable uploads (POST /v1/uploads)")
    try:
        form = await request.form(max_files=settings.max_inputs, max_fields=16,
                                  max_part_size=1 << 20)
    except ServiceError:
        raise
    except Exception as e:  # noqa: BLE001 - starlette raises several parse errors
        raise BadRequest(f"malformed multipart body: {e}", code="bad_multipart") from e
    try:
        files = [v for v in form.getlist("files") if isinstance(v, UploadFile)]
        if not files:
            raise Invalid("multipart job needs at least one 'files' part", code="no_inputs")
        params = validate_params(_json_field(form.get("params"), "params", {}))
        units = _json_field(form.get("units"), "units", [None] * len(files))
        if not isinstance(units, list) or len(units) != len(files):
            raise Invalid("units must be a JSON list with one entry per file",
                          code="invalid_request")
        cb = form.get("callback_url")
        callback = check_callback(settings, cb if isinstance(cb, str) else None)
        tmp = Path(tempfile.mkdtemp(prefix="hullscan-post-"))
        try:
            staged = []
            for k, (f, u) in enumerate(zip(files, units, strict=True)):
                staged.append(await run_in_threadpool(stage_file, f, u, settings, tmp, k))
            fp = request_fingerprint(params, callback,
                                     [[x.name, x.sha256, x.unit] for x, _, _ in staged])
            rows, replayed = await run_in_threadpool(
                submit_job, settings, storage, tenant.id, params=params, callback=callback,
                key=key, fingerprint=fp, staged=staged)
            return job_public(rows), replayed
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    finally:
        await form.close()


def _json_field(v: Any, name: str, default: Any) -> Any:
    if v is None or v == "":
        return default
    if not isinstance(v, str):
        raise Invalid(f"{name} must be a JSON text field", code="invalid_request")
    try:
        return json.loads(v)
    except json.JSONDecodeError as e:
        raise Invalid(f"{name}: not valid JSON ({e.msg})", code="invalid_request") from e


@router.post("", status_code=202, response_model=JobPublic,
             summary="Create a job from uploads (JSON) or small scans (multipart)",
             openapi_extra={"requestBody": {"required": True, "content": {
                 "application/json": {"schema": {"$ref": "#/components/schemas/JobCreate"}},
                 "multipart/form-data": {"schema": _MULTIPART_SCHEMA}}}})
async def create(request: Request, tenant: TenantDep, settings: SettingsDep,
                 storage: StorageDep, response: Response,
                 idempotency_key: Annotated[str | None, Header()] = None) -> JobPublic:
    key = _check_key(idempotency_key)
    ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype == "multipart/form-data":
        out, replayed = await _create_multipart(request, settings, storage, tenant, key)
    elif ctype in ("application/json", ""):
        out, replayed = await _create_json(request, settings, storage, tenant, key)
    else:
        raise UnsupportedFormat(f"Content-Type {ctype!r}: use application/json or "
                                "multipart/form-data", code="unsupported_media_type")
    response.headers["Location"] = f"/v1/jobs/{out.id}"
    if replayed:
        response.headers["Idempotent-Replayed"] = "true"
    return out


def _encode_cursor(j: Job) -> str:
    raw = f"{j.created_at.isoformat()}|{j.id}".encode()
    return base64.urlsafe_b64encode(raw).decode().rstrip("=")


def _decode_cursor(c: str) -> tuple[dt.datetime, str]:
    try:
        raw = base64.urlsafe_b64decode(c + "=" * (-len(c) % 4)).decode()
        at, jid = raw.split("|", 1)
        return dt.datetime.fromisoformat(at), jid
    except (ValueError, UnicodeDecodeError) as e:
        raise Invalid("cursor is not one this API returned", code="invalid_cursor") from e


@router.get("", response_model=JobsPublic, summary="List jobs, newest first")
def list_(tenant: TenantDep, settings: SettingsDep,
          status: Annotated[JobStatus | None, Query()] = None,
          limit: Annotated[int, Query(ge=1, le=200)] = 50,
          cursor: Annotated[str | None, Query(max_length=200)] = None) -> JobsPublic:
    cur = _decode_cursor(cursor) if cursor else None
    with session_scope(str(settings.database_url)) as s:
        jobs = list_jobs(s, tenant.id, status=status, limit=limit + 1, cursor=cur)
        ids = [j.id for j in jobs[:limit]]
        full = load_job_rows(s, ids, tenant.id)
        items = [job_public(full[i]) for i in ids if i in full]
        nxt = _encode_cursor(jobs[limit - 1]) if len(jobs) > limit else None
    return JobsPublic(items=items, next_cursor=nxt)


@router.get("/{job_id}", response_model=JobPublic, summary="Job status, stages, artifacts")
def get(job_id: str, tenant: TenantDep, settings: SettingsDep) -> JobPublic:
    with session_scope(str(settings.database_url)) as s:
        return _public(s, job_id, tenant.id)


@router.post("/{job_id}/cancel", status_code=202, response_model=JobPublic,
             summary="Cancel a queued or running job")
def cancel(job_id: str, tenant: TenantDep, settings: SettingsDep) -> JobPublic:
    with session_scope(str(settings.database_url), write=True) as s:
        j = _load(s, tenant, job_id)
        s.refresh(j, with_for_update=True)
        if not cancel_job(s, j):
            raise Conflict(f"job {job_id} is already {j.status}")
        s.flush()
        return _public(s, job_id)


@router.post("/{job_id}/restart", status_code=202, response_model=JobPublic,
             summary="Restart from the first unfinished stage, or a named one")
def restart(job_id: str, tenant: TenantDep, settings: SettingsDep,
            body: JobRestart | None = None) -> JobPublic:
    body = body or JobRestart()
    params = validate_params(body.params) if body.params is not None else None
    with session_scope(str(settings.database_url), write=True) as s:
        j = _load(s, tenant, job_id)
        s.refresh(j, with_for_update=True)
        steps = restart_job(s, j, from_stage=body.from_stage, params=params,
                            until=params["until"] if params else None)
        s.flush()
        out = _public(s, job_id)
    send_steps(settings, steps)
    return out


@router.delete("/{job_id}", status_code=204, summary="Delete a job, its scans and results")
def delete(job_id: str, tenant: TenantDep, settings: SettingsDep,
           storage: StorageDep) -> Response:
    with session_scope(str(settings.database_url), write=True) as s:
        j = _load(s, tenant, job_id)
        delete_job(s, j)
    storage.delete_prefix(job_key(job_id, "")[:-1])
    return Response(status_code=204)


@router.get("/{job_id}/webhooks", response_model=WebhookDeliveriesPublic,
            summary="Webhook deliveries of a job, with every attempt")
def webhooks(job_id: str, tenant: TenantDep, settings: SettingsDep) -> WebhookDeliveriesPublic:
    with session_scope(str(settings.database_url)) as s:
        _load(s, tenant, job_id)
        rows = s.scalars(select(WebhookDelivery).where(WebhookDelivery.job_id == job_id)
                         .order_by(WebhookDelivery.created_at))
        return WebhookDeliveriesPublic(items=[delivery_public(d) for d in rows])

