"""`Client`: the hullscan HTTP API from Python (httpx, synchronous).

    from hullscan.client import Client
    with Client("http://127.0.0.1:8000", api_key) as c:
        job = c.submit(["st1.ply", "st2.ply"], params={"object": {"kind": "propeller"}})
        job = c.wait(job.id, progress=lambda p: ...)
        c.download(job.id, "surface.step", "out/")

Uploads are resumable (``POST /v1/uploads`` → ``PUT`` chunks with ``Content-Range``
→ ``POST .../complete``): the upload id is remembered in a `ResumeStore`, so a
dropped connection, or a new process, continues from the ``Upload-Offset`` the
service reports instead of starting again. Jobs are created with an
``Idempotency-Key`` (derived from the inputs and parameters unless given), so a
retried submission is the same job. Downloads resume with ``Range`` +
``If-Range`` and are checked against the artifact's sha256.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

import httpx

from .errors import ApiError, ClientError, TransferError, WaitTimeout, api_error, response_body
from .resume import ResumeStore
from .sse import parse_sse
from .transfer import BytesProgress, file_sha256, stream_to_part
from .types import ArtifactInfo, JobEvent, JobInfo, JobProgress, UploadInfo

JobProgressFn = Callable[[JobProgress], None]

DEFAULT_CHUNK = 8 << 20
RETRYABLE = (httpx.TransportError,)


class Client:
    """A connection to one hullscan service with one API key."""

    def __init__(self, base_url: str, api_key: str, *, timeout: float = 60.0,
                 retries: int = 5, chunk_bytes: int = DEFAULT_CHUNK,
                 resume_store: ResumeStore | None = None,
                 transport: httpx.BaseTransport | None = None) -> None:
        if not api_key:
            raise ClientError("an API key is needed (hullscan keys create <tenant>)")
        self.base_url = base_url.rstrip("/")
        self.retries, self.chunk_bytes = retries, chunk_bytes
        self.resume = resume_store if resume_store is not None else ResumeStore()
        self.http = httpx.Client(base_url=self.base_url, timeout=timeout, transport=transport,
                                 headers={"Authorization": f"Bearer {api_key}",
                                          "User-Agent": "hullscan-client/1"})

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self.http.close()

    # ------------------------------------------------------------ plumbing

    def _request(self, method: str, url: str, *, ok: tuple[int, ...] = (200,),
                 retry: bool = True, **kw: Any) -> httpx.Response:
        """One request; transport errors are retried with back-off if ``retry``."""
        for attempt in range(self.retries + 1):
            try:
                r = self.http.request(method, url, **kw)
            except RETRYABLE as e:
                if not retry or attempt == self.retries:
                    raise TransferError(f"{method} {url}: {type(e).__name__}: {e}") from e
                time.sleep(min(0.2 * 2 ** attempt, 5.0))
                continue
            if r.status_code in ok:
                return r
            raise api_error(r)
        raise AssertionError("unreachable")

    # ------------------------------------------------------------ uploads

    def upload(self, path: str | os.PathLike[str], *, unit: str | None = None,
               progress: BytesProgress | None = None, filename: str | None = None,
               sha256: str | None = None) -> UploadInfo:
        """Upload one scan file (resuming an earlier attempt); returns the completed upload."""
        p = Path(path)
        if not p.is_file():
            raise TransferError(f"{p}: no such file")
        size = p.stat().st_size
        name = filename or p.name
        digest = sha256 or file_sha256(p)
        key = self.resume.key(self.base_url, digest, size, name)
        up = self._resumable(key, unit)
        if up is None:
            body: dict[str, Any] = {"filename": name, "size": size, "sha256": digest}
            if unit:
                body["unit"] = unit
            up = UploadInfo.from_json(self._request("POST", "/v1/uploads", json=body,
                                                    ok=(201,)).json())
            self.resume.put(key, up.id)
        if up.status == "receiving":
            self._send(p, up, progress)
            r = self._request("POST", f"/v1/uploads/{up.id}/complete")
            up = UploadInfo.from_json(r.json())
        if progress:
            progress(size, size)
        return up

    def _resumable(self, key: str, unit: str | None) -> UploadInfo | None:
        uid = self.resume.get(key)
        if uid is None:
            return None
        try:
            up = self.get_upload(uid)
        except ApiError as e:
            if e.status in (401, 403):
                raise
            self.resume.forget(key)
            return None
        if up.status == "failed" or up.job_id is not None or up.unit != unit:
            self.resume.forget(key)
            return None
        return up

    def _send(self, p: Path, up: UploadInfo, progress: BytesProgress | None) -> None:
        chunk = max(min(self.chunk_bytes, up.chunk_max_bytes), up.chunk_min_bytes, 1)
        off, failures = up.received, 0
        with open(p, "rb") as f:
            while off < up.size:
                if progress:
                    progress(off, up.size)
                f.seek(off)
                part = f.read(min(chunk, up.size - off))
                if not part:
                    raise TransferError(f"{p}: file is shorter than when the upload began")
                rng = f"bytes {off}-{off + len(part) - 1}/{up.size}"
                try:
                    r = self.http.put(f"/v1/uploads/{up.id}", content=part, headers={
                        "Content-Range": rng, "Content-Type": "application/octet-stream"})
                except RETRYABLE as e:
                    failures += 1
                    if failures > self.retries:
                        raise TransferError(f"{p}: upload kept failing at byte {off}: {e}") from e
                    time.sleep(min(0.2 * 2 ** failures, 5.0))
                    off = self._offset(up.id)
                    continue
                if r.status_code == 409 and response_body(r).get("code") == "offset_mismatch":
                    off = self._offset(up.id)  # another attempt got further: follow it
                    continue
                if r.status_code != 200:
                    raise api_error(r)
                off, failures = int(r.json()["received"]), 0

    def _offset(self, upload_id: str) -> int:
        r = self._request("HEAD", f"/v1/uploads/{upload_id}")
        return int(r.headers["Upload-Offset"])

    def get_upload(self, upload_id: str) -> UploadInfo:
        return UploadInfo.from_json(self._request("GET", f"/v1/uploads/{upload_id}").json())

    # ------------------------------------------------------------ jobs

    def create_job(self, uploads: Sequence[UploadInfo | str], params: dict[str, Any] | None = None,
                   *, idempotency_key: str | None = None,
                   callback_url: str | None = None) -> JobInfo:
        """``POST /v1/jobs`` from completed uploads. Without ``idempotency_key`` one is
        derived from the uploads and parameters, so retrying returns the same job."""
        ids = [u.id if isinstance(u, UploadInfo) else u for u in uploads]
        units = [u.unit if isinstance(u, UploadInfo) else None for u in uploads]
        body: dict[str, Any] = {"inputs": [{"upload_id": i, **({"unit": u} if u else {})}
                                           for i, u in zip(ids, units, strict=True)],
                                "params": params or {}}
        if callback_url:
            body["callback_url"] = callback_url
        key = idempotency_key or "auto-" + hashlib.sha256(
            json.dumps(body, sort_keys=True).encode()).hexdigest()[:40]
        r = self._request("POST", "/v1/jobs", json=body, ok=(202,),
                          headers={"Idempotency-Key": key})
        return JobInfo.from_json(r.json())

    def submit(self, paths: Sequence[str | os.PathLike[str]], params: dict[str, Any] | None = None,
               *, unit: str | None = None, idempotency_key: str | None = None,
               callback_url: str | None = None,
               progress: Callable[[str, int, int], None] | None = None) -> JobInfo:
        """Upload every scan (resumably), then create the job. ``progress(name, done, total)``."""
        ups = []
        for path in paths:
            name = Path(path).name
            cb = (lambda d, t, _n=name: progress(_n, d, t)) if progress else None
            ups.append(self.upload(path, unit=unit, progress=cb))
        job = self.create_job(ups, params, idempotency_key=idempotency_key,
                              callback_url=callback_url)
        for path, up in zip(paths, ups, strict=True):  # attached: nothing left to resume
            self.resume.forget(self.resume.key(self.base_url, up.sha256, up.size,
                                               Path(path).name))
        return job

    def job(self, job_id: str) -> JobInfo:
        return JobInfo.from_json(self._request("GET", f"/v1/jobs/{job_id}").json())

    def jobs(self, status: str | None = None, limit: int = 50) -> list[JobInfo]:
        q: dict[str, Any] = {"limit": limit, **({"status": status} if status else {})}
        return [JobInfo.from_json(j) for j in
                self._request("GET", "/v1/jobs", params=q).json()["items"]]

    def cancel(self, job_id: str) -> JobInfo:
        return JobInfo.from_json(self._request("POST", f"/v1/jobs/{job_id}/cancel",
                                               ok=(202,)).json())

    def restart(self, job_id: str, from_stage: str | None = None,
                params: dict[str, Any] | None = None) -> JobInfo:
        body = {k: v for k, v in (("from_stage", from_stage), ("params", params)) if v is not None}
        return JobInfo.from_json(self._request("POST", f"/v1/jobs/{job_id}/restart", json=body,
                                               ok=(202,)).json())

    def report(self, job_id: str) -> dict[str, Any]:
        return self._request("GET", f"/v1/jobs/{job_id}/report").json()  # type: ignore[no-any-return]

    def options(self) -> dict[str, Any]:
        return self._request("GET", "/v1/options").json()  # type: ignore[no-any-return]

    # ------------------------------------------------------------ events and waiting

    def events(self, job_id: str, wait_s: float = 300.0) -> Iterator[JobEvent]:
        """The job's server-sent events until ``end``, ``timeout`` or ``deleted``."""
        with self.http.stream("GET", f"/v1/jobs/{job_id}/events", params={"wait": wait_s},
                              timeout=httpx.Timeout(30.0, read=60.0)) as r:
            if r.status_code != 200:
                r.read()
                raise api_error(r)
            yield from parse_sse(r.iter_lines())

    def wait(self, job_id: str, *, timeout: float | None = None,
             progress: JobProgressFn | None = None) -> JobInfo:
        """Follow the event stream until the job is finished; returns the final job.

        Reconnects when the stream drops or times out; raises `WaitTimeout` after
        ``timeout`` seconds (None: no limit)."""
        t0 = time.monotonic()
        state: dict[str, Any] = {"status": "queued", "progress": 0.0, "stage": None,
                                 "stage_progress": None, "message": None}
        failures = 0
        while True:
            left = None if timeout is None else timeout - (time.monotonic() - t0)
            if left is not None and left <= 0:
                raise WaitTimeout(f"job {job_id} not finished after {timeout} s", self.job(job_id))
            try:
                for ev in self.events(job_id, wait_s=max(min(left or 300.0, 300.0), 0.5)):
                    _apply(state, ev)
                    if progress:
                        progress(JobProgress(job_id, state["status"], state["progress"],
                                             state["stage"], state["stage_progress"],
                                             state["message"], ev.event))
                    if ev.event == "end":
                        return JobInfo.from_json(ev.data)
                    if ev.event == "deleted":
                        raise ApiError(404, "job_deleted", f"job {job_id} was deleted")
                failures = 0
            except (httpx.TransportError, httpx.StreamError) as e:
                failures += 1
                if failures > self.retries:
                    raise TransferError(f"event stream of job {job_id}: {e}") from e
                time.sleep(min(0.2 * 2 ** failures, 5.0))
            job = self.job(job_id)
            if job.done:
                return job

    # ------------------------------------------------------------ downloads

    def artifacts(self, job_id: str) -> list[ArtifactInfo]:
        return list(self.job(job_id).artifacts)

    def download(self, job_id: str, name: str, dest: str | os.PathLike[str], *,
                 progress: BytesProgress | None = None) -> Path:
        """Download artifact ``name`` to ``dest`` (a directory, or a file path).

        An interrupted download leaves ``<file>.part``; the next call continues it
        with ``Range`` (``If-Range`` on the ETag: a changed artifact restarts). The
        result is checked against the artifact's sha256; an up-to-date file is kept."""
        art = next((a for a in self.artifacts(job_id) if a.name == name), None)
        if art is None:
            raise ApiError(404, "artifact_not_found", f"job {job_id} has no artifact {name!r}")
        d = Path(dest)
        target = d / Path(name).name if d.is_dir() or str(dest).endswith(os.sep) else d
        target.parent.mkdir(parents=True, exist_ok=True)
        if target.is_file() and target.stat().st_size == art.size and \
                file_sha256(target) == art.sha256:
            if progress:
                progress(art.size, art.size)
            return target
        part = target.with_name(target.name + ".part")
        digest = ""
        for attempt in range(self.retries + 1):
            have = part.stat().st_size if part.exists() else 0
            if have > art.size:
                part.unlink()
                have = 0
            headers = {"Range": f"bytes={have}-", "If-Range": f'"{art.sha256}"'} \
                if 0 < have < art.size else {}
            try:
                digest = stream_to_part(self.http, art, part, have if headers else 0, headers,
                                        progress)
                break
            except RETRYABLE as e:
                if attempt == self.retries:
                    raise TransferError(f"{name}: download kept failing: {e}") from e
                time.sleep(min(0.2 * 2 ** attempt, 5.0))
        if part.stat().st_size != art.size or digest != art.sha256:
            part.unlink()
            raise TransferError(f"{name}: downloaded bytes do not match the artifact's sha256")
        os.replace(part, target)
        return target

    def download_all(self, job_id: str, dest: str | os.PathLike[str], *,
                     progress: Callable[[str, int, int], None] | None = None) -> list[Path]:
        """Every artifact of the job into directory ``dest``."""
        d = Path(dest)
        d.mkdir(parents=True, exist_ok=True)
        out = []
        for a in self.artifacts(job_id):
            cb = (lambda x, t, _n=a.name: progress(_n, x, t)) if progress else None
            sub = d / a.name
            sub.parent.mkdir(parents=True, exist_ok=True)
            out.append(self.download(job_id, a.name, sub, progress=cb))
        return out


def _apply(state: dict[str, Any], ev: JobEvent) -> None:
    d = ev.data
    if ev.event in ("job", "end"):
        state["status"], state["progress"] = d.get("status"), d.get("progress", 0.0)
        state["stage"] = d.get("current_stage")
    elif ev.event == "status":
        state["status"] = d.get("status")
    elif ev.event == "stage":
        state["stage"], state["message"] = d.get("stage"), f"{d.get('stage')} {d.get('status')}"
    elif ev.event == "progress":
        state["progress"] = d.get("progress") or state["progress"]
        state["stage"] = d.get("stage") or state["stage"]
        state["stage_progress"], state["message"] = d.get("stage_progress"), d.get("message")
