"""Jobs through the API without a worker: creation, idempotency, listing, cancel,
restart, delete, options, artifacts (Range, ETag), tenant isolation."""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path
from typing import Any

import pytest
from sqlalchemy import func, select

from services import steps as tx
from services.db import session_scope
from services.models import Job, Step
from services.settings import Settings
from services.storage import get_storage

from .helpers import auth, ply_bytes, upload


def _job(client: Any, key: str, uploads: list[str], params: dict[str, Any] | None = None,
         **headers: str) -> Any:
    return client.post("/v1/jobs", headers={**auth(key), **headers}, json={
        "inputs": [{"upload_id": u} for u in uploads], "params": params or {}})


def _steps(settings: Settings) -> int:
    with session_scope(str(settings.database_url)) as s:
        return int(s.scalar(select(func.count()).select_from(Step)) or 0)


def test_create_from_uploads(client: Any, key: str, settings: Settings) -> None:
    ups = [upload(client, key, ply_bytes(100, seed=i), f"st{i}.ply", unit="m") for i in range(3)]
    r = _job(client, key, [u["id"] for u in ups], {"until": "ingest"})
    assert r.status_code == 202, r.text
    j = r.json()
    assert r.headers["location"] == f"/v1/jobs/{j['id']}"
    assert j["status"] == "queued" and j["run"] == 1 and j["progress"] == 0
    assert [i["name"] for i in j["inputs"]] == ["st0.ply", "st1.ply", "st2.ply"]
    assert [i["sha256"] for i in j["inputs"]] == [u["sha256"] for u in ups]
    assert {s["name"]: s["status"] for s in j["stages"]}["ingest"] == "queued"
    assert {s["name"]: s["status"] for s in j["stages"]}["register"] == "skipped"
    assert j["params"]["until"] == "ingest" and "object" in j["params"]  # effective params
    root = Path(str(settings.storage_root)) / "jobs" / j["id"]
    manifest = json.loads((root / "inputs.json").read_text())
    assert [m["path"] for m in manifest] == ["inputs/000.ply", "inputs/001.ply", "inputs/002.ply"]
    assert [m["unit"] for m in manifest] == ["m", "m", "m"]
    assert hashlib.sha256((root / "inputs/001.ply").read_bytes()).hexdigest() == ups[1]["sha256"]
    # an upload belongs to one job
    r = _job(client, key, [ups[0]["id"]])
    assert r.status_code == 409 and r.json()["code"] == "upload_used"


def test_create_multipart(client: Any, key: str, settings: Settings) -> None:
    files = [("files", ("a.ply", ply_bytes(50, seed=1))), ("files", ("b.ply", ply_bytes(60, 2)))]
    r = client.post("/v1/jobs", headers=auth(key), files=files,
                    data={"params": json.dumps({"until": "register"}), "units": '["mm", null]'})
    assert r.status_code == 202, r.text
    j = r.json()
    assert [i["name"] for i in j["inputs"]] == ["a.ply", "b.ply"]
    assert [i["unit"] for i in j["inputs"]] == ["mm", None]
    assert j["params"]["until"] == "register"
    assert _steps(settings) == 1


@pytest.mark.parametrize("files, data, status, code", [
    ([("files", ("x.obj", b"v 1 2 3\n"))], {}, 415, "unsupported_format"),
    ([("files", ("../../etc/passwd", b"root:x:0:0"))], {}, 415, "unsupported_format"),
    ([("files", ("x.ply", b""))], {}, 422, "empty_file"),
    ([("files", ("x.ply", b"ply\nformat garbage\n"))], {}, 422, "scan_unreadable"),
    ([("files", ("x.ply", ply_bytes(10)))], {"params": '{"nope": 1}'}, 422,
     "invalid_parameters"),
    ([("files", ("x.ply", ply_bytes(10)))], {"params": "{not json"}, 422, "invalid_request"),
    ([("other", ("x.ply", ply_bytes(10)))], {}, 422, "no_inputs"),
])
def test_multipart_bad_input_queues_nothing(client: Any, key: str, settings: Settings,
                                            files: Any, data: Any, status: int,
                                            code: str) -> None:
    r = client.post("/v1/jobs", headers=auth(key), files=files, data=data)
    assert r.status_code == status, r.text
    assert r.json()["code"] == code
    assert _steps(settings) == 0
    assert not list((Path(str(settings.storage_root)) / "jobs").glob("*/*"))


def test_invalid_parameters_and_bodies(client: Any, key: str, settings: Settings) -> None:
    up = upload(client, key, ply_bytes(20))
    r = _job(client, key, [up["id"]], {"until": "nowhere"})
    assert r.status_code == 422 and r.json()["code"] == "invalid_parameters"
    assert "until" in r.json()["message"]
    r = _job(client, key, [up["id"]], {"unknown_key": 1})
    assert r.status_code == 422 and r.json()["code"] == "invalid_parameters"
    r = client.post("/v1/jobs", headers=auth(key), json={"inputs": []})
    assert r.status_code == 422
    r = client.post("/v1/jobs", headers={**auth(key), "Content-Type": "application/json"},
                    content=b"{bad json")
    assert r.status_code == 422
    r = client.post("/v1/jobs", headers={**auth(key), "Content-Type": "text/plain"},
                    content=b"hello")
    assert r.status_code == 415
    r = _job(client, key, ["0" * 32])
    assert r.status_code == 404
    r = client.post("/v1/jobs", headers=auth(key), json={
        "inputs": [{"upload_id": up["id"]}], "callback_url": "ftp://x/y"})
    assert r.status_code == 422 and r.json()["code"] == "invalid_callback_url"
    assert _steps(settings) == 0


def test_idempotency_key(client: Any, key: str, settings: Settings) -> None:
    up = upload(client, key, ply_bytes(30))
    r1 = _job(client, key, [up["id"]], {"until": "ingest"}, **{"Idempotency-Key": "k-1"})
    r2 = _job(client, key, [up["id"]], {"until": "ingest"}, **{"Idempotency-Key": "k-1"})
    assert r1.status_code == r2.status_code == 202
    assert r1.json()["id"] == r2.json()["id"] and r2.headers["idempotent-replayed"] == "true"
    r3 = _job(client, key, [up["id"]], {"until": "register"}, **{"Idempotency-Key": "k-1"})
    assert r3.status_code == 422 and r3.json()["code"] == "idempotency_key_reused"
    files = [("files", ("a.ply", ply_bytes(50, seed=1)))]
    m1 = client.post("/v1/jobs", headers={**auth(key), "Idempotency-Key": "m"}, files=files)
    m2 = client.post("/v1/jobs", headers={**auth(key), "Idempotency-Key": "m"}, files=files)
    assert m1.json()["id"] == m2.json()["id"]
    assert _steps(settings) == 2


def test_list_pagination_and_filter(client: Any, key: str, settings: Settings) -> None:
    ids = []
    for i in range(7):
        r = client.post("/v1/jobs", headers=auth(key),
                        files=[("files", (f"{i}.ply", ply_bytes(10, seed=i)))])
        ids.append(r.json()["id"])
    client.post(f"/v1/jobs/{ids[2]}/cancel", headers=auth(key))
    seen, cursor = [], None
    while True:
        r = client.get("/v1/jobs", headers=auth(key),
                       params={"limit": 3, **({"cursor": cursor} if cursor else {})})
        assert r.status_code == 200
        page = r.json()
        seen += [j["id"] for j in page["items"]]
        cursor = page["next_cursor"]
        if not cursor:
            break
    assert seen == ids[::-1]
    r = client.get("/v1/jobs", headers=auth(key), params={"status": "cancelled"})
    assert [j["id"] for j in r.json()["items"]] == [ids[2]]
    assert client.get("/v1/jobs", headers=auth(key), params={"cursor": "zz"}).status_code == 422
    assert client.get("/v1/jobs", headers=auth(key), params={"status": "x"}).status_code == 422


def test_cancel_restart_delete(client: Any, key: str, settings: Settings) -> None:
    r = client.post("/v1/jobs", headers=auth(key), files=[("files", ("a.ply", ply_bytes(10)))])
    jid = r.json()["id"]
    r = client.post(f"/v1/jobs/{jid}/restart", headers=auth(key), json={})
    assert r.status_code == 409  # still queued
    r = client.post(f"/v1/jobs/{jid}/cancel", headers=auth(key))
    assert r.status_code == 202 and r.json()["status"] == "cancelled"
    assert r.json()["error"]["code"] == "cancelled"
    assert client.post(f"/v1/jobs/{jid}/cancel", headers=auth(key)).status_code == 409
    r = client.post(f"/v1/jobs/{jid}/restart", headers=auth(key),
                    json={"from_stage": "register"})
    assert r.status_code == 409  # ingest never finished
    r = client.post(f"/v1/jobs/{jid}/restart", headers=auth(key),
                    json={"params": {"until": "ingest"}})
    assert r.status_code == 202, r.text
    j = r.json()
    assert (j["status"], j["run"], j["params"]["until"]) == ("queued", 2, "ingest")
    r = client.post(f"/v1/jobs/{jid}/restart", headers=auth(key), json={"params": {"x": 1}})
    assert r.status_code == 422
    assert client.delete(f"/v1/jobs/{jid}", headers=auth(key)).status_code == 204
    assert client.get(f"/v1/jobs/{jid}", headers=auth(key)).status_code == 404
    assert not (Path(str(settings.storage_root)) / "jobs" / jid).exists()


def _fake_finished_stage(settings: Settings, jid: str, files: dict[str, bytes]) -> None:
    """Record artifacts the way the worker does, without running stages."""
    storage = get_storage(settings)
    arts = []
    for name, data in files.items():
        storage.put_bytes(f"jobs/{jid}/{name}", data)
        from services.media import media_type

        arts.append(tx.ArtifactFile(name, len(data), hashlib.sha256(data).hexdigest(),
                                    media_type(name)))
    with session_scope(str(settings.database_url), write=True) as s:
        tx.record_artifacts(s, jid, "export", arts)


def test_artifact_download_range_etag(client: Any, key: str, settings: Settings) -> None:
    jid = client.post("/v1/jobs", headers=auth(key),
                      files=[("files", ("a.ply", ply_bytes(10)))]).json()["id"]
    step = bytes(range(256)) * 40
    report = json.dumps({"report_version": "1", "x": 1}).encode()
    _fake_finished_stage(settings, jid, {"surface.step": step, "report.json": report,
                                         "sections/r07.csv": b"r,x\n0.7,1\n"})
    j = client.get(f"/v1/jobs/{jid}", headers=auth(key)).json()
    assert {a["name"]: a["media_type"] for a in j["artifacts"]} == {
        "report.json": "application/json", "sections/r07.csv": "text/csv; charset=utf-8",
        "surface.step": "model/step"}
    url = f"/v1/jobs/{jid}/artifacts/surface.step"
    r = client.get(url, headers=auth(key))
    assert r.status_code == 200 and r.content == step
    assert r.headers["content-type"] == "model/step"
    etag = r.headers["etag"]
    assert etag == f'"{hashlib.sha256(step).hexdigest()}"'
    assert r.headers["accept-ranges"] == "bytes"
    assert client.get(url, headers={**auth(key), "If-None-Match": etag}).status_code == 304
    r = client.get(url, headers={**auth(key), "Range": "bytes=100-199"})
    assert r.status_code == 206 and r.content == step[100:200]
    assert r.headers["content-range"] == f"bytes 100-199/{len(step)}"
    r = client.get(url, headers={**auth(key), "Range": "bytes=-10"})
    assert r.status_code == 206 and r.content == step[-10:]
    r = client.get(url, headers={**auth(key), "Range": f"bytes={len(step)}-"})
    assert r.status_code == 416 and r.headers["content-range"] == f"bytes */{len(step)}"
    r = client.get(url, headers={**auth(key), "Range": "bytes=0-1", "If-Range": '"old"'})
    assert r.status_code == 200 and r.content == step
    h = client.head(url, headers=auth(key))
    assert h.status_code == 200 and h.headers["content-length"] == str(len(step))
    r = client.get(f"/v1/jobs/{jid}/artifacts/sections/r07.csv", headers=auth(key))
    assert r.status_code == 200 and r.text.startswith("r,x")
    assert client.get(f"/v1/jobs/{jid}/artifacts/../inputs.json",
                      headers=auth(key)).status_code == 404
    assert client.get(f"/v1/jobs/{jid}/artifacts/inputs.json",
                      headers=auth(key)).status_code == 404
    assert client.get(f"/v1/jobs/{jid}/report", headers=auth(key)).json()["x"] == 1


def test_options_tenant_health_metrics(client: Any, key: str) -> None:
    from recon_core.params import PipelineParams

    r = client.get("/v1/options", headers=auth(key))
    assert r.status_code == 200 and r.json() == PipelineParams.model_json_schema()
    assert r.json()["properties"]["until"]["default"] == "report"
    schema = client.get("/v1/schemas/report").json()
    assert schema["properties"]["report_version"] == {"const": "1"}
    t = client.get("/v1/tenant", headers=auth(key)).json()
    assert t["name"] == "acme" and len(t["webhook_secret"]) == 64
    assert client.get("/healthz").json()["status"] == "ok"
    r = client.get("/readyz")
    assert r.status_code == 200, r.text
    assert r.json()["checks"] == {"database": "ok", "broker": "ok", "storage": "ok"}
    m = client.get("/metrics").text
    assert re.search(r'hullscan_http_requests_total\{method="GET",route="/v1/tenant",'
                     r'status="200"\} 1\.0', m), m
    assert "hullscan_jobs" in m


def test_auth_required(client: Any, key: str) -> None:
    assert client.get("/v1/jobs").status_code == 401
    r = client.get("/v1/jobs", headers={"Authorization": "Bearer hs_nope_x"})
    assert r.status_code == 401 and r.headers["www-authenticate"] == "Bearer"
    assert client.get("/v1/jobs", headers={"Authorization": "Basic abc"}).status_code == 401


def test_readyz_reports_a_dead_broker(tmp_path: Path) -> None:
    from fastapi.testclient import TestClient

    from api.main import create_app

    from .conftest import make_settings

    st = make_settings(tmp_path, broker_url="redis://127.0.0.1:1/0")
    with TestClient(create_app(st)) as c:
        r = c.get("/readyz")
    assert r.status_code == 503 and r.json()["checks"]["broker"].startswith("error")
    assert r.json()["checks"]["database"] == "ok"


def test_tenant_isolation_on_every_route(client: Any, key: str, other_key: str,
                                         settings: Settings) -> None:
    """Every route with an id answers 404 to another tenant (and works for the owner)."""
    up = upload(client, key, ply_bytes(10))
    pending = client.post("/v1/uploads", headers=auth(key), json={
        "filename": "p.ply", "size": 10, "sha256": "0" * 64}).json()
    jid = client.post("/v1/jobs", headers=auth(key),
                      files=[("files", ("a.ply", ply_bytes(10)))]).json()["id"]
    _fake_finished_stage(settings, jid, {"report.json": b'{"report_version": "1"}'})
    ids = {"job_id": jid, "upload_id": pending["id"], "name": "report.json"}
    body = {"/v1/uploads/{upload_id}": b"0123456789"}
    checked = []
    for path, ops in client.app.openapi()["paths"].items():
        if "{" not in path:
            continue
        concrete = path.format(**ids)
        for method in sorted(ops):
            headers = {**auth(other_key), "Content-Range": "bytes 0-9/10"}
            r = client.request(method.upper(), concrete, headers=headers, content=body.get(path))
            assert r.status_code == 404, (method, concrete, r.status_code, r.text)
            checked.append((method, path))
    assert len(checked) >= 15, checked
    assert client.get(f"/v1/jobs/{jid}", headers=auth(key)).status_code == 200
    assert client.get(f"/v1/uploads/{up['id']}", headers=auth(key)).status_code == 200
    assert client.get("/v1/jobs", headers=auth(other_key)).json()["items"] == []
    # the other tenant cannot use the upload in a job either
    r = client.post("/v1/jobs", headers=auth(other_key),
                    json={"inputs": [{"upload_id": up["id"]}]})
    assert r.status_code == 404
    with session_scope(str(settings.database_url)) as s:
        assert s.scalar(select(func.count()).select_from(Job)) == 1


def test_database_down_is_503_not_500(tmp_path: Path) -> None:
    from fastapi.testclient import TestClient

    from api.main import create_app
    from services.keys import create_key

    from .conftest import make_settings

    st = make_settings(tmp_path)
    with TestClient(create_app(st), raise_server_exceptions=False) as c:
        key = create_key("acme", settings=st)
        assert c.get("/v1/jobs", headers=auth(key)).status_code == 200
        (tmp_path / "hullscan.db").unlink()  # the database goes away under the API
        (tmp_path / "hullscan.db").mkdir()   # ... and cannot be re-created
        from services.db import _engines

        _engines.pop(str(st.database_url)).dispose()
        from api.deps import KEYS

        KEYS._d.clear()
        r = c.get("/v1/jobs", headers=auth(key))
    assert r.status_code == 503 and r.json()["code"] == "unavailable"
    assert r.headers["retry-after"] == "5"
