"""The `hullscan` sub-commands beyond ``run`` and ``simulate`` (which live in
``hullscan/cli.py``): the HTTP client commands, API keys, the service, the demo."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    """Add every command of this package to the ``hullscan`` app."""
    from . import keys, remote, service

    remote.register(app)
    service.register(app)
    app.add_typer(keys.app, name="keys")
