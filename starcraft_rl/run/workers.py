"""Spread independent chunks of work (batches of games) over worker processes, results in order.

Every game draws from its own random streams keyed by (seed, game index) (see sim/rng.py), so the
results do not depend on how games are split: workers only have to hand them back in order.
Workers are forked, so compiled numba functions and read-only arrays of the parent are inherited
rather than recompiled or pickled; each worker pins every thread pool to one thread, so that
``workers=2`` uses two cores and no more. Workers ignore SIGINT: after a Ctrl-C (which reaches the
whole process group) the parent alone raises KeyboardInterrupt and ends its workers at once (they
write nothing; starcraft_rl/interrupt.py).
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from typing import Any, TypeVar

from starcraft_rl import interrupt

T = TypeVar("T")
R = TypeVar("R")

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS")


def pin_threads() -> None:
    """Limit this process's thread pools to one thread: the environment variables act on pools not
    yet started. Called at the start of every worker.

    It does not touch torch: a forked child that called ``torch.set_num_threads`` after its parent
    had used torch's pool waited for ever on a futex (seen in ``make test`` on a fresh clone), and
    the workers never run torch (the hot path is compiled numba).
    """
    for name in THREAD_VARIABLES:
        os.environ[name] = "1"


def _start_worker() -> None:
    pin_threads()
    interrupt.ignore_in_worker()


def map_ordered(
    fn: Callable[[T], R],
    tasks: Iterable[T],
    workers: int = 1,
    on_result: Callable[[R], Any] | None = None,
) -> list[R]:
    """``[fn(t) for t in tasks]``, computed by ``workers`` forked processes (in this process if 1).

    ``fn`` must be a module-level function (it is sent to the workers by name). ``on_result`` is
    called in this process with each result as it arrives, in task order (for progress bars).
    A worker's exception is raised here, and so is a worker that dies (``BrokenProcessPool``, where
    ``multiprocessing.Pool`` would wait for ever); the tasks not yet started are cancelled.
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
    with ProcessPoolExecutor(workers, mp_context=context, initializer=_start_worker) as pool:
        futures = [pool.submit(fn, task) for task in tasks]
        try:
            for future in futures:  # in task order
                results.append(future.result())
                if on_result is not None:
                    on_result(results[-1])
        except KeyboardInterrupt:
            # the running tasks are not waited for: their workers are ended (executor internals:
            # ProcessPoolExecutor has no public way to stop a running task)
            processes = list((getattr(pool, "_processes", None) or {}).values())
            pool.shutdown(wait=False, cancel_futures=True)
            for process in processes:
                process.terminate()
            raise
        except BaseException:
            pool.shutdown(cancel_futures=True)  # the tasks not yet started; the running ones end
            raise
    return results
