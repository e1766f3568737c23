"""``hullscan serve`` (API + worker), ``hullscan worker``, ``hullscan demo``."""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Annotated

import typer

from .progress import byte_bars, console, job_bar

DEMO_TENANT = "demo"
SHOWN = ("surface.step", "surface.igs", "report.html", "report.json")


def _settings(data_dir: Path | None = None):  # noqa: ANN202
    from services.settings import Settings

    try:
        return Settings(data_dir=data_dir) if data_dir is not None else Settings()
    except ValueError as e:
        console.print(f"[red]service settings: {e}[/red]")
        raise typer.Exit(2) from e


def serve(host: Annotated[str, typer.Option(help="address to listen on")] = "127.0.0.1",
          port: Annotated[int, typer.Option(help="TCP port")] = 8000,
          concurrency: Annotated[int, typer.Option(help="worker processes")] = 2,
          data_dir: Annotated[Path | None, typer.Option(
              help="embedded profile: where the database, queue and files live")] = None
          ) -> None:
    """Serve the API with a worker beside it (embedded profile by default: SQLite,
    local files, no Redis); stops the worker on Ctrl-C."""
    from services.embedded import serve_embedded

    settings = _settings(data_dir)
    console.print(f"hullscan API on http://{host}:{port}/  (profile {settings.profile}, "
                  f"data in {Path(settings.data_dir).resolve()})")
    serve_embedded(host, port, settings=settings, concurrency=concurrency)


def worker(concurrency: Annotated[int | None, typer.Option(help="processes")] = None) -> None:
    """Run a worker on the configured queue (production: one per host, as many as needed)."""
    from worker.__main__ import main as worker_main

    worker_main([f"--concurrency={concurrency}"] if concurrency else [])


def _port_free(host: str, port: int) -> bool:
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, port))
        except OSError:
            return False
    return True


def _free_port(host: str) -> int:
    with socket.socket() as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def _wait_up(url: str, proc: subprocess.Popen[bytes], log: Path, timeout: float = 90.0) -> None:
    import httpx

    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc.poll() is not None:
            tail = "\n".join(log.read_text(errors="replace").splitlines()[-30:])
            console.print(f"[red]the service stopped (exit {proc.returncode}):[/red]\n{tail}")
            raise typer.Exit(3)
        with contextlib.suppress(httpx.HTTPError):
            if httpx.get(f"{url}/healthz", timeout=2).status_code == 200:
                return
        time.sleep(0.3)
    console.print(f"[red]the service did not answer at {url} in {timeout:.0f} s (log: {log})")
    raise typer.Exit(3)


def demo(
    port: Annotated[int, typer.Option(help="TCP port (another is picked if busy)")] = 8000,
    host: Annotated[str, typer.Option()] = "127.0.0.1",
    data_dir: Annotated[Path | None, typer.Option(help="service data directory")] = None,
    views: Annotated[int, typer.Option(help="scanner stations")] = 5,
    points: Annotated[int, typer.Option(help="points per station")] = 20_000,
    until: Annotated[str | None, typer.Option(help="stop the job after this stage")] = None,
    keep: Annotated[bool, typer.Option("--keep/--no-keep",
                                       help="keep the service up until Ctrl-C")] = True,
    scanner_poses: Annotated[bool, typer.Option(
        "--scanner-poses/--no-scanner-poses",
        help="upload one E57 with each station's pose from the scanner's field registration "
             "(0.5 deg, 5 mm off; the job refines them), or PLY files without any pose "
             "(registration from scratch)")] = True,
) -> None:
    """Start the service, simulate propeller scans, run them as a job, show the results."""
    from hullscan.client import Client, ClientError
    from hullscan.samples import simulate_sample
    from services.db import migrate
    from services.embedded import settings_env, stop_process
    from services.keys import create_key

    settings = _settings(data_dir)
    root = Path(settings.data_dir).resolve()
    root.mkdir(parents=True, exist_ok=True)
    if port == 0:
        port = _free_port(host)
    elif not _port_free(host, port):
        new = _free_port(host)
        console.print(f"port {port} is busy; using {new}")
        port = new
    url = f"http://{host}:{port}"
    log = root / "demo-service.log"
    env = {**os.environ, **settings_env(settings)}
    env["HULLSCAN_DATA_DIR"] = str(root)
    migrate(str(settings.database_url))  # before the service starts: one migrator at a time
    key = create_key(DEMO_TENANT, "hullscan demo", settings=settings)
    with open(log, "ab") as logf:
        proc = subprocess.Popen([sys.executable, "-m", "hullscan.cli", "serve", "--host", host,
                                 "--port", str(port), "--data-dir", str(root)],
                                env=env, stdout=logf, stderr=subprocess.STDOUT)
    try:
        with console.status(f"simulating {views} scanner stations round a propeller"):
            scans = [p for p in simulate_sample(
                "propeller", root / "demo-scans", n_views=views, points_per_view=points, seed=0,
                fmt="e57" if scanner_poses else "ply",
                pose_hint_error=(0.5, 5.0) if scanner_poses else None)
                if p.suffix in (".ply", ".e57")]
        _wait_up(url, proc, log)
        console.print(f"service up at {url} (log: {log})")
        params = {"object": {"kind": "propeller"}, **({"until": until} if until else {})}
        with Client(url, key) as c:
            with byte_bars("upload") as cb:
                job = c.submit(scans, params, progress=cb)
            with job_bar(job.id) as jcb:
                job = c.wait(job.id, progress=jcb)
            verdict = None
            if job.status == "succeeded" and any(a.name == "report.json" for a in job.artifacts):
                verdict = c.report(job.id).get("verdict")
        _summary(job, url, key, settings, verdict)
        if job.status != "succeeded":
            raise typer.Exit(1)
        if keep:
            console.print("the service stays up; Ctrl-C to stop it")
            while proc.poll() is None:
                time.sleep(0.5)
    except ClientError as e:
        console.print(f"[red]{e}[/red]\nservice log: {log}")
        raise typer.Exit(3) from e
    except KeyboardInterrupt:
        console.print("stopping")
    finally:
        stop_process(proc)


def _summary(job, url: str, key: str, settings,  # noqa: ANN001
             verdict: dict | None = None) -> None:
    typer.echo(f"job {job.id}: {job.status}")
    if job.error_code:
        typer.echo(f"  error {job.error_code}: {job.error_message}")
    if verdict and verdict.get("message"):
        typer.echo(f"  {verdict['message']}")
    storage_root = Path(settings.storage_root) if settings.storage == "local" else None
    names = {a.name for a in job.artifacts}
    for name in [n for n in SHOWN if n in names] + sorted(names - set(SHOWN)):
        a = job.artifact(name)
        assert a is not None
        local = storage_root / "jobs" / job.id / name if storage_root else None
        typer.echo(f"  {name:<24} {url}{a.url}" + (f"\n  {'':<24} {local}" if local else ""))
    typer.echo(f"web page: {url}/  (sign in with the API key below)")
    typer.echo(f"API key:  {key}")


def register(app: typer.Typer) -> None:
    for fn in (serve, worker, demo):
        app.command()(fn)
