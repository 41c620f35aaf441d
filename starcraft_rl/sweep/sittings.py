"""The record of sittings: ``<out>/sweep.json``, one entry per invocation of the sweep that trained.

The entry is written when the sitting starts and rewritten as each run ends, so that whatever becomes of
the sweep (Ctrl-C, a crash, ``kill -9``) the file says what was trained; ``interrupted`` stays true
unless the sweep got to its end. The total wall time is the sum over sittings.
"""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path


def machine_info() -> dict:
    """CPU model, cores and the versions that set the speed of a run."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions = {}
    for package in ("numpy", "numba", "torch", "hydra-core"):
        try:
            versions[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            versions[package] = None
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        **versions,
    }


def now_utc() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


@dataclass
class Sitting:
    """One invocation of the sweep: an entry of ``<out>/sweep.json``'s ``sittings``."""

    started: str
    games: int | None
    seeds: int
    workers: int
    opponent: str | None
    launcher: str
    runs_planned: int
    machine: dict = field(default_factory=machine_info)
    wall_time_s: float = 0.0
    runs_trained: int = 0
    """runs that finished in this sitting"""
    runs_skipped: int = 0
    """runs that had finished before it"""
    runs_failed: list = field(default_factory=list)
    runs_interrupted: list = field(default_factory=list)
    """runs stopped part-way (Ctrl-C): a rerun resumes them from their last checkpoint"""
    interrupted: bool = True
    """stays true unless the sweep got to its end"""


class SittingLog:
    """``sitting`` appended to ``<out>/sweep.json`` now, and rewritten in place by ``update``."""

    def __init__(self, out: Path, sitting: Sitting, fresh: bool = False):
        """``fresh``: the sweep replaces every run the folder held, so the earlier sittings no
        longer made any of its runs: they move to ``replaced_sittings``, out of the wall time."""
        self.path = Path(out) / "sweep.json"
        self.sitting = sitting
        self.t0 = time.monotonic()
        try:
            self.record = json.loads(self.path.read_text())
        except (OSError, ValueError):
            self.record = {}
        if not isinstance(self.record, dict) or not isinstance(self.record.get("sittings"), list):
            self.record = {"sittings": []}  # none yet, or a file that is not ours: start the record
        if fresh and self.record["sittings"]:
            self.record["replaced_sittings"] = self.record.get("replaced_sittings", []) + self.record["sittings"]
            self.record["sittings"] = []
        self.record["sittings"].append(asdict(sitting))
        self.write()

    def update(self, **changes) -> dict:
        """Set fields of the sitting (and its wall time so far), then rewrite the file; returns the record."""
        for key, value in changes.items():
            setattr(self.sitting, key, value)
        self.sitting.wall_time_s = round(time.monotonic() - self.t0, 1)
        self.record["sittings"][-1] = asdict(self.sitting)
        return self.write()

    def write(self) -> dict:
        self.record["wall_time_s"] = round(sum(s.get("wall_time_s", 0.0) for s in self.record["sittings"]), 1)
        self.record["machine"] = self.sitting.machine
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_name(self.path.name + ".tmp")
        tmp.write_text(json.dumps(self.record, indent=2) + "\n")
        os.replace(tmp, self.path)
        return self.record


def outcome_counts(outcomes: Sequence) -> dict:
    """What the sitting's entry records of the runs that ended (sweep/pool.py Outcome)."""
    return {
        "runs_trained": sum(o.status == "done" for o in outcomes),
        "runs_skipped": sum(o.status == "finished" for o in outcomes),
        "runs_failed": [o.run.name for o in outcomes if o.status in ("failed", "blocked")],
        "runs_interrupted": [o.run.name for o in outcomes if o.status == "interrupted"],
    }
