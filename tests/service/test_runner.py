"""The worker's step runner in this process (no Celery): the real core's stages run
step by step, as workers would run them, over local storage and over S3."""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from sqlalchemy import select

from services.db import session_scope
from services.models import Job, StageRun, Step
from services.settings import Settings
from services.storage import get_storage

from .conftest import make_settings
from .helpers import auth, upload


def implemented_stages() -> list[str]:
    """The pipeline's stages that exist today, in order (stop at the first missing)."""
    from recon_core.pipeline import STAGES, stage_phases

    out = []
    for s in STAGES:
        try:
            stage_phases(s)
        except KeyError:
            break
        out.append(s)
    return out


def drain(settings: Settings, worker: str = "inproc", limit: int = 500) -> list[tuple[str, str]]:
    """Run queued steps (oldest first) until none is left; returns (stage, kind) run."""
    from worker.runner import run_step

    done = []
    for _ in range(limit):
        with session_scope(str(settings.database_url)) as s:
            row = s.execute(select(Step.id, Step.kind, Step.stage).join(
                Job, Job.id == Step.job_id).where(Step.status == "queued",
                                                  Job.run == Step.run).order_by(Step.id)).first()
        if row is None:
            return done
        sid, kind, stage = row
        run_step(settings, sid, worker, "unit" if kind == "unit" else "stage")
        done.append((stage, kind))
    raise AssertionError("steps never ran out")


def direct_run(files: list[Path], params: dict[str, Any], out: Path) -> Path:
    """The same job through recon_core directly (what `hullscan run` does)."""
    from recon_core.params import PipelineParams
    from recon_core.pipeline import STAGES, Workspace, run_stage

    p = PipelineParams.model_validate(params)
    ws = Workspace(out)
    for f in files:
        ws.add_input(f.name, f, copy=True)
    # as `hullscan run` and the workers do: library warnings are not errors here (the
    # suite's filterwarnings=error would turn e.g. a matplotlib legend notice into one)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for stage in STAGES[:STAGES.index(p.until) + 1]:
            run_stage(ws, stage, p)
    return out


def compare_ingest(service_root: Path, direct_root: Path) -> None:
    """The views read, and (if the job registered them) the poses, are recon_core's own:
    both stages are deterministic, so equal to the last bit."""
    a = json.loads((service_root / "work/ingest/views.json").read_text())
    b = json.loads((direct_root / "work/ingest/views.json").read_text())
    assert a == b and len(a) == 5
    for e in a:
        x = np.load(service_root / e["file"])
        y = np.load(direct_root / e["file"])
        np.testing.assert_array_equal(x["points"], y["points"])
    reg = "work/register/registration.json"
    if (service_root / reg).exists() and (direct_root / reg).exists():
        ra = json.loads((service_root / reg).read_text())
        rb = json.loads((direct_root / reg).read_text())
        np.testing.assert_allclose([v["T_world_view"] for v in ra["views"]],
                                   [v["T_world_view"] for v in rb["views"]], rtol=0, atol=1e-9)
        assert [p["used"] for p in ra["pairs"]] == [p["used"] for p in rb["pairs"]]


RUNNER_UNTIL = "register"
"""The in-process runner tests stop after ``register``: a unit-less phase, a per-view
phase and a per-pair phase; the later stages run in the end-to-end tests."""


def runner_until() -> str:
    stages = implemented_stages()
    return RUNNER_UNTIL if RUNNER_UNTIL in stages else stages[-1]


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["local", "s3"])
def test_runner_matches_a_direct_run(backend: str, tmp_path: Path, request: Any,
                                     propeller_scans: list[Path],
                                     direct_reference: Any) -> None:
    from fastapi.testclient import TestClient

    from api.main import create_app
    from services.keys import create_key

    if backend == "s3":
        st = make_settings(tmp_path, storage="s3", s3_endpoint_url=request.getfixturevalue(
            "s3_endpoint"), s3_bucket=f"runner-{tmp_path.name[-8:].lower()}",
            s3_access_key_id="t", s3_secret_access_key="t")
    else:
        st = make_settings(tmp_path)
    until = runner_until()
    params = {"until": until}
    with TestClient(create_app(st)) as c:
        key = create_key("acme", settings=st)
        ups = [upload(c, key, f.read_bytes(), f.name, chunk=150_000) for f in propeller_scans]
        jid = c.post("/v1/jobs", headers=auth(key), json={
            "inputs": [{"upload_id": u["id"]} for u in ups], "params": params}).json()["id"]
        ran = drain(st)
        j = c.get(f"/v1/jobs/{jid}", headers=auth(key)).json()
    assert j["status"] == "succeeded", j
    assert ("ingest", "unit") in ran and ran.count(("ingest", "unit")) == 5
    assert j["progress"] == 1.0
    stages = {s["name"]: s for s in j["stages"]}
    done = implemented_stages()[:implemented_stages().index(until) + 1]
    assert all(stages[s]["status"] == "succeeded" and stages[s]["seconds"] is not None
               for s in done)
    with session_scope(str(st.database_url)) as s:
        assert {st_.name for st_ in s.scalars(select(StageRun).where(
            StageRun.status == "succeeded"))} == set(done)
    # the workspace the service built equals the one recon_core builds directly
    direct = direct_reference(params)
    if backend == "local":
        root = Path(str(st.storage_root)) / "jobs" / jid
    else:
        root = tmp_path / "downloaded"
        storage = get_storage(st)
        for o in storage.list(f"jobs/{jid}"):
            dst = root / o.key.split("/", 2)[2]
            dst.parent.mkdir(parents=True, exist_ok=True)
            storage.get_file(o.key, dst)
    compare_ingest(root, direct)
    for stage in done:
        assert (root / f"work/{stage}/DONE.json").exists()


def _one_job(client: Any, key: str) -> tuple[str, int]:
    jid = client.post("/v1/jobs", headers=auth(key), data={"params": '{"until": "ingest"}'},
                      files=[("files", ("a.ply", b"ply\nformat ascii 1.0\nelement vertex 1\n"
                                        b"property float x\nproperty float y\n"
                                        b"property float z\nend_header\n1 2 3\n"))]).json()["id"]
    with session_scope(str(client.app.state.settings.database_url)) as s:
        sid = s.scalar(select(Step.id).where(Step.job_id == jid))
    return jid, int(sid)  # type: ignore[arg-type]


@pytest.mark.parametrize("exc, outcome", [
    ("transient", "retry"), ("recon", "failed:registration_failed"),
    ("bug", "failed:internal_error")])
def test_errors_are_sorted_at_the_edge(client: Any, key: str, settings: Settings,
                                       monkeypatch: pytest.MonkeyPatch, exc: str,
                                       outcome: str) -> None:
    import sqlalchemy.exc

    from recon_core.errors import RegistrationError
    from worker import runner

    errors = {"transient": sqlalchemy.exc.OperationalError("SELECT 1", {}, ConnectionError()),
              "recon": RegistrationError("views 0 and 1 do not overlap"),
              "bug": ZeroDivisionError("division by zero")}

    def boom(*a: Any, **k: Any) -> None:
        raise errors[exc]

    monkeypatch.setattr(runner.JobWorkspace, "__enter__", boom)
    jid, sid = _one_job(client, key)
    if outcome == "retry":
        with pytest.raises(sqlalchemy.exc.OperationalError):
            runner.run_step(settings, sid, "w", "stage")
        with session_scope(str(settings.database_url)) as s:
            step = s.get(Step, sid)
            assert step is not None and (step.status, step.attempts) == ("queued", 0)
        assert client.get(f"/v1/jobs/{jid}", headers=auth(key)).json()["status"] == "running"
        monkeypatch.undo()
        assert runner.run_step(settings, sid, "w", "stage") == "planned:1"  # the retry works
        return
    assert runner.run_step(settings, sid, "w", "stage") == outcome
    j = client.get(f"/v1/jobs/{jid}", headers=auth(key)).json()
    assert j["status"] == "failed" and j["error"]["code"] == outcome.split(":")[1]
    assert ("do not overlap" if exc == "recon" else "ZeroDivisionError") in j["error"]["message"]
    assert {s["name"]: s["status"] for s in j["stages"]}["ingest"] == "failed"


def test_transient_classification() -> None:
    import botocore.exceptions as bexc
    import redis.exceptions as rexc

    from recon_core.errors import MeshingError
    from services.errors import is_transient

    assert is_transient(bexc.EndpointConnectionError(endpoint_url="http://x"))
    assert is_transient(rexc.ConnectionError())
    assert is_transient(bexc.ClientError({"Error": {"Code": "SlowDown"},
                                          "ResponseMetadata": {"HTTPStatusCode": 503}}, "Put"))
    assert not is_transient(bexc.ClientError({"Error": {"Code": "AccessDenied"},
                                              "ResponseMetadata": {"HTTPStatusCode": 403}}, "Put"))
    assert not is_transient(MeshingError("too few points"))
    assert not is_transient(ValueError("x"))


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["local", "s3"])
def test_restart_resets_the_stage_in_storage(backend: str, tmp_path: Path, request: Any,
                                             propeller_scans: list[Path]) -> None:
    """A restart from a stage forgets its state everywhere (the S3 cache propagates the
    deletions) and the stage runs again with the new parameters."""
    from fastapi.testclient import TestClient

    from api.main import create_app
    from services.keys import create_key

    if backend == "s3":
        st = make_settings(tmp_path, storage="s3", s3_endpoint_url=request.getfixturevalue(
            "s3_endpoint"), s3_bucket=f"restart-{tmp_path.name[-8:].lower()}",
            s3_access_key_id="t", s3_secret_access_key="t")
    else:
        st = make_settings(tmp_path)
    storage = get_storage(st)
    with TestClient(create_app(st)) as c:
        key = create_key("acme", settings=st)
        files = [("files", (f.name, f.read_bytes())) for f in propeller_scans[:2]]
        jid = c.post("/v1/jobs", headers=auth(key), files=files,
                     data={"params": '{"until": "ingest"}'}).json()["id"]
        drain(st)
        before = {o.key: o.etag for o in storage.list(f"jobs/{jid}")}
        assert f"jobs/{jid}/work/ingest/DONE.json" in before
        storage.put_bytes(f"jobs/{jid}/work/ingest/stale.json", b"{}")  # not the stage's
        r = c.post(f"/v1/jobs/{jid}/restart", headers=auth(key), json={
            "from_stage": "ingest", "params": {"until": "ingest",
                                               "ingest": {"max_points_per_view": 20_000}}})
        assert r.status_code == 202, r.text
        ran = drain(st)
        j = c.get(f"/v1/jobs/{jid}", headers=auth(key)).json()
    assert (j["status"], j["run"]) == ("succeeded", 2)
    assert ran.count(("ingest", "unit")) == 2
    after = {o.key: o.etag for o in storage.list(f"jobs/{jid}")}
    assert f"jobs/{jid}/work/ingest/stale.json" not in after  # the reset removed it
    assert set(after) == set(before)
    changed = [k for k in after if "/work/ingest/" in k and after[k] != before[k]]
    assert changed  # rewritten by run 2
    assert not [k for k in after if k.rsplit("/", 1)[1].startswith(".")]
