"""Run every benchmark module's ``main()``: ``python -m benchmarks.run [NAME ...]`` (default: all
but the opt-in ones, ``OPT_IN``, which run only when named).

Benchmarks are the modules of this folder (all but this one), run in name order, one at a time,
each on one core. A benchmark that fails is reported at the end and makes the exit status 1; the
others still run.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import sys
import time
import traceback
from pathlib import Path

from starcraft_rl.run.workers import pin_threads

# one core, one thread per pool: set before numpy, numba or torch are imported by a benchmark
# (importing the package and its workers module imports none of them)
pin_threads()


OPT_IN = ("ab", "collisions", "frames", "tick")
"""benchmarks that run only when named: ``ab`` checks out another commit and takes many minutes;
``tick`` prints cycle counts of the tick's steps, for profiling; ``collisions`` measures how often
our collision rule blocks a step (a departure from the engine, not a speed); ``frames`` counts where
a scripted game's frames go (full ticks, quiet stretches, script turns)"""


def benchmark_names() -> list[str]:
    here = Path(__file__).resolve().parent
    return sorted(m.name for m in pkgutil.iter_modules([str(here)]) if m.name not in ("run", "__init__"))


def pin_to_one_core() -> None:
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    names = benchmark_names()
    unknown = [a for a in argv if a not in names]
    if unknown:
        print(f"error: no benchmark {', '.join(unknown)}; benchmarks: {', '.join(names)}", file=sys.stderr)
        return 2
    pin_to_one_core()
    failed = []
    for name in argv or [n for n in names if n not in OPT_IN]:
        print(f"== benchmarks.{name}", flush=True)
        start = time.perf_counter()
        try:
            importlib.import_module(f"benchmarks.{name}").main()
        except Exception:  # noqa: BLE001 -- report every failure, run the rest
            traceback.print_exc()
            failed.append(name)
        print(f"== benchmarks.{name}: {time.perf_counter() - start:.0f} s\n", flush=True)
    if failed:
        print(f"failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
