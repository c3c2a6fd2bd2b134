"""Shared timing for the benchmarks: best-of-``repeat`` CPU time of this process per call.

CPU time (not wall time) keeps other load on a shared machine from moving single-threaded figures much.
"""

from __future__ import annotations

import time
from collections.abc import Callable


def timeit(fn: Callable[[], object], repeat: int = 7, number: int = 3) -> float:
    """Seconds of CPU time per call of ``fn``: one warm-up call, then the best of ``repeat`` means of ``number``.

    >>> timeit(lambda: sum(range(10)), repeat=2, number=2) >= 0
    True
    """
    fn()
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(number):
            fn()
        best = min(best, (time.process_time() - t0) / number)
    return best
