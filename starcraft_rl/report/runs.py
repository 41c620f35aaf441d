"""Reading run folders (found through starcraft_rl/run/layout.py) into arrays: games.csv (or a published
run's games.csv.gz, run/publish.py), summary.json and the run's time limit (its identity).

A games.csv row that cannot be read (a half-written last line, a field that is not a number, ``won``
other than 0 or 1, a game index seen before) is left out, and said so in a warning: never silently.
A kept row whose ``draw`` or ``frames`` cannot be read (a row cut short after ``won``) counts as
neither a draw nor a timeout; so does every row of a file without those columns.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd

from starcraft_rl.config import TrainConfig
from starcraft_rl.run import layout
from starcraft_rl.run.games import games_file, open_games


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
    draw: np.ndarray | None = None
    """``(n_games,)`` 0/1 in game order: the game was a draw (games.csv ``draw``); None: all 0"""
    frames: np.ndarray | None = None
    """``(n_games,)`` frames each game lasted (games.csv ``frames``; -1 where unknown); None: all -1"""
    time_limit: int = TrainConfig.time_limit
    """the run's time limit in frames (``run_time_limit``): a game of ``frames >= time_limit`` was
    stopped by it (sim/game.py ``game_over``)"""
    games_target: int | None = None
    """the games the run was started for (summary.json ``games_target``, else its identity's
    ``games``); None where neither says"""

    @property
    def n_games(self) -> int:
        return len(self.won)

    def first(self, n: int) -> RunRecord:
        """The same run cut to its first ``n`` games (all of them if it played fewer)."""
        return replace(
            self,
            won=self.won[:n],
            draw=None if self.draw is None else self.draw[:n],
            frames=None if self.frames is None else self.frames[:n],
        )

    @property
    def complete(self) -> bool:
        return bool(self.summary and self.summary.get("complete"))

    @property
    def draws(self) -> np.ndarray:
        """``(n_games,)`` 0/1: draws (time limit or both sides emptied in one frame)"""
        return np.zeros(self.n_games, np.int8) if self.draw is None else self.draw

    @property
    def timeouts(self) -> np.ndarray:
        """``(n_games,)`` bool: games stopped by the time limit (``frames >= time_limit``; games.csv has
        no column of its own for it: a draw may also be both sides emptied in one frame)"""
        if self.frames is None:
            return np.zeros(self.n_games, bool)
        return self.frames >= self.time_limit


def _identity(folder: Path) -> dict:
    """A run's identity (run/folder.py ``recorded_identity``: identity.json, else a published run's
    .hydra/config.yaml); {} where there is none or it is damaged."""
    # torch (run/checkpoint.py): only when a run's identity is asked for
    from starcraft_rl.run.folder import RunFolderError, recorded_identity

    try:
        ident, _ = recorded_identity(Path(folder))
    except RunFolderError:  # a damaged identity: the run's games are still worth reporting
        ident = None
    return ident or {}


def _positive(value) -> int | None:
    return int(value) if isinstance(value, int | float) and not isinstance(value, bool) and value > 0 else None


def run_time_limit(folder: Path) -> int:
    """A run's time limit in frames, from its identity (``_identity``; a setting the folder predates
    taking its default); TrainConfig's default where neither says (a folder of summary.json alone)."""
    return _positive(_identity(folder).get("time_limit")) or TrainConfig.time_limit


def run_games_target(folder: Path, summary: dict | None) -> int | None:
    """The games a run was started for: summary.json's ``games_target``, else its identity's ``games``."""
    return _positive((summary or {}).get("games_target")) or _positive(_identity(folder).get("games"))


def _data_lines(path: Path) -> int:
    """Non-empty lines after the header."""
    with open_games(path) as f:
        f.readline()
        return sum(1 for line in f if line.strip())


def load_run(folder: Path, experiment: str, seed: int) -> tuple[RunRecord, str | None]:
    """One run folder and a warning about damaged rows (None if there are none); raises OSError or
    ValueError if its games.csv (or games.csv.gz) is missing or has no ``game``/``won`` columns."""
    path = games_file(folder)
    # every column is read, so that a row with more fields than the header is skipped as damaged
    # (pandas decompresses a .gz itself)
    games = pd.read_csv(path, dtype={"game": str, "won": str}, on_bad_lines="skip", skip_blank_lines=True)
    lines = _data_lines(path)
    for column in ("draw", "frames"):
        if column not in games:
            games[column] = np.nan
    number = games[["game", "won", "draw", "frames"]].apply(pd.to_numeric, errors="coerce")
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
    summary = layout.read_summary(folder)
    record = RunRecord(
        experiment,
        seed,
        Path(folder),
        number["won"].to_numpy(dtype=np.int8),
        summary,
        (number["draw"] == 1).to_numpy(dtype=np.int8),
        number["frames"].fillna(-1).to_numpy(dtype=np.int64),
        run_time_limit(folder),
        run_games_target(folder, summary),
    )
    return record, warning


def load_runs(runs: Path) -> tuple[dict[str, dict[int, RunRecord]], list[str]]:
    """Every run folder under ``runs`` (layout.find_runs) with a readable games.csv (or games.csv.gz):
    ``{experiment: {seed: run}}``.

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
        if not games_file(run.folder).exists():  # started by a sweep, no game played yet
            warnings.append(f"{run.folder}: no games yet (no games.csv), left out")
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
