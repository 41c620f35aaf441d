"""``scrl ablations`` (``make ablations``): which of our free choices move the result.

The paper leaves many choices open (README: each is a config value saying it is ours). This command trains
the four base experiments (3v3 and 6v6, online Sarsa and NFS) against ``builtin`` with today's defaults
and with one choice changed at a time (a variant: one file of ``conf/ablation/``, its ``scrl train``
overrides), several seeds each; the default and the variants of the carrying-over (``experiments:`` in
their files) also run the two 6v6 incremental experiments, each from the default's 3v3 run of its
learner and seed; and it writes how far each variant moves the last-1000-game win and draw
ratios from the default, with a 95 % Welch interval over seeds (report/ablations.py).

Every run is the by-hand command ``scrl train experiment=<exp> seed=<k> games=<n> opponent=builtin
<overrides> runs=<runs>/<variant>`` (an incremental one with ``init=<runs>/default/<3v3 exp>/seed<k>``), so it lives in ``<runs>/<variant>/<exp>/seed<k>`` (run/layout.py).
Before any work every run's overrides are composed and checked as ``scrl train`` composes and checks them
(sweep/experiments.py ``load_experiments``): a key this checkout does not have fails up front in one line.
The runs go through the sweep's own machinery (sweep/plan.py folder states, sweep/pool.py ``execute``,
sweep/display.py, sweep/sittings.py): a rerun skips finished runs and resumes the others.

Where things go (the run folders are far too big for ``results/``): with the published settings (20,000
games, 3 seeds, every variant and experiment) the table, figure and per-run CSV go to
``results/ablations`` and the runs to ``outputs/ablations/runs``; any other settings go to
``outputs/ablations_<games>games_<seeds>seeds`` (runs in its ``runs/``), so a quick or partial run
never writes ``results/``. A runs folder inside ``results/`` is refused.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from starcraft_rl.conf import conf_dir, one_line
from starcraft_rl.config import (
    ABLATION_ALL,
    ABLATION_EXPERIMENTS,
    PUBLISHED_ABLATION_GAMES,
    PUBLISHED_ABLATION_SEEDS,
    AblationsConfig,
    AblationVariant,
    UsageError,
    file_names,
)
from starcraft_rl.report import ablations as report
from starcraft_rl.run import layout
from starcraft_rl.run.folder import start_differences
from starcraft_rl.sweep.display import STATUS_EVERY_S, fmt_seconds, print_runs
from starcraft_rl.sweep.experiments import Experiment, load_experiments
from starcraft_rl.sweep.plan import FolderLock, FolderState, Run, default_trainer, folder_state, refuse_others
from starcraft_rl.sweep.pool import GRACE_S, Start, TrainProcess
from starcraft_rl.sweep.study import SITTINGS, study_folders, train_runs, wall_time

BASE_EXPERIMENTS = ABLATION_EXPERIMENTS
ALL_EXPERIMENTS = ABLATION_ALL
"""the four base experiments and the two incremental ones (config.py ABLATION_INCREMENTAL: each starts
from the default's 3v3 run of its learner and seed)"""
OPPONENT = "builtin"
"""every run's opponent (StarCraft's own AI is the paper's; a variant may change it)"""
PUBLISHED_GAMES = PUBLISHED_ABLATION_GAMES
PUBLISHED_SEEDS = PUBLISHED_ABLATION_SEEDS
PUBLISHED_OUT = Path("results/ablations")
"""the table, the figure and runs.csv of the published settings"""
PUBLISHED_RUNS = Path("outputs/ablations/runs")
"""the run folders of the published settings (outputs/ is git-ignored: ~120 games.csv files)"""
DEFAULT = report.BASELINE
"""the name of the baseline: today's defaults, no override"""
FIGURE = report.FIGURE


@dataclass(frozen=True)
class Variant:
    """One choice changed from the default: what it changes and the ``scrl train`` overrides that do it
    (conf/ablation/<name>.yaml, config.py AblationVariant)."""

    name: str
    """its runs' folder under the runs root, and its row in the table"""
    changes: str
    """what it changes, for the table"""
    overrides: tuple[str, ...]
    """``key=value`` overrides of ``scrl train``; ``{games}`` is replaced by the runs' games"""
    learners: tuple[str, ...] = ("sarsa", "nfs")
    """the learners it applies to (``algo.nfs_*`` means nothing to online Sarsa)"""
    experiments: tuple[str, ...] = ABLATION_EXPERIMENTS
    """the experiments it applies to (config.py AblationVariant.experiments)"""

    def overrides_for(self, games: int) -> tuple[str, ...]:
        return tuple(o.format(games=games) for o in self.overrides)


def variant_dir() -> Path:
    """conf/ablation/: one file a variant."""
    return conf_dir() / "ablation"


def load_variant(path: Path) -> Variant:
    """One variant file, its keys and types checked against config.py AblationVariant; UsageError in one
    line naming the file."""
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    path = Path(path)
    file_names("variant", [path.stem], f"a variant's name ({path})")
    try:
        spec = OmegaConf.merge(OmegaConf.structured(AblationVariant), OmegaConf.load(path))
        spec = OmegaConf.to_object(spec)
    except OmegaConfBaseException as e:
        raise UsageError(f"ablation variant {path}: {one_line(e)}") from None
    try:
        spec.check()
    except UsageError as e:
        raise UsageError(f"ablation variant {path}: {e}") from None
    return Variant(path.stem, spec.changes, tuple(spec.overrides), tuple(spec.learners), tuple(spec.experiments))


def load_variants(folder: Path | None = None) -> dict[str, Variant]:
    """Every variant of ``folder`` (default: conf/ablation/), by name, sorted by name."""
    folder = variant_dir() if folder is None else Path(folder)
    return {p.stem: load_variant(p) for p in sorted(folder.glob("*.yaml"))}


def _key(override: str) -> str:
    return override.split("=", 1)[0].lstrip("+~")


def merged(base: Sequence[str], changes: Sequence[str]) -> list[str]:
    """``base`` overrides with those of ``changes`` replacing any of the same key (then the rest of
    ``changes`` in their order): a variant's ``opponent=`` replaces the base ``opponent=builtin``."""
    keys = {_key(c) for c in changes}
    return [b for b in base if _key(b) not in keys] + list(changes)


# ---------------------------------------------------------------- the plan


@dataclass(frozen=True)
class Cell:
    """One (variant, experiment): its seeds' runs are compared with the default's of that experiment."""

    variant: Variant
    experiment: Experiment


@dataclass
class Plan:
    cells: list[Cell]
    runs: list[Run]
    """one per (cell, seed), in launch order; ``run.experiment`` is ``<variant>/<experiment>``"""
    runs_root: Path
    games: int
    seeds: int


def _launch_rank(exp: Experiment) -> tuple[int, int, int]:
    n_blue, n_red = (int(x) for x in exp.scenario.split("v"))
    # the runs that start from another after the others (their start must finish first), the larger
    # games first, NFS (slower) before Sarsa
    return (exp.init_from is not None, -(n_blue + n_red), exp.algo != "nfs")


def plan(
    variants: Sequence[Variant],
    experiments: Sequence[str],
    seeds: int,
    games: int,
    runs_root: Path,
    trainer: Sequence[str] = ("scrl",),
) -> Plan:
    """Every (variant, experiment, seed) run. Each variant's overrides are composed over each experiment it
    applies to (of ``experiments``) and checked as ``scrl train`` does (load_experiments): ValueError in
    one line naming the variant, experiment and bad value. An incremental experiment starts from the
    default's run of its 3v3 experiment and seed (``init=<runs>/default/<experiment>/seed<k>``, which
    must finish first), whichever variant it is run for; that run is in the plan whether or not
    ``experiments`` names its experiment. Launch order: seed by seed (an interrupted sitting has whole
    seeds), the slowest runs of a seed first (6v6 before 3v3), the incremental ones last, so the last
    runs of the sitting are short."""
    names = [v.name for v in variants]
    if len(set(names)) != len(names):
        raise ValueError(f"variant names must differ: {', '.join(names)}")
    if DEFAULT not in names:
        raise ValueError(f"the variants must include {DEFAULT!r}, the baseline of every difference")
    root = Path(runs_root)
    base = [f"games={games}", f"opponent={OPPONENT}"]
    cells: list[Cell] = []
    sources: set[str] = set()
    for v in variants:
        asked = [e for e in experiments if e in v.experiments]
        if not asked:
            continue
        overrides = merged(base, v.overrides_for(games))
        try:
            composed = load_experiments(asked, overrides=overrides)
        except ValueError as e:
            raise ValueError(f"variant {v.name} ({' '.join(v.overrides_for(games)) or 'no override'}): {e}") from None
        for exp in asked:
            if composed[exp].init is not None:
                raise ValueError(f"variant {v.name}: experiment {exp} starts from a fixed folder (init), "
                                 "not from a run of the ablations")
            if composed[exp].algo in v.learners:
                cells.append(Cell(v, composed[exp]))
                if composed[exp].init_from is not None:
                    sources.add(composed[exp].init_from)
    default = next(v for v in variants if v.name == DEFAULT)
    have = {c.experiment.name for c in cells if c.variant.name == DEFAULT}
    missing = sorted(sources - have)
    if missing:  # the default's runs that the incremental ones start from
        composed = load_experiments(missing, overrides=merged(base, default.overrides_for(games)))
        cells += [Cell(default, composed[e]) for e in missing]
    starts = {c.experiment.name: c.experiment for c in cells if c.variant.name == DEFAULT}
    for c in cells:  # as scrl train will check each start, but before anything runs
        source = c.experiment.init_from
        if source is None:
            continue
        diff = start_differences(c.experiment.config, starts[source].config)
        if diff:
            raise ValueError(f"variant {c.variant.name}: {c.experiment.name} starts from the default's {source} "
                             f"runs, which differ in {'; '.join(diff)}: a variant of an incremental experiment may "
                             "change only how it starts from them")
    order = sorted(range(len(cells)), key=lambda i: (_launch_rank(cells[i].experiment), i))
    runs = []
    for seed in range(seeds):
        for i in order:
            cell = cells[i]
            exp, v = cell.experiment, cell.variant
            after = None if exp.init_from is None else f"{DEFAULT}/{exp.init_from}/seed{seed}"
            command = (
                *trainer,
                "train",
                f"experiment={exp.name}",
                f"seed={seed}",
                *merged(base, v.overrides_for(games)),
                *(() if after is None else (f"init={layout.run_folder(root / DEFAULT, exp.init_from, seed)}",)),
                f"runs={root / v.name}",
            )
            folder = layout.run_folder(root / v.name, exp.name, seed)
            runs.append(
                Run(f"{v.name}/{exp.name}", seed, folder, exp.games, exp.opponent, exp.scenario, exp.algo, command,
                    after)
            )
    return Plan(cells, runs, root, games, seeds)


def write_outputs(p: Plan, out: Path) -> tuple[list[report.Row], list[str]]:
    """table.md, table.csv, runs.csv and the figure of the plan's finished runs, and a copy of the runs'
    sittings log (``<runs>/sweep.json``: when, how long, on what machine; if there is one), into ``out``
    (report/ablations.py write_outputs)."""
    cells = [report.Cell(c.experiment.name, c.variant.name, c.variant.changes) for c in p.cells]
    wall = wall_time(p.runs_root)
    return report.write_outputs(cells, p.runs, Path(out), p.games, p.seeds, OPPONENT,
                                None if wall is None else fmt_seconds(wall), [Path(p.runs_root) / SITTINGS])


# ---------------------------------------------------------------- the command


@dataclass
class Setup:
    config: AblationsConfig
    out: Path
    plan: Plan
    states: dict[str, FolderState]
    workers: int
    """runs at once (config.workers, or every core)"""

    @property
    def others(self) -> list[Run]:
        return [r for r in self.plan.runs if self.states[r.name].kind == "other"]

    @property
    def todo(self) -> list[Run]:
        return [r for r in self.plan.runs if self.states[r.name].kind != "finished"]


def prepare(
    cfg: AblationsConfig,
    trainer: Sequence[str] | None = None,
    known: Sequence[Variant] | None = None,
) -> Setup:
    """Check what the config names (every run's overrides composed as scrl train composes them, the
    folders), plan the runs and look at their folders; UsageError (one line) if anything is wrong.
    ``known``: the variants to choose from (default: conf/ablation/); ``trainer``: scrl (tests)."""
    cfg.check()
    known = list(load_variants().values()) if known is None else list(known)
    by_name = {v.name: v for v in known}
    if DEFAULT not in by_name:
        raise UsageError(f"the variants must include {DEFAULT!r}, the baseline of every difference")
    names = list(by_name) if cfg.variants is None else list(cfg.variants)
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise UsageError(f"variants=[{','.join(unknown)}]: not one of {', '.join(by_name)}")
    names = [DEFAULT, *(n for n in names if n != DEFAULT)]
    experiments = list(ALL_EXPERIMENTS if cfg.experiments is None else
                       [e for e in ALL_EXPERIMENTS if e in cfg.experiments])
    published = (cfg.games == PUBLISHED_GAMES and cfg.seeds == PUBLISHED_SEEDS
                 and set(names) == set(by_name) and len(experiments) == len(ALL_EXPERIMENTS))
    out, runs_root = study_folders(cfg.out, cfg.runs, published, cfg.games == PUBLISHED_GAMES, PUBLISHED_OUT,
                                   PUBLISHED_RUNS, Path("outputs") / f"ablations_{cfg.games}games_{cfg.seeds}seeds")
    chosen = [by_name[n] for n in names]
    trainer = tuple(trainer) if trainer is not None else default_trainer()
    try:
        p = plan(chosen, experiments, cfg.seeds, cfg.games, runs_root, trainer)
    except ValueError as e:
        raise UsageError(str(e)) from None
    workers = cfg.workers if cfg.workers is not None else os.cpu_count() or 1
    setup = Setup(cfg, out, p, {r.name: folder_state(r) for r in p.runs}, workers)
    if not cfg.replace:
        refuse_others(setup.others, setup.states, f"runs={runs_root}", "this trains", "runs")
    return setup


def print_plan(console: Console, setup: Setup) -> None:
    p = setup.plan
    n_variants = len({c.variant.name for c in p.cells})
    console.print(
        f"[bold]Ablations[/]: {len(p.runs)} runs ({len(p.cells)} variant x experiment cells, {n_variants} "
        f"variants with the default, x {p.seeds} seeds, {p.games:,} games each against {OPPONENT}) into "
        f"{escape(str(p.runs_root))}, {setup.workers} at a time; table and figure to "
        f"{escape(str(setup.out))}",
        soft_wrap=True,
    )
    for v in dict.fromkeys(c.variant for c in p.cells):
        over = " ".join(v.overrides_for(p.games)) or "(no override)"
        only = "" if set(v.learners) >= {"sarsa", "nfs"} else f"  [dim]({'/'.join(v.learners)} only)[/]"
        console.print(f"  {v.name:22s} {escape(over)}{only}", soft_wrap=True)
    print_runs(console, p.runs, setup.states)


def run_ablations(
    cfg: AblationsConfig,
    trainer: Sequence[str] | None = None,
    start: Start = TrainProcess,
    variants: Sequence[Variant] | None = None,
    status_every_s: float = STATUS_EVERY_S,
    grace_s: float = GRACE_S,
) -> int:
    """The ablations; returns 0, 1 if a run failed, 128 + the signal that stopped it; bad input raises
    UsageError before anything is written. ``variants`` (default: conf/ablation/), ``trainer`` and
    ``start`` are stand-ins for tests."""
    console = Console(highlight=False)
    setup = prepare(cfg, trainer, variants)
    print_plan(console, setup)
    if cfg.dry_run:
        return 0
    p, out = setup.plan, setup.out
    failed: list = []
    if setup.todo:
        lock = FolderLock(p.runs_root, "runs")
        try:
            code, failed = _train(console, setup, start, status_every_s, grace_s)
        finally:
            lock.release()
        if code is not None:
            return code
    else:
        console.print(f"[bold]Ablations[/]: all {len(p.runs)} runs have finished", soft_wrap=True)
    _, missing = write_outputs(p, out)
    console.print(f"wrote table.md, table.csv, runs.csv and {FIGURE} to {escape(str(out))}"
                  + (f" ({len(missing)} runs not finished, left out)" if missing else ""), soft_wrap=True)
    return 1 if failed else 0


def _train(console: Console, setup: Setup, start: Start, status_every_s: float, grace_s: float):
    """Train what is not finished through the sweep's pool; (exit code if stopped by a signal, failures)."""
    p = setup.plan
    return train_runs(console, "Ablations", p.runs, setup.states, p.runs_root, setup.workers, p.games, p.seeds,
                      OPPONENT, start, status_every_s, grace_s)
