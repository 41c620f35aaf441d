"""``python -m starcraft_rl.sweep.ablations`` (``make ablations``): which of our free choices move the result.

The paper leaves many choices open (README: each is a config value saying it is ours). This command trains
the four base experiments (3v3 and 6v6, online Sarsa and NFS) against ``builtin`` with today's defaults
and with one choice changed at a time (``VARIANTS``: each a set of ``scrl train`` overrides), several
seeds each, and writes how far each variant moves the last-1000-game win and draw ratios from the
default, with a 95 % Welch interval over seeds (report/stats.py ``welch_difference``).

Every run is the by-hand command ``scrl train experiment=<exp> seed=<k> games=<n> opponent=builtin
<overrides> runs=<runs>/<variant>``, so it lives in ``<runs>/<variant>/<exp>/seed<k>`` (run/layout.py).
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

import argparse
import csv
import math
import os
import re
import shutil
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.markup import escape

from starcraft_rl.report.stats import WINDOW, Difference, welch_difference
from starcraft_rl.run import layout
from starcraft_rl.sweep.cli import (
    USAGE_EXIT,
    FolderLock,
    SweepUsageError,
    _count,
    _counts,
    _Parser,
    refuse_others,
    shown,
)
from starcraft_rl.sweep.display import STATUS_EVERY_S, Tracker, fmt_seconds, make_display
from starcraft_rl.sweep.experiments import Experiment, load_experiments
from starcraft_rl.sweep.plan import FolderState, Run, default_trainer, folder_state
from starcraft_rl.sweep.pool import GRACE_S, Start, StopSignals, TrainProcess, execute
from starcraft_rl.sweep.sittings import Sitting, SittingLog, now_utc

BASE_EXPERIMENTS = ("3v3_sarsa", "3v3_nfs", "6v6_sarsa", "6v6_nfs")
"""the experiment files (conf/experiment) every variant is run on; not the incremental ones, whose start
would itself be an ablated run"""
OPPONENT = "builtin"
"""every run's opponent (StarCraft's own AI is the paper's; a variant may change it)"""
PUBLISHED_GAMES = 20_000
PUBLISHED_SEEDS = 3
PUBLISHED_OUT = Path("results/ablations")
"""the table, the figure and runs.csv of the published settings"""
PUBLISHED_RUNS = Path("outputs/ablations/runs")
"""the run folders of the published settings (outputs/ is git-ignored: ~120 games.csv files)"""
RESULTS = Path("results")
"""no runs folder may lie inside it"""
DEFAULT = "default"
"""the name of the baseline: today's defaults, no override"""
FIGURE = "ablations.png"
SITTINGS = "sweep.json"
"""the runs root's sittings log (sweep/sittings.py), copied beside the table"""
_NAME = re.compile(r"^[a-z0-9_]+$")


@dataclass(frozen=True)
class Variant:
    """One choice changed from the default: what it changes and the ``scrl train`` overrides that do it."""

    name: str
    """its runs' folder under the runs root, and its row in the table"""
    changes: str
    """what it changes, for the table"""
    overrides: tuple[str, ...]
    """``key=value`` overrides of ``scrl train``; ``{games}`` is replaced by the runs' games"""
    learners: tuple[str, ...] = ("sarsa", "nfs")
    """the learners it applies to (``algo.nfs_*`` means nothing to online Sarsa)"""

    def overrides_for(self, games: int) -> tuple[str, ...]:
        return tuple(o.format(games=games) for o in self.overrides)


VARIANTS: tuple[Variant, ...] = (
    Variant(DEFAULT, "today's defaults (end reward to the living, reward scale 1/60, raw temperature, "
            "NFS window 50, action limit 48 frames, timeout reward -60, latency 2, builtin chases, "
            "zero output layer)", ()),
    Variant("end_reward_all", "end-of-game reward to every unit that decided, dead or alive (the "
            "earlier rule), not only the living", ("agent.end_reward=all",)),
    Variant("reward_scale_1", "rewards unscaled (reward_scale 1, a kill is worth 60) instead of 1/60",
            ("agent.reward_scale=1.0",)),
    Variant("temperature_scaled", "eq. 4's temperature divides Q as the networks hold it (scaled), not "
            "in the paper's raw reward units", ("agent.temperature_units=scaled",)),
    # nfs_window counts games and the store keeps at most that many (run/train.py drop_games_before).
    # "All games" (algo.nfs_window={games}) is possible but its cost grows with the square of the games:
    # measured on the 2-core machine under load, a 3000-game 3v3 NFS run took 226 s of CPU with every
    # game kept against about 5 s with 50 (and its checkpoint held 92 MB of transitions at game 2000), so
    # 20,000 games would take hours a run and ~1-2 GB checkpoints. A fit's cost grows with its window
    # (five passes over every transition in it): a 6v6 NFS run against builtin spends about 70 % of its
    # time in fits at a window of 50 (about 10 us a transition and pass), so by that share 500 games would
    # make each of its runs about 7x longer (estimated: half an hour a run, most of the whole study), 200 about 3x.
    # Four fits' worth of games: the largest window the study's budget holds.
    Variant("nfs_window_200", "NFS fits on the transitions of the last 200 games, not the last 50 (all "
            "games costs quadratically: see VARIANTS' comment)", ("algo.nfs_window=200",), ("nfs",)),
    Variant("action_time_limit_24", "an unfinished action is cancelled after 24 frames (1 s), not 48",
            ("agent.action_time_limit=24",)),
    Variant("timeout_reward_0", "a game stopped by the time limit ends with reward 0, not -60 "
            "(a draw is neither won nor lost)", ("agent.timeout_reward=0.0",)),
    Variant("latency_0", "commands act on the next frame (latency 0), not 2 frames later",
            ("latency=0",)),
    Variant("builtin_nochase", "the opponent does not chase units that leave its reach "
            "(builtin_nochase)", ("opponent=builtin_nochase",)),
    Variant("output_init_random", "output weights start uniform in +-1/sqrt(hidden), not at 0",
            ("algo.output_init_scale=1.0",)),
)
"""the default first, then one choice changed at a time (the integrator's keys ``agent.timeout_reward``,
``latency`` and ``builtin_nochase`` are checked like every other before any run starts)"""


def variant_names(variants: Sequence[Variant] = VARIANTS) -> tuple[str, ...]:
    return tuple(v.name for v in variants)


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


def _scenario_rank(exp: Experiment) -> tuple[int, int]:
    n_blue, n_red = (int(x) for x in exp.scenario.split("v"))
    return (-(n_blue + n_red), exp.algo != "nfs")  # the larger games first, NFS (slower) before Sarsa


def plan(
    variants: Sequence[Variant],
    experiments: Sequence[str],
    seeds: int,
    games: int,
    runs_root: Path,
    trainer: Sequence[str] = ("scrl",),
) -> Plan:
    """Every (variant, experiment, seed) run. Each variant's overrides are composed over each experiment it
    applies to and checked as ``scrl train`` does (load_experiments): ValueError in one line naming the
    variant, experiment and bad value. Launch order: seed by seed (an interrupted sitting has whole seeds),
    the slowest runs of a seed first (6v6 before 3v3), so the last runs of the sitting are short."""
    names = [v.name for v in variants]
    for v in variants:
        if not _NAME.match(v.name):
            raise ValueError(f"variant name {v.name!r}: use lower-case letters, digits and _")
    if len(set(names)) != len(names):
        raise ValueError(f"variant names must differ: {', '.join(names)}")
    root = Path(runs_root)
    base = [f"games={games}", f"opponent={OPPONENT}"]
    cells: list[Cell] = []
    for v in variants:
        overrides = merged(base, v.overrides_for(games))
        try:
            composed = load_experiments(list(experiments), overrides=overrides)
        except ValueError as e:
            raise ValueError(f"variant {v.name} ({' '.join(v.overrides_for(games)) or 'no override'}): {e}") from None
        for exp in experiments:
            if composed[exp].init_from is not None or composed[exp].init is not None:
                raise ValueError(f"experiment {exp} starts from another run (init): not a base experiment")
            if composed[exp].algo in v.learners:
                cells.append(Cell(v, composed[exp]))
    order = sorted(range(len(cells)), key=lambda i: (_scenario_rank(cells[i].experiment), i))
    runs = []
    for seed in range(seeds):
        for i in order:
            cell = cells[i]
            exp, v = cell.experiment, cell.variant
            command = (
                *trainer,
                "train",
                f"experiment={exp.name}",
                f"seed={seed}",
                *merged(base, v.overrides_for(games)),
                f"runs={root / v.name}",
            )
            folder = layout.run_folder(root / v.name, exp.name, seed)
            runs.append(
                Run(f"{v.name}/{exp.name}", seed, folder, exp.games, exp.opponent, exp.scenario, exp.algo, command)
            )
    return Plan(cells, runs, root, games, seeds)


# ---------------------------------------------------------------- the numbers


@dataclass(frozen=True)
class SeedResult:
    variant: str
    experiment: str
    seed: int
    games: int
    win_ratio: float
    """over the last WINDOW games (all of them if fewer)"""
    draw_ratio: float


@dataclass(frozen=True)
class Row:
    """One (experiment, variant) of the table."""

    experiment: str
    variant: str
    changes: str
    seeds: int
    win_ratio: float
    """mean over seeds"""
    draw_ratio: float
    win_diff: Difference | None
    """mean(variant) - mean(default), None for the default's own row"""
    draw_diff: Difference | None


def read_last_window(folder: Path, window: int = WINDOW) -> tuple[int, float, float]:
    """(games, win ratio, draw ratio) over the last ``window`` games of a run's games.csv, rows that cannot
    be read left out as the report leaves them out (report/runs.py)."""
    import pandas as pd

    games = pd.read_csv(Path(folder) / "games.csv", usecols=["game", "won", "draw"], dtype=str,
                        on_bad_lines="skip", skip_blank_lines=True)
    number = games.apply(pd.to_numeric, errors="coerce")
    good = number["game"].notna() & number["won"].isin([0, 1]) & number["draw"].isin([0, 1])
    number = number[good]
    number = number[~number["game"].duplicated(keep="first")].sort_values("game")
    last = number.iloc[-window:]
    if not len(last):
        return 0, math.nan, math.nan
    return len(number), float(last["won"].mean()), float(last["draw"].mean())


def collect(p: Plan) -> tuple[list[SeedResult], list[str]]:
    """The finished runs of the plan (summary.json complete at the plan's games) and a line for each
    planned run that has not finished (left out of the table)."""
    results, missing = [], []
    for run in p.runs:
        variant, experiment = run.experiment.split("/", 1)
        if not layout.is_finished(run.folder, run.games):
            missing.append(run.name)
            continue
        n, win, draw = read_last_window(run.folder)
        results.append(SeedResult(variant, experiment, run.seed, n, win, draw))
    return results, missing


def table_rows(cells: Sequence[Cell], results: Sequence[SeedResult], confidence: float = 0.95) -> list[Row]:
    """Per cell, the seeds' mean win and draw ratios and (for a variant) their difference from the default's
    cell of the same experiment, with a Welch interval over seeds. Rows by experiment, variants in order."""
    by_cell: dict[tuple[str, str], list[SeedResult]] = {}
    for r in results:
        by_cell.setdefault((r.variant, r.experiment), []).append(r)

    def values(variant: str, experiment: str, what: str) -> np.ndarray:
        return np.array([getattr(r, what) for r in sorted(by_cell.get((variant, experiment), []),
                                                          key=lambda r: r.seed)], dtype=float)

    experiments = list(dict.fromkeys(c.experiment.name for c in cells))
    rows = []
    for exp in experiments:
        for cell in (c for c in cells if c.experiment.name == exp):
            v = cell.variant.name
            win, draw = values(v, exp, "win_ratio"), values(v, exp, "draw_ratio")
            if v == DEFAULT:
                wd = dd = None
            else:
                wd = welch_difference(win, values(DEFAULT, exp, "win_ratio"), confidence)
                dd = welch_difference(draw, values(DEFAULT, exp, "draw_ratio"), confidence)
            rows.append(Row(exp, v, cell.variant.changes, len(win),
                            float(win.mean()) if len(win) else math.nan,
                            float(draw.mean()) if len(draw) else math.nan, wd, dd))
    return rows


def _f(x: float, digits: int = 3, sign: bool = False) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return f"{x:+.{digits}f}" if sign else f"{x:.{digits}f}"


def _interval(d: Difference | None) -> str:
    if d is None:
        return ""
    if math.isnan(d.low):
        return f"{_f(d.diff, sign=True)} (no interval: fewer than 2 seeds a side)"
    mark = " *" if d.excludes_zero else ""
    return f"{_f(d.diff, sign=True)} [{_f(d.low, sign=True)}, {_f(d.high, sign=True)}]{mark}"


def write_runs_csv(results: Sequence[SeedResult], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "experiment", "seed", "games", "win_ratio_last_1000", "draw_ratio_last_1000"])
        for r in results:
            w.writerow([r.variant, r.experiment, r.seed, r.games, f"{r.win_ratio:.6f}", f"{r.draw_ratio:.6f}"])


def write_table_csv(rows: Sequence[Row], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["experiment", "variant", "seeds", "win_ratio", "draw_ratio", "win_diff", "win_low",
                    "win_high", "draw_diff", "draw_low", "draw_high", "changes"])
        for r in rows:
            diffs = []
            for d in (r.win_diff, r.draw_diff):
                diffs += ["", "", ""] if d is None else [f"{d.diff:.6f}", f"{d.low:.6f}", f"{d.high:.6f}"]
            w.writerow([r.experiment, r.variant, r.seeds, f"{r.win_ratio:.6f}", f"{r.draw_ratio:.6f}",
                        *diffs[:3], *diffs[3:], r.changes])


def write_table_md(
    rows: Sequence[Row], path: Path, games: int, seeds: int, missing: Sequence[str], wall_time_s: float | None = None
) -> None:
    lines = [
        "# Ablations: one choice changed at a time",
        "",
        (f"Each run: {games:,} games against `{OPPONENT}`, seeds 0-{seeds - 1}; per seed the win and draw ratios "
        f"over its last {WINDOW:,} games (all of them if fewer), then the mean over seeds. Difference: "
        "mean(variant) - mean(default) of the same experiment, with a 95 % Welch interval over seeds "
        "(starcraft_rl/report/stats.py); `*` marks an interval that excludes 0. "
        "Made by `python -m starcraft_rl.sweep.ablations` (`make ablations`)."),
        "",
        "| experiment | variant | seeds | win ratio | win − default [95 %] | draw ratio | draw − default [95 %] |",
        "|---|---|---:|---:|---|---:|---|",
    ]
    for r in rows:
        lines.append(f"| {r.experiment} | {r.variant} | {r.seeds} | {_f(r.win_ratio)} | {_interval(r.win_diff)} | "
                     f"{_f(r.draw_ratio)} | {_interval(r.draw_diff)} |")
    lines += ["", "What each variant changes:", ""]
    for name, changes in dict.fromkeys((r.variant, r.changes) for r in rows):
        lines.append(f"- `{name}`: {changes}")
    if wall_time_s is not None:
        lines += ["", f"Wall time of the runs (all sittings, sweep.json beside them): {fmt_seconds(wall_time_s)}."]
    if missing:
        lines += ["", f"Not finished, left out ({len(missing)}): {', '.join(missing)}."]
    path.write_text("\n".join(lines) + "\n")


def write_figure(rows: Sequence[Row], path: Path) -> None:
    """One row per variant, one panel per experiment: the difference from the default in last-1000 win
    ratio, a dot and its 95 % interval, a line at 0."""
    from matplotlib.figure import Figure

    experiments = list(dict.fromkeys(r.experiment for r in rows))
    variants = list(dict.fromkeys(r.variant for r in rows if r.variant != DEFAULT))
    fig = Figure(figsize=(3.2 * max(len(experiments), 1) + 1.6, 0.42 * max(len(variants), 1) + 1.4),
                 layout="constrained")
    axes = fig.subplots(1, max(len(experiments), 1), sharex=True, sharey=True, squeeze=False)[0]
    y = {v: i for i, v in enumerate(reversed(variants))}
    for ax, exp in zip(axes, experiments):
        default = next((r for r in rows if r.experiment == exp and r.variant == DEFAULT), None)
        for r in rows:
            if r.experiment != exp or r.win_diff is None or math.isnan(r.win_diff.diff):
                continue
            d = r.win_diff
            colour = "tab:red" if d.excludes_zero else "tab:blue"
            if not math.isnan(d.low):
                ax.errorbar([d.diff], [y[r.variant]], xerr=[[d.diff - d.low], [d.high - d.diff]], fmt="o",
                            color=colour, capsize=3, markersize=4)
            else:
                ax.plot([d.diff], [y[r.variant]], "o", color=colour, markersize=4)
        ax.axvline(0.0, color="black", linewidth=0.8)
        base = f" (default {_f(default.win_ratio)})" if default is not None else ""
        ax.set_title(f"{exp}{base}", fontsize=10)
        ax.set_xlabel("win ratio − default")
        ax.grid(True, axis="x", alpha=0.3)
    axes[0].set_yticks(list(y.values()), list(y.keys()))
    axes[0].set_ylim(-0.7, len(variants) - 0.3)
    fig.suptitle("One choice at a time: last-1000 win ratio minus the default's, 95 % Welch interval over seeds",
                 fontsize=11)
    fig.savefig(path, dpi=130)


def _wall_time(runs_root: Path) -> float | None:
    """The sittings' total wall time from ``<runs>/sweep.json`` (sweep/sittings.py), None without one."""
    import json

    try:
        return float(json.loads((Path(runs_root) / SITTINGS).read_text())["wall_time_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def write_outputs(p: Plan, out: Path) -> tuple[list[Row], list[str]]:
    """table.md, table.csv, runs.csv and the figure of the plan's finished runs, and a copy of the runs'
    sittings log (``<runs>/sweep.json``: when, how long, on what machine; if there is one), into ``out``
    (made in a temporary folder there and moved into place, so a failure leaves the old files)."""
    results, missing = collect(p)
    rows = table_rows(p.cells, results)
    out.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".ablations-", dir=out))
    try:
        write_runs_csv(results, staging / "runs.csv")
        write_table_csv(rows, staging / "table.csv")
        write_table_md(rows, staging / "table.md", p.games, p.seeds, missing, _wall_time(p.runs_root))
        write_figure(rows, staging / FIGURE)
        names = ["runs.csv", "table.csv", "table.md", FIGURE]
        sittings = Path(p.runs_root) / SITTINGS
        if sittings.is_file():
            shutil.copyfile(sittings, staging / SITTINGS)
            names.append(SITTINGS)
        for name in names:
            os.replace(staging / name, out / name)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return rows, missing


# ---------------------------------------------------------------- the command line


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = _Parser(prog="python -m starcraft_rl.sweep.ablations", description=__doc__.split("\n\n")[0])
    p.add_argument("--games", type=_count(1, 10**7), default=PUBLISHED_GAMES, help="games a run (20000)")
    p.add_argument("--seeds", type=_count(1, 1000), default=PUBLISHED_SEEDS, help="seeds 0..N-1 (3)")
    p.add_argument("--workers", type=_count(1, 256), default=os.cpu_count() or 1,
                   help="runs at once (default: all cores)")
    p.add_argument("--out", default=None, help="table.md, table.csv, runs.csv and the figure (default: "
                   f"{PUBLISHED_OUT} for the published settings, else outputs/ablations_<games>games_<seeds>seeds)")
    p.add_argument("--runs", default=None, help=f"the runs root (default: {PUBLISHED_RUNS} for "
                   f"{PUBLISHED_GAMES} games, else OUT/runs); never inside results/")
    p.add_argument("--variants", nargs="+", default=None, metavar="NAME",
                   help="only these variants (the default is always run); default: all")
    p.add_argument("--experiments", nargs="+", default=None, metavar="NAME",
                   help=f"only these of {', '.join(BASE_EXPERIMENTS)}")
    p.add_argument("--replace", action="store_true", help="delete run folders that hold a run of another "
                   "games count, opponent or learner and train them again (without it: refused)")
    p.add_argument("--dry-run", action="store_true", help="print the plan and stop")
    return p.parse_args(argv)


@dataclass
class Setup:
    args: argparse.Namespace
    out: Path
    plan: Plan
    states: dict[str, FolderState]

    @property
    def others(self) -> list[Run]:
        return [r for r in self.plan.runs if self.states[r.name].kind == "other"]

    @property
    def todo(self) -> list[Run]:
        return [r for r in self.plan.runs if self.states[r.name].kind != "finished"]


def _chosen(kind: str, names: Sequence[str] | None, known: Sequence[str]) -> list[str]:
    if not names:
        return list(known)
    unknown = [n for n in names if n not in known]
    if unknown:
        raise SweepUsageError(f"--{kind} {' '.join(unknown)}: not one of {', '.join(known)}")
    return [n for n in known if n in names]


def prepare(
    argv: Sequence[str] | None,
    trainer: Sequence[str] | None = None,
    variants: Sequence[Variant] = VARIANTS,
) -> Setup:
    """Parse and check everything (every run's overrides composed as scrl train composes them), plan the
    runs and look at their folders; SweepUsageError (one line) if anything is wrong."""
    args = parse_args(argv)
    known = variant_names(variants)
    if DEFAULT not in known:
        raise SweepUsageError(f"the variants must include {DEFAULT!r}, the baseline of every difference")
    names = _chosen("variants", args.variants, known)
    if DEFAULT not in names:
        names = [DEFAULT, *names]
    names = [n for n in known if n in names]
    experiments = _chosen("experiments", args.experiments, BASE_EXPERIMENTS)
    published = (args.games == PUBLISHED_GAMES and args.seeds == PUBLISHED_SEEDS
                 and len(names) == len(known) and len(experiments) == len(BASE_EXPERIMENTS))
    if args.out is not None:
        out = Path(args.out)
    elif published:
        out = PUBLISHED_OUT
    else:
        out = Path("outputs") / f"ablations_{args.games}games_{args.seeds}seeds"
    if args.runs is not None:
        runs_root = Path(args.runs)
    elif args.games == PUBLISHED_GAMES and args.out is None:
        runs_root = PUBLISHED_RUNS  # the same runs, whatever subset of them is asked for
    else:
        runs_root = out / "runs"
    if runs_root.resolve().is_relative_to(RESULTS.resolve()):
        raise SweepUsageError(f"--runs {runs_root}: the run folders do not go inside {RESULTS}/ (too big to "
                              "publish); choose a folder elsewhere, e.g. under outputs/")
    try:
        layout.check_output_folder("--out", out)
        layout.check_output_folder("--runs", runs_root)
    except ValueError as e:
        raise SweepUsageError(str(e)) from None
    chosen = [v for v in variants if v.name in names]
    trainer = tuple(trainer) if trainer is not None else default_trainer()
    try:
        p = plan(chosen, experiments, args.seeds, args.games, runs_root, trainer)
    except ValueError as e:
        raise SweepUsageError(str(e)) from None
    setup = Setup(args, out, p, {r.name: folder_state(r) for r in p.runs})
    if not args.replace:
        refuse_others(setup.others, setup.states, f"--runs {runs_root}", "this trains", "--runs")
    return setup


def print_plan(console: Console, setup: Setup) -> None:
    p = setup.plan
    n_variants = len({c.variant.name for c in p.cells})
    console.print(
        f"[bold]Ablations[/]: {len(p.runs)} runs ({len(p.cells)} variant x experiment cells, {n_variants} "
        f"variants with the default, x {p.seeds} seeds, {p.games:,} games each against {OPPONENT}) into "
        f"{escape(str(p.runs_root))}, {setup.args.workers} at a time; table and figure to "
        f"{escape(str(setup.out))}",
        soft_wrap=True,
    )
    for v in dict.fromkeys(c.variant for c in p.cells):
        over = " ".join(v.overrides_for(p.games)) or "(no override)"
        only = "" if set(v.learners) >= {"sarsa", "nfs"} else f"  [dim]({'/'.join(v.learners)} only)[/]"
        console.print(f"  {v.name:22s} {escape(over)}{only}", soft_wrap=True)
    for i, run in enumerate(p.runs, 1):
        state = setup.states[run.name]
        mark = {
            "finished": "  [dim](finished: skipped)[/]",
            "partial": f"  [dim](resumes from its last checkpoint; {state.games} games in games.csv)[/]",
            "other": f"  [yellow](holds {escape(state.holds)}: deleted and trained again)[/]",
        }.get(state.kind, "")
        console.print(f"{i:4d}. {escape(shown(run.command))}{mark}", soft_wrap=True)


def main(
    argv: Sequence[str] | None = None,
    trainer: Sequence[str] | None = None,
    start: Start = TrainProcess,
    variants: Sequence[Variant] = VARIANTS,
    status_every_s: float = STATUS_EVERY_S,
    grace_s: float = GRACE_S,
) -> int:
    """The ablations; returns 0, 1 if a run failed, 2 for bad input, 128 + the signal that stopped it."""
    console = Console(highlight=False)
    try:
        setup = prepare(argv, trainer, variants)
    except SweepUsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return USAGE_EXIT
    print_plan(console, setup)
    if setup.args.dry_run:
        return 0
    p, out = setup.plan, setup.out
    failed: list = []
    if setup.todo:
        try:
            lock = FolderLock(p.runs_root)
        except SweepUsageError as e:
            print(f"error: {e}", file=sys.stderr)
            return USAGE_EXIT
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
    args, p = setup.args, setup.plan
    log = SittingLog(p.runs_root, Sitting(started=now_utc(), games=p.games, seeds=p.seeds, workers=args.workers,
                                          opponent=OPPONENT, launcher="local", runs_planned=len(p.runs)))
    ended = []

    def on_outcome(o) -> None:
        ended.append(o)
        log.update(**_counts(ended))

    with StopSignals() as signals:
        tracker = Tracker(setup.todo, args.workers)
        display = make_display(console, tracker, status_every_s)
        try:
            result = execute(p.runs, args.workers, start, display, tracker, on_outcome,
                             frozenset(r.name for r in setup.others), grace_s=grace_s, stop=signals)
        finally:
            display.close()
    counts = _counts(result.outcomes)
    record = log.update(**counts, interrupted=result.signum is not None)
    failed = [o for o in result.outcomes if o.status in ("failed", "blocked")]
    console.print(
        f"[bold]Ablations[/]: {counts['runs_trained']} trained, {counts['runs_skipped']} finished before, "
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


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
