"""Atomic file writes: write beside the target under a temporary name, then move."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from ..errors import ExportError


@contextlib.contextmanager
def atomic_target(path: str | os.PathLike) -> Iterator[str]:
    """A temporary path beside ``path``, moved onto ``path`` (``os.replace``) when the
    block succeeds; removed when it fails, so no partial file is ever left."""
    target = Path(path)
    if not target.parent.is_dir():
        raise ExportError(f"{target}: directory {target.parent} does not exist")
    if target.is_dir():
        raise ExportError(f"{target}: is a directory")
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    os.close(fd)
    try:
        yield tmp
        if os.path.getsize(tmp) == 0:
            raise ExportError(f"{target}: the writer produced an empty file")
        os.replace(tmp, target)
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
