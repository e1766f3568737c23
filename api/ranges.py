"""HTTP Range requests (RFC 9110 §14) for artifact downloads: one byte range.

A syntactically invalid ``Range`` is ignored (the whole file is sent, as the RFC
allows); several ranges are answered with the whole file too; a range that starts
past the end is 416.
"""

from __future__ import annotations

import re

_ONE = re.compile(r"^bytes=(\d*)-(\d*)$")


class Unsatisfiable(Exception):
    pass


def parse_range(header: str | None, size: int) -> tuple[int, int] | None:
    """``(start, end)`` inclusive, or None for "send everything"."""
    if not header:
        return None
    m = _ONE.match(header.strip().replace(" ", ""))
    if not m:
        return None
    a, b = m.groups()
    if a == "" and b == "":
        return None
    if a == "":
        n = int(b)
        if n == 0:
            raise Unsatisfiable
        return max(size - n, 0), size - 1
    start = int(a)
    end = size - 1 if b == "" else min(int(b), size - 1)
    if b != "" and int(b) < start:
        return None
    if start >= size:
        raise Unsatisfiable
    return start, end


def etag_matches(header: str | None, etag: str) -> bool:
    """If-None-Match / If-Range comparison (weak comparison, ``*`` matches)."""
    if not header:
        return False
    tags = [t.strip().removeprefix("W/") for t in header.split(",")]
    return "*" in tags or etag.removeprefix("W/") in tags
