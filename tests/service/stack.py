"""A running service for the process-level tests: API + workers as child processes.

``embedded``: one ``serve_embedded`` process (API and a worker beside it), SQLite,
local storage, the SQLite broker. ``production``: uvicorn + Celery workers on the
session's PostgreSQL database, a Redis database and the moto S3 server.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import httpx

from services.db import migrate
from services.keys import create_key
from services.settings import Settings

from .conftest import make_settings
from .helpers import PY, Proc, child_env, free_port, start_worker, wait_http


class Stack:
    def __init__(self, tmp: Path, profile: str = "embedded", *, pg: str | None = None,
                 redis: str | None = None, s3: str | None = None, workers: int = 1,
                 concurrency: int = 1, **over: Any) -> None:
        self.tmp, self.profile = tmp, profile
        if profile == "production":
            self.settings: Settings = make_settings(tmp, "production", pg=pg, redis=redis,
                                                    s3=s3, **over)
        else:
            self.settings = make_settings(tmp, **over)
        self.n_workers, self.concurrency = workers, concurrency
        self.workers: list[Proc] = []
        self.api: Proc | None = None
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.logs = tmp / "logs"
        self.logs.mkdir(exist_ok=True)

    def __enter__(self) -> Stack:
        migrate(str(self.settings.database_url))
        self.key = create_key("acme", settings=self.settings)
        if self.profile == "embedded":
            code = ("from services.embedded import serve_embedded; from services.settings "
                    f"import Settings; serve_embedded('127.0.0.1', {self.port}, "
                    f"settings=Settings(), concurrency={self.concurrency})")
            self.api = Proc([PY, "-c", code], child_env(self.settings), self.logs / "api.log")
        else:
            args = [PY, "-m", "uvicorn", "api.main:app", "--host", "127.0.0.1", "--port",
                    str(self.port), "--log-level", "warning", "--no-access-log"]
            self.api = Proc(args, child_env(self.settings), self.logs / "api.log")
            for _ in range(self.n_workers):
                self.add_worker()
        wait_http(f"{self.url}/healthz", self.api)
        self.client = httpx.Client(base_url=self.url, timeout=120)
        return self

    def add_worker(self, name: str | None = None) -> Proc:
        name = name or f"w{len(self.workers)}"
        w = start_worker(self.settings, self.logs / f"{name}.log", name=name,
                         concurrency=self.concurrency)
        self.workers.append(w)
        return w

    def wait_workers_ready(self, timeout: float = 60.0) -> None:
        """Until every worker logged 'ready' (consuming)."""
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout:
            if all("ready." in w.tail(200) for w in self.workers):
                return
            for w in self.workers:
                if not w.alive():
                    raise RuntimeError(f"worker died:\n{w.tail()}")
            time.sleep(0.3)
        raise RuntimeError("workers not ready:\n" + "\n".join(w.tail() for w in self.workers))

    def __exit__(self, *exc: object) -> None:
        self.client.close()
        for w in self.workers:
            w.stop()
        if self.api is not None:
            self.api.stop()

    def logs_tail(self) -> str:
        procs = ([self.api] if self.api else []) + self.workers
        return "\n\n".join(f"--- {p.log_path.name}\n{p.tail(40)}" for p in procs)
