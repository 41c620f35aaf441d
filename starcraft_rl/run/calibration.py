"""Calibration (``scrl calibration``, ``make calibration``): every scripted player, and the evader, as
blue against red = ``builtin`` at 3v3, 6v6 and 15v16, as one markdown table beside the real game's figures.

    scrl calibration [games=2000] [seed=0] [workers=N] [out=results/calibration.md]   (config.CalibrationConfig)

Each cell is a duel (run/duel.py ``duel_results`` and ``summarize``: the same games, the same
numbers, as ``scrl duel``): games 0..games-1 of the seed, on ``workers`` processes (the results do
not depend on how many). The table holds, per blue player and scenario, the win, draw and loss
ratios, the 95% Wilson interval of the win ratio, and, where one exists, Usunier et al.'s figure
for 15 vs 16 marines against the real game's built-in AI. The file depends only on its settings
(no timings, no dates), so rerunning it gives the same bytes.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from starcraft_rl.config import CalibrationConfig, DuelConfig
from starcraft_rl.paths import output_file
from starcraft_rl.registry import AGENT_PLAYERS, SCRIPTS
from starcraft_rl.run.duel import duel_results, summarize
from starcraft_rl.sim.settings import TIME_LIMIT

RED = "builtin"
SCENARIOS = ("3v3", "6v6", "15v16")
GAMES = CalibrationConfig().games
MADE_BY = "`python -m starcraft_rl.run.calibration --games {games} --seed {seed}` (`make calibration`)"
"""the command named in the table: kept as results/calibration.md has it, so that a rerun gives the same
bytes (``scrl calibration games=... seed=...`` runs it today)"""
EXCLUDED = ("legacy_builtin", "builtin_nochase", "builtin_guard")
"""variants of the opponent itself, calibrated where they are defined, not players for blue"""
USUNIER_15V16 = {"attack_closest": 0.81, "weakest_closest": 0.10, "no_overkill": 0.68}
"""Usunier et al. 2016, Table 1: win rate of 15 marines against 16 of the built-in AI in the real
game (quoted by secondary notes: /work/shared/reference/brood-war-marine.md); their ``c``, ``wc`` and
``nok_nc``"""


def blue_players() -> tuple[str, ...]:
    """Every script but EXCLUDED (``builtin`` too: the mirror baseline, and at 15v16 the cost of the
    missing marine), then the evader."""
    return tuple(s for s in SCRIPTS if s not in EXCLUDED) + AGENT_PLAYERS


def run_calibration(games: int = GAMES, run_seed: int = 0, workers: int = 1, log=None) -> list[dict]:
    """One duel summary (run/duel.py SUMMARY_FIELDS, with ``blue`` and ``scenario``) per blue
    player and scenario, players in blue_players() order, scenarios in SCENARIOS order."""
    cells = [DuelConfig(scenario=sc, blue=blue, red=RED, games=games, seed=run_seed, workers=workers,
                        time_limit=TIME_LIMIT, progress=False) for blue in blue_players() for sc in SCENARIOS]
    for cfg in cells:
        cfg.check()  # every cell before any game
    rows = []
    for cfg in cells:
        t0 = time.perf_counter()
        summary = summarize(*duel_results(cfg))
        summary.update(blue=cfg.blue, scenario=cfg.scenario)
        rows.append(summary)
        if log is not None:
            print(f"{cfg.blue:>16} {cfg.scenario:>6}: win {summary['win_rate']:.3f} "
                  f"({summary['games_per_second']:,.0f} games/s, {time.perf_counter() - t0:.1f} s with start-up)",
                  file=log, flush=True)
    return rows


def format_table(rows: list[dict], games: int, run_seed: int) -> str:
    """The markdown file: a header saying what was played, the table, notes on the real-game column."""
    lines = [
        f"# Calibration: scripted players against `{RED}`",
        "",
        (f"Blue player against red = `{RED}`, {games:,} games a row (games 0..{games - 1} of seed {run_seed}), "
        f"time limit {TIME_LIMIT} frames. Made by {MADE_BY.format(games=games, seed=run_seed)}. "
        "Win, draw and loss are ratios of the games (a draw: both sides "
        "emptied in one frame, or the time limit); the interval is the 95% Wilson interval of the win ratio. "
        "The last column is Usunier et al. 2016 (Table 1), 15 vs 16 marines against the real game's built-in "
        "AI, where they report the player."),
        "",
        "| blue | scenario | win | draw | loss | win 95% interval | Usunier et al. 2016, real game |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        n = r["games"]
        real = USUNIER_15V16.get(r["blue"], "") if r["scenario"] == "15v16" else ""
        real = f"{real:.2f}" if real != "" else ""
        lines.append(f"| `{r['blue']}` | {r['scenario']} | {r['wins'] / n:.3f} | {r['draws'] / n:.3f} | "
                     f"{r['losses'] / n:.3f} | {r['win_rate_low']:.3f} to {r['win_rate_high']:.3f} | {real} |")
    lines += [
        "",
        ("Players: `evader` is the agent's controller with every phase-two decision \"evade\" "
        "(agent/evader.py); the others are sim/scripts.py (each docstring is its rule). Usunier et al.'s "
        "`c`, `wc` and `nok_nc` are `attack_closest`, `weakest_closest` and `no_overkill` here."),
        "",
        ("Where the real game's figures and ours can differ, for reasons of set-up rather than of the rules "
        "compared: their marines fought on a real map with the engine's pathing and unit pushing (ours: "
        "boxes that block, sim/rules.py move_units), in formations and distances of their maps (ours: "
        "sim/scenarios.py), and their players ordered every few frames through BWAPI's command latency "
        f"(ours: every frame, {DuelConfig().latency} frames late, sim/latency.py, as BWAPI's single-player "
        "latency; `builtin`, the engine's own AI, at once); their `wc` and `nok_nc` (TorchCraft examples) "
        "differ in details the scripts' docstrings name; and their figures are quoted, not re-measured."),
        "",
    ]
    return "\n".join(lines)


def check_paths(cfg: CalibrationConfig) -> None:
    """``out=`` is a markdown file in a writable folder (before any game)."""
    output_file("out", cfg.out, (".md",), "a file name ending in .md")


def calibrate(cfg: CalibrationConfig) -> int:
    """Play the calibration and write its table (written under a temporary name, then renamed, so a
    failure leaves nothing half-written); returns 0. Bad input raises UsageError before any game."""
    cfg.check()
    check_paths(cfg)
    out = Path(cfg.out)
    workers = cfg.workers if cfg.workers is not None else os.cpu_count() or 1
    rows = run_calibration(cfg.games, cfg.seed, workers, log=sys.stderr)
    text = format_table(rows, cfg.games, cfg.seed)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    try:
        tmp.write_text(text)
        tmp.replace(out)
    finally:
        tmp.unlink(missing_ok=True)  # a Ctrl-C or a full disk mid-write: no .tmp left behind
    print(f"wrote {out}", file=sys.stderr)
    return 0
