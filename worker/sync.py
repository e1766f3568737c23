"""The worker's view of a job's workspace.

Local storage: the workspace *is* ``<storage_root>/jobs/<id>``. S3: a local cache
per worker process (``<worker_cache_dir>/<host>-<pid>/<job id>``), so two units of
one job running side by side never share a directory. Before a step the cache is
brought in line with the job's prefix (objects missing or changed by ETag and size
are downloaded, files gone from the bucket are removed); after it, files the step
created or changed are uploaded (a single PutObject or a multipart upload, atomic
on completion) and files it removed are deleted. A step that dies half-way uploads
nothing, so storage only ever holds whole files.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import time
from pathlib import Path

from recon_core.pipeline.workspace import Workspace
from services.settings import Settings
from services.storage import Storage

MANIFEST = ".sync.json"

Stat = tuple[int, int, int]


def _walk(root: Path) -> dict[str, Stat]:
    out: dict[str, Stat] = {}
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if not d.startswith(".")]
        for fn in filenames:
            if fn.startswith("."):
                continue
            p = Path(dirpath) / fn
            st = p.stat()
            out[p.relative_to(root).as_posix()] = (st.st_size, st.st_mtime_ns, st.st_ino)
    return out


class JobWorkspace:
    """``with JobWorkspace(...) as jw: ... jw.ws ...; jw.commit()``."""

    def __init__(self, settings: Settings, storage: Storage, job_id: str) -> None:
        self.settings, self.storage, self.job_id = settings, storage, job_id
        self.prefix = f"jobs/{job_id}"
        local = storage.local_dir(self.prefix)
        self.cached = local is None
        if local is None:
            base = Path(str(settings.worker_cache_dir)) / f"{socket.gethostname()}-{os.getpid()}"
            self.root = base / job_id
        else:
            self.root = local
        self._snapshot: dict[str, Stat] = {}
        self._etags: dict[str, str] = {}

    def __enter__(self) -> JobWorkspace:
        self.root.mkdir(parents=True, exist_ok=True)
        if self.cached:
            self._pull()
        self.ws = Workspace(self.root)
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    # ------------------------------------------------------------ S3 cache

    def _manifest_path(self) -> Path:
        return self.root / MANIFEST

    def _pull(self) -> None:
        mp = self._manifest_path()
        etags: dict[str, str] = json.loads(mp.read_text()) if mp.exists() else {}
        remote = {o.key[len(self.prefix) + 1:]: o for o in self.storage.list(self.prefix)}
        local = _walk(self.root)
        for rel, obj in remote.items():
            if rel.split("/")[-1].startswith("."):
                continue
            have = local.get(rel)
            if have is not None and etags.get(rel) == obj.etag and have[0] == obj.size:
                continue
            dst = self.root / rel
            dst.parent.mkdir(parents=True, exist_ok=True)
            tmp = dst.with_name(f".{dst.name}.download")
            self.storage.get_file(obj.key, tmp)
            os.replace(tmp, dst)
            etags[rel] = obj.etag
        for rel in set(local) - set(remote):  # removed remotely, or left by a dead step
            (self.root / rel).unlink(missing_ok=True)
            etags.pop(rel, None)
        self._etags = {k: v for k, v in etags.items() if k in remote}
        self._save_manifest()
        self._snapshot = _walk(self.root)
        os.utime(self.root)  # for the cache's age-based cleanup

    def _save_manifest(self) -> None:
        tmp = self.root / f"{MANIFEST}.tmp"
        tmp.write_text(json.dumps(self._etags))
        os.replace(tmp, self._manifest_path())

    def commit(self) -> list[str]:
        """Upload what the step changed, delete what it removed; returns changed names."""
        if not self.cached:
            return []
        now = _walk(self.root)
        changed = sorted(r for r, st in now.items() if self._snapshot.get(r) != st)
        removed = sorted(set(self._snapshot) - set(now))
        for rel in changed:
            info = self.storage.put_file(f"{self.prefix}/{rel}", self.root / rel)
            self._etags[rel] = info.etag
        for rel in removed:
            self.storage.delete(f"{self.prefix}/{rel}")
            self._etags.pop(rel, None)
        self._save_manifest()
        self._snapshot = _walk(self.root)
        return changed

    def drop_cache(self) -> None:
        if self.cached:
            shutil.rmtree(self.root, ignore_errors=True)


def prune_cache(settings: Settings, max_age_s: float = 24 * 3600) -> None:
    """Remove cached job directories untouched for ``max_age_s``."""
    base = Path(str(settings.worker_cache_dir))
    if not base.is_dir():
        return
    cutoff = time.time() - max_age_s
    for proc_dir in base.iterdir():
        if not proc_dir.is_dir():
            continue
        for job_dir in proc_dir.iterdir():
            if job_dir.is_dir() and job_dir.stat().st_mtime < cutoff:
                shutil.rmtree(job_dir, ignore_errors=True)
