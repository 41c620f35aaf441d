"""The local pool: ``workers`` runs at a time as child processes of the sweep, which never outlive it.

One loop in the sweep's main thread starts runs as dependencies allow, polls them, and redraws the
display; there are no worker threads. Each child is a ``scrl train`` in its own process group, so a
Ctrl-C at the terminal reaches the sweep alone, and the sweep passes it on to every child once: each
saves a checkpoint and exits 130, the sitting records what finished, and a rerun resumes the rest.
The kernel ends a child whose sweep died any other way, ``kill -9`` included (Linux's
``PR_SET_PDEATHSIG``); ``scrl train``'s lock on its run folder is the second line of defence.
"""

from __future__ import annotations

import ctypes
import os
import shlex
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, final

from starcraft_rl.run import layout
from starcraft_rl.sweep.plan import Run
from starcraft_rl.sweep.sittings import now_utc

SINGLE_THREAD_ENV = {
    # One run per core: the BLAS / OpenMP / numba pools would otherwise each start one thread per
    # core in every run and fight over the cores.
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "NUMEXPR_NUM_THREADS": "1",
    "VECLIB_MAXIMUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
    "PYTHONUNBUFFERED": "1",  # so train.log shows output as it happens
    "COLUMNS": "200",  # rich renders into a file 80 columns wide: train.log's last progress line would be cut
}
GRACE_S = 60.0
"""seconds the children get to save a checkpoint and stop before they are terminated"""


# ---------------------------------------------------------------- one child


class Child(Protocol):
    """A started run (tests use stand-ins)."""

    def poll(self) -> int | None: ...
    def interrupt(self) -> None: ...
    def terminate(self) -> None: ...
    def kill(self) -> None: ...


Start = Callable[[Run], Child]
"""starts one run and returns it; the loop polls it"""

_PR_SET_PDEATHSIG = 1
_LIBC = ctypes.CDLL(None, use_errno=True) if sys.platform.startswith("linux") else None


def ends_with_parent() -> Callable[[], None] | None:
    """A child's ``preexec_fn``: in the child before exec, SIGTERM when this process (the sweep) dies,
    however it dies, and exit if it already has; None where prctl is not available (not Linux)."""
    if _LIBC is None:
        return None
    parent = os.getpid()

    def preexec() -> None:
        _LIBC.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
        if os.getppid() != parent:
            os._exit(1)

    return preexec


class TrainProcess:
    """``run.command`` as a child process: output appended to ``<folder>/train.log`` (after a header line
    with the time and the command), one thread, its own process group, ended if the sweep dies."""

    def __init__(self, run: Run):
        run.folder.mkdir(parents=True, exist_ok=True)
        self.log = open(run.folder / "train.log", "a")  # noqa: SIM115 -- closed once the child has ended
        self.log.write(f"\n# {now_utc()} {shlex.join(run.command)}\n")
        self.log.flush()
        try:
            self.proc = subprocess.Popen(
                run.command,
                stdout=self.log,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                env={**os.environ, **SINGLE_THREAD_ENV},
                start_new_session=True,  # own process group: a Ctrl-C at the terminal reaches the sweep only
                # the sweep forks from its only thread, so preexec_fn is safe here
                preexec_fn=ends_with_parent(),  # noqa: PLW1509
            )
        except BaseException:
            self.log.close()
            raise

    def poll(self) -> int | None:
        code = self.proc.poll()
        if code is not None and not self.log.closed:
            self.log.close()
        return code

    def _signal_group(self, sig: int) -> None:
        try:
            os.killpg(self.proc.pid, sig)
        except (ProcessLookupError, PermissionError):
            pass

    def interrupt(self) -> None:
        self._signal_group(signal.SIGINT)

    def terminate(self) -> None:
        self._signal_group(signal.SIGTERM)

    def kill(self) -> None:
        self._signal_group(signal.SIGKILL)


# ---------------------------------------------------------------- stopping


@final
class StopSignals:
    """While active, SIGINT, SIGTERM and SIGHUP are counted (``count``, the first in ``signum``) instead of
    raising in the middle of the loop; the loop checks them between steps."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

    def __init__(self):
        self.count = 0
        self.signum: int | None = None
        self._old: dict[int, object] = {}
        self._depth = 0

    def _handle(self, signum, frame) -> None:
        self.count += 1
        self.signum = self.signum or signum

    def __enter__(self) -> StopSignals:
        # re-entered by execute() when its caller already holds it: only the outermost block installs
        # the handlers and puts the previous ones back (an inner block would save this one's as "old")
        self._depth += 1
        if self._depth == 1:
            try:
                self._old = {s: signal.signal(s, self._handle) for s in self.SIGNALS}
            except ValueError:  # not the main thread: signals stay as they were
                self._old = {}
        return self

    def __exit__(self, *exc) -> None:
        self._depth -= 1
        if self._depth == 0:
            for s, handler in self._old.items():
                signal.signal(s, handler)
            self._old = {}


# ---------------------------------------------------------------- the loop


@dataclass
class Outcome:
    """What became of one run in this sitting."""

    run: Run
    status: str
    """``done`` (trained now), ``finished`` (before: skipped), ``failed``, ``blocked`` (its init run did
    not finish), ``interrupted`` (stopped part-way: resumes on a rerun) or ``not started``"""
    returncode: int | None = None
    seconds: float = 0.0
    win_ratio: float | None = None
    """the run's ``win_ratio_last_1000`` from summary.json"""
    last_line: str = ""
    """failed: the last non-empty line of train.log"""


def last_log_line(folder: Path) -> str:
    try:
        lines = [ln.strip() for ln in (Path(folder) / "train.log").read_text(errors="replace").splitlines()]
    except OSError:
        return "(no train.log)"
    lines = [ln for ln in lines if ln]
    return lines[-1] if lines else "(empty train.log)"


def read_win_ratio(folder: Path) -> float | None:
    try:
        return float((layout.read_summary(folder) or {})["win_ratio_last_1000"])
    except (KeyError, TypeError, ValueError):
        return None


class _NoDisplay:
    def start(self, run):
        pass

    def outcome(self, o):
        pass

    def note(self, text):
        pass

    def tick(self, live):
        pass


@dataclass
class Result:
    outcomes: list[Outcome]
    """one per run, in plan order"""
    signum: int | None = None
    """the signal that stopped the sitting, None if it ran to its end"""


def execute(
    runs: Sequence[Run],
    workers: int,
    start: Start = TrainProcess,
    display=None,
    tracker=None,
    on_outcome: Callable[[Outcome], None] = lambda o: None,
    replace: frozenset[str] = frozenset(),
    poll_s: float = 0.25,
    grace_s: float = GRACE_S,
    stop: StopSignals | None = None,
) -> Result:
    """Train everything not yet finished, ``workers`` at a time, in plan order as dependencies allow.

    A run with ``after`` starts once that run has finished; if that run did not, it is ``blocked``. A run
    named in ``replace`` has its folder deleted just before it starts (it held a run of another games
    count). A signal (Ctrl-C) stops the loop: the children are interrupted and given ``grace_s`` seconds
    to save a checkpoint (a second signal: terminated at once). Returns every run's Outcome.
    """
    display = display or _NoDisplay()
    outcomes: dict[str, Outcome] = {}

    def record(o: Outcome) -> None:
        outcomes[o.run.name] = o
        if tracker is not None and o.status not in ("finished",):
            tracker.ended(o.run, layout.games_written(o.run.folder), time.monotonic())
        display.outcome(o)
        on_outcome(o)

    pending: list[Run] = []
    for run in runs:
        if run.name not in replace and layout.is_finished(run.folder, run.games):
            record(Outcome(run, "finished", win_ratio=read_win_ratio(run.folder)))
        else:
            pending.append(run)
    planned = {run.name for run in runs}

    def state_of(name: str | None) -> str:
        """``ok``, ``bad`` or ``wait`` for a dependency."""
        if name is None:
            return "ok"
        if name in outcomes:
            return "ok" if outcomes[name].status in ("done", "finished") else "bad"
        return "wait" if name in planned else "bad"

    live: dict[str, tuple[Run, Child, float]] = {}

    def ended(run: Run, code: int, t0: float, stopped: bool = False) -> Outcome:
        seconds = time.monotonic() - t0
        ok = code == 0 and layout.is_finished(run.folder, run.games)
        if ok:
            return Outcome(run, "done", code, seconds, read_win_ratio(run.folder))
        if stopped or code == 130:
            return Outcome(run, "interrupted", code, seconds, last_line=last_log_line(run.folder))
        line = last_log_line(run.folder)
        if code == 0:
            line = f"exit 0 but no complete summary.json; log: {line}"
        return Outcome(run, "failed", code, seconds, last_line=line)

    with stop if stop is not None else StopSignals() as signals:
        last_tick = -float("inf")
        while (pending or live) and not signals.count:
            for run in list(pending):
                if len(live) >= max(1, workers) or signals.count:
                    break
                dep = state_of(run.after)
                if dep == "bad":
                    pending.remove(run)
                    record(Outcome(run, "blocked", last_line=f"its init run {run.after} did not finish"))
                elif dep == "ok":
                    pending.remove(run)
                    if run.name in replace and run.folder.exists():
                        import shutil

                        shutil.rmtree(run.folder)
                    t0 = time.monotonic()
                    try:
                        child = start(run)
                    except Exception as exc:  # noqa: BLE001 -- a run that cannot start is a failed run
                        record(Outcome(run, "failed", None, 0.0, last_line=f"could not start: {exc!r}"))
                        continue
                    if tracker is not None:
                        tracker.started(run, layout.games_written(run.folder), t0)
                    display.start(run)
                    live[run.name] = (run, child, t0)
            if not live and pending and all(state_of(r.after) == "wait" for r in pending):
                for run in pending:  # cannot happen with plan(): dependencies come first; never spin
                    record(Outcome(run, "blocked", last_line=f"{run.after} never ran"))
                pending.clear()
            for name, (run, child, t0) in list(live.items()):
                code = child.poll()
                if code is not None:
                    del live[name]
                    record(ended(run, code, t0))
            now = time.monotonic()
            if now - last_tick >= 1.0:
                last_tick = now
                if tracker is not None:
                    for run, _, _ in live.values():
                        tracker.update(run, layout.games_written(run.folder))
                display.tick([run for run, _, _ in live.values()])
            if live:
                time.sleep(poll_s)
        if signals.count:
            _stop_children(live, signals, grace_s, display, record, ended)
            for run in pending:
                outcomes[run.name] = Outcome(run, "not started")
    return Result([outcomes[run.name] for run in runs], signals.signum)


def _stop_children(live, signals: StopSignals, grace_s: float, display, record, ended) -> None:
    """Interrupt every child, wait up to ``grace_s`` for them to save and stop, then terminate, then kill."""
    if live:
        display.note(
            f"stopping: {len(live)} running run{'s' * (len(live) != 1)} save a checkpoint and stop "
            f"(up to {grace_s:.0f} s; Ctrl-C again to stop them at once)"
        )
    for _, child, _ in live.values():
        child.interrupt()
    count_then = signals.count
    deadline = time.monotonic() + grace_s
    terminated_at = None
    while live:
        for name, (run, child, t0) in list(live.items()):
            code = child.poll()
            if code is not None:
                del live[name]
                record(ended(run, code, t0, stopped=True))
        if not live:
            break
        now = time.monotonic()
        if terminated_at is None and (now > deadline or signals.count > count_then):
            terminated_at = now
            for _, child, _ in live.values():
                child.terminate()
        elif terminated_at is not None and now > terminated_at + 5.0:
            for _, child, _ in live.values():
                child.kill()
        time.sleep(0.05)
