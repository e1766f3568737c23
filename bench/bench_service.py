"""Service benchmarks over loopback: upload throughput and memory, API latency, queue
throughput.

    .venv/bin/python bench/bench_service.py [--profile production|embedded]
        [--upload-gib 2] [--chunk-mib 64] [--clients 50] [--repeats 3] [--jobs 60]

1. **Upload**: one binary PLY of ``--upload-gib`` GiB sent in ``--chunk-mib`` chunks
   (``PUT /v1/uploads/{id}`` with Content-Range) to a uvicorn API process, then
   ``complete`` (size, sha256, header probe). Throughput in MB/s; the API process's
   resident memory is sampled every 20 ms: peak after the first 10 % of the bytes
   against the peak at the end (flat = no growth with the file). Baseline, same
   process, same disk: writing and hashing the same chunks to a file (the floor of
   what the API must do per byte).
2. **Latency** at ``--clients`` concurrent clients (asyncio + httpx): ``POST /v1/jobs``
   (multipart, a 300-point PLY, ``until=ingest``) and ``GET /v1/jobs/{id}``; p50/p99
   per repeat, medians over ``--repeats``. Baseline: ``GET /healthz`` at the same
   concurrency (the cost of HTTP + uvicorn alone).
   The load is sent by a minimal asyncio HTTP/1.1 client (:class:`RawConn`), since
   httpx's own per-request cost would dominate.
3. **Queue throughput**: ``--jobs`` small jobs (``until=ingest``, one 300-point PLY)
   through the broker by two worker processes: jobs per minute from the first
   submission to the last terminal state. Baseline: the same jobs' steps run in this
   process by :func:`worker.runner.run_step` (no broker, no Celery).

``production`` uses the machine's PostgreSQL (a fresh database, dropped after) and
Redis with local storage; ``embedded`` SQLite and the SQLite broker. Writes
``bench/results/service.json``.
"""

from __future__ import annotations

import argparse
import asyncio
import hashlib
import json
import os
import platform
import re
import shutil
import statistics
import sys
import tempfile
import threading
import time
import uuid
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import httpx  # noqa: E402
import numpy as np  # noqa: E402
import psutil  # noqa: E402

from services.db import migrate, session_scope  # noqa: E402
from services.keys import create_key  # noqa: E402
from services.settings import Settings  # noqa: E402
from tests.service.helpers import (  # noqa: E402
    Proc,
    auth,
    child_env,
    free_port,
    ply_bytes,
    start_worker,
    wait_http,
)

MB = 1e6
PG_ADMIN = os.environ.get("HULLSCAN_TEST_PG", "postgresql+psycopg2://postgres@127.0.0.1:5432/test")


# --------------------------------------------------------------------------- set-up


def make_settings(tmp: Path, profile: str, pg: str | None) -> Settings:
    tag = uuid.uuid4().hex[:8]
    kw: dict[str, Any] = dict(data_dir=tmp, queue=f"bench-{tag}", redis_prefix=f"bench-{tag}",
                              reconcile_interval_s=2.0, chunk_max_bytes=256 << 20)
    if profile == "production":
        kw.update(profile="production", database_url=pg, broker_url="redis://127.0.0.1:6379/1",
                  secret_key=f"bench-{tag}", storage="local", storage_root=tmp / "storage")
    return Settings(_env_file=None, **kw)  # type: ignore[call-arg]


def create_pg() -> str:
    import sqlalchemy as sa

    name = f"hullscan_bench_{uuid.uuid4().hex[:8]}"
    eng = sa.create_engine(PG_ADMIN, isolation_level="AUTOCOMMIT")
    with eng.connect() as c:
        c.execute(sa.text(f'CREATE DATABASE "{name}"'))
    eng.dispose()
    return PG_ADMIN.rsplit("/", 1)[0] + "/" + name


def drop_pg(url: str) -> None:
    import sqlalchemy as sa

    from services.db import _engines

    if url in _engines:
        _engines.pop(url).dispose()
    name = url.rsplit("/", 1)[1]
    eng = sa.create_engine(PG_ADMIN, isolation_level="AUTOCOMMIT")
    with eng.connect() as c:
        c.execute(sa.text("SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
                          "WHERE datname = :n AND pid <> pg_backend_pid()"), {"n": name})
        c.execute(sa.text(f'DROP DATABASE IF EXISTS "{name}"'))
    eng.dispose()


def start_api(st: Settings, logs: Path) -> tuple[Proc, str]:
    port = free_port()
    args = [sys.executable, "-m", "uvicorn", "api.main:app", "--host", "127.0.0.1", "--port",
            str(port), "--log-level", "warning", "--no-access-log"]
    p = Proc(args, child_env(st), logs / "api.log")
    base = f"http://127.0.0.1:{port}"
    wait_http(f"{base}/healthz", p)
    return p, base


# --------------------------------------------------------------------------- 1. upload


class RssSampler(threading.Thread):
    def __init__(self, pid: int) -> None:
        super().__init__(daemon=True)
        self.proc = psutil.Process(pid)
        self.peak = 0
        self.samples: list[tuple[float, int]] = []
        self.stop_evt = threading.Event()

    def run(self) -> None:
        while not self.stop_evt.is_set():
            rss = self.proc.memory_info().rss
            self.peak = max(self.peak, rss)
            self.samples.append((time.perf_counter(), rss))
            time.sleep(0.02)


def ply_payload(total: int, chunk: int, seed: int = 0) -> tuple[bytes, bytes, int, str]:
    """(header, repeated float block, size, sha256) of a binary PLY of ~``total`` bytes."""
    rng = np.random.default_rng(seed)
    block = rng.uniform(-1000, 1000, size=chunk // 4).astype("<f4").tobytes()
    n = None
    for _ in range(3):  # the header length depends on the digits of n
        head_len = len(_ply_head(n or 0))
        n = (total - head_len) // 12
    head = _ply_head(n)  # type: ignore[arg-type]
    size = len(head) + n * 12  # type: ignore[operator]
    h = hashlib.sha256()
    for piece in iter_payload(head, block, size, chunk):
        h.update(piece)
    return head, block, size, h.hexdigest()


def _ply_head(n: int) -> bytes:
    return (f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n").encode()


def iter_payload(head: bytes, block: bytes, size: int, chunk: int) -> Any:
    """The file as chunks of ``chunk`` bytes: header, then the float block repeated."""
    sent = 0
    first = head + block[: chunk - len(head)]
    while sent < size:
        piece = first if sent == 0 else block
        piece = piece[: min(chunk, size - sent)]
        yield piece
        sent += len(piece)


def bench_upload(st: Settings, api: Proc, base: str, key: str, gib: float,
                 chunk_mib: int) -> dict[str, Any]:
    chunk = chunk_mib << 20
    head, block, size, digest = ply_payload(int(gib * (1 << 30)), chunk)
    # baseline: write + hash the same chunks into a file on the same disk
    target = Path(str(st.data_dir)) / "baseline.bin"
    t0 = time.perf_counter()
    h = hashlib.sha256()
    fd = os.open(target, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
    off = 0
    for piece in iter_payload(head, block, size, chunk):
        os.pwrite(fd, piece, off)
        h.update(piece)
        off += len(piece)
    os.close(fd)
    base_s = time.perf_counter() - t0
    target.unlink()
    assert h.hexdigest() == digest
    # the upload
    sampler = RssSampler(api.pid)
    idle = sampler.proc.memory_info().rss
    sampler.start()
    marks: list[tuple[int, int]] = []
    with httpx.Client(base_url=base, timeout=600) as c:
        r = c.post("/v1/uploads", headers=auth(key), json={
            "filename": "big.ply", "size": size, "sha256": digest})
        r.raise_for_status()
        uid = r.json()["id"]
        t0 = time.perf_counter()
        off = 0
        for piece in iter_payload(head, block, size, chunk):
            r = c.put(f"/v1/uploads/{uid}", content=piece, headers={
                **auth(key), "Content-Range": f"bytes {off}-{off + len(piece) - 1}/{size}",
                "Content-Type": "application/octet-stream"})
            r.raise_for_status()
            off += len(piece)
            marks.append((off, sampler.peak))
        up_s = time.perf_counter() - t0
        t1 = time.perf_counter()
        r = c.post(f"/v1/uploads/{uid}/complete", headers=auth(key))
        complete_s = time.perf_counter() - t1
        assert r.status_code == 200, r.text
    sampler.stop_evt.set()
    sampler.join()
    early = next(p for o, p in marks if o >= size * 0.1)
    shutil.rmtree(Path(str(st.storage_root)) / "uploads" / uid, ignore_errors=True)
    return {
        "bytes": size, "chunk_bytes": chunk, "upload_s": up_s,
        "upload_MBps": size / up_s / MB, "baseline_write_hash_MBps": size / base_s / MB,
        "ratio_upload_vs_baseline": (size / up_s) / (size / base_s),
        "complete_s": complete_s, "api_rss_idle_MB": idle / MB,
        "api_rss_peak_first10pct_MB": early / MB, "api_rss_peak_MB": sampler.peak / MB,
        "api_rss_growth_after_10pct_MB": (sampler.peak - early) / MB,
    }


# --------------------------------------------------------------------------- 2. latency


def _pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


class RawConn:
    """A minimal keep-alive HTTP/1.1 client connection (asyncio streams).

    httpx's async pool costs milliseconds per request on this machine and falls to
    ~120 req/s at 50 connections (measured against /healthz, whose server time is
    0.3 ms), which would be measured instead of the API; this client costs
    microseconds.
    """

    def __init__(self, host: str, port: int) -> None:
        self.host, self.port = host, port

    async def open(self) -> None:
        self.reader, self.writer = await asyncio.open_connection(self.host, self.port)

    async def request(self, raw: bytes) -> tuple[int, bytes]:
        self.writer.write(raw)
        await self.writer.drain()
        head = await self.reader.readuntil(b"\r\n\r\n")
        status = int(head.split(b" ", 2)[1])
        m = re.search(rb"(?i)\r\ncontent-length: *(\d+)", head)
        body = await self.reader.readexactly(int(m.group(1))) if m else b""
        return status, body

    def close(self) -> None:
        self.writer.close()


def _get(host: str, path: str, key: str | None) -> bytes:
    a = f"Authorization: Bearer {key}\r\n" if key else ""
    return f"GET {path} HTTP/1.1\r\nHost: {host}\r\n{a}\r\n".encode()


def _post_job(host: str, key: str, scan: bytes) -> bytes:
    b = "hullscanbench"
    body = (f'--{b}\r\nContent-Disposition: form-data; name="params"\r\n\r\n'
            f'{{"until": "ingest"}}\r\n--{b}\r\nContent-Disposition: form-data; name="files"; '
            f'filename="s.ply"\r\nContent-Type: application/octet-stream\r\n\r\n').encode() \
        + scan + f"\r\n--{b}--\r\n".encode()
    return (f"POST /v1/jobs HTTP/1.1\r\nHost: {host}\r\nAuthorization: Bearer {key}\r\n"
            f"Content-Type: multipart/form-data; boundary={b}\r\n"
            f"Content-Length: {len(body)}\r\n\r\n").encode() + body


async def _load(base: str, clients: int, per_client: int,
                make: Any) -> tuple[list[float], float]:
    """``clients`` connections, each sending ``per_client`` requests one after another;
    returns the latencies and the wall time of the whole load."""
    u = httpx.URL(base)
    conns = [RawConn(u.host, int(u.port or 80)) for _ in range(clients)]
    await asyncio.gather(*(c.open() for c in conns))
    lat: list[float] = []

    async def one(c: RawConn, k: int) -> None:
        for i in range(per_client):
            raw = make(k, i)
            t = time.perf_counter()
            status, body = await c.request(raw)
            lat.append(time.perf_counter() - t)
            assert status < 400, body[:300]

    t0 = time.perf_counter()
    try:
        await asyncio.gather(*(one(c, k) for k, c in enumerate(conns)))
    finally:
        for c in conns:
            c.close()
    return lat, time.perf_counter() - t0


def bench_latency(base: str, key: str, clients: int, repeats: int) -> dict[str, Any]:
    host = httpx.URL(base).netloc.decode()
    post = _post_job(host, key, ply_bytes(300, seed=3))
    ids: list[str] = []
    with httpx.Client(base_url=base, timeout=60) as c:  # jobs to read back
        for _ in range(20):
            r = c.post("/v1/jobs", headers=auth(key), data={"params": '{"until": "ingest"}'},
                       files=[("files", ("s.ply", ply_bytes(300, seed=3)))])
            ids.append(r.json()["id"])
    gets = [_get(host, f"/v1/jobs/{i}", key) for i in ids]
    health = _get(host, "/healthz", None)
    rows: dict[str, list[tuple[float, float, float]]] = {"healthz": [], "post_job": [],
                                                          "get_job": []}
    for _ in range(repeats):
        for name, fn, n in (("healthz", lambda k, i: health, 40),
                            ("post_job", lambda k, i: post, 4),
                            ("get_job", lambda k, i: gets[(k + i) % len(gets)], 20)):
            lat, wall = asyncio.run(_load(base, clients, n, fn))
            rows[name].append((_pct(lat, 0.5), _pct(lat, 0.99), len(lat) / wall))
    out: dict[str, Any] = {"clients": clients, "repeats": repeats}
    for name, vals in rows.items():
        out[name] = {"p50_ms": 1000 * statistics.median(v[0] for v in vals),
                     "p99_ms": 1000 * statistics.median(v[1] for v in vals),
                     "req_per_s": statistics.median(v[2] for v in vals)}
    for name in ("post_job", "get_job"):
        out[name]["p50_vs_healthz"] = out[name]["p50_ms"] / out["healthz"]["p50_ms"]
    return out


# --------------------------------------------------------------------------- 3. queue


def _submit(base: str, key: str, n: int) -> list[str]:
    small = ply_bytes(300, seed=4)
    with httpx.Client(base_url=base, timeout=60) as c:
        return [c.post("/v1/jobs", headers=auth(key), data={"params": '{"until": "ingest"}'},
                       files=[("files", ("s.ply", small))]).json()["id"] for _ in range(n)]


def _terminal(st: Settings, ids: list[str]) -> int:
    from sqlalchemy import func, select

    from services.models import Job

    with session_scope(str(st.database_url)) as s:
        return int(s.scalar(select(func.count()).select_from(Job).where(
            Job.id.in_(ids), Job.status.in_(("succeeded", "failed", "cancelled")))) or 0)


def bench_queue(st: Settings, base: str, key: str, n: int, logs: Path) -> dict[str, Any]:
    from sqlalchemy import select

    from services.models import Job, Step
    from worker.runner import run_step

    # baseline: no broker, the steps run here one after the other
    ids = _submit(base, key, n)
    t0 = time.perf_counter()
    while _terminal(st, ids) < n:
        with session_scope(str(st.database_url)) as s:
            rows = s.execute(select(Step.id, Step.kind).join(Job, Job.id == Step.job_id).where(
                Job.id.in_(ids), Step.status == "queued").order_by(Step.id)).all()
        for sid, kind in rows:
            run_step(st, sid, "inproc", "unit" if kind == "unit" else "stage")
    inproc_s = time.perf_counter() - t0
    workers = [start_worker(st, logs / f"w{k}.log", name=f"bench{k}") for k in range(2)]
    try:
        t_ready = time.monotonic()
        while not all("ready." in w.tail(200) for w in workers):
            if time.monotonic() - t_ready > 120:
                raise RuntimeError("workers did not start")
            time.sleep(0.2)
        t0 = time.perf_counter()
        ids = _submit(base, key, n)
        while _terminal(st, ids) < n:
            time.sleep(0.05)
        queue_s = time.perf_counter() - t0
    finally:
        for w in workers:
            w.stop()
    return {"jobs": n, "workers": 2, "queue_s": queue_s, "jobs_per_min": n / queue_s * 60,
            "inproc_s": inproc_s, "inproc_jobs_per_min": n / inproc_s * 60,
            "ratio_queue_vs_inproc": (n / queue_s) / (n / inproc_s)}


# --------------------------------------------------------------------------- main


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--profile", choices=("production", "embedded"), default="production")
    ap.add_argument("--upload-gib", type=float, default=2.0)
    ap.add_argument("--chunk-mib", type=int, default=64)
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=60)
    ap.add_argument("--dir", type=Path, default=None, help="scratch directory (default /tmp)")
    ap.add_argument("--only", nargs="+", choices=("upload", "queue", "latency"),
                    default=["upload", "queue", "latency"])
    a = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="hullscan-bench-", dir=a.dir))
    logs = tmp / "logs"
    logs.mkdir()
    pg = create_pg() if a.profile == "production" else None
    st = make_settings(tmp, a.profile, pg)
    migrate(str(st.database_url))
    key = create_key("bench", settings=st)
    api, base = start_api(st, logs)
    results: dict[str, Any] = {
        "bench": "service", "profile": a.profile, "date": datetime.now(UTC).isoformat(),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                    "platform": platform.platform()}}
    try:
        if "upload" in a.only:
            results["upload"] = bench_upload(st, api, base, key, a.upload_gib, a.chunk_mib)
        if "queue" in a.only:
            results["queue"] = bench_queue(st, base, key, a.jobs, logs)
        if "latency" in a.only:
            results["latency"] = bench_latency(base, key, a.clients, a.repeats)
    finally:
        api.stop()
        if pg:
            drop_pg(pg)
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"service benchmarks ({a.profile}, {os.cpu_count()} cores)")
    if "upload" in results:
        _print_upload(results["upload"])
    if "latency" in results:
        _print_latency(results["latency"])
    if "queue" in results:
        q = results["queue"]
        print(f"{'queue (2 workers)':<28}{q['jobs_per_min']:8.1f} jobs/min  (in-process "
              f"{q['inproc_jobs_per_min']:.1f}, ratio {q['ratio_queue_vs_inproc']:.2f})")
    out = ROOT / "bench" / "results"
    out.mkdir(parents=True, exist_ok=True)
    name = "service.json" if len(a.only) == 3 else f"service-{'-'.join(a.only)}.json"
    (out / name).write_text(json.dumps(results, indent=2))


def _print_upload(u: dict[str, Any]) -> None:
    print(f"{'upload':<28}{u['bytes'] / 2**30:.2f} GiB in {u['chunk_bytes'] >> 20} MiB chunks")
    print(f"{'  throughput':<28}{u['upload_MBps']:8.1f} MB/s  (write+hash baseline "
          f"{u['baseline_write_hash_MBps']:.1f} MB/s, ratio {u['ratio_upload_vs_baseline']:.2f})")
    print(f"{'  complete':<28}{u['complete_s']:8.2f} s")
    print(f"{'  API RSS idle/10%/peak':<28}{u['api_rss_idle_MB']:8.1f} / "
          f"{u['api_rss_peak_first10pct_MB']:.1f} / {u['api_rss_peak_MB']:.1f} MB")


def _print_latency(lat: dict[str, Any]) -> None:
    for name in ("healthz", "post_job", "get_job"):
        row = lat[name]
        extra = f"  ({row['p50_vs_healthz']:.1f}x healthz p50)" if "p50_vs_healthz" in row else ""
        label = f"{name} @{lat['clients']}"
        print(f"{label:<28}p50 {row['p50_ms']:7.1f} ms  "
              f"p99 {row['p99_ms']:7.1f} ms  {row['req_per_s']:6.0f} req/s{extra}")


if __name__ == "__main__":
    main()
