"""The web page: ``GET /`` (the single-page app) and ``GET /static/{name}`` (its
assets, built from ``web/`` into ``api/static`` and committed, so serving the page
needs no npm). Not part of the OpenAPI schema; no authentication (the page asks for
an API key and sends it as a Bearer token to ``/v1``)."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter
from fastapi.responses import FileResponse, Response

from services.errors import NotFound

STATIC = Path(__file__).resolve().parents[1] / "static"
ASSETS = {"app.js": "text/javascript; charset=utf-8", "app.css": "text/css; charset=utf-8"}
CSP = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; "
       "connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'")

router = APIRouter(include_in_schema=False)


@router.get("/")
def index() -> Response:
    page = STATIC / "index.html"
    if not page.is_file():
        raise NotFound("the web page is not built (cd web && npm ci && npm run build)")
    return FileResponse(page, media_type="text/html; charset=utf-8", headers={
        "Cache-Control": "no-cache", "Content-Security-Policy": CSP,
        "X-Content-Type-Options": "nosniff", "Referrer-Policy": "no-referrer"})


@router.get("/static/{name}")
def asset(name: str) -> Response:
    media = ASSETS.get(name)
    path = STATIC / name
    if media is None or not path.is_file():
        raise NotFound(f"no static file {name!r}")
    # the page links assets with ?v=<content hash>: a new build is a new URL
    return FileResponse(path, media_type=media, headers={
        "Cache-Control": "public, max-age=31536000, immutable",
        "X-Content-Type-Options": "nosniff"})
