"""The workspace: one directory per job (or per `hullscan run --out DIR`).

Layout::

    inputs.json            the scans: display name, path, sha256, size, declared unit
    inputs/                uploaded scan files (the service copies them here)
    work/<stage>/...       intermediate state of each stage (npz / json)
    <artifact files>       report.json, merged.ply, mesh.ply, surface.step, ... at the top

Every write is atomic (a temporary name in the same directory, then ``os.replace``),
so a stage that is killed and repeated never leaves a half file behind. The
workspace is a plain local directory; the service's storage layer copies it to and
from S3 around each unit of work.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError

INPUTS_MANIFEST = "inputs.json"
WORK_DIR = "work"


@dataclass(frozen=True)
class InputFile:
    """One scan file of a job. ``path`` is relative to the workspace or absolute."""

    name: str
    path: str
    sha256: str
    size: int
    unit: str | None = None


def sha256_file(path: Path) -> str:
    """The sha256 of a file (hex), read in blocks (hashlib.file_digest)."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


class Workspace:
    """A job's directory; see the module docstring for the layout."""

    def __init__(self, root: str | os.PathLike[str]) -> None:
        self.root = Path(root)
        self.root.mkdir(parents=True, exist_ok=True)

    # ------------------------------------------------------------ paths

    def path(self, rel: str) -> Path:
        """Absolute path of a workspace-relative name; refuses to leave the root."""
        p = (self.root / rel).resolve()
        root = self.root.resolve()
        if p != root and root not in p.parents:
            raise ParameterError(f"path {rel!r} leaves the workspace")
        return p

    def work(self, stage: str, name: str = "") -> Path:
        d = self.path(f"{WORK_DIR}/{stage}")
        d.mkdir(parents=True, exist_ok=True)
        return d / name if name else d

    def exists(self, rel: str) -> bool:
        return self.path(rel).exists()

    # ------------------------------------------------------------ atomic writes

    @contextmanager
    def atomic(self, rel: str | Path) -> Iterator[Path]:
        """Yield a temporary path next to ``rel``; on success it replaces ``rel``."""
        target = rel if isinstance(rel, Path) and rel.is_absolute() else self.path(str(rel))
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".part" + target.suffix,
                                   dir=target.parent)
        os.close(fd)
        tmp_path = Path(tmp)
        try:
            yield tmp_path
            os.replace(tmp_path, target)
        finally:
            if tmp_path.exists():
                tmp_path.unlink()

    def write_json(self, rel: str | Path, obj: Any) -> Path:
        """Strict JSON (non-finite floats become null: NaN is not JSON), atomically."""
        text = json.dumps(_finite(obj), indent=2, default=_json_default, allow_nan=False)
        with self.atomic(rel) as tmp:
            tmp.write_text(text)
        return self._abs(rel)

    def read_json(self, rel: str | Path) -> Any:
        return json.loads(self._abs(rel).read_text())

    def write_arrays(self, rel: str | Path, **arrays: np.ndarray | None) -> Path:
        """Save arrays (None values are skipped) as an uncompressed npz, atomically."""
        present = {k: v for k, v in arrays.items() if v is not None}
        with self.atomic(rel) as tmp:
            with open(tmp, "wb") as f:
                np.savez(f, **present)
        return self._abs(rel)

    def read_arrays(self, rel: str | Path) -> dict[str, np.ndarray]:
        with np.load(self._abs(rel), allow_pickle=False) as z:
            return {k: z[k] for k in z.files}

    def _abs(self, rel: str | Path) -> Path:
        return rel if isinstance(rel, Path) and rel.is_absolute() else self.path(str(rel))

    # ------------------------------------------------------------ inputs

    def add_input(self, name: str, source: str | os.PathLike[str], *, copy: bool = True,
                  unit: str | None = None) -> InputFile:
        """Register a scan file; ``copy=False`` references it where it is (CLI runs)."""
        src = Path(source)
        items = self.inputs()
        if copy:
            rel = f"inputs/{len(items):03d}{''.join(src.suffixes[-2:]).lower()}"
            with self.atomic(rel) as tmp:
                shutil.copyfile(src, tmp)
            stored, digest_path = rel, self.path(rel)
        else:
            stored, digest_path = str(src.resolve()), src
        item = InputFile(name=name, path=stored, sha256=sha256_file(digest_path),
                         size=digest_path.stat().st_size, unit=unit)
        self.write_json(INPUTS_MANIFEST, [asdict(i) for i in items + [item]])
        return item

    def set_inputs(self, items: list[InputFile]) -> None:
        self.write_json(INPUTS_MANIFEST, [asdict(i) for i in items])

    def inputs(self) -> list[InputFile]:
        if not self.exists(INPUTS_MANIFEST):
            return []
        return [InputFile(**d) for d in self.read_json(INPUTS_MANIFEST)]

    def input_path(self, item: InputFile) -> Path:
        p = Path(item.path)
        return p if p.is_absolute() else self.path(item.path)

    # ------------------------------------------------------------ state

    def clear_work(self, stages: list[str]) -> None:
        """Remove the intermediate state of the given stages (a restart from a stage)."""
        for s in stages:
            d = self.path(f"{WORK_DIR}/{s}")
            if d.exists():
                shutil.rmtree(d)


def _finite(o: Any) -> Any:
    """``o`` with every non-finite float (NaN, ±inf) replaced by None, recursively."""
    if isinstance(o, float):
        return o if np.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _finite(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_finite(v) for v in o]
    if isinstance(o, np.ndarray):
        return _finite(o.tolist())
    if isinstance(o, np.generic):
        return _finite(o.item())
    if hasattr(o, "to_dict"):
        return _finite(o.to_dict())
    return o


def _json_default(o: Any) -> Any:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, Path):
        return str(o)
    if hasattr(o, "to_dict"):
        return o.to_dict()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
