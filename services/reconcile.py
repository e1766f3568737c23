"""The reconciler: bring every job to a terminal state whatever the broker lost.

Each worker runs :func:`reconcile_once` every ``reconcile_interval_s`` in a thread of
its main process (several reconcilers are harmless: every resend is a
compare-and-set on the step row, and a duplicate message finds its step done or
leased). It repairs:

1. **Broker restarts that lost messages.** Redis here keeps nothing on disk; the
   broker's *epoch* (a random key the reconciler sets in Redis) disappears with
   the data. When the epoch in Redis differs from the one recorded in the
   database, every queued step and pending webhook is sent again.
2. **Dead workers.** A running step whose lease expired (no heartbeat: the worker
   was killed) goes back to queued and is sent again; :func:`services.steps.claim_step`
   fails the job once a step has used up ``max_step_attempts``.
3. **Messages lost otherwise.** A step queued for longer than ``requeue_after_s``
   is sent again.
4. **Webhooks** whose next attempt is due and whose message was lost.
5. **Housekeeping**: steps of stopped jobs are superseded; deleted jobs are purged
   (rows and files) once no lease is live; expired uploads are removed; the SQLite
   broker's delivered messages are deleted.
"""

from __future__ import annotations

import datetime as dt
import logging
import threading
import uuid
from dataclasses import dataclass, field

from sqlalchemy import delete, select, update

from .db import session_scope
from .jobs import ACTIVE
from .models import Job, ServiceState, Step, Upload, WebhookDelivery, utcnow
from .queue import WEBHOOK_TASK, send, send_steps
from .settings import Settings
from .storage import get_storage
from .uploads import data_key

log = logging.getLogger("hullscan.reconcile")

EPOCH_STATE = "broker_epoch"


@dataclass
class ReconcileReport:
    epoch_changed: bool = False
    resent: list[int] = field(default_factory=list)
    expired: list[int] = field(default_factory=list)
    superseded: int = 0
    webhooks: list[str] = field(default_factory=list)
    purged_jobs: list[str] = field(default_factory=list)
    purged_uploads: list[str] = field(default_factory=list)


def _broker_epoch(settings: Settings) -> str | None:
    """The epoch key in the Redis broker (set now if missing); None if not Redis."""
    if not settings.broker_is_redis:
        return None
    import redis

    r = redis.Redis.from_url(str(settings.broker_url), socket_timeout=3,
                             socket_connect_timeout=3)
    try:
        key = f"{settings.redis_prefix}:broker-epoch"
        r.set(key, uuid.uuid4().hex, nx=True)
        v = r.get(key)
        return v.decode() if v else None
    finally:
        r.close()


def reconcile_once(settings: Settings, now: dt.datetime | None = None) -> ReconcileReport:
    rep = ReconcileReport()
    url = str(settings.database_url)
    now = now or utcnow()

    # 1. broker epoch
    try:
        epoch = _broker_epoch(settings)
    except Exception as e:  # noqa: BLE001 - broker down: nothing to resend into
        log.info("broker not reachable: %s", e)
        return rep
    if epoch is not None:
        with session_scope(url, write=True) as s:
            row = s.get(ServiceState, EPOCH_STATE, with_for_update=True)
            if row is None or row.value != epoch:
                rep.epoch_changed = row is not None
                if row is None:
                    s.add(ServiceState(key=EPOCH_STATE, value=epoch, updated_at=now))
                else:
                    row.value, row.updated_at = epoch, now
        if rep.epoch_changed:
            log.warning("broker epoch changed (restart without persistence): resending")

    # 2./3. steps
    lost_before = now - dt.timedelta(seconds=float(settings.requeue_after_s or 900.0))
    with session_scope(url, write=True) as s:
        stale = s.execute(
            select(Step.id).join(Job, Job.id == Step.job_id).where(
                Step.status.in_(("queued", "running")),
                (Job.status.not_in(tuple(ACTIVE))) | (Job.run != Step.run)
                | Job.deleted_at.is_not(None),
                (Step.status == "queued") | (Step.lease_until < now))).scalars().all()
        if stale:
            s.execute(update(Step).where(Step.id.in_(stale)).values(status="superseded",
                                                                    lease_until=None))
            rep.superseded = len(stale)
        active = (select(Step.id, Step.kind, Step.stage, Step.status)
                  .join(Job, Job.id == Step.job_id)
                  .where(Job.status.in_(tuple(ACTIVE)), Job.run == Step.run,
                         Job.deleted_at.is_(None)))
        expired = s.execute(active.where(Step.status == "running",
                                         Step.lease_until < now)).all()
        for sid, _, _, _ in expired:
            s.execute(update(Step).where(Step.id == sid, Step.status == "running",
                                         Step.lease_until < now)
                      .values(status="queued", lease_until=None, enqueued_at=now))
        rep.expired = [r[0] for r in expired]
        q = active.where(Step.status == "queued")
        if not rep.epoch_changed:
            q = q.where(Step.enqueued_at < lost_before)
        queued = s.execute(q).all()
        for sid, _, _, _ in queued:
            s.execute(update(Step).where(Step.id == sid).values(enqueued_at=now))
        todo = [(r[0], r[1], r[2]) for r in expired] + [(r[0], r[1], r[2]) for r in queued]
    if todo:
        send_steps(settings, todo)
        rep.resent = [t[0] for t in todo]
        log.info("resent %d step(s)", len(todo))

    # 4. webhooks
    with session_scope(url) as s:
        q = select(WebhookDelivery.id).where(
            WebhookDelivery.status == "pending",
            (WebhookDelivery.lease_until.is_(None)) | (WebhookDelivery.lease_until < now))
        if not rep.epoch_changed:
            q = q.where(WebhookDelivery.next_attempt_at
                        < now - dt.timedelta(seconds=settings.reconcile_interval_s * 2))
        rep.webhooks = list(s.scalars(q))
    for wid in rep.webhooks:
        send(settings, WEBHOOK_TASK, (wid,))

    # 5. housekeeping
    _purge(settings, rep, now)
    return rep


def _purge(settings: Settings, rep: ReconcileReport, now: dt.datetime) -> None:
    url = str(settings.database_url)
    storage = get_storage(settings)
    with session_scope(url) as s:
        deleted = list(s.scalars(select(Job.id).where(Job.deleted_at.is_not(None))))
        live = set(s.scalars(select(Step.job_id).where(
            Step.job_id.in_(deleted), Step.status == "running", Step.lease_until >= now)))
        expired_uploads = list(s.scalars(select(Upload).where(
            Upload.expires_at < now, Upload.job_id.is_(None))))
    for jid in deleted:
        if jid in live:
            continue
        storage.delete_prefix(f"jobs/{jid}")
        with session_scope(url, write=True) as s:
            s.execute(delete(Job).where(Job.id == jid))
        rep.purged_jobs.append(jid)
    for up in expired_uploads:
        storage.upload_abort(data_key(up.id, up.ext), up.s3_upload_id)
        storage.delete_prefix(f"uploads/{up.id}")
        with session_scope(url, write=True) as s:
            s.execute(delete(Upload).where(Upload.id == up.id))
        rep.purged_uploads.append(up.id)
    if settings.broker_url and settings.broker_url.startswith("sqla+sqlite"):
        _trim_sqlite_broker(settings)


def _trim_sqlite_broker(settings: Settings) -> None:
    """kombu's SQLAlchemy transport keeps delivered messages (visible = 0) forever."""
    from sqlalchemy import text

    from .db import get_engine

    eng = get_engine(str(settings.broker_url).removeprefix("sqla+"))
    try:
        with eng.begin() as c:
            c.execute(text("DELETE FROM kombu_message WHERE visible = 0 AND "
                           "timestamp < datetime('now', 'localtime', '-1 hour')"))
    except Exception as e:  # noqa: BLE001 - table not created yet, or busy: next round
        log.debug("broker trim skipped: %s", e)


class ReconcilerThread(threading.Thread):
    """Runs :func:`reconcile_once` every ``reconcile_interval_s`` until stopped."""

    def __init__(self, settings: Settings) -> None:
        super().__init__(name="hullscan-reconciler", daemon=True)
        self.settings = settings
        self.stop_event = threading.Event()

    def run(self) -> None:
        while not self.stop_event.wait(self.settings.reconcile_interval_s):
            try:
                reconcile_once(self.settings)
            except Exception:  # noqa: BLE001 - keep reconciling; the next round retries
                log.exception("reconcile round failed")

    def stop(self) -> None:
        self.stop_event.set()
