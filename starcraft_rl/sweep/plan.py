"""The plan: every (experiment, seed) as one ``scrl train`` command and its run folder, in launch order,
and what each folder already holds.

A run's command is ``scrl train experiment=<name> seed=<k> [games=..] [opponent=..] runs=<out>/runs``,
the by-hand command of its experiment file with the sweep's knobs; Hydra puts it in
``<out>/runs/<name>/seed<k>`` (starcraft_rl/run/layout.py), which is where the plan looks.
"""

from __future__ import annotations

import dataclasses
import fcntl
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from starcraft_rl.config import UsageError
from starcraft_rl.run import layout
from starcraft_rl.sweep.experiments import Experiment


@dataclass(frozen=True)
class Run:
    """One (experiment, seed): its folder and the command that trains it (and resumes it)."""

    experiment: str
    seed: int
    folder: Path
    games: int
    opponent: str
    scenario: str
    algo: str
    command: tuple[str, ...]
    after: str | None = None
    """name of the run whose final networks this one starts from; it must finish first"""
    config: Any = field(default=None, compare=False, repr=False)
    """its experiment's composed TrainConfig (Experiment.config), or None"""

    @property
    def name(self) -> str:
        return f"{self.experiment}/seed{self.seed}"


def default_trainer() -> tuple[str, ...]:
    """``scrl`` next to this Python (the venv's entry point), else ``python -m starcraft_rl.cli``."""
    script = Path(sys.executable).parent / "scrl"
    return (str(script),) if script.exists() else (sys.executable, "-m", "starcraft_rl.cli")


def knob_overrides(games: int | None = None, opponent: str | None = None) -> list[str]:
    """The sweep's knobs as ``scrl train`` overrides (only those given: the files' values otherwise)."""
    return [
        *([f"games={games}"] if games is not None else []),
        *([f"opponent={opponent}"] if opponent else []),
    ]


def plan(
    experiments: dict[str, Experiment],
    seeds: int,
    out: Path,
    games: int | None = None,
    opponent: str | None = None,
    trainer: Sequence[str] = ("scrl",),
) -> list[Run]:
    """Every run in launch order: the experiments that start from scratch seed by seed, then those that
    start from another's runs. ``experiments`` carry the knobs already (load_experiments(overrides=...));
    ``games``/``opponent`` go into the commands when given. Run folders: ``<out>/runs/<experiment>/seed<k>``."""
    root = Path(out) / "runs"
    runs = []
    for exp in sorted(
        experiments.values(), key=lambda e: e.init_from is not None
    ):  # stable: files' order kept
        for seed in range(seeds):
            command = (
                *trainer,
                "train",
                f"experiment={exp.name}",
                f"seed={seed}",
                *knob_overrides(games, opponent),
                f"runs={root}",
            )
            after = f"{exp.init_from}/seed{seed}" if exp.init_from else None
            folder = layout.run_folder(root, exp.name, seed)
            runs.append(
                Run(exp.name, seed, folder, exp.games, exp.opponent, exp.scenario, exp.algo, command, after,
                    exp.config)
            )
    return runs


# ---------------------------------------------------------------- what the folders hold


@dataclass(frozen=True)
class FolderState:
    kind: str
    """``new`` (nothing there), ``finished`` (at this games count), ``partial`` (resumes), or ``other``
    (a run of another games count, opponent or learner: never trained into, see ``describe``)"""
    games: int = 0
    """games in its games.csv"""
    holds: str = ""
    """``other``: what the folder holds, e.g. ``a run of 50000 games against focus_fire``"""


def _other_rules(run: Run) -> str:
    """The identity keys (run/folder.py) other than games and init in which the folder's run differs
    from what ``run`` trains, e.g. a run made before identity format 2 (other rules, FORMAT_1_RULES),
    as ``key=now (the folder's: then)``; "" if none, or if either side is unknown."""
    from starcraft_rl.run import folder as run_folder

    if run.config is None:
        return ""
    try:
        recorded, _ = run_folder.recorded_identity(run.folder)
    except run_folder.RunFolderError:
        return ""  # damaged: the checks below and scrl train's own say so
    if recorded is None:
        return ""
    now = run_folder.identity(dataclasses.replace(run.config, seed=run.seed, init=None), run.folder)
    diff = [d for d in run_folder.differences(recorded, now) if not d.startswith(("init=", "games="))]
    return ", ".join(diff[:3]) + (f" and {len(diff) - 3} more" if len(diff) > 3 else "")


def folder_state(run: Run) -> FolderState:
    """What ``run.folder`` holds, compared with what the run will train."""
    written = layout.games_written(run.folder)
    rules = _other_rules(run)
    if rules:
        return FolderState("other", written, f"a run made under other settings ({rules})")
    recorded = layout.recorded_settings(run.folder)
    if recorded is not None:
        wanted = {"games": run.games, "scenario": run.scenario, "algo": run.algo, "opponent": run.opponent}
        differ = {k for k, v in wanted.items() if recorded.get(k) is not None and recorded[k] != v}
        if differ:
            what = (
                f"a {recorded.get('scenario')} {recorded.get('algo')} run of {recorded.get('games')} games "
                f"against {recorded.get('opponent')}"
            )
            return FolderState("other", written, what)
    if layout.is_finished(run.folder, run.games):
        return FolderState("finished", written)
    if written > run.games:
        return FolderState("other", written, f"a run of {written} games or more")
    if written or recorded is not None or (run.folder / "checkpoints").is_dir():
        return FolderState("partial", written)
    return FolderState("new", written)


def refuse_others(others: Sequence[Run], states: dict, where: str, what: str, key: str) -> None:
    """UsageError (one line) naming the first of ``others``, folders holding other runs than those
    planned, unless there are none (the sweep's and the ablations' check before any work)."""
    if not others:
        return
    first = others[0]
    more = f" (and {len(others) - 1} more run folders)" if len(others) > 1 else ""
    raise UsageError(
        f"{where}: {first.folder} holds {states[first.name].holds}{more}, but {what} "
        f"{first.games} games against {first.opponent}: choose another {key}=, or add replace=true to delete "
        "those runs and train them again"
    )


class FolderLock:
    """An exclusive lock on the sweep's output folder (flock, released when the process ends however it
    ends): a second sweep into the same folder would train the same runs twice."""

    def __init__(self, folder: Path, key: str = "out"):
        folder.mkdir(parents=True, exist_ok=True)
        self.fd = os.open(folder, os.O_RDONLY)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(self.fd)
            raise UsageError(
                f"{key}={folder}: another sweep is running into this folder; wait for it or stop it"
            ) from None

    def release(self) -> None:
        os.close(self.fd)
