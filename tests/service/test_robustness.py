"""Robustness against the real PostgreSQL and Redis of this machine, with worker
processes: SIGKILL mid-stage, a Redis restart with jobs queued, 100 concurrent jobs,
one job spread over two workers sharing an S3-compatible store."""

from __future__ import annotations

import concurrent.futures as cf
import socket
import subprocess
import time
import uuid
from collections import Counter
from pathlib import Path
from typing import Any

import httpx
import pytest
from sqlalchemy import func, select

from services.db import session_scope
from services.models import Artifact, Job, Step
from services.storage import get_storage

from .helpers import auth, ply_bytes, upload, wait_job
from .stack import Stack
from .test_runner import implemented_stages

pytestmark = [pytest.mark.service, pytest.mark.slow]

REDIS_START = ["redis-server", "--daemonize", "yes", "--bind", "127.0.0.1", "-::1", "--port",
               "6379", "--save", "", "--appendonly", "no", "--dir", "/var/lib/redis",
               "--logfile", "/var/log/redis/ci.log"]


def _prod(request: Any, s3: bool = False) -> dict[str, Any]:
    kw: dict[str, Any] = dict(pg=request.getfixturevalue("fresh_pg"),
                              redis=request.getfixturevalue("redis_url"))
    if s3:
        kw.update(s3=request.getfixturevalue("s3_endpoint"), s3_chunk_min_bytes=64 << 10)
    return kw


def _steps(st: Stack, jid: str) -> list[Step]:
    with session_scope(str(st.settings.database_url)) as s:
        return list(s.scalars(select(Step).where(Step.job_id == jid).order_by(Step.id)))


def _wait(cond: Any, timeout: float, what: str, st: Stack | None = None) -> Any:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        v = cond()
        if v:
            return v
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}\n{st.logs_tail() if st else ''}")


def test_worker_sigkill_mid_stage(tmp_path: Path, request: Any,
                                  propeller_scans: list[Path]) -> None:
    """SIGKILL the worker while it meshes (Poisson, seconds): after a new worker starts,
    the job finishes, every step ran to completion once, every artifact exists once."""
    if "mesh" not in implemented_stages():
        pytest.xfail("needs the mesh stage; implemented: " + ", ".join(implemented_stages()))
    with Stack(tmp_path, "production", **_prod(request)) as st:
        c, key = st.client, st.key
        ups = [upload(c, key, f.read_bytes(), f.name, chunk=64 << 10) for f in propeller_scans]
        st.wait_workers_ready()
        jid = c.post("/v1/jobs", headers=auth(key), json={
            "inputs": [{"upload_id": u["id"]} for u in ups],
            "params": {"until": "mesh"}}).json()["id"]
        victim = _wait(lambda: next((s for s in _steps(st, jid) if s.stage == "mesh"
                                     and s.status == "running"), None), 240,
                       "the mesh stage to run", st)
        time.sleep(1.5)  # in the middle of the Poisson reconstruction
        st.workers[0].kill()  # SIGKILL, main process and pool child
        st.workers[0].p.wait(10)
        row = next(s for s in _steps(st, jid) if s.id == victim.id)
        assert row.status == "running" and row.attempts == 1  # nobody finished it
        assert c.get(f"/v1/jobs/{jid}", headers=auth(key)).json()["status"] == "running"
        st.add_worker("w-restarted")
        j = wait_job(c, key, jid, timeout=300)
        assert j["status"] == "succeeded", (j, st.logs_tail())
        steps = _steps(st, jid)
        again = next(s for s in steps if s.id == victim.id)
        assert again.status == "done" and again.attempts == 2, again.__dict__
        assert again.workers[0] != again.workers[-1]
        # one copy of everything: one step per unit, unique artifacts, no partial files
        ident = Counter((s.stage, s.phase, s.kind, s.unit) for s in steps)
        assert max(ident.values()) == 1
        names = [a["name"] for a in j["artifacts"]]
        assert len(names) == len(set(names)) and {"merged.ply", "mesh.ply"} <= set(names)
        with session_scope(str(st.settings.database_url)) as s:
            assert s.scalar(select(func.count()).select_from(Artifact).where(
                Artifact.job_id == jid)) == len(names)
        keys = [o.key for o in get_storage(st.settings).list(f"jobs/{jid}")]
        assert len(keys) == len(set(keys))
        root = Path(str(st.settings.storage_root)) / "jobs" / jid
        leftovers = [p for p in root.rglob("*") if p.name.startswith(".") or ".part" in p.name]
        assert leftovers == []
        for a in j["artifacts"]:
            assert (root / a["name"]).stat().st_size == a["size"]


def _redis_restart() -> None:
    subprocess.run(["redis-cli", "-p", "6379", "shutdown", "nosave"], capture_output=True,
                   timeout=30)

    def down() -> bool:
        try:
            socket.create_connection(("127.0.0.1", 6379), timeout=0.5).close()
            return False
        except OSError:
            return True

    _wait(down, 30, "redis to stop")
    time.sleep(1.0)
    subprocess.run(REDIS_START, check=True, capture_output=True, timeout=30)
    _wait(lambda: subprocess.run(["redis-cli", "ping"], capture_output=True, text=True)
          .stdout.strip() == "PONG", 30, "redis to start")


def test_redis_restart_with_jobs_queued(tmp_path: Path, request: Any) -> None:
    with Stack(tmp_path, "production", **_prod(request)) as st:
        c, key = st.client, st.key
        st.wait_workers_ready()
        ids = []
        for k in range(12):
            r = c.post("/v1/jobs", headers=auth(key), data={"params": '{"until": "ingest"}'},
                       files=[("files", (f"s{k}.ply", ply_bytes(20_000, seed=k, binary=True)))])
            assert r.status_code == 202
            ids.append(r.json()["id"])

        def some_done() -> bool:
            r = c.get("/v1/jobs", headers=auth(key), params={"status": "succeeded"})
            return bool(r.json()["items"])

        _wait(some_done, 120, "a first job", st)
        _redis_restart()  # the queued messages are gone
        # the API keeps accepting jobs while the broker comes back
        r = c.post("/v1/jobs", headers=auth(key), data={"params": '{"until": "ingest"}'},
                   files=[("files", ("late.ply", ply_bytes(500)))])
        assert r.status_code == 202
        ids.append(r.json()["id"])
        for jid in ids:
            j = wait_job(c, key, jid, timeout=180)
            assert j["status"] == "succeeded", (j, st.logs_tail())


def test_hundred_concurrent_jobs(tmp_path: Path, request: Any) -> None:
    with Stack(tmp_path, "production", workers=2, **_prod(request)) as st:
        key, base = st.key, st.url
        st.wait_workers_ready()
        data = ply_bytes(300, seed=1)
        keys = [f"hundred-{uuid.uuid4().hex}" for _ in range(100)]

        def submit(ik: str) -> str:
            with httpx.Client(base_url=base, timeout=60) as client:
                for attempt in range(5):  # a bounded client that retries with the same key
                    try:
                        r = client.post("/v1/jobs", headers={**auth(key), "Idempotency-Key": ik},
                                        data={"params": '{"until": "ingest"}'},
                                        files=[("files", ("s.ply", data))])
                        assert r.status_code == 202, r.text
                        return str(r.json()["id"])
                    except httpx.TransportError:
                        time.sleep(0.2 * (attempt + 1))
            raise AssertionError("could not submit")

        with cf.ThreadPoolExecutor(max_workers=16) as pool:
            ids = list(pool.map(submit, keys))
        assert len(set(ids)) == 100
        url = str(st.settings.database_url)

        def all_terminal() -> bool:
            with session_scope(url) as s:
                return s.scalar(select(func.count()).select_from(Job).where(
                    Job.status.in_(("succeeded", "failed", "cancelled")))) == 100

        _wait(all_terminal, 400, "100 terminal jobs", st)
        with session_scope(url) as s:
            jobs = list(s.scalars(select(Job)))
            assert len(jobs) == 100 and {j.id for j in jobs} == set(ids)
            assert Counter(j.status for j in jobs) == {"succeeded": 100}
            per_job = Counter(s.scalars(select(Step.job_id).where(Step.status == "done")))
            assert set(per_job.values()) == {3}  # plan, one unit, reduce: nothing twice
            names = s.execute(select(Artifact.job_id, Artifact.name)).all()
            assert len(names) == len(set(names))
            by_worker = Counter(w.split("@")[0] for st_ in s.scalars(select(Step))
                                for w in st_.workers[:1])
        assert len(by_worker) == 2, by_worker  # both workers took a share


def test_one_job_spreads_over_two_workers(tmp_path: Path, request: Any,
                                          propeller_scans: list[Path]) -> None:
    """Two worker processes sharing broker, database and an S3 server: the per-view and
    per-pair units of one job run on both."""
    stages = implemented_stages()
    until = "register" if "register" in stages else stages[-1]  # per-view + per-pair units
    with Stack(tmp_path, "production", workers=2, **_prod(request, s3=True)) as st:
        c, key = st.client, st.key
        ups = [upload(c, key, f.read_bytes(), f.name, chunk=64 << 10) for f in propeller_scans]
        st.wait_workers_ready()
        jid = c.post("/v1/jobs", headers=auth(key), json={
            "inputs": [{"upload_id": u["id"]} for u in ups],
            "params": {"until": until}}).json()["id"]
        j = wait_job(c, key, jid, timeout=300)
        assert j["status"] == "succeeded", (j, st.logs_tail())
        units = [s for s in _steps(st, jid) if s.kind == "unit"]
        assert len([s for s in units if s.stage == "ingest"]) == 5
        nodes = Counter(s.worker.split("@")[0] for s in units if s.worker)
        assert set(nodes) == {"w0", "w1"}, nodes
        by_stage = {stage: {s.worker.split("@")[0] for s in units if s.stage == stage}
                    for stage in {s.stage for s in units}}
        assert any(len(v) == 2 for v in by_stage.values()), by_stage
        keys = [o.key for o in get_storage(st.settings).list(f"jobs/{jid}")]
        assert sum(k.endswith(".npz") and "/work/ingest/" in k for k in keys) == 5
