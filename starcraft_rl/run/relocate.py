"""Make published results relocatable: ``python -m starcraft_rl.run.relocate RESULTS --strip PREFIX ...``.

Runs trained before ``init`` was recorded relative name it by absolute path (summary.json and
.hydra/config.yaml), and Hydra's and the sweep's logs name the checkout the sweep ran in. This
rewrites, in every text file under RESULTS (.json, .yaml, .log, .md, .txt; never games.csv):

- a run's ``init`` in summary.json and .hydra/config.yaml to the form a run records now
  (run/folder.py: ``runs/3v3_nfs/seed0``, relative to the results folder);
- every other path under one of the ``--strip`` prefixes (the checkouts the runs were made in,
  e.g. ``/work/main``) to the same path relative to that checkout (``results/runs/...``,
  ``.venv/bin/scrl``, ``conf``), and the checkout itself to ``.``.

It prints what it would change; ``--write`` changes it. Afterwards it lists the absolute paths it
still finds (none, when every checkout was named).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Sequence
from pathlib import Path

from starcraft_rl.run.folder import legacy_init

TEXT_SUFFIXES = (".json", ".yaml", ".yml", ".log", ".md", ".txt")
_INIT_LINE = re.compile(r"^init: (?P<value>/\S+)$", re.MULTILINE)
_ABSOLUTE = re.compile(r"(?<![\w.:/])/(?:[\w.-]+/)+[\w.-]*")


def relocated(path: Path, text: str, strip: Sequence[str]) -> str:
    """``text`` of the file ``path`` with its init made relative and the ``strip`` prefixes removed."""
    if path.name == "summary.json":
        data = json.loads(text)
        if isinstance(data.get("init"), str) and data["init"].startswith("/"):
            data["init"] = legacy_init(data["init"])
            text = json.dumps(data, indent=2) + "\n"
    elif path.name == "config.yaml" and path.parent.name == ".hydra":
        text = _INIT_LINE.sub(lambda m: f"init: {legacy_init(m['value'])}", text)
    for prefix in sorted(strip, key=len, reverse=True):  # the longest first: /a/b before /a
        prefix = re.escape(prefix.rstrip("/"))
        text = re.sub(prefix + "/", "", text)
        text = re.sub(prefix + r"(?![\w./-])", ".", text)  # the checkout itself (Hydra's cwd)
    return text


def text_files(results: Path) -> list[Path]:
    return sorted(p for p in results.rglob("*") if p.is_file() and p.suffix in TEXT_SUFFIXES)


def relocate(results: Path, strip: Sequence[str], write: bool = False) -> tuple[list[Path], list[str]]:
    """(files changed, or to change; absolute paths left afterwards as ``file: path``)."""
    changed, left = [], []
    for path in text_files(results):
        text = path.read_text()
        new = relocated(path, text, strip)
        if new != text:
            changed.append(path)
            if write:
                path.write_text(new)
        left += [f"{path}: {m}" for m in sorted(set(_ABSOLUTE.findall(new)))]
    return changed, left


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m starcraft_rl.run.relocate", description=__doc__.split("\n\n")[0])
    p.add_argument("results", type=Path, help="the results folder, e.g. results")
    p.add_argument("--strip", action="append", default=[], metavar="PREFIX",
                   help="a checkout the runs were made in (absolute); repeat for several")
    p.add_argument("--write", action="store_true", help="change the files (default: only list them)")
    args = p.parse_args(argv)
    if not args.results.is_dir():
        print(f"error: {args.results} is not a folder", file=sys.stderr)
        return 2
    changed, left = relocate(args.results, args.strip, args.write)
    verb = "changed" if args.write else "would change"
    for path in changed:
        print(f"{verb}: {path}")
    print(f"{len(changed)} files {verb}; {len(left)} absolute paths left" + (":" if left else ""))
    for line in left[:50]:
        print(f"  {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
