"""Which reader a file needs: by content (magic bytes) first, by extension second.

==========  ==========================================  ===================
format      magic                                        extensions
==========  ==========================================  ===================
ply         ``ply\\n`` / ``ply\\r\\n``                     .ply
pcd         ``# .PCD`` comment or a ``VERSION`` line     .pcd
las / laz   ``LASF`` (laz: LASzip VLR, decided by laspy)  .las .laz
e57         ``ASTM-E57``                                  .e57
text        none (numeric text)                          .xyz .pts .csv .txt .asc
==========  ==========================================  ===================

A ``.gz`` file is decompressed in memory and its payload detected the same way
(PLY, PCD and text only: LAS/LAZ and E57 readers need a seekable file). A file with
a binary format's extension whose magic does not match is rejected ("wrong magic"),
rather than guessed at.
"""

from __future__ import annotations

from pathlib import Path

from ._common import fail

BINARY_EXT = {".ply": "ply", ".pcd": "pcd", ".las": "las", ".laz": "las", ".e57": "e57"}
TEXT_EXT = {".xyz", ".pts", ".csv", ".txt", ".asc"}


def sniff(head: bytes) -> str | None:
    """The format named by the first bytes, or None."""
    if head.startswith(b"ply\n") or head.startswith(b"ply\r\n"):
        return "ply"
    if head.startswith(b"LASF"):
        return "las"
    if head.startswith(b"ASTM-E57"):
        return "e57"
    stripped = head.lstrip()
    if stripped.startswith(b"# .PCD") or stripped.startswith(b"VERSION"):
        return "pcd"
    return None


def detect_format(path: Path, head: bytes, gz_inner: bool = False) -> str:
    """'ply' | 'pcd' | 'las' | 'e57' | 'text', or ScanReadError."""
    name = path.name.lower()
    suffix = Path(name[:-3]).suffix if name.endswith(".gz") else path.suffix.lower()
    found = sniff(head)
    if found is not None:
        if gz_inner and found in ("las", "e57"):
            raise fail(
                path, f"gzip-compressed {found.upper()} is not supported: decompress it first"
            )
        return found
    if suffix in BINARY_EXT:
        return_fmt = BINARY_EXT[suffix]
        raise fail(
            path, f"wrong magic: not a {return_fmt.upper()} file despite the {suffix} extension"
        )
    if suffix in TEXT_EXT:
        return "text"
    if suffix:
        raise fail(path, f"unknown format: unsupported extension {suffix!r} and no known magic")
    raise fail(path, "unknown format: no extension and no known magic")
