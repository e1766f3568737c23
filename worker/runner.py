"""Run one step: claim it, keep its lease alive, run the phase's code, store the
outputs, record the transition, send what comes next.

Failures are sorted at this edge: a transient error (database, broker or storage
unreachable) gives the step back and retries the task with back-off; a
``recon_core`` error fails the job with its ``code``; a cancelled job (noticed by
the heartbeat or the progress callback) stops the step quietly; anything else
fails the job as ``internal_error`` with the exception's text.
"""

from __future__ import annotations

import logging
import os
import threading
import time
from typing import Any

from celery.exceptions import SoftTimeLimitExceeded

from services import steps as tx
from services.db import session_scope
from services.errors import is_transient
from services.events import publish
from services.media import list_artifact_files, media_type
from services.queue import WEBHOOK_TASK, send, send_steps
from services.settings import Settings
from services.storage import get_storage
from services.uploads import hash_file
from services.webhooks import pending_for_job

from .sync import JobWorkspace

log = logging.getLogger("hullscan.worker")

JOB_INFO = "job.json"
"""Top-level workspace file the report stage reads (``recon_core.pipeline.report``)."""


class Stopped(Exception):
    """The job was cancelled, restarted or deleted, or our lease was lost."""


class Heartbeat(threading.Thread):
    """Extends the step's lease every ``heartbeat_s``; notices cancellation."""

    def __init__(self, settings: Settings, step_id: int, worker: str) -> None:
        super().__init__(name=f"heartbeat-{step_id}", daemon=True)
        self.settings, self.step_id, self.worker = settings, step_id, worker
        self.stopped = threading.Event()
        self._halt = threading.Event()

    def run(self) -> None:
        while not self._halt.wait(self.settings.heartbeat_s):
            try:
                with session_scope(str(self.settings.database_url), write=True) as s:
                    if not tx.heartbeat(s, self.settings, self.step_id, self.worker):
                        self.stopped.set()
                        return
            except Exception as e:  # noqa: BLE001 - transient: the lease has slack
                log.warning("heartbeat of step %s failed: %s", self.step_id, e)

    def halt(self) -> None:
        self._halt.set()


class Progress:
    """The ``progress(fraction, message)`` callback handed to the core.

    Maps the phase's fraction onto the stage (phases share the stage equally; in a
    unit phase the units take 90 %, the reduce 10 %), writes it at most every
    ``progress_interval_s``, publishes a wake-up for the event streams, and raises
    ``CancelledError`` once the job stopped.
    """

    def __init__(self, settings: Settings, claim: tx.Claim, hb: Heartbeat, n_phases: int,
                 kind: str) -> None:
        self.settings, self.claim, self.hb = settings, claim, hb
        self.n, self.kind = max(n_phases, 1), kind
        self._last = 0.0
        self._counts: tuple[int, int] | None = None

    def stage_fraction(self, f: float) -> float:
        k = self.claim.phase
        if self.kind == "unit":
            if self._counts is None:
                with session_scope(str(self.settings.database_url)) as s:
                    self._counts = tx.unit_counts(s, self.claim.job_id, self.claim.run,
                                                  self.claim.stage, k)
            done, total = self._counts
            return (k + 0.9 * (done + f) / max(total, 1)) / self.n
        if self.kind == "reduce":
            return (k + 0.9 + 0.1 * f) / self.n
        return (k + f) / self.n

    def __call__(self, fraction: float, message: str) -> bool:
        from recon_core.errors import CancelledError

        if self.hb.stopped.is_set():
            raise CancelledError(f"job {self.claim.job_id} stopped")
        now = time.monotonic()
        if now - self._last < self.settings.progress_interval_s and fraction < 1.0:
            return True
        self._last = now
        with session_scope(str(self.settings.database_url), write=True) as s:
            ok = tx.set_stage_progress(s, self.claim.job_id, self.claim.run, self.claim.stage,
                                       self.stage_fraction(min(max(fraction, 0.0), 1.0)),
                                       message)
        if not ok:
            self.hb.stopped.set()
            raise CancelledError(f"job {self.claim.job_id} stopped")
        publish(self.settings, self.claim.job_id, {"stage": self.claim.stage})
        return True


def worker_name(hostname: str | None) -> str:
    return f"{hostname or 'worker'}/{os.getpid()}"


def collect_artifacts(root: Any) -> list[tx.ArtifactFile]:
    out = []
    for p in list_artifact_files(root):
        rel = p.relative_to(root).as_posix()
        out.append(tx.ArtifactFile(rel, p.stat().st_size, hash_file(p), media_type(rel)))
    return out


def run_step(settings: Settings, step_id: int, worker: str, expect: str) -> str:
    """Claim and execute one step. Raises ``tx.Busy`` or transient errors for the task
    to retry; returns what happened (for logs and tests)."""
    url = str(settings.database_url)
    with session_scope(url, write=True) as s:
        claim = tx.claim_step(s, settings, step_id, worker, expect_kind=expect)
    if claim is None:
        return "skipped"
    publish(settings, claim.job_id, {"step": step_id})
    hb = Heartbeat(settings, step_id, worker)
    hb.start()
    try:
        outcome = _execute(settings, claim, worker, hb)
    except BaseException as e:  # noqa: BLE001 - sorted (and re-raised if need be) below
        outcome = _on_error(settings, claim, worker, e)
    finally:
        hb.halt()
    publish(settings, claim.job_id, {"step": step_id, "outcome": outcome})
    return outcome


def _on_error(settings: Settings, claim: tx.Claim, worker: str, e: BaseException) -> str:
    from pydantic import ValidationError

    from recon_core.errors import CancelledError, ReconError

    url = str(settings.database_url)
    if isinstance(e, CancelledError | Stopped):
        with session_scope(url, write=True) as s:
            tx.cancel_step(s, claim.step_id)
        return "cancelled"
    if is_transient(e):
        try:
            with session_scope(url, write=True) as s:
                tx.release_step(s, claim.step_id, worker)
        except Exception as e2:  # noqa: BLE001 - lease expiry hands it on anyway
            log.warning("could not release step %s: %s", claim.step_id, e2)
        raise e
    if isinstance(e, SoftTimeLimitExceeded):
        code, msg = "time_limit", (f"{claim.stage}: exceeded the soft time limit of "
                                   f"{settings.task_soft_time_limit_s:g} s")
    elif isinstance(e, ReconError):
        code, msg = e.code, str(e)
    elif isinstance(e, ValidationError):
        code, msg = "invalid_parameters", str(e)
    elif isinstance(e, Exception):
        log.exception("step %s (%s %s %s) failed", claim.step_id, claim.stage, claim.kind,
                      claim.unit)
        code, msg = "internal_error", f"{claim.stage}: {type(e).__name__}: {e}"
    else:  # KeyboardInterrupt, SystemExit: let the lease expire, someone else retries
        raise e
    log.info("job %s failed in %s %s %s: %s: %s", claim.job_id, claim.stage, claim.kind,
             claim.unit, code, msg)
    with session_scope(url, write=True) as s:
        tx.fail_step(s, claim.step_id, worker, code, msg)
        hooks = pending_for_job(s, claim.job_id)
    for h in hooks:
        send(settings, WEBHOOK_TASK, (h,))
    return f"failed:{code}"


def _execute(settings: Settings, claim: tx.Claim, worker: str, hb: Heartbeat) -> str:
    from recon_core.params import PipelineParams
    from recon_core.pipeline import reset_from, stage_phases
    from recon_core.pipeline.stages import mark_stage_done

    url = str(settings.database_url)
    params = PipelineParams.model_validate(claim.params)
    phases = stage_phases(claim.stage)
    phase = phases[claim.phase]
    storage = get_storage(settings)
    with JobWorkspace(settings, storage, claim.job_id) as jw:
        ws = jw.ws
        kind = claim.kind
        info = {"job_id": claim.job_id, "run": claim.run}
        if not ws.exists(JOB_INFO) or ws.read_json(JOB_INFO) != info:
            ws.write_json(JOB_INFO, info)  # the report stage names the job and run
        if kind == "plan":
            if claim.reset:
                reset_from(ws, claim.stage)
                keep = set(claim.keep_artifacts)
                for p in list_artifact_files(ws.root):
                    if p.relative_to(ws.root).as_posix() not in keep:
                        p.unlink()
            if hb.stopped.is_set():
                raise Stopped
            units = phase.list_units(ws, params)
            if units:
                jw.commit()
                with session_scope(url, write=True) as s:
                    refs = tx.finish_plan(s, claim.step_id, worker, list(units))
                send_steps(settings, refs)
                return f"planned:{len(units)}"
        elif kind == "unit":
            assert phase.run_unit is not None, f"{claim.stage}/{phase.name} has no run_unit"
            prog = Progress(settings, claim, hb, len(phases), "unit")
            phase.run_unit(ws, params, claim.unit, prog)
            if hb.stopped.is_set():
                raise Stopped
            jw.commit()
            with session_scope(url, write=True) as s:
                refs = tx.finish_unit(s, claim.step_id, worker, len(phases))
            send_steps(settings, refs)
            return "unit"
        # a reduce step, or a plan whose phase has no units: the reduce runs here
        prog = Progress(settings, claim, hb, len(phases), "reduce" if kind == "reduce" else "plan")
        if phase.reduce is not None:
            phase.reduce(ws, params, prog)
        if hb.stopped.is_set():
            raise Stopped
        last = claim.phase == len(phases) - 1
        artifacts = None
        if last:
            mark_stage_done(ws, claim.stage, claim.stage_seconds())
            artifacts = collect_artifacts(ws.root)
        jw.commit()
        with session_scope(url, write=True) as s:
            refs = tx.finish_phase(s, claim.step_id, worker, last_phase=last,
                                   artifacts=artifacts)
            hooks = pending_for_job(s, claim.job_id)
        send_steps(settings, refs)
        for h in hooks:
            send(settings, WEBHOOK_TASK, (h,))
        if last and claim.stage == claim.until_stage:
            jw.drop_cache()
        return "reduced"
