"""The committed web bundle (``api/static``): built from the current sources, small,
self-hosted, and served by the API at ``/`` and ``/static`` (no browser needed)."""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

REPO = Path(__file__).resolve().parents[2]
WEB, STATIC = REPO / "web", REPO / "api" / "static"


def sha(p: Path) -> str:
    return hashlib.sha256(p.read_bytes()).hexdigest()


def test_bundle_matches_sources() -> None:
    """build.json records the sources it was built from: they must be today's."""
    info = json.loads((STATIC / "build.json").read_text())
    now = {f"src/{p.name}": sha(p) for p in sorted((WEB / "src").iterdir())}
    now["package-lock.json"] = sha(WEB / "package-lock.json")
    assert info["sources"] == now, "api/static is stale: cd web && npm ci && npm run build"
    for name, digest in info["outputs"].items():
        assert sha(STATIC / name) == digest, name


def test_bundle_small_and_self_hosted() -> None:
    page = (STATIC / "index.html").read_text()
    js, css = STATIC / "app.js", STATIC / "app.css"
    assert f"/static/app.js?v={sha(js)[:12]}" in page
    assert f"/static/app.css?v={sha(css)[:12]}" in page
    refs = re.findall(r'(?:src|href)="([^"]+)"', page)
    assert refs and all(r.startswith("/static/") for r in refs), refs
    assert sum(p.stat().st_size for p in (js, css, STATIC / "index.html")) < 2 << 20
    text = js.read_text()
    assert "sourceMappingURL" not in text
    assert not re.search(r"""import\s*\(?\s*["']https?:""", text)  # nothing loaded from a CDN
    assert not re.search(r"""from\s*["']https?:""", text)
    lock = json.loads((WEB / "package-lock.json").read_text())
    three = lock["packages"]["node_modules/three"]
    assert three["integrity"].startswith("sha512-")  # pinned by hash, from the npm registry
    assert three.get("resolved", "https://registry.npmjs.org/").startswith(
        "https://registry.npmjs.org/")


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
def test_sha256_in_node() -> None:
    r = subprocess.run(["node", "--test", "web/test/"], cwd=REPO, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.skipif(shutil.which("node") is None or not (WEB / "node_modules" / "esbuild").is_dir(),
                    reason="node or web/node_modules missing (cd web && npm ci)")
def test_rebuild_is_identical() -> None:
    r = subprocess.run(["node", "build.mjs", "--check"], cwd=WEB, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.fixture
def client(tmp_path: Path) -> Iterator[Any]:
    from fastapi.testclient import TestClient

    from api.main import create_app
    from services.settings import Settings

    settings = Settings(_env_file=None, data_dir=tmp_path)  # type: ignore[call-arg]
    with TestClient(create_app(settings)) as c:
        yield c


@pytest.mark.filterwarnings("ignore::starlette.exceptions.StarletteDeprecationWarning")
def test_served_by_the_api(client: Any) -> None:
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    csp = r.headers["content-security-policy"]
    assert "script-src 'self'" in csp and "connect-src 'self'" in csp
    assert r.text == (STATIC / "index.html").read_text()
    r = client.get("/static/app.js")
    assert r.status_code == 200 and r.content == (STATIC / "app.js").read_bytes()
    assert r.headers["content-type"].startswith("text/javascript")
    assert "immutable" in r.headers["cache-control"]
    assert client.get("/static/app.css").headers["content-type"].startswith("text/css")
    for bad in ("/static/build.json", "/static/..%2fmain.py", "/static/nope.js"):
        assert client.get(bad).status_code == 404, bad
    assert "/" not in client.get("/openapi.json").json()["paths"]
