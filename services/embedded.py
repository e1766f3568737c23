"""One command, one machine: the API and a worker started beside it.

:func:`serve_embedded` is what ``hullscan serve`` calls. It applies the migrations,
starts ``python -m worker`` as a child process (same settings, passed through the
environment), serves the API with uvicorn in this process, and stops the worker when
the API stops. Nothing to install beyond ``pip``: SQLite, a local storage directory
and kombu's SQLAlchemy transport, all under ``data_dir``.
"""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
from pathlib import Path

from .db import migrate
from .settings import Settings

log = logging.getLogger("hullscan.embedded")


def worker_command(concurrency: int) -> list[str]:
    return [sys.executable, "-m", "worker", f"--concurrency={concurrency}", "--loglevel=INFO"]


def start_worker(settings: Settings, concurrency: int = 2,
                 env: dict[str, str] | None = None) -> subprocess.Popen[bytes]:
    """A worker process with these settings (exported as ``HULLSCAN_*`` variables)."""
    e = dict(os.environ if env is None else env)
    e.update(settings_env(settings))
    repo = str(Path(__file__).resolve().parents[1])
    e["PYTHONPATH"] = repo + (os.pathsep + e["PYTHONPATH"] if e.get("PYTHONPATH") else "")
    return subprocess.Popen(worker_command(concurrency), env=e, start_new_session=True,
                            preexec_fn=_die_with_parent)


def _die_with_parent() -> None:
    """Linux: the worker gets SIGTERM if the process that started it dies."""
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def settings_env(settings: Settings) -> dict[str, str]:
    """The settings as environment variables (what a child process needs to agree)."""
    out: dict[str, str] = {}
    for name, value in settings.model_dump().items():
        if value is None:
            continue
        if hasattr(value, "get_secret_value"):
            value = value.get_secret_value()
        out[f"HULLSCAN_{name.upper()}"] = str(value)
    return out


def stop_process(p: subprocess.Popen[bytes], timeout: float = 20.0) -> None:
    if p.poll() is not None:
        return
    p.send_signal(signal.SIGTERM)
    try:
        p.wait(timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait(5)


def serve_embedded(host: str = "127.0.0.1", port: int = 8000, *,
                   settings: Settings | None = None, concurrency: int = 2) -> None:
    """Serve the API on ``host:port`` with a worker beside it, until interrupted."""
    import uvicorn

    from api.main import create_app

    settings = settings or Settings()
    Path(settings.data_dir).mkdir(parents=True, exist_ok=True)
    migrate(str(settings.database_url))
    worker = start_worker(settings, concurrency)
    log.info("worker started (pid %d); API on http://%s:%d", worker.pid, host, port)
    try:
        uvicorn.run(create_app(settings), host=host, port=port, log_level="info")
    finally:
        stop_process(worker)
