"""``python -m starcraft_rl.sweep``: the sweep's command line (make reproduce-table2).

Every value is checked before anything is written or started: the numbers, the experiments, the output
folder, and what the run folders there already hold. A folder holding a run of another games count,
opponent or learner is never trained into (that would cut its games.csv or mix two runs): the sweep
refuses in one line unless ``--replace`` says to delete such runs and train them again. Without
``--out``, the published settings (50,000 games, 5 seeds; ``focus_fire`` or ``builtin``) go to the
published folders (``results``, ``results/builtin``) and any other settings to a folder of their own
under ``outputs/``, so a quick sweep never lands in ``results/``.
"""

from __future__ import annotations

import argparse
import fcntl
import os
import shlex
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from starcraft_rl.config import OPPONENTS
from starcraft_rl.run import layout
from starcraft_rl.sweep.display import STATUS_EVERY_S, Tracker, fmt_seconds, make_display, outcome_line
from starcraft_rl.sweep.experiments import Experiment, load_experiments, select
from starcraft_rl.sweep.launcher import execute_with_launcher, multirun_commands
from starcraft_rl.sweep.plan import FolderState, Run, default_trainer, folder_state, knob_overrides, plan
from starcraft_rl.sweep.pool import GRACE_S, Outcome, Start, StopSignals, TrainProcess, execute
from starcraft_rl.sweep.sittings import Sitting, SittingLog, now_utc

USAGE_EXIT = 2
PUBLISHED_SEEDS = 5
"""seeds of every experiment (Sec. IV-A) in the published results"""
PUBLISHED_OUT = {"focus_fire": Path("results"), "builtin": Path("results/builtin")}
"""the published sweeps' folders, by opponent"""
MAX_WORKERS = 256
MAX_SEEDS = 1000


class SweepUsageError(ValueError):
    """Bad input to the sweep: one line naming the value and what is allowed."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, not argparse's usage block
        raise SweepUsageError(message)


def _count(low: int, high: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{value} must lie in [{low}, {high}]")
        return value

    return parse


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = _Parser(prog="python -m starcraft_rl.sweep", description=__doc__.split("\n\n")[0])
    p.add_argument(
        "--games",
        type=_count(1, 10**9),
        default=None,
        help="games a run (default: the experiment files', 50000)",
    )
    p.add_argument(
        "--seeds",
        type=_count(1, MAX_SEEDS),
        default=PUBLISHED_SEEDS,
        help="seeds 0..N-1 of every experiment (5)",
    )
    p.add_argument(
        "--workers",
        type=_count(1, MAX_WORKERS),
        default=os.cpu_count() or 1,
        help="runs at once (default: all cores)",
    )
    p.add_argument(
        "--out",
        default=None,
        help="runs go to OUT/runs, the report and sweep.json to OUT (default: results for the published "
        "settings, else outputs/sweep_<games>games_<seeds>seeds[_<opponent>])",
    )
    p.add_argument(
        "--opponent", default=None, help="scripted opponent of every run (default: the files', focus_fire)"
    )
    p.add_argument(
        "--experiments",
        nargs="+",
        default=None,
        metavar="NAME",
        help="only these (and the runs they start from); default: every file in experiments/",
    )
    p.add_argument(
        "--replace",
        action="store_true",
        help="delete run folders under OUT that hold a run of another games count, opponent or learner, "
        "and train them again (without it the sweep refuses to start)",
    )
    p.add_argument("--dry-run", action="store_true", help="print the plan and stop")
    p.add_argument("--no-report", action="store_true", help="do not write the report at the end")
    p.add_argument(
        "--launcher",
        default="local",
        help="'local' (child processes here) or a Hydra launcher: submitit_slurm, submitit_local, ray, ...",
    )
    p.add_argument(
        "--launcher-override",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="extra Hydra override for the launcher, e.g. hydra.launcher.partition=cpu (repeatable)",
    )
    args = p.parse_args(argv)
    if args.opponent is not None and args.opponent not in OPPONENTS:
        raise SweepUsageError(f"--opponent {args.opponent!r} is not one of {', '.join(OPPONENTS)}")
    return args


def default_out(
    experiments: dict[str, Experiment], seeds: int, games: int | None, opponent: str | None
) -> Path:
    """The published folder for the published settings, else ``outputs/sweep_<games>games_<seeds>seeds[_<opponent>]``."""
    run_games = {e.games for e in experiments.values()}
    opponents = {e.opponent for e in experiments.values()}
    if seeds == PUBLISHED_SEEDS and run_games == {50000} and len(opponents) == 1:
        (opp,) = opponents
        if opp in PUBLISHED_OUT:
            return PUBLISHED_OUT[opp]
    games_part = f"{games}games" if games is not None else "_".join(f"{g}games" for g in sorted(run_games))
    return Path("outputs") / f"sweep_{games_part}_{seeds}seeds{'_' + opponent if opponent else ''}"


def available_launchers() -> tuple[str, ...]:
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from starcraft_rl import cli

    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(cli.conf_dir()), version_base="1.3"):
            return tuple(sorted(GlobalHydra.instance().config_loader().get_group_options("hydra/launcher")))
    finally:
        GlobalHydra.instance().clear()


@dataclass
class Setup:
    args: argparse.Namespace
    out: Path
    experiments: dict[str, Experiment]
    runs: list[Run]
    states: dict[str, FolderState]
    trainer: tuple[str, ...]

    @property
    def others(self) -> list[Run]:
        return [r for r in self.runs if self.states[r.name].kind == "other"]

    @property
    def todo(self) -> list[Run]:
        return [r for r in self.runs if self.states[r.name].kind != "finished"]


def prepare(argv: Sequence[str] | None, trainer: Sequence[str] | None = None) -> Setup:
    """Parse and check everything, plan the runs and look at their folders; SweepUsageError if bad."""
    args = parse_args(argv)
    if args.launcher != "local" and args.launcher not in (choices := available_launchers()):
        raise SweepUsageError(
            f"--launcher {args.launcher!r} is not 'local' or a Hydra launcher here ({', '.join(choices)})"
        )
    try:
        everything = load_experiments(overrides=knob_overrides(args.games, args.opponent))
        experiments = select(everything, args.experiments)
    except ValueError as e:
        raise SweepUsageError(str(e)) from None
    if args.out is not None:
        out = Path(args.out)
    else:
        out = default_out(experiments, args.seeds, args.games, args.opponent)
    try:
        layout.check_output_folder("--out", args.out if args.out is not None else out)
        layout.check_output_folder("--out", out / "runs")
    except ValueError as e:
        raise SweepUsageError(str(e)) from None
    trainer = tuple(trainer) if trainer is not None else default_trainer()
    runs = plan(experiments, args.seeds, out, args.games, args.opponent, trainer)
    setup = Setup(args, out, experiments, runs, {r.name: folder_state(r) for r in runs}, trainer)
    if not args.replace:
        refuse_others(setup.others, setup.states, f"--out {out}", "this sweep trains", "--out")
    return setup


def refuse_others(others: Sequence[Run], states: dict, where: str, what: str, flag: str) -> None:
    """SweepUsageError (one line) naming the first of ``others``, folders holding other runs than those
    planned, unless there are none (the sweep's and the ablations' check before any work)."""
    if not others:
        return
    first = others[0]
    more = f" (and {len(others) - 1} more run folders)" if len(others) > 1 else ""
    raise SweepUsageError(
        f"{where}: {first.folder} holds {states[first.name].holds}{more}, but {what} "
        f"{first.games} games against {first.opponent}: choose another {flag}, or add --replace to delete "
        "those runs and train them again"
    )


def shown(command: Sequence[str]) -> str:
    """A command as it is printed: the trainer relative to the current folder when it is inside it."""
    head = command[0]
    if os.path.isabs(head) and Path(head).resolve().is_relative_to(Path.cwd().resolve()):
        head = os.path.relpath(head)
    return shlex.join([head, *command[1:]])


def print_plan(console: Console, setup: Setup) -> None:
    args, runs = setup.args, setup.runs
    where = (
        f"{args.workers} at a time here" if args.launcher == "local" else f"through Hydra's {args.launcher}"
    )
    console.print(
        f"[bold]Plan[/]: {len(runs)} runs ({len(setup.experiments)} experiments x {args.seeds} seeds) into "
        f"{escape(str(setup.out))}, {where}; each run logs to <run folder>/train.log",
        soft_wrap=True,
    )
    for i, run in enumerate(runs, 1):
        state = setup.states[run.name]
        mark = {
            "finished": "  [dim](finished: skipped)[/]",
            "partial": f"  [dim](resumes from its last checkpoint; {state.games} games in games.csv)[/]",
            "other": f"  [yellow](holds {escape(state.holds)}: deleted and trained again)[/]",
        }.get(state.kind, "")
        after = f"  [dim](after {run.after})[/]" if run.after else ""
        console.print(f"{i:3d}. {escape(shown(run.command))}{after}{mark}", soft_wrap=True)
    if args.launcher != "local":
        console.print("Through Hydra's launcher, as (those with an init run after the others):")
        for cmd in multirun_commands(
            runs, setup.out, args.launcher, args.games, args.opponent, setup.trainer, args.launcher_override
        ):
            console.print(f"     {escape(shown(cmd))}", soft_wrap=True)


class FolderLock:
    """An exclusive lock on the sweep's output folder (flock, released when the process ends however it
    ends): a second sweep into the same folder would train the same runs twice."""

    def __init__(self, folder: Path):
        folder.mkdir(parents=True, exist_ok=True)
        self.fd = os.open(folder, os.O_RDONLY)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(self.fd)
            raise SweepUsageError(
                f"--out {folder}: another sweep is running into this folder; wait for it or stop it"
            ) from None

    def release(self) -> None:
        os.close(self.fd)


def main(
    argv: Sequence[str] | None = None,
    trainer: Sequence[str] | None = None,
    start: Start = TrainProcess,
    status_every_s: float = STATUS_EVERY_S,
    grace_s: float = GRACE_S,
) -> int:
    """The sweep; returns the exit code: 0, 1 if a run failed or was blocked, 2 for bad input, 128 + the
    signal that stopped it (130 for Ctrl-C)."""
    console = Console(highlight=False)
    try:
        setup = prepare(argv, trainer)
    except SweepUsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return USAGE_EXIT
    args, out, runs = setup.args, setup.out, setup.runs
    print_plan(console, setup)
    if args.dry_run:
        return 0
    if not setup.todo:
        console.print(
            f"[bold]Sweep[/]: nothing to train, all {len(runs)} runs have finished "
            f"({escape(str(out))} left as it was)",
            soft_wrap=True,
        )
        return 0
    try:
        lock = FolderLock(out)
    except SweepUsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return USAGE_EXIT
    try:
        return _run(console, setup, start, status_every_s, grace_s)
    finally:
        lock.release()


def _run(console: Console, setup: Setup, start: Start, status_every_s: float, grace_s: float) -> int:
    args, out, runs = setup.args, setup.out, setup.runs
    log = SittingLog(
        out,
        Sitting(
            started=now_utc(),
            games=args.games,
            seeds=args.seeds,
            workers=args.workers,
            opponent=args.opponent,
            launcher=args.launcher,
            runs_planned=len(runs),
        ),
        # --replace of every run the folder held: the earlier sittings made none of the runs now
        fresh=bool(setup.others) and args.replace
        and all(state.kind in ("other", "new") for state in setup.states.values()),
    )
    ended: list[Outcome] = []

    def on_outcome(o: Outcome) -> None:
        ended.append(o)
        log.update(**_counts(ended))

    with StopSignals() as signals:
        if args.launcher == "local":
            tracker = Tracker(setup.todo, args.workers)
            display = make_display(console, tracker, status_every_s)
            try:
                result = execute(
                    runs,
                    args.workers,
                    start,
                    display,
                    tracker,
                    on_outcome,
                    frozenset(r.name for r in setup.others),
                    grace_s=grace_s,
                    stop=signals,
                )
            finally:
                display.close()
            outcomes, signum = result.outcomes, result.signum
        else:
            outcomes = execute_with_launcher(
                runs,
                out,
                args.launcher,
                args.games,
                args.opponent,
                setup.trainer,
                args.launcher_override,
                lambda o: (console.print(outcome_line(o), soft_wrap=True), on_outcome(o)),
                signals,
            )
            signum = signals.signum
    counts = _counts(outcomes)
    record = log.update(**counts, interrupted=signum is not None)
    failed = [o for o in outcomes if o.status in ("failed", "blocked")]
    stopped = [o for o in outcomes if o.status in ("interrupted", "not started")]
    console.print(
        f"[bold]Sweep[/]: {counts['runs_trained']} trained, {counts['runs_skipped']} finished before, "
        f"{len(failed)} failed"
        + (f", {len(stopped)} not finished (interrupted)" if signum is not None else "")
        + f", in {fmt_seconds(log.sitting.wall_time_s)} (all sittings: {fmt_seconds(record['wall_time_s'])}); "
        f"{escape(str(out / 'sweep.json'))}",
        soft_wrap=True,
    )
    for o in failed:
        code = "" if o.returncode is None else f" exit {o.returncode}"
        console.print(
            f"[red]FAILED[/] {o.run.name} ({o.status}{code}): {escape(o.last_line)}  "
            f"(log: {escape(str(o.run.folder / 'train.log'))})",
            soft_wrap=True,
        )
    if signum is not None:
        console.print(
            "Stopped; rerun the same command to resume (finished runs are skipped).", soft_wrap=True
        )
        return 128 + signum
    if not args.no_report and counts["runs_trained"]:
        from starcraft_rl.report import report

        try:
            report(str(out / "runs"), str(out))
        except ValueError as e:
            console.print(f"[red]no report[/]: {escape(str(e))}", soft_wrap=True)
    return 1 if failed else 0


def _counts(outcomes: Sequence[Outcome]) -> dict:
    return {
        "runs_trained": sum(o.status == "done" for o in outcomes),
        "runs_skipped": sum(o.status == "finished" for o in outcomes),
        "runs_failed": [o.run.name for o in outcomes if o.status in ("failed", "blocked")],
        "runs_interrupted": [o.run.name for o in outcomes if o.status == "interrupted"],
    }
