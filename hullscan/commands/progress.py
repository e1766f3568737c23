"""rich progress bars shared by the commands: bytes (uploads, downloads) and jobs."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import (
    BarColumn,
    DownloadColumn,
    Progress,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TransferSpeedColumn,
)

from hullscan.client import JobProgress

console = Console(stderr=True, soft_wrap=True)


@contextmanager
def byte_bars(verb: str) -> Iterator[Callable[[str, int, int], None]]:
    """A callback ``(name, done, total)`` drawing one bar per file."""
    with Progress(TextColumn(f"{verb} {{task.description:<28}}"), BarColumn(), DownloadColumn(),
                  TransferSpeedColumn(), console=console, transient=False) as bar:
        tasks: dict[str, TaskID] = {}

        def cb(name: str, done: int, total: int) -> None:
            if name not in tasks:
                tasks[name] = bar.add_task(name[:28], total=max(total, 1))
            bar.update(tasks[name], completed=done, total=max(total, 1))

        yield cb


@contextmanager
def job_bar(job_id: str) -> Iterator[Callable[[JobProgress], None]]:
    """A callback for ``Client.wait``: the job's progress and its current stage."""
    with Progress(TextColumn("{task.description:<44}"), BarColumn(),
                  TextColumn("{task.percentage:>5.1f}%"), TimeElapsedColumn(),
                  console=console) as bar:
        task = bar.add_task(f"job {job_id[:8]} queued", total=1.0)

        def cb(p: JobProgress) -> None:
            what = p.message or p.stage or p.status
            bar.update(task, completed=min(max(p.progress or 0.0, 0.0), 1.0),
                       description=f"{p.status}: {what}"[:44])

        yield cb
