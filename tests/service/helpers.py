"""Helpers of the service tests: scan bytes, upload/poll clients, server processes."""

from __future__ import annotations

import contextlib
import hashlib
import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from services.embedded import settings_env
from services.settings import Settings

REPO = Path(__file__).resolve().parents[2]
PY = sys.executable


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def ply_bytes(n: int = 200, seed: int = 0, binary: bool = False) -> bytes:
    """A small valid PLY point cloud (millimetres), ASCII or binary little-endian."""
    rng = np.random.default_rng(seed)
    pts = rng.normal(scale=100.0, size=(n, 3))
    fmt = "binary_little_endian" if binary else "ascii"
    head = (f"ply\nformat {fmt} 1.0\nelement vertex {n}\nproperty double x\n"
            "property double y\nproperty double z\nend_header\n").encode()
    if binary:
        return head + pts.astype("<f8").tobytes()
    return head + "".join(f"{x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in pts).encode()


def sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def auth(key: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


def upload(client: Any, key: str, data: bytes, name: str = "scan.ply", chunk: int = 1 << 20,
           unit: str | None = None) -> dict[str, Any]:
    """Resumable upload in chunks; returns the completed upload."""
    r = client.post("/v1/uploads", headers=auth(key),
                    json={"filename": name, "size": len(data), "sha256": sha(data),
                          **({"unit": unit} if unit else {})})
    assert r.status_code == 201, r.text
    up = r.json()
    chunk = max(chunk, up["chunk_min_bytes"]) if len(data) > chunk else chunk
    off = 0
    while off < len(data):
        part = data[off:off + chunk]
        end = off + len(part) - 1
        r = client.put(f"/v1/uploads/{up['id']}", content=part, headers={
            **auth(key), "Content-Range": f"bytes {off}-{end}/{len(data)}",
            "Content-Type": "application/octet-stream"})
        assert r.status_code == 200, r.text
        off = r.json()["received"]
    r = client.post(f"/v1/uploads/{up['id']}/complete", headers=auth(key))
    assert r.status_code == 200, r.text
    return r.json()  # type: ignore[no-any-return]


def wait_job(client: Any, key: str, job_id: str, timeout: float = 120.0,
             until: tuple[str, ...] = ("succeeded", "failed", "cancelled")) -> dict[str, Any]:
    t0 = time.monotonic()
    while True:
        r = client.get(f"/v1/jobs/{job_id}", headers=auth(key))
        assert r.status_code == 200, r.text
        j = r.json()
        if j["status"] in until:
            return j  # type: ignore[no-any-return]
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"job {job_id} still {j['status']} after {timeout} s: {j}")
        time.sleep(0.2)


def child_env(settings: Settings, extra: dict[str, str] | None = None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("HULLSCAN_")}
    env.update(settings_env(settings))
    env["PYTHONPATH"] = str(REPO)
    env.update(extra or {})
    return env


class Proc:
    """A child process in its own session (killable as a group), logs to a file."""

    def __init__(self, args: list[str], env: dict[str, str], log: Path) -> None:
        self.log_path = log
        self._log = open(log, "ab")
        self.p = subprocess.Popen(args, env=env, cwd=str(REPO), stdout=self._log,
                                  stderr=subprocess.STDOUT, start_new_session=True)

    @property
    def pid(self) -> int:
        return self.p.pid

    def alive(self) -> bool:
        return self.p.poll() is None

    def kill(self, sig: int = signal.SIGKILL) -> None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.p.pid, sig)

    def stop(self, timeout: float = 20.0) -> None:
        if self.alive():
            self.kill(signal.SIGTERM)
            try:
                self.p.wait(timeout)
            except subprocess.TimeoutExpired:
                self.kill(signal.SIGKILL)
                self.p.wait(10)
        else:
            self.kill(signal.SIGKILL)  # orphaned children of the group, if any
        self._log.close()

    def tail(self, n: int = 60) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""


def start_worker(settings: Settings, log: Path, name: str | None = None,
                 concurrency: int = 1, extra_env: dict[str, str] | None = None) -> Proc:
    name = name or f"w{uuid.uuid4().hex[:6]}"
    args = [PY, "-m", "celery", "-A", "worker.app", "worker", "-Q", settings.queue,
            f"--concurrency={concurrency}", "--pool=prefork", "-n", f"{name}@%h",
            "--loglevel=INFO", "--without-gossip", "--without-mingle", "--without-heartbeat"]
    return Proc(args, child_env(settings, extra_env), log)


def start_api(settings: Settings, log: Path, port: int) -> Proc:
    args = [PY, "-m", "uvicorn", "api.main:app", "--host", "127.0.0.1", "--port", str(port),
            "--log-level", "warning", "--no-access-log"]
    p = Proc(args, child_env(settings), log)
    wait_http(f"http://127.0.0.1:{port}/healthz", p)
    return p


def wait_http(url: str, proc: Proc | None = None, timeout: float = 60.0) -> None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc is not None and not proc.alive():
            raise RuntimeError(f"process died:\n{proc.tail()}")
        try:
            if httpx.get(url, timeout=2).status_code < 500:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    raise RuntimeError(f"{url} did not answer in {timeout} s")


@contextlib.contextmanager
def moto_server(log: Path) -> Iterator[str]:
    port = free_port()
    # parts of 64 KiB (real S3: 5 MiB) so that small test scans arrive in several chunks
    env = {**os.environ, "S3_UPLOAD_PART_MIN_SIZE": str(64 << 10)}
    p = Proc([str(Path(PY).parent / "moto_server"), "-H", "127.0.0.1", "-p", str(port)],
             env, log)
    try:
        wait_http(f"http://127.0.0.1:{port}/", p)
        yield f"http://127.0.0.1:{port}"
    finally:
        p.stop()
