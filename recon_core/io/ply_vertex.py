"""Binary PLY vertex block -> float64 arrays, in one pass over the bytes.

The vertex block is a packed array of records (Turk 1994: one record per vertex,
properties in header order, no padding). Each output is allocated once in its final
layout (points / normals ``(N, 3)`` float64 C-contiguous, scalars ``(N,)``) and
filled chunk by chunk: for every chunk of ``CHUNK_RECORDS`` records (``CHUNK_BYTES``
of input for wider records; input and outputs well inside one core's L2) the records are read once from the mapped file
and cast straight into the outputs:

- a coordinate trio that is not native float64 (float32, big-endian, integers, mixed) is one
  structured-to-structured ``np.copyto(..., casting="unsafe")`` from a view of the
  records keeping only those three fields (any type, order or byte order) into the
  (m, 3) float64 rows viewed as three float64 fields: one write per output byte, no
  float32 intermediate. Of the numpy kernels we measured it is the fastest: a 2-D
  ``(m, 3)`` cast runs numpy's inner loop 3 elements at a time (2.7x slower in
  cache), per-column casts are 1.2x slower, a contiguous cast followed by a split or
  a ``take`` 1.5-2.3x, ``np.positive``/``einsum`` with ``dtype=float64`` 4-5x;
- a native float64 trio is a copy, done as three strided column copies: numpy's
  structured copy between equal field types takes a slow path (4-5x slower than its
  own float32 cast), and its strided 8-byte copies are 3x slower on unaligned fields
  (a header of any length leaves the records unaligned), so such chunks are first
  copied (one ``memcpy``) into an aligned per-thread buffer unless the file has the
  fields aligned already;
- the unit scale (metres -> mm, ...) is applied in place to the chunk just written,
  while it is in cache (a ``multiply`` straight from the strided source is 1.2x slower);
- the finiteness test is the sum of the chunk (a sum is finite only if every term
  is; an overflowing sum only sends the caller to its exact per-row test), taken on
  the hot chunk instead of a second pass over the file.

We do not hand out column views of one (N, P) float64 block although that cast is
cheaper: strided points cost Open3D's ``Vector3dVector`` several times more, paid by
every later stage. ``CONVERT_THREADS`` workers take blocks of chunks, the next free
block first (numpy releases the GIL in these casts); they shorten the conversion only
when a core is free. Reading the block with ``os.preadv`` into an L2-sized buffer
instead of through the map, and ``madvise`` (``WILLNEED``, ``POPULATE_READ``) on the
map, were measured and gave nothing: the map does not fault per 4 KiB page (22 faults
and 0.4 ms for 24 MB: the kernel maps the page cache's large folios at once), and a
``pread`` copies the same bytes in the kernel instead. ``bench/bench_io.py`` measures
all this against ``numpy.fromfile`` (``--ideas`` for the read variants).
"""

from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .ply_header import PlyElement

#: Records per chunk (8192 records of 24 bytes in, 48 out: 0.6 MB). The finiteness sum
#: re-reads the chunk just written: at 32768 records it already misses the cache on
#: this shared machine (5 ms per 1 M points instead of 2-3); 4096-32768 gave the same
#: total within the noise, below that numpy's per-call overhead grows.
CHUNK_RECORDS = 1 << 13
#: Worker threads for the conversion (1: all in the calling thread). Blocks below
#: ``THREAD_MIN_RECORDS`` records are converted in the calling thread.
CONVERT_THREADS = min(2, len(os.sched_getaffinity(0))) if hasattr(os, "sched_getaffinity") else 1
THREAD_MIN_RECORDS = 1 << 18
#: Threads take the chunks in blocks of this many records, the next free block
#: first: a thread that is descheduled (the machine is shared) leaves its blocks to
#: the other instead of making the caller wait for a fixed share, and the threads
#: write (and page-fault) far-apart parts of the outputs, not alternate chunks.
BLOCK_RECORDS = 1 << 16

#: Source bytes per chunk: records wider than 24 bytes get proportionally fewer per
#: chunk (4096 float64 xyz + normals), so input and outputs stay in L2.
CHUNK_BYTES = 24 * CHUNK_RECORDS

_POOL: ThreadPoolExecutor | None = None


def _pool() -> ThreadPoolExecutor:
    """The worker pool, made on first use (a process forked later makes its own)."""
    global _POOL
    if _POOL is None:
        _POOL = ThreadPoolExecutor(max(CONVERT_THREADS - 1, 1), thread_name_prefix="ply")
    return _POOL


def _forget_pool() -> None:
    # the pool's threads do not survive fork (Celery prefork): the child starts afresh
    global _POOL
    _POOL = None


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_pool)


class _Blocks:
    """Chunk starts handed out block by block to whichever thread asks first."""

    def __init__(self, starts: range, per_block: int):
        self._starts, self._per, self._next = starts, per_block, 0
        self._lock = threading.Lock()

    def chunks(self):
        while True:
            with self._lock:
                b = self._next
                self._next += self._per
            if b >= len(self._starts):
                return
            yield from self._starts[b : b + self._per]


def _chunk_records(itemsize: int) -> int:
    """Records per chunk: ``CHUNK_RECORDS``, fewer for records over 24 bytes."""
    return max(1, min(CHUNK_RECORDS, CHUNK_BYTES // max(itemsize, 1)))


def _field(rec: np.dtype, name: str) -> tuple[np.dtype, int]:
    """(dtype, byte offset) of one property of the record dtype."""
    fields = rec.fields
    if fields is None:
        raise TypeError(f"{rec} is not a record dtype")
    return fields[name][0], int(fields[name][1])


def _fields(rec: np.dtype, names) -> np.dtype:
    """A view dtype of ``rec`` that keeps only ``names`` (offsets and record size kept)."""
    return np.dtype(
        {
            "names": list(names),
            "formats": [_field(rec, n)[0] for n in names],
            "offsets": [_field(rec, n)[1] for n in names],
            "itemsize": rec.itemsize,
        }
    )


def convert_vertices(
    u8: np.ndarray, vertex: PlyElement, roles: dict, offset: int, factor: float
) -> dict:
    """Cast the binary vertex block at ``u8[offset:]`` into the reader's output arrays.

    Returns ``{"points", "normals"?, "intensity"?, "row"?, "col"?, "extra", "_finite"}``;
    ``_finite`` is True when points and normals are known to be all finite (the
    caller then skips its own checks).
    """
    n = vertex.count
    rec = vertex.record_dtype()
    recs = np.ndarray((n,), dtype=rec, buffer=u8, offset=offset)
    # (field-view dtype of the source, field names, (N, 3) output, its 3-field view,
    #  scale, "copy" | "cast")
    trios: list = []
    columns: list = []  # (field name, (N,) output)
    out: dict = {"extra": {}}

    def trio(key, names3, scale):
        dst = np.empty((n, 3))
        f8 = np.dtype([(c, np.float64) for c in names3])
        kind = "copy" if all(_field(rec, c)[0] == np.float64 for c in names3) else "cast"
        trios.append((_fields(rec, names3), names3, dst, dst.view(f8).reshape(n), scale, kind))
        out[key] = dst

    def column(name, dtype):
        dst = np.empty(n, dtype=dtype)
        columns.append((name, dst))
        return dst

    trio("points", roles["points"], factor)
    if "normals" in roles:
        trio("normals", roles["normals"], 1.0)
    if "intensity" in roles:
        out["intensity"] = column(roles["intensity"], np.float64)
    for key in ("row", "col"):
        if key in roles:
            out[key] = column(roles[key], np.int32)
    for e in roles["extra"]:
        out["extra"][e] = column(e, _field(rec, e)[0].newbyteorder("="))

    kinds = {_field(rec, c)[0].kind for k in ("points", "normals") for c in roles.get(k, ())}
    check = "f" in kinds  # integers (even scaled) are always finite

    # Native float64 trios are plain copies: numpy's structured copy between equal
    # field types is 4-5x slower than its cast, and its strided 8-byte copies want
    # aligned fields, so those chunks are first copied (memcpy) to an aligned buffer
    # when that aligns them and the file does not.
    copied = [c for t in trios if t[-1] == "copy" for c in t[1]]
    staged = (
        any(not recs[c].flags.aligned for c in copied)
        and rec.itemsize % 8 == 0
        and all(_field(rec, c)[1] % 8 == 0 for c in copied)
    )
    step = _chunk_records(rec.itemsize)

    def run(starts) -> float:
        total = 0.0
        stage = np.empty(step if staged else 0, dtype=rec)  # 16-byte aligned (malloc)
        stage_u8 = stage.view(np.uint8)
        with np.errstate(over="ignore", invalid="ignore"):  # thread-local: set per worker
            for s in starts:
                e = min(s + step, n)
                src = recs[s:e]
                if staged:
                    np.copyto(stage_u8[: (e - s) * rec.itemsize], src.view(np.uint8))
                    src = stage[: e - s]
                for sdt, names3, dst, dview, scale, kind in trios:
                    if kind == "copy":
                        rows = dst[s:e]
                        for j, c in enumerate(names3):
                            np.copyto(rows[:, j], src[c])
                    else:
                        np.copyto(dview[s:e], src.view(sdt), casting="unsafe")
                    if scale != 1.0:
                        np.multiply(dst[s:e], scale, out=dst[s:e])
                    if check:
                        total += float(np.add.reduce(dst[s:e], axis=None))
                for name, dst in columns:
                    np.copyto(dst[s:e], src[name], casting="unsafe")
        return total

    starts = range(0, n, step)
    threads = CONVERT_THREADS if n >= THREAD_MIN_RECORDS else 1
    if threads > 1:
        pending = _Blocks(starts, max(1, BLOCK_RECORDS // step))
        others = [_pool().submit(run, pending.chunks()) for _ in range(1, threads)]
        try:
            total = run(pending.chunks())
        finally:  # never return (or raise) while a worker still writes the outputs
            rest = [f.result() for f in others]
        total += sum(rest)
    else:
        total = run(starts)
    out["_finite"] = not check or bool(np.isfinite(total))
    return out
