"""``/metrics`` (Prometheus): request counts and latencies per route template, upload
bytes, and the jobs and steps by status (read from the database at scrape time)."""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

from prometheus_client import CollectorRegistry, Counter, Histogram, generate_latest
from prometheus_client.core import GaugeMetricFamily
from prometheus_client.registry import Collector
from sqlalchemy import func, select
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from services.db import session_scope
from services.models import Job, Step
from services.settings import Settings


class DbCollector(Collector):
    def __init__(self, settings: Settings) -> None:
        self.settings = settings

    def collect(self) -> Iterator[GaugeMetricFamily]:
        jobs = GaugeMetricFamily("hullscan_jobs", "jobs by status", labels=["status"])
        steps = GaugeMetricFamily("hullscan_steps", "steps of active runs by status",
                                  labels=["status"])
        try:
            with session_scope(str(self.settings.database_url)) as s:
                for st, n in s.execute(select(Job.status, func.count()).where(
                        Job.deleted_at.is_(None)).group_by(Job.status)):
                    jobs.add_metric([st], n)
                for st, n in s.execute(select(Step.status, func.count()).where(
                        Step.status.in_(("queued", "running"))).group_by(Step.status)):
                    steps.add_metric([st], n)
        except Exception:  # noqa: BLE001 - a scrape must not fail because the DB is down
            pass
        yield jobs
        yield steps


class Metrics:
    def __init__(self, settings: Settings) -> None:
        self.registry = CollectorRegistry()
        self.requests = Counter("hullscan_http_requests", "HTTP requests",
                                ["method", "route", "status"], registry=self.registry)
        self.latency = Histogram("hullscan_http_request_seconds", "HTTP request latency",
                                 ["method", "route"], registry=self.registry,
                                 buckets=(.002, .005, .01, .025, .05, .1, .25, .5, 1, 2.5, 10))
        self.upload_bytes = Counter("hullscan_upload_bytes", "bytes of upload chunks received",
                                    registry=self.registry)
        self.registry.register(DbCollector(settings))

    def render(self) -> bytes:
        return generate_latest(self.registry)


class MetricsMiddleware:
    """Pure ASGI (no buffering of streamed bodies)."""

    def __init__(self, app: ASGIApp, metrics: Metrics) -> None:
        self.app, self.metrics = app, metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        t0 = time.perf_counter()
        status = {"code": 500}

        async def _send(msg: Message) -> None:
            if msg["type"] == "http.response.start":
                status["code"] = msg["status"]
            await send(msg)

        async def _receive() -> Message:
            msg: Any = await receive()
            if msg["type"] == "http.request" and scope.get("method") == "PUT":
                self.metrics.upload_bytes.inc(len(msg.get("body", b"")))
            return msg  # type: ignore[no-any-return]

        try:
            await self.app(scope, _receive, _send)
        finally:
            route = scope.get("route")
            path = getattr(route, "path", None) or "unmatched"
            method = scope.get("method", "")
            self.metrics.requests.labels(method, path, str(status["code"])).inc()
            self.metrics.latency.labels(method, path).observe(time.perf_counter() - t0)
