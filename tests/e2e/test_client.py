"""`hullscan.client` against a real embedded service (``hullscan serve`` in a child
process): resumable uploads that continue where they stopped, idempotent job
creation when the answer is lost, waiting on the event stream, resumable downloads."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator
from pathlib import Path

import httpx
import numpy as np
import pytest

from hullscan.client import (
    ApiError,
    Client,
    JobProgress,
    ResumeStore,
    TransferError,
    WaitTimeout,
    parse_sse,
)

from .embedded import EmbeddedService, fast_until, implemented_stages


@pytest.fixture(scope="module")
def svc(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedService]:
    with EmbeddedService(tmp_path_factory.mktemp("svc")) as s:
        yield s


@pytest.fixture(scope="module")
def scans(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    from hullscan.samples import simulate_sample

    out = tmp_path_factory.mktemp("scans")
    return [p for p in simulate_sample("propeller", out, n_views=5, points_per_view=5_000, seed=1)
            if p.suffix == ".ply"]


def ply_file(path: Path, n: int, seed: int = 0) -> Path:
    """A binary PLY point cloud of ``n`` random points (24 bytes each)."""
    pts = np.random.default_rng(seed).normal(scale=100.0, size=(n, 3))
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty double x\n"
            "property double y\nproperty double z\nend_header\n").encode()
    path.write_bytes(head + pts.astype("<f8").tobytes())
    return path


class Recorder(httpx.HTTPTransport):
    """Records (method, path, Content-Range); can fail chosen requests once."""

    def __init__(self, fail: dict[tuple[str, int], str] | None = None) -> None:
        super().__init__()
        self.seen: list[tuple[str, str, str | None]] = []
        self.fail = dict(fail or {})  # (METHOD, n-th such request) -> "before" | "after"
        self.count: dict[str, int] = {}

    def handle_request(self, request: httpx.Request) -> httpx.Response:
        m = request.method
        self.count[m] = self.count.get(m, 0) + 1
        how = self.fail.pop((m, self.count[m]), None)
        if how == "before":
            raise httpx.ConnectError("injected: connection refused", request=request)
        self.seen.append((m, request.url.path, request.headers.get("content-range")))
        r = super().handle_request(request)
        if how == "after":  # the server did the work; the answer is lost
            r.read()
            r.close()
            raise httpx.ReadError("injected: connection reset", request=request)
        return r


class Stop(Exception):
    pass


def test_sse_parser() -> None:
    lines = ["id: 1-0", "event: job", 'data: {"status": "queued"}', "", ": keep-alive", "",
             "event: progress", 'data: {"progress":', 'data:  0.5}', "", "event: end",
             "data: not json", ""]
    evs = list(parse_sse(lines))
    assert [e.event for e in evs] == ["job", "progress", "end"]
    assert evs[0].data == {"status": "queued"} and evs[0].id == "1-0"
    assert evs[1].data == {"progress": 0.5}
    assert evs[2].data == {"text": "not json"}


def test_upload_resumes_where_it_stopped(svc: EmbeddedService, tmp_path: Path) -> None:
    f = ply_file(tmp_path / "big.ply", 60_000)  # 1.44 MB
    size = f.stat().st_size
    store = ResumeStore(tmp_path / "state.json")
    chunk = 256 << 10

    def stop_after_two(done: int, total: int) -> None:
        if done >= 2 * chunk:
            raise Stop

    with Client(svc.url, svc.key, chunk_bytes=chunk, resume_store=store) as c:
        with pytest.raises(Stop):
            c.upload(f, progress=stop_after_two)
    uid = next(iter(store._read().values()))
    rec = Recorder()
    with Client(svc.url, svc.key, chunk_bytes=chunk, resume_store=store, transport=rec) as c:
        assert c.get_upload(uid).received == 2 * chunk
        up = c.upload(f)
    assert up.id == uid and up.status == "complete" and up.received == size
    assert up.sha256 == hashlib.sha256(f.read_bytes()).hexdigest()
    puts = [cr for m, _, cr in rec.seen if m == "PUT"]
    assert puts[0] == f"bytes {2 * chunk}-{3 * chunk - 1}/{size}"  # continued, not restarted
    assert len(puts) == -(-(size - 2 * chunk) // chunk)
    assert up.scan is not None  # probed on completion


def test_upload_survives_dropped_connections(svc: EmbeddedService, tmp_path: Path) -> None:
    f = ply_file(tmp_path / "flaky.ply", 40_000, seed=2)
    size = f.stat().st_size
    # the 2nd PUT never reaches the server; the 3rd is stored but its answer is lost
    rec = Recorder(fail={("PUT", 2): "before", ("PUT", 3): "after"})
    with Client(svc.url, svc.key, chunk_bytes=200_000, resume_store=ResumeStore(
            tmp_path / "s.json"), transport=rec) as c:
        up = c.upload(f)
    assert up.status == "complete" and up.received == size
    starts = [int(cr.split()[1].split("-")[0]) for m, _, cr in rec.seen if m == "PUT"]
    assert starts == sorted(set(starts)) and starts[-1] + 200_000 >= size  # no byte sent twice
    assert sum(1 for m, _, _ in rec.seen if m == "HEAD") == 2  # asked where to go on, twice


def test_upload_rejects_bad_input(svc: EmbeddedService, tmp_path: Path) -> None:
    with Client(svc.url, svc.key, resume_store=ResumeStore(tmp_path / "s.json")) as c:
        with pytest.raises(TransferError, match="no such file"):
            c.upload(tmp_path / "missing.ply")
        bad = tmp_path / "bad.ply"
        bad.write_bytes(b"not a scan at all\n" * 10)
        with pytest.raises(ApiError) as e:
            c.upload(bad)
        assert e.value.status in (415, 422) and "bad.ply" in e.value.message
    with pytest.raises(ApiError) as e2, Client(svc.url, "hs_000000000000_nope",
                                               resume_store=ResumeStore(tmp_path / "t.json")) as c:
        c.upload(ply_file(tmp_path / "ok.ply", 100))
    assert e2.value.status == 401


@pytest.mark.slow
def test_submit_wait_idempotent(svc: EmbeddedService, scans: list[Path], tmp_path: Path) -> None:
    until = fast_until("register")  # two real stages: stage and progress events of both
    stages = implemented_stages()[:implemented_stages().index(until) + 1]
    params = {"object": {"kind": "propeller"}, "until": until}
    rec = Recorder(fail={("POST", 11): "after"})  # 5 x (create, complete), then the job
    store = ResumeStore(tmp_path / "s.json")
    with Client(svc.url, svc.key, resume_store=store, transport=rec) as c:
        ups = [c.upload(p) for p in scans]
        job = c.create_job(ups, params)
        assert job.status in ("queued", "running", "succeeded")
        jobs_posts = [x for x in rec.seen if x[0] == "POST" and x[1] == "/v1/jobs"]
        assert len(jobs_posts) == 2  # the retry of the lost answer ...
        assert [j.id for j in c.jobs() if j.id == job.id] == [job.id]  # ... is the same job
        again = c.create_job(ups, params)
        assert again.id == job.id
        seen: list[JobProgress] = []
        final = c.wait(job.id, progress=seen.append, timeout=600)
    assert final.status == "succeeded", (final.error_code, final.error_message, svc.tail())
    assert [s.name for s in final.stages if s.status == "succeeded"] == stages
    assert seen[0].event == "job" and seen[-1].event == "end"
    assert seen[-1].status == "succeeded" and seen[-1].progress == pytest.approx(1.0)
    fr = [p.progress for p in seen]
    assert all(b >= a - 1e-9 for a, b in zip(fr, fr[1:], strict=False)), fr
    assert {"stage"} <= {p.event for p in seen}


def _job_json(status: str, progress: float) -> dict:
    return {"id": "j1", "status": status, "run": 1, "current_stage": "ingest",
            "progress": progress, "error": None, "stages": [], "artifacts": [], "params": {},
            "links": {}}


def _sse(*events: tuple[str, dict]) -> bytes:
    import json

    return b"".join(f"event: {e}\ndata: {json.dumps(d)}\n\n".encode() for e, d in events)


def test_wait_reconnects_and_times_out(tmp_path: Path) -> None:
    """The event stream closing (timeout) or dropping makes wait() reconnect; a job
    that never finishes raises WaitTimeout with its last state."""
    calls: list[str] = []
    script = ["timeout", "drop", "end"]

    def handler(request: httpx.Request) -> httpx.Response:
        calls.append(request.url.path)
        if request.url.path.endswith("/events"):
            step = script.pop(0) if script else "timeout"
            if step == "drop":
                raise httpx.ReadError("injected", request=request)
            evs = [("job", _job_json("running", 0.2)), ("progress", {"progress": 0.5,
                   "stage": "ingest", "stage_progress": 0.5, "message": "reading"})]
            evs.append(("end", _job_json("succeeded", 1.0)) if step == "end"
                       else ("timeout", {"status": "running"}))
            return httpx.Response(200, content=_sse(*evs),
                                  headers={"content-type": "text/event-stream"})
        return httpx.Response(200, json=_job_json("running", 0.5))

    seen: list[JobProgress] = []
    store = ResumeStore(tmp_path / "s.json")
    with Client("http://svc", "hs_x_y", transport=httpx.MockTransport(handler),
                resume_store=store) as c:
        j = c.wait("j1", progress=seen.append)
        assert j.status == "succeeded"
        assert sum(p.endswith("/events") for p in calls) == 3
        assert [p.event for p in seen] == ["job", "progress", "timeout"] * 1 + \
            ["job", "progress", "end"]
        assert seen[1].message == "reading" and seen[1].stage_progress == 0.5
        with pytest.raises(WaitTimeout) as e:
            c.wait("j1", timeout=1.0)
        assert e.value.job is not None and e.value.job.status == "running"


def test_download_resumes_and_checks(svc: EmbeddedService, tmp_path: Path) -> None:
    f = ply_file(tmp_path / "d.ply", 1_000, seed=3)
    with Client(svc.url, svc.key, resume_store=ResumeStore(tmp_path / "s.json")) as c:
        job = c.submit([f], {"until": "ingest"})
        c.wait(job.id, timeout=120)
    data = np.random.default_rng(4).bytes(3_000_000)
    svc.add_artifact(job.id, "surface.step", data, "model/step")
    out = tmp_path / "out"
    out.mkdir()
    (out / "surface.step.part").write_bytes(data[:1_000_000])  # an interrupted earlier try
    rec = Recorder()
    got: list[tuple[int, int]] = []
    with Client(svc.url, svc.key, transport=rec, resume_store=ResumeStore(tmp_path / "s.json")) as c:
        p = c.download(job.id, "surface.step", out, progress=lambda d, t: got.append((d, t)))
        assert p == out / "surface.step" and p.read_bytes() == data
        assert not (out / "surface.step.part").exists()
        gets = [x for x in rec.seen if x[1].endswith("/surface.step")]
        assert len(gets) == 1 and got[0][0] > 1_000_000 and got[-1] == (len(data), len(data))
        # up to date: no transfer at all
        n = len(rec.seen)
        c.download(job.id, "surface.step", out)
        assert not any(x[1].endswith("/surface.step") for x in rec.seen[n:])
        # a damaged partial file of the wrong content fails the checksum, and is removed
        (out / "surface.step").unlink()
        (out / "surface.step.part").write_bytes(b"x" * 1000)
        with pytest.raises(TransferError, match="sha256"):
            c.download(job.id, "surface.step", out)
        assert not (out / "surface.step.part").exists()
        assert c.download(job.id, "surface.step", out).read_bytes() == data
        with pytest.raises(ApiError) as e:
            c.download(job.id, "nothing.igs", out)
        assert e.value.code == "artifact_not_found"
