"""A run's games file: ``games.csv`` while a run writes it, ``games.csv.gz`` once it is published.

Every reader takes either file (``games_file``, ``open_games``, ``read_games_bytes``): the report,
the sweep's plan and display (run/layout.py), ``check_run`` (run/folder.py: a published folder with
only games.csv.gz is finished), and ``train``, which decompresses it back to games.csv, byte for
byte, before it resumes or extends the run (``decompress``). The gzip is written deterministically
(``GZIP_LEVEL``, mtime 0, no file name in its header), so the same games give the same bytes and an
unchanged run is no change to git. Publishing (run/publish.py) calls ``compress``.
"""

from __future__ import annotations

import gzip
import os
import shutil
from pathlib import Path

GAMES_FILE = "games.csv"
GAMES_GZ = "games.csv.gz"
GZIP_LEVEL = 9
"""zlib's best: a published file is written once and read often; level 9 costs about 0.1 s a run"""
CHUNK = 1 << 20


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
        shutil.copyfileobj(source, z, CHUNK)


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
        _replace_atomically(plain, lambda out: shutil.copyfileobj(source, out, CHUNK))
    packed.unlink()
    return plain
