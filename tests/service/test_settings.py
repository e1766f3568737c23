"""Settings: one class, two profiles, environment prefix and .env file."""

from __future__ import annotations

from pathlib import Path

import pytest
from pydantic import ValidationError

from services.settings import Settings


def test_embedded_defaults_derive_from_data_dir(tmp_path: Path) -> None:
    s = Settings(_env_file=None, data_dir=tmp_path)  # type: ignore[call-arg]
    assert s.profile == "embedded"
    assert s.database_url == f"sqlite:///{tmp_path.resolve() / 'hullscan.db'}"
    assert s.broker_url == f"sqla+sqlite:///{tmp_path.resolve() / 'broker.db'}"
    assert s.storage == "local" and s.storage_root == (tmp_path / "storage").resolve()
    assert s.events_url is None and not s.broker_is_redis
    assert s.webhook_allow_private is True and s.requeue_after_s == 120.0


def test_environment_prefix_and_env_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    env = tmp_path / ".env"
    env.write_text("HULLSCAN_LEASE_S=12.5\nHULLSCAN_QUEUE=from-file\n")
    monkeypatch.setenv("HULLSCAN_QUEUE", "from-env")
    monkeypatch.setenv("HULLSCAN_DATA_DIR", str(tmp_path))
    s = Settings(_env_file=env)  # type: ignore[call-arg]
    assert s.lease_s == 12.5          # from the file
    assert s.queue == "from-env"      # the environment wins over the file
    assert s.data_dir == tmp_path


def test_production_needs_urls_and_refuses_sqlite_and_dev_secret(tmp_path: Path) -> None:
    base = dict(_env_file=None, profile="production", data_dir=tmp_path)
    with pytest.raises(ValidationError, match="HULLSCAN_DATABASE_URL"):
        Settings(**base, broker_url="redis://x", secret_key="s")  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="refuses SQLite"):
        Settings(**base, database_url="sqlite:///x.db", broker_url="redis://x",  # type: ignore[arg-type]
                 secret_key="s")
    with pytest.raises(ValidationError, match="SECRET_KEY"):
        Settings(**base, database_url="postgresql://h/db", broker_url="redis://x")  # type: ignore[arg-type]
    s = Settings(**base, database_url="postgresql://h/db",  # type: ignore[arg-type]
                 broker_url="redis://r:6379/3", secret_key="s3cret")
    assert s.storage == "s3" and s.broker_is_redis and s.events_url == "redis://r:6379/3"
    assert s.webhook_allow_private is False and s.requeue_after_s == 900.0
