"""``scrl report``: Figures 3-5 and Table II (with the paper's numbers and comparisons) from run folders.

``report(runs, out)`` reads every ``<runs>/<experiment>/seed<k>`` (games.csv, summary.json) and writes
``fig3.png``, ``fig4.png``, ``fig5.png``, ``table2.csv`` and ``table2.md`` to ``out``. Experiments with
no runs are reported as missing; figures and tables show what exists.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from starcraft_rl.report import figures, stats, table2
from starcraft_rl.report.runs import RunRecord, load_runs

__all__ = ["experiment_numbers", "report"]


def experiment_numbers(
    runs: dict[str, dict[int, RunRecord]],
) -> tuple[dict[str, stats.Band], dict[str, np.ndarray]]:
    """Per experiment, the Fig. 3-5 band over seeds and the per-seed last-window win ratios ``(n_seeds,)``.

    Every experiment uses the paper's 500-game blocks unless some run is too short for five of them
    (a quick sweep), in which case all use the same smaller block (stats.block_size).
    """
    lengths = [r.n_games for seeds in runs.values() for r in seeds.values() if r.n_games]
    block = stats.block_size(min(lengths, default=stats.BLOCK))
    bands, last = {}, {}
    for name, seeds in runs.items():
        ordered = [seeds[k] for k in sorted(seeds)]
        curves = [stats.block_win_ratios(r.won, block) for r in ordered]
        bands[name] = stats.mean_band(stats.stack_blocks(curves), block)
        last[name] = np.array([stats.last_window_win_ratio(r.won) for r in ordered if r.n_games])
    return bands, last


def report(runs: str, out: str) -> None:
    """Write the figures and Table II for the run folders under ``runs`` to ``out``; print Table II."""
    from rich.console import Console

    console = Console(highlight=False)
    if not console.is_terminal:  # a log file or a pipe: room for the whole table rather than 80 columns
        console.width = 120
    out_dir = Path(out)
    out_dir.mkdir(parents=True, exist_ok=True)
    records, warnings = load_runs(Path(runs))
    for w in warnings:
        console.print(f"[yellow]warning[/]: {w}", soft_wrap=True)

    bands, last = experiment_numbers(records)
    paper = table2.paper_table2()
    missing = [name for name in paper if name not in records]
    figures.write_figures(
        bands, {k: v.mean for k, v in paper.items()}, out_dir, {m: "no runs yet" for m in missing}
    )

    games = {name: [r.n_games for r in seeds.values()] for name, seeds in records.items()}
    complete = {name: sum(r.complete for r in seeds.values()) for name, seeds in records.items()}
    rows = table2.table_rows(last, games, complete)
    comps = table2.comparisons(last)
    notes = []
    if any(b.block != stats.BLOCK for b in bands.values()):
        notes.append(
            f"Runs were too short for 500-game blocks: the figures use {next(iter(bands.values())).block}-game blocks."
        )
    short = sorted(name for name, g in games.items() if g and min(g) < stats.WINDOW)
    if short:
        notes.append(
            f"Fewer than {stats.WINDOW} games in some runs of {', '.join(short)}: their win ratio is over all their games."
        )
    table2.write_csv(rows, out_dir / "table2.csv")
    table2.write_markdown(
        rows, comps, table2.read_sweep(out_dir, Path(runs)), out_dir / "table2.md", missing, notes
    )

    console.print(table2.rich_table(rows))
    if missing:
        console.print(f"missing (no runs yet): {', '.join(missing)}")
    console.print(
        f"wrote {', '.join(f.file for f in figures.FIGURES)}, table2.csv and table2.md to {out_dir}"
    )
