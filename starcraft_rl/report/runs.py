"""Reading run folders: ``<runs>/<experiment>/seed<k>/{games.csv, summary.json}`` into arrays."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

_SEED = re.compile(r"^seed(\d+)$")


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


def load_run(folder: Path, experiment: str, seed: int) -> RunRecord:
    """Read one run folder; raises OSError/ValueError if its games.csv is missing or unreadable."""
    games = pd.read_csv(Path(folder) / "games.csv", usecols=["game", "won"], on_bad_lines="skip")
    # a run still being written may end in a half line: drop what did not parse
    games = games.apply(pd.to_numeric, errors="coerce").dropna().sort_values("game")
    try:
        summary = json.loads((Path(folder) / "summary.json").read_text())
    except (OSError, ValueError):
        summary = None
    return RunRecord(experiment, seed, Path(folder), games["won"].to_numpy(dtype=np.int8), summary)


def load_runs(runs: Path) -> tuple[dict[str, dict[int, RunRecord]], list[str]]:
    """Every ``<runs>/<experiment>/seed<k>`` with a readable games.csv: ``{experiment: {seed: run}}``.

    Folders that are not runs (Hydra's ``.submitit``, ``multirun.yaml``, ...) are ignored; run
    folders that cannot be read are returned as warnings, one line each, not raised.
    """
    found: dict[str, dict[int, RunRecord]] = {}
    warnings: list[str] = []
    root = Path(runs)
    if not root.is_dir():
        return found, [f"no runs folder {root}"]
    for exp_dir in sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith(".")):
        for seed_dir in sorted(p for p in exp_dir.iterdir() if p.is_dir()):
            m = _SEED.match(seed_dir.name)
            if not m:
                continue
            try:
                run = load_run(seed_dir, exp_dir.name, int(m.group(1)))
            except (OSError, ValueError, KeyError) as exc:
                warnings.append(f"{seed_dir}: skipped ({type(exc).__name__}: {exc})")
                continue
            found.setdefault(exp_dir.name, {})[run.seed] = run
    return found, warnings
