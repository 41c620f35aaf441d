"""Where runs live: ``<runs>/<experiment>/seed<k>``, the one definition that train, the sweep and the report use.

``scrl train`` writes a run to ``<runs>/<experiment>/seed<seed>`` (``runs=`` sets the root, ``runs`` by
default; conf/train.yaml asks ``experiment_of`` for the middle part through the ``scrl.experiment``
resolver). The experiment is the ``experiment=`` file's name when one is chosen, otherwise it follows
from the run's settings: ``<scenario>_<algo>``, or ``<scenario>_incremental_<algo>`` for a run that starts
from another run's networks (``init=``), which gives the published names (``3v3_nfs``,
``6v6_incremental_sarsa``, ...). The sweep plans the same folders, and the report finds runs under any
folder of them (``find_runs``), the published ``results/runs`` and ``results/builtin/runs`` included.
"""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass
from pathlib import Path

from starcraft_rl.run.games import games_file, open_games

RUNS = "runs"
"""the default runs root of ``scrl train`` (its ``runs=``)"""
RESOLVER = "scrl.experiment"
"""the OmegaConf resolver conf/train.yaml names a run folder with"""
_SEED_DIR = re.compile(r"^seed(\d+)$")
_SCENARIO = re.compile(r"^\d+v\d+$")
_LEGACY_ALGOS = ("sarsa", "nfs")
"""learners of the layout before this one, ``<runs>/<scenario>/<algo>/seed<k>``"""


def experiment_name(scenario: str, algo: str, init: str | None = None) -> str:
    """``<scenario>_<algo>``, or ``<scenario>_incremental_<algo>`` when the run starts from ``init``."""
    return f"{scenario}_{'incremental_' if init else ''}{algo}"


def experiment_of(choice: str | None, scenario: str, algo: str, init: str | None) -> str:
    """A run's experiment: the ``experiment=`` file chosen, else ``experiment_name`` of its settings."""
    return str(choice) if choice else experiment_name(str(scenario), str(algo), init)


def run_folder(root: str | Path, experiment: str, seed: int | str) -> Path:
    """``<root>/<experiment>/seed<seed>`` (``seed`` may be the string ``${seed}`` of a Hydra multirun)."""
    return Path(root) / experiment / f"seed{seed}"


ABSPATH_RESOLVER = "scrl.abspath"
"""``${scrl.abspath:path}``: conf/train.yaml's multirun folders, absolute (os.path.abspath)"""


def register_resolvers() -> None:
    """Register ``${scrl.experiment:choice,scenario,algo,init}`` and ``${scrl.abspath:path}`` with
    OmegaConf (once per process)."""
    from omegaconf import OmegaConf

    if not OmegaConf.has_resolver(RESOLVER):
        OmegaConf.register_new_resolver(RESOLVER, experiment_of)
    if not OmegaConf.has_resolver(ABSPATH_RESOLVER):
        OmegaConf.register_new_resolver(ABSPATH_RESOLVER, lambda path: os.path.abspath(str(path)))


# ---------------------------------------------------------------- what a run folder holds


def read_summary(folder: Path) -> dict | None:
    """``summary.json`` of a run (written when it finished), None if absent or unreadable."""
    try:
        summary = json.loads((Path(folder) / "summary.json").read_text())
    except (OSError, ValueError):
        return None
    return summary if isinstance(summary, dict) else None


def is_finished(folder: Path, games: int) -> bool:
    """Finished at ``games``: its ``summary.json`` says complete at exactly that many games."""
    summary = read_summary(folder) or {}
    return bool(summary.get("complete")) and summary.get("games") == games == summary.get("games_target")


def recorded_settings(folder: Path) -> dict | None:
    """What a run folder was started with: ``{"games", "scenario", "algo", "opponent"}`` from its
    summary.json, or from ``.hydra/config.yaml`` for a run that has not finished; None for a folder
    that holds neither (nothing started there yet)."""
    summary = read_summary(folder)
    if summary is not None and "games_target" in summary:
        return {
            "games": summary.get("games_target"),
            "scenario": summary.get("scenario"),
            "algo": summary.get("algo"),
            "opponent": summary.get("opponent"),
        }
    try:
        from omegaconf import OmegaConf

        cfg = OmegaConf.load(Path(folder) / ".hydra" / "config.yaml")
        algo = cfg.get("algo")
        return {
            "games": cfg.get("games"),
            "scenario": cfg.get("scenario"),
            "algo": algo.get("name") if algo is not None else None,
            "opponent": cfg.get("opponent"),
        }
    except Exception:  # noqa: BLE001 -- no config, a damaged one, or not ours: nothing known
        return None


def games_written(folder: Path) -> int:
    """Rows of ``games.csv`` so far (header excluded): a live run's progress; a published run's
    ``games.csv.gz`` (run/publish.py) is counted decompressed."""
    try:
        with open_games(games_file(folder)) as f:
            return max(sum(chunk.count(b"\n") for chunk in iter(lambda: f.read(1 << 20), b"")) - 1, 0)
    except (OSError, EOFError):
        return 0


# ---------------------------------------------------------------- finding runs


@dataclass(frozen=True)
class FoundRun:
    experiment: str
    seed: int
    folder: Path


def _experiment_of_folder(folder: Path) -> str:
    """The experiment of run folder ``<...>/<experiment>/seed<k>``; a folder of the layout before
    this one, ``<scenario>/<algo>/seed<k>``, is named like ``scrl train`` names it now."""
    parent = folder.parent
    if parent.name in _LEGACY_ALGOS and _SCENARIO.match(parent.parent.name):
        init = (read_summary(folder) or {}).get("init")
        return experiment_name(parent.parent.name, parent.name, init)
    return parent.name


def _subfolders(folder: Path) -> list[Path]:
    try:
        return sorted(p for p in folder.iterdir() if p.is_dir() and not p.name.startswith("."))
    except OSError:
        return []


def find_runs(root: str | Path) -> list[FoundRun]:
    """Every run folder (``seed<k>``) that ``root`` is, or holds one, two or (for the layout before this
    one, ``<scenario>/<algo>/seed<k>``) three levels down, sorted by experiment and seed.

    ``root`` may be a runs root (``runs``, ``results/runs``), one experiment's folder, or one run.
    """
    root = Path(root)
    candidates: list[Path] = []
    if _SEED_DIR.match(root.resolve().name):
        candidates.append(root)
    else:
        for child in _subfolders(root):
            if _SEED_DIR.match(child.name):
                candidates.append(child)
                continue
            for grandchild in _subfolders(child):
                if _SEED_DIR.match(grandchild.name):
                    candidates.append(grandchild)
                elif grandchild.name in _LEGACY_ALGOS and _SCENARIO.match(child.name):
                    candidates += [p for p in _subfolders(grandchild) if _SEED_DIR.match(p.name)]
    found = []
    for folder in candidates:
        seed = int(_SEED_DIR.match(folder.resolve().name).group(1))
        found.append(FoundRun(_experiment_of_folder(folder.resolve()), seed, folder))
    found.sort(key=lambda r: (r.experiment, r.seed, str(r.folder)))
    return found


# ---------------------------------------------------------------- output folders


def check_output_folder(key: str, path: str | Path) -> Path:
    """``path`` as a folder that can be written (it may not exist yet); ValueError in one line naming
    ``key`` otherwise: an empty path, a file, a path through a file, a folder that cannot be written."""
    text = str(path)
    if not text.strip():
        raise ValueError(f"{key}={text!r}: give a folder")
    folder = Path(text)
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"{key}={text!r} is a file, not a folder")
    existing = folder
    while not existing.exists():  # the nearest folder that is there must let us make the rest
        if existing.parent == existing:
            break
        existing = existing.parent
    if existing.exists() and not existing.is_dir():
        raise ValueError(f"{key}={text!r}: {str(existing)!r} is a file, so no folder can be made under it")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ValueError(f"{key}={text!r}: {str(existing)!r} cannot be written (permission denied)")
    return folder
