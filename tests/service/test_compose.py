"""docker-compose.yml and the Dockerfile (no Docker engine here: parsed and checked),
and the layering rules: the API never imports Open3D, the worker no web framework."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from services.settings import Settings

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def compose() -> dict[str, Any]:
    return yaml.safe_load((REPO / "docker-compose.yml").read_text())  # type: ignore[no-any-return]


def test_services_health_checks_and_dependencies(compose: dict[str, Any]) -> None:
    svc = compose["services"]
    assert set(svc) == {"api", "worker", "redis", "postgres", "minio"}
    for name, s in svc.items():
        hc = s.get("healthcheck")
        assert hc and hc["test"] and hc["test"][0] in ("CMD", "CMD-SHELL"), name
        assert s.get("restart") == "unless-stopped", name
    for name in ("api", "worker"):
        dep = svc[name]["depends_on"]
        for backing in ("postgres", "redis", "minio"):
            assert dep[backing]["condition"] == "service_healthy", (name, backing)
    assert svc["worker"]["depends_on"]["api"]["condition"] == "service_healthy"
    assert svc["api"]["build"]["target"] == "api" and svc["worker"]["build"]["target"] == "worker"


def test_ports_volumes_and_scaling(compose: dict[str, Any]) -> None:
    svc = compose["services"]
    assert "8000:8000" in svc["api"]["ports"]
    assert "ports" not in svc["worker"] and "container_name" not in svc["worker"]  # scalable
    assert svc["worker"]["deploy"]["replicas"] >= 2
    declared = set(compose["volumes"])
    used = {v.split(":")[0] for s in svc.values() for v in s.get("volumes", [])}
    assert used == declared == {"pg-data", "redis-data", "minio-data", "worker-cache"}
    assert "pg-data:/var/lib/postgresql/data" in svc["postgres"]["volumes"]


def test_environment_names_real_settings(compose: dict[str, Any]) -> None:
    fields = {f"HULLSCAN_{n.upper()}" for n in Settings.model_fields}
    for name in ("api", "worker"):
        env = compose["services"][name]["environment"]
        assert env["HULLSCAN_PROFILE"] == "production"
        assert set(env) <= fields, set(env) - fields
        assert env["HULLSCAN_DATABASE_URL"].startswith("postgresql")
        assert env["HULLSCAN_BROKER_URL"] == "redis://redis:6379/0"
        assert env["HULLSCAN_S3_ENDPOINT_URL"] == "http://minio:9000"


def test_dockerfile_targets() -> None:
    text = (REPO / "Dockerfile").read_text()
    stages = {alias: image for image, alias in re.findall(r"^FROM (\S+) AS (\w+)", text, re.M)}
    assert {"base", "api", "worker"} <= set(stages)
    api = text.split("AS api", 1)[1].split("FROM ", 1)[0]
    worker = text.split("AS worker", 1)[1]
    assert '".[service]"' in api and "core" not in api.split("RUN pip", 1)[1].split("\n")[0]
    assert '".[service,core]"' in worker


def _run(code: str) -> str:
    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip()


def test_api_never_imports_the_geometry_stack(tmp_path: Path, shared_data: Path) -> None:
    las = shared_data / "las_laz_samples" / "simple.laz"
    e57 = shared_data / "e57_samples" / "libE57Format-test-data" / "reference" / "bunnyDouble.e57"
    out = _run(f"""
import sys
from fastapi.testclient import TestClient
from api.main import create_app
from services.settings import Settings
from services.uploads import probe
app = create_app(Settings(_env_file=None, data_dir={str(tmp_path)!r}))
with TestClient(app) as c:
    c.get('/v1/options')
for p in ({str(las)!r}, {str(e57)!r}):
    from pathlib import Path
    probe(Path(p), Path(p).name)
print(sorted(m for m in ('open3d', 'OCP', 'scipy', 'geomdl', 'worker', 'matplotlib')
             if m in sys.modules))
""")
    assert out == "[]"


def test_worker_holds_no_http_state(tmp_path: Path) -> None:
    out = _run(f"""
import os, sys
os.environ['HULLSCAN_DATA_DIR'] = {str(tmp_path)!r}
import worker.app
print(sorted(m for m in ('fastapi', 'starlette', 'uvicorn', 'api') if m in sys.modules))
""")
    assert out == "[]"
