"""Fake run folders for the report and sweep tests: games.csv and summary.json as `scrl train` writes them."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

GAMES_COLUMNS = (
    "game",
    "won",
    "draw",
    "frames",
    "ally_survivors",
    "enemy_survivors",
    "reward",
    "temperature",
)


def write_fake_run(
    folder: Path,
    won,
    scenario: str = "3v3",
    algo: str = "sarsa",
    seed: int = 0,
    games_target: int | None = None,
    complete: bool = True,
    init: str | None = None,
    opponent: str = "focus_fire",
    draw=None,
    frames=None,
    time_limit: int | None = None,
) -> Path:
    """A run folder whose games.csv has ``won`` (0/1 per game), ``draw`` (0/1, default none) and
    ``frames`` (default 900) and, if ``complete``, a summary.json; with ``time_limit`` an identity.json
    that records it (else the run has the default's)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    won = np.asarray(won, dtype=int)
    draw = np.zeros_like(won) if draw is None else np.asarray(draw, dtype=int)
    frames = np.full_like(won, 900) if frames is None else np.asarray(frames, dtype=int)
    assert not np.any(won & draw), "a game is won or drawn, not both"
    n_units = int(scenario.split("v")[0])
    with open(folder / "games.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(GAMES_COLUMNS)
        for g, x in enumerate(won):
            w.writerow(
                [
                    g,
                    int(x),
                    int(draw[g]),
                    int(frames[g]),
                    n_units if x else 0,
                    0 if x else 1,
                    1.0 if x else -1.0,
                    round(0.51 * 0.995 ** (g // 100), 6),
                ]
            )
    if time_limit is not None:
        identity = {"format": 1, "scenario": scenario, "algo": {"name": algo}, "seed": seed,
                    "opponent": opponent, "init": init, "time_limit": time_limit, "games": len(won)}
        (folder / "identity.json").write_text(json.dumps(identity))
    if complete:
        summary = {
            "games": len(won),
            "games_target": games_target or len(won),
            "complete": True,
            "win_ratio_last_1000": float(won[-1000:].mean()) if len(won) else 0.0,
            "wall_time_s": 1.0,
            "games_per_second": float(len(won)),
            "scenario": scenario,
            "algo": algo,
            "seed": seed,
            "opponent": opponent,
            "init": init,
            "machine": "fake",
        }
        (folder / "summary.json").write_text(json.dumps(summary))
    return folder


def bernoulli_games(n: int, p: float, seed: int) -> np.ndarray:
    """``(n,)`` 0/1 games won with probability p."""
    return (np.random.default_rng(seed).random(n) < p).astype(int)


PAPER_MEANS = {
    "3v3_sarsa": 0.70,
    "3v3_nfs": 0.75,
    "6v6_sarsa": 0.35,
    "6v6_nfs": 0.22,
    "6v6_incremental_sarsa": 0.49,
    "6v6_incremental_nfs": 0.42,
}


def write_fake_sweep(runs: Path, games: int = 3000, seeds: int = 3, skip: tuple[str, ...] = ()) -> None:
    """Fake runs of the six experiments whose win ratio climbs to about the paper's mean."""
    for k, (name, target) in enumerate(PAPER_MEANS.items()):
        if name in skip:
            continue
        scenario = name[:3]
        algo = name.rsplit("_", 1)[1]
        for seed in range(seeds):
            p = np.minimum(target, 0.1 + target * np.arange(games) / (0.5 * games))
            won = (np.random.default_rng(100 * k + seed).random(games) < p).astype(int)
            write_fake_run(Path(runs) / name / f"seed{seed}", won, scenario, algo, seed)
