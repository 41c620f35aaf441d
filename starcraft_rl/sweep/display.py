"""What the sweep shows while it runs: each run's games (its games.csv, which grows every 100 games), the
sitting's games and ETA, a line per run as it ends.

On a terminal, rich bars (redrawn by the sweep's loop, no thread of their own); otherwise (a log file,
``make ... > log``) a status line at least every ``every_s`` seconds, so that a log shows the sweep is alive.
"""

from __future__ import annotations

import os
import shlex
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from starcraft_rl.sweep.plan import FolderState, Run

STATUS_EVERY_S = 60.0


def shown(command: Sequence[str]) -> str:
    """A command as it is printed: the trainer relative to the current folder when it is inside it."""
    head = command[0]
    if os.path.isabs(head) and Path(head).resolve().is_relative_to(Path.cwd().resolve()):
        head = os.path.relpath(head)
    return shlex.join([head, *command[1:]])


def print_runs(console: Console, runs: Sequence[Run], states: Mapping[str, FolderState]) -> None:
    """The plan's runs, numbered in launch order: each one's command, the run it waits for, and what its
    folder holds (finished: skipped; partial: resumed; another run: deleted and trained again)."""
    width = max(3, len(str(len(runs))))
    for i, run in enumerate(runs, 1):
        state = states[run.name]
        mark = {
            "finished": "  [dim](finished: skipped)[/]",
            "partial": f"  [dim](resumes from its last checkpoint; {state.games} games in games.csv)[/]",
            "other": f"  [yellow](holds {escape(state.holds)}: deleted and trained again)[/]",
        }.get(state.kind, "")
        after = f"  [dim](after {run.after})[/]" if run.after else ""
        console.print(f"{i:{width}d}. {escape(shown(run.command))}{after}{mark}", soft_wrap=True)


def fmt_seconds(s: float) -> str:
    s = round(s)
    return f"{s // 3600}h{s % 3600 // 60:02d}m{s % 60:02d}s" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


@dataclass
class _Progress:
    run: Run
    games: int = 0
    started_at: float | None = None
    games_at_start: int = 0
    ended_at: float | None = None

    def rate(self, now: float) -> float | None:
        """games a second of this run in this sitting, once there is something to measure"""
        if self.started_at is None:
            return None
        seconds = (self.ended_at or now) - self.started_at
        played = self.games - self.games_at_start
        return played / seconds if played > 0 and seconds > 0.5 else None


@dataclass
class Tracker:
    """Games per run as they are played, and the ETA of what is left of the sitting.

    The ETA sums each remaining run's games over the speed of a run of its experiment measured in this
    sitting (the mean speed of the measured runs for an experiment not yet started), spread over the
    workers: ``max(sum / workers, longest)``. None until some run has played games.
    """

    runs: Sequence[Run]
    workers: int
    progress: dict[str, _Progress] = field(default_factory=dict)

    def __post_init__(self):
        self.progress = {r.name: _Progress(r) for r in self.runs}

    def of(self, run: Run) -> _Progress:
        if run.name not in self.progress:  # a run that was not to be trained when the sitting began
            self.progress[run.name] = _Progress(run)
        return self.progress[run.name]

    def started(self, run: Run, games: int, now: float) -> None:
        p = self.of(run)
        p.started_at, p.games, p.games_at_start = now, games, games

    def update(self, run: Run, games: int) -> None:
        self.of(run).games = games

    def ended(self, run: Run, games: int, now: float) -> None:
        p = self.of(run)
        p.games, p.ended_at = games, now
        if p.started_at is None:
            p.started_at = now

    @property
    def games_done(self) -> int:
        return sum(p.games for p in self.progress.values())

    @property
    def games_total(self) -> int:
        return sum(p.run.games for p in self.progress.values())

    def eta(self, now: float) -> float | None:
        by_experiment: dict[str, list[float]] = {}
        for p in self.progress.values():
            rate = p.rate(now)
            if rate is not None:
                by_experiment.setdefault(p.run.experiment, []).append(rate)
        if not by_experiment:
            return None
        speed = {k: sum(v) / len(v) for k, v in by_experiment.items()}
        fallback = sum(speed.values()) / len(speed)
        work = [
            max(p.run.games - p.games, 0) / speed.get(p.run.experiment, fallback)
            for p in self.progress.values()
            if p.ended_at is None
        ]
        return max(sum(work) / max(self.workers, 1), max(work, default=0.0))

    def status(self, now: float, live: Sequence[Run]) -> str:
        ended = sum(p.ended_at is not None for p in self.progress.values())
        eta = self.eta(now)
        running = ", ".join(f"{r.name} {self.progress[r.name].games}/{r.games}" for r in live)
        return (
            f"{ended}/{len(self.progress)} runs ended; {len(live)} running{': ' + running if running else ''}; "
            f"{self.games_done:,}/{self.games_total:,} games; ETA {fmt_seconds(eta) if eta is not None else '?'}"
        )


def outcome_line(o) -> str:
    """One line for a run that ended (rich markup)."""
    ratio = "" if o.win_ratio is None else f"  win ratio (last 1000) {o.win_ratio:.3f}"
    code = "" if o.returncode is None else f" exit {o.returncode}"
    if o.status == "done":
        return f"[green]done[/] {o.run.name}{ratio}  in {fmt_seconds(o.seconds)}"
    if o.status == "finished":
        return f"[dim]finished before[/] {o.run.name}{ratio}"
    if o.status == "interrupted":
        return f"[yellow]interrupted[/] {o.run.name}{code}: resumes on a rerun"
    return f"[red]{o.status}[/] {o.run.name}{code}: {escape(o.last_line)}"


class LineDisplay:
    """Plain lines: one per run that ends, and a status line at least every ``every_s`` seconds."""

    def __init__(
        self, console: Console, tracker: Tracker, every_s: float = STATUS_EVERY_S, clock=time.monotonic
    ):
        self.console, self.tracker, self.every_s, self.clock = console, tracker, every_s, clock
        self.t0 = clock()
        self.last = -float("inf")

    def start(self, run: Run) -> None:
        pass

    def outcome(self, o) -> None:
        self.console.print(outcome_line(o), soft_wrap=True)

    def note(self, text: str) -> None:
        self.console.print(text, soft_wrap=True)

    def tick(self, live: Sequence[Run]) -> None:
        now = self.clock()
        if now - self.last >= self.every_s:
            self.last = now
            self.console.print(
                f"[{fmt_seconds(now - self.t0)}] {escape(self.tracker.status(now, live))}", soft_wrap=True
            )

    def close(self) -> None:
        pass


class RichDisplay:
    """Bars on a terminal: the sitting's games with its ETA, and one bar per running run."""

    def __init__(self, console: Console, tracker: Tracker, clock=time.monotonic):
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        self.tracker, self.clock = tracker, clock
        self.progress = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            TextColumn("{task.fields[note]}"),
            console=console,
            auto_refresh=False,  # redrawn by tick(): the sweep keeps a single thread (see pool.py)
        )
        self.total = self.progress.add_task("games", total=tracker.games_total, note="ETA ?")
        self.bars: dict[str, int] = {}
        self.progress.start()

    def start(self, run: Run) -> None:
        self.bars[run.name] = self.progress.add_task(f"  {run.name}", total=run.games, note="")

    def outcome(self, o) -> None:
        if o.run.name in self.bars:
            self.progress.remove_task(self.bars.pop(o.run.name))
        self.progress.update(self.total, completed=self.tracker.games_done)
        self.progress.console.print(outcome_line(o), soft_wrap=True)
        self.progress.refresh()

    def note(self, text: str) -> None:
        self.progress.console.print(text, soft_wrap=True)
        self.progress.refresh()

    def tick(self, live: Sequence[Run]) -> None:
        now = self.clock()
        for run in live:
            if run.name in self.bars:
                self.progress.update(self.bars[run.name], completed=self.tracker.of(run).games)
        eta = self.tracker.eta(now)
        self.progress.update(
            self.total,
            completed=self.tracker.games_done,
            note=f"ETA {fmt_seconds(eta)}" if eta is not None else "ETA ?",
        )
        self.progress.refresh()

    def close(self) -> None:
        self.progress.stop()


def make_display(console: Console, tracker: Tracker, every_s: float = STATUS_EVERY_S):
    """Bars on a terminal, lines otherwise."""
    if console.is_terminal and not console.is_dumb_terminal:
        return RichDisplay(console, tracker)
    return LineDisplay(console, tracker, every_s)
