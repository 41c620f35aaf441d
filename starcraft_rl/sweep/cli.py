"""``scrl sweep`` (make reproduce-table2): the paper's experiments x seeds as ``scrl train`` runs, then
the report. ``run_sweep`` is the command, on its config (config.py SweepConfig) as ``scrl`` composed and
checked it.

Before anything is written or started, what the values name is checked too: the experiments, the
output folder, and what the run folders there already hold. A folder holding a run of another games
count, opponent or learner is never trained into (that would cut its games.csv or mix two runs): the
sweep refuses in one line unless ``replace=true`` says to delete such runs and train them again. Without
``out``, the published settings (50,000 games, 5 seeds; ``focus_fire`` or ``builtin``) go to the
published folders (``results``, ``results/builtin``) and any other settings to a folder of their own
under ``outputs/``, so a quick sweep never lands in ``results/``.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from starcraft_rl.conf import conf_dir
from starcraft_rl.config import (
    BASELINE_EXPERIMENTS,
    PAPER_EXPERIMENTS,
    PUBLISHED_SWEEP_SEEDS,
    SweepConfig,
    UsageError,
)
from starcraft_rl.run import layout
from starcraft_rl.sweep.display import (
    STATUS_EVERY_S,
    Tracker,
    fmt_seconds,
    make_display,
    outcome_line,
    print_runs,
    shown,
)
from starcraft_rl.sweep.experiments import Experiment, load_experiments, select
from starcraft_rl.sweep.launcher import execute_with_launcher, multirun_commands
from starcraft_rl.sweep.plan import (
    FolderLock,
    FolderState,
    Run,
    default_trainer,
    folder_state,
    knob_overrides,
    plan,
    refuse_others,
)
from starcraft_rl.sweep.pool import GRACE_S, Outcome, Start, StopSignals, TrainProcess, execute
from starcraft_rl.sweep.sittings import Sitting, SittingLog, now_utc, outcome_counts

PUBLISHED_OUT = {"focus_fire": Path("results"), "builtin": Path("results/builtin")}
"""the published sweeps' folders, by opponent"""
BASELINES_OUT = Path("results/baselines")
"""the published baselines (BASELINE_EXPERIMENTS), one folder an opponent: results/baselines/<opponent>"""


def default_out(
    experiments: dict[str, Experiment], seeds: int, games: int | None, opponent: str | None
) -> Path:
    """The published folder for the published settings, else ``outputs/sweep_<games>games_<seeds>seeds[_<opponent>]``."""
    run_games = {e.games for e in experiments.values()}
    opponents = {e.opponent for e in experiments.values()}
    baselines = set(experiments) <= set(BASELINE_EXPERIMENTS)
    if seeds == PUBLISHED_SWEEP_SEEDS and run_games == {50000} and len(opponents) == 1:
        (opp,) = opponents
        if opp in PUBLISHED_OUT and baselines:
            return BASELINES_OUT / opp
        if opp in PUBLISHED_OUT and set(experiments) <= set(PAPER_EXPERIMENTS):
            return PUBLISHED_OUT[opp]
    games_part = f"{games}games" if games is not None else "_".join(f"{g}games" for g in sorted(run_games))
    name = "baselines" if baselines else "sweep"
    return Path("outputs") / f"{name}_{games_part}_{seeds}seeds{'_' + opponent if opponent else ''}"


def available_launchers() -> tuple[str, ...]:
    """The Hydra launchers (conf/hydra/launcher and installed plugins)."""
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(conf_dir()), version_base="1.3"):
            return tuple(sorted(GlobalHydra.instance().config_loader().get_group_options("hydra/launcher")))
    finally:
        GlobalHydra.instance().clear()


@dataclass
class Setup:
    config: SweepConfig
    out: Path
    experiments: dict[str, Experiment]
    runs: list[Run]
    states: dict[str, FolderState]
    trainer: tuple[str, ...]
    workers: int
    """runs at once (config.workers, or every core)"""

    @property
    def others(self) -> list[Run]:
        return [r for r in self.runs if self.states[r.name].kind == "other"]

    @property
    def todo(self) -> list[Run]:
        return [r for r in self.runs if self.states[r.name].kind != "finished"]


def prepare(cfg: SweepConfig, trainer: Sequence[str] | None = None) -> Setup:
    """Check what the config names (launcher, experiments, folders), plan the runs and look at their
    folders; UsageError in one line if anything is wrong, before anything is written."""
    cfg.check()
    if cfg.launcher != "local" and cfg.launcher not in (choices := available_launchers()):
        raise UsageError(
            f"launcher={cfg.launcher!r} is not 'local' or a Hydra launcher here ({', '.join(choices)})"
        )
    try:
        everything = load_experiments(overrides=knob_overrides(cfg.games, cfg.opponent))
        experiments = select(everything, PAPER_EXPERIMENTS if cfg.experiments is None else cfg.experiments)
    except ValueError as e:
        raise UsageError(str(e)) from None
    if cfg.beside is not None and not Path(cfg.beside).is_dir():
        raise UsageError(f"beside={cfg.beside!r}: no such folder (a folder of runs for the report to show beside)")
    out = Path(cfg.out) if cfg.out is not None else default_out(experiments, cfg.seeds, cfg.games, cfg.opponent)
    try:
        layout.check_output_folder("out", cfg.out if cfg.out is not None else out)
        layout.check_output_folder("out", out / "runs")
    except ValueError as e:
        raise UsageError(str(e)) from None
    trainer = tuple(trainer) if trainer is not None else default_trainer()
    runs = plan(experiments, cfg.seeds, out, cfg.games, cfg.opponent, trainer)
    workers = cfg.workers if cfg.workers is not None else os.cpu_count() or 1
    setup = Setup(cfg, out, experiments, runs, {r.name: folder_state(r) for r in runs}, trainer, workers)
    if not cfg.replace:
        refuse_others(setup.others, setup.states, f"out={out}", "this sweep trains", "out")
    return setup


def print_plan(console: Console, setup: Setup) -> None:
    cfg, runs = setup.config, setup.runs
    where = f"{setup.workers} at a time here" if cfg.launcher == "local" else f"through Hydra's {cfg.launcher}"
    console.print(
        f"[bold]Plan[/]: {len(runs)} runs ({len(setup.experiments)} experiments x {cfg.seeds} seeds) into "
        f"{escape(str(setup.out))}, {where}; each run logs to <run folder>/train.log",
        soft_wrap=True,
    )
    print_runs(console, runs, setup.states)
    if cfg.launcher != "local":
        console.print("Through Hydra's launcher, as (those with an init run after the others):")
        for cmd in multirun_commands(
            runs, setup.out, cfg.launcher, cfg.games, cfg.opponent, setup.trainer, cfg.launcher_overrides
        ):
            console.print(f"     {escape(shown(cmd))}", soft_wrap=True)


def run_sweep(
    cfg: SweepConfig,
    trainer: Sequence[str] | None = None,
    start: Start = TrainProcess,
    status_every_s: float = STATUS_EVERY_S,
    grace_s: float = GRACE_S,
) -> int:
    """The sweep; returns the exit code: 0, 1 if a run failed or was blocked, 128 + the signal that
    stopped it (130 for Ctrl-C); bad input raises UsageError before anything is written. ``trainer``
    (default: this environment's scrl) and ``start`` (child processes) are stand-ins for tests."""
    console = Console(highlight=False)
    setup = prepare(cfg, trainer)
    out, runs = setup.out, setup.runs
    print_plan(console, setup)
    if cfg.dry_run:
        return 0
    if not setup.todo:
        console.print(
            f"[bold]Sweep[/]: nothing to train, all {len(runs)} runs have finished "
            f"({escape(str(out))} left as it was)",
            soft_wrap=True,
        )
        return 0
    lock = FolderLock(out)
    try:
        return _run(console, setup, start, status_every_s, grace_s)
    finally:
        lock.release()


def _run(console: Console, setup: Setup, start: Start, status_every_s: float, grace_s: float) -> int:
    cfg, out, runs = setup.config, setup.out, setup.runs
    log = SittingLog(
        out,
        Sitting(
            started=now_utc(),
            games=cfg.games,
            seeds=cfg.seeds,
            workers=setup.workers,
            opponent=cfg.opponent,
            launcher=cfg.launcher,
            runs_planned=len(runs),
        ),
        # replace=true of every run the folder held: the earlier sittings made none of the runs now
        fresh=bool(setup.others) and cfg.replace
        and all(state.kind in ("other", "new") for state in setup.states.values()),
    )
    ended: list[Outcome] = []

    def on_outcome(o: Outcome) -> None:
        ended.append(o)
        log.update(**outcome_counts(ended))

    with StopSignals() as signals:
        if cfg.launcher == "local":
            tracker = Tracker(setup.todo, setup.workers)
            display = make_display(console, tracker, status_every_s)
            try:
                result = execute(
                    runs,
                    setup.workers,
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
                cfg.launcher,
                cfg.games,
                cfg.opponent,
                setup.trainer,
                cfg.launcher_overrides,
                lambda o: (console.print(outcome_line(o), soft_wrap=True), on_outcome(o)),
                signals,
            )
            signum = signals.signum
    counts = outcome_counts(outcomes)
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
    if cfg.report and counts["runs_trained"]:
        from starcraft_rl.report import report

        try:
            report(str(out / "runs"), str(out), beside=cfg.beside)
        except ValueError as e:
            console.print(f"[red]no report[/]: {escape(str(e))}", soft_wrap=True)
    return 1 if failed else 0
