"""Upload and download throughput of `hullscan.client` against a local API.

Baseline, in the same process: the same bytes sent as bare httpx PUTs with
Content-Range (no resume bookkeeping) and streamed to a file by one bare GET (no
listing, no checksum).
The client also hashes the file (sha256) before uploading and after downloading;
the ratio shows what that and the resume logic cost. Medians of ``--repeats`` runs.

    .venv/bin/python bench/bench_client.py [--mb 200] [--repeats 3]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx
import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from hullscan.client import Client, ResumeStore  # noqa: E402


def serve(tmp: Path):  # noqa: ANN201
    import uvicorn

    from api.main import create_app
    from services.keys import create_key
    from services.settings import Settings
    from tests.e2e.embedded import free_port

    settings = Settings(_env_file=None, data_dir=tmp)  # type: ignore[call-arg]
    port = free_port()
    server = uvicorn.Server(uvicorn.Config(create_app(settings), host="127.0.0.1", port=port,
                                           log_level="warning", access_log=False))
    threading.Thread(target=server.run, daemon=True).start()
    while not server.started:
        time.sleep(0.05)
    return server, f"http://127.0.0.1:{port}", create_key("bench", settings=settings), settings


def ply(path: Path, mb: int) -> Path:
    n = mb * (1 << 20) // 24
    pts = np.random.default_rng(0).normal(scale=1000.0, size=(n, 3))
    path.write_bytes((f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty "
                      "double x\nproperty double y\nproperty double z\nend_header\n").encode()
                     + pts.astype("<f8").tobytes())
    return path


def add_artifact(settings, job_id: str, name: str, path: Path) -> None:  # noqa: ANN001
    from services.db import session_scope
    from services.models import Artifact
    from services.storage import get_storage

    data = path.read_bytes()
    get_storage(settings).put_bytes(f"jobs/{job_id}/{name}", data)
    with session_scope(str(settings.database_url), write=True) as s:
        s.add(Artifact(job_id=job_id, name=name, stage="export", size=len(data),
                       sha256=hashlib.sha256(data).hexdigest(),
                       media_type="application/octet-stream"))


def bare_upload(url: str, key: str, f: Path, chunk: int) -> float:
    data = f.read_bytes()
    h = {"Authorization": f"Bearer {key}"}
    t0 = time.perf_counter()
    with httpx.Client(base_url=url, headers=h, timeout=120) as c:
        digest = hashlib.sha256(data).hexdigest()  # the API needs it declared up front
        up = c.post("/v1/uploads", json={"filename": f.name, "size": len(data),
                                         "sha256": digest}).json()
        for off in range(0, len(data), chunk):
            part = data[off:off + chunk]
            c.put(f"/v1/uploads/{up['id']}", content=part, headers={
                "Content-Range": f"bytes {off}-{off + len(part) - 1}/{len(data)}"})
        c.post(f"/v1/uploads/{up['id']}/complete").raise_for_status()
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--mb", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--chunk-mb", type=int, default=8)
    a = ap.parse_args()
    chunk = a.chunk_mb << 20
    with tempfile.TemporaryDirectory(prefix="bench-client-") as td:
        tmp = Path(td)
        server, url, key, settings = serve(tmp / "svc")
        rows: dict[str, list[float]] = {"bare upload": [], "client upload": [],
                                        "bare download": [], "client download": []}
        try:
            for r in range(a.repeats):
                f = ply(tmp / f"scan{r}.ply", a.mb)
                rows["bare upload"].append(bare_upload(url, key, f, chunk))
                with Client(url, key, chunk_bytes=chunk,
                            resume_store=ResumeStore(tmp / f"r{r}.json")) as c:
                    t0 = time.perf_counter()
                    up = c.upload(f)  # a fresh resume store: a new upload, nothing skipped
                    rows["client upload"].append(time.perf_counter() - t0)
                    job = c.create_job([up], {"until": "ingest"})
                    add_artifact(settings, job.id, "big.bin", f)
                    t0 = time.perf_counter()
                    with httpx.Client(base_url=url, timeout=120,
                                      headers={"Authorization": f"Bearer {key}"}) as h:
                        with h.stream("GET", f"/v1/jobs/{job.id}/artifacts/big.bin") as resp, \
                                open(tmp / "bare.bin", "wb") as out:
                            for block in resp.iter_bytes(1 << 20):
                                out.write(block)
                    rows["bare download"].append(time.perf_counter() - t0)
                    t0 = time.perf_counter()
                    c.download(job.id, "big.bin", tmp / f"got{r}.bin")
                    rows["client download"].append(time.perf_counter() - t0)
                (tmp / f"got{r}.bin").unlink()
                f.unlink()
        finally:
            server.should_exit = True
    med = {k: statistics.median(v) for k, v in rows.items()}
    out = {"mb": a.mb, "chunk_mb": a.chunk_mb, "repeats": a.repeats, "seconds": rows,
           "median_s": med, "median_mb_s": {k: a.mb / v for k, v in med.items()},
           "ratio_upload": med["client upload"] / med["bare upload"],
           "ratio_download": med["client download"] / med["bare download"]}
    print(f"{'':<18}{'median s':>10}{'MB/s':>9}")
    for k, v in med.items():
        print(f"{k:<18}{v:>10.2f}{a.mb / v:>9.0f}")
    print(f"client/bare: upload {out['ratio_upload']:.2f}x, download {out['ratio_download']:.2f}x")
    res = REPO / "bench" / "results"
    res.mkdir(parents=True, exist_ok=True)
    (res / "client.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
