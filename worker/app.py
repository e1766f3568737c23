"""The Celery application of the worker (``celery -A worker.app worker``).

Configured from the service settings (:func:`services.queue.celery_config`: late
acknowledgement, reject on worker loss, prefetch 1, soft and hard time limits).
At start the main process applies the migrations and runs the reconciler thread
(:mod:`services.reconcile`) beside the consumer.
"""

from __future__ import annotations

import logging

from celery import Celery, bootsteps
from celery.signals import worker_init

from services.db import migrate
from services.queue import celery_config
from services.reconcile import ReconcilerThread
from services.settings import get_settings

log = logging.getLogger("hullscan.worker")

settings = get_settings()
app = Celery("hullscan")
app.conf.update(celery_config(settings))


PRELOAD = ("recon_core.pipeline.implementations", "open3d", "OCP.STEPControl",
           "OCP.IGESControl", "OCP.BRepBuilderAPI", "matplotlib.pyplot", "scipy.spatial")
"""Imported once in the main process before the pool forks (~5 s), so no child pays it
in the middle of a job."""


@worker_init.connect
def _start(**_: object) -> None:
    if settings.run_migrations:
        migrate(str(settings.database_url))
    from .sync import prune_cache

    prune_cache(settings)
    if settings.worker_preload:
        import importlib

        import matplotlib

        matplotlib.use("Agg")
        for name in PRELOAD:
            try:
                importlib.import_module(name)
            except ImportError as e:  # a partial install: the stage that needs it will say
                log.warning("preload of %s failed: %s", name, e)


class ReconcilerStep(bootsteps.StartStopStep):
    """The reconciler thread in the worker's main process."""

    requires = {"celery.worker.components:Pool"}

    def __init__(self, parent: object, **kwargs: object) -> None:
        super().__init__(parent, **kwargs)
        self.thread: ReconcilerThread | None = None

    def start(self, parent: object) -> None:
        self.thread = ReconcilerThread(settings)
        self.thread.start()

    def stop(self, parent: object) -> None:
        if self.thread is not None:
            self.thread.stop()


app.steps["worker"].add(ReconcilerStep)

from . import tasks  # noqa: E402,F401  (registers the tasks)
