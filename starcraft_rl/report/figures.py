"""Figures 3-5: win ratio per block of games against games played, one panel per learner; beside it,
in a lower panel, the draw ratio per block (a game stopped by the time limit, or both sides emptied
in one frame), so that a flat win curve shows whether the games were lost or drawn.

Plot functions take a matplotlib ``ax`` and return it; ``learning_figure`` lays out a figure and
``write_figures`` saves the paper's three. No pyplot: figures are made and saved without global state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from starcraft_rl.config import BASELINE_EXPERIMENTS
from starcraft_rl.report.stats import Band

MEAN_COLOR = "tab:blue"  # the paper's mean line is blue, its 68% interval red (Fig. 3 caption)
BAND_COLOR = "tab:red"
PAPER_COLOR = "black"
DRAW_COLOR = "tab:purple"  # the draw ratio's own panel, so that it hides nothing of the win ratio's


@dataclass(frozen=True)
class FigureSpec:
    """One of the paper's learning-curve figures: a title and one (experiment, panel title) per panel."""

    file: str
    title: str
    panels: tuple[tuple[str, str], ...]


FIGURES = (
    FigureSpec(
        "fig3.png",
        "Fig. 3: 3v3, from random weights",
        (("3v3_sarsa", "Online Sarsa"), ("3v3_nfs", "Neural-fitted Sarsa"), ("3v3_ppo", "PPO (TorchRL)")),
    ),
    FigureSpec(
        "fig4.png",
        "Fig. 4: 6v6, from random weights (non-incremental)",
        (("6v6_sarsa", "Online Sarsa"), ("6v6_nfs", "Neural-fitted Sarsa"), ("6v6_ppo", "PPO (TorchRL)")),
    ),
    FigureSpec(
        "fig5.png",
        "Fig. 5: 6v6, starting from the 3v3 networks (incremental)",
        (("6v6_incremental_sarsa", "Online Sarsa"), ("6v6_incremental_nfs", "Neural-fitted Sarsa"),
         ("6v6_incremental_ppo", "PPO (TorchRL)")),
    ),
)


def plot_learning_curve(
    ax: Axes,
    band: Band,
    title: str,
    paper_mean: float | None = None,
    paper_window: int = 1000,
) -> Axes:
    """Mean win ratio per block with its 68% band (mean +- s.e. over seeds) and, if given, the paper's
    Table II mean as a dashed line over the last ``paper_window`` games of our curve, where it was measured."""
    n_max = int(band.n_seeds.max()) if len(band.n_seeds) else 0
    ax.fill_between(
        band.games,
        band.low,
        band.high,
        color=BAND_COLOR,
        alpha=0.25,
        linewidth=0,
        label="68% band (mean \u00b1 s.e.)",
    )
    ax.plot(
        band.games,
        band.mean,
        color=MEAN_COLOR,
        linewidth=1.6,
        label=f"mean of {n_max} seed{'s' * (n_max != 1)}",
    )
    if paper_mean is not None and np.isfinite(paper_mean) and len(band.games):
        end = float(band.games[-1])
        start = max(0.0, end - max(paper_window, 0.15 * end))
        ax.hlines(
            paper_mean,
            start,
            end,
            colors=PAPER_COLOR,
            linestyles="--",
            linewidth=2.0,
            zorder=3,
            label=f"paper, Table II: {paper_mean:.2f}",
        )
    _style(ax, title, band.block)
    ax.legend(loc="best", fontsize=8, framealpha=0.8)
    return ax


def plot_draw_curve(ax: Axes, band: Band) -> Axes:
    """Mean draw ratio per block with its 68% band (as the win ratio's), on a 0-1 axis."""
    ax.fill_between(band.games, band.low, band.high, color=DRAW_COLOR, alpha=0.2, linewidth=0)
    ax.plot(band.games, band.mean, color=DRAW_COLOR, linewidth=1.4)
    ax.set_xlabel("games played")
    ax.set_ylabel("draw ratio", fontsize=9)
    ax.set_ylim(-0.03, 1.03)
    ax.set_yticks([0, 0.5, 1])
    ax.set_xlim(left=0)
    ax.grid(True, alpha=0.3)
    ax.xaxis.set_major_formatter(lambda x, _: f"{x / 1000:g}k" if x >= 1000 else f"{x:g}")
    return ax


def plot_missing(ax: Axes, title: str, reason: str = "no runs yet", block: int = 500) -> Axes:
    """An empty panel that says what is missing, so a figure shows what exists."""
    ax.text(0.5, 0.5, reason, transform=ax.transAxes, ha="center", va="center", color="0.4", fontsize=11)
    _style(ax, title, block)
    ax.set_xticks([])
    return ax


def _style(ax: Axes, title: str, block: int) -> None:
    ax.set_title(title, fontsize=11)
    ax.set_xlabel("games played")
    ax.set_ylabel(f"win ratio per {block}-game block")
    ax.set_ylim(-0.02, 1.02)  # a little room, so a curve at 0 or 1 is not hidden by the frame
    ax.set_xlim(left=0)
    ax.grid(True, alpha=0.3)
    ax.xaxis.set_major_formatter(lambda x, _: f"{x / 1000:g}k" if x >= 1000 else f"{x:g}")


def learning_figure(
    spec: FigureSpec,
    bands: Mapping[str, Band],
    paper_means: Mapping[str, float],
    missing: Mapping[str, str] | None = None,
    draws: Mapping[str, Band] | None = None,
) -> Figure:
    """One panel per learner of ``spec`` from ``bands`` keyed by experiment (absent: an empty panel);
    given ``draws`` (keyed the same way), a lower panel under each with its draw ratio."""
    rows = 1 if draws is None else 2
    # a baseline's panel only where its runs are: the paper's figures stay the paper's two panels
    panels = [p for p in spec.panels if p[0] not in BASELINE_EXPERIMENTS or p[0] in bands]
    fig = Figure(figsize=(5.2 * len(panels), 4.0 + 1.4 * (rows - 1)), layout="constrained")
    grid = fig.subplots(
        rows, len(panels), sharex="col", squeeze=False, gridspec_kw={"height_ratios": [3.0, 1.0][:rows]}
    )
    axes: Sequence[Axes] = grid[0]
    for ax in axes[1:]:
        ax.sharey(axes[0])
    blocks = {b.block for b in bands.values()}
    for ax, (experiment, title) in zip(axes, panels):
        if experiment in bands and len(bands[experiment].games):
            plot_learning_curve(ax, bands[experiment], title, paper_means.get(experiment))
        else:
            reason = (missing or {}).get(experiment, f"no runs of {experiment}")
            plot_missing(ax, title, reason, min(blocks, default=500))
    if draws is not None:
        for ax, low, (experiment, _) in zip(axes, grid[1], panels):
            ax.set_xlabel("")
            ax.tick_params(labelbottom=False)
            if experiment in draws and len(draws[experiment].games) and experiment in bands:
                plot_draw_curve(low, draws[experiment])
            else:
                low.set_axis_off()
        for low in grid[1][1:]:
            low.set_ylabel("")
            low.tick_params(labelleft=False)
    for ax in axes[1:]:
        ax.set_ylabel("")
        ax.tick_params(labelleft=False)
    fig.suptitle(spec.title, fontsize=12)
    return fig


def write_figures(
    bands: Mapping[str, Band],
    paper_means: Mapping[str, float],
    out: Path,
    missing: Mapping[str, str] | None = None,
    draws: Mapping[str, Band] | None = None,
) -> list[Path]:
    """Save fig3.png, fig4.png and fig5.png to ``out`` (with the draw ratios of ``draws``); returns their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for spec in FIGURES:
        fig = learning_figure(spec, bands, paper_means, missing, draws)
        fig.savefig(out / spec.file, dpi=130)
        paths.append(out / spec.file)
    return paths
