"""Dependencies: settings, storage, and the tenant behind ``Authorization: Bearer``."""

from __future__ import annotations

import hashlib
import threading
import time
from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from starlette.concurrency import run_in_threadpool

from services.db import session_scope
from services.errors import ServiceError
from services.keys import authenticate
from services.settings import Settings
from services.storage import Storage, get_storage


class Unauthorized(ServiceError):
    status, code = 401, "unauthorized"


async def get_app_settings(request: Request) -> Settings:
    return request.app.state.settings  # type: ignore[no-any-return]


SettingsDep = Annotated[Settings, Depends(get_app_settings)]


async def get_app_storage(request: Request) -> Storage:
    return get_storage(request.app.state.settings)


StorageDep = Annotated[Storage, Depends(get_app_storage)]

bearer = HTTPBearer(auto_error=False, description="an API key: hullscan keys create <tenant>")


@dataclass(frozen=True)
class TenantCtx:
    id: str
    name: str


class _KeyCache:
    """Authenticated keys for a few seconds (a revoked key stops working within ``ttl``)."""

    def __init__(self, ttl: float = 5.0) -> None:
        self.ttl = ttl
        self._d: dict[str, tuple[float, TenantCtx]] = {}
        self._lock = threading.Lock()

    def get(self, digest: str) -> TenantCtx | None:
        with self._lock:
            v = self._d.get(digest)
            if v is None or v[0] < time.monotonic():
                return None
            return v[1]

    def put(self, digest: str, t: TenantCtx) -> None:
        with self._lock:
            if len(self._d) > 10_000:
                self._d.clear()
            self._d[digest] = (time.monotonic() + self.ttl, t)


KEYS = _KeyCache()


def _lookup(settings: Settings, key: str) -> TenantCtx:
    with session_scope(str(settings.database_url)) as s:
        t = authenticate(s, settings, key)
        if t is None:
            raise Unauthorized("invalid or revoked API key")
        return TenantCtx(t.id, t.name)


async def current_tenant(request: Request, settings: SettingsDep,
                         cred: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)]
                         ) -> TenantCtx:
    """The key's tenant; a cache hit costs no thread hop and no query."""
    if cred is None or cred.scheme.lower() != "bearer" or not cred.credentials:
        raise Unauthorized("missing Authorization: Bearer <API key>")
    digest = hashlib.sha256(cred.credentials.encode()).hexdigest()
    cached = KEYS.get(digest)
    if cached is not None:
        return cached
    ctx = await run_in_threadpool(_lookup, settings, cred.credentials)
    KEYS.put(digest, ctx)
    return ctx


TenantDep = Annotated[TenantCtx, Depends(current_tenant)]
