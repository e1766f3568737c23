"""Worker-side transitions: claim a step, heartbeat, progress, finish, fail.

A step is claimed under a lease (``lease_until``) that the worker's heartbeat keeps
extending; a second message for the same step (a duplicate from the broker, or a
resend by the reconciler) finds it done, or leased by someone else, and does
nothing. A step of an older run, or of a job that is no longer active, is
superseded. Fan-in works like a chord callback kept in the database: the unit that
completes a phase creates the phase's reduce step, under the job's row lock, so
exactly one reduce is queued however the units interleave.
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass
from typing import Any

from sqlalchemy import func, select, update
from sqlalchemy.orm import Session

from .jobs import ACTIVE, STAGES, StepRef, lock_job
from .models import Artifact, Job, StageRun, Step, WebhookDelivery, utcnow
from .settings import Settings


@dataclass(frozen=True)
class Claim:
    step_id: int
    job_id: str
    tenant_id: str
    run: int
    stage: str
    phase: int
    kind: str
    unit: str
    params: dict[str, Any]
    start_stage: str
    until_stage: str
    attempt: int
    reset: bool
    """True for the first step of a restarted run: forget the later stages' state first."""
    keep_artifacts: tuple[str, ...]
    """Artifacts of earlier stages (a reset deletes every other top-level file)."""
    stage_started_at: dt.datetime | None = None

    def stage_seconds(self) -> float:
        """Wall time of the stage so far (queueing between its steps included)."""
        if self.stage_started_at is None:
            return 0.0
        return max((utcnow() - self.stage_started_at).total_seconds(), 0.0)


class Busy(Exception):
    """The job still has live steps of an older run; try again shortly."""


def _stage(s: Session, job_id: str, name: str) -> StageRun | None:
    return s.scalar(select(StageRun).where(StageRun.job_id == job_id, StageRun.name == name))


def _touch(job: Job, now: dt.datetime) -> None:
    job.seq += 1
    job.updated_at = now


def claim_step(s: Session, settings: Settings, step_id: int, worker: str,
               expect_kind: str | None = None) -> Claim | None:
    """Take a step under a lease, or None if there is nothing (left) to do.

    Raises :class:`Busy` when an older run of the job still holds a live lease.
    A step that already used ``max_step_attempts`` claims fails its job
    (``worker_lost``: the workers running it keep dying).
    """
    now = utcnow()
    step = s.get(Step, step_id, with_for_update=True)
    if step is None or step.status in ("done", "failed", "superseded", "cancelled"):
        return None
    if expect_kind is not None and step.kind != expect_kind and not (
            expect_kind == "stage" and step.kind in ("plan", "reduce")):
        return None
    job = lock_job(s, step.job_id)
    if job is None or job.deleted_at is not None or job.run != step.run \
            or job.status not in ACTIVE:
        step.status = "superseded"
        return None
    if step.status == "running" and step.lease_until is not None and step.lease_until > now:
        return None  # another worker holds it
    older = s.scalar(select(func.count()).select_from(Step).where(
        Step.job_id == job.id, Step.run < job.run, Step.status == "running",
        Step.lease_until > now))
    if older:
        raise Busy(f"job {job.id}: {older} step(s) of an older run still running")
    if step.attempts >= settings.max_step_attempts:
        fail_job_locked(s, job, step, "worker_lost",
                        f"{step.stage} {step.kind} {step.unit}".strip()
                        + f": the worker running it stopped {step.attempts} times")
        return None
    step.status = "running"
    step.attempts += 1
    step.worker = worker
    step.workers = [*list(step.workers or []), worker]
    step.started_at = step.started_at or now
    step.lease_until = now + dt.timedelta(seconds=settings.lease_s)
    if job.status == "queued":
        job.status = "running"
        job.started_at = job.started_at or now
    job.current_stage = step.stage
    st = _stage(s, job.id, step.stage)
    if st is not None and st.status in ("queued", "pending"):
        st.status = "running"
        st.started_at = st.started_at or now
    _touch(job, now)
    reset = step.kind == "plan" and step.phase == 0 and step.stage == job.start_stage \
        and job.run > 1
    keep: tuple[str, ...] = ()
    if reset:
        keep = tuple(s.scalars(select(Artifact.name).where(Artifact.job_id == job.id)))
    return Claim(step.id, job.id, job.tenant_id, job.run, step.stage, step.phase, step.kind,
                 step.unit, dict(job.params), job.start_stage, job.until_stage, step.attempts,
                 reset, keep, st.started_at if st is not None else None)


def heartbeat(s: Session, settings: Settings, step_id: int, worker: str) -> bool:
    """Extend the lease; False if the step is no longer ours or its job stopped."""
    now = utcnow()
    r = s.execute(update(Step).where(Step.id == step_id, Step.status == "running",
                                     Step.worker == worker)
                  .values(lease_until=now + dt.timedelta(seconds=settings.lease_s)))
    if not r.rowcount:  # type: ignore[attr-defined]
        return False
    row = s.execute(select(Job.status, Job.run, Job.deleted_at, Step.run).join(
        Step, Step.job_id == Job.id).where(Step.id == step_id)).first()
    return bool(row and row[0] in ACTIVE and row[1] == row[3] and row[2] is None)


def release_step(s: Session, step_id: int, worker: str) -> None:
    """Give a step back (transient error): queued again, this attempt not counted."""
    s.execute(update(Step).where(Step.id == step_id, Step.status == "running",
                                 Step.worker == worker)
              .values(status="queued", lease_until=None, enqueued_at=utcnow(),
                      attempts=Step.attempts - 1))


def set_stage_progress(s: Session, job_id: str, run: int, stage: str, fraction: float,
                       message: str) -> bool:
    """Monotonic stage progress; returns False if the job stopped (cancel it)."""
    job = s.get(Job, job_id)
    if job is None or job.run != run or job.status not in ACTIVE or job.deleted_at:
        return False
    s.execute(update(StageRun).where(StageRun.job_id == job_id, StageRun.name == stage,
                                     StageRun.progress < fraction)
              .values(progress=min(fraction, 0.999), message=message[:500]))
    s.execute(update(Job).where(Job.id == job_id).values(seq=Job.seq + 1, updated_at=utcnow()))
    return True


def unit_counts(s: Session, job_id: str, run: int, stage: str, phase: int) -> tuple[int, int]:
    """(done, total) unit steps of a phase."""
    rows = s.execute(select(Step.status, func.count()).where(
        Step.job_id == job_id, Step.run == run, Step.stage == stage, Step.phase == phase,
        Step.kind == "unit").group_by(Step.status)).all()
    total = sum(n for _, n in rows)
    done = sum(n for st, n in rows if st == "done")
    return done, total


def _owned(s: Session, step_id: int, worker: str) -> tuple[Step, Job] | None:
    step = s.get(Step, step_id, with_for_update=True)
    if step is None or step.status != "running" or step.worker != worker:
        return None
    job = lock_job(s, step.job_id)
    if job is None or job.run != step.run or job.status not in ACTIVE or job.deleted_at:
        step.status = "superseded"
        return None
    return step, job


def finish_plan(s: Session, step_id: int, worker: str, units: list[str]) -> list[StepRef]:
    """The phase's units are known: queue one step per unit (the group)."""
    owned = _owned(s, step_id, worker)
    if owned is None:
        return []
    step, job = owned
    now = utcnow()
    existing = set(s.scalars(select(Step.unit).where(
        Step.job_id == job.id, Step.run == job.run, Step.stage == step.stage,
        Step.phase == step.phase, Step.kind == "unit")))
    new = [Step(job_id=job.id, run=job.run, stage=step.stage, phase=step.phase, kind="unit",
                unit=u, status="queued", enqueued_at=now) for u in units if u not in existing]
    s.add_all(new)
    step.status = "done"
    step.finished_at = now
    step.lease_until = None
    _touch(job, now)
    s.flush()
    return [(x.id, "unit", x.stage) for x in new]


def finish_unit(s: Session, step_id: int, worker: str, n_phases: int) -> list[StepRef]:
    """One unit done; the last one of its phase queues the reduce (the chord callback)."""
    owned = _owned(s, step_id, worker)
    if owned is None:
        return []
    step, job = owned
    now = utcnow()
    step.status = "done"
    step.finished_at = now
    step.lease_until = None
    step.progress = 1.0
    s.flush()
    done, total = unit_counts(s, job.id, job.run, step.stage, step.phase)
    frac = (step.phase + 0.9 * done / max(total, 1)) / max(n_phases, 1)
    s.execute(update(StageRun).where(StageRun.job_id == job.id, StageRun.name == step.stage,
                                     StageRun.progress < frac).values(progress=frac))
    _touch(job, now)
    if done < total:
        return []
    exists = s.scalar(select(Step.id).where(
        Step.job_id == job.id, Step.run == job.run, Step.stage == step.stage,
        Step.phase == step.phase, Step.kind == "reduce"))
    if exists is not None:
        return []
    red = Step(job_id=job.id, run=job.run, stage=step.stage, phase=step.phase, kind="reduce",
               unit="", status="queued", enqueued_at=now)
    s.add(red)
    s.flush()
    return [(red.id, "reduce", red.stage)]


@dataclass(frozen=True)
class ArtifactFile:
    name: str
    size: int
    sha256: str
    media_type: str


def finish_phase(s: Session, step_id: int, worker: str, *, last_phase: bool,
                 artifacts: list[ArtifactFile] | None = None) -> list[StepRef]:
    """A phase's reduce is done (or a phase without units): queue what comes next —
    the next phase, the next stage, or nothing (the job succeeded)."""
    owned = _owned(s, step_id, worker)
    if owned is None:
        return []
    step, job = owned
    now = utcnow()
    step.status = "done"
    step.finished_at = now
    step.lease_until = None
    if not last_phase:
        nxt = Step(job_id=job.id, run=job.run, stage=step.stage, phase=step.phase + 1,
                   kind="plan", unit="", status="queued", enqueued_at=now)
        s.add(nxt)
        _touch(job, now)
        s.flush()
        return [(nxt.id, "plan", nxt.stage)]
    st = _stage(s, job.id, step.stage)
    if st is not None:
        st.status = "succeeded"
        st.progress = 1.0
        st.finished_at = now
        st.seconds = (now - (st.started_at or now)).total_seconds()
        st.message = None
    if artifacts is not None:
        record_artifacts(s, job.id, step.stage, artifacts)
    _touch(job, now)
    if step.stage == job.until_stage:
        job.status = "succeeded"
        job.finished_at = now
        job.current_stage = None
        queue_webhook(s, job, "job.succeeded")
        s.flush()
        return []
    nxt_stage = STAGES[STAGES.index(step.stage) + 1]
    nst = _stage(s, job.id, nxt_stage)
    if nst is not None:
        nst.status = "queued"
    job.current_stage = nxt_stage
    nxt = Step(job_id=job.id, run=job.run, stage=nxt_stage, phase=0, kind="plan", unit="",
               status="queued", enqueued_at=now)
    s.add(nxt)
    s.flush()
    return [(nxt.id, "plan", nxt.stage)]


def record_artifacts(s: Session, job_id: str, stage: str, files: list[ArtifactFile]) -> None:
    """Upsert the job's artifact rows: one row per name; a changed file moves to ``stage``."""
    now = utcnow()
    rows = {a.name: a for a in s.scalars(select(Artifact).where(Artifact.job_id == job_id))}
    for f in files:
        a = rows.get(f.name)
        if a is None:
            s.add(Artifact(job_id=job_id, name=f.name, stage=stage, size=f.size,
                           sha256=f.sha256, media_type=f.media_type, created_at=now,
                           updated_at=now))
        elif a.sha256 != f.sha256 or a.size != f.size:
            a.stage, a.size, a.sha256, a.media_type, a.updated_at = (
                stage, f.size, f.sha256, f.media_type, now)


def fail_step(s: Session, step_id: int, worker: str | None, code: str, message: str) -> bool:
    """The step failed for good: fail its job (if it is still this run's)."""
    step = s.get(Step, step_id, with_for_update=True)
    if step is None:
        return False
    job = lock_job(s, step.job_id)
    if job is None or job.run != step.run or job.status not in ACTIVE:
        step.status = "superseded"
        return False
    fail_job_locked(s, job, step, code, message)
    return True


def cancel_step(s: Session, step_id: int) -> None:
    s.execute(update(Step).where(Step.id == step_id, Step.status == "running")
              .values(status="cancelled", lease_until=None, finished_at=utcnow()))


def fail_job_locked(s: Session, job: Job, step: Step, code: str, message: str) -> None:
    now = utcnow()
    step.status = "failed"
    step.error = f"{code}: {message}"[:4000]
    step.finished_at = now
    step.lease_until = None
    job.status = "failed"
    job.error_code = code[:64]
    job.error_message = message[:4000]
    job.finished_at = now
    st = _stage(s, job.id, step.stage)
    if st is not None:
        st.status = "failed"
        st.finished_at = now
        st.seconds = (now - (st.started_at or now)).total_seconds()
        st.message = message[:500]
    _touch(job, now)
    queue_webhook(s, job, "job.failed")


def queue_webhook(s: Session, job: Job, event: str) -> WebhookDelivery | None:
    if not job.callback_url:
        return None
    d = WebhookDelivery(job_id=job.id, event=event, url=job.callback_url, payload={
        "event": event, "job_id": job.id, "run": job.run, "status": job.status,
        "error": ({"code": job.error_code, "message": job.error_message}
                  if job.error_code else None),
        "finished_at": (job.finished_at or utcnow()).isoformat()},
        status="pending", next_attempt_at=utcnow())
    s.add(d)
    return d
