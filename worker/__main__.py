"""``python -m worker [celery worker options]``: start a worker on the configured queue."""

from __future__ import annotations

import sys

from .app import app, settings


def main(argv: list[str] | None = None) -> None:
    args = list(sys.argv[1:] if argv is None else argv)
    base = ["worker", "--loglevel=INFO", "-Q", settings.queue]
    if not any(a.startswith(("-c", "--concurrency")) for a in args) \
            and settings.profile == "embedded":
        base.append("--concurrency=2")
    app.worker_main(base + args)


if __name__ == "__main__":
    main()
