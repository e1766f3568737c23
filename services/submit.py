"""Submitting a job: validate the parameters and the callback, take the inputs (uploads
or a multipart request's files), write them and ``inputs.json`` into the job's storage
prefix, create the rows, queue the first step; ``Idempotency-Key`` replays.

Everything is checked before anything is queued: a scan whose header does not parse,
an unsupported format, a file too large, invalid parameters raise here (4xx) and leave
no job, no step and no file behind.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any, BinaryIO, Protocol

from pydantic import ValidationError
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from .db import session_scope
from .errors import Conflict, Invalid, TooLarge
from .inputs import attach_uploads, store_inline, write_manifest
from .jobs import InputSpec, JobRows, create_job, find_idempotent, load_job_rows
from .models import new_id
from .queue import send_steps
from .settings import Settings
from .storage import Storage
from .uploads import check_unit, display_name, probe, scan_ext
from .webhooks import validate_callback_url


class FilePart(Protocol):
    """A multipart file as the web framework gives it (name and a readable file)."""

    filename: str | None
    file: BinaryIO


def validate_params(raw: Any) -> dict[str, Any]:
    from recon_core.params import PipelineParams

    try:
        return PipelineParams.model_validate(raw).model_dump(mode="json")
    except ValidationError as e:
        errs = [{"loc": list(x["loc"]), "msg": x["msg"], "type": x["type"]} for x in e.errors()]
        first = errs[0]
        where = ".".join(str(p) for p in first["loc"]) or "params"
        raise Invalid(f"params.{where}: {first['msg']}", code="invalid_parameters",
                      errors=errs) from e


def request_fingerprint(params: dict[str, Any], callback: str | None,
                        inputs: list[Any]) -> str:
    """What makes two requests "the same" for ``Idempotency-Key``."""
    blob = json.dumps({"p": params, "c": callback, "i": inputs}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()


def _replay(s: Session, tenant_id: str, key: str, fingerprint: str) -> JobRows | None:
    j = find_idempotent(s, tenant_id, key)
    if j is None:
        return None
    if j.deleted_at is not None:
        raise Conflict(f"Idempotency-Key {key!r} belongs to a deleted job",
                       code="idempotency_key_reused")
    if j.fingerprint != fingerprint:
        raise Invalid(f"Idempotency-Key {key!r} was used with a different request",
                      code="idempotency_key_reused")
    return _rows(s, j.id)


def _rows(s: Session, job_id: str) -> JobRows:
    s.flush()
    return load_job_rows(s, [job_id])[job_id]


def submit_job(settings: Settings, storage: Storage, tenant_id: str, *, params: dict[str, Any],
               callback: str | None, key: str | None, fingerprint: str,
               refs: list[tuple[str, str | None]] | None = None,
               staged: list[tuple[InputSpec, str, Path]] | None = None
               ) -> tuple[JobRows, bool]:
    """Create the job (rows, inputs in storage, manifest) and queue it.

    Returns (job, replayed). ``refs`` are uploads; ``staged`` are probed local files
    of a multipart request as (spec without path, extension, local path).
    """
    url = str(settings.database_url)
    job_id = new_id()
    steps = []
    attached: list[str] = []
    try:
        with session_scope(url, write=True) as s:
            if key:
                hit = _replay(s, tenant_id, key, fingerprint)
                if hit is not None:
                    return hit, True
            if refs is not None:
                try:
                    specs = attach_uploads(s, storage, tenant_id=tenant_id, job_id=job_id,
                                           refs=refs)
                except Conflict as e:
                    if key and e.code == "upload_used":
                        s.rollback()
                        hit = _replay(s, tenant_id, key, fingerprint)
                        if hit is not None:
                            return hit, True
                    raise
                attached = [r[0] for r in refs]
            else:
                specs = []
                for k, (spec, ext, local) in enumerate(staged or []):
                    rel = store_inline(storage, job_id, k, ext, local)
                    specs.append(InputSpec(spec.name, rel, spec.sha256, spec.size, spec.unit))
            write_manifest(storage, job_id, specs)
            job, steps = create_job(s, tenant_id=tenant_id, inputs=specs, params=params,
                                    until=params.get("until", "report"),
                                    callback_url=callback, idempotency_key=key,
                                    fingerprint=fingerprint, job_id=job_id)
            out = JobRows(job, list(job.stages), list(job.inputs), [])
    except IntegrityError:
        storage.delete_prefix(f"jobs/{job_id}")
        if key:
            with session_scope(url) as s:
                hit = _replay(s, tenant_id, key, fingerprint)
                if hit is not None:
                    return hit, True
        raise
    except BaseException:
        storage.delete_prefix(f"jobs/{job_id}")
        raise
    send_steps(settings, steps)
    for uid in attached:  # the job holds its own copies now
        storage.delete_prefix(f"uploads/{uid}")
    return out, False


def check_callback(settings: Settings, url: str | None) -> str | None:
    if url is None or url == "":
        return None
    try:
        return validate_callback_url(url, bool(settings.webhook_allow_private))
    except ValueError as e:
        raise Invalid(f"callback_url: {e}", code="invalid_callback_url") from e


def stage_file(f: FilePart, unit: str | None, settings: Settings, tmp: Path,
                k: int) -> tuple[InputSpec, str, Path]:
    name = display_name(f.filename)
    ext = scan_ext(f.filename)
    check_unit(unit, name)
    local = tmp / f"{k:03d}{ext}"
    h = hashlib.sha256()
    n = 0
    f.file.seek(0)
    with open(local, "wb") as out:
        while block := f.file.read(1 << 20):
            n += len(block)
            if n > settings.max_inline_bytes:
                raise TooLarge(f"{name}: larger than {settings.max_inline_bytes} bytes; use a "
                               "resumable upload (POST /v1/uploads)", file=name)
            h.update(block)
            out.write(block)
    if n == 0:
        raise Invalid(f"{name}: a zero-byte file is not a scan", code="empty_file", file=name)
    probe(local, name)
    return InputSpec(name=name, path="", sha256=h.hexdigest(), size=n, unit=unit), ext, local


