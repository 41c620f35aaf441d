"""The ablations' numbers and files: per run the last-1000-game win and draw ratios, per (experiment,
variant) their mean over seeds and the difference from the default's with a 95 % Welch interval over
seeds (stats.py ``welch_difference``), written as table.md, table.csv, runs.csv and a figure.

The runs themselves (which variants, which experiments, where they live) are sweep/ablations.py's;
this module reads only their games.csv and summary.json.
"""

from __future__ import annotations

import csv
import math
import shutil
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from starcraft_rl.paths import written_together
from starcraft_rl.report.stats import WINDOW, Difference, welch_difference
from starcraft_rl.run import layout

BASELINE = "default"
"""the variant every other is compared with"""
FIGURE = "ablations.png"
MADE_BY = "`python -m starcraft_rl.sweep.ablations` (`make ablations`)"
"""the command named in table.md: kept as the published table has it (results/ablations was written
with this line), so that a rerun gives the same bytes"""


@dataclass(frozen=True)
class Cell:
    """One (variant, experiment) of the table, as the plan has it."""

    experiment: str
    variant: str
    changes: str
    """what the variant changes, for the table"""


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


def collect(runs: Sequence) -> tuple[list[SeedResult], list[str]]:
    """The finished runs (summary.json complete at the run's games) among ``runs`` (sweep/plan.py Run,
    whose ``experiment`` is ``<variant>/<experiment>``), and the name of each one not finished (left
    out of the table)."""
    results, missing = [], []
    for run in runs:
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

    experiments = list(dict.fromkeys(c.experiment for c in cells))
    rows = []
    for exp in experiments:
        for cell in (c for c in cells if c.experiment == exp):
            v = cell.variant
            win, draw = values(v, exp, "win_ratio"), values(v, exp, "draw_ratio")
            if v == BASELINE:
                wd = dd = None
            else:
                wd = welch_difference(win, values(BASELINE, exp, "win_ratio"), confidence)
                dd = welch_difference(draw, values(BASELINE, exp, "draw_ratio"), confidence)
            rows.append(Row(exp, v, cell.changes, len(win),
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


def write_table_md(rows: Sequence[Row], path: Path, games: int, seeds: int, opponent: str,
                   missing: Sequence[str], wall_time: str | None = None) -> None:
    """The table; ``wall_time``: the runs' wall time over all sittings, as the sweep prints it."""
    lines = [
        "# Ablations: one choice changed at a time",
        "",
        (f"Each run: {games:,} games against `{opponent}`, seeds 0-{seeds - 1}; per seed the win and draw ratios "
        f"over its last {WINDOW:,} games (all of them if fewer), then the mean over seeds. Difference: "
        "mean(variant) - mean(default) of the same experiment, with a 95 % Welch interval over seeds "
        "(starcraft_rl/report/stats.py); `*` marks an interval that excludes 0. "
        f"Made by {MADE_BY}."),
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
    if wall_time is not None:
        lines += ["", f"Wall time of the runs (all sittings, sweep.json beside them): {wall_time}."]
    if missing:
        lines += ["", f"Not finished, left out ({len(missing)}): {', '.join(missing)}."]
    path.write_text("\n".join(lines) + "\n")


def write_figure(rows: Sequence[Row], path: Path) -> None:
    """One row per variant, one panel per experiment: the difference from the default in last-1000 win
    ratio, a dot and its 95 % interval, a line at 0."""
    from matplotlib.figure import Figure

    experiments = list(dict.fromkeys(r.experiment for r in rows))
    variants = list(dict.fromkeys(r.variant for r in rows if r.variant != BASELINE))
    fig = Figure(figsize=(3.2 * max(len(experiments), 1) + 1.6, 0.42 * max(len(variants), 1) + 1.4),
                 layout="constrained")
    axes = fig.subplots(1, max(len(experiments), 1), sharex=True, sharey=True, squeeze=False)[0]
    y = {v: i for i, v in enumerate(reversed(variants))}
    for ax, exp in zip(axes, experiments):
        default = next((r for r in rows if r.experiment == exp and r.variant == BASELINE), None)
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


def write_outputs(cells: Sequence[Cell], runs: Sequence, out: Path, games: int, seeds: int, opponent: str,
                  wall_time: str | None = None, beside: Sequence[Path] = ()) -> tuple[list[Row], list[str]]:
    """table.md, table.csv, runs.csv and the figure of the finished ``runs``, and a copy of each file of
    ``beside`` that exists (the runs' sittings log), into ``out`` (made in a temporary folder there and
    moved into place, so a failure leaves the old files). Returns the rows and the unfinished runs."""
    results, missing = collect(runs)
    rows = table_rows(cells, results)
    with written_together(out, ".ablations-") as staging:
        write_runs_csv(results, staging / "runs.csv")
        write_table_csv(rows, staging / "table.csv")
        write_table_md(rows, staging / "table.md", games, seeds, opponent, missing, wall_time)
        write_figure(rows, staging / FIGURE)
        for extra in map(Path, beside):
            if extra.is_file():
                shutil.copyfile(extra, staging / extra.name)
    return rows, missing
