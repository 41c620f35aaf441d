"""A run's log: ``games.csv`` (one row per game) and ``summary.json``.

Rows are appended in blocks just before each checkpoint; on resume the file is cut back to the
checkpoint's game count, so after any interruption (kill -9 included) the file equals what an
uninterrupted run writes: no game lost, none counted twice.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import NamedTuple


class GameRow(NamedTuple):
    """One game of a run: a row of games.csv."""

    game: int
    won: int  # 1 if blue won
    draw: int  # 1 for a draw (both sides emptied in one frame, or the time limit)
    frames: int
    ally_survivors: int
    enemy_survivors: int
    reward: float  # every reward paid to blue in the game (scaled, as learned)
    temperature: float  # the Boltzmann temperature of the game
    decisions: int  # phase-two decisions


COLUMNS = GameRow._fields


def format_row(row: tuple) -> str:
    game, won, draw, frames, ally, enemy, reward, temp, dec = row
    return f"{game},{won},{draw},{frames},{ally},{enemy},{reward:.6f},{temp:.6f},{dec}\n"


def truncate_to(path: Path, games: int) -> None:
    """Keep the header and the first ``games`` rows (create the file with a header if missing)."""
    if not path.exists():
        path.write_text(",".join(COLUMNS) + "\n")
        return
    with open(path, "rb+") as f:
        header = f.readline()
        if not header:
            f.write((",".join(COLUMNS) + "\n").encode())
            return
        for _ in range(games):
            if not f.readline():
                raise RuntimeError(f"{path} holds fewer than {games} games; the run folder is damaged")
        f.truncate(f.tell())


def append_rows(path: Path, rows: list[tuple]) -> None:
    with open(path, "a") as f:
        f.write("".join(format_row(r) for r in rows))
        f.flush()
        os.fsync(f.fileno())


def write_json(path: Path, obj: dict) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(obj, indent=2) + "\n")
    os.replace(tmp, path)
