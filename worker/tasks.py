"""The Celery tasks, all enqueued by name (see :mod:`services.queue`).

``hullscan.stage.<stage>`` (one per stage) plans a phase or runs its reduce;
``hullscan.unit`` runs one unit of a phase; ``hullscan.webhook`` makes one delivery
attempt. Each takes one id, is idempotent and acknowledges late.
"""

from __future__ import annotations

import logging
from typing import Any

from services import steps as tx
from services.errors import is_transient
from services.jobs import STAGES
from services.queue import UNIT_TASK, WEBHOOK_TASK, stage_task
from services.webhooks import deliver

from .app import app, settings
from .runner import run_step, worker_name

log = logging.getLogger("hullscan.worker")


def _run(task: Any, step_id: int, expect: str) -> str:
    try:
        return run_step(settings, int(step_id), worker_name(task.request.hostname), expect)
    except tx.Busy as e:
        log.info("%s; retrying", e)
        raise task.retry(countdown=2.0, max_retries=None) from None
    except Exception as e:
        if not is_transient(e):
            raise
        n = task.request.retries
        if n >= settings.transient_retries:
            from services.db import session_scope

            with session_scope(str(settings.database_url), write=True) as s:
                tx.fail_step(s, int(step_id), None, "transient_error",
                             f"gave up after {n} retries: {type(e).__name__}: {e}")
            return "failed:transient_error"
        log.warning("step %s: transient %s: %s; retry %d", step_id, type(e).__name__, e, n + 1)
        raise task.retry(countdown=min(2.0 ** n, 60.0), max_retries=None) from None


def _make_stage_task(stage: str) -> None:
    @app.task(name=stage_task(stage), bind=True, acks_late=True, reject_on_worker_lost=True)
    def stage_step(self: Any, step_id: int) -> str:
        return _run(self, step_id, "stage")

    stage_step.__doc__ = f"Plan or reduce a phase of the {stage} stage."


for _stage in STAGES:
    _make_stage_task(_stage)


@app.task(name=UNIT_TASK, bind=True, acks_late=True, reject_on_worker_lost=True)
def unit_step(self: Any, step_id: int) -> str:
    """One unit of a phase (a view to read, a pair to register, ...)."""
    return _run(self, step_id, "unit")


@app.task(name=WEBHOOK_TASK, bind=True, acks_late=True, reject_on_worker_lost=True)
def webhook(self: Any, delivery_id: str) -> str:
    """One signed POST of a webhook; the next attempt is scheduled with back-off."""
    try:
        delay = deliver(settings, str(delivery_id))
    except Exception as e:
        if is_transient(e):
            raise self.retry(countdown=5.0, max_retries=None) from None
        raise
    if delay is None:
        return "done"
    self.apply_async(args=(delivery_id,), countdown=delay, queue=settings.queue)
    return f"retry in {delay:g} s"
