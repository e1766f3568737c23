"""API keys: ``hs_<key_id>_<secret>``, stored as an HMAC-SHA256 of the whole key.

``key_id`` (12 hex characters) finds the row; the HMAC (keyed with the service's
``secret_key``) is compared in constant time. The plaintext is shown once, by
:func:`create_key`; the CLI (``hullscan keys create|list|revoke``) calls these
functions.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import hmac
import secrets
from dataclasses import dataclass

from sqlalchemy import select
from sqlalchemy.orm import Session

from .db import migrate, session_scope
from .models import ApiKey, Tenant, utcnow
from .settings import Settings, get_settings

KEY_PREFIX = "hs_"


@dataclass(frozen=True)
class KeyInfo:
    key_id: str
    tenant: str
    label: str
    created_at: dt.datetime
    revoked_at: dt.datetime | None
    last_used_at: dt.datetime | None


def hash_key(settings: Settings, key: str) -> str:
    return hmac.new(settings.secret_key.get_secret_value().encode(), key.encode(),
                    hashlib.sha256).hexdigest()


def get_or_create_tenant(session: Session, name: str) -> Tenant:
    t = session.scalar(select(Tenant).where(Tenant.name == name))
    if t is None:
        t = Tenant(name=name, webhook_secret=secrets.token_hex(32))
        session.add(t)
        session.flush()
    return t


def create_key(tenant_name: str, label: str = "", settings: Settings | None = None) -> str:
    """Create an API key for a tenant (created if new); returns the plaintext key once."""
    settings = settings or get_settings()
    name = tenant_name.strip()
    if not name or len(name) > 200:
        raise ValueError("tenant name must be 1..200 characters")
    if settings.run_migrations:
        migrate(str(settings.database_url))
    key_id = secrets.token_hex(6)
    key = f"{KEY_PREFIX}{key_id}_{secrets.token_urlsafe(32)}"
    with session_scope(str(settings.database_url), write=True) as s:
        t = get_or_create_tenant(s, name)
        s.add(ApiKey(tenant_id=t.id, key_id=key_id, key_hash=hash_key(settings, key),
                     label=label))
    return key


def list_keys(tenant_name: str | None = None, settings: Settings | None = None) -> list[KeyInfo]:
    settings = settings or get_settings()
    with session_scope(str(settings.database_url)) as s:
        q = select(ApiKey, Tenant.name).join(Tenant).order_by(ApiKey.created_at)
        if tenant_name is not None:
            q = q.where(Tenant.name == tenant_name)
        return [KeyInfo(k.key_id, tn, k.label, k.created_at, k.revoked_at, k.last_used_at)
                for k, tn in s.execute(q)]


def revoke_key(key_id: str, settings: Settings | None = None) -> bool:
    """Revoke a key by its id (the part after ``hs_``) or its plaintext; True if found."""
    settings = settings or get_settings()
    if key_id.startswith(KEY_PREFIX):
        key_id = key_id[len(KEY_PREFIX):].split("_", 1)[0]
    with session_scope(str(settings.database_url), write=True) as s:
        k = s.scalar(select(ApiKey).where(ApiKey.key_id == key_id))
        if k is None:
            return False
        if k.revoked_at is None:
            k.revoked_at = utcnow()
        return True


def webhook_secret(tenant_name: str, settings: Settings | None = None) -> str:
    """The secret a tenant's webhooks are signed with (HMAC-SHA256)."""
    settings = settings or get_settings()
    with session_scope(str(settings.database_url)) as s:
        t = s.scalar(select(Tenant).where(Tenant.name == tenant_name))
        if t is None:
            raise KeyError(tenant_name)
        return t.webhook_secret


def authenticate(session: Session, settings: Settings, key: str) -> Tenant | None:
    """The tenant of a valid, unrevoked key, else None (constant-time comparison)."""
    if not key.startswith(KEY_PREFIX) or len(key) > 200:
        return None
    key_id = key[len(KEY_PREFIX):].split("_", 1)[0]
    row = session.execute(select(ApiKey, Tenant).join(Tenant).where(
        ApiKey.key_id == key_id)).first()
    expected = row[0].key_hash if row else hash_key(settings, "x")
    ok = hmac.compare_digest(expected, hash_key(settings, key))
    if row is None or not ok or row[0].revoked_at is not None:
        return None
    return row[1]
