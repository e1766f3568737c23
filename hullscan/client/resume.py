"""Where an interrupted upload stopped: a small JSON file of upload ids.

An upload is identified by the service, the file's sha256, size and name; a new
process (or the same one after a dropped connection) finds the upload id here, asks
the service how many bytes arrived (``HEAD /v1/uploads/{id}``) and continues from
there. The file is rewritten atomically; a damaged file is treated as empty.
"""

from __future__ import annotations

import json
import os
import tempfile
import threading
from pathlib import Path


def default_state_path() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "hullscan" / "uploads.json"


class ResumeStore:
    """Upload ids by ``(base_url, sha256, size, filename)``."""

    def __init__(self, path: str | os.PathLike[str] | None = None) -> None:
        self.path = Path(path) if path is not None else default_state_path()
        self._lock = threading.Lock()

    @staticmethod
    def key(base_url: str, sha256: str, size: int, filename: str) -> str:
        return f"{base_url.rstrip('/')}|{sha256}|{size}|{filename}"

    def _read(self) -> dict[str, str]:
        try:
            d = json.loads(self.path.read_text())
        except (OSError, ValueError):
            return {}
        return {str(k): str(v) for k, v in d.items()} if isinstance(d, dict) else {}

    def _write(self, d: dict[str, str]) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".uploads.", dir=self.path.parent)
        with os.fdopen(fd, "w") as f:
            json.dump(d, f, indent=1)
        os.replace(tmp, self.path)

    def get(self, key: str) -> str | None:
        with self._lock:
            return self._read().get(key)

    def put(self, key: str, upload_id: str) -> None:
        with self._lock:
            d = self._read()
            d[key] = upload_id
            self._write(d)

    def forget(self, key: str) -> None:
        with self._lock:
            d = self._read()
            if d.pop(key, None) is not None:
                self._write(d)
