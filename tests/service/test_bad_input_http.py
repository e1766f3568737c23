"""Hostile HTTP against a real server (uvicorn in a thread): lying Content-Length,
bodies cut off mid-chunk, truncated uploads, traversal names, wrong checksums,
malformed E57 files in multipart jobs. The right 4xx, never a 5xx, nothing written
outside the storage root, nothing queued."""

from __future__ import annotations

import socket
import time
from pathlib import Path
from urllib.parse import urlsplit

import httpx
from sqlalchemy import func, select

from services.db import session_scope
from services.keys import create_key
from services.models import Step
from services.settings import Settings

from .helpers import auth, ply_bytes, sha
from .test_uploads_api import MALFORMED_E57


def _raw(base: str, request: bytes, pause_after: int | None = None) -> bytes:
    """Send raw bytes; optionally stop after ``pause_after`` bytes and hang up."""
    u = urlsplit(base)
    with socket.create_connection((u.hostname, u.port), timeout=10) as s:
        if pause_after is not None:
            s.sendall(request[:pause_after])
            time.sleep(0.3)
            s.shutdown(socket.SHUT_RDWR)
            return b""
        s.sendall(request)
        s.shutdown(socket.SHUT_WR)
        out = b""
        while chunk := s.recv(65536):
            out += chunk
        return out


def _statuses(raw: bytes) -> list[int]:
    return [int(line.split()[1]) for line in raw.split(b"\r\n")
            if line.startswith(b"HTTP/1.1 ")]


def _chunk_request(base: str, key: str, uid: str, start: int, end: int, total: int,
                   body: bytes, content_length: int) -> bytes:
    host = urlsplit(base).netloc
    head = (f"PUT /v1/uploads/{uid} HTTP/1.1\r\nHost: {host}\r\nAuthorization: Bearer {key}\r\n"
            f"Content-Range: bytes {start}-{end}/{total}\r\nContent-Type: application/octet-stream"
            f"\r\nContent-Length: {content_length}\r\n\r\n").encode()
    return head + body


def _received(base: str, key: str, uid: str) -> int:
    return int(httpx.get(f"{base}/v1/uploads/{uid}", headers=auth(key)).json()["received"])


def test_display_names_are_labels_only() -> None:
    from services.uploads import display_name

    assert display_name("../../etc/passwd") == "passwd"
    assert display_name("C:\\scans\\st1.e57") == "st1.e57"
    assert display_name("a\x00b\x1b[31m.ply") == "ab[31m.ply"
    assert display_name("") == display_name(None) == "scan"
    long = display_name("x" * 1000 + ".ply")
    assert len(long) == 255 and long.endswith("x.ply")


def _files(root: Path) -> set[Path]:
    return {p.resolve() for p in root.rglob("*") if p.is_file()}


def test_lying_content_length_and_cut_bodies(live: str, settings: Settings,
                                             tmp_path: Path) -> None:
    key = create_key("acme", settings=settings)
    data = ply_bytes(1000, seed=5)
    n = len(data)
    r = httpx.post(f"{live}/v1/uploads", headers=auth(key),
                   json={"filename": "s.ply", "size": n, "sha256": sha(data)})
    uid = r.json()["id"]
    # Content-Length promises more than is sent, then the client hangs up
    _raw(live, _chunk_request(live, key, uid, 0, 9999, n, data[:10000], 10000), 6000)
    assert _received(live, key, uid) == 0
    # Content-Length claims less than Content-Range: refused before reading
    out = _raw(live, _chunk_request(live, key, uid, 0, 9999, n, data[:10000], 500))
    assert _statuses(out)[0] == 400
    # Content-Length matches Content-Range but more bytes follow: the surplus is not a chunk
    out = _raw(live, _chunk_request(live, key, uid, 0, 999, n, data[:1000] + b"GARBAGE" * 50,
                                    1000))
    codes = _statuses(out)  # the server may answer the chunk, or refuse the connection
    assert codes and all(c == 200 or 400 <= c < 500 for c in codes), out[:500]
    got = _received(live, key, uid)
    assert got in (0, 1000)
    # Content-Length that is not a number
    out = _raw(live, _chunk_request(live, key, uid, got, got + 999, n, data[got:got + 1000], 0)
               .replace(b"Content-Length: 0", b"Content-Length: lots"))
    assert _statuses(out) and all(400 <= c < 500 for c in _statuses(out))
    assert _received(live, key, uid) == got
    # the rest, then a complete that verifies the checksum over everything
    r = httpx.put(f"{live}/v1/uploads/{uid}", content=data[got:], headers={
        **auth(key), "Content-Range": f"bytes {got}-{n - 1}/{n}"})
    assert r.status_code == 200
    r = httpx.post(f"{live}/v1/uploads/{uid}/complete", headers=auth(key))
    assert r.status_code == 200, r.text


def test_truncated_upload_and_wrong_checksum(live: str, settings: Settings) -> None:
    key = create_key("acme", settings=settings)
    data = ply_bytes(400, seed=6)
    n = len(data)
    uid = httpx.post(f"{live}/v1/uploads", headers=auth(key), json={
        "filename": "t.ply", "size": n, "sha256": sha(data)}).json()["id"]
    httpx.put(f"{live}/v1/uploads/{uid}", content=data[: n // 2], headers={
        **auth(key), "Content-Range": f"bytes 0-{n // 2 - 1}/{n}"})
    r = httpx.post(f"{live}/v1/uploads/{uid}/complete", headers=auth(key))
    assert r.status_code == 409 and r.json()["code"] == "upload_incomplete"
    assert r.json()["offset"] == n // 2
    # the same bytes declared with another file's checksum
    uid = httpx.post(f"{live}/v1/uploads", headers=auth(key), json={
        "filename": "t.ply", "size": n, "sha256": sha(data[::-1])}).json()["id"]
    httpx.put(f"{live}/v1/uploads/{uid}", content=data, headers={
        **auth(key), "Content-Range": f"bytes 0-{n - 1}/{n}"})
    r = httpx.post(f"{live}/v1/uploads/{uid}/complete", headers=auth(key))
    assert r.status_code == 422 and r.json()["code"] == "checksum_mismatch"


def test_multipart_hostile_inputs_queue_nothing(live: str, settings: Settings,
                                                shared_data: Path, tmp_path: Path) -> None:
    key = create_key("acme", settings=settings)
    before = _files(tmp_path.parent)
    root = Path(str(settings.data_dir)).resolve()
    cases: list[tuple[str, bytes, int]] = [
        ("../../etc/passwd", b"root:x:0:0:root:/root:/bin/bash\n", 415),
        ("../../../tmp/x.ply", b"", 422),
        ("..\\..\\windows\\x.e57", b"ASTM-E57" + b"\0" * 100, 422),
        ("scan.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000\n"
         b"property float x\nproperty float y\nproperty float z\nend_header\n" + b"\0" * 12, 422),
        ("/abs/path.las", b"LASF" + b"\0" * 50, 422),
        ("spaces and ünïcode.pcd", b"# .PCD v0.7\nVERSION 0.7\nFIELDS x\n", 422),
    ]
    for name in MALFORMED_E57:
        p = next((shared_data / "e57_samples").rglob(name))
        cases.append((p.name, p.read_bytes(), 422))
    for name, data, status in cases:
        r = httpx.post(f"{live}/v1/jobs", headers=auth(key), files=[("files", (name, data))],
                       timeout=60)
        assert r.status_code == status, (name, r.status_code, r.text)
        msg = r.json()["message"]
        label = name.replace("\\", "/").split("/")[-1]
        assert label in msg, (name, msg)
    # a multipart body whose Content-Length lies (shorter than what follows)
    host = urlsplit(live).netloc
    body = (b"--b\r\nContent-Disposition: form-data; name=\"files\"; filename=\"a.ply\"\r\n"
            b"Content-Type: application/octet-stream\r\n\r\n" + ply_bytes(10) + b"\r\n--b--\r\n")
    req = (f"POST /v1/jobs HTTP/1.1\r\nHost: {host}\r\nAuthorization: Bearer {key}\r\n"
           f"Content-Type: multipart/form-data; boundary=b\r\nContent-Length: {len(body) // 2}"
           "\r\n\r\n").encode() + body
    codes = _statuses(_raw(live, req))
    assert codes and all(400 <= c < 500 for c in codes), codes
    # no Content-Length at all (chunked): refused
    r = httpx.post(f"{live}/v1/jobs", headers={**auth(key), "Content-Type":
                   "multipart/form-data; boundary=b"}, content=iter([body]))
    assert r.status_code == 411
    with session_scope(str(settings.database_url)) as s:
        assert s.scalar(select(func.count()).select_from(Step)) == 0
    created = _files(tmp_path.parent) - before
    assert all(root in p.parents for p in created), [p for p in created if root not in p.parents]
    assert not list((Path(str(settings.storage_root)) / "jobs").glob("*/*"))
