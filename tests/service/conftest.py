"""Fixtures of the service tests.

Every session gets its own PostgreSQL database (``hullscan_test_<random>``, dropped
at the end), its own Redis database number, queue name and key prefix, and every
test its own SQLite files and storage root under ``tmp_path``; parallel runs and a
developer's own service do not collide.
"""

from __future__ import annotations

import os
import random
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from services.settings import Settings

from .helpers import moto_server

PG_ADMIN = os.environ.get("HULLSCAN_TEST_PG", "postgresql+psycopg2://postgres@127.0.0.1:5432/test")
REDIS = os.environ.get("HULLSCAN_TEST_REDIS", "redis://127.0.0.1:6379")
SESSION = uuid.uuid4().hex[:8]


def pytest_configure(config: pytest.Config) -> None:
    # starlette's TestClient prefers the httpx2 package; httpx works the same for us
    config.addinivalue_line(
        "filterwarnings", "ignore::starlette.exceptions.StarletteDeprecationWarning")


def _pg_available() -> str | None:
    import sqlalchemy as sa

    try:
        eng = sa.create_engine(PG_ADMIN, isolation_level="AUTOCOMMIT")
        with eng.connect() as c:
            c.execute(sa.text("SELECT 1"))
        eng.dispose()
        return None
    except Exception as e:  # noqa: BLE001
        return f"PostgreSQL not reachable at {PG_ADMIN}: {e}"


@pytest.fixture(scope="session")
def pg_url() -> Iterator[str]:
    """A fresh PostgreSQL database for this session."""
    import sqlalchemy as sa

    why = _pg_available()
    if why:
        pytest.skip(why + " (.ci/run starts it)")
    name = f"hullscan_test_{SESSION}"
    admin = sa.create_engine(PG_ADMIN, isolation_level="AUTOCOMMIT")
    with admin.connect() as c:
        c.execute(sa.text(f'CREATE DATABASE "{name}"'))
    url = PG_ADMIN.rsplit("/", 1)[0] + "/" + name
    try:
        yield url
    finally:
        from services.db import _engines

        for u in [u for u in _engines if u == url]:
            _engines.pop(u).dispose()
        with admin.connect() as c:
            c.execute(sa.text("SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
                              "WHERE datname = :n AND pid <> pg_backend_pid()"), {"n": name})
            c.execute(sa.text(f'DROP DATABASE IF EXISTS "{name}"'))
        admin.dispose()


@pytest.fixture
def fresh_pg(pg_url: str) -> Iterator[str]:
    """A PostgreSQL database of its own for one test (dropped after it)."""
    import sqlalchemy as sa

    name = f"hullscan_test_{SESSION}_{uuid.uuid4().hex[:6]}"
    admin = sa.create_engine(PG_ADMIN, isolation_level="AUTOCOMMIT")
    with admin.connect() as c:
        c.execute(sa.text(f'CREATE DATABASE "{name}"'))
    url = PG_ADMIN.rsplit("/", 1)[0] + "/" + name
    try:
        yield url
    finally:
        from services.db import _engines

        if url in _engines:
            _engines.pop(url).dispose()
        with admin.connect() as c:
            c.execute(sa.text("SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
                              "WHERE datname = :n AND pid <> pg_backend_pid()"), {"n": name})
            c.execute(sa.text(f'DROP DATABASE IF EXISTS "{name}"'))
        admin.dispose()


@pytest.fixture(scope="session")
def redis_url() -> str:
    import redis

    db = random.Random(SESSION).randint(2, 15)
    url = f"{REDIS}/{db}"
    try:
        redis.Redis.from_url(url, socket_connect_timeout=2).ping()
    except Exception as e:  # noqa: BLE001
        pytest.skip(f"Redis not reachable at {REDIS}: {e} (.ci/run starts it)")
    return url


@pytest.fixture(scope="session")
def s3_endpoint(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    log = tmp_path_factory.mktemp("moto") / "moto.log"
    with moto_server(log) as url:
        yield url


@pytest.fixture(scope="session")
def propeller_scans(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    """Five simulated scanner stations round a propeller, 5 000 points each (PLY)."""
    from hullscan.samples import simulate_sample

    out = tmp_path_factory.mktemp("propeller")
    return simulate_sample("propeller", out, n_views=5, points_per_view=5_000, seed=0)


@pytest.fixture(scope="session")
def big_xyz() -> bytes:
    """Two million points as text (x y z per line): reading it takes seconds, long
    enough to kill, cancel or time out a worker in the middle of it."""
    import numpy as np

    rng = np.random.default_rng(42)
    p = rng.normal(scale=200.0, size=(2_000_000, 3))
    return "\n".join(f"{a:.4f} {b:.4f} {c:.4f}" for a, b, c in p).encode() + b"\n"


@pytest.fixture(scope="session")
def direct_reference(tmp_path_factory: pytest.TempPathFactory,
                     propeller_scans: list[Path]) -> Any:
    """``ref(params) -> workspace``: recon_core run directly on the propeller scans,
    once per parameter set in the session (the e2e runs of both profiles share it)."""
    import json

    from .test_runner import direct_run

    cache: dict[str, Path] = {}

    def ref(params: dict[str, Any]) -> Path:
        from recon_core.params import PipelineParams

        k = json.dumps(PipelineParams.model_validate(params).model_dump(mode="json"),
                       sort_keys=True)
        if k not in cache:
            cache[k] = direct_run(propeller_scans, params, tmp_path_factory.mktemp("direct"))
        return cache[k]

    return ref


FAST = dict(lease_s=8.0, heartbeat_s=1.0, reconcile_interval_s=1.0, requeue_after_s=120.0,
            progress_interval_s=0.2, webhook_backoff_s=0.2, webhook_timeout_s=5.0,
            webhook_allow_private=True)  # the tests' webhook receivers are on loopback


def make_settings(tmp: Path, profile: str = "embedded", *, pg: str | None = None,
                  redis: str | None = None, s3: str | None = None, **over: Any) -> Settings:
    tag = uuid.uuid4().hex[:8]
    kw: dict[str, Any] = dict(FAST, data_dir=tmp, queue=f"hs-test-{tag}",
                              redis_prefix=f"hs-test-{tag}")
    if profile == "production":
        kw.update(profile="production", database_url=pg, broker_url=redis,
                  secret_key=f"test-secret-{tag}",
                  storage="s3" if s3 else "local", storage_root=tmp / "storage")
        if s3:
            kw.update(s3_endpoint_url=s3, s3_bucket=f"hs-test-{tag}", s3_access_key_id="test",
                      s3_secret_access_key="test", worker_cache_dir=tmp / "cache")
    kw.update(over)
    return Settings(_env_file=None, **kw)  # type: ignore[call-arg]


@pytest.fixture(scope="session")
def sqlite_template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A migrated SQLite database, copied into each test (migrating takes ~1 s)."""
    from services.db import get_engine, migrate

    path = tmp_path_factory.mktemp("template") / "hullscan.db"
    url = f"sqlite:///{path}"
    migrate(url)
    get_engine(url).dispose()
    return path


@pytest.fixture
def settings(tmp_path: Path, sqlite_template: Path) -> Settings:
    import shutil

    shutil.copyfile(sqlite_template, tmp_path / "hullscan.db")
    return make_settings(tmp_path)


@pytest.fixture
def client(settings: Settings) -> Iterator[Any]:
    from fastapi.testclient import TestClient

    from api.main import create_app

    with TestClient(create_app(settings)) as c:
        yield c


@pytest.fixture
def key(settings: Settings, client: Any) -> str:
    from services.keys import create_key

    return create_key("acme", settings=settings)


@pytest.fixture
def other_key(settings: Settings, client: Any) -> str:
    from services.keys import create_key

    return create_key("globex", settings=settings)


@pytest.fixture
def live(settings: Settings) -> Iterator[str]:
    """The API served by uvicorn in a thread of this process: its base URL."""
    import threading
    import time

    import uvicorn

    from api.main import create_app

    from .helpers import free_port

    port = free_port()
    server = uvicorn.Server(uvicorn.Config(create_app(settings), host="127.0.0.1", port=port,
                                           log_level="warning", access_log=False))
    th = threading.Thread(target=server.run, daemon=True)
    th.start()
    t0 = time.monotonic()
    while not server.started:
        if time.monotonic() - t0 > 20 or not th.is_alive():
            raise RuntimeError("uvicorn did not start")
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        th.join(10)
