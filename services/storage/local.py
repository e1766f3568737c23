"""Local directory storage (the embedded profile): objects are files under a root."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any, BinaryIO

from .base import ObjectInfo, check_key


class LocalStorage:
    """Objects are files under ``root``; ETag is size and mtime (cheap, changes on rewrite)."""

    kind = "local"

    def __init__(self, root: Path) -> None:
        self.root = Path(root).resolve()
        self.root.mkdir(parents=True, exist_ok=True)

    def path(self, key: str) -> Path:
        p = (self.root / check_key(key)).resolve()
        if self.root not in p.parents:
            raise ValueError(f"storage key {key!r} leaves the root")
        return p

    @staticmethod
    def _etag(st: os.stat_result) -> str:
        return f"{st.st_size:x}-{st.st_mtime_ns:x}"

    def put_file(self, key: str, path: Path) -> ObjectInfo:
        dst = self.path(key)
        dst.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{dst.name}.", suffix=".part", dir=dst.parent)
        os.close(fd)
        try:
            shutil.copyfile(path, tmp)
            os.replace(tmp, dst)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        return self._info(key, dst)

    def put_bytes(self, key: str, data: bytes) -> ObjectInfo:
        dst = self.path(key)
        dst.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{dst.name}.", suffix=".part", dir=dst.parent)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, dst)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        return self._info(key, dst)

    def _info(self, key: str, p: Path) -> ObjectInfo:
        st = p.stat()
        return ObjectInfo(key, st.st_size, self._etag(st))

    def get_file(self, key: str, path: Path) -> None:
        shutil.copyfile(self.path(key), path)

    def read_bytes(self, key: str) -> bytes:
        try:
            return self.path(key).read_bytes()
        except FileNotFoundError as e:
            raise KeyError(key) from e

    def stat(self, key: str) -> ObjectInfo | None:
        p = self.path(key)
        return self._info(key, p) if p.is_file() else None

    def list(self, prefix: str) -> list[ObjectInfo]:
        base = self.path(prefix.rstrip("/"))
        if not base.is_dir():
            return []
        out = []
        for p in sorted(base.rglob("*")):
            if p.is_file() and not p.name.startswith("."):
                out.append(self._info(p.relative_to(self.root).as_posix(), p))
        return out

    def delete(self, key: str) -> None:
        self.path(key).unlink(missing_ok=True)

    def delete_prefix(self, prefix: str) -> None:
        p = self.path(prefix.rstrip("/"))
        if p.is_dir():
            shutil.rmtree(p, ignore_errors=True)
        elif p.exists():
            p.unlink()

    def move(self, src: str, dst: str) -> None:
        d = self.path(dst)
        d.parent.mkdir(parents=True, exist_ok=True)
        os.replace(self.path(src), d)

    def copy(self, src: str, dst: str) -> None:
        """A hard link when possible (instant, no extra space), else an atomic copy."""
        d = self.path(dst)
        d.parent.mkdir(parents=True, exist_ok=True)
        tmp = d.with_name(f".{d.name}.link")
        tmp.unlink(missing_ok=True)
        try:
            os.link(self.path(src), tmp)
        except OSError:
            shutil.copyfile(self.path(src), tmp)
        os.replace(tmp, d)

    def iter_range(self, key: str, start: int, end: int, chunk: int = 1 << 20) -> Iterator[bytes]:
        with open(self.path(key), "rb") as f:
            f.seek(start)
            left = end - start + 1
            while left > 0:
                b = f.read(min(chunk, left))
                if not b:
                    break
                left -= len(b)
                yield b

    def local_dir(self, prefix: str) -> Path | None:
        return self.path(prefix.rstrip("/"))

    def check(self) -> None:
        probe = self.root / ".readyz"
        probe.write_bytes(b"ok")
        probe.unlink()

    # resumable uploads: chunks land at their offset in <key>.part
    def upload_begin(self, key: str) -> str | None:
        p = self.path(key + ".part")
        p.parent.mkdir(parents=True, exist_ok=True)
        p.touch()
        return None

    def upload_part(self, key: str, upload_id: str | None, part_number: int, offset: int,
                    src: BinaryIO, length: int) -> dict[str, Any]:
        p = self.path(key + ".part")
        with open(p, "r+b") as f:
            f.seek(offset)
            shutil.copyfileobj(src, f, 1 << 20)
        return {"n": part_number, "offset": offset, "size": length}

    def upload_fd(self, key: str) -> int:
        """An fd of the part file for in-place chunk writes (``os.pwrite``)."""
        return os.open(self.path(key + ".part"), os.O_WRONLY)

    def upload_finish(self, key: str, upload_id: str | None, parts: list[dict[str, Any]],
                      size: int) -> None:
        p = self.path(key + ".part")
        with open(p, "r+b") as f:
            f.truncate(size)
        os.replace(p, self.path(key))

    def upload_abort(self, key: str, upload_id: str | None) -> None:
        self.path(key + ".part").unlink(missing_ok=True)

    def upload_open(self, key: str) -> BinaryIO:
        return open(self.path(key + ".part"), "rb")


