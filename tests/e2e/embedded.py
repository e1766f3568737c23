"""A real embedded service for the e2e tests: ``hullscan serve`` (API + worker) as a
child process on a free port, its data in a temporary directory."""

from __future__ import annotations

import contextlib
import hashlib
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

from services.settings import Settings

REPO = Path(__file__).resolve().parents[2]
# A long lease: Open3D's Poisson reconstruction holds the GIL for tens of seconds on a
# real scan, so the worker's heartbeat thread cannot extend a short lease meanwhile.
FAST = {"HULLSCAN_LEASE_S": "180", "HULLSCAN_HEARTBEAT_S": "1",
        "HULLSCAN_RECONCILE_INTERVAL_S": "1", "HULLSCAN_PROGRESS_INTERVAL_S": "0.2"}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def service_env(data_dir: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("HULLSCAN_")}
    env.update(FAST, HULLSCAN_DATA_DIR=str(data_dir), PYTHONPATH=str(REPO),
               XDG_CACHE_HOME=str(data_dir / "xdg-cache"))
    return env


class EmbeddedService:
    """``with EmbeddedService(tmp) as svc``: ``svc.url``, ``svc.key`` (tenant ``acme``)."""

    def __init__(self, data_dir: Path, concurrency: int = 1) -> None:
        self.data_dir = data_dir
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env = service_env(data_dir)
        self.concurrency = concurrency
        self.log = data_dir / "service.log"
        self.proc: subprocess.Popen[bytes] | None = None

    @property
    def settings(self) -> Settings:
        return Settings(_env_file=None, data_dir=self.data_dir)  # type: ignore[call-arg]

    def __enter__(self) -> EmbeddedService:
        from services.keys import create_key

        self.data_dir.mkdir(parents=True, exist_ok=True)
        with open(self.log, "ab") as f:
            self.proc = subprocess.Popen(
                [sys.executable, "-m", "hullscan.cli", "serve", "--port", str(self.port),
                 "--concurrency", str(self.concurrency)], env=self.env, cwd=str(REPO),
                stdout=f, stderr=subprocess.STDOUT, start_new_session=True)
        t0 = time.monotonic()
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"hullscan serve died:\n{self.tail()}")
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(f"{self.url}/healthz", timeout=2).status_code == 200:
                    break
            if time.monotonic() - t0 > 90:
                raise RuntimeError(f"hullscan serve did not answer:\n{self.tail()}")
            time.sleep(0.2)
        self.key = create_key("acme", settings=self.settings)
        return self

    def __exit__(self, *exc: object) -> None:
        if self.proc is None:
            return
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGTERM)
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(10)

    def tail(self, n: int = 40) -> str:
        try:
            return "\n".join(self.log.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""

    def add_artifact(self, job_id: str, name: str, data: bytes,
                     media_type: str = "application/octet-stream") -> None:
        """Put a file in a job's storage and list it as an artifact (for download tests
        that should not depend on which pipeline stages exist)."""
        from services.db import session_scope
        from services.models import Artifact
        from services.storage import get_storage

        s = self.settings
        get_storage(s).put_bytes(f"jobs/{job_id}/{name}", data)
        with session_scope(str(s.database_url), write=True) as db:
            db.add(Artifact(job_id=job_id, name=name, stage="export", size=len(data),
                            sha256=hashlib.sha256(data).hexdigest(), media_type=media_type))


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


def fast_until(last: str = "mesh") -> str:
    """The last implemented stage, but not beyond ``last``: tests of the client and the
    commands need a few real stages, not the whole (slow) pipeline."""
    from recon_core.pipeline import STAGES

    done = implemented_stages()
    return [s for s in done if STAGES.index(s) <= STAGES.index(last)][-1]
