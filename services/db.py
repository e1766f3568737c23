"""Engines, sessions and migrations.

SQLite (embedded profile) is shared by the API and the worker processes: WAL mode, a
busy timeout, and ``BEGIN IMMEDIATE`` for write transactions so two writers queue
for the lock instead of failing with "database is locked" when a read transaction
tries to upgrade. PostgreSQL uses row locks (``SELECT ... FOR UPDATE``) where a
transition must not race.

Migrations (Alembic, ``services/migrations``) are applied by :func:`migrate` at the
start of the API and of each worker; concurrent starts serialise on an advisory lock
(PostgreSQL) or a file lock (SQLite).
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from sqlalchemy import Engine, create_engine, event, text
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

MIGRATIONS_DIR = Path(__file__).resolve().parent / "migrations"

_engines: dict[str, Engine] = {}
_factories: dict[str, sessionmaker[Session]] = {}
_lock = threading.Lock()
_pid = os.getpid()


def get_engine(url: str) -> Engine:
    """One engine per URL and process (re-created after a fork, see :func:`dispose_all`)."""
    global _pid
    if os.getpid() != _pid:  # a forked child must not share the parent's connections
        _pid = os.getpid()
        for inherited in _engines.values():
            inherited.dispose(close=False)
        _engines.clear()
        _factories.clear()
    with _lock:
        eng = _engines.get(url)
        if eng is None:
            eng = _make_engine(url)
            _engines[url] = eng
        return eng


def _make_engine(url: str) -> Engine:
    u = make_url(url)
    if u.get_backend_name() == "sqlite":
        if u.database and u.database != ":memory:":
            Path(u.database).parent.mkdir(parents=True, exist_ok=True)
        eng = create_engine(url, connect_args={"timeout": 60, "check_same_thread": False},
                            pool_size=10, max_overflow=40)

        @event.listens_for(eng, "connect")
        def _connect(dbapi_conn: Any, _rec: Any) -> None:
            dbapi_conn.isolation_level = None  # we issue BEGIN ourselves
            cur = dbapi_conn.cursor()
            cur.execute("PRAGMA journal_mode=WAL")
            cur.execute("PRAGMA synchronous=NORMAL")
            cur.execute("PRAGMA foreign_keys=ON")
            cur.execute("PRAGMA busy_timeout=60000")
            cur.close()

        @event.listens_for(eng, "begin")
        def _begin(conn: Any) -> None:
            immediate = conn.get_execution_options().get("sqlite_immediate", False)
            conn.exec_driver_sql("BEGIN IMMEDIATE" if immediate else "BEGIN")

        return eng
    return create_engine(url, pool_pre_ping=True, pool_size=10, max_overflow=40)


def dispose_all() -> None:
    """Drop inherited connections after ``fork`` (Celery's prefork children)."""
    with _lock:
        for eng in _engines.values():
            eng.dispose(close=False)
        _engines.clear()


def session_factory(url: str) -> sessionmaker[Session]:
    f = _factories.get(url)
    if f is None or f.kw.get("bind") is not get_engine(url):
        f = sessionmaker(bind=get_engine(url), expire_on_commit=False)
        _factories[url] = f
    return f


@contextlib.contextmanager
def session_scope(url: str, write: bool = False) -> Iterator[Session]:
    """A session committed on success, rolled back on error.

    ``write=True`` takes SQLite's write lock at the start of the transaction
    (``BEGIN IMMEDIATE``); on PostgreSQL it changes nothing.
    """
    s = session_factory(url)()
    try:
        if write and s.get_bind().dialect.name == "sqlite":
            s.connection(execution_options={"sqlite_immediate": True})
        yield s
        s.commit()
    except BaseException:
        s.rollback()
        raise
    finally:
        s.close()


def is_postgres(url: str) -> bool:
    return make_url(url).get_backend_name() == "postgresql"


def alembic_config(url: str) -> Any:
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS_DIR))
    cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    return cfg


def migrate(url: str) -> None:
    """Apply every Alembic migration (idempotent; safe with concurrent starts)."""
    from alembic import command

    u = make_url(url)
    if u.get_backend_name() == "sqlite":
        db = u.database or ""
        lock_path = Path(db + ".migrate.lock") if db and db != ":memory:" else None
        if lock_path is None:
            command.upgrade(alembic_config(url), "head")
            return
        lock_path.parent.mkdir(parents=True, exist_ok=True)
        with open(lock_path, "a") as lf:
            fcntl.flock(lf, fcntl.LOCK_EX)
            try:
                command.upgrade(alembic_config(url), "head")
            finally:
                fcntl.flock(lf, fcntl.LOCK_UN)
        return
    eng = get_engine(url)
    with eng.connect() as conn:
        conn.execute(text("SELECT pg_advisory_lock(727274)"))
        try:
            cfg = alembic_config(url)
            cfg.attributes["connection"] = conn
            command.upgrade(cfg, "head")
            conn.commit()
        finally:
            conn.execute(text("SELECT pg_advisory_unlock(727274)"))
            conn.commit()


def check(url: str) -> None:
    """Raise if the database does not answer (``/readyz``)."""
    with get_engine(url).connect() as conn:
        conn.execute(text("SELECT 1"))
