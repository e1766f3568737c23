"""Step transitions and the reconciler, driven directly against the database.

No worker here: the functions a worker calls are called in order, so the fan-in
(the chord kept in the database), leases, duplicates, cancellation, restarts and
the reconciler's repairs are checked step by step.
"""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import pytest
from sqlalchemy import select

from services import steps as tx
from services.db import migrate, session_scope
from services.jobs import InputSpec, cancel_job, create_job, restart_job
from services.keys import get_or_create_tenant
from services.models import (
    Artifact,
    Job,
    ServiceState,
    StageRun,
    Step,
    WebhookDelivery,
    utcnow,
)
from services.reconcile import EPOCH_STATE, reconcile_once
from services.settings import Settings

from .conftest import make_settings


@pytest.fixture
def st(tmp_path: Path) -> Settings:
    s = make_settings(tmp_path, max_step_attempts=3)
    migrate(str(s.database_url))
    return s


def _new_job(st: Settings, until: str = "register", callback: str | None = None) -> str:
    with session_scope(str(st.database_url), write=True) as s:
        t = get_or_create_tenant(s, "acme")
        job, refs = create_job(s, tenant_id=t.id, inputs=[InputSpec("a.ply", "inputs/000.ply",
                                                                   "0" * 64, 10)],
                               params={"until": until}, until=until, callback_url=callback,
                               idempotency_key=None, fingerprint=None)
        assert refs == [(refs[0][0], "plan", "ingest")]
        return job.id


def _step(st: Settings, job_id: str, **where: object) -> Step:
    with session_scope(str(st.database_url)) as s:
        q = select(Step).where(Step.job_id == job_id)
        for k, v in where.items():
            q = q.where(getattr(Step, k) == v)
        rows = list(s.scalars(q.order_by(Step.id)))
        assert len(rows) == 1, rows
        return rows[0]


def _claim(st: Settings, step_id: int, worker: str = "w1") -> tx.Claim | None:
    with session_scope(str(st.database_url), write=True) as s:
        return tx.claim_step(s, st, step_id, worker)


def _job(st: Settings, job_id: str) -> tuple[Job, dict[str, StageRun]]:
    with session_scope(str(st.database_url)) as s:
        j = s.get(Job, job_id)
        assert j is not None
        return j, {x.name: x for x in s.scalars(select(StageRun).where(StageRun.job_id == job_id))}


def test_fan_out_fan_in_and_stage_order(st: Settings) -> None:
    url = str(st.database_url)
    jid = _new_job(st, until="register", callback="http://127.0.0.1:9/hook")
    plan = _step(st, jid, stage="ingest", kind="plan")
    c = _claim(st, plan.id)
    assert c is not None and c.kind == "plan" and not c.reset
    assert _claim(st, plan.id, "w2") is None  # leased by w1: a duplicate message does nothing
    with session_scope(url, write=True) as s:
        refs = tx.finish_plan(s, plan.id, "w1", ["v0", "v1", "v2"])
    assert [r[1:] for r in refs] == [("unit", "ingest")] * 3
    units = [r[0] for r in refs]
    for k, uid in enumerate(units):
        assert _claim(st, uid, f"w{k}") is not None
    reduce_refs = []
    for k, uid in enumerate(units):
        with session_scope(url, write=True) as s:
            reduce_refs += tx.finish_unit(s, uid, f"w{k}", n_phases=1)
    assert len(reduce_refs) == 1 and reduce_refs[0][1] == "reduce"  # exactly one chord callback
    with session_scope(url, write=True) as s:  # a late duplicate of a unit changes nothing
        assert tx.finish_unit(s, units[0], "w0", n_phases=1) == []
    _, stages = _job(st, jid)
    assert stages["ingest"].progress == pytest.approx(0.9)
    red = reduce_refs[0][0]
    assert _claim(st, red) is not None
    with session_scope(url, write=True) as s:
        nxt = tx.finish_phase(s, red, "w1", last_phase=True, artifacts=[
            tx.ArtifactFile("merged.ply", 10, "a" * 64, "application/ply")])
    assert [r[1:] for r in nxt] == [("plan", "register")]
    job, stages = _job(st, jid)
    assert (job.status, job.current_stage) == ("running", "register")
    assert stages["ingest"].status == "succeeded" and stages["ingest"].seconds is not None
    assert stages["register"].status == "queued" and stages["filter"].status == "skipped"
    # register: a phase without units, reduced inline by its plan step, is the last stage
    c = _claim(st, nxt[0][0])
    assert c is not None
    with session_scope(url, write=True) as s:
        assert tx.finish_phase(s, nxt[0][0], "w1", last_phase=True, artifacts=[]) == []
    job, stages = _job(st, jid)
    assert job.status == "succeeded" and job.current_stage is None
    with session_scope(url) as s:
        hooks = list(s.scalars(select(WebhookDelivery)))
        assert [(h.event, h.status) for h in hooks] == [("job.succeeded", "pending")]
        assert [a.stage for a in s.scalars(select(Artifact))] == ["ingest"]


def test_lease_expiry_resend_and_worker_lost(st: Settings) -> None:
    url = str(st.database_url)
    jid = _new_job(st)
    plan = _step(st, jid, kind="plan")
    assert _claim(st, plan.id) is not None
    later = utcnow() + dt.timedelta(seconds=st.lease_s + 1)
    rep = reconcile_once(st, now=later)  # the worker died: no heartbeat
    assert plan.id in rep.expired and plan.id in rep.resent
    assert _step(st, jid, kind="plan").status == "queued"
    assert _claim(st, plan.id, "w2") is not None
    assert _step(st, jid, kind="plan").attempts == 2
    reconcile_once(st, now=later + dt.timedelta(seconds=st.lease_s + 1))
    assert _claim(st, plan.id, "w3") is not None
    reconcile_once(st, now=later + dt.timedelta(seconds=3 * st.lease_s))
    assert _claim(st, plan.id, "w4") is None  # 3 deaths: give up
    job, stages = _job(st, jid)
    assert job.status == "failed" and job.error_code == "worker_lost"
    assert stages["ingest"].status == "failed"
    with session_scope(url, write=True) as s:
        assert tx.heartbeat(s, st, plan.id, "w3") is False


def test_heartbeat_extends_the_lease_and_sees_cancel(st: Settings) -> None:
    url = str(st.database_url)
    jid = _new_job(st)
    plan = _step(st, jid, kind="plan")
    _claim(st, plan.id)
    before = _step(st, jid, kind="plan").lease_until
    with session_scope(url, write=True) as s:
        assert tx.heartbeat(s, st, plan.id, "w1") is True
        assert tx.heartbeat(s, st, plan.id, "intruder") is False
    assert _step(st, jid, kind="plan").lease_until >= before  # type: ignore[operator]
    with session_scope(url, write=True) as s:
        j = s.get(Job, jid)
        assert j is not None and cancel_job(s, j)
    with session_scope(url, write=True) as s:
        assert tx.heartbeat(s, st, plan.id, "w1") is False
        assert tx.set_stage_progress(s, jid, 1, "ingest", 0.5, "x") is False
        assert tx.finish_plan(s, plan.id, "w1", ["v0"]) == []  # a stopped job takes nothing
    assert _step(st, jid, kind="plan").status == "superseded"


def test_restart_waits_for_the_old_run_and_resets(st: Settings) -> None:
    url = str(st.database_url)
    jid = _new_job(st, until="register")
    plan = _step(st, jid, kind="plan")
    _claim(st, plan.id)
    with session_scope(url, write=True) as s:
        tx.finish_phase(s, plan.id, "w1", last_phase=True, artifacts=[
            tx.ArtifactFile("a.json", 1, "1" * 64, "application/json")])
    reg = _step(st, jid, stage="register")
    _claim(st, reg.id)
    with session_scope(url, write=True) as s:
        tx.fail_step(s, reg.id, "w1", "registration_failed", "views do not overlap")
    job, _ = _job(st, jid)
    assert (job.status, job.error_code) == ("failed", "registration_failed")
    # an old-run unit still holds a live lease somewhere
    with session_scope(url, write=True) as s:
        s.add(Step(job_id=jid, run=1, stage="register", phase=0, kind="unit", unit="late",
                   status="running", lease_until=utcnow() + dt.timedelta(seconds=60)))
    with session_scope(url, write=True) as s:
        j = s.get(Job, jid)
        assert j is not None
        refs = restart_job(s, j, from_stage=None, params=None, until=None)
    assert refs[0][2] == "register"
    with pytest.raises(tx.Busy):
        _claim(st, refs[0][0])
    with session_scope(url, write=True) as s:
        late = s.scalar(select(Step).where(Step.unit == "late"))
        assert late is not None
        late.lease_until = utcnow() - dt.timedelta(seconds=1)
    c = _claim(st, refs[0][0])
    assert c is not None and c.reset and c.run == 2 and c.keep_artifacts == ("a.json",)
    job, stages = _job(st, jid)
    assert stages["ingest"].status == "succeeded" and stages["register"].status == "running"
    # restart from ingest with new parameters drops the ingest artifacts too
    with session_scope(url, write=True) as s:
        tx.fail_step(s, refs[0][0], "w1", "x", "y")
    with session_scope(url, write=True) as s:
        j = s.get(Job, jid)
        assert j is not None
        restart_job(s, j, from_stage="ingest", params={"until": "ingest"}, until="ingest")
        assert s.scalars(select(Artifact).where(Artifact.job_id == jid)).all() == []
    job, stages = _job(st, jid)
    assert (job.run, job.until_stage, stages["register"].status) == (3, "ingest", "skipped")


def test_reconcile_resends_queued_steps_after_a_broker_restart(tmp_path: Path,
                                                               redis_url: str) -> None:
    import redis

    st = make_settings(tmp_path, broker_url=redis_url)
    migrate(str(st.database_url))
    url = str(st.database_url)
    jid = _new_job(st)
    plan = _step(st, jid, kind="plan")
    rep = reconcile_once(st)
    assert not rep.epoch_changed and rep.resent == []  # first sight of the broker
    with session_scope(url) as s:
        assert s.get(ServiceState, EPOCH_STATE) is not None
    r = redis.Redis.from_url(redis_url)
    r.delete(f"{st.redis_prefix}:broker-epoch")  # what a restart without persistence does
    rep = reconcile_once(st)
    assert rep.epoch_changed and rep.resent == [plan.id]
    assert reconcile_once(st).resent == []  # once
    r.delete(st.queue)
    r.close()


def test_reconcile_resends_a_step_queued_too_long(st: Settings) -> None:
    jid = _new_job(st)
    plan = _step(st, jid, kind="plan")
    assert reconcile_once(st).resent == []  # just queued: its message is on its way
    later = utcnow() + dt.timedelta(seconds=float(st.requeue_after_s or 0) + 1)
    assert reconcile_once(st, now=later).resent == [plan.id]
    assert reconcile_once(st, now=later).resent == []  # once per period, not every round


def test_reconcile_supersedes_steps_of_stopped_jobs_and_purges_deleted(st: Settings) -> None:
    from services.jobs import delete_job
    from services.storage import get_storage

    url = str(st.database_url)
    jid = _new_job(st)
    get_storage(st).put_bytes(f"jobs/{jid}/inputs.json", b"[]")
    with session_scope(url, write=True) as s:
        j = s.get(Job, jid)
        assert j is not None
        delete_job(s, j)
    rep = reconcile_once(st)
    assert rep.superseded == 1 and rep.purged_jobs == [jid]
    with session_scope(url) as s:
        assert s.get(Job, jid) is None
    assert get_storage(st).list(f"jobs/{jid}") == []


def test_housekeeping_trims_the_sqlite_broker_and_old_caches(st: Settings,
                                                             tmp_path: Path) -> None:
    import os
    import time

    from sqlalchemy import text

    from services.db import get_engine
    from services.queue import send
    from worker.sync import prune_cache

    assert send(st, "hullscan.stage.ingest", (123,))
    eng = get_engine(str(st.broker_url).removeprefix("sqla+"))
    with eng.begin() as c:  # a delivered message from two hours ago
        c.execute(text("UPDATE kombu_message SET visible = 0, "
                       "timestamp = datetime('now', 'localtime', '-2 hours')"))
    reconcile_once(st)
    with eng.connect() as c:
        assert c.execute(text("SELECT count(*) FROM kombu_message")).scalar() == 0
    old = Path(str(st.worker_cache_dir)) / "host-1" / "job-old"
    new = Path(str(st.worker_cache_dir)) / "host-1" / "job-new"
    for d in (old, new):
        d.mkdir(parents=True)
        (d / "x.npz").write_bytes(b"x")
    os.utime(old, (time.time() - 3 * 86400,) * 2)
    prune_cache(st)
    assert not old.exists() and new.exists()
