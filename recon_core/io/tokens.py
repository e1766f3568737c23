"""Walking variable-length records without a per-record Python loop.

Binary PLY list properties (``range_grid``, faces) and LZF streams are sequences
of records whose length is only known once the record's first byte is read, so
record *k+1* starts where record *k* ends. Given, for every byte position ``p``,
where the next record would start if one started at ``p`` (``step[p] > p``), the
record starts are the orbit of the first position under ``step``.

We find that orbit by pointer doubling, block by block: inside a block of ``B``
positions the tables ``J_0 = step``, ``J_{k+1} = J_k[J_k]`` give the positions
``2^k`` records ahead, and the orbit is rebuilt top-down as
``S_k = S_{k+1} ∪ J_k(S_{k+1})`` (the records whose index is a multiple of ``2^k``),
from ``S_K = {entry}``. That is O(B log B) vectorised work and O(B log B) memory
per block, with one Python iteration per block and per level.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

BLOCK = 1 << 16


StepFn = Callable[[int, int], np.ndarray]


def orbit(
    step: StepFn,
    start: int,
    stop: int,
    max_records: int | None = None,
    block: int = BLOCK,
) -> tuple[np.ndarray, int]:
    """Record starts ``s_0 = start, s_{i+1} = step(s_i)`` while ``s_i < stop``.

    Args:
        step: ``step(lo, hi)`` gives the (hi - lo,) int64 next-record positions for a
            record starting at each of ``lo .. hi-1`` (each > its position). It is
            called per block, so memory stays O(block log block).
        start, stop: the byte range to walk.
        max_records: stop after this many records (the rest of the range belongs to
            something else, e.g. the next PLY element).

    Returns:
        (starts (K,) int64 increasing, end) where ``end`` is the first position of the
        orbit at or beyond ``stop`` (or after the last kept record); a well-formed
        stream has ``end == stop``.
    """
    pieces: list[np.ndarray] = []
    pos = int(start)
    found_total = 0
    while pos < stop and (max_records is None or found_total < max_records):
        b0 = pos
        b1 = min(stop, b0 + block)
        size = b1 - b0
        targets = step(b0, b1)
        nxt = np.empty(size + 1, dtype=np.int32)
        np.minimum(targets - b0, size, out=nxt[:size], casting="unsafe")
        nxt[size] = size  # the exit sentinel maps to itself
        tables = [nxt]
        while (1 << len(tables)) < size:
            t = tables[-1]
            tables.append(t[t])
        found = np.zeros(1, dtype=np.int32)  # the block's entry, local index 0
        for t in reversed(tables):
            jumped = t[found]
            found = np.concatenate((found, jumped[jumped < size]))
        found.sort()
        if max_records is not None and found_total + found.size > max_records:
            found = found[: max_records - found_total]
        pieces.append(found.astype(np.int64) + b0)
        found_total += int(found.size)
        pos = int(targets[int(found[-1])])
    starts = np.concatenate(pieces) if pieces else np.zeros(0, dtype=np.int64)
    return starts, pos
