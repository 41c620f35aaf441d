"""What the studies (``scrl ablations``, ``scrl unit-types``) share: train a plan's unfinished runs through
the sweep's pool (sweep/pool.py ``execute``) with its display, and record the sitting in the runs root's
``sweep.json`` (sweep/sittings.py)."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from starcraft_rl.config import UsageError
from starcraft_rl.run import layout
from starcraft_rl.sweep.display import Tracker, fmt_seconds, make_display
from starcraft_rl.sweep.plan import FolderState, Run
from starcraft_rl.sweep.pool import Start, StopSignals, execute
from starcraft_rl.sweep.sittings import Sitting, SittingLog, now_utc, outcome_counts

SITTINGS = "sweep.json"
"""a runs root's sittings log (sweep/sittings.py)"""
RESULTS = Path("results")
"""no study's runs folder may lie inside it"""


def study_folders(out: str | None, runs: str | None, published: bool, published_games: bool,
                  published_out: Path, published_runs: Path, other_out: Path) -> tuple[Path, Path]:
    """(tables folder, runs root) of a study: ``out=`` if given, else ``published_out`` for the published
    settings (``published``) and ``other_out`` for any others; ``runs=`` if given, else ``published_runs``
    when the runs are the published ones (``published_games``) and no ``out=`` is given (a partial study
    reuses the full one's runs), else ``<out>/runs``. The run folders are too big to publish: a runs root
    inside results/ is refused, as is a folder that cannot be written (UsageError, one line)."""
    out_dir = Path(out) if out is not None else (published_out if published else other_out)
    if runs is not None:
        root = Path(runs)
    elif published_games and out is None:
        root = published_runs
    else:
        root = out_dir / "runs"
    if root.resolve().is_relative_to(RESULTS.resolve()):
        raise UsageError(f"runs={root}: the run folders do not go inside {RESULTS}/ (too big to publish); "
                         "choose a folder elsewhere, e.g. under outputs/")
    try:
        layout.check_output_folder("out", out_dir)
        layout.check_output_folder("runs", root)
    except ValueError as e:
        raise UsageError(str(e)) from None
    return out_dir, root


def wall_time(runs_root: Path) -> float | None:
    """The sittings' total wall time from ``<runs>/sweep.json`` (sweep/sittings.py), None without one."""
    try:
        return float(json.loads((Path(runs_root) / SITTINGS).read_text())["wall_time_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def train_runs(console: Console, title: str, runs: Sequence[Run], states: dict[str, FolderState], runs_root: Path,
               workers: int, games: int, seeds: int, opponent: str, start: Start, status_every_s: float,
               grace_s: float):
    """Train what of ``runs`` is not finished (``states``: sweep/plan.py folder_state of each), ``workers``
    at a time; a folder holding another run (``other``) is deleted and trained again (the caller refused
    it unless asked to replace). Returns (exit code if stopped by a signal else None, the failed and
    blocked outcomes), having printed a line of what happened under ``title``."""
    todo = [r for r in runs if states[r.name].kind != "finished"]
    others = frozenset(r.name for r in runs if states[r.name].kind == "other")
    log = SittingLog(runs_root, Sitting(started=now_utc(), games=games, seeds=seeds, workers=workers,
                                        opponent=opponent, launcher="local", runs_planned=len(runs)))
    ended = []

    def on_outcome(o) -> None:
        ended.append(o)
        log.update(**outcome_counts(ended))

    with StopSignals() as signals:
        tracker = Tracker(todo, workers)
        display = make_display(console, tracker, status_every_s)
        try:
            result = execute(runs, workers, start, display, tracker, on_outcome, others, grace_s=grace_s,
                             stop=signals)
        finally:
            display.close()
    counts = outcome_counts(result.outcomes)
    record = log.update(**counts, interrupted=result.signum is not None)
    failed = [o for o in result.outcomes if o.status in ("failed", "blocked")]
    console.print(
        f"[bold]{title}[/]: {counts['runs_trained']} trained, {counts['runs_skipped']} finished before, "
        f"{len(failed)} failed, in {fmt_seconds(log.sitting.wall_time_s)} (all sittings: "
        f"{fmt_seconds(record['wall_time_s'])}); {escape(str(log.path))}",
        soft_wrap=True,
    )
    for o in failed:
        console.print(f"[red]FAILED[/] {o.run.name}: {escape(o.last_line)}  "
                      f"(log: {escape(str(o.run.folder / 'train.log'))})", soft_wrap=True)
    if result.signum is not None:
        console.print("Stopped; rerun the same command to resume (finished runs are skipped).", soft_wrap=True)
        return 128 + result.signum, failed
    return None, failed
