"""Migrations create exactly the models' schema, on SQLite and PostgreSQL; keys."""

from __future__ import annotations

from pathlib import Path

import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from sqlalchemy import inspect, select

from services.db import get_engine, migrate, session_scope
from services.keys import authenticate, create_key, list_keys, revoke_key, webhook_secret
from services.models import ApiKey, Base

from .conftest import make_settings


def _diff(url: str) -> list[object]:
    with get_engine(url).connect() as c:
        return compare_metadata(MigrationContext.configure(c, opts={"compare_type": True}),
                                Base.metadata)


def test_migrations_match_models_sqlite(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'x.db'}"
    migrate(url)
    migrate(url)  # idempotent
    assert _diff(url) == []
    names = set(inspect(get_engine(url)).get_table_names())
    assert {"tenants", "api_keys", "uploads", "jobs", "stages", "steps", "artifacts",
            "webhook_deliveries", "alembic_version"} <= names


@pytest.mark.service
def test_migrations_match_models_postgres(pg_url: str) -> None:
    migrate(pg_url)
    migrate(pg_url)
    assert _diff(pg_url) == []


def test_keys_are_hashed_listed_and_revoked(tmp_path: Path) -> None:
    st = make_settings(tmp_path)
    key = create_key("acme", label="ci", settings=st)
    key2 = create_key("acme", settings=st)
    assert key.startswith("hs_") and key != key2
    url = str(st.database_url)
    with session_scope(url) as s:
        rows = list(s.scalars(select(ApiKey)))
        assert len(rows) == 2
        assert all(key not in (r.key_hash, r.key_id) and len(r.key_hash) == 64 for r in rows)
        assert authenticate(s, st, key).name == "acme"  # type: ignore[union-attr]
        assert authenticate(s, st, key[:-1] + ("A" if key[-1] != "A" else "B")) is None
        assert authenticate(s, st, "hs_nope_nope") is None
    infos = list_keys("acme", settings=st)
    assert [i.label for i in infos] == ["ci", ""]
    assert revoke_key(key, settings=st) is True
    assert revoke_key("doesnotexist", settings=st) is False
    with session_scope(url) as s:
        assert authenticate(s, st, key) is None
        assert authenticate(s, st, key2) is not None
    assert len(webhook_secret("acme", settings=st)) == 64
    # a different server secret: the stored hashes no longer match
    st2 = make_settings(tmp_path, secret_key="another")
    with session_scope(url) as s:
        assert authenticate(s, st2, key2) is None
