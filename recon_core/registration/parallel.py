"""The per-view and per-pair work of one registration call, spread over threads.

Preparing a view (pyramid, normals, features) and registering a pair are independent
units, each seeded by its own index, so their results do not depend on the order they
run in or on how many run at once. The heavy parts release the GIL (SciPy's k-d tree
queries, NumPy's large array operations, Open3D's C++ kernels), so threads, not
processes: nothing is pickled and the prepared views are shared as they are.

Progress is reported from the calling thread, in input order, as results arrive; a
progress callback that raises (a cancelled job) stops the units not yet started.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")


def thread_count(threads: int) -> int:
    """Threads to use: ``threads``, or one per core available to this process for 0."""
    if threads > 0:
        return int(threads)
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except AttributeError:  # not on Linux
        return max(os.cpu_count() or 1, 1)


def map_ordered(fn: Callable[[T], R], items: Iterable[T], threads: int) -> Iterator[R]:
    """``fn`` over ``items`` on ``thread_count(threads)`` threads, results in input order.

    A generator: the caller consumes (and reports) each result as it arrives. If the
    caller stops early (an exception, e.g. a cancelled job), the units not yet started
    are cancelled and the running ones finish before the exception propagates.
    """
    items = list(items)
    n = min(thread_count(threads), max(len(items), 1))
    if n == 1:
        for it in items:
            yield fn(it)
        return
    ex = ThreadPoolExecutor(max_workers=n, thread_name_prefix="registration")
    try:
        futures = [ex.submit(fn, it) for it in items]
        for f in futures:
            yield f.result()
    finally:
        ex.shutdown(wait=True, cancel_futures=True)
