"""Published run folders keep their games compressed: ``scrl publish runs=RUNS`` (make publish).

A run writes ``games.csv`` (run/folder.py). A finished run (its ``summary.json`` says complete, and
its games.csv holds exactly the summary's games) is published with ``games.csv.gz`` in its place:
about a quarter of the size (a 50,000-game run: 2.0 MB -> 0.5 MB; the 60 runs of both published
sweeps: 120 MB -> about 30 MB). The gzip is written deterministically
(``GZIP_LEVEL``, mtime 0, no file name in its header), so the same games give the same bytes and an
unchanged run is no change to git.

Every reader takes either file (``games_file``, ``read_games_bytes``): the report, the sweep's plan
and display (run/layout.py), ``check_run`` (a published folder with only games.csv.gz is finished,
so a sweep over ``results/`` skips it), and ``train``, which decompresses it back to games.csv,
byte for byte, before it resumes or extends the run (``decompress``). pandas reads .csv.gz itself.

``scrl publish runs=RUNS`` compresses every run folder under RUNS (any folder that run/layout.py's
``find_runs`` accepts); a run that has not finished, or is being written, is refused in one line
(exit 2) and nothing is changed. Runs already compressed are left as they are. ``weights_seeds=[0]``
then removes weights.npz from the runs of every other seed.
"""

from __future__ import annotations

import gzip
from pathlib import Path

from starcraft_rl.config import PublishConfig, UsageError
from starcraft_rl.paths import existing_folder
from starcraft_rl.run import layout
from starcraft_rl.run.games import (
    CHUNK,
    GAMES_FILE,
    GAMES_GZ,
    compress,
    decompress,
    games_file,
    open_games,
    read_games_bytes,
)

__all__ = ["GAMES_FILE", "GAMES_GZ", "PublishError", "compress", "decompress", "drop_weights", "games_file",
           "open_games", "plan", "publish", "read_games_bytes"]


class PublishError(ValueError):
    """A run that cannot be published (one line; nothing was changed)."""


def _rows(path: Path) -> tuple[int, bool]:
    """(whole rows after the header, whether the file ends in a part of a row)."""
    newlines, last = 0, b"\n"
    with open_games(path) as f:
        for chunk in iter(lambda: f.read(CHUNK), b""):
            newlines += chunk.count(b"\n")
            last = chunk[-1:]
    return max(newlines - 1, 0), last != b"\n"


def plan(runs: str | Path) -> tuple[list[Path], list[Path]]:
    """(run folders to compress, run folders already compressed) under ``runs``; PublishError naming
    the first run that has not finished (no complete summary.json, or games.csv not at its games) or
    is being written, and how many such runs there are."""
    from starcraft_rl.run.folder import RunFolderError, check_not_in_use

    todo, done, refused = [], [], []
    for run in layout.find_runs(runs):
        folder = run.folder
        summary = layout.read_summary(folder) or {}
        path = games_file(folder)
        reason = ""
        if not path.exists():
            reason = "no games.csv"
        elif not summary.get("complete"):
            reason = "not finished (no complete summary.json)"
        else:
            try:
                check_not_in_use(folder)
                rows, torn = _rows(path)
            except RunFolderError as e:
                reason = str(e)
            except (OSError, EOFError, gzip.BadGzipFile) as e:
                reason = f"{path.name} cannot be read ({type(e).__name__})"
            else:
                if torn or rows != summary.get("games"):
                    reason = f"{path.name} holds {rows} games{' and a torn row' if torn else ''}, " \
                             f"summary.json {summary.get('games')}"
        if reason:
            refused.append((folder, reason))
        elif path.name == GAMES_FILE:
            todo.append(folder)
        else:
            done.append(folder)
    if refused:
        folder, reason = refused[0]
        more = f" (and {len(refused) - 1} more)" if len(refused) > 1 else ""
        raise PublishError(f"run folder '{folder}': {reason}; only finished runs are published{more}; nothing changed")
    return todo, done


def publish(runs: str | Path) -> tuple[list[Path], list[Path]]:
    """Compress games.csv in every run folder under ``runs`` (all checked first, see ``plan``);
    returns (folders compressed now, folders already compressed)."""
    todo, done = plan(runs)
    for folder in todo:
        compress(folder)
    return todo, done


def drop_weights(runs: str | Path, keep_seeds: set[int]) -> list[Path]:
    """Remove the final networks (``weights.npz``, a PPO run's ``policy.pt``) from every finished run
    folder under ``runs`` whose seed is not in ``keep_seeds``; returns the files removed. The published sweeps keep the networks of seed 0 only:
    a republish then adds about 7 MB of networks, not 35, and any other seed's networks come back bit
    for bit by retraining it with its recorded command."""
    removed = []
    for run in layout.find_runs(Path(runs)):
        for weights in (run.folder / "weights.npz", run.folder / "policy.pt"):
            if run.seed not in keep_seeds and weights.exists():
                weights.unlink()
                removed.append(weights)
    return removed


def check_paths(cfg: PublishConfig) -> None:
    """``runs=`` is a folder (before anything is changed)."""
    existing_folder("runs", cfg.runs, "the folder holding run folders")


def publish_runs(cfg: PublishConfig) -> int:
    """``scrl publish``: compress every finished run under ``cfg.runs``, then drop the networks of the
    seeds not kept; returns 0. Bad input (no runs there, a run not finished) raises UsageError with
    nothing changed."""
    cfg.check()
    check_paths(cfg)
    runs = Path(cfg.runs)
    if not layout.find_runs(runs):
        raise UsageError(f"runs={cfg.runs!r} holds no run folders (<experiment>/seed<k>)")
    try:
        todo, done = publish(runs)
    except PublishError as e:
        raise UsageError(str(e)) from None
    print(f"compressed {len(todo)} runs' games.csv into {GAMES_GZ}; {len(done)} were already compressed")
    if cfg.weights_seeds is not None:
        keep = set(cfg.weights_seeds)
        removed = drop_weights(runs, keep)
        kept = f"seeds {','.join(map(str, sorted(keep)))}" if keep else "none"
        names = sorted({path.name for path in removed}) or ["weights.npz"]
        print(f"removed {' and '.join(names)} from {len(removed)} runs (networks kept: {kept})")
    return 0
