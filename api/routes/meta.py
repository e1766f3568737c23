"""``/v1/options`` (the parameters' JSON Schema), ``/v1/tenant``, ``/healthz``, ``/readyz``."""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

from fastapi import APIRouter
from fastapi.responses import JSONResponse
from sqlalchemy import select

from services.db import check as db_check
from services.db import session_scope
from services.models import Tenant
from services.settings import Settings
from services.storage import get_storage

from ..deps import SettingsDep, TenantDep
from ..errors import ERROR_RESPONSES
from ..schemas import Health, TenantPublic

router = APIRouter(responses=ERROR_RESPONSES)


@functools.lru_cache(maxsize=1)
def options_schema() -> dict[str, Any]:
    from recon_core.params import PipelineParams

    return PipelineParams.model_json_schema()


@router.get("/v1/options", tags=["jobs"],
            summary="JSON Schema of the job parameters (defaults, units, ranges)",
            responses={200: {"content": {"application/json": {"schema": {"type": "object"}}},
                             "description": "a JSON Schema (draft 2020-12)"}})
def options() -> JSONResponse:
    return JSONResponse(options_schema())


REPORT_SCHEMA = Path(__file__).resolve().parents[2] / "report.schema.json"


@router.get("/v1/schemas/report", tags=["jobs"],
            summary="JSON Schema of report.json (report_version 1)",
            responses={200: {"content": {"application/json": {"schema": {"type": "object"}}},
                             "description": "a JSON Schema (draft 2020-12)"}})
def report_schema() -> JSONResponse:
    return JSONResponse(_report_schema())


@functools.lru_cache(maxsize=1)
def _report_schema() -> dict[str, Any]:
    return json.loads(REPORT_SCHEMA.read_text())  # type: ignore[no-any-return]


@router.get("/v1/tenant", response_model=TenantPublic, tags=["tenant"],
            summary="The caller's tenant and its webhook signing secret")
def tenant(t: TenantDep, settings: SettingsDep) -> TenantPublic:
    with session_scope(str(settings.database_url)) as s:
        row = s.scalar(select(Tenant).where(Tenant.id == t.id))
        assert row is not None
        return TenantPublic(name=row.name, webhook_secret=row.webhook_secret)


@router.get("/healthz", response_model=Health, tags=["health"], summary="The process is up")
async def healthz() -> Health:
    return Health(status="ok")


def _check_broker(settings: Settings) -> None:
    from kombu import Connection

    with Connection(str(settings.broker_url), connect_timeout=3,
                    transport_options={"max_retries": 0}) as conn:
        conn.ensure_connection(max_retries=1, timeout=3)


@router.get("/readyz", response_model=Health, tags=["health"],
            summary="Database, broker and storage answer",
            responses={503: {"model": Health, "description": "a dependency is down"}})
def readyz(settings: SettingsDep) -> Any:
    checks: dict[str, str] = {}
    for name, fn in (("database", lambda: db_check(str(settings.database_url))),
                     ("broker", lambda: _check_broker(settings)),
                     ("storage", lambda: get_storage(settings).check())):
        try:
            fn()
            checks[name] = "ok"
        except Exception as e:  # noqa: BLE001 - report any failure as not ready
            checks[name] = f"error: {type(e).__name__}: {e}"[:300]
    ok = all(v == "ok" for v in checks.values())
    body = Health(status="ready" if ok else "not ready", checks=checks)
    return JSONResponse(body.model_dump(), status_code=200 if ok else 503)
