"""Byte transfers of the client: file hashes and the resumable artifact stream."""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from .errors import api_error
from .types import ArtifactInfo

BytesProgress = Callable[[int, int], None]
"""``(bytes_done, bytes_total)`` of an upload or download."""


def file_sha256(path: Path) -> str:
    """The sha256 of a file (hex), read in blocks (hashlib.file_digest)."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def stream_to_part(http: httpx.Client, art: ArtifactInfo, part: Path, have: int,
                   headers: dict[str, str], progress: BytesProgress | None) -> str:
    """Stream the artifact into ``part`` (appending after ``have`` bytes on a 206);
    returns the sha256 of the whole file, hashed as it arrives."""
    h = hashlib.sha256()
    with http.stream("GET", art.url, headers=headers) as r:
        if r.status_code == 200:
            have, mode = 0, "wb"
        elif r.status_code == 206:
            mode = "ab"
            with open(part, "rb") as old:
                while block := old.read(1 << 20):
                    h.update(block)
        else:
            r.read()
            raise api_error(r)
        # hash block k in a thread (hashlib releases the GIL) while block k + 1 arrives
        with open(part, mode) as f, ThreadPoolExecutor(1) as pool:
            pending = None
            for block in r.iter_bytes(1 << 20):
                f.write(block)
                if pending is not None:
                    pending.result()
                pending = pool.submit(h.update, block)
                have += len(block)
                if progress:
                    progress(have, art.size)
            if pending is not None:
                pending.result()
    return h.hexdigest()
