"""``hullscan keys create|list|revoke``: API keys in the service's database.

Uses the service settings of this environment (``HULLSCAN_*`` variables or ``.env``;
embedded default: ``.hullscan/`` in the working directory), like ``hullscan serve``.
"""

from __future__ import annotations

from typing import Annotated

import typer

from .progress import console

app = typer.Typer(no_args_is_help=True, help="Create, list and revoke API keys.")


def _settings():  # noqa: ANN202
    from services.settings import Settings

    try:
        return Settings()
    except ValueError as e:
        console.print(f"[red]service settings: {e}[/red]")
        raise typer.Exit(2) from e


@app.command()
def create(tenant: Annotated[str, typer.Argument(help="tenant name (created if new)")],
           label: Annotated[str, typer.Option(help="what the key is for")] = "") -> None:
    """Create a key; the key is printed once (store it: only its hash is kept)."""
    from services.keys import create_key

    try:
        key = create_key(tenant, label, settings=_settings())
    except ValueError as e:
        console.print(f"[red]{e}[/red]")
        raise typer.Exit(2) from e
    typer.echo(key)


@app.command("list")
def list_(tenant: Annotated[str | None, typer.Option(help="only this tenant's keys")] = None
          ) -> None:
    """Key ids, tenants, labels, creation, last use and revocation."""
    from services.db import migrate
    from services.keys import list_keys

    s = _settings()
    if s.run_migrations:
        migrate(str(s.database_url))
    keys = list_keys(tenant, settings=s)
    typer.echo(f"{'key id':<14}{'tenant':<20}{'label':<20}{'created':<21}{'last used':<21}status")
    for k in keys:
        used = k.last_used_at.strftime("%Y-%m-%d %H:%M:%S") if k.last_used_at else "-"
        st = f"revoked {k.revoked_at:%Y-%m-%d %H:%M}" if k.revoked_at else "active"
        typer.echo(f"{k.key_id:<14}{k.tenant[:19]:<20}{k.label[:19]:<20}"
                   f"{k.created_at:%Y-%m-%d %H:%M:%S}  {used:<21}{st}")


@app.command()
def revoke(key_id: Annotated[str, typer.Argument(help="the key id, or the whole key")]) -> None:
    """Revoke a key (it stops working within seconds)."""
    from services.keys import revoke_key

    if not revoke_key(key_id, settings=_settings()):
        console.print(f"[red]no key {key_id!r}[/red]")
        raise typer.Exit(1)
    typer.echo(f"revoked {key_id}")
