"""The same runs through a Hydra launcher (``scrl sweep launcher=submitit_slurm``, docs/cluster.md): one
``scrl train --multirun`` per experiment with its seeds swept, in two stages (the experiments that start
from scratch, then those that start from their runs). Outcomes are read back from the run folders.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from starcraft_rl.run import layout
from starcraft_rl.sweep.plan import Run, knob_overrides
from starcraft_rl.sweep.pool import (
    SINGLE_THREAD_ENV,
    Outcome,
    StopSignals,
    ends_with_parent,
    read_win_ratio,
)


def multirun_commands(
    runs: Sequence[Run],
    out: Path,
    launcher: str,
    games: int | None = None,
    opponent: str | None = None,
    trainer: Sequence[str] = ("scrl",),
    launcher_overrides: Sequence[str] = (),
) -> list[tuple[str, ...]]:
    """``runs`` as Hydra multiruns, one per experiment with its seeds swept, through ``launcher``.

    Each job's folder is ``<out>/runs/<experiment>/seed<k>`` as in a local sweep; ``hydra.sweep.dir`` is
    the experiment's folder, so that each multirun keeps its own ``multirun.yaml`` and ``.submitit/``.
    """
    root = Path(out) / "runs"
    seeds: dict[str, list[int]] = {}
    for run in runs:
        seeds.setdefault(run.experiment, []).append(run.seed)
    return [
        (
            *trainer,
            "train",
            "-m",
            f"experiment={name}",
            "seed=" + ",".join(str(s) for s in exp_seeds),
            *knob_overrides(games, opponent),
            f"runs={root}",
            f"hydra/launcher={launcher}",
            *launcher_overrides,
            f"hydra.sweep.dir={root / name}",
            "hydra.sweep.subdir=" + layout.run_folder(root, name, "${seed}").name,
        )
        for name, exp_seeds in seeds.items()
    ]


def run_multiruns(commands: Sequence[Sequence[str]], log_dir: Path, signals: StopSignals) -> bool:
    """Start every multirun at once (each waits for its own jobs), then wait for all; output to
    ``<log_dir>/multirun_<experiment>.log``. Returns False if a signal stopped them."""
    log_dir.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, **SINGLE_THREAD_ENV}
    procs = []
    for cmd in commands:
        sweep_dir = next(a for a in cmd if a.startswith("hydra.sweep.dir=")).split("=", 1)[1]
        log = open(log_dir / f"multirun_{Path(sweep_dir).name}.log", "a")  # noqa: SIM115 -- closed below
        procs.append(
            (
                subprocess.Popen(
                    cmd,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    env=env,
                    stdin=subprocess.DEVNULL,
                    start_new_session=True,
                    preexec_fn=ends_with_parent(),  # noqa: PLW1509
                ),
                log,
            )
        )
    interrupted = False
    while any(p.poll() is None for p, _ in procs):
        if signals.count and not interrupted:
            interrupted = True
            for p, _ in procs:
                if p.poll() is None:
                    os.killpg(p.pid, signal.SIGINT)
        time.sleep(0.25)
    for _, log in procs:
        log.close()
    return not interrupted


def execute_with_launcher(
    runs: Sequence[Run],
    out: Path,
    launcher: str,
    games: int | None,
    opponent: str | None,
    trainer: Sequence[str],
    launcher_overrides: Sequence[str] = (),
    on_outcome: Callable[[Outcome], None] = lambda o: None,
    signals: StopSignals | None = None,
) -> list[Outcome]:
    """Like pool.execute, through a Hydra launcher: the unfinished runs that start from scratch as one
    multirun per experiment (all at once), then those whose init run finished."""
    signals = signals or StopSignals()
    outcomes: dict[str, Outcome] = {}
    for run in runs:
        if layout.is_finished(run.folder, run.games):
            outcomes[run.name] = Outcome(run, "finished", win_ratio=read_win_ratio(run.folder))
    for stage in (False, True):
        todo = [r for r in runs if r.name not in outcomes and (r.after is not None) == stage]
        ok = ("done", "finished")
        ready = [r for r in todo if r.after is None or getattr(outcomes.get(r.after), "status", "") in ok]
        for r in todo:
            if r not in ready:
                outcomes[r.name] = Outcome(r, "blocked", last_line=f"its init run {r.after} did not finish")
        t0 = time.monotonic()
        completed = True
        if ready and not signals.count:
            commands = multirun_commands(ready, out, launcher, games, opponent, trainer, launcher_overrides)
            completed = run_multiruns(commands, Path(out) / "runs", signals)
        for r in ready:
            if layout.is_finished(r.folder, r.games):
                outcomes[r.name] = Outcome(r, "done", 0, time.monotonic() - t0, read_win_ratio(r.folder))
            elif signals.count or not completed:
                outcomes[r.name] = Outcome(r, "interrupted", None, time.monotonic() - t0)
            else:
                log = Path(out) / "runs" / f"multirun_{r.experiment}.log"
                outcomes[r.name] = Outcome(
                    r, "failed", None, time.monotonic() - t0, None, f"no complete summary.json; see {log}"
                )
    result = [outcomes[run.name] for run in runs]
    for o in result:
        on_outcome(o)
    return result
