"""Resumable uploads: ``POST /v1/uploads`` → ``PUT`` chunks with ``Content-Range`` →
``HEAD``/``GET`` (how much arrived) → ``POST .../complete``."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Header, Request, Response
from starlette.concurrency import run_in_threadpool
from starlette.requests import ClientDisconnect

from services.db import session_scope
from services.errors import Conflict, NotFound
from services.models import Upload
from services.settings import Settings
from services.uploads import (
    ChunkWriter,
    commit_chunk,
    complete_upload,
    create_upload,
    fail_upload,
    plan_chunk,
)

from ..deps import SettingsDep, StorageDep, TenantCtx, TenantDep
from ..errors import ERROR_RESPONSES
from ..schemas import UploadCreate, UploadPublic
from ..views import upload_public

router = APIRouter(prefix="/v1/uploads", tags=["uploads"], responses=ERROR_RESPONSES)

BATCH = 4 << 20


def _get(s, tenant: TenantCtx, upload_id: str, lock: bool = False) -> Upload:  # noqa: ANN001
    up = s.get(Upload, upload_id, with_for_update=lock)
    if up is None or up.tenant_id != tenant.id:
        raise NotFound(f"upload {upload_id} not found")
    return up  # type: ignore[no-any-return]


@router.post("", status_code=201, response_model=UploadPublic,
             summary="Start a resumable upload (declared size and sha256)")
def create(body: UploadCreate, tenant: TenantDep, settings: SettingsDep, storage: StorageDep,
           response: Response) -> UploadPublic:
    with session_scope(str(settings.database_url), write=True) as s:
        up = create_upload(s, settings, storage, tenant_id=tenant.id, filename=body.filename,
                           size=body.size, sha256=body.sha256, unit=body.unit)
        out = upload_public(up, settings, storage)
    response.headers["Location"] = f"/v1/uploads/{out.id}"
    response.headers["Upload-Offset"] = "0"
    return out


@router.get("/{upload_id}", response_model=UploadPublic, summary="Upload state")
def get(upload_id: str, tenant: TenantDep, settings: SettingsDep, storage: StorageDep,
        response: Response) -> UploadPublic:
    with session_scope(str(settings.database_url)) as s:
        up = _get(s, tenant, upload_id)
        response.headers["Upload-Offset"] = str(up.received)
        return upload_public(up, settings, storage)


@router.head("/{upload_id}", summary="How much arrived (Upload-Offset header)",
             response_class=Response,
             responses={200: {"description": "no body", "headers": {
                 "Upload-Offset": {"description": "bytes stored", "schema": {"type": "integer"}},
                 "Upload-Length": {"description": "declared size",
                                   "schema": {"type": "integer"}}}}})
def head(upload_id: str, tenant: TenantDep, settings: SettingsDep) -> Response:
    with session_scope(str(settings.database_url)) as s:
        up = _get(s, tenant, upload_id)
        headers = {"Upload-Offset": str(up.received), "Upload-Length": str(up.size)}
        if up.received:
            headers["Range"] = f"bytes=0-{up.received - 1}"
    return Response(status_code=200, headers=headers)


def _plan(settings: Settings, storage, tenant: TenantCtx, upload_id: str,  # noqa: ANN001
          content_range: str | None, content_length: str | None):  # noqa: ANN202
    with session_scope(str(settings.database_url)) as s:
        up = _get(s, tenant, upload_id)
        return plan_chunk(up, settings, storage, content_range, content_length)


def _commit(settings: Settings, storage, tenant: TenantCtx, plan, part,  # noqa: ANN001
            hash_state) -> UploadPublic:  # noqa: ANN001
    with session_scope(str(settings.database_url), write=True) as s:
        commit_chunk(s, plan, part, hash_state)
        s.flush()
        up = _get(s, tenant, plan.upload_id)
        s.refresh(up)
        return upload_public(up, settings, storage)


@router.put("/{upload_id}", response_model=UploadPublic,
            summary="Send one chunk (Content-Range: bytes start-end/total)",
            openapi_extra={"requestBody": {"required": True, "content": {
                "application/octet-stream": {"schema": {"type": "string",
                                                        "format": "binary"}}}}})
async def put_chunk(upload_id: str, request: Request, tenant: TenantDep, settings: SettingsDep,
                    storage: StorageDep, response: Response,
                    content_range: Annotated[str | None, Header()] = None) -> UploadPublic:
    plan = await run_in_threadpool(_plan, settings, storage, tenant, upload_id, content_range,
                                   request.headers.get("content-length"))
    writer = await run_in_threadpool(ChunkWriter, storage, plan)
    try:
        buf = bytearray()
        try:
            async for piece in request.stream():
                buf += piece
                if len(buf) >= BATCH:
                    data, buf = bytes(buf), bytearray()
                    await run_in_threadpool(writer.write, data)
        except ClientDisconnect:
            return Response(status_code=400)  # type: ignore[return-value]  # nobody listens
        if buf:
            await run_in_threadpool(writer.write, bytes(buf))
        part = await run_in_threadpool(writer.finish)
    finally:
        await run_in_threadpool(writer.close)
    out = await run_in_threadpool(_commit, settings, storage, tenant, plan, part, writer.hash)
    response.headers["Upload-Offset"] = str(out.received)
    return out


@router.post("/{upload_id}/complete", response_model=UploadPublic,
             summary="Finish: verify size and sha256, probe the scan header")
def complete(upload_id: str, tenant: TenantDep, settings: SettingsDep,
             storage: StorageDep) -> UploadPublic:
    with session_scope(str(settings.database_url), write=True) as s:
        up = _get(s, tenant, upload_id, lock=True)
        complete_upload(s, settings, storage, up)
        return upload_public(up, settings, storage)


@router.delete("/{upload_id}", status_code=204, summary="Abort and delete an upload")
def delete(upload_id: str, tenant: TenantDep, settings: SettingsDep,
           storage: StorageDep) -> Response:
    with session_scope(str(settings.database_url), write=True) as s:
        up = _get(s, tenant, upload_id, lock=True)
        if up.job_id is not None:
            raise Conflict(f"upload {upload_id} belongs to job {up.job_id}; delete the job")
        fail_upload(s, storage, up, "deleted")
        storage.delete_prefix(f"uploads/{up.id}")
        s.delete(up)
    return Response(status_code=204)
