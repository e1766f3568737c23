"""LZF decompression (Marc Lehmann's liblzf format), vectorised with numpy.

PCL writes ``DATA binary_compressed`` PCD files with LZF. The stream is a sequence
of tokens; a control byte ``c`` starts each one:

- ``c < 32``: a literal run of ``c + 1`` bytes follows;
- otherwise a back reference: length ``L = c >> 5`` (``L == 7``: add the next byte),
  offset ``((c & 31) << 8) + next byte + 1`` (at most 8192), copying ``L + 2``
  bytes from that far back in the output (the copy may overlap itself).

Token starts are found with :func:`recon_core.io.tokens.orbit`. The output is then
resolved in windows: every output byte is either a literal (its value is known) or a
pointer to an earlier output byte; pointer jumping (``r <- r[r]``) resolves chains in
O(log depth) gathers. Because offsets are at most 8192, a window only points into
itself or into already resolved output.
"""

from __future__ import annotations

import numpy as np

from .tokens import orbit

#: Output bytes resolved per window (bounds the temporaries to ~40 bytes per byte).
WINDOW = 1 << 22


class LZFError(ValueError):
    """A malformed LZF stream (the callers turn it into ScanReadError)."""


def lzf_decompress(data: bytes | memoryview | np.ndarray, out_len: int) -> np.ndarray:
    """Decompress an LZF stream into exactly ``out_len`` bytes ((out_len,) uint8)."""
    src = np.frombuffer(data, dtype=np.uint8) if not isinstance(data, np.ndarray) else data
    n = int(src.size)
    if out_len == 0 and n == 0:
        return np.zeros(0, dtype=np.uint8)
    if n == 0:
        raise LZFError("empty compressed stream")
    c = src.astype(np.int64)

    def step(lo: int, hi: int) -> np.ndarray:
        cc = c[lo:hi]
        size = np.where(cc < 32, cc + 2, np.where((cc >> 5) == 7, 3, 2))
        return np.arange(lo, hi, dtype=np.int64) + size

    starts, end = orbit(step, 0, n)
    if end != n:
        raise LZFError(f"the last token runs {end - n} bytes past the end of the stream")

    ctrl = c[starts]
    lit = ctrl < 32
    b1 = np.where(starts + 1 < n, c[np.minimum(starts + 1, n - 1)], 0)
    b2 = np.where(starts + 2 < n, c[np.minimum(starts + 2, n - 1)], 0)
    length = ctrl >> 5
    longref = length == 7
    ref_len = np.where(longref, length + b1, length) + 2
    offset = ((ctrl & 31) << 8) + np.where(longref, b2, b1) + 1
    tok_len = np.where(lit, ctrl + 1, ref_len)
    tok_end = np.cumsum(tok_len)
    total = int(tok_end[-1])
    if total != out_len:
        raise LZFError(f"stream decodes to {total} bytes, header says {out_len}")
    tok_start = tok_end - tok_len
    bad = ~lit & (offset > tok_start)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise LZFError(f"back reference before the start of the output at token {k}")

    out = np.empty(total, dtype=np.uint8)
    # token index ranges per output window
    edges = np.searchsorted(tok_start, np.arange(0, total, WINDOW), side="right") - 1
    edges = np.append(edges, len(starts))
    for w in range(len(edges) - 1):
        t0, t1 = int(edges[w]), int(edges[w + 1])
        if t1 <= t0:
            continue
        _resolve(
            src, out, starts[t0:t1], lit[t0:t1], offset[t0:t1], tok_start[t0:t1], tok_len[t0:t1]
        )
    return out


def _resolve(src, out, starts, lit, offset, tok_start, tok_len) -> None:
    """Fill ``out[tok_start[0] : tok_start[-1] + tok_len[-1]]`` from these tokens.

    An overlapping copy (offset < length) repeats the ``offset`` bytes before the
    token, so byte ``j`` of a reference copies ``tok_start - offset + j % offset``:
    every pointer then lands before its own token, and chains are short (one hop
    per token) instead of one hop per byte.
    """
    o0 = int(tok_start[0])
    o1 = int(tok_start[-1] + tok_len[-1])
    m = o1 - o0
    tid = np.repeat(np.arange(len(starts), dtype=np.int32), tok_len)
    within = np.arange(m, dtype=np.int64)
    within -= tok_start[tid] - o0
    is_lit = lit[tid]
    val = np.empty(m, dtype=np.uint8)
    li = np.flatnonzero(is_lit)
    val[li] = src[starts[tid[li]] + 1 + within[li]]
    ri = np.flatnonzero(~is_lit)
    rt = tid[ri]
    off = offset[rt]
    target = tok_start[rt] - off + within[ri] % off  # absolute output positions
    early = target < o0
    val[ri[early]] = out[target[early]]
    ri, target = ri[~early], target[~early] - o0
    # roots (literals, bytes already resolved from earlier windows) point to themselves;
    # pointer jumping over all bytes: ceil(log2(depth)) + 1 gathers of int32.
    ptr = np.arange(m, dtype=np.int32)
    ptr[ri] = target
    while True:
        nxt = ptr[ptr]
        if np.array_equal(nxt, ptr):
            break
        ptr = nxt
    val = val[ptr]
    out[o0:o1] = val
