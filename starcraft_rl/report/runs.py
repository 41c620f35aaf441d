"""Reading run folders (found through starcraft_rl/run/layout.py) into arrays: games.csv and summary.json.

A games.csv row that cannot be read (a half-written last line, a field that is not a number, ``won``
other than 0 or 1, a game index seen before) is left out, and said so in a warning: never silently.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from starcraft_rl.run import layout


@dataclass(frozen=True)
class RunRecord:
    """One training run as the report needs it."""

    experiment: str
    seed: int
    folder: Path
    won: np.ndarray
    """``(n_games,)`` 0/1 in game order"""
    summary: dict | None
    """summary.json, None while the run has not finished"""

    @property
    def n_games(self) -> int:
        return len(self.won)

    @property
    def complete(self) -> bool:
        return bool(self.summary and self.summary.get("complete"))


def _data_lines(path: Path) -> int:
    """Non-empty lines after the header."""
    with open(path, "rb") as f:
        f.readline()
        return sum(1 for line in f if line.strip())


def load_run(folder: Path, experiment: str, seed: int) -> tuple[RunRecord, str | None]:
    """One run folder and a warning about damaged rows (None if there are none); raises OSError or
    ValueError if its games.csv is missing or has no ``game``/``won`` columns."""
    path = Path(folder) / "games.csv"
    # every column is read, so that a row with more fields than the header is skipped as damaged
    games = pd.read_csv(path, dtype={"game": str, "won": str}, on_bad_lines="skip", skip_blank_lines=True)
    lines = _data_lines(path)
    number = games[["game", "won"]].apply(pd.to_numeric, errors="coerce")
    good = (
        number["game"].notna()
        & number["won"].isin([0, 1])
        & (number["game"] % 1 == 0)
        & (number["game"] >= 0)
    )
    number = number[good]
    unique = ~number["game"].duplicated(keep="first")
    number = number[unique].sort_values("game")
    damaged = lines - len(number)
    warning = None
    if damaged:
        warning = (
            f"{path}: {damaged} damaged row{'s' * (damaged != 1)} left out of {lines} (unreadable, out of "
            "range, or a game seen twice)"
        )
    record = RunRecord(
        experiment, seed, Path(folder), number["won"].to_numpy(dtype=np.int8), layout.read_summary(folder)
    )
    return record, warning


def load_runs(runs: Path) -> tuple[dict[str, dict[int, RunRecord]], list[str]]:
    """Every run folder under ``runs`` (layout.find_runs) with a readable games.csv: ``{experiment: {seed: run}}``.

    Folders that are not runs (Hydra's ``.submitit``, ``multirun.yaml``, ...) are ignored; run folders
    that cannot be read, and damaged rows, are returned as warnings, one line each, not raised.
    """
    found: dict[str, dict[int, RunRecord]] = {}
    warnings: list[str] = []
    root = Path(runs)
    if not root.is_dir():
        return found, [f"no runs folder {root}"]
    for run in layout.find_runs(root):
        if run.seed in found.get(run.experiment, {}):
            first = found[run.experiment][run.seed].folder
            warnings.append(f"{run.folder}: skipped, {run.experiment} seed {run.seed} is already {first}")
            continue
        try:
            record, warning = load_run(run.folder, run.experiment, run.seed)
        except (OSError, ValueError, KeyError) as exc:
            warnings.append(
                f"{run.folder}: skipped ({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''})"
            )
            continue
        if warning:
            warnings.append(warning)
        found.setdefault(run.experiment, {})[run.seed] = record
    return found, warnings
