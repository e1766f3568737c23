"""Fixtures of the browser tests: Debian's Chromium driven by Playwright (headless,
WebGL through SwiftShader), a full embedded service (``hullscan serve``), and an
API without a worker (its jobs stay queued: cancel and restart are deterministic)."""

from __future__ import annotations

import shutil
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.e2e.embedded import EmbeddedService, free_port

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]


@pytest.fixture(scope="session")
def browser() -> Iterator[Any]:
    if not Path(CHROMIUM).exists():
        pytest.skip("no Chromium: apt-get install chromium (scripts/setup --browser)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install playwright)")
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        try:
            yield b
        finally:
            b.close()


@pytest.fixture
def page(browser: Any) -> Iterator[Any]:
    ctx = browser.new_context(viewport={"width": 1280, "height": 1000}, accept_downloads=True)
    pg = ctx.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.errors = errors
    try:
        yield pg
    finally:
        ctx.close()


@pytest.fixture(scope="module")
def svc(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedService]:
    with EmbeddedService(tmp_path_factory.mktemp("websvc")) as s:
        yield s


class ApiOnly:
    """The API served by uvicorn in a thread of this process, with no worker."""

    def __init__(self, tmp: Path) -> None:
        from services.keys import create_key
        from services.settings import Settings

        self.settings = Settings(_env_file=None, data_dir=tmp)  # type: ignore[call-arg]
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.key = create_key("acme", settings=self.settings)


@pytest.fixture(scope="module")
def api_only(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ApiOnly]:
    import uvicorn

    from api.main import create_app

    a = ApiOnly(tmp_path_factory.mktemp("apionly"))
    server = uvicorn.Server(uvicorn.Config(create_app(a.settings), host="127.0.0.1",
                                           port=a.port, log_level="warning", access_log=False))
    th = threading.Thread(target=server.run, daemon=True)
    th.start()
    t0 = time.monotonic()
    while not server.started:
        if time.monotonic() - t0 > 30 or not th.is_alive():
            raise RuntimeError("uvicorn did not start")
        time.sleep(0.05)
    try:
        yield a
    finally:
        server.should_exit = True
        th.join(10)
