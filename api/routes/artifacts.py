"""Artifacts and the report: ``GET /v1/jobs/{id}/artifacts[/{name}]``, ``.../report``."""

from __future__ import annotations

from typing import Annotated, Any
from urllib.parse import quote

from fastapi import APIRouter, Header, Request, Response
from fastapi.responses import StreamingResponse
from sqlalchemy import select

from services.db import session_scope
from services.errors import NotFound, RangeNotSatisfiable
from services.inputs import job_key
from services.jobs import get_job
from services.models import Artifact

from ..deps import SettingsDep, StorageDep, TenantCtx, TenantDep
from ..errors import ERROR_RESPONSES
from ..ranges import Unsatisfiable, etag_matches, parse_range
from ..schemas import ArtifactsPublic
from ..views import artifact_public

router = APIRouter(prefix="/v1/jobs", tags=["artifacts"], responses=ERROR_RESPONSES)


def _artifact(settings: Any, tenant: TenantCtx, job_id: str, name: str) -> Artifact:
    with session_scope(str(settings.database_url)) as s:
        if get_job(s, tenant.id, job_id) is None:
            raise NotFound(f"job {job_id} not found")
        a = s.scalar(select(Artifact).where(Artifact.job_id == job_id, Artifact.name == name))
        if a is None:
            raise NotFound(f"job {job_id} has no artifact {name!r}", code="artifact_not_found")
        return a


@router.get("/{job_id}/artifacts", response_model=ArtifactsPublic,
            summary="The job's output files")
def list_artifacts(job_id: str, tenant: TenantDep, settings: SettingsDep) -> ArtifactsPublic:
    with session_scope(str(settings.database_url)) as s:
        if get_job(s, tenant.id, job_id) is None:
            raise NotFound(f"job {job_id} not found")
        rows = s.scalars(select(Artifact).where(Artifact.job_id == job_id)
                         .order_by(Artifact.name))
        return ArtifactsPublic(items=[artifact_public(job_id, a) for a in rows])


_DOWNLOAD: dict[str, Any] = {
    "response_class": Response,
    "responses": {200: {"content": {"application/octet-stream": {}},
                        "description": "the file, with its media type"},
                  206: {"description": "the requested byte range"},
                  304: {"description": "not modified (If-None-Match)"},
                  416: {"description": "range not satisfiable"}}}


@router.head("/{job_id}/artifacts/{name:path}", operation_id="head_artifact",
             summary="Size and ETag of an artifact", **_DOWNLOAD)
@router.get("/{job_id}/artifacts/{name:path}", operation_id="download_artifact",
            summary="Download an artifact (ETag, Range)", **_DOWNLOAD)
def download(job_id: str, name: str, request: Request, tenant: TenantDep,
             settings: SettingsDep, storage: StorageDep,
             range_: Annotated[str | None, Header(alias="range")] = None,
             if_none_match: Annotated[str | None, Header()] = None,
             if_range: Annotated[str | None, Header()] = None) -> Response:
    a = _artifact(settings, tenant, job_id, name)
    etag = f'"{a.sha256}"'
    base = a.name.rsplit("/", 1)[-1]
    headers = {"ETag": etag, "Accept-Ranges": "bytes", "Cache-Control": "private, max-age=0",
               "Content-Disposition": f"attachment; filename*=UTF-8''{quote(base)}"}
    if etag_matches(if_none_match, etag):
        return Response(status_code=304, headers=headers)
    rng = None
    if range_ and (not if_range or etag_matches(if_range, etag)):
        try:
            rng = parse_range(range_, a.size)
        except Unsatisfiable:
            raise RangeNotSatisfiable(f"range {range_!r} outside 0-{a.size - 1}",
                                      headers={"Content-Range": f"bytes */{a.size}"}) from None
    start, end = rng if rng else (0, a.size - 1)
    length = max(end - start + 1, 0)
    headers["Content-Length"] = str(length)
    status = 206 if rng else 200
    if rng:
        headers["Content-Range"] = f"bytes {start}-{end}/{a.size}"
    if request.method == "HEAD" or length == 0:
        return Response(status_code=status, headers=headers, media_type=a.media_type)
    key = job_key(job_id, a.name)
    return StreamingResponse(storage.iter_range(key, start, end), status_code=status,
                             headers=headers, media_type=a.media_type)


@router.get("/{job_id}/report", summary="The job's report (report.json)",
            responses={200: {"content": {"application/json": {}},
                             "description": "report.json; schema: report.schema.json"}})
def report(job_id: str, tenant: TenantDep, settings: SettingsDep,
           storage: StorageDep) -> Response:
    try:
        a = _artifact(settings, tenant, job_id, "report.json")
    except NotFound as e:
        if e.code == "artifact_not_found":
            raise NotFound(f"job {job_id} has no report yet", code="report_not_ready") from e
        raise
    # the stored bytes as they are (its ETag is the artifact's; no re-encoding)
    return Response(storage.read_bytes(job_key(job_id, a.name)), media_type="application/json",
                    headers={"ETag": f'"{a.sha256}"'})
