"""A job's input scans in storage: ``jobs/<id>/inputs/<NNN><ext>`` and ``inputs.json``.

The names are generated (position and extension); the client's file name is only
the ``name`` label in ``inputs.json``, which is the pipeline's
:class:`recon_core.pipeline.workspace.InputFile` list.
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

from sqlalchemy.orm import Session

from .errors import Conflict, NotFound
from .jobs import InputSpec
from .models import Upload
from .storage import Storage
from .uploads import data_key


def input_rel(position: int, ext: str) -> str:
    return f"inputs/{position:03d}{ext}"


def job_key(job_id: str, rel: str) -> str:
    return f"jobs/{job_id}/{rel}"


def attach_uploads(s: Session, storage: Storage, *, tenant_id: str, job_id: str,
                   refs: list[tuple[str, str | None]]) -> list[InputSpec]:
    """Copy completed uploads into the job's inputs and mark them as the job's.

    ``refs`` are ``(upload_id, unit or None)``; another tenant's upload is 404, an
    incomplete or already used one 409.
    """
    specs: list[InputSpec] = []
    seen: set[str] = set()
    ups: list[Upload] = []
    for upload_id, _ in refs:
        up = s.get(Upload, upload_id, with_for_update=True)
        if up is None or up.tenant_id != tenant_id:
            raise NotFound(f"upload {upload_id} not found", upload_id=upload_id)
        if upload_id in seen:
            raise Conflict(f"upload {upload_id} is listed twice", upload_id=upload_id)
        seen.add(upload_id)
        if up.status != "complete":
            raise Conflict(f"{up.filename}: upload {upload_id} is {up.status}, not complete",
                           code="upload_incomplete", upload_id=upload_id)
        if up.job_id is not None:
            raise Conflict(f"{up.filename}: upload {upload_id} already belongs to job "
                           f"{up.job_id}", code="upload_used", upload_id=upload_id)
        ups.append(up)
    for k, ((_, unit), up) in enumerate(zip(refs, ups, strict=True)):
        rel = input_rel(k, up.ext)
        storage.copy(data_key(up.id, up.ext), job_key(job_id, rel))
        up.job_id = job_id
        specs.append(InputSpec(name=up.filename, path=rel, sha256=up.sha256, size=up.size,
                               unit=unit or up.unit))
    return specs


def write_manifest(storage: Storage, job_id: str, specs: list[InputSpec]) -> None:
    """``inputs.json`` in the layout of ``recon_core.pipeline.workspace.InputFile``."""
    storage.put_bytes(job_key(job_id, "inputs.json"),
                      json.dumps([asdict(x) for x in specs], indent=2).encode())


def store_inline(storage: Storage, job_id: str, position: int, ext: str, local: Path) -> str:
    """Put a (probed) file of a multipart job into the job's inputs; returns its path."""
    rel = input_rel(position, ext)
    storage.put_file(job_key(job_id, rel), local)
    return rel
