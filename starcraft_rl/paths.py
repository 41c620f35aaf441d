"""Checks of the paths a command reads and writes, made at the entry points before any work starts.

A config's ``check()`` (config.py) checks values only; what needs the file system (a folder that must
exist, a folder or file that must be writable) is checked here, by each command's own entry
function (``check_paths`` in run/train.py, run/evaluate.py, report/, viz/inspect.py, viz/replay/),
which ``scrl`` calls before Hydra runs and the plain function calls again. A problem is a
``UsageError`` (one line naming the key, the value and what is allowed). ``written_together`` is how
the reports write a set of files: all of them or none.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from starcraft_rl.config import UsageError
from starcraft_rl.registry import RECORDING_SUFFIX, RENDER_FORMATS


def existing_folder(key: str, value: Any, what: str) -> Path:
    if value is None or not str(value).strip() or not Path(str(value)).is_dir():
        raise UsageError(f"{key}={value!r}: no such folder ({what})")
    return Path(str(value))


def existing_file(key: str, value: Any, what: str) -> Path:
    if value is None or not str(value).strip() or not Path(str(value)).is_file():
        raise UsageError(f"{key}={value!r}: {what} does not exist")
    return Path(str(value))


def writable_folder(key: str, value: Any) -> Path:
    """A folder that exists and can be written into, or can be made: the first part of the path
    that exists must be a folder we may create things in. Probed by making (and removing) an empty
    folder there, so a read-only file system, a path through a file or a folder of another user
    are caught before any work starts."""
    text = "" if value is None else str(value)
    if not text.strip():
        raise UsageError(f"{key}={value!r}: give a folder")
    path = Path(text)
    probe = path
    while not os.path.lexists(probe) and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir():
        raise UsageError(f"{key}={value!r}: '{probe}' is a file, not a folder")
    try:
        if not os.access(probe, os.W_OK | os.X_OK):
            raise PermissionError
        tempfile.TemporaryDirectory(dir=probe, prefix=".scrl-probe-").cleanup()
    except OSError:
        raise UsageError(f"{key}={value!r}: cannot write into '{probe}'") from None
    return path


def output_file(key: str, value: Any, suffixes: Iterable[str], what: str = "") -> Path:
    """A file to write: one of ``suffixes`` (lower case, with the dot), in a writable folder."""
    suffixes = tuple(suffixes)
    text = "" if value is None else str(value)
    path = Path(text)
    if not text.strip() or path.suffix.lower() not in suffixes:
        raise UsageError(f"{key}={value!r}: give {what or 'a file name ending in ' + ', '.join(suffixes)}")
    if path.is_dir():
        raise UsageError(f"{key}={value!r} is a folder; give a file name")
    writable_folder(key, path.parent)
    if path.exists() and not os.access(path, os.W_OK):
        raise UsageError(f"{key}={value!r}: the file exists and cannot be written")
    return path


def image_suffixes() -> tuple[str, ...]:
    """The suffixes matplotlib's ``savefig`` writes without extra programs (pgf needs LaTeX)."""
    from matplotlib.backend_bases import FigureCanvasBase  # matplotlib: only where a figure is written

    return tuple(f".{s}" for s in sorted(FigureCanvasBase.get_supported_filetypes()) if s != "pgf")


def replay_suffixes() -> tuple[str, ...]:
    """What ``scrl replay out=`` writes: a rendered replay, or the recording alone."""
    return (*RENDER_FORMATS, RECORDING_SUFFIX)


@contextmanager
def written_together(out: Path, prefix: str) -> Iterator[Path]:
    """A temporary folder inside ``out`` (made if missing) to write a set of files into; when the block
    ends without an error, each file written there replaces its namesake in ``out``, all of them at once
    for a Ctrl-C (which waits for the whole set), so a failure leaves the old files and no mix of old
    and new. The temporary folder is removed either way."""
    from starcraft_rl import interrupt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=prefix, dir=out))
    try:
        yield staging
        with interrupt.deferred():
            for path in sorted(staging.iterdir()):
                os.replace(path, out / path.name)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
