"""The client's exception tree (kept apart from ``recon_core.errors``: the client
needs only httpx, not the geometry stack)::

    ClientError              base of everything hullscan.client raises on purpose
    ├── ApiError             the service answered 4xx/5xx: status, code, message, offset
    ├── TransferError        a file changed, or a transfer kept failing after retries
    └── WaitTimeout          a job was not finished within the caller's timeout
"""

from __future__ import annotations

from typing import Any

import httpx


class ClientError(Exception):
    """Base class of the client's errors."""


class ApiError(ClientError):
    """An error answer of the API: the HTTP status and the body's stable ``code``."""

    def __init__(self, status: int, code: str, message: str, *, offset: int | None = None,
                 detail: Any = None) -> None:
        self.status, self.code, self.message = status, code, message
        self.offset, self.detail = offset, detail
        super().__init__(f"HTTP {status} {code}: {message}")


class TransferError(ClientError):
    """An upload or download could not be completed (the message names the file)."""


class WaitTimeout(ClientError):
    """The job did not reach a terminal state in time; ``job`` is its last state."""

    def __init__(self, message: str, job: Any = None) -> None:
        self.job = job
        super().__init__(message)


def response_body(r: httpx.Response) -> dict[str, Any]:
    """The JSON object of an answer ({} if it is not one)."""
    try:
        r.read()
        b = r.json()
        return b if isinstance(b, dict) else {}
    except (ValueError, httpx.ResponseNotRead):
        return {}


def api_error(r: httpx.Response) -> ApiError:
    """The :class:`ApiError` of an error answer (its body's ``code`` and ``message``)."""
    b = response_body(r)
    return ApiError(r.status_code, str(b.get("code") or f"http_{r.status_code}"),
                    str(b.get("message") or r.reason_phrase or "error"),
                    offset=b.get("offset"), detail=b.get("detail"))
