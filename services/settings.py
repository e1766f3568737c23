"""Service settings: one pydantic-settings class, two profiles.

Every field is read from an environment variable ``HULLSCAN_<FIELD>`` (or a ``.env``
file in the working directory). Two profiles:

``embedded`` (default)
    one machine, nothing to install beyond ``pip``: SQLite in ``data_dir``, a local
    artifact directory, Celery on kombu's SQLAlchemy/SQLite transport, a worker started
    beside the API by one command (:func:`services.embedded.serve_embedded`).
``production``
    PostgreSQL, Redis, S3-compatible storage (boto3), any number of API replicas and
    workers on any number of hosts. The URLs are required; SQLite and the built-in
    development secret are refused.

Fields left at ``None`` are derived from the profile by :meth:`Settings.resolved`,
so code reads e.g. ``settings.database_url`` and always gets a URL.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Literal

from pydantic import Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

DEV_SECRET = "hullscan-development-secret"

MiB = 1 << 20
GiB = 1 << 30


class Settings(BaseSettings):
    """All service configuration; see the module docstring for the profiles."""

    model_config = SettingsConfigDict(env_prefix="HULLSCAN_", env_file=".env",
                                      env_file_encoding="utf-8", extra="ignore")

    profile: Literal["embedded", "production"] = "embedded"
    data_dir: Path = Field(Path(".hullscan"), description="embedded: database, broker and "
                           "storage live here")

    # ------------------------------------------------------------ backends
    database_url: str | None = Field(None, description="SQLAlchemy URL; embedded default "
                                     "sqlite:///<data_dir>/hullscan.db")
    broker_url: str | None = Field(None, description="Celery broker; embedded default "
                                   "sqla+sqlite:///<data_dir>/broker.db")
    events_url: str | None = Field(None, description="Redis URL for progress pub/sub (SSE "
                                   "wake-ups); default: the broker if it is Redis, else none "
                                   "(the event stream then polls the database)")
    storage: Literal["local", "s3"] | None = None
    storage_root: Path | None = Field(None, description="local storage root; embedded "
                                      "default <data_dir>/storage")
    s3_bucket: str = "hullscan"
    s3_prefix: str = ""
    s3_endpoint_url: str | None = None
    s3_region: str = "us-east-1"
    s3_access_key_id: str | None = None
    s3_secret_access_key: SecretStr | None = None
    s3_create_bucket: bool = Field(True, description="create the bucket at start if missing")
    worker_cache_dir: Path | None = Field(None, description="S3 only: local workspace cache "
                                          "of the worker; default <data_dir>/cache")

    # ------------------------------------------------------------ queue
    queue: str = "hullscan"
    redis_prefix: str = Field("hullscan", description="prefix of the service's own Redis "
                              "keys and channels (broker epoch, events)")
    task_soft_time_limit_s: float = 3600.0
    task_time_limit_s: float = 3900.0
    lease_s: float = Field(45.0, description="a running step whose worker sent no heartbeat "
                           "for this long is handed to another worker")
    heartbeat_s: float = 5.0
    requeue_after_s: float | None = Field(None, description="a queued step not picked up for "
                                          "this long is sent again (its message is presumed "
                                          "lost); default 120 s embedded, 900 s production")
    reconcile_interval_s: float = 5.0
    max_step_attempts: int = Field(4, description="a step whose worker died this many times "
                                   "fails the job (code worker_lost)")
    transient_retries: int = 5
    visibility_timeout_s: float = 7200.0
    progress_interval_s: float = Field(0.5, description="throttle of progress writes")

    # ------------------------------------------------------------ limits
    max_upload_bytes: int = 64 * GiB
    max_inline_bytes: int = Field(256 * MiB, description="largest file in a multipart "
                                  "POST /v1/jobs; larger scans use resumable uploads")
    max_inputs: int = 64
    chunk_max_bytes: int = 512 * MiB
    s3_chunk_min_bytes: int = 5 * MiB
    upload_ttl_h: float = Field(48.0, description="incomplete / unused uploads are removed "
                                "after this many hours")

    # ------------------------------------------------------------ webhooks and keys
    secret_key: SecretStr = Field(SecretStr(DEV_SECRET), description="pepper of API key "
                                  "hashes and webhook secrets; must be set in production")
    webhook_timeout_s: float = 10.0
    webhook_max_attempts: int = 8
    webhook_backoff_s: float = Field(2.0, description="first retry delay; doubles each time")
    webhook_allow_private: bool | None = Field(None, description="allow callback URLs on "
                                               "loopback / private addresses (SSRF guard); "
                                               "default: yes embedded, no production")

    run_migrations: bool = Field(True, description="apply Alembic migrations at start")
    worker_preload: bool = Field(True, description="import the geometry stack in the "
                                 "worker's main process before its pool forks")
    reconcile_in_api: bool = Field(False, description="also run the reconciler in the API")

    @model_validator(mode="after")
    def _resolve(self) -> Settings:
        d = self.data_dir
        if self.profile == "embedded":
            self.database_url = self.database_url or f"sqlite:///{(d / 'hullscan.db').resolve()}"
            self.broker_url = self.broker_url or f"sqla+sqlite:///{(d / 'broker.db').resolve()}"
            self.storage = self.storage or "local"
        else:
            missing = [n for n in ("database_url", "broker_url") if not getattr(self, n)]
            if missing:
                raise ValueError(f"production profile needs HULLSCAN_{missing[0].upper()}")
            if self.database_url and self.database_url.startswith("sqlite"):
                raise ValueError("production profile refuses SQLite; use PostgreSQL")
            if self.secret_key.get_secret_value() == DEV_SECRET:
                raise ValueError("production profile needs HULLSCAN_SECRET_KEY (the "
                                 "development secret is refused)")
            self.storage = self.storage or "s3"
        if self.webhook_allow_private is None:
            self.webhook_allow_private = self.profile == "embedded"
        if self.requeue_after_s is None:
            self.requeue_after_s = 120.0 if self.profile == "embedded" else 900.0
        if self.storage == "local":
            self.storage_root = (self.storage_root or d / "storage").resolve()
        self.worker_cache_dir = (self.worker_cache_dir or d / "cache").resolve()
        if self.events_url is None and self.broker_url and self.broker_url.startswith(
                ("redis://", "rediss://")):
            self.events_url = self.broker_url
        return self

    @property
    def broker_is_redis(self) -> bool:
        return bool(self.broker_url and self.broker_url.startswith(("redis://", "rediss://")))


@functools.lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process-wide settings (read once from the environment)."""
    return Settings()
