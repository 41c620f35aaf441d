"""Ctrl-C while compiled code runs: deferred to the next point where Python can stop cleanly.

Python's SIGINT handler raises KeyboardInterrupt at the next bytecode the interpreter runs. While a
numba-compiled function runs, that is Python code the compiled function itself calls: numba boxes a
named tuple it returns (``play_agent_game`` returns the transition ``Store``) by calling the tuple's
class, a KeyboardInterrupt raised in there is not checked by numba's generated code, and the process
dies of a segmentation fault (exit 139, nothing printed: ``scrl evaluate``, Ctrl-C, 6 times of 6).

``deferred()`` is the one mechanism every loop over compiled calls uses (games in train, evaluate,
duel, calibration, replay and inspect, the environments' steps): inside it SIGINT only sets a flag;
the loop calls ``check()`` between compiled calls, which raises KeyboardInterrupt there, and leaving
the block raises it if no one has. ``scrl`` (cli/) turns KeyboardInterrupt into one line and exit
status 130. Blocks nest (one handler for the outermost); outside the main thread (which alone
receives signals) nothing changes, and neither does a SIGINT that is ignored (``SIG_IGN``).
While numba compiles (or loads its cache), which is Python code holding numba's compiler lock and
can take a minute, the KeyboardInterrupt is raised at once: compiling stops cleanly, and Ctrl-C is
not kept waiting for it.

Worker processes (run/workers.py) ignore SIGINT (``ignore_in_worker``): the parent alone stops, and
ends its workers, which write nothing.
"""

from __future__ import annotations

import signal
import sys
import threading

_requested = False
_depth = 0
_previous = None
_installed = False


def _compiling() -> bool:
    lock = getattr(sys.modules.get("numba.core.compiler_lock"), "global_compiler_lock", None)
    return lock is not None and lock.is_locked()


def _handler(signum, frame) -> None:
    global _requested
    if _compiling():
        raise KeyboardInterrupt
    _requested = True


def requested() -> bool:
    """Whether a Ctrl-C arrived inside the current ``deferred`` block and has not been raised yet."""
    return _requested


def check() -> None:
    """Raise KeyboardInterrupt if a Ctrl-C arrived inside the ``deferred`` block (call between compiled calls)."""
    global _requested
    if _requested:
        _requested = False
        raise KeyboardInterrupt


class deferred:
    """``with deferred(): ...``: SIGINT in the block sets a flag instead of raising; ``check()``
    raises it, and so does the end of the block (unless the block is already raising, or
    ``raise_at_end`` is False: a loop that reads ``requested()`` and stops in its own way)."""

    def __init__(self, raise_at_end: bool = True):
        self.raise_at_end = raise_at_end

    @property
    def requested(self) -> bool:
        return _requested

    def __enter__(self):
        global _depth, _previous, _installed
        if _depth == 0 and threading.current_thread() is threading.main_thread():
            current = signal.getsignal(signal.SIGINT)
            if current is not signal.SIG_IGN:
                _previous = current
                signal.signal(signal.SIGINT, _handler)
                _installed = True
        _depth += 1
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        global _depth, _requested, _installed
        _depth -= 1
        if _depth == 0 and _installed:
            signal.signal(signal.SIGINT, _previous)
            _installed = False
            if _requested:
                _requested = False
                if exc_type is None and self.raise_at_end:
                    if callable(_previous) and _previous is not signal.default_int_handler:
                        _previous(signal.SIGINT, None)  # someone else's handler: it decides
                    else:
                        raise KeyboardInterrupt
        return False


def ignore_in_worker() -> None:
    """In a forked worker process: SIGINT ignored (a Ctrl-C at the terminal reaches the whole process
    group; the parent stops and ends its workers), and the parent's block state forgotten."""
    global _requested, _depth, _previous, _installed
    _requested, _depth, _previous, _installed = False, 0, None, False
    signal.signal(signal.SIGINT, signal.SIG_IGN)
