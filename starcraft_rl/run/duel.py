"""``scrl duel``: scripted players against each other, many games, a summary with a 95% interval.

Games are played in chunks of consecutive game indices (0 .. games-1 of the run seed), by one or
more worker processes; each game's randomness is its own (sim/rng.py), so the results are the same
for any number of workers or chunk size. Blue may also be the ``evader`` (agent/evader.py), which
plays through the agent's controller.
"""

from __future__ import annotations

import json
import math
import sys
import time

import numpy as np

from starcraft_rl import interrupt
from starcraft_rl.compile_cache import compiling
from starcraft_rl.config import DuelConfig
from starcraft_rl.registry import AGENT_PLAYERS
from starcraft_rl.report.stats import wilson_interval
from starcraft_rl.run.workers import map_ordered
from starcraft_rl.sim.battle import R_BLUE_ALIVE, R_FRAMES, R_OUTCOME, R_RED_ALIVE
from starcraft_rl.sim.settings import FRAMES_PER_SECOND

CHUNK_GAMES = 2048
"""games per chunk: large enough that a chunk's overhead vanishes, small enough for a lively bar"""

SUMMARY_FIELDS = (
    "wins",
    "draws",
    "losses",
    "games",
    "win_rate",
    "win_rate_low",
    "win_rate_high",
    "mean_frames",
    "mean_blue_survivors",
    "mean_red_survivors",
    "games_per_second",
)


def _chunks(games: int, workers: int) -> list[np.ndarray]:
    # at least 4 chunks a worker, so that workers finish together
    size = max(1, min(CHUNK_GAMES, math.ceil(games / (4 * workers))))
    return [np.arange(start, min(start + size, games), dtype=np.int64) for start in range(0, games, size)]


def _play_chunk(task: tuple) -> np.ndarray:
    seed, games, game, blue, red = task
    with interrupt.deferred():  # Ctrl-C: after the chunk's compiled games (starcraft_rl/interrupt.py)
        return _play(seed, games, game, blue, red)


def _play(seed, games, game, blue, red) -> np.ndarray:
    # imported when games are played (numba compiles them): the summary and its printing need none
    from starcraft_rl.sim.game import play_scripted_games

    if blue < 0:  # an agent player (agent/evader.py): the controller plays blue
        from starcraft_rl.agent.evader import evader_setup, play_evader_games  # torch, only for the evader

        setup = evader_setup(game, red)
        if len(games) == 0:  # duel_results' warm-up: compile here (one game), so forked workers inherit it
            return play_evader_games(seed, np.zeros(1, dtype=np.int64), setup)[:0]
        return play_evader_games(seed, games, setup)
    return play_scripted_games(seed, games, game, blue, red, True)


def progress_bar(name: str, enabled: bool):
    """A transient bar of games on a terminal's stderr (disabled elsewhere); its tasks carry a
    ``rate`` field."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    console = Console(stderr=True)
    return Progress(
        TextColumn(f"[bold]{name}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("games"),
        TextColumn("{task.fields[rate]}"),
        TimeRemainingColumn(),
        console=console,
        transient=True,
        disable=not (enabled and console.is_terminal),
    )


def duel_results(cfg: DuelConfig) -> tuple[np.ndarray, float]:
    """Play the duel's games; returns (results (games, N_RESULTS) in game order, seconds of play).

    The seconds exclude compiling the simulator (done once, before the clock starts).
    """
    from starcraft_rl.sim.scenarios import game_of  # numba: only when games are played
    from starcraft_rl.sim.scripts import script_index

    cfg.check()
    game = game_of(cfg.game_settings())
    # blue: a script's index, or -1 for the evader (the only agent player)
    blue = -1 - AGENT_PLAYERS.index(cfg.blue) if cfg.blue in AGENT_PLAYERS else script_index(cfg.blue)
    red = script_index(cfg.red)
    chunks = _chunks(cfg.games, cfg.workers)
    tasks = [(cfg.seed, games, game, blue, red) for games in chunks]
    with progress_bar("duel", cfg.progress) as progress:
        bar = progress.add_task("duel", total=cfg.games, rate="compiling the simulator")
        # compile (or load from numba's cache) in this process, so that forked workers inherit it
        with compiling("the simulator"):
            _play_chunk((cfg.seed, np.zeros(0, dtype=np.int64), game, blue, red))
        start = time.perf_counter()

        def advance(result: np.ndarray) -> None:
            elapsed = time.perf_counter() - start
            done = progress.tasks[0].completed + len(result)
            progress.update(bar, advance=len(result), rate=f"{done / max(elapsed, 1e-9):,.0f} games/s")

        results = map_ordered(_play_chunk, tasks, cfg.workers, on_result=advance)
        seconds = time.perf_counter() - start
    return np.concatenate(results), seconds


def summarize(results: np.ndarray, seconds: float) -> dict:
    """The duel's numbers from its results (n, N_RESULTS); fields are SUMMARY_FIELDS."""
    n = len(results)
    wins = int(np.sum(results[:, R_OUTCOME] == 1.0))
    losses = int(np.sum(results[:, R_OUTCOME] == -1.0))
    low, high = wilson_interval(wins, n)
    return {
        "wins": wins,
        "draws": n - wins - losses,  # both sides emptied in one frame, or the time limit
        "losses": losses,
        "games": n,
        "win_rate": wins / n,
        "win_rate_low": low,
        "win_rate_high": high,
        "mean_frames": float(results[:, R_FRAMES].mean()),
        "mean_blue_survivors": float(results[:, R_BLUE_ALIVE].mean()),
        "mean_red_survivors": float(results[:, R_RED_ALIVE].mean()),
        "games_per_second": n / max(seconds, 1e-9),
    }


def run_duel(cfg: DuelConfig) -> dict:
    """Play ``cfg.games`` games of ``cfg.blue`` against ``cfg.red``; the summary (SUMMARY_FIELDS)."""
    results, seconds = duel_results(cfg)
    return summarize(results, seconds)


def format_text(summary: dict, title: str = "") -> str:
    """A win-rate summary (SUMMARY_FIELDS, or some of them, and any others) as readable lines."""
    s = dict(summary)
    lines = [title] if title else []
    if {"wins", "draws", "losses", "games"} <= s.keys():
        lines.append(
            f"wins {s.pop('wins')}  draws {s.pop('draws')}  losses {s.pop('losses')}  of {s.pop('games')} games"
        )
    if {"win_rate", "win_rate_low", "win_rate_high"} <= s.keys():
        lines.append(
            f"win rate {s.pop('win_rate'):.4f}  (95% interval {s.pop('win_rate_low'):.4f} to {s.pop('win_rate_high'):.4f})"
        )
    if "mean_frames" in s:
        frames = s.pop("mean_frames")
        lines.append(
            f"mean game length {frames:.1f} frames ({frames / FRAMES_PER_SECOND:.2f} s at {FRAMES_PER_SECOND} fps)"
        )
    if {"mean_blue_survivors", "mean_red_survivors"} <= s.keys():
        lines.append(
            f"mean survivors  blue {s.pop('mean_blue_survivors'):.3f}  red {s.pop('mean_red_survivors'):.3f}"
        )
    if "games_per_second" in s:
        lines.append(f"{s.pop('games_per_second'):,.0f} games per second")
    lines += [f"{key}: {value}" for key, value in s.items()]
    return "\n".join(lines)


def print_duel(summary: dict, cfg: DuelConfig, file=None) -> None:
    """Print the summary: one JSON object for ``format=json``, readable lines otherwise."""
    file = file or sys.stdout
    if cfg.format == "json":
        print(json.dumps(summary), file=file)
        return
    workers = f"{cfg.workers} worker" + ("s" if cfg.workers > 1 else "")
    title = f"{cfg.scenario}: {cfg.blue} (blue) vs {cfg.red} (red), seed {cfg.seed}{', mirrored starts' if cfg.mirror else ''}, {workers}"
    print(format_text(summary, title), file=file)
