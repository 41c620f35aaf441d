"""``scrl report``: Figures 3-5 and Table II (with the paper's numbers and comparisons) from run folders.

``report(runs, out)`` reads every run folder under ``runs`` (``<runs>/<experiment>/seed<k>``, the layout of
starcraft_rl/run/layout.py that ``scrl train`` and the sweep write; games.csv or a published run's
games.csv.gz, summary.json, the time limit from the run's identity) and writes
``fig3.png``, ``fig4.png``, ``fig5.png``, ``table2.csv`` and ``table2.md`` to ``out``. Experiments with
no finished run are reported as missing; figures and tables show what exists.

Only finished runs (a complete summary.json) are reported: they alone enter Table II, the comparisons,
the figures and the choice of block size. A run still going, or interrupted, is listed apart (experiment,
seed, games played of its target) and never averaged. The rule is the same whatever else the folder
holds: beside finished runs the list is printed and written into table2.md; with no finished run there
is no report to write, as for an empty folder, so the list goes into the one-line ReportError instead
(``scrl report``: exit 2, nothing written).

The seeds of an experiment are averaged only over the same games: where its finished seeds played
different numbers of games the report is refused (ReportError naming the experiment and the counts)
unless ``games=n`` names the games to compare over, each run's first ``n`` (a finished run with fewer is
refused).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from rich.markup import escape

from starcraft_rl.config import UsageError
from starcraft_rl.paths import written_together
from starcraft_rl.report import figures, stats, table2
from starcraft_rl.report.runs import RunRecord, load_runs
from starcraft_rl.run import layout

__all__ = ["ReportError", "check_report", "draw_bands", "experiment_numbers", "report"]


def _block(runs: dict[str, dict[int, RunRecord]]) -> int:
    """The paper's 500-game blocks unless some run is too short for five of them (a quick sweep), in
    which case every experiment uses the same smaller block (stats.block_size)."""
    lengths = [r.n_games for seeds in runs.values() for r in seeds.values() if r.n_games]
    return stats.block_size(min(lengths, default=stats.BLOCK))


def experiment_numbers(
    runs: dict[str, dict[int, RunRecord]],
) -> tuple[dict[str, stats.Band], dict[str, np.ndarray]]:
    """Per experiment, the Fig. 3-5 band over seeds and the per-seed last-window win ratios ``(n_seeds,)``.

    Every experiment uses the same block (``_block``).
    """
    block = _block(runs)
    bands, last = {}, {}
    for name, seeds in runs.items():
        ordered = [seeds[k] for k in sorted(seeds)]
        curves = [stats.block_win_ratios(r.won, block) for r in ordered]
        bands[name] = stats.mean_band(stats.stack_blocks(curves), block)
        last[name] = np.array([stats.last_window_win_ratio(r.won) for r in ordered if r.n_games])
    return bands, last


def draw_bands(runs: dict[str, dict[int, RunRecord]]) -> dict[str, stats.Band]:
    """Per experiment, the draw ratio per block over seeds (the same blocks as ``experiment_numbers``)."""
    block = _block(runs)
    return {
        name: stats.mean_band(
            stats.stack_blocks([stats.block_win_ratios(seeds[k].draws, block) for k in sorted(seeds)]), block
        )
        for name, seeds in runs.items()
    }


class ReportError(ValueError):
    """Nothing to report, or nowhere to write it: one line naming the value (``scrl report`` exits 2)."""


def check_report(runs: str | Path, out: str | Path, beside: str | Path | None = None) -> Path:
    """Everything about ``runs``, ``out`` and ``beside`` that can be known before reading a run;
    ReportError if bad.

    ``out`` must be a folder that can be written, and not a sweep's folder (it holds ``runs/`` and a
    report) unless these are its runs: the report of other runs would replace the sweep's own.
    """
    runs_dir = Path(str(runs))
    if not str(runs).strip() or not runs_dir.is_dir():
        raise ReportError(f"runs={str(runs)!r}: no such folder (the folder holding `scrl train` runs)")
    if beside is not None and not Path(str(beside)).is_dir():
        raise ReportError(f"beside={str(beside)!r}: no such folder (a folder of `scrl train` runs to show beside them)")
    try:
        out_dir = layout.check_output_folder("out", out)
    except ValueError as e:
        raise ReportError(str(e)) from None
    own = out_dir / "runs"
    other = runs_dir.resolve() not in (own.resolve(), out_dir.resolve())  # runs=out: see _no_runs_message
    if own.is_dir() and (out_dir / "table2.md").exists() and other:
        raise ReportError(
            f"out={str(out)!r} holds the report of {own}; the report of runs={str(runs)!r} would replace it: "
            "choose another out= (by default the report goes into the runs folder)"
        )
    return out_dir


def check_paths(cfg) -> None:
    """``scrl report``'s paths (a config.ReportConfig), before anything is read: check_report."""
    try:
        check_report(cfg.runs, cfg.out, cfg.beside)
    except ReportError as e:
        raise UsageError(str(e)) from None


def _runs_list(runs: list[RunRecord], most: int = 3) -> str:
    """``3v3_nfs seed 1 (120 of 40000 games), ...``: at most ``most`` of them, then how many more."""
    named = ", ".join(table2.unfinished_text(r) for r in runs[:most])
    return named + (f" and {len(runs) - most} more" if len(runs) > most else "")


def _no_runs_message(runs: Path, unfinished: list[RunRecord]) -> str:
    message = (
        f"runs={str(runs)!r}: no finished runs (<experiment>/seed<k> folders with a complete summary.json)"
    )
    if unfinished:
        n = len(unfinished)
        return message + (
            f"; {n} run{'s' * (n != 1)} there ha{'ve' if n != 1 else 's'} not finished yet: "
            f"{_runs_list(unfinished)}; nothing written"
        )
    if (runs / "runs").is_dir():
        return message + f"; did you mean runs={runs / 'runs'}? nothing written"
    return message + "; nothing written"


def finished_runs(
    records: dict[str, dict[int, RunRecord]], games: int | None = None
) -> tuple[dict[str, dict[int, RunRecord]], list[RunRecord]]:
    """``(finished, unfinished)``: the finished runs ``{experiment: {seed: run}}``, each cut to its first
    ``games`` games if given, and the others in experiment and seed order.

    ReportError where an experiment's finished seeds played different numbers of games and ``games``
    is not given, or where a finished run played fewer than ``games``.
    """
    finished: dict[str, dict[int, RunRecord]] = {}
    unfinished: list[RunRecord] = []
    for name in sorted(records):
        for seed in sorted(records[name]):
            r = records[name][seed]
            if r.complete:
                finished.setdefault(name, {})[seed] = r
            else:
                unfinished.append(r)
    if games is None:
        for name, seeds in finished.items():
            counts = sorted({r.n_games for r in seeds.values()})
            if len(counts) > 1:
                raise ReportError(
                    f"{name}: its finished seeds played different numbers of games "
                    f"({', '.join(map(str, counts[:-1]))} and {counts[-1]}); name the games to compare over "
                    f"with games=<n> (at most {counts[0]}); nothing written"
                )
        return finished, unfinished
    short = [r for seeds in finished.values() for r in seeds.values() if r.n_games < games]
    if short:
        fewest = min(short, key=lambda r: r.n_games)
        raise ReportError(
            f"games={games}: {fewest.experiment} seed {fewest.seed} finished at {fewest.n_games} games, "
            f"fewer than {games} ({len(short)} finished run{'s' * (len(short) != 1)} too short); "
            "choose a smaller games=; nothing written"
        )
    return {name: {k: r.first(games) for k, r in seeds.items()} for name, seeds in finished.items()}, unfinished


def _console():
    """The terminal's width where it is one, else that of ``COLUMNS``, else 120 (a log file or a pipe:
    room for the whole table rather than 80 columns); Table II takes its layout from it."""
    from rich.console import Console

    console = Console(highlight=False)
    if not console.is_terminal and not os.environ.get("COLUMNS", "").strip().isdigit():
        console.width = 120
    return console


def report(runs: str, out: str, games: int | None = None, beside: str | None = None) -> None:
    """Write the figures and Table II for the finished runs under ``runs`` to ``out``; print Table II
    (a narrower layout on a narrow terminal, table2.rich_table) and the unfinished runs.

    Checks first (check_report), then reads; with no finished run, or seeds that cannot be compared
    (finished_runs), it raises ReportError and writes nothing. ``games``: compare every finished run
    over its first ``games`` games. ``beside``: another folder of runs (read only), whose runs of the
    experiments ``runs`` has none of are reported as if they were there (``make baselines``: the
    paper's learners' published runs beside PPO's). The files are made in a temporary folder inside
    ``out`` and moved into place at the end.
    """
    from rich.console import Console

    out_dir = check_report(runs, out, beside)
    console = _console()
    errors = Console(stderr=True, highlight=False)
    records, warnings = load_runs(Path(runs))
    taken: list[str] = []
    if beside is not None:
        more, more_warnings = load_runs(Path(beside))
        taken = sorted(name for name in more if name not in records)
        records.update({name: more[name] for name in taken})
        warnings += more_warnings
    finished, unfinished = finished_runs(records, games)
    if not finished:
        raise ReportError(_no_runs_message(Path(runs), unfinished))
    for w in warnings:
        errors.print(f"[yellow]warning[/]: {escape(w)}", soft_wrap=True)

    bands, last = experiment_numbers(finished)
    paper = table2.paper_table2()
    missing = [name for name in paper if name not in finished]
    counts = {name: [r.n_games for r in seeds.values()] for name, seeds in finished.items()}
    complete = {name: len(seeds) for name, seeds in finished.items()}
    seeds = {name: table2.seed_rows(s) for name, s in finished.items()}
    rows = table2.table_rows(last, counts, complete, seeds)
    comps = table2.comparisons(last)
    notes = []
    if taken:
        notes.append(f"The runs of {', '.join(f'`{n}`' for n in taken)} are those in `{beside}` (`beside=`).")
    if games is not None:
        notes.append(f"Every run is compared over its first {games} games (`games={games}`).")
    if any(b.block != stats.BLOCK for b in bands.values()):
        notes.append(
            f"Runs were too short for 500-game blocks: the figures use {next(iter(bands.values())).block}-game blocks."
        )
    short = sorted(name for name, g in counts.items() if g and min(g) < stats.WINDOW)
    if short:
        notes.append(
            f"Fewer than {stats.WINDOW} games in some runs of {', '.join(short)}: their win ratio is over all their games."
        )

    names = [f.file for f in figures.FIGURES] + ["table2.csv", "table2.md"]
    with written_together(out_dir, ".report-") as staging:
        figures.write_figures(
            bands,
            {k: v.mean for k, v in paper.items()},
            staging,
            {m: "no finished runs yet" for m in missing},
            draw_bands(finished),
        )
        table2.write_csv(rows, staging / "table2.csv")
        table2.write_markdown(
            rows,
            comps,
            table2.read_sweep(out_dir, Path(runs)),
            staging / "table2.md",
            missing,
            notes,
            unfinished,
        )

    console.print(table2.rich_table(rows, console.width))
    if missing:
        console.print(f"missing (no finished runs yet): {', '.join(missing)}", soft_wrap=True)
    if unfinished:
        console.print(
            f"not finished, left out of Table II and the figures ({len(unfinished)}):", soft_wrap=True
        )
        for r in unfinished:
            console.print(f"  {escape(table2.unfinished_text(r))}", soft_wrap=True)
    console.print(f"wrote {', '.join(names[:-1])} and {names[-1]} to {escape(str(out_dir))}", soft_wrap=True)
