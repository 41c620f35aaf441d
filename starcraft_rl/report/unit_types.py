"""The unit-types study's numbers and files (``scrl unit-types``): table.md and table.csv (one row an army),
calibration.csv (every duel of the calibration), runs.csv (each run's last-1000-game win and draw ratios)
and unit-types.png (each army's learning curves, the scripts as lines).

What is played, and why, is sweep/unit_types.py's; this module reads the runs' games.csv and writes.
"""

from __future__ import annotations

import csv
import math
import shutil
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from starcraft_rl.paths import written_together
from starcraft_rl.report.ablations import read_last_window
from starcraft_rl.report.stats import WINDOW, block_size, block_win_ratios, mean_band, stack_blocks
from starcraft_rl.run import layout

FRESH, CARRIED = "fresh", "carried"
KINDS = (FRESH, CARRIED)
"""a run's start: random weights, or the published 6v6 networks of seed 0"""
FIGURE = "unit-types.png"
FILES = ("table.md", "table.csv", "calibration.csv", "runs.csv", FIGURE)
MADE_BY = "`scrl unit-types` (`make unit-types`)"
SCRIPT_COLUMNS = ("builtin", "focus_fire", "no_overkill", "kiter")
FIGURE_COLUMNS = 3
"""panels a row of the figure"""


@dataclass(frozen=True)
class Army:
    """``marines`` marines against ``enemies`` of ``enemy`` (a unit type; ``marine`` for the mirror)."""

    enemy: str
    marines: int
    enemies: int

    @property
    def scenario(self) -> str:
        """The scenario's one spelling (sim/settings.py parse_armies): ``NvM`` for marines alone."""
        if self.enemy == "marine":
            return f"{self.marines}v{self.enemies}"
        return f"{self.marines}marine_vs_{self.enemies}{self.enemy}"

    @property
    def units(self) -> int:
        return self.marines + self.enemies


@dataclass(frozen=True)
class CalibrationCell:
    """One duel of the calibration: ``builtin`` marines against ``builtin`` enemies."""

    enemy: str
    marines: int
    enemies: int
    games: int
    wins: int
    draws: int
    losses: int


@dataclass
class Study:
    """What sweep/unit_types.py played besides the runs."""

    armies: Sequence[Army]
    calibration: Sequence[CalibrationCell]
    scripts: Mapping[tuple[str, str], dict]
    """(scenario, blue script) -> games, wins, draws, losses against builtin"""
    greedy: Mapping[tuple[str, str], dict]
    """(scenario, learner) -> the carried networks' greedy games, wins, draws, losses"""
    games: int
    seeds: int
    duel_games: int
    eval_games: int
    start: str


@dataclass(frozen=True)
class SeedResult:
    kind: str
    scenario: str
    algo: str
    seed: int
    games: int
    win_ratio: float
    draw_ratio: float


def _parts(run) -> tuple[str, str]:
    """(kind, scenario) of a plan's run (sweep/plan.py Run, ``experiment`` = ``<kind>/<scenario>_[incremental_]<algo>``)."""
    return run.experiment.split("/", 1)[0], run.scenario


def collect(runs: Sequence) -> tuple[list[SeedResult], list[str]]:
    """The finished runs' last-WINDOW ratios, and the names of those not finished (left out)."""
    results, missing = [], []
    for run in runs:
        if not layout.is_finished(run.folder, run.games):
            missing.append(run.name)
            continue
        n, win, draw = read_last_window(run.folder)
        kind, scenario = _parts(run)
        results.append(SeedResult(kind, scenario, run.algo, run.seed, n, win, draw))
    return results, missing


def _won(folder: Path) -> np.ndarray:
    import pandas as pd

    games = pd.read_csv(Path(folder) / "games.csv", usecols=["game", "won"])
    return games.drop_duplicates("game").sort_values("game")["won"].to_numpy(dtype=float)


def _ratio(d: Mapping | None, key: str = "wins") -> float:
    return math.nan if not d else d[key] / d["games"]


def _f(x: float, digits: int = 3) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def _mean_std(values: Sequence[float]) -> tuple[float, float, int]:
    a = np.array(values, dtype=float)
    if not len(a):
        return math.nan, math.nan, 0
    return float(a.mean()), float(a.std(ddof=1)) if len(a) > 1 else math.nan, len(a)


def table_rows(study: Study, results: Sequence[SeedResult]) -> list[dict]:
    """One dict an army: its size, the scripts' and the greedy networks' win ratios, each learner's mean
    and std over seeds of the last-WINDOW win ratio, fresh and carried."""
    rows = []
    for army in study.armies:
        sc = army.scenario
        row = {"army": army.enemy, "scenario": sc, "marines": army.marines, "enemies": army.enemies}
        for s in SCRIPT_COLUMNS:
            row[s] = _ratio(study.scripts.get((sc, s)))
        for algo in ("sarsa", "nfs"):
            row[f"greedy_{algo}"] = _ratio(study.greedy.get((sc, algo)))
            for kind in KINDS:
                mean, std, n = _mean_std([r.win_ratio for r in results
                                          if (r.kind, r.scenario, r.algo) == (kind, sc, algo)])
                row[f"{kind}_{algo}"], row[f"{kind}_{algo}_std"], row[f"{kind}_{algo}_seeds"] = mean, std, n
        rows.append(row)
    return rows


CSV_COLUMNS = ("army", "scenario", "marines", "enemies", *SCRIPT_COLUMNS, "fresh_sarsa", "fresh_sarsa_std",
               "fresh_sarsa_seeds", "fresh_nfs", "fresh_nfs_std", "fresh_nfs_seeds", "greedy_sarsa", "greedy_nfs",
               "carried_sarsa", "carried_sarsa_std", "carried_sarsa_seeds", "carried_nfs", "carried_nfs_std",
               "carried_nfs_seeds")


def _csv_value(v) -> str:
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.4f}"
    return str(v)


def write_table_csv(rows: Sequence[dict], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for r in rows:
            w.writerow([_csv_value(r[c]) for c in CSV_COLUMNS])


def write_calibration_csv(cells: Sequence[CalibrationCell], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(("enemy", "marines", "enemies", "games", "wins", "draws", "losses", "win_ratio"))
        for c in cells:
            w.writerow((c.enemy, c.marines, c.enemies, c.games, c.wins, c.draws, c.losses, f"{c.wins / c.games:.4f}"))


def write_runs_csv(results: Sequence[SeedResult], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(("start", "scenario", "algo", "seed", "games", "win_ratio_last_1000", "draw_ratio_last_1000"))
        for r in sorted(results, key=lambda r: (r.scenario, r.kind, r.algo, r.seed)):
            w.writerow((r.kind, r.scenario, r.algo, r.seed, r.games, f"{r.win_ratio:.4f}", f"{r.draw_ratio:.4f}"))


def _learner(row: dict, key: str) -> str:
    mean, std = row[key], row[f"{key}_std"]
    if math.isnan(mean):
        return "–"
    return f"{mean:.3f} ± {std:.3f}" if not math.isnan(std) else f"{mean:.3f}"


def _calibration_grid(study: Study) -> list[str]:
    """Per enemy type, the win ratio of each played cell: marines down, enemies across."""
    lines = []
    for enemy in dict.fromkeys(c.enemy for c in study.calibration):
        cells = {(c.marines, c.enemies): c for c in study.calibration if c.enemy == enemy}
        most_m = max(m for m, _ in cells)
        most_n = max(n for _, n in cells)
        army = next(a for a in study.armies if a.enemy == enemy)
        lines += ["", f"{enemy} (chosen: **{army.scenario}**):", "",
                  "| marines \\ " + enemy + "s | " + " | ".join(str(n) for n in range(1, most_n + 1)) + " |",
                  "|---" * (most_n + 1) + "|"]
        for m in range(1, most_m + 1):
            out = []
            for n in range(1, most_n + 1):
                c = cells.get((m, n))
                text = "" if c is None else f"{c.wins / c.games:.2f}"
                out.append(f"**{text}**" if (m, n) == (army.marines, army.enemies) else text)
            lines.append(f"| {m} | " + " | ".join(out) + " |")
    return lines


def write_table_md(study: Study, rows: Sequence[dict], path: Path, missing: Sequence[str],
                   wall_time: str | None = None) -> None:
    lines = [
        "# Marines against other unit types (issue 26)",
        "",
        (f"Made by {MADE_BY}: the marines (blue) against `builtin` armies (red), each army sized by the "
         f"calibration below so that `builtin` marines against it are near even. Scripts: {study.duel_games:,} "
         f"games of seed 0. Learners: the mean ± std over {study.seeds} seeds of the win ratio over each run's "
         f"last {WINDOW:,} of {study.games:,} games (exploring, as Table II), from random weights (fresh) or "
         f"from the published 6v6 networks of seed 0 (`{study.start}`, carried). Greedy: those 6v6 networks "
         f"played greedily against the army before any training on it, {study.eval_games:,} games."
         + (f" Wall time of the runs: {wall_time}." if wall_time else "")),
        "",
        ("| army | builtin | focus_fire | no_overkill | kiter | Sarsa | NFS | 6v6 Sarsa greedy | 6v6 NFS greedy "
         "| Sarsa carried | NFS carried |"),
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['scenario']} | " + " | ".join(_f(r[s]) for s in SCRIPT_COLUMNS) + " | "
                     + " | ".join((_learner(r, "fresh_sarsa"), _learner(r, "fresh_nfs"), _f(r["greedy_sarsa"]),
                                   _f(r["greedy_nfs"]), _learner(r, "carried_sarsa"), _learner(r, "carried_nfs")))
                     + " |")
    lines += [
        "",
        "## Calibration",
        "",
        (f"`builtin` marines against `builtin` armies of each type, {study.duel_games:,} games a cell (seed 0), "
         "the marines' win ratio. Each side holds at most as many units as the networks' inputs have slots "
         "(agent.max_units). For each marine count the enemy count goes up until the marines win no game; the "
         "army is the cell whose win ratio is nearest 0.5 (ties: more units, then more marines). The marines' "
         "own army is 6v6, the carried networks' own game. All cells: calibration.csv."),
        *_calibration_grid(study),
    ]
    if missing:
        lines += ["", f"Not finished, left out ({len(missing)}): {', '.join(missing)}."]
    path.write_text("\n".join(lines) + "\n")


LINE_STYLES = {("fresh", "sarsa"): ("tab:blue", "-"), ("fresh", "nfs"): ("tab:orange", "-"),
               ("carried", "sarsa"): ("tab:blue", ":"), ("carried", "nfs"): ("tab:orange", ":")}
SCRIPT_STYLES = {"builtin": "0.2", "focus_fire": "tab:green", "no_overkill": "tab:purple", "kiter": "tab:brown"}


def write_figure(study: Study, runs: Sequence, path: Path) -> None:
    """One panel an army: each (start, learner)'s mean win ratio per block over its finished seeds, and
    each script's win ratio as a dashed line."""
    from matplotlib.figure import Figure

    armies = list(study.armies)
    cols = min(max(len(armies), 1), FIGURE_COLUMNS)
    rows = -(-max(len(armies), 1) // cols)
    fig = Figure(figsize=(3.6 * cols + 0.6, 3.2 * rows + 0.4), layout="constrained")
    grid = fig.subplots(rows, cols, sharey=True, squeeze=False)
    axes = list(grid.flat)
    for ax in axes[len(armies):]:
        ax.set_axis_off()
    block = block_size(study.games)
    for ax, army in zip(axes, armies):
        for (kind, algo), (colour, style) in LINE_STYLES.items():
            curves = [block_win_ratios(_won(r.folder), block) for r in runs
                      if _parts(r) == (kind, army.scenario) and r.algo == algo and layout.is_finished(r.folder, r.games)]
            if not curves:
                continue
            band = mean_band(stack_blocks(curves), block)
            ax.plot(band.games, band.mean, color=colour, linestyle=style, linewidth=1.5,
                    label=f"{'NFS' if algo == 'nfs' else 'Sarsa'} {kind}")
        for s, colour in SCRIPT_STYLES.items():
            d = study.scripts.get((army.scenario, s))
            if d:
                ax.axhline(d["wins"] / d["games"], color=colour, linestyle="--", linewidth=0.9, label=s)
        ax.set_title(army.scenario, fontsize=10)
        ax.set_xlabel("games played")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlim(left=0)
        ax.grid(True, alpha=0.3)
        ax.xaxis.set_major_formatter(lambda x, _: f"{x / 1000:g}k" if x >= 1000 else f"{x:g}")
    for row in grid:
        row[0].set_ylabel(f"win ratio per {block}-game block")
    axes[len(armies) - 1].legend(loc="best", fontsize=7, framealpha=0.8)
    fig.suptitle("Marines against builtin armies of other types: learners (mean over seeds) and scripts",
                 fontsize=11)
    fig.savefig(path, dpi=130)


def write_outputs(study: Study, runs: Sequence, out: Path, beside: Sequence[Path] = (),
                  wall_time: str | None = None) -> list[str]:
    """Every file of FILES into ``out`` (made in a temporary folder there and moved into place, so a
    failure leaves the old files), and a copy of each file of ``beside`` that exists. Returns the runs
    not finished (left out)."""
    results, missing = collect(runs)
    rows = table_rows(study, results)
    with written_together(out, ".unit-types-") as staging:
        write_table_md(study, rows, staging / "table.md", missing, wall_time)
        write_table_csv(rows, staging / "table.csv")
        write_calibration_csv(study.calibration, staging / "calibration.csv")
        write_runs_csv(results, staging / "runs.csv")
        write_figure(study, runs, staging / FIGURE)
        for extra in map(Path, beside):
            if extra.is_file():
                shutil.copyfile(extra, staging / extra.name)
    return missing
