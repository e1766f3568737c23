"""Errors of the service layer, each with the HTTP status and code the API answers.

Raised by :mod:`services.uploads` and :mod:`services.jobs`; the API's exception
handler turns them into ``{"code": ..., "message": ..., "detail": ...}`` responses.
"""

from __future__ import annotations

from typing import Any


class ServiceError(Exception):
    status = 400
    code = "bad_request"

    def __init__(self, message: str, *, code: str | None = None,
                 headers: dict[str, str] | None = None, **extra: Any) -> None:
        super().__init__(message)
        self.message = message
        if code:
            self.code = code
        self.headers = headers or {}
        self.extra = extra


class BadRequest(ServiceError):
    status, code = 400, "bad_request"


class NotFound(ServiceError):
    status, code = 404, "not_found"


class Conflict(ServiceError):
    status, code = 409, "conflict"


class TooLarge(ServiceError):
    status, code = 413, "too_large"


class UnsupportedFormat(ServiceError):
    status, code = 415, "unsupported_format"


class LengthRequired(ServiceError):
    status, code = 411, "length_required"


class RangeNotSatisfiable(ServiceError):
    status, code = 416, "range_not_satisfiable"


class Invalid(ServiceError):
    status, code = 422, "invalid"


def is_transient(e: BaseException) -> bool:
    """Errors worth retrying: the database, the broker or the storage did not answer."""
    import sqlalchemy.exc as sa_exc

    transient: list[type[BaseException]] = [
        sa_exc.OperationalError, sa_exc.DisconnectionError, sa_exc.TimeoutError,
        ConnectionError, TimeoutError]
    try:
        import botocore.exceptions as bexc

        transient += [bexc.EndpointConnectionError, bexc.ConnectionClosedError,
                      bexc.ReadTimeoutError, bexc.ConnectTimeoutError]
        if isinstance(e, bexc.ClientError):
            code = str(e.response.get("Error", {}).get("Code", ""))
            status = int(e.response.get("ResponseMetadata", {}).get("HTTPStatusCode", 0))
            return status >= 500 or code in ("SlowDown", "RequestTimeout", "InternalError")
    except ImportError:
        pass
    try:
        import redis.exceptions as rexc

        transient += [rexc.ConnectionError, rexc.TimeoutError]
    except ImportError:
        pass
    import kombu.exceptions

    transient.append(kombu.exceptions.OperationalError)
    return isinstance(e, tuple(transient))
