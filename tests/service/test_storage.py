"""Storage backends behave alike: local directory and S3 (moto server)."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from services.storage import LocalStorage, S3Storage, Storage, check_key, sha256_stream

from .conftest import make_settings


@pytest.fixture(params=["local", "s3"])
def storage(request: pytest.FixtureRequest, tmp_path: Path) -> Storage:
    if request.param == "local":
        return LocalStorage(tmp_path / "root")
    st = make_settings(tmp_path, "production", pg="postgresql://unused/x", redis="redis://x",
                       s3=request.getfixturevalue("s3_endpoint"))
    return S3Storage(st)


@pytest.mark.parametrize("bad", ["../x", "a/../../b", "/etc/passwd", "a//b", "a/./b", "",
                                 "a\\b", "..", "x/..", "a b"])
def test_keys_that_could_escape_are_refused(bad: str) -> None:
    with pytest.raises(ValueError):
        check_key(bad)


def test_roundtrip_list_range_copy_delete(storage: Storage, tmp_path: Path) -> None:
    data = bytes(range(256)) * 1000
    src = tmp_path / "src.bin"
    src.write_bytes(data)
    info = storage.put_file("jobs/j1/a.bin", src)
    assert info.size == len(data)
    storage.put_bytes("jobs/j1/sections/b.csv", b"x,y\n1,2\n")
    storage.put_bytes("jobs/j2/c.txt", b"other job")
    assert [o.key for o in storage.list("jobs/j1")] == ["jobs/j1/a.bin", "jobs/j1/sections/b.csv"]
    assert storage.stat("jobs/j1/a.bin").size == len(data)  # type: ignore[union-attr]
    assert storage.stat("jobs/j1/missing") is None
    assert b"".join(storage.iter_range("jobs/j1/a.bin", 1000, 1999, chunk=300)) == data[1000:2000]
    assert sha256_stream(storage.iter_range("jobs/j1/a.bin", 0, len(data) - 1))[1] == len(data)
    out = tmp_path / "out.bin"
    storage.get_file("jobs/j1/a.bin", out)
    assert out.read_bytes() == data
    storage.copy("jobs/j1/a.bin", "jobs/j3/a.bin")
    assert storage.read_bytes("jobs/j3/a.bin") == data
    e1 = storage.stat("jobs/j1/sections/b.csv")
    storage.put_bytes("jobs/j1/sections/b.csv", b"x,y\n1,3\n")
    assert storage.stat("jobs/j1/sections/b.csv").etag != e1.etag  # type: ignore[union-attr]
    storage.delete_prefix("jobs/j1")
    assert storage.list("jobs/j1") == []
    assert [o.key for o in storage.list("jobs/j2")] == ["jobs/j2/c.txt"]
    with pytest.raises(KeyError):
        storage.read_bytes("jobs/j1/a.bin")


def test_resumable_parts_then_finish(storage: Storage) -> None:
    key = "uploads/u1/data"
    a, b = b"A" * (5 << 20), b"tail bytes"
    uid = storage.upload_begin(key)
    p1 = storage.upload_part(key, uid, 1, 0, io.BytesIO(a), len(a))
    p2 = storage.upload_part(key, uid, 2, len(a), io.BytesIO(b), len(b))
    assert storage.stat(key) is None  # nothing visible before completion
    storage.upload_finish(key, uid, [p2, p1], len(a) + len(b))
    assert storage.read_bytes(key) == a + b
