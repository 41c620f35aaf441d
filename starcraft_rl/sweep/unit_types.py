"""``scrl unit-types`` (``make unit-types``): does the method "adapt themselves automatically against
different types of enemies" (the paper's introduction), as it claims and never tested? (issue 26)

Four steps, each written down in the table (report/unit_types.py):

1. **Calibration** (``duel_games`` games a cell, seed 0): for each enemy type, ``builtin`` marines against
   ``builtin`` armies of that type, every marine count m and enemy count n up to the networks' unit slots
   (AgentConfig.max_units, 6: the hit-point lists of the networks' inputs hold that many a side, and the
   carried networks are 6v6 ones). For each m, n goes up from 1 until the marines win no game (the win
   ratio falls as n grows). The army is the cell nearest even (``choose``). The marines' own army is
   6v6: the networks' own game, even by symmetry.
2. **Scripts**: ``focus_fire``, ``no_overkill`` and ``kiter`` as the marines against each ``builtin`` army,
   beside ``builtin`` itself (the calibration's cell), ``duel_games`` games of seed 0.
3. **Training** (``games`` games, seeds 0..seeds-1, against ``builtin``): online Sarsa and NFS from random
   weights (``fresh``), and from the published 6v6 networks of seed 0 (``carried``: ``start``'s
   ``6v6_<algo>/seed0``, the only seed whose networks are published), each the by-hand command
   ``scrl train algo=<a> algo.precision=float64 scenario=<army> opponent=builtin games=<n> seed=<k>
   [init=<start>/6v6_<a>/seed0] runs=<runs>/<fresh|carried>``, through the sweep's machinery (a rerun
   skips finished runs and resumes the others). float64 as the published runs, so that the carried
   networks start as they were trained.
4. **Greedy play** of the carried networks, before any training on the army (``scrl evaluate
   run=<start>/6v6_<a>/seed0 scenario=<army> opponent=builtin games=<eval_games>``).

Where things go: with the published settings the tables and figure go to ``results/unit-types`` and the
runs to ``outputs/unit-types/runs``; any other settings to ``outputs/unit-types_<games>games_<seeds>seeds``
(runs in its ``runs/``). A runs folder inside ``results/`` is refused.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from starcraft_rl.config import (
    UNIT_TYPE_ENEMIES,
    AgentConfig,
    DuelConfig,
    EvaluateConfig,
    UnitTypesConfig,
    UsageError,
)
from starcraft_rl.report import unit_types as report
from starcraft_rl.run import layout
from starcraft_rl.sim.settings import TIME_LIMIT
from starcraft_rl.sweep.display import STATUS_EVERY_S, fmt_seconds, print_runs
from starcraft_rl.sweep.experiments import load_experiments
from starcraft_rl.sweep.plan import FolderLock, FolderState, Run, default_trainer, folder_state, refuse_others
from starcraft_rl.sweep.pool import GRACE_S, Start, TrainProcess
from starcraft_rl.sweep.study import SITTINGS, study_folders, train_runs, wall_time

OPPONENT = "builtin"
"""the armies' player, and the calibration's both sides"""
LEARNERS = ("sarsa", "nfs")
SCRIPTS = ("focus_fire", "no_overkill", "kiter")
"""the scripts played as the marines against each army, beside builtin"""
MOST = AgentConfig().max_units
"""units a side at most in the calibration: the networks' unit slots (agent.max_units)"""
MARINE_ARMY = report.Army("marine", MOST, MOST)
"""the marines' own army: 6v6, the carried networks' own game"""
START_EXPERIMENT = "6v6_{algo}"
"""the experiment of ``start`` whose seed 0 networks are carried"""
PRECISION = "float64"
"""every training run's algo.precision: the published runs' (and the carried networks')"""
PUBLISHED_OUT = Path("results/unit-types")
PUBLISHED_RUNS = Path("outputs/unit-types/runs")


# ---------------------------------------------------------------- 1. the calibration


def calibrate(enemy: str, duel_games: int, workers: int, play: Callable[[DuelConfig], dict] | None = None,
              most: int = MOST) -> list[report.CalibrationCell]:
    """Every cell played for ``enemy`` (module docstring, step 1), in the order played: m = 1..most, and for
    each n = 1.. until the marines win none (or n = most). ``play``: the duel (tests use a stand-in)."""
    play = play or _duel
    cells = []
    for m in range(1, most + 1):
        for n in range(1, most + 1):
            s = play(DuelConfig(scenario=report.Army(enemy, m, n).scenario, blue=OPPONENT, red=OPPONENT,
                                games=duel_games, seed=0, workers=workers, time_limit=TIME_LIMIT, progress=False))
            cells.append(report.CalibrationCell(enemy, m, n, s["games"], s["wins"], s["draws"], s["losses"]))
            if s["wins"] == 0:
                break
    return cells


def choose(cells: Sequence[report.CalibrationCell]) -> report.Army:
    """The army nearest even: the least |win ratio - 0.5|, then the most units (m + n: the larger fight,
    with more decisions), then the most marines. Ours: the issue asks for "close to even"; with whole
    units the nearest cell can still be some way off, and the table shows how far."""
    best = min(cells, key=lambda c: (abs(c.wins / c.games - 0.5), -(c.marines + c.enemies), -c.marines))
    return report.Army(best.enemy, best.marines, best.enemies)


def _duel(cfg: DuelConfig) -> dict:
    from starcraft_rl.run.duel import duel_results, summarize

    return summarize(*duel_results(cfg))


# ---------------------------------------------------------------- 3. the plan


def plan(armies: Sequence[report.Army], seeds: int, games: int, runs_root: Path, start: Path,
         trainer: Sequence[str] = ("scrl",)) -> list[Run]:
    """Every (army, start, learner, seed) run, seed by seed, the larger armies first in a seed. Each run's
    overrides are composed and checked as ``scrl train`` does (the experiment 6v6_<learner>, whose settings
    the command names one by one, with the army's scenario): ValueError in one line otherwise."""
    root = Path(runs_root)
    cells = []
    for army in armies:
        for algo in LEARNERS:
            try:
                composed = load_experiments([START_EXPERIMENT.format(algo=algo)],
                                            overrides=[f"scenario={army.scenario}", f"games={games}",
                                                       f"opponent={OPPONENT}"])
            except ValueError as e:
                raise ValueError(f"army {army.scenario}: {e}") from None
            config = next(iter(composed.values())).config
            for kind in report.KINDS:
                cells.append((army, kind, algo, config))
    order = sorted(range(len(cells)), key=lambda i: (-cells[i][0].units, cells[i][2] != "nfs", i))
    runs = []
    for seed in range(seeds):
        for i in order:
            army, kind, algo, config = cells[i]
            init = start_run(start, algo) if kind == report.CARRIED else None
            name = layout.experiment_name(army.scenario, algo, init)
            command = (*trainer, "train", f"algo={algo}", f"algo.precision={PRECISION}", f"scenario={army.scenario}",
                       f"opponent={OPPONENT}", f"games={games}", f"seed={seed}",
                       *(() if init is None else (f"init={init}",)), f"runs={root / kind}")
            runs.append(Run(f"{kind}/{name}", seed, layout.run_folder(root / kind, name, seed), games, OPPONENT,
                            army.scenario, algo, command, config=config))
    return runs


def start_run(start: Path, algo: str) -> Path:
    return Path(start) / START_EXPERIMENT.format(algo=algo) / "seed0"


def check_start(start: Path) -> None:
    """Each carried run's start is a finished run with its networks (weights.npz); UsageError naming it."""
    for algo in LEARNERS:
        folder = start_run(start, algo)
        summary = layout.read_summary(folder) or {}
        if not summary.get("complete") or not (folder / "weights.npz").is_file():
            raise UsageError(f"start={start}: {folder} is not a finished run with its networks (weights.npz); "
                             "give the runs root of the published runs against builtin (results/builtin/runs)")


# ---------------------------------------------------------------- the command


@dataclass
class Setup:
    config: UnitTypesConfig
    out: Path
    runs_root: Path
    start: Path
    enemies: tuple[str, ...]
    workers: int


def prepare(cfg: UnitTypesConfig) -> Setup:
    """Check what the config names (before any game); UsageError in one line otherwise."""
    cfg.check()
    enemies = tuple(UNIT_TYPE_ENEMIES if cfg.enemies is None else [e for e in UNIT_TYPE_ENEMIES if e in cfg.enemies])
    out, runs_root = study_folders(cfg.out, cfg.runs, cfg.published, cfg.games == UnitTypesConfig.games, PUBLISHED_OUT,
                                   PUBLISHED_RUNS, Path("outputs") / f"unit-types_{cfg.games}games_{cfg.seeds}seeds")
    start = Path(cfg.start)
    check_start(start)
    workers = cfg.workers if cfg.workers is not None else os.cpu_count() or 1
    return Setup(cfg, out, runs_root, start, enemies, workers)


def run_unit_types(
    cfg: UnitTypesConfig,
    trainer: Sequence[str] | None = None,
    start: Start = TrainProcess,
    play: Callable[[DuelConfig], dict] | None = None,
    status_every_s: float = STATUS_EVERY_S,
    grace_s: float = GRACE_S,
) -> int:
    """The study; returns 0, 1 if a run failed, 128 + the signal that stopped it; bad input raises
    UsageError before anything is written. ``trainer``, ``start`` and ``play`` are stand-ins for tests."""
    console = Console(highlight=False)
    setup = prepare(cfg)
    trainer = tuple(trainer) if trainer is not None else default_trainer()
    play = play or _duel

    calibration: list[report.CalibrationCell] = []
    armies = [MARINE_ARMY]
    for enemy in setup.enemies:
        cells = calibrate(enemy, cfg.duel_games, setup.workers, play)
        calibration += cells
        armies.append(choose(cells))
        chosen = armies[-1]
        cell = next(c for c in cells if (c.marines, c.enemies) == (chosen.marines, chosen.enemies))
        console.print(f"[bold]Calibration[/] {enemy}: {len(cells)} cells; nearest even {chosen.scenario} "
                      f"(builtin wins {cell.wins / cell.games:.3f} of {cell.games:,})", soft_wrap=True)
    try:
        runs = plan(armies, cfg.seeds, cfg.games, setup.runs_root, setup.start, trainer)
    except ValueError as e:
        raise UsageError(str(e)) from None
    states: dict[str, FolderState] = {r.name: folder_state(r) for r in runs}
    others = [r for r in runs if states[r.name].kind == "other"]
    if not cfg.replace:
        refuse_others(others, states, f"runs={setup.runs_root}", "this trains", "runs")
    console.print(
        f"[bold]Unit types[/]: {len(runs)} runs ({len(armies)} armies x {len(report.KINDS)} starts x "
        f"{len(LEARNERS)} learners x {cfg.seeds} seeds, {cfg.games:,} games each against {OPPONENT}) into "
        f"{escape(str(setup.runs_root))}, {setup.workers} at a time; tables and figure to {escape(str(setup.out))}",
        soft_wrap=True)
    print_runs(console, runs, states)
    if cfg.dry_run:
        return 0

    scripts: dict[tuple[str, str], dict] = {}
    for army in armies:
        for blue in (OPPONENT, *SCRIPTS):
            cell = next((c for c in calibration if blue == OPPONENT and (c.enemy, c.marines, c.enemies) ==
                         (army.enemy, army.marines, army.enemies)), None)
            if cell is not None:  # the calibration played this very duel
                scripts[(army.scenario, blue)] = {"games": cell.games, "wins": cell.wins, "draws": cell.draws,
                                                  "losses": cell.losses}
                continue
            s = play(DuelConfig(scenario=army.scenario, blue=blue, red=OPPONENT, games=cfg.duel_games, seed=0,
                                workers=setup.workers, time_limit=TIME_LIMIT, progress=False))
            scripts[(army.scenario, blue)] = {k: s[k] for k in ("games", "wins", "draws", "losses")}
        console.print(f"[bold]Scripts[/] against {army.scenario}: " + ", ".join(
            f"{b} {scripts[(army.scenario, b)]['wins'] / scripts[(army.scenario, b)]['games']:.3f}"
            for b in (OPPONENT, *SCRIPTS)), soft_wrap=True)

    greedy: dict[tuple[str, str], dict] = {}
    for army in armies:
        for algo in LEARNERS:
            greedy[(army.scenario, algo)] = _greedy(start_run(setup.start, algo), army, cfg.eval_games, setup.workers)
        console.print(f"[bold]Greedy[/] 6v6 networks against {army.scenario}: " + ", ".join(
            f"{a} {greedy[(army.scenario, a)]['win_rate']:.3f}" for a in LEARNERS), soft_wrap=True)

    failed: list = []
    if any(states[r.name].kind != "finished" for r in runs):
        lock = FolderLock(setup.runs_root, "runs")
        try:
            code, failed = train_runs(console, "Unit types", runs, states, setup.runs_root, setup.workers,
                                      cfg.games, cfg.seeds, OPPONENT, start, status_every_s, grace_s)
        finally:
            lock.release()
        if code is not None:
            return code
    else:
        console.print(f"[bold]Unit types[/]: all {len(runs)} runs have finished", soft_wrap=True)
    study = report.Study(armies, calibration, scripts, greedy, cfg.games, cfg.seeds, cfg.duel_games, cfg.eval_games,
                         str(setup.start))
    wall = wall_time(setup.runs_root)
    missing = report.write_outputs(study, runs, setup.out, [setup.runs_root / SITTINGS],
                                   None if wall is None else fmt_seconds(wall))
    console.print(f"wrote {', '.join(report.FILES)} to {escape(str(setup.out))}"
                  + (f" ({len(missing)} runs not finished, left out)" if missing else ""), soft_wrap=True)
    return 1 if failed else 0


def _greedy(run: Path, army: report.Army, games: int, workers: int) -> dict:
    from starcraft_rl.run.evaluate import evaluate

    s = evaluate(EvaluateConfig(run=str(run), games=games, opponent=OPPONENT, scenario=army.scenario,
                                workers=workers, progress=False), log=lambda line: None)
    return {k: s[k] for k in ("games", "wins", "draws", "losses", "win_rate")}

