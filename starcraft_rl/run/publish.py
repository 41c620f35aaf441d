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
import os
import shutil
from pathlib import Path

from starcraft_rl.config import PublishConfig, UsageError
from starcraft_rl.run import layout

GAMES_FILE = "games.csv"
GAMES_GZ = "games.csv.gz"
GZIP_LEVEL = 9
"""zlib's best: a published file is written once and read often; level 9 costs about 0.1 s a run"""
_CHUNK = 1 << 20


def games_file(folder: str | Path) -> Path:
    """The file holding a run's games: ``games.csv`` if it is there (a run writing, or resumed), else
    ``games.csv.gz`` if that is (a published run), else the ``games.csv`` path (missing)."""
    folder = Path(folder)
    plain = folder / GAMES_FILE
    if plain.exists():
        return plain
    packed = folder / GAMES_GZ
    return packed if packed.exists() else plain


def open_games(path: str | Path):
    """``path`` (games.csv or games.csv.gz) opened for reading bytes, decompressed."""
    path = Path(path)
    return gzip.open(path, "rb") if path.name.endswith(".gz") else open(path, "rb")


def read_games_bytes(path: str | Path) -> bytes:
    """The bytes of games.csv, from ``path`` (games.csv or games.csv.gz)."""
    with open_games(path) as f:
        return f.read()


def _replace_atomically(target: Path, write) -> None:
    tmp = target.with_name(target.name + ".tmp")
    try:
        with open(tmp, "wb") as out:
            write(out)
            out.flush()
            os.fsync(out.fileno())
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


def gzip_bytes(source, out) -> None:
    """Deterministic gzip of the stream ``source`` into the stream ``out``: mtime 0, no file name,
    GZIP_LEVEL (the same bytes in, the same bytes out, on any machine with the same zlib)."""
    with gzip.GzipFile(filename="", mode="wb", compresslevel=GZIP_LEVEL, fileobj=out, mtime=0) as z:
        shutil.copyfileobj(source, z, _CHUNK)


def compress(folder: str | Path) -> Path:
    """games.csv -> games.csv.gz in ``folder`` (written atomically and checked to decompress to the
    same bytes before games.csv is removed); returns the .gz path."""
    folder = Path(folder)
    plain, packed = folder / GAMES_FILE, folder / GAMES_GZ
    with open(plain, "rb") as source:
        _replace_atomically(packed, lambda out: gzip_bytes(source, out))
    if read_games_bytes(packed) != plain.read_bytes():  # never lose games to a bad write
        packed.unlink()
        raise OSError(f"'{packed}' did not decompress to '{plain}'; games.csv kept")
    plain.unlink()
    return packed


def decompress(folder: str | Path) -> Path:
    """games.csv.gz -> games.csv in ``folder``, byte for byte (atomically; the .gz removed after), so
    that a published run can be resumed or extended; a folder that already has games.csv, or has
    neither, is left as it is. Returns the games.csv path."""
    folder = Path(folder)
    plain, packed = folder / GAMES_FILE, folder / GAMES_GZ
    if plain.exists() or not packed.exists():
        return plain
    with gzip.open(packed, "rb") as source:
        _replace_atomically(plain, lambda out: shutil.copyfileobj(source, out, _CHUNK))
    packed.unlink()
    return plain


class PublishError(ValueError):
    """A run that cannot be published (one line; nothing was changed)."""


def _rows(path: Path) -> tuple[int, bool]:
    """(whole rows after the header, whether the file ends in a part of a row)."""
    newlines, last = 0, b"\n"
    with open_games(path) as f:
        for chunk in iter(lambda: f.read(_CHUNK), b""):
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
    """Remove ``weights.npz`` from every finished run folder under ``runs`` whose seed is not in
    ``keep_seeds``; returns the files removed. The published sweeps keep the networks of seed 0 only:
    a republish then adds about 7 MB of networks, not 35, and any other seed's networks come back bit
    for bit by retraining it with its recorded command."""
    removed = []
    for run in layout.find_runs(Path(runs)):
        weights = run.folder / "weights.npz"
        if run.seed not in keep_seeds and weights.exists():
            weights.unlink()
            removed.append(weights)
    return removed


def publish_runs(cfg: PublishConfig) -> int:
    """``scrl publish``: compress every finished run under ``cfg.runs``, then drop the networks of the
    seeds not kept; returns 0. Bad input (no runs there, a run not finished) raises UsageError with
    nothing changed."""
    cfg.check()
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
        print(f"removed weights.npz from {len(removed)} runs (kept: seeds {','.join(map(str, sorted(keep)))})")
    return 0
