"""``GET /v1/jobs/{id}/events``: server-sent events of status, stage and progress changes.

The stream starts with ``event: job`` (the whole job), then sends ``status``,
``stage`` and ``progress`` events as they happen, and ends with ``event: end`` (the
final job) when the job reaches a terminal state, or with ``event: timeout`` after
``?wait=`` seconds (reconnect to continue). Changes are read from the
database; a Redis notification (production) only wakes the stream up early, the
embedded profile polls every ``POLL_S``.
"""

from __future__ import annotations

import asyncio
import json
import time
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from fastapi.responses import StreamingResponse
from starlette.concurrency import run_in_threadpool

from services.db import session_scope
from services.errors import NotFound
from services.events import channel
from services.jobs import TERMINAL, load_job_rows
from services.settings import Settings

from ..deps import SettingsDep, TenantCtx, TenantDep
from ..errors import ERROR_RESPONSES
from ..views import job_public

router = APIRouter(prefix="/v1/jobs", tags=["events"], responses=ERROR_RESPONSES)

POLL_S = 0.5
KEEPALIVE_S = 15.0


def _snapshot(settings: Settings, tenant: TenantCtx, job_id: str) -> dict[str, Any] | None:
    with session_scope(str(settings.database_url)) as s:
        rows = load_job_rows(s, [job_id], tenant.id).get(job_id)
        return None if rows is None else job_public(rows).model_dump(mode="json")


def _sse(event: str, data: Any, eid: str | None = None) -> bytes:
    head = f"id: {eid}\n" if eid else ""
    return f"{head}event: {event}\ndata: {json.dumps(data, separators=(',', ':'))}\n\n".encode()


def diff(prev: dict[str, Any], cur: dict[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    """The events that turn snapshot ``prev`` into ``cur``."""
    out: list[tuple[str, dict[str, Any]]] = []
    if (prev["status"], prev["run"]) != (cur["status"], cur["run"]):
        out.append(("status", {"status": cur["status"], "run": cur["run"],
                               "error": cur["error"]}))
    before = {st["name"]: st for st in prev["stages"]}
    for st in cur["stages"]:
        old = before.get(st["name"])
        if old is None or old["status"] != st["status"]:
            out.append(("stage", {"stage": st["name"], "status": st["status"],
                                  "seconds": st["seconds"]}))
    cs = {st["name"]: st for st in cur["stages"]}.get(cur["current_stage"] or "")
    ps = before.get(cur["current_stage"] or "")
    if cur["progress"] != prev["progress"] or (cs and ps and (
            cs["progress"], cs["message"]) != (ps["progress"], ps["message"])):
        out.append(("progress", {"progress": cur["progress"], "stage": cur["current_stage"],
                                 "stage_progress": cs["progress"] if cs else None,
                                 "message": cs["message"] if cs else None}))
    return out


class _Wakeup:
    """Redis pub/sub on the job's channel, or plain sleeping."""

    def __init__(self, settings: Settings, job_id: str) -> None:
        self.settings, self.job_id = settings, job_id
        self.client: Any = None
        self.pubsub: Any = None

    async def open(self) -> None:
        if not self.settings.events_url:
            return
        try:
            import redis.asyncio as aioredis

            self.client = aioredis.Redis.from_url(self.settings.events_url,
                                                  socket_connect_timeout=2)
            self.pubsub = self.client.pubsub()
            await self.pubsub.subscribe(channel(self.settings, self.job_id))
        except Exception:  # noqa: BLE001 - no Redis: fall back to polling
            await self.close()

    async def wait(self, timeout: float) -> None:
        if self.pubsub is None:
            await asyncio.sleep(timeout)
            return
        try:
            await self.pubsub.get_message(ignore_subscribe_messages=True, timeout=timeout)
        except Exception:  # noqa: BLE001 - Redis went away: poll from now on
            await self.close()
            await asyncio.sleep(timeout)

    async def close(self) -> None:
        try:
            if self.pubsub is not None:
                await self.pubsub.aclose()
            if self.client is not None:
                await self.client.aclose()
        except Exception:  # noqa: BLE001 - closing a broken connection
            pass
        self.pubsub = self.client = None


@router.get("/{job_id}/events", summary="Server-sent events of the job's progress",
            response_class=StreamingResponse,
            responses={200: {"content": {"text/event-stream": {}},
                             "description": "job, status, stage, progress, end events"}})
async def events(job_id: str, request: Request, tenant: TenantDep, settings: SettingsDep,
                 wait: Annotated[float, Query(ge=0.5, le=3600, description=(
                     "close the stream after this many seconds (event: timeout); "
                     "reconnect to continue"))] = 3600.0) -> StreamingResponse:
    first = await run_in_threadpool(_snapshot, settings, tenant, job_id)
    if first is None:
        raise NotFound(f"job {job_id} not found")

    async def stream() -> Any:
        wake = _Wakeup(settings, job_id)
        await wake.open()
        try:
            prev = first
            yield _sse("job", prev, f"{prev['run']}-0")
            n = 0
            last_sent = started = time.monotonic()
            while prev["status"] not in TERMINAL:
                if time.monotonic() - started > wait:
                    yield _sse("timeout", {"status": prev["status"]})
                    return
                await wake.wait(POLL_S)
                if await request.is_disconnected():
                    return
                cur = await run_in_threadpool(_snapshot, settings, tenant, job_id)
                if cur is None:
                    yield _sse("deleted", {"id": job_id})
                    return
                for ev, data in diff(prev, cur):
                    n += 1
                    yield _sse(ev, data, f"{cur['run']}-{n}")
                    last_sent = time.monotonic()
                prev = cur
                if time.monotonic() - last_sent > KEEPALIVE_S:
                    yield b": keep-alive\n\n"
                    last_sent = time.monotonic()
            yield _sse("end", prev, f"{prev['run']}-end")
        finally:
            await wake.close()

    return StreamingResponse(stream(), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})
