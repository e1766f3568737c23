"""Job change notifications for the event stream.

The database is the source of truth; a notification only wakes up the API's
``/v1/jobs/{id}/events`` streams so they re-read the job at once instead of at their
next poll. With Redis configured (``events_url``) notifications are Redis pub/sub
messages on ``<redis_prefix>:job:<id>``; without it (embedded profile) the streams
poll the database and :func:`publish` does nothing.
"""

from __future__ import annotations

import json
import logging
import threading
from typing import Any

from .settings import Settings

log = logging.getLogger("hullscan.events")

_clients: dict[str, Any] = {}
_lock = threading.Lock()


def channel(settings: Settings, job_id: str) -> str:
    return f"{settings.redis_prefix}:job:{job_id}"


def _client(url: str) -> Any:
    import redis

    with _lock:
        c = _clients.get(url)
        if c is None:
            c = redis.Redis.from_url(url, socket_timeout=2, socket_connect_timeout=2)
            _clients[url] = c
        return c


def publish(settings: Settings, job_id: str, payload: dict[str, Any]) -> None:
    """Best effort: a lost notification only delays a stream until its next poll."""
    if not settings.events_url:
        return
    try:
        _client(settings.events_url).publish(channel(settings, job_id), json.dumps(payload))
    except Exception as e:  # noqa: BLE001 - notifications are advisory
        log.debug("event publish failed: %s", e)
