"""The Celery application as both sides see it, and dispatch by task name.

The API builds this app only to *send* messages (``send_task`` by name), so it never
imports the worker or the geometry stack; the worker registers the tasks on the same
configuration (:mod:`worker.app`).

Task names::

    hullscan.stage.<stage>   the non-unit part of a stage: plan a phase, or reduce it
    hullscan.unit            one unit of a phase (a view to read, a pair to register, ...)
    hullscan.webhook         one delivery attempt of a signed webhook

Messages carry only the step's id; the step row in the database says what to do.
Sending is best effort: a step is committed as ``queued`` before its message is
sent, so a failed send (broker down) is repaired by the reconciler.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from celery import Celery

from .settings import Settings

log = logging.getLogger("hullscan.queue")

UNIT_TASK = "hullscan.unit"
WEBHOOK_TASK = "hullscan.webhook"


def stage_task(stage: str) -> str:
    return f"hullscan.stage.{stage}"


def celery_config(settings: Settings) -> dict[str, Any]:
    transport: dict[str, Any] = {}
    if settings.broker_is_redis:
        transport = {"visibility_timeout": settings.visibility_timeout_s,
                     "socket_timeout": 10, "socket_connect_timeout": 5,
                     "retry_on_timeout": True, "health_check_interval": 10}
    broker_url = str(settings.broker_url)
    conf: dict[str, Any] = {}
    if broker_url.startswith("sqla+"):  # kombu's SQLAlchemy transport, polling faster
        broker_url = broker_url.removeprefix("sqla+")
        _prepare_sqlite(broker_url)
        conf["broker_transport"] = "services.sqla_transport:Transport"
        transport = {"connect_args": {"timeout": 60}}
    conf |= {
        "broker_url": broker_url,
        "broker_transport_options": transport,
        "broker_connection_retry_on_startup": True,
        "broker_connection_max_retries": None,
        "broker_connection_timeout": 5,
        "task_default_queue": settings.queue,
        "task_serializer": "json",
        "accept_content": ["json"],
        "task_ignore_result": True,
        "result_backend": None,
        "task_acks_late": True,
        "task_reject_on_worker_lost": True,
        "task_acks_on_failure_or_timeout": True,
        "worker_prefetch_multiplier": 1,
        "worker_cancel_long_running_tasks_on_connection_loss": False,
        "task_soft_time_limit": settings.task_soft_time_limit_s,
        "task_time_limit": settings.task_time_limit_s,
        "task_publish_retry": True,
        "task_publish_retry_policy": {"max_retries": 2, "interval_start": 0.2,
                                      "interval_step": 0.5, "interval_max": 1.0},
        "worker_hijack_root_logger": False,
        "worker_proc_alive_timeout": 60.0,
        "worker_send_task_events": False,
        "broker_pool_limit": 20,
    }
    if settings.broker_is_redis:
        conf["worker_disable_prefetch"] = True
    return conf


def _prepare_sqlite(url: str) -> None:
    """Create the broker database's directory and switch it to WAL (once; persistent)."""
    import sqlite3

    from sqlalchemy.engine import make_url

    db = make_url(url).database
    if not db or db == ":memory:":
        return
    Path(db).parent.mkdir(parents=True, exist_ok=True)
    con = sqlite3.connect(db, timeout=60)
    try:
        con.execute("PRAGMA journal_mode=WAL")
    finally:
        con.close()


_apps: dict[tuple[str, str], Celery] = {}


def get_celery(settings: Settings) -> Celery:
    """A sender-side Celery app for these settings (cached per broker and queue)."""
    key = (str(settings.broker_url), settings.queue)
    app = _apps.get(key)
    if app is None:
        app = Celery("hullscan", set_as_current=False)
        app.conf.update(celery_config(settings))
        _apps[key] = app
    return app


def send(settings: Settings, name: str, args: Iterable[Any], countdown: float | None = None,
         app: Celery | None = None) -> bool:
    """Send a task by name; False (and a log line) if the broker did not take it."""
    app = app or get_celery(settings)
    try:
        app.send_task(name, args=list(args), queue=settings.queue, countdown=countdown)
        return True
    except Exception as e:  # noqa: BLE001 - any broker failure: the reconciler resends
        log.warning("could not send %s%s: %s", name, tuple(args), e)
        return False


def step_task_name(kind: str, stage: str) -> str:
    return UNIT_TASK if kind == "unit" else stage_task(stage)


def send_steps(settings: Settings, steps: Iterable[tuple[int, str, str]],
               app: Celery | None = None) -> int:
    """Send ``(step_id, kind, stage)`` messages; units of one phase go out as one group.

    Returns how many were accepted by the broker.
    """
    from celery import group, signature

    app = app or get_celery(settings)
    steps = list(steps)
    units = [s for s in steps if s[1] == "unit"]
    others = [s for s in steps if s[1] != "unit"]
    ok = 0
    if units:
        try:
            group(signature(UNIT_TASK, args=(sid,), app=app, queue=settings.queue)
                  for sid, _, _ in units).apply_async()
            ok += len(units)
        except Exception as e:  # noqa: BLE001 - see send()
            log.warning("could not send a group of %d units: %s", len(units), e)
    for sid, kind, stage in others:
        ok += send(settings, step_task_name(kind, stage), (sid,), app=app)
    return ok
