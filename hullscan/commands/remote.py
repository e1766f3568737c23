"""HTTP client commands: ``submit``, ``status``, ``wait``, ``download``.

The service and the key come from ``--url``/``--key`` or ``HULLSCAN_URL`` /
``HULLSCAN_API_KEY``. Exit codes: 0 done (job succeeded), 1 job failed or cancelled,
2 bad usage or input, 3 the service refused or could not be reached.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Annotated, Any

import typer

from hullscan.client import ApiError, Client, ClientError, JobInfo, WaitTimeout

from .progress import byte_bars, console, job_bar

Url = Annotated[str, typer.Option("--url", envvar="HULLSCAN_URL",
                                  help="the service's base URL")]
Key = Annotated[str, typer.Option("--key", envvar="HULLSCAN_API_KEY",
                                  help="API key (hullscan keys create TENANT)")]
DEFAULT_URL = "http://127.0.0.1:8000"


def _client(url: str, key: str) -> Client:
    if not key:
        console.print("[red]no API key: pass --key or set HULLSCAN_API_KEY[/red]")
        raise typer.Exit(2)
    return Client(url, key)


def _fail(e: Exception) -> typer.Exit:
    console.print(f"[red]{e}[/red]")
    return typer.Exit(3)


def job_table(job: JobInfo) -> None:
    """The job's status, stages and artifacts, printed to stdout."""
    typer.echo(f"job {job.id}  {job.status}  run {job.run}  {job.progress * 100:.0f}%")
    if job.error_code:
        typer.echo(f"  error {job.error_code}: {job.error_message}")
    for s in job.stages:
        secs = f"{s.seconds:.1f} s" if s.seconds is not None else ""
        typer.echo(f"  {s.name:<10} {s.status:<10} {s.progress * 100:5.1f}%  {secs:>9}  "
                   f"{s.message or ''}")
    for a in job.artifacts:
        typer.echo(f"  artifact {a.name:<28} {a.size:>12} B  {a.url}")


def _params(path: Path | None, kind: str | None, until: str | None) -> dict[str, Any]:
    try:
        p: dict[str, Any] = json.loads(path.read_text()) if path else {}
    except (OSError, ValueError) as e:
        console.print(f"[red]--params {path}: {e}[/red]")
        raise typer.Exit(2) from e
    if not isinstance(p, dict):
        console.print(f"[red]--params {path}: a JSON object is needed[/red]")
        raise typer.Exit(2)
    if kind:
        p.setdefault("object", {})["kind"] = kind
    if until:
        p["until"] = until
    return p


def _exit_for(job: JobInfo) -> None:
    if job.status != "succeeded":
        raise typer.Exit(1)


def submit(
    scans: Annotated[list[Path], typer.Argument(help="scan files, one per scanner station")],
    url: Url = DEFAULT_URL, key: Key = "",
    params: Annotated[Path | None, typer.Option("--params", help="job parameters (JSON)")] = None,
    kind: Annotated[str | None, typer.Option("--kind", help="propeller | hull | generic")] = None,
    unit: Annotated[str | None, typer.Option("--unit", help="mm, cm, m, in, ft")] = None,
    until: Annotated[str | None, typer.Option("--until", help="stop after this stage")] = None,
    idempotency_key: Annotated[str | None, typer.Option("--idempotency-key")] = None,
    callback_url: Annotated[str | None, typer.Option("--callback-url")] = None,
    wait: Annotated[bool, typer.Option("--wait/--no-wait", help="follow the job")] = False,
    out: Annotated[Path | None, typer.Option("--out", "-o",
                                             help="with --wait: download every artifact")] = None,
) -> None:
    """Upload scans (resumable) and create a job; prints the job id."""
    for s in scans:
        if not s.is_file():
            console.print(f"[red]{s}: no such file[/red]")
            raise typer.Exit(2)
    p = _params(params, kind, until)
    try:
        with _client(url, key) as c:
            with byte_bars("upload") as cb:
                job = c.submit(scans, p, unit=unit, idempotency_key=idempotency_key,
                               callback_url=callback_url, progress=cb)
            typer.echo(job.id)
            if not wait:
                return
            with job_bar(job.id) as jcb:
                job = c.wait(job.id, progress=jcb)
            job_table(job)
            if out is not None and job.status == "succeeded":
                with byte_bars("download") as dcb:
                    for path in c.download_all(job.id, out, progress=dcb):
                        typer.echo(str(path))
    except ClientError as e:
        raise _fail(e) from e
    _exit_for(job)


def status(job_id: Annotated[str, typer.Argument()], url: Url = DEFAULT_URL, key: Key = "",
           as_json: Annotated[bool, typer.Option("--json", help="print the job as JSON")] = False
           ) -> None:
    """A job's status, stages and artifacts."""
    try:
        with _client(url, key) as c:
            job = c.job(job_id)
    except ClientError as e:
        raise _fail(e) from e
    if as_json:
        typer.echo(json.dumps(dataclasses.asdict(job), indent=1))
    else:
        job_table(job)


def wait(job_id: Annotated[str, typer.Argument()], url: Url = DEFAULT_URL, key: Key = "",
         timeout: Annotated[float | None, typer.Option(help="give up after this many s")] = None
         ) -> None:
    """Follow a job's event stream with a progress bar until it finishes."""
    try:
        with _client(url, key) as c, job_bar(job_id) as cb:
            job = c.wait(job_id, timeout=timeout, progress=cb)
    except WaitTimeout as e:
        console.print(f"[yellow]{e}[/yellow]")
        raise typer.Exit(4) from e
    except ClientError as e:
        raise _fail(e) from e
    job_table(job)
    _exit_for(job)


def download(
    job_id: Annotated[str, typer.Argument()],
    names: Annotated[list[str] | None, typer.Argument(help="artifact names (default: all)")] = None,
    out: Annotated[Path, typer.Option("--out", "-o", help="directory")] = Path("."),
    url: Url = DEFAULT_URL, key: Key = "",
) -> None:
    """Download a job's artifacts (resumable, checked against their sha256)."""
    try:
        with _client(url, key) as c, byte_bars("download") as cb:
            if not names:
                paths = c.download_all(job_id, out, progress=cb)
            else:
                out.mkdir(parents=True, exist_ok=True)
                paths = [c.download(job_id, n, out / n,
                                    progress=lambda d, t, _n=n: cb(_n, d, t)) for n in names]
    except ApiError as e:
        raise _fail(e) from e
    except ClientError as e:
        raise _fail(e) from e
    for p in paths:
        typer.echo(str(p))


def register(app: typer.Typer) -> None:
    for fn in (submit, status, wait, download):
        app.command()(fn)
