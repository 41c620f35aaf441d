"""Table II beside the paper's, the comparisons the paper draws (Sec. IV), and the sweep's wall time.

Writes ``table2.csv`` (one row per experiment) and ``table2.md`` (the table, the runs left out because
they have not finished, every seed, the comparisons with 95% intervals, and the wall time and machine
from ``sweep.json``); prints the table with rich. Beside the paper's columns, each experiment's draws: the mean over seeds of the last-1000
draw ratio, the seeds trapped in draws (stats.TRAPPED_DRAW_RATIO) and the share of all its games
stopped by the time limit.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from starcraft_rl.report.stats import (
    TRAPPED_DRAW_RATIO,
    WINDOW,
    Difference,
    Summary,
    last_window_win_ratio,
    summarise,
    trapped_seeds,
    welch_difference,
)

LEARNER_ALGO = {"online_sarsa": "sarsa", "nfs": "nfs"}
"""the paper table's learner column -> our ``algo``"""


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's Table II (copied from ../shared/reference/paper-table2.csv)."""

    label: str
    scenario: str
    algo: str
    incremental: bool
    mean: float
    std: float
    best: float

    @property
    def experiment(self) -> str:
        """our experiment name, as in experiments/*.yaml and the run folders"""
        return f"{self.scenario}_{'incremental_' * self.incremental}{self.algo}"


def paper_table2() -> dict[str, PaperRow]:
    """The paper's Table II keyed by our experiment name, in the paper's row order."""
    text = resources.files("starcraft_rl.report").joinpath("paper_table2.csv").read_text()
    rows = {}
    for r in csv.DictReader(text.splitlines()):
        row = PaperRow(
            r["experiment"],
            r["scenario"],
            LEARNER_ALGO[r["learner"]],
            r["incremental"] == "true",
            float(r["mean_win_ratio"]),
            float(r["std_win_ratio"]),
            float(r["best_win_ratio"]),
        )
        rows[row.experiment] = row
    return rows


COMPARISONS: tuple[tuple[str, str, str], ...] = (
    # (what the paper compares, a, b): the difference is mean(a) - mean(b)
    ("NFS vs online Sarsa, 3v3 (Sec. IV-A)", "3v3_nfs", "3v3_sarsa"),
    ("NFS vs online Sarsa, 6v6 (Sec. IV-A)", "6v6_nfs", "6v6_sarsa"),
    ("3v3 vs 6v6, online Sarsa (Sec. IV-A)", "3v3_sarsa", "6v6_sarsa"),
    ("3v3 vs 6v6, NFS (Sec. IV-A)", "3v3_nfs", "6v6_nfs"),
    ("incremental vs non-incremental 6v6, online Sarsa (Sec. IV-B)", "6v6_incremental_sarsa", "6v6_sarsa"),
    ("incremental vs non-incremental 6v6, NFS (Sec. IV-B)", "6v6_incremental_nfs", "6v6_nfs"),
)


BASELINE_LABELS = {"3v3_ppo": "3v3 PPO", "6v6_ppo": "6v6 PPO", "6v6_incremental_ppo": "6v6 Incremental PPO"}
"""the modern baseline's rows (algo=ppo, not in the paper)"""
BASELINE_COMPARISONS: tuple[tuple[str, str, str], ...] = (
    # the modern baseline (algo=ppo, issue 27) against the paper's learners, where its runs are there
    ("PPO vs online Sarsa, 3v3", "3v3_ppo", "3v3_sarsa"),
    ("PPO vs NFS, 3v3", "3v3_ppo", "3v3_nfs"),
    ("PPO vs online Sarsa, 6v6", "6v6_ppo", "6v6_sarsa"),
    ("PPO vs NFS, 6v6", "6v6_ppo", "6v6_nfs"),
    ("PPO vs online Sarsa, 6v6 incremental", "6v6_incremental_ppo", "6v6_incremental_sarsa"),
    ("PPO vs NFS, 6v6 incremental", "6v6_incremental_ppo", "6v6_incremental_nfs"),
    ("3v3 vs 6v6, PPO", "3v3_ppo", "6v6_ppo"),
    ("incremental vs non-incremental 6v6, PPO", "6v6_incremental_ppo", "6v6_ppo"),
)


@dataclass(frozen=True)
class SeedRow:
    """One seed of an experiment: its last-WINDOW win and draw ratios and its games stopped by the time limit."""

    seed: int
    games: int
    win: float
    draw: float
    timeouts: int
    """games of the whole run with ``frames >= time_limit``"""
    time_limit: int
    complete: bool

    @property
    def trapped(self) -> bool:
        return bool(np.isfinite(self.draw) and self.draw > TRAPPED_DRAW_RATIO)


@dataclass(frozen=True)
class Row:
    """One experiment of our Table II."""

    experiment: str
    label: str
    summary: Summary
    """of the per-seed win ratios over the last WINDOW games"""
    games: tuple[int, ...]
    """games played by each seed"""
    complete: int
    """seeds whose run finished"""
    paper: PaperRow | None
    seeds: tuple[SeedRow, ...] = ()
    """every seed, in seed order (the draw columns come from them)"""

    @property
    def draw_mean(self) -> float:
        """mean over seeds of the last-WINDOW draw ratio (NaN without seeds)"""
        d = [s.draw for s in self.seeds if np.isfinite(s.draw)]
        return float(np.mean(d)) if d else math.nan

    @property
    def trapped(self) -> int:
        """seeds whose last WINDOW games are more than TRAPPED_DRAW_RATIO draws"""
        return trapped_seeds(np.array([s.draw for s in self.seeds]))

    @property
    def timeout_share(self) -> float:
        """timeouts of all seeds / games of all seeds (NaN without games)"""
        total = sum(s.games for s in self.seeds)
        return float(sum(s.timeouts for s in self.seeds) / total) if total else math.nan


@dataclass(frozen=True)
class Comparison:
    label: str
    a: str
    b: str
    ours: Difference
    paper_diff: float
    """the same difference of the paper's Table II means (NaN if either is not in it)"""


def seed_rows(records: Mapping[int, object]) -> tuple[SeedRow, ...]:
    """SeedRows of one experiment's runs ``{seed: report.runs.RunRecord}``, in seed order (runs with games)."""
    out = []
    for seed in sorted(records):
        r = records[seed]
        if not r.n_games:
            continue
        out.append(
            SeedRow(
                seed,
                r.n_games,
                last_window_win_ratio(r.won),
                last_window_win_ratio(r.draws),
                int(np.sum(r.timeouts)),
                r.time_limit,
                r.complete,
            )
        )
    return tuple(out)


def table_rows(
    last_window: Mapping[str, np.ndarray],
    games: Mapping[str, Sequence[int]],
    complete: Mapping[str, int],
    seeds: Mapping[str, Sequence[SeedRow]] | None = None,
) -> list[Row]:
    """One Row per experiment: the paper's six in its order (missing ones too), then any others.

    ``last_window[experiment]``: ``(n_seeds,)`` per-seed win ratios over the last WINDOW games;
    ``seeds[experiment]``: its SeedRows (seed_rows), for the draw columns and the list of seeds.
    """
    paper = paper_table2()
    names = list(paper) + sorted(set(last_window) - set(paper))
    rows = []
    for name in names:
        values = last_window.get(name, np.array([]))
        label = paper[name].label if name in paper else BASELINE_LABELS.get(name, name)
        rows.append(
            Row(
                name,
                label,
                summarise(values),
                tuple(games.get(name, ())),
                complete.get(name, 0),
                paper.get(name),
                tuple((seeds or {}).get(name, ())),
            )
        )
    return rows


def comparisons(last_window: Mapping[str, np.ndarray], confidence: float = 0.95) -> list[Comparison]:
    """The paper's comparisons as Welch differences of our per-seed values, beside the paper's difference;
    and the baseline's against the paper's learners (BASELINE_COMPARISONS) where a baseline's runs are."""
    paper = paper_table2()
    out = []
    baselines = tuple(c for c in BASELINE_COMPARISONS if c[1] in last_window)
    for label, a, b in COMPARISONS + baselines:
        ours = welch_difference(
            last_window.get(a, np.array([])), last_window.get(b, np.array([])), confidence
        )
        paper_diff = paper[a].mean - paper[b].mean if a in paper and b in paper else math.nan
        out.append(Comparison(label, a, b, ours, paper_diff))
    return out


# ---------------------------------------------------------------- formatting


def _num(x: float, signed: bool = False) -> str:
    if x is None or not np.isfinite(x):
        return "\u2013"
    return f"{x:+.2f}" if signed else f"{x:.2f}"


def _games(games: Sequence[int]) -> str:
    if not games:
        return "\u2013"
    lo, hi = min(games), max(games)
    return f"{lo}" if lo == hi else f"{lo}\u2013{hi}"


CSV_COLUMNS = (
    "experiment",
    "paper_label",
    "seeds",
    "complete_seeds",
    "games_min",
    "games_max",
    "mean",
    "std",
    "best",
    "paper_mean",
    "paper_std",
    "paper_best",
    "mean_minus_paper",
    "best_minus_paper",
    "draw_mean",
    "trapped_seeds",
    "timeout_share",
)


def write_csv(rows: Sequence[Row], path: Path) -> None:
    """table2.csv: ratios in [0, 1], empty where there is no value."""

    def cell(x: float | None) -> str:
        return "" if x is None or not np.isfinite(x) else f"{x:.4f}"

    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for r in rows:
            p = r.paper
            s = r.summary
            w.writerow(
                [
                    r.experiment,
                    p.label if p else "",
                    s.n,
                    r.complete,
                    min(r.games) if r.games else "",
                    max(r.games) if r.games else "",
                    cell(s.mean),
                    cell(s.std),
                    cell(s.best),
                    cell(p.mean if p else None),
                    cell(p.std if p else None),
                    cell(p.best if p else None),
                    cell(s.mean - p.mean if p else None),
                    cell(s.best - p.best if p else None),
                    cell(r.draw_mean),
                    r.trapped if r.seeds else "",
                    cell(r.timeout_share),
                ]
            )


def markdown_table(rows: Sequence[Row]) -> str:
    lines = [
        (
            "| experiment | seeds | games | mean | std | best | paper mean | paper std | paper best "
            "| mean \u2212 paper | best \u2212 paper | draws | trapped | time limit |"
        ),
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        p, s = r.paper, r.summary
        lines.append(
            f"| {r.label} | {s.n} | {_games(r.games)} | {_num(s.mean)} | {_num(s.std)} | {_num(s.best)} "
            f"| {_num(p.mean if p else math.nan)} | {_num(p.std if p else math.nan)} | {_num(p.best if p else math.nan)} "
            f"| {_num(s.mean - p.mean if p else math.nan, True)} | {_num(s.best - p.best if p else math.nan, True)} "
            f"| {_num(r.draw_mean)} | {r.trapped if r.seeds else _num(math.nan)} | {_share(r.timeout_share)} |"
        )
    return "\n".join(lines)


def _share(x: float) -> str:
    return "\u2013" if x is None or not np.isfinite(x) else f"{100 * x:.1f}%"


def markdown_seeds(rows: Sequence[Row]) -> str:
    """Every seed of every experiment: games, last-WINDOW win and draw ratios, time-limit games."""
    lines = [
        f"| experiment | seed | games | win (last {WINDOW}) | draws (last {WINDOW}) | time limit (all games) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        for s in r.seeds:
            trapped = " (trapped)" if s.trapped else ""
            lines.append(
                f"| {r.label} | {s.seed} | {s.games} | {_num(s.win)} | {_num(s.draw)}{trapped} "
                f"| {s.timeouts} ({_share(s.timeouts / s.games if s.games else math.nan)}) |"
            )
    return "\n".join(lines)


def unfinished_text(run) -> str:
    """``3v3_nfs seed 1 (120 of 40000 games)`` of a report.runs.RunRecord that has not finished."""
    target = "?" if run.games_target is None else str(run.games_target)
    return f"{run.experiment} seed {run.seed} ({run.n_games} of {target} games)"


def markdown_unfinished(runs: Sequence) -> str:
    """The runs that have not finished (report.runs.RunRecord): experiment, seed, games played of target."""
    lines = ["| experiment | seed | games played of target |", "|---|---:|---:|"]
    for r in runs:
        target = "?" if r.games_target is None else str(r.games_target)
        lines.append(f"| `{r.experiment}` | {r.seed} | {r.n_games} of {target} |")
    return "\n".join(lines)


def markdown_comparisons(comps: Sequence[Comparison]) -> str:
    conf = comps[0].ours.confidence if comps else 0.95
    lines = [
        f"| comparison | ours: difference of means [{conf:.0%} interval] | seeds | paper's difference |",
        "|---|---|---:|---:|",
    ]
    for c in comps:
        d = c.ours
        interval = "" if not np.isfinite(d.low) else f" [{d.low:+.2f}, {d.high:+.2f}]"
        star = " *" if d.excludes_zero else ""
        lines.append(
            f"| {c.label}: `{c.a}` \u2212 `{c.b}` | {_num(d.diff, True)}{interval}{star} "
            f"| {d.n_a} vs {d.n_b} | {_num(c.paper_diff, True)} |"
        )
    return "\n".join(lines)


def markdown_sweep(sweep: dict | None) -> str:
    if not sweep:
        return "No `sweep.json` beside the runs: wall time and machine unknown."
    sittings = sweep.get("sittings", [])
    m = sweep.get("machine", {})
    total = float(sweep.get("wall_time_s", 0.0))
    lines = [
        (
            f"Wall time of the whole sweep: **{total / 60:.1f} min** ({total:.0f} s) over {len(sittings)} "
            f"sitting{'s' * (len(sittings) != 1)}."
        ),
        "",
        (
            f"Machine: {m.get('cpu', '?')}, {m.get('cores', '?')} cores; {m.get('platform', '?')}; Python "
            f"{m.get('python', '?')}, numpy {m.get('numpy', '?')}, numba {m.get('numba', '?')}, torch {m.get('torch', '?')}."
        ),
        "",
        "| sitting started (UTC) | wall time | runs trained | already finished | failed | workers | games | seeds |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for s in sittings:
        note = " (interrupted)" if s.get("interrupted") else ""
        lines.append(
            f"| {s.get('started', '?')}{note} | {float(s.get('wall_time_s', 0)) / 60:.1f} min "
            f"| {s.get('runs_trained', '?')} | {s.get('runs_skipped', '?')} | {len(s.get('runs_failed', []))} "
            f"| {s.get('workers', '?')} | {s.get('games') or 'files'} | {s.get('seeds', '?')} |"
        )
    return "\n".join(lines)


def write_markdown(
    rows: Sequence[Row],
    comps: Sequence[Comparison],
    sweep: dict | None,
    path: Path,
    missing: Sequence[str] = (),
    notes: Sequence[str] = (),
    unfinished: Sequence = (),
) -> None:
    """table2.md; ``unfinished``: the runs left out because they have not finished
    (report.runs.RunRecord), listed after the table."""
    parts = [
        "# Table II: win ratio against the scripted opponent over each run's last 1000 games",
        "",
        (
            f"Per seed, the win ratio over its last {WINDOW} games (all of them if it played fewer); then the mean, "
            "sample standard deviation (ddof=1) and best over seeds. The paper's numbers are its Table II. "
            f"*draws*: the mean over seeds of the draw ratio over the same last {WINDOW} games; *trapped*: seeds "
            f"whose last {WINDOW} games are more than {TRAPPED_DRAW_RATIO:.0%} draws; *time limit*: the share "
            "of all the experiment's games stopped by the run's time limit (frames \u2265 `time_limit`)."
        ),
        "",
        markdown_table(rows),
        "",
    ]
    if missing:
        parts += [f"Missing (no finished runs yet): {', '.join(f'`{m}`' for m in missing)}.", ""]
    if unfinished:
        parts += [
            "## Unfinished runs",
            "",
            (
                "Not in the table, the comparisons or the figures: these runs have not finished (no complete "
                "`summary.json`); rerun their `scrl train` command to finish them."
            ),
            "",
            markdown_unfinished(unfinished),
            "",
        ]
    parts += [
        "## The paper's comparisons" + (" and the baseline's" if any(c.a in BASELINE_LABELS for c in comps) else ""),
        "",
        (
            "Difference of the experiments' mean last-1000 win ratios with a 95% interval from Welch's t "
            "(unequal variances, seeds as samples; no interval with fewer than two seeds a side). "
            "`*`: the interval excludes 0."
        ),
        "",
        markdown_comparisons(comps),
        "",
        "## Every seed",
        "",
        (
            f"Each seed's win and draw ratios over its last {WINDOW} games, and its games stopped by the time "
            "limit over the whole run."
        ),
        "",
        markdown_seeds(rows),
        "",
        "## Wall time and machine",
        "",
        markdown_sweep(sweep),
        "",
    ]
    if notes:
        parts += ["## Notes", "", *[f"- {n}" for n in notes], ""]
    Path(path).write_text("\n".join(parts))


WIDE_COLUMNS = (
    # (header, justify): the terminal's Table II; two-line headers, so that it fits 120 columns
    ("experiment", "left"),
    ("seeds", "right"),
    ("games", "right"),
    ("mean", "right"),
    ("std", "right"),
    ("best", "right"),
    ("paper\nmean", "right"),
    ("paper\nstd", "right"),
    ("paper\nbest", "right"),
    ("mean \u2212\npaper", "right"),
    ("draws", "right"),
    ("trapped", "right"),
)
NARROW_COLUMNS = ("experiment", "seeds", "games", "mean", "std", "best", "paper\nmean", "mean \u2212\npaper")
"""the columns left on a terminal too narrow for WIDE_COLUMNS (80 columns): ours, the paper's mean and
the difference; the rest is in table2.md"""


def _cells(r: Row) -> dict[str, str]:
    p, s = r.paper, r.summary
    return {
        "experiment": r.label,
        "seeds": str(s.n),
        "games": _games(r.games),
        "mean": _num(s.mean),
        "std": _num(s.std),
        "best": _num(s.best),
        "paper\nmean": _num(p.mean if p else math.nan),
        "paper\nstd": _num(p.std if p else math.nan),
        "paper\nbest": _num(p.best if p else math.nan),
        "mean \u2212\npaper": _num(s.mean - p.mean if p else math.nan, True),
        "draws": _num(r.draw_mean),
        "trapped": str(r.trapped) if r.seeds else _num(math.nan),
    }


def rich_table(rows: Sequence[Row], width: int | None = None):
    """Table II as a rich Table for a terminal ``width`` columns wide (None: any width): every column
    (WIDE_COLUMNS) where they fit unwrapped, else NARROW_COLUMNS, whose experiment names may wrap onto
    two lines; no cell is ever cut short."""
    from rich.console import Console
    from rich.measure import Measurement
    from rich.table import Table

    title = f"Table II: win ratio over the last {WINDOW} games (ours vs the paper)"
    wide = Table(title=title)
    for col, justify in WIDE_COLUMNS:
        wide.add_column(col, justify=justify, no_wrap=True)
    for r in rows:
        wide.add_row(*_cells(r).values())
    if width is None:
        return wide
    console = Console(width=10_000)  # to measure the whole width the table would take
    if Measurement.get(console, console.options, wide).maximum <= width:
        return wide
    narrow = Table(title=title, caption="paper std and best, draws and trapped seeds: table2.md")
    for col in NARROW_COLUMNS:
        # an experiment name may wrap at its spaces; numbers never do, so never shrink
        narrow.add_column(col, justify="left" if col == "experiment" else "right", no_wrap=col != "experiment")
    for r in rows:
        cells = _cells(r)
        narrow.add_row(*(cells[c] for c in NARROW_COLUMNS))
    return narrow


def read_sweep(out: Path, runs: Path) -> dict | None:
    """``sweep.json`` from ``out`` or beside the runs folder, if there is one."""
    for candidate in (Path(out) / "sweep.json", Path(runs).parent / "sweep.json"):
        try:
            return json.loads(candidate.read_text())
        except (OSError, ValueError):
            continue
    return None
