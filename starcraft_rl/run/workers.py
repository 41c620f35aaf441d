"""Spread independent chunks of work (batches of games) over worker processes, results in order.

Every game draws from its own random streams keyed by (seed, game index) (see sim/rng.py), so the
results do not depend on how games are split: workers only have to hand them back in order.
Workers are forked, so compiled numba functions and read-only arrays of the parent are inherited
rather than recompiled or pickled; each worker pins every thread pool to one thread, so that
``workers=2`` uses two cores and no more.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from collections.abc import Callable, Iterable, Iterator
from typing import Any, TypeVar

T = TypeVar("T")
R = TypeVar("R")

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS")


def pin_threads() -> None:
    """Limit this process's thread pools to one thread.

    The environment variables act on pools not yet started; torch's pool (if torch is loaded) is
    set directly. Called at the start of every worker.
    """
    for name in THREAD_VARIABLES:
        os.environ[name] = "1"
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)


def map_ordered(
    fn: Callable[[T], R],
    tasks: Iterable[T],
    workers: int = 1,
    on_result: Callable[[R], Any] | None = None,
) -> list[R]:
    """``[fn(t) for t in tasks]``, computed by ``workers`` forked processes (in this process if 1).

    ``fn`` must be a module-level function (it is sent to the workers by name). ``on_result`` is
    called in this process with each result as it arrives, in task order (for progress bars).
    A worker's exception is raised here; the other workers are stopped.
    """
    if workers < 1:
        raise ValueError(f"workers={workers}: need at least 1")
    results: list[R] = []
    if workers == 1:
        for task in tasks:
            results.append(fn(task))
            if on_result is not None:
                on_result(results[-1])
        return results
    context = multiprocessing.get_context("fork")
    with context.Pool(workers, initializer=pin_threads) as pool:
        iterator: Iterator[R] = pool.imap(fn, tasks)  # imap keeps task order
        for result in iterator:
            results.append(result)
            if on_result is not None:
                on_result(result)
    return results
