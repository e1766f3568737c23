"""Which files of a workspace are artifacts, and their media types.

The stages decide which outputs exist; the artifacts are the files at the top of the
workspace and in ``sections/`` (never ``inputs/`` or ``work/``, nor temporary
``.name.part`` files). The service lists and serves exactly these.
"""

from __future__ import annotations

from pathlib import Path

MEDIA_TYPES: dict[str, str] = {
    ".step": "model/step", ".stp": "model/step",
    ".igs": "model/iges", ".iges": "model/iges",
    ".3dm": "model/vnd.3dm",
    ".ply": "application/ply",
    ".stl": "model/stl",
    ".obj": "model/obj",
    ".json": "application/json",
    ".csv": "text/csv; charset=utf-8",
    ".txt": "text/plain; charset=utf-8",
    ".dxf": "image/vnd.dxf",
    ".png": "image/png",
    ".svg": "image/svg+xml",
    ".html": "text/html; charset=utf-8",
    ".npz": "application/octet-stream",
    ".xyz": "text/plain; charset=utf-8",
    ".pdf": "application/pdf",
    ".zip": "application/zip",
}

ARTIFACT_DIRS = ("sections",)
NOT_ARTIFACTS = frozenset({"inputs.json", "job.json"})


def media_type(name: str) -> str:
    return MEDIA_TYPES.get(Path(name).suffix.lower(), "application/octet-stream")


def is_artifact(rel: str) -> bool:
    """``rel`` is a workspace-relative POSIX path."""
    parts = rel.split("/")
    if any(p.startswith(".") for p in parts) or rel in NOT_ARTIFACTS:
        return False
    if len(parts) == 1:
        return True
    return len(parts) == 2 and parts[0] in ARTIFACT_DIRS


def artifact_paths(root: Path) -> list[Path]:
    """Artifact files under a local workspace root, sorted by relative name."""
    root = Path(root)
    out = [p for p in root.iterdir() if p.is_file() and is_artifact(p.name)] \
        if root.is_dir() else []
    for d in ARTIFACT_DIRS:
        sub = root / d
        if sub.is_dir():
            out += [p for p in sub.iterdir() if p.is_file() and is_artifact(f"{d}/{p.name}")]
    return sorted(out, key=lambda p: p.relative_to(root).as_posix())
