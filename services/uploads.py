"""Resumable uploads: create (declared size and sha256) → chunks with ``Content-Range``
→ ask how much arrived → complete (size and checksum verified, scan header probed).

A chunk must start where the previous one ended (the answer to "how much arrived"),
and it counts only once all of its bytes are stored: a chunk cut short leaves the
offset where it was, so the client simply sends it again. Locally a chunk is
written in place at its offset; on S3 it becomes one part of a multipart upload
(so every chunk but the last must be at least ``chunk_min_bytes``).

The sha256 is kept up to date chunk by chunk in this process when chunks arrive in
order (:class:`HashCache`); otherwise completion reads the data back to hash it.
The client's file name is a display name only; data lives at ``uploads/<id>/data<ext>``.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import logging
import os
import re
import tempfile
import threading
import unicodedata
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sqlalchemy import update
from sqlalchemy.orm import Session

from .errors import BadRequest, Conflict, Invalid, NotFound, TooLarge, UnsupportedFormat
from .models import Upload, utcnow
from .settings import Settings
from .storage import LocalStorage, Storage

SUPPORTED_EXTS = (".ply", ".pcd", ".xyz", ".pts", ".csv", ".txt", ".las", ".laz", ".e57")
UNITS = ("mm", "cm", "m", "in", "ft")
log = logging.getLogger("hullscan.uploads")
_SHA_RE = re.compile(r"^[0-9a-f]{64}$")
_RANGE_RE = re.compile(r"^bytes (\d+)-(\d+)/(\d+)$")


def display_name(filename: str | None) -> str:
    """The client's file name as a label: last path component, no control characters."""
    name = (filename or "").replace("\\", "/").split("/")[-1]
    name = "".join(c for c in name if unicodedata.category(c)[0] != "C").strip()
    if len(name) > 255:  # shorten the stem, keep the extension
        suffix = Path(name).suffix[:16]
        name = name[:255 - len(suffix)] + suffix
    return name or "scan"


def scan_ext(filename: str | None) -> str:
    """The lower-case supported extension of a file name, else 415 naming the file."""
    name = display_name(filename)
    ext = Path(name).suffix.lower()
    if ext not in SUPPORTED_EXTS:
        raise UnsupportedFormat(
            f"{name}: unsupported scan format {ext or '(no extension)'!r}; supported: "
            + ", ".join(SUPPORTED_EXTS), file=name)
    return ext


def check_unit(unit: str | None, name: str) -> str | None:
    if unit is not None and unit not in UNITS:
        raise Invalid(f"{name}: unknown unit {unit!r}; one of {', '.join(UNITS)}", file=name)
    return unit


def data_key(upload_id: str, ext: str) -> str:
    """The upload's object; the extension is kept because readers of text formats
    (.xyz, .pts, .csv, .txt) have no magic bytes to go by."""
    return f"uploads/{upload_id}/data{ext}"


def chunk_min_bytes(settings: Settings, storage: Storage, size: int) -> int:
    """Smallest non-final chunk: 1 locally; S3 needs >= 5 MiB parts and <= 10 000 parts."""
    if storage.kind != "s3":
        return 1
    return max(settings.s3_chunk_min_bytes, -(-size // 10_000))


# --------------------------------------------------------------------------- hashing


class HashCache:
    """sha256 state of uploads whose chunks arrived in order in this process."""

    def __init__(self, capacity: int = 256) -> None:
        self._d: OrderedDict[str, tuple[int, Any]] = OrderedDict()
        self._lock = threading.Lock()
        self.capacity = capacity

    def get(self, upload_id: str, offset: int) -> Any | None:
        """A copy of the hash state if it covers exactly ``[0, offset)``."""
        with self._lock:
            v = self._d.get(upload_id)
            if v is None or v[0] != offset:
                return None
            return v[1].copy()

    def put(self, upload_id: str, offset: int, h: Any) -> None:
        with self._lock:
            self._d[upload_id] = (offset, h)
            self._d.move_to_end(upload_id)
            while len(self._d) > self.capacity:
                self._d.popitem(last=False)

    def drop(self, upload_id: str) -> None:
        with self._lock:
            self._d.pop(upload_id, None)


HASHES = HashCache()


# --------------------------------------------------------------------------- create


def create_upload(s: Session, settings: Settings, storage: Storage, *, tenant_id: str,
                  filename: str, size: int, sha256: str, unit: str | None) -> Upload:
    name = display_name(filename)
    ext = scan_ext(filename)
    check_unit(unit, name)
    if size <= 0:
        raise Invalid(f"{name}: a zero-byte file is not a scan", code="empty_file", file=name)
    if size > settings.max_upload_bytes:
        raise TooLarge(f"{name}: {size} bytes is more than the limit of "
                       f"{settings.max_upload_bytes} bytes", file=name)
    sha = sha256.lower()
    if not _SHA_RE.match(sha):
        raise Invalid(f"{name}: sha256 must be 64 hexadecimal characters", file=name)
    up = Upload(tenant_id=tenant_id, filename=name, ext=ext, size=size, sha256=sha, unit=unit,
                received=0, status="receiving", parts=[],
                expires_at=utcnow() + dt.timedelta(hours=settings.upload_ttl_h))
    s.add(up)
    s.flush()
    up.s3_upload_id = storage.upload_begin(data_key(up.id, up.ext))
    HASHES.put(up.id, 0, hashlib.sha256())
    return up


# --------------------------------------------------------------------------- chunks


@dataclass(frozen=True)
class ChunkPlan:
    upload_id: str
    key: str
    s3_upload_id: str | None
    start: int
    length: int
    size: int
    part_number: int


def plan_chunk(up: Upload, settings: Settings, storage: Storage, content_range: str | None,
               content_length: str | None) -> ChunkPlan:
    """Check a chunk's headers against the upload before reading its body."""
    if up.status != "receiving":
        raise Conflict(f"{up.filename}: upload is {up.status}", offset=up.received)
    m = _RANGE_RE.match((content_range or "").strip())
    if not m:
        raise BadRequest("Content-Range must be 'bytes <start>-<end>/<total>'",
                         code="bad_content_range")
    start, end, total = (int(g) for g in m.groups())
    if total != up.size:
        raise BadRequest(f"{up.filename}: Content-Range total {total} is not the declared "
                         f"size {up.size}", code="bad_content_range")
    if end < start or end >= up.size:
        raise BadRequest(f"{up.filename}: Content-Range {start}-{end} outside 0-{up.size - 1}",
                         code="bad_content_range")
    length = end - start + 1
    if content_length is not None:
        try:
            cl = int(content_length)
        except ValueError as e:
            raise BadRequest("Content-Length is not a number") from e
        if cl != length:
            raise BadRequest(f"{up.filename}: Content-Length {cl} does not match "
                             f"Content-Range length {length}", code="length_mismatch")
    if length > settings.chunk_max_bytes:
        raise TooLarge(f"{up.filename}: chunk of {length} bytes is more than "
                       f"{settings.chunk_max_bytes} bytes")
    if start != up.received:
        raise Conflict(f"{up.filename}: chunk starts at {start} but {up.received} bytes "
                       "have arrived; send from there", code="offset_mismatch",
                       offset=up.received)
    final = end == up.size - 1
    if not final and length < chunk_min_bytes(settings, storage, up.size):
        raise BadRequest(f"{up.filename}: chunks before the last must be at least "
                         f"{chunk_min_bytes(settings, storage, up.size)} bytes",
                         code="chunk_too_small")
    return ChunkPlan(up.id, data_key(up.id, up.ext), up.s3_upload_id, start, length, up.size,
                     len(up.parts or []) + 1)


class ChunkWriter:
    """Receives one chunk's bytes; :meth:`finish` stores it (part info) or raises."""

    def __init__(self, storage: Storage, plan: ChunkPlan) -> None:
        self.storage, self.plan = storage, plan
        self.written = 0
        h = HASHES.get(plan.upload_id, plan.start)
        self.hash = h
        if isinstance(storage, LocalStorage):
            self._fd: int | None = storage.upload_fd(plan.key)
            self._spool: Any = None
        else:
            self._fd = None
            self._spool = tempfile.TemporaryFile()

    def write(self, data: bytes | bytearray | memoryview) -> None:
        n = len(data)
        if self.written + n > self.plan.length:
            raise BadRequest(f"chunk body is longer than its Content-Range "
                             f"({self.plan.length} bytes)", code="length_mismatch")
        if self._fd is not None:
            view = memoryview(data)
            off = self.plan.start + self.written
            while view:
                k = os.pwrite(self._fd, view, off)
                view, off = view[k:], off + k
        else:
            self._spool.write(data)
        if self.hash is not None:
            self.hash.update(data)
        self.written += n

    def finish(self) -> dict[str, Any]:
        if self.written != self.plan.length:
            raise BadRequest(f"chunk truncated: {self.written} of {self.plan.length} bytes "
                             "arrived", code="truncated_chunk")
        if self._fd is not None:
            return {"n": self.plan.part_number, "offset": self.plan.start,
                    "size": self.plan.length}
        self._spool.seek(0)
        return self.storage.upload_part(self.plan.key, self.plan.s3_upload_id,
                                        self.plan.part_number, self.plan.start, self._spool,
                                        self.plan.length)

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
        if self._spool is not None:
            self._spool.close()
            self._spool = None


def commit_chunk(s: Session, plan: ChunkPlan, part: dict[str, Any],
                 hash_state: Any | None) -> int:
    """Count the chunk (compare-and-set on the offset); returns the new offset."""
    up = s.get(Upload, plan.upload_id, with_for_update=True)
    if up is None:
        raise NotFound("upload not found")
    if up.received != plan.start or up.status != "receiving":
        raise Conflict(f"{up.filename}: another chunk arrived first; {up.received} bytes "
                       "have arrived", code="offset_mismatch", offset=up.received)
    new = plan.start + plan.length
    s.execute(update(Upload).where(Upload.id == up.id).values(
        received=new, parts=[*list(up.parts or []), part], updated_at=utcnow()))
    if hash_state is not None:
        HASHES.put(up.id, new, hash_state)
    else:
        HASHES.drop(up.id)
    return new


# --------------------------------------------------------------------------- complete


def probe(path: Path, name: str) -> dict[str, Any]:
    """Parse the scan's header (no points read); 422 naming the file if it does not."""
    from recon_core.errors import ScanReadError
    from recon_core.io import probe_scan

    try:
        info = probe_scan(path)
    except ScanReadError as e:
        raise Invalid(f"{name}: {e.reason}", code="scan_unreadable", file=name) from e
    except Exception as e:  # noqa: BLE001 - a reader bug on a hostile file is still a 422
        log.warning("probe of %s raised %s: %s", name, type(e).__name__, e)
        raise Invalid(f"{name}: header does not parse ({type(e).__name__}: {e})",
                      code="scan_unreadable", file=name) from e
    return _info_dict(info)


def _info_dict(info: Any) -> dict[str, Any]:
    from dataclasses import asdict, is_dataclass

    if is_dataclass(info) and not isinstance(info, type):
        d = asdict(info)
    elif hasattr(info, "model_dump"):
        d = info.model_dump()
    else:
        d = dict(vars(info)) if hasattr(info, "__dict__") else {}
    return {k: v for k, v in d.items() if isinstance(v, (int, float, str, bool, type(None)))}


def hash_file(path: Path) -> str:
    """The sha256 of a file (hex), read in blocks (hashlib.file_digest)."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def complete_upload(s: Session, settings: Settings, storage: Storage, up: Upload) -> Upload:
    """Verify size and sha256, finish the object, probe the header; 409/422 otherwise.

    A checksum mismatch or an unreadable header fails the upload (its data is
    deleted; create a new upload to send the file again).
    """
    if up.status == "complete":
        return up
    if up.status != "receiving":
        raise Conflict(f"{up.filename}: upload is {up.status}")
    if up.received != up.size:
        raise Conflict(f"{up.filename}: upload incomplete, {up.received} of {up.size} bytes "
                       "arrived", code="upload_incomplete", offset=up.received)
    key = data_key(up.id, up.ext)
    cached = HASHES.get(up.id, up.size)
    try:
        if isinstance(storage, LocalStorage):
            part = storage.path(key + ".part")
            with open(part, "r+b") as f:
                f.truncate(up.size)
            digest = cached.hexdigest() if cached is not None else hash_file(part)
            _check_digest(up, digest)
            storage.upload_finish(key, None, up.parts, up.size)
            info = probe(storage.path(key), up.filename)
        else:
            storage.upload_finish(key, up.s3_upload_id, up.parts, up.size)
            with tempfile.TemporaryDirectory() as td:
                local = Path(td) / f"scan{up.ext}"
                storage.get_file(key, local)
                digest = cached.hexdigest() if cached is not None else hash_file(local)
                _check_digest(up, digest)
                info = probe(local, up.filename)
    except (Invalid, Conflict) as e:
        fail_upload(s, storage, up, e.message)
        s.commit()  # keep the failed state although the caller's transaction aborts
        raise
    HASHES.drop(up.id)
    up.status = "complete"
    up.completed_at = utcnow()
    up.updated_at = up.completed_at
    up.scan_info = info
    return up


def _check_digest(up: Upload, digest: str) -> None:
    if digest != up.sha256:
        raise Invalid(f"{up.filename}: sha256 mismatch: declared {up.sha256}, received data "
                      f"hashes to {digest}", code="checksum_mismatch", file=up.filename)


def fail_upload(s: Session, storage: Storage, up: Upload, reason: str) -> None:
    key = data_key(up.id, up.ext)
    storage.upload_abort(key, up.s3_upload_id)
    storage.delete_prefix(f"uploads/{up.id}")
    HASHES.drop(up.id)
    up.status = "failed"
    up.error = reason[:2000]
    up.updated_at = utcnow()
