"""Signed webhooks: a job's ``callback_url`` is POSTed on completion and on failure.

Each request carries::

    X-Hullscan-Event: job.succeeded | job.failed
    X-Hullscan-Delivery: <delivery id>      (the same on every retry: deduplicate on it)
    X-Hullscan-Timestamp: <unix seconds>
    X-Hullscan-Signature: sha256=<hex HMAC-SHA256(secret, "<timestamp>.<body>")>

where ``secret`` is the tenant's webhook secret (``GET /v1/tenant``). A 2xx answer
delivers it; anything else (or no answer within ``webhook_timeout_s``) is retried
after ``webhook_backoff_s * 2**(attempt-1)`` seconds, up to ``webhook_max_attempts``.
Every attempt is appended to the delivery's ``log``.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import hmac
import ipaddress
import json
import socket
import time
from typing import Any
from urllib.parse import urlsplit

from sqlalchemy import select
from sqlalchemy.orm import Session

from .db import session_scope
from .models import Job, Tenant, WebhookDelivery, utcnow
from .settings import Settings


def sign(secret: str, timestamp: int, body: bytes) -> str:
    mac = hmac.new(secret.encode(), f"{timestamp}.".encode() + body, hashlib.sha256)
    return "sha256=" + mac.hexdigest()


def verify(secret: str, timestamp: int, body: bytes, signature: str,
           tolerance_s: float = 300.0, now: float | None = None) -> bool:
    """What a receiver does: constant-time comparison and a freshness window."""
    now = time.time() if now is None else now
    if abs(now - timestamp) > tolerance_s:
        return False
    return hmac.compare_digest(sign(secret, timestamp, body), signature)


def validate_callback_url(url: str, allow_private: bool) -> str:
    """http(s) with a host; loopback/private targets only if allowed (SSRF guard)."""
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise ValueError("callback_url must be an http or https URL with a host")
    if len(url) > 2048:
        raise ValueError("callback_url is longer than 2048 characters")
    if not allow_private:
        try:
            infos = socket.getaddrinfo(parts.hostname, None)
        except OSError as e:
            raise ValueError(f"callback_url host {parts.hostname!r} does not resolve") from e
        for info in infos:
            ip = ipaddress.ip_address(info[4][0])
            if ip.is_private or ip.is_loopback or ip.is_link_local or ip.is_reserved:
                raise ValueError("callback_url points at a private or loopback address")
    return url


def claim_delivery(s: Session, delivery_id: str, lease_s: float) -> WebhookDelivery | None:
    now = utcnow()
    d = s.get(WebhookDelivery, delivery_id, with_for_update=True)
    if d is None or d.status != "pending":
        return None
    if d.lease_until is not None and d.lease_until > now:
        return None
    d.lease_until = now + dt.timedelta(seconds=lease_s)
    return d


def deliver(settings: Settings, delivery_id: str) -> float | None:
    """One attempt. Returns the delay before the next attempt, or None if finished."""
    import httpx

    url = str(settings.database_url)
    with session_scope(url, write=True) as s:
        d = claim_delivery(s, delivery_id, settings.webhook_timeout_s + 30)
        if d is None:
            return None
        secret = s.scalar(select(Tenant.webhook_secret).join(Job, Job.tenant_id == Tenant.id)
                          .where(Job.id == d.job_id))
        body = json.dumps(d.payload, sort_keys=True).encode()
        target, event, attempt = d.url, d.event, d.attempts + 1
    ts = int(time.time())
    headers = {"Content-Type": "application/json", "User-Agent": "hullscan-webhooks/1",
               "X-Hullscan-Event": event, "X-Hullscan-Delivery": delivery_id,
               "X-Hullscan-Timestamp": str(ts),
               "X-Hullscan-Signature": sign(secret or "", ts, body)}
    entry: dict[str, Any] = {"attempt": attempt, "at": utcnow().isoformat()}
    t0 = time.perf_counter()
    refused = False
    try:  # again at delivery time: the name may resolve elsewhere by now
        validate_callback_url(target, bool(settings.webhook_allow_private))
        r = httpx.post(target, content=body, headers=headers,
                       timeout=settings.webhook_timeout_s, follow_redirects=False)
        entry["status_code"] = r.status_code
        ok = 200 <= r.status_code < 300
    except ValueError as e:
        entry["error"] = f"refused: {e}"[:500]
        ok, refused = False, True
    except httpx.HTTPError as e:
        entry["error"] = f"{type(e).__name__}: {e}"[:500]
        ok = False
    entry["ms"] = round((time.perf_counter() - t0) * 1000, 1)
    with session_scope(url, write=True) as s:
        d = s.get(WebhookDelivery, delivery_id, with_for_update=True)
        if d is None:
            return None
        d.attempts = attempt
        d.log = [*list(d.log or []), entry]
        d.lease_until = None
        if ok:
            d.status = "delivered"
            d.delivered_at = utcnow()
            return None
        if refused or attempt >= settings.webhook_max_attempts:
            d.status = "failed"
            return None
        delay = settings.webhook_backoff_s * 2 ** (attempt - 1)
        d.next_attempt_at = utcnow() + dt.timedelta(seconds=delay)
        return delay


def pending_for_job(s: Session, job_id: str) -> list[str]:
    return list(s.scalars(select(WebhookDelivery.id).where(
        WebhookDelivery.job_id == job_id, WebhookDelivery.status == "pending",
        WebhookDelivery.attempts == 0)))
