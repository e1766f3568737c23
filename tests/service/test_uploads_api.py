"""Resumable uploads through the API (in-process client, embedded profile)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from services.settings import Settings

from .helpers import auth, ply_bytes, sha, upload

MALFORMED_E57 = ["bad-crc.e57", "empty.e57", "InvalidCVHeader.e57", "ZeroPointsInvalid.e57"]


def _create(client: Any, key: str, data: bytes, name: str = "s.ply", **kw: Any) -> Any:
    return client.post("/v1/uploads", headers=auth(key),
                       json={"filename": name, "size": len(data), "sha256": sha(data), **kw})


def _put(client: Any, key: str, uid: str, data: bytes, start: int, total: int,
         headers: dict[str, str] | None = None) -> Any:
    h = {**auth(key), "Content-Range": f"bytes {start}-{start + len(data) - 1}/{total}",
         "Content-Type": "application/octet-stream", **(headers or {})}
    return client.put(f"/v1/uploads/{uid}", content=data, headers=h)


def _files_under(root: Path) -> set[Path]:
    return {p for p in root.rglob("*") if p.is_file()}


def test_resumable_upload_in_chunks(client: Any, key: str, settings: Settings) -> None:
    data = ply_bytes(3000, seed=1, binary=True)
    r = _create(client, key, data, "station 1.ply", unit="mm")
    assert r.status_code == 201 and r.headers["location"] == f"/v1/uploads/{r.json()['id']}"
    up = r.json()
    assert (up["status"], up["received"], up["chunk_min_bytes"]) == ("receiving", 0, 1)
    uid, n = up["id"], len(data)
    cuts = [0, 1000, 20000, 45000, n]
    for a, b in zip(cuts, cuts[1:], strict=False):
        r = _put(client, key, uid, data[a:b], a, n)
        assert r.status_code == 200, r.text
        assert r.json()["received"] == b and r.headers["upload-offset"] == str(b)
        h = client.head(f"/v1/uploads/{uid}", headers=auth(key))
        assert h.status_code == 200 and h.headers["upload-offset"] == str(b)
    r = client.post(f"/v1/uploads/{uid}/complete", headers=auth(key))
    assert r.status_code == 200, r.text
    done = r.json()
    assert done["status"] == "complete" and done["scan"] is not None
    stored = Path(str(settings.storage_root)) / "uploads" / uid / "data.ply"
    assert stored.read_bytes() == data
    # completing twice is harmless; sending more is a conflict
    assert client.post(f"/v1/uploads/{uid}/complete", headers=auth(key)).status_code == 200
    assert _put(client, key, uid, data[:10], 0, n).status_code == 409


def test_resume_after_a_lost_chunk(client: Any, key: str) -> None:
    data = ply_bytes(2000, seed=2)
    uid = _create(client, key, data).json()["id"]
    n = len(data)
    assert _put(client, key, uid, data[:5000], 0, n).status_code == 200
    # a chunk whose end never arrived: declared 5000-9999 but only half the bytes
    r = client.put(f"/v1/uploads/{uid}", content=data[5000:7500], headers={
        **auth(key), "Content-Range": f"bytes 5000-9999/{n}"})
    assert r.status_code == 400 and r.json()["code"] == "length_mismatch"
    # skipping ahead is refused and says where to continue
    r = _put(client, key, uid, data[9000:], 9000, n)
    assert r.status_code == 409 and r.json()["offset"] == 5000
    assert r.headers["upload-offset"] == "5000"
    r = client.get(f"/v1/uploads/{uid}", headers=auth(key))
    assert r.json()["received"] == 5000
    assert client.post(f"/v1/uploads/{uid}/complete", headers=auth(key)).json()["code"] == \
        "upload_incomplete"
    assert _put(client, key, uid, data[5000:], 5000, n).status_code == 200
    assert client.post(f"/v1/uploads/{uid}/complete", headers=auth(key)).status_code == 200


def test_wrong_checksum_is_422_and_discards_the_data(client: Any, key: str,
                                                     settings: Settings) -> None:
    data = ply_bytes(500, seed=3)
    r = client.post("/v1/uploads", headers=auth(key), json={
        "filename": "s.ply", "size": len(data), "sha256": sha(b"something else")})
    uid = r.json()["id"]
    assert _put(client, key, uid, data, 0, len(data)).status_code == 200
    r = client.post(f"/v1/uploads/{uid}/complete", headers=auth(key))
    assert r.status_code == 422 and r.json()["code"] == "checksum_mismatch"
    assert "s.ply" in r.json()["message"]
    assert client.get(f"/v1/uploads/{uid}", headers=auth(key)).json()["status"] == "failed"
    assert not (Path(str(settings.storage_root)) / "uploads" / uid).exists()


@pytest.mark.parametrize("name, size, status, code", [
    ("scan.ply", 0, 422, "empty_file"),
    ("scan.obj", 100, 415, "unsupported_format"),
    ("../../etc/passwd", 100, 415, "unsupported_format"),
    ("scan.ply", 1 << 62, 413, "too_large"),
])
def test_bad_declarations(client: Any, key: str, name: str, size: int, status: int,
                          code: str) -> None:
    r = client.post("/v1/uploads", headers=auth(key),
                    json={"filename": name, "size": size, "sha256": "0" * 64})
    assert r.status_code == status, r.text
    assert r.json()["code"] == code
    if status != 413:
        assert name.split("/")[-1] in r.json()["message"]


def test_header_checks_before_reading(client: Any, key: str) -> None:
    data = ply_bytes(100)
    uid = _create(client, key, data).json()["id"]
    n = len(data)
    for cr in ("bytes 0-9", "bytes=0-9/100", f"bytes 5-2/{n}", f"bytes 0-{n}/{n}",
               f"bytes 0-9/{n + 1}"):
        r = client.put(f"/v1/uploads/{uid}", content=data[:10],
                       headers={**auth(key), "Content-Range": cr})
        assert r.status_code == 400, (cr, r.text)
    r = client.put(f"/v1/uploads/{uid}", content=data[:10], headers=auth(key))
    assert r.status_code == 400 and r.json()["code"] == "bad_content_range"


def test_traversal_name_is_only_a_label(client: Any, key: str, settings: Settings,
                                        tmp_path: Path) -> None:
    before = _files_under(tmp_path.parent)
    up = upload(client, key, ply_bytes(100), name="../../../../tmp/evil.ply")
    assert up["filename"] == "evil.ply"
    created = _files_under(tmp_path.parent) - before
    root = Path(str(settings.data_dir)).resolve()
    assert created and all(root in p.resolve().parents for p in created)
    assert not Path("/tmp/evil.ply").exists()


def test_e57_samples(client: Any, key: str, shared_data: Path) -> None:
    """Malformed E57 files answer 422 naming the file; well-formed ones complete."""
    found = sorted((shared_data / "e57_samples").rglob("*.e57"))
    assert len(found) >= 10
    for path in found:
        data = path.read_bytes()
        r = _create(client, key, data, path.name)
        if not data:
            assert r.status_code == 422 and r.json()["code"] == "empty_file"
            continue
        uid = r.json()["id"]
        assert _put(client, key, uid, data, 0, len(data)).status_code == 200
        r = client.post(f"/v1/uploads/{uid}/complete", headers=auth(key))
        if path.name in MALFORMED_E57:
            assert r.status_code == 422, (path.name, r.text)
            assert r.json()["code"] == "scan_unreadable" and path.name in r.json()["message"]
        else:
            assert r.status_code in (200, 422), r.text
            if r.status_code == 422:  # a well-formed file the reader cannot use (no points)
                assert path.name in r.json()["message"], r.text
    for name in ("bunnyDouble.e57", "bunnyInt32.e57", "pumpAVisualReferenceImage.e57"):
        path = next(p for p in found if p.name == name)
        assert upload(client, key, path.read_bytes(), name)["status"] == "complete"


def test_delete_upload(client: Any, key: str, settings: Settings) -> None:
    data = ply_bytes(50)
    uid = _create(client, key, data).json()["id"]
    assert client.delete(f"/v1/uploads/{uid}", headers=auth(key)).status_code == 204
    assert client.get(f"/v1/uploads/{uid}", headers=auth(key)).status_code == 404
    assert not (Path(str(settings.storage_root)) / "uploads" / uid).exists()
