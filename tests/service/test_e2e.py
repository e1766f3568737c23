"""End to end through HTTP, in both profiles: simulated propeller scans uploaded in
chunks, the job run by real worker processes, results checked against recon_core.

The job runs up to the last stage the pipeline implements today
(:func:`implemented_stages`); the STEP and report checks run once the export and
report stages exist.
"""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path
from typing import Any

import httpx
import pytest
from sqlalchemy import select

from services.db import session_scope
from services.models import Step
from services.storage import get_storage
from services.webhooks import verify

from .helpers import auth, upload, wait_job
from .stack import Stack
from .test_events_webhooks import Receiver
from .test_runner import compare_ingest, implemented_stages

pytestmark = [pytest.mark.service, pytest.mark.slow]

# what differs between two runs of the same job (ids, clocks, file hashes of PDFs and
# STEP headers that embed dates); the artifact names are compared on their own
VOLATILE = {"created", "created_at", "job_id", "run_id", "run", "job", "timings", "seconds",
            "message", "description",
            "elapsed_s", "duration_s", "path", "paths", "source", "workspace",
            "library_versions", "versions", "finished", "started", "artifacts"}


def _numbers(obj: Any, path: str = "") -> dict[str, Any]:
    """Flatten a report to {path: leaf}, leaving out what differs between runs."""
    out: dict[str, Any] = {}
    if isinstance(obj, dict):
        for k, v in obj.items():
            if k not in VOLATILE:
                out.update(_numbers(v, f"{path}.{k}"))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            out.update(_numbers(v, f"{path}[{i}]"))
    else:
        out[path] = obj
    return out


# Stages whose results recon_core reproduces exactly run to run (seeded); from meshing on
# Open3D's multithreaded Poisson makes two direct runs differ slightly. Measured on these
# scans between direct runs: mesh vertices +-0.04 %, deviation mean +-0.003 mm, histogram
# bins +-3 points, projections that did not converge +-6 %; the mesh repair diagnostics
# (counts of the few defects Poisson leaves) by half or more, so they are only checked to
# be counts.
EXACT_SECTIONS = {"inputs", "parameters", "registration", "filtering", "object_kind", "object"}
NOISY_COUNTS = (".mesh.repair.", ".mesh.n_components_removed")
DIAGNOSTIC_COUNTS = ("unconverged_count", "outside_count", "n_removed")


def compare_reports(rep: dict[str, Any], ref: dict[str, Any]) -> None:
    """The service's report against a direct run: same structure; exact where the core is
    deterministic, within its run-to-run variation elsewhere."""
    a, b = _numbers(rep), _numbers(ref)
    assert a.keys() == b.keys(), set(a) ^ set(b)
    for k in a:
        x, y = a[k], b[k]
        exact = k.split(".")[1].split("[")[0] in EXACT_SECTIONS
        if k.startswith(NOISY_COUNTS):
            assert isinstance(x, int) and isinstance(y, int) and x >= 0 and y >= 0, (k, x, y)
        elif isinstance(x, bool) or isinstance(y, bool) or not isinstance(x, int | float) \
                or not isinstance(y, int | float):
            assert x == y, k
        elif exact:
            assert x == pytest.approx(y, rel=1e-9, abs=1e-12, nan_ok=True), k
        elif isinstance(x, int) and isinstance(y, int):
            share = 0.15 if any(d in k for d in DIAGNOSTIC_COUNTS) else 0.02
            assert abs(x - y) <= max(3, share * max(abs(x), abs(y))), (k, x, y)
        else:
            assert x == pytest.approx(y, rel=0.02, abs=0.05, nan_ok=True), (k, x, y)


def check_step_opens(data: bytes, tmp: Path) -> int:
    """Read a STEP file with OpenCASCADE; returns the number of faces."""
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer

    p = tmp / "downloaded.step"
    p.write_bytes(data)
    reader = STEPControl_Reader()
    assert reader.ReadFile(str(p)) == IFSelect_RetDone
    assert reader.TransferRoots() > 0
    shape = reader.OneShape()
    n, ex = 0, TopExp_Explorer(shape, TopAbs_FACE)
    while ex.More():
        n += 1
        ex.Next()
    return n


def _events(client: httpx.Client, key: str, jid: str, out: list[str]) -> None:
    with client.stream("GET", f"/v1/jobs/{jid}/events", headers=auth(key),
                       timeout=600) as r:
        for line in r.iter_lines():
            if line.startswith("event: "):
                out.append(line[7:])
                if line == "event: end":
                    return


@pytest.mark.parametrize("profile", ["embedded", "production"])
def test_end_to_end(profile: str, tmp_path: Path, request: Any,
                    propeller_scans: list[Path], direct_reference: Any) -> None:
    kw: dict[str, Any] = {}
    if profile == "production":
        kw = dict(pg=request.getfixturevalue("fresh_pg"), redis=request.getfixturevalue(
            "redis_url"), s3=request.getfixturevalue("s3_endpoint"),
            s3_chunk_min_bytes=64 << 10)
    stages = implemented_stages()
    params = {"until": stages[-1], "object": {"kind": "propeller"}}
    with Stack(tmp_path, profile, concurrency=2 if profile == "embedded" else 1,
               **kw) as st:
        c, key = st.client, st.key
        ups = [upload(c, key, f.read_bytes(), f.name, chunk=100 << 10) for f in propeller_scans]
        assert all(u["status"] == "complete" for u in ups)
        rx = Receiver()
        r = c.post("/v1/jobs", headers={**auth(key), "Idempotency-Key": "e2e-1"}, json={
            "inputs": [{"upload_id": u["id"]} for u in ups], "params": params,
            "callback_url": rx.url})
        assert r.status_code == 202, r.text
        jid = r.json()["id"]
        events: list[str] = []
        reader = threading.Thread(target=_events, args=(c, key, jid, events), daemon=True)
        reader.start()
        try:
            j = wait_job(c, key, jid, timeout=900)
        except AssertionError:
            raise AssertionError(st.logs_tail()) from None
        assert j["status"] == "succeeded", (j, st.logs_tail())
        reader.join(30)
        assert events[0] == "job" and events[-1] == "end" and "stage" in events, events
        assert [s["name"] for s in j["stages"] if s["status"] == "succeeded"] == stages
        names = {a["name"] for a in j["artifacts"]}
        for a in j["artifacts"]:  # every artifact downloads, byte for byte what was listed
            r = c.get(a["url"], headers=auth(key))
            assert r.status_code == 200 and len(r.content) == a["size"], a
            assert r.headers["etag"] == f'"{a["sha256"]}"'
        direct = direct_reference(params)
        if "export" in stages:
            r = c.get(f"/v1/jobs/{jid}/artifacts/surface.step", headers=auth(key))
            assert r.status_code == 200 and r.headers["content-type"] == "model/step"
            assert check_step_opens(r.content, tmp_path) > 0
            assert {"surface.igs", "surface.3dm"} <= names
        if "report" in stages:
            rep = c.get(f"/v1/jobs/{jid}/report", headers=auth(key)).json()
            from .test_report_schema import validate_report

            validate_report(rep)
            ref = json.loads((direct / "report.json").read_text())
            assert sorted(x["name"] for x in rep["artifacts"]) == \
                sorted(x["name"] for x in ref["artifacts"])
            assert rep["job_id"] == jid and rep["run"] == 1
            compare_reports(rep, ref)
        # the workspace equals recon_core's own run on the same files
        root = tmp_path / "service-ws"
        storage = get_storage(st.settings)
        for o in storage.list(f"jobs/{jid}"):
            dst = root / o.key.split("/", 2)[2]
            dst.parent.mkdir(parents=True, exist_ok=True)
            storage.get_file(o.key, dst)
        compare_ingest(root, direct)
        # the same request again is the same job
        r = c.post("/v1/jobs", headers={**auth(key), "Idempotency-Key": "e2e-1"}, json={
            "inputs": [{"upload_id": u["id"]} for u in ups], "params": params,
            "callback_url": rx.url})
        assert r.status_code == 202 and r.json()["id"] == jid
        # the signed webhook arrived, once
        t0 = time.monotonic()
        while not rx.requests and time.monotonic() - t0 < 30:
            time.sleep(0.2)
        rx.close()
        assert len(rx.requests) == 1, rx.requests
        headers, body = rx.requests[0]
        secret = c.get("/v1/tenant", headers=auth(key)).json()["webhook_secret"]
        assert verify(secret, int(headers["x-hullscan-timestamp"]), body,
                      headers["x-hullscan-signature"])
        assert json.loads(body)["event"] == "job.succeeded"
        hooks = c.get(f"/v1/jobs/{jid}/webhooks", headers=auth(key)).json()["items"]
        assert [h["status"] for h in hooks] == ["delivered"]


def test_cancel_mid_stage_then_restart(tmp_path: Path, big_xyz: bytes) -> None:
    """Cancel while a unit runs: the worker stops without committing it; a restart
    with new parameters runs the job again (run 2) from its inputs, no re-upload."""
    with Stack(tmp_path, "embedded", concurrency=1) as st:
        c, key = st.client, st.key
        up = upload(c, key, big_xyz, "big.xyz", chunk=16 << 20)
        jid = c.post("/v1/jobs", headers=auth(key), json={
            "inputs": [{"upload_id": up["id"]}], "params": {"until": "ingest"}}).json()["id"]
        url = str(st.settings.database_url)

        def running_unit() -> bool:
            with session_scope(url) as s:
                return bool(s.scalar(select(Step.id).where(
                    Step.job_id == jid, Step.kind == "unit", Step.status == "running")))

        t0 = time.monotonic()
        while not running_unit():
            assert time.monotonic() - t0 < 120, st.logs_tail()
            time.sleep(0.05)
        r = c.post(f"/v1/jobs/{jid}/cancel", headers=auth(key))
        assert r.status_code == 202 and r.json()["status"] == "cancelled"
        t0 = time.monotonic()
        while running_unit():  # the worker notices (heartbeat) and gives the step up
            assert time.monotonic() - t0 < 60, st.logs_tail()
            time.sleep(0.1)
        with session_scope(url) as s:
            unit = s.scalar(select(Step).where(Step.job_id == jid, Step.kind == "unit"))
            assert unit is not None and unit.status in ("cancelled", "superseded"), unit.status
        root = Path(str(st.settings.storage_root)) / "jobs" / jid
        assert not (root / "work/ingest/DONE.json").exists()
        r = c.post(f"/v1/jobs/{jid}/restart", headers=auth(key), json={
            "params": {"until": "ingest", "ingest": {"max_points_per_view": 3_000_000}}})
        assert r.status_code == 202, r.text
        j = wait_job(c, key, jid, timeout=300)
        assert (j["status"], j["run"]) == ("succeeded", 2), (j, st.logs_tail())
        assert j["params"]["ingest"]["max_points_per_view"] == 3_000_000
        assert json.loads((root / "work/ingest/views.json").read_text())[0]["n_points"] == \
            2_000_000


def test_soft_time_limit_fails_the_job(tmp_path: Path, big_xyz: bytes) -> None:
    """A unit over the soft time limit fails its job with code time_limit (not retried)."""
    with Stack(tmp_path, "embedded", concurrency=1, task_soft_time_limit_s=0.3,
               task_time_limit_s=20.0) as st:
        c, key = st.client, st.key
        up = upload(c, key, big_xyz, "big.xyz", chunk=16 << 20)
        jid = c.post("/v1/jobs", headers=auth(key), json={
            "inputs": [{"upload_id": up["id"]}], "params": {"until": "ingest"}}).json()["id"]
        j = wait_job(c, key, jid, timeout=180)
        assert j["status"] == "failed", (j, st.logs_tail())
        assert j["error"]["code"] == "time_limit" and "ingest" in j["error"]["message"]
