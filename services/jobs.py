"""Job state transitions the API makes: create, cancel, restart, delete, and reads.

Lifecycle (DESIGN §4)::

    queued ──▶ running (stage, progress 0..1) ──▶ succeeded | failed (code, message)
       └──────────────┴──▶ cancelled
    failed | cancelled | succeeded ──restart──▶ queued (run + 1)

Every transition happens in one database transaction together with the step rows
it creates (``queued``); messages are sent after the commit (:mod:`services.queue`),
so a crash between the two leaves a queued step the reconciler sends again.
The worker-side transitions (claim, progress, finish, fail) are in
:mod:`services.steps`.
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass
from typing import Any

from sqlalchemy import delete, select
from sqlalchemy.orm import Session

from .errors import Conflict
from .models import Artifact, Job, JobInput, StageRun, Step, Upload, new_id, utcnow

STAGES: tuple[str, ...] = (
    "ingest", "register", "filter", "mesh", "fit", "deviation", "export", "report",
)
"""The pipeline's stages, in order (the same tuple as ``recon_core.pipeline.STAGES``,
kept here so the API does not import the pipeline package; a test checks they agree)."""

TERMINAL = frozenset({"succeeded", "failed", "cancelled"})
ACTIVE = frozenset({"queued", "running"})

StepRef = tuple[int, str, str]  # (step id, kind, stage): what services.queue.send_steps takes


@dataclass(frozen=True)
class InputSpec:
    name: str
    path: str
    sha256: str
    size: int
    unit: str | None = None


def stages_between(start: str, until: str) -> list[str]:
    i, j = STAGES.index(start), STAGES.index(until)
    return list(STAGES[i:j + 1])


def lock_job(s: Session, job_id: str) -> Job | None:
    return s.get(Job, job_id, with_for_update=True, populate_existing=True)


def get_job(s: Session, tenant_id: str, job_id: str) -> Job | None:
    """A tenant's job (None for another tenant's id or a deleted job)."""
    j = s.get(Job, job_id)
    if j is None or j.tenant_id != tenant_id or j.deleted_at is not None:
        return None
    return j


def _first_step(s: Session, job: Job, stage: str) -> Step:
    step = Step(job_id=job.id, run=job.run, stage=stage, phase=0, kind="plan", unit="",
                status="queued", enqueued_at=utcnow())
    s.add(step)
    return step


def create_job(s: Session, *, tenant_id: str, inputs: list[InputSpec], params: dict[str, Any],
               until: str, callback_url: str | None, idempotency_key: str | None,
               fingerprint: str | None, job_id: str | None = None) -> tuple[Job, list[StepRef]]:
    """A queued job, its inputs and stages, and the first step (ingest, phase 0)."""
    now = utcnow()
    job = Job(id=job_id or new_id(), tenant_id=tenant_id, status="queued", run=1,
              params=params, start_stage=STAGES[0], until_stage=until,
              current_stage=STAGES[0], callback_url=callback_url,
              idempotency_key=idempotency_key, fingerprint=fingerprint, seq=0,
              created_at=now, updated_at=now)
    job.inputs = [JobInput(position=k, name=inp.name, path=inp.path, sha256=inp.sha256,
                           size=inp.size, unit=inp.unit) for k, inp in enumerate(inputs)]
    todo = set(stages_between(STAGES[0], until))
    job.stages = [StageRun(name=name, position=k, progress=0.0,
                           status=("queued" if k == 0 else "pending") if name in todo
                           else "skipped") for k, name in enumerate(STAGES)]
    job.artifacts = []
    s.add(job)
    step = _first_step(s, job, STAGES[0])
    s.flush()  # one flush: the unit of work orders the inserts (jobs first)
    return job, [(step.id, step.kind, step.stage)]


def cancel_job(s: Session, job: Job) -> bool:
    """Cancel a queued or running job (workers notice and stop); False if already over."""
    if job.status in TERMINAL:
        return False
    now = utcnow()
    job.status = "cancelled"
    job.error_code = "cancelled"
    job.error_message = "cancelled by the client"
    job.finished_at = now
    job.updated_at = now
    job.seq += 1
    for st in job.stages:
        if st.status in ("queued", "running"):
            st.status = "cancelled"
            st.finished_at = now
    return True


def first_unfinished(job: Job) -> str | None:
    for st in job.stages:
        if st.status != "succeeded" and st.status != "skipped":
            return st.name
    for st in job.stages:
        if st.status == "skipped":
            return st.name
    return None


def restart_job(s: Session, job: Job, *, from_stage: str | None, params: dict[str, Any] | None,
                until: str | None) -> list[StepRef]:
    """Queue the job again (run + 1) from ``from_stage`` or its first unfinished stage.

    Stages before the start keep their results; the artifacts of the start stage and
    later ones are forgotten (the worker deletes their files before running again).
    """
    if job.status in ACTIVE:
        raise Conflict(f"job {job.id} is {job.status}; cancel it before restarting")
    first = first_unfinished(job)
    start = from_stage or first
    if start is None:
        raise Conflict(f"job {job.id} has no unfinished stage; name a stage to restart from")
    if first is not None and STAGES.index(start) > STAGES.index(first):
        raise Conflict(f"cannot restart from {start!r}: stage {first!r} has not finished")
    new_until = until or job.until_stage
    if STAGES.index(new_until) < STAGES.index(start):
        raise Conflict(f"restart stage {start!r} comes after the job's last stage {new_until!r}")
    now = utcnow()
    if params is not None:
        job.params = params
    job.until_stage = new_until
    job.run += 1
    job.status = "queued"
    job.start_stage = start
    job.current_stage = start
    job.error_code = job.error_message = None
    job.finished_at = None
    job.updated_at = now
    job.seq += 1
    todo = set(stages_between(start, new_until))
    later = set(STAGES[STAGES.index(start):])
    for st in job.stages:
        if st.name in later:
            st.status = ("queued" if st.name == start else "pending") if st.name in todo \
                else "skipped"
            st.progress = 0.0
            st.started_at = st.finished_at = None
            st.seconds = None
            st.message = None
    s.execute(delete(Artifact).where(Artifact.job_id == job.id,
                                     Artifact.stage.in_(sorted(later))))
    s.expire(job, ["artifacts"])
    step = _first_step(s, job, start)
    s.flush()
    return [(step.id, step.kind, step.stage)]


def delete_job(s: Session, job: Job) -> None:
    """Tombstone the job (404 from now on); the reconciler purges rows and files once
    no worker holds a lease on it."""
    cancel_job(s, job)
    job.deleted_at = utcnow()
    job.seq += 1
    s.execute(delete(Upload).where(Upload.job_id == job.id))


def job_progress(job: Any, stages: list[Any]) -> float:
    """Overall progress of the current run: the mean over the stages it runs."""
    todo = stages_between(job.start_stage, job.until_stage)
    if job.status == "succeeded":
        return 1.0
    by_name = {st.name: st for st in stages}
    total = 0.0
    for name in todo:
        st = by_name.get(name)
        if st is None:
            continue
        total += 1.0 if st.status == "succeeded" else min(max(st.progress, 0.0), 1.0)
    return round(total / max(len(todo), 1), 4)


@dataclass(frozen=True)
class JobRows:
    """A job and its stages, inputs and artifacts as plain rows (attribute access)."""

    job: Any
    stages: list[Any]
    inputs: list[Any]
    artifacts: list[Any]


def load_job_rows(s: Session, job_ids: list[str],
                  tenant_id: str | None = None) -> dict[str, JobRows]:
    """The read path of the API: four Core queries for any number of jobs, no ORM
    objects (several times cheaper than loading the relationships). Deleted jobs and,
    with ``tenant_id``, other tenants' jobs are left out."""
    if not job_ids:
        return {}
    jt, st, it, at = (Job.__table__, StageRun.__table__, JobInput.__table__,
                      Artifact.__table__)
    q = select(jt).where(jt.c.id.in_(job_ids), jt.c.deleted_at.is_(None))
    if tenant_id is not None:
        q = q.where(jt.c.tenant_id == tenant_id)
    jobs = {r.id: r for r in s.execute(q)}
    if not jobs:
        return {}
    ids = list(jobs)
    parts: dict[str, dict[str, list[Any]]] = {i: {"s": [], "i": [], "a": []} for i in ids}
    for r in s.execute(select(st).where(st.c.job_id.in_(ids)).order_by(st.c.position)):
        parts[r.job_id]["s"].append(r)
    for r in s.execute(select(it).where(it.c.job_id.in_(ids)).order_by(it.c.position)):
        parts[r.job_id]["i"].append(r)
    for r in s.execute(select(at).where(at.c.job_id.in_(ids)).order_by(at.c.name)):
        parts[r.job_id]["a"].append(r)
    return {i: JobRows(jobs[i], parts[i]["s"], parts[i]["i"], parts[i]["a"]) for i in ids}


def list_jobs(s: Session, tenant_id: str, *, status: str | None, limit: int,
              cursor: tuple[dt.datetime, str] | None) -> list[Job]:
    """Newest first; ``cursor`` is the (created_at, id) of the last job already seen."""
    q = select(Job).where(Job.tenant_id == tenant_id, Job.deleted_at.is_(None))
    if status:
        q = q.where(Job.status == status)
    if cursor is not None:
        c_at, c_id = cursor
        q = q.where((Job.created_at < c_at) | ((Job.created_at == c_at) & (Job.id < c_id)))
    q = q.order_by(Job.created_at.desc(), Job.id.desc()).limit(limit)
    return list(s.scalars(q))


def find_idempotent(s: Session, tenant_id: str, key: str) -> Job | None:
    return s.scalar(select(Job).where(Job.tenant_id == tenant_id,
                                      Job.idempotency_key == key))
