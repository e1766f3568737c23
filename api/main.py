"""The FastAPI application: ``create_app(settings)``; ``app`` for ``uvicorn api.main:app``."""

from __future__ import annotations

import contextlib
import importlib.util
import logging
from collections.abc import AsyncIterator

from fastapi import FastAPI
from fastapi.responses import Response

from services.db import migrate
from services.reconcile import ReconcilerThread
from services.settings import Settings, get_settings
from services.storage import get_storage

from . import errors
from .metrics import Metrics, MetricsMiddleware
from .routes import artifacts, events, jobs, meta, uploads

log = logging.getLogger("hullscan.api")

DESCRIPTION = """\
Scan-to-CAD jobs: upload the scanner stations' point clouds (resumable), queue a job,
follow its stages, fetch the CAD files and the report.

Every route under `/v1` needs `Authorization: Bearer <API key>`; every upload, job and
artifact belongs to the key's tenant, and another tenant's ids answer 404.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        if settings.run_migrations:
            migrate(str(settings.database_url))
        get_storage(settings)  # creates the root / bucket
        rec = ReconcilerThread(settings) if settings.reconcile_in_api else None
        if rec:
            rec.start()
        try:
            yield
        finally:
            if rec:
                rec.stop()

    app = FastAPI(title="hullscan", version="1.0.0", description=DESCRIPTION,
                  lifespan=lifespan)
    app.state.settings = settings
    errors.install(app)
    for r in (uploads.router, jobs.router, artifacts.router, events.router, meta.router):
        app.include_router(r)
    if importlib.util.find_spec("api.routes.web") is not None:  # the web page, if built in
        from .routes import web

        app.include_router(web.router)  # the web page at / and its /static assets
    metrics = Metrics(settings)
    app.state.metrics = metrics

    @app.get("/metrics", tags=["health"], summary="Prometheus metrics",
             response_class=Response,
             responses={200: {"content": {"text/plain": {}}, "description": "exposition"}})
    def prometheus() -> Response:
        return Response(metrics.render(), media_type="text/plain; version=0.0.4")

    app.add_middleware(MetricsMiddleware, metrics=metrics)
    return app


def __getattr__(name: str) -> FastAPI:  # ``uvicorn api.main:app`` builds it on first use
    if name == "app":
        globals()["app"] = create_app()
        return globals()["app"]  # type: ignore[no-any-return]
    raise AttributeError(name)
