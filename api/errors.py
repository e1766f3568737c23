"""Error responses: every error is ``{"code", "message", "detail", ...}`` with a real status."""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from services.errors import ServiceError, is_transient

from .schemas import ErrorPublic

log = logging.getLogger("hullscan.api")

ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    code: {"model": ErrorPublic, "description": desc} for code, desc in {
        400: "malformed request", 401: "missing or invalid API key",
        404: "not found (or another tenant's)", 409: "conflicts with the current state",
        411: "Content-Length required", 413: "too large", 415: "unsupported scan format",
        422: "invalid input",
    }.items()}


def error_response(status: int, code: str, message: str, headers: dict[str, str] | None = None,
                   **extra: Any) -> JSONResponse:
    body = {"code": code, "message": message, "detail": message}
    body.update({k: v for k, v in extra.items() if v is not None})
    return JSONResponse(body, status_code=status, headers=headers)


def install(app: FastAPI) -> None:
    @app.exception_handler(ServiceError)
    async def _service(_: Request, e: ServiceError) -> JSONResponse:
        headers = dict(e.headers)
        if e.status == 401:
            headers["WWW-Authenticate"] = "Bearer"
        if e.extra.get("offset") is not None:
            headers["Upload-Offset"] = str(e.extra["offset"])
        return error_response(e.status, e.code, e.message, headers, **e.extra)

    @app.exception_handler(RequestValidationError)
    async def _validation(_: Request, e: RequestValidationError) -> JSONResponse:
        errs = [{"loc": list(x.get("loc", ())), "msg": str(x.get("msg", "")),
                 "type": str(x.get("type", ""))} for x in e.errors()]
        first = errs[0] if errs else {"loc": [], "msg": "invalid request"}
        where = ".".join(str(p) for p in first["loc"])
        return error_response(422, "invalid_request", f"{where}: {first['msg']}", errors=errs)

    @app.exception_handler(StarletteHTTPException)
    async def _http(_: Request, e: StarletteHTTPException) -> JSONResponse:
        code = {404: "not_found", 405: "method_not_allowed"}.get(e.status_code, "http_error")
        return error_response(e.status_code, code, str(e.detail),
                              dict(e.headers) if e.headers else None)

    @app.exception_handler(Exception)
    async def _internal(_: Request, e: Exception) -> JSONResponse:
        if is_transient(e):  # the database or the storage did not answer: try again
            log.warning("dependency unavailable: %s: %s", type(e).__name__, e)
            return error_response(503, "unavailable", "a backing service did not answer; "
                                  "retry shortly", {"Retry-After": "5"})
        log.exception("unhandled error")
        return error_response(500, "internal_error", f"internal error: {type(e).__name__}")
