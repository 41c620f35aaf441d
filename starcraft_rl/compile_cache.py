"""Where numba keeps this package's compiled code: a folder keyed by the source of the whole package.

numba's own cache (``cache=True``) checks only the source of a function's own file, so a compiled
caller in another module (game.py calling scripts.py) keeps running the old inlined or linked code
after an edit (numba issue 1833). Here every ``.py`` file of the package is hashed (about 2 ms) and
numba's cache directory is pointed at a folder named after the hash: any edit anywhere in the
package starts a fresh folder, and an unedited package finds its compiled code again.

The folder: ``<base>/starcraft_rl-<hash>``, where ``<base>`` is the user's own ``NUMBA_CACHE_DIR``
if set, else ``$XDG_CACHE_HOME/starcraft_rl/numba`` (``~/.cache/starcraft_rl/numba`` without
``XDG_CACHE_HOME``), else, if that cannot be written, the same under the system's temporary folder.
Folders of other versions unused for ``MAX_AGE_DAYS`` are removed, and beyond the ``KEEP`` most
recently used ones too (a process still running such a version only compiles again).

``configure`` runs in ``starcraft_rl/__init__.py``, before any module defines a compiled function
(numba reads its cache directory when a function is decorated). It sets the ``NUMBA_CACHE_DIR``
environment variable (numba re-reads its configuration from the environment when that changes,
and worker processes inherit it) and, when numba is already imported, ``numba.config.CACHE_DIR``.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import shutil
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parent
FOLDER_PREFIX = "starcraft_rl-"
_FOLDER = re.compile(r"starcraft_rl-[0-9a-f]{16}")
KEEP = 8  # folders of other source versions kept, the most recently used first
MAX_AGE_DAYS = 14.0  # folders unused for longer are removed
MIN_IDLE_S = 3600.0  # a folder used within the last hour is never removed for the count alone


def source_key(root: Path = PACKAGE_ROOT) -> str:
    """16 hex digits of the SHA-256 of every ``.py`` file under ``root`` (relative path and bytes)."""
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix().encode()
        data = path.read_bytes()
        h.update(b"%d:%s%d:" % (len(rel), rel, len(data)))  # lengths: no two file sets hash alike
        h.update(data)
    return h.hexdigest()[:16]


def cache_base(environ=os.environ) -> Path:
    """The folder that holds one subfolder per source version (see the module docstring)."""
    user = environ.get("NUMBA_CACHE_DIR", "")
    if user:
        path = Path(user)
        # set by configure in a parent process (workers, subprocesses): its base, not a new level
        return path.parent if _FOLDER.fullmatch(path.name) else path
    xdg = environ.get("XDG_CACHE_HOME", "")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "starcraft_rl" / "numba"


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
        os.utime(folder)  # marks this version as used now (for pruning)
        return True
    except OSError:
        return False


def prune(base: Path, current: str, keep: int = KEEP, max_age_days: float = MAX_AGE_DAYS,
          min_idle_s: float = MIN_IDLE_S) -> list[Path]:
    """Remove the folders of other source versions in ``base`` unused for ``max_age_days``, or
    beyond the ``keep`` most recently used and unused for ``min_idle_s``; returns those removed.
    Only ``starcraft_rl-<hash>`` folders are touched. The idle time protects a folder that another
    process may be using right now (a sweep started from an older checkout, a second worktree):
    deleting it under that process would make its cache writes fail."""
    others = []
    try:
        for p in base.iterdir():
            if p.name != current and _FOLDER.fullmatch(p.name) and p.is_dir():
                others.append((p.stat().st_mtime, p))
    except OSError:
        return []
    others.sort(reverse=True)
    cutoff = time.time() - max_age_days * 86400.0
    idle = time.time() - min_idle_s
    removed = [p for k, (mtime, p) in enumerate(others) if mtime < cutoff or (k >= keep and mtime < idle)]
    for p in removed:
        shutil.rmtree(p, ignore_errors=True)
    return removed


def cache_folder(root: Path = PACKAGE_ROOT, environ=os.environ) -> Path:
    """The folder for the source under ``root`` (created, marked as used; others pruned)."""
    name = FOLDER_PREFIX + source_key(root)
    base = cache_base(environ)
    folder = base / name
    if not _writable(folder):
        base = Path(tempfile.gettempdir()) / f"starcraft_rl-numba-{os.getuid() if hasattr(os, 'getuid') else 0}"
        folder = base / name
        _writable(folder)  # if even this fails, numba falls back to its own folders (__pycache__)
    prune(base, name)
    return folder


def configure() -> Path:
    """Point numba's cache at the folder of this package's source (``cache_folder``); returns it."""
    folder = str(cache_folder())
    os.environ["NUMBA_CACHE_DIR"] = folder
    numba = sys.modules.get("numba")
    if numba is not None:
        numba.config.CACHE_DIR = folder
    return Path(folder)


NOTICE_AFTER_S = 10.0
"""seconds a first call may take before the command says that it is compiling: loading compiled code from
the cache takes a few seconds at most, compiling it half a minute or more"""
notices = True
"""whether ``compiling`` speaks (starcraft_rl.warm, which says what it compiles itself, turns it off)"""


@contextlib.contextmanager
def compiling(what: str, after_s: float = NOTICE_AFTER_S, file=None) -> Iterator[None]:
    """Around a command's first call of compiled code: if it has not returned after ``after_s``
    seconds, one line on stderr says that ``what`` is being compiled (numba compiles on first use;
    the result is cached, so this happens once after an install or an edit of the package), and a
    second line when it is done. A call that is quick (its code already cached) prints nothing."""
    if not notices:
        yield
        return
    out = file or sys.stderr
    started = time.perf_counter()
    said = threading.Event()

    def say() -> None:
        said.set()
        print(f"compiling {what} (numba, first use after an install or an edit of the package; cached "
              f"in {os.environ.get('NUMBA_CACHE_DIR', 'numba cache')}); this takes a minute or more...",
              file=out, flush=True)

    timer = threading.Timer(after_s, say)
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
        if said.is_set():
            print(f"compiled {what} in {time.perf_counter() - started:.0f} s", file=out, flush=True)
