"""The paper's experiments (Sec. IV) as one sweep: plan every run, print the plan, launch, collect failures.

``python -m starcraft_rl.sweep --games 50000 --seeds 5 --workers 2 --out results`` (``make reproduce-table2``)
reads ``experiments/*.yaml``, turns each (experiment, seed) into one ``scrl train`` command, and runs them
in a pool of ``workers`` subprocesses, one thread each. The incremental runs start from the 3v3 run of the
same learner and seed, so each waits for that run and is skipped if it failed. Then ``scrl report``.

Rerunning skips finished runs (``summary.json`` complete at the target) and reruns the others with the
same command, which resumes them from their checkpoints. The sittings' wall times and the machine go to
``<out>/sweep.json``. ``--launcher submitit_slurm`` hands the same runs to Hydra's launcher instead
(docs/cluster.md).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shlex
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

from omegaconf import OmegaConf
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TaskID, TextColumn, TimeElapsedColumn

EXPERIMENTS_DIR = Path(__file__).resolve().parents[2] / "experiments"
"""the experiment files: the repository's ``experiments/`` folder"""

EXPERIMENT_KEYS = {"scenario", "algo", "games", "opponent", "incremental", "init_from"}

SINGLE_THREAD_ENV = {
    # One run per core: the BLAS / OpenMP / numba pools would otherwise each start one thread per
    # core in every run and fight over the cores.
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "NUMEXPR_NUM_THREADS": "1",
    "VECLIB_MAXIMUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
    "PYTHONUNBUFFERED": "1",  # so train.log shows progress as it happens
}


# ---------------------------------------------------------------- experiments and the plan


@dataclass(frozen=True)
class Experiment:
    """One experiment file: what every seed of it runs."""

    name: str
    """the file's stem, e.g. ``6v6_incremental_sarsa``; also the run folder's parent"""
    scenario: str
    algo: str
    games: int
    opponent: str
    incremental: bool = False
    init_from: str | None = None
    """incremental only: the experiment whose same-seed run folder is ``init=`` (Sec. III-F)"""


def load_experiment(path: Path) -> Experiment:
    """Read one experiment file; raises ValueError naming the file for unknown or missing keys."""
    cfg = OmegaConf.to_container(OmegaConf.load(path), resolve=True)
    if not isinstance(cfg, dict):
        raise TypeError(f"{path}: expected a mapping of keys, got {type(cfg).__name__}")
    unknown = set(cfg) - EXPERIMENT_KEYS
    missing = {"scenario", "algo", "games", "opponent"} - set(cfg)
    if unknown or missing:
        raise ValueError(f"{path}: unknown keys {sorted(unknown)}, missing keys {sorted(missing)}")
    exp = Experiment(name=path.stem, **cfg)
    if exp.incremental != (exp.init_from is not None):
        raise ValueError(f"{path}: an incremental experiment needs init_from, and only it")
    return exp


def load_experiments(folder: Path = EXPERIMENTS_DIR) -> dict[str, Experiment]:
    """Every ``*.yaml`` in ``folder``, by name: non-incremental first (sorted), then incremental."""
    exps = [load_experiment(p) for p in sorted(Path(folder).glob("*.yaml"))]
    exps.sort(key=lambda e: (e.incremental, e.name))
    by_name = {e.name: e for e in exps}
    for e in exps:
        if e.init_from is not None and (e.init_from not in by_name or by_name[e.init_from].incremental):
            raise ValueError(f"{e.name}: init_from '{e.init_from}' is not a non-incremental experiment here")
    return by_name


def select(experiments: dict[str, Experiment], names: Sequence[str] | None) -> dict[str, Experiment]:
    """The named experiments plus those they start from (an incremental run needs its 3v3 run)."""
    if not names:
        return dict(experiments)
    unknown = [n for n in names if n not in experiments]
    if unknown:
        raise ValueError(f"unknown experiments {unknown}; known: {sorted(experiments)}")
    wanted = set(names) | {experiments[n].init_from for n in names if experiments[n].init_from}
    return {k: v for k, v in experiments.items() if k in wanted}


@dataclass(frozen=True)
class Run:
    """One (experiment, seed): its folder and the command that trains it (and resumes it)."""

    experiment: str
    seed: int
    folder: Path
    games: int
    command: tuple[str, ...]
    after: str | None = None
    """name of the run whose final networks this one starts from; it must finish first"""

    @property
    def name(self) -> str:
        return f"{self.experiment}/seed{self.seed}"


def default_trainer() -> tuple[str, ...]:
    """``scrl`` next to this Python (the venv's entry point), else ``python -m starcraft_rl.cli``."""
    script = Path(sys.executable).parent / "scrl"
    return (str(script),) if script.exists() else (sys.executable, "-m", "starcraft_rl.cli")


def train_overrides(exp: Experiment, seed: int, games: int, opponent: str, init: Path | None) -> list[str]:
    """The Hydra overrides of one training run (the contract of ``scrl train``)."""
    args = [
        f"scenario={exp.scenario}",
        f"algo={exp.algo}",
        f"seed={seed}",
        f"games={games}",
        f"opponent={opponent}",
    ]
    if init is not None:
        args.append(f"init={init}")
    return args


def plan(
    experiments: dict[str, Experiment],
    seeds: int,
    out: Path,
    games: int | None = None,
    opponent: str | None = None,
    trainer: Sequence[str] = ("scrl",),
) -> list[Run]:
    """Every run in launch order: the non-incremental experiments seed by seed, then the incremental ones.

    ``games``/``opponent`` override the experiment files' when given. Run folders are
    ``<out>/runs/<experiment>/seed<k>``; an incremental run's ``init`` is its ``init_from`` run folder.
    """
    runs = []
    for exp in sorted(experiments.values(), key=lambda e: e.incremental):  # stable: files' order kept
        for seed in range(seeds):
            folder = Path(out) / "runs" / exp.name / f"seed{seed}"
            init = Path(out) / "runs" / exp.init_from / f"seed{seed}" if exp.init_from else None
            n = games if games is not None else exp.games
            overrides = train_overrides(exp, seed, n, opponent or exp.opponent, init)
            command = (*trainer, "train", *overrides, f"hydra.run.dir={folder}")
            after = f"{exp.init_from}/seed{seed}" if exp.init_from else None
            runs.append(Run(exp.name, seed, folder, n, command, after))
    return runs


def is_finished(folder: Path, games: int) -> bool:
    """A run is finished when its ``summary.json`` says complete at exactly ``games`` games."""
    try:
        summary = json.loads((Path(folder) / "summary.json").read_text())
    except (OSError, ValueError):
        return False
    return bool(summary.get("complete")) and summary.get("games") == games == summary.get("games_target")


# ---------------------------------------------------------------- running


@dataclass
class Outcome:
    """What became of one run in this sitting."""

    run: Run
    status: str
    """``done`` (trained now), ``finished`` (already, skipped), ``failed``, or ``blocked`` (its init failed)"""
    returncode: int | None = None
    seconds: float = 0.0
    win_ratio: float | None = None
    """the run's ``win_ratio_last_1000`` from summary.json"""
    last_line: str = ""
    """failed: the last non-empty line of train.log"""


Runner = Callable[[Run], int]
"""runs one training run to the end and returns its exit code (tests inject a fake one)"""


def subprocess_runner(run: Run) -> int:
    """Run ``run.command`` with one thread, stdout and stderr appended to ``<folder>/train.log``."""
    run.folder.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, **SINGLE_THREAD_ENV}
    with open(run.folder / "train.log", "a") as log:
        log.write(
            f"\n# {datetime.now(timezone.utc).isoformat(timespec='seconds')} {shlex.join(run.command)}\n"
        )
        log.flush()
        return subprocess.run(
            run.command, check=False, stdout=log, stderr=subprocess.STDOUT, env=env, stdin=subprocess.DEVNULL
        ).returncode


def last_log_line(folder: Path) -> str:
    try:
        lines = [ln.strip() for ln in (Path(folder) / "train.log").read_text(errors="replace").splitlines()]
    except OSError:
        return "(no train.log)"
    lines = [ln for ln in lines if ln]
    return lines[-1] if lines else "(empty train.log)"


def read_win_ratio(folder: Path) -> float | None:
    try:
        return float(json.loads((Path(folder) / "summary.json").read_text())["win_ratio_last_1000"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def games_played(folder: Path) -> int:
    """Rows of games.csv so far (the header excluded): the live progress of a running run."""
    try:
        with open(Path(folder) / "games.csv", "rb") as f:
            return max(sum(chunk.count(b"\n") for chunk in iter(lambda: f.read(1 << 20), b"")) - 1, 0)
    except OSError:
        return 0


def execute(
    runs: Sequence[Run],
    workers: int,
    runner: Runner = subprocess_runner,
    on_start: Callable[[Run], None] = lambda run: None,
    on_outcome: Callable[[Outcome], None] = lambda outcome: None,
) -> list[Outcome]:
    """Run everything not yet finished, ``workers`` at a time, in plan order as dependencies allow.

    A run with ``after`` starts once that run has finished; if that run failed it is ``blocked``.
    Every future is collected, so a crashed runner is a failed run, never a lost one.
    Returns one Outcome per run, in plan order.
    """
    outcomes: dict[str, Outcome] = {}
    pending: list[Run] = []
    for run in runs:
        if is_finished(run.folder, run.games):
            outcomes[run.name] = Outcome(run, "finished", win_ratio=read_win_ratio(run.folder))
            on_outcome(outcomes[run.name])
        else:
            pending.append(run)
    planned = {run.name for run in runs}

    def state_of(name: str | None) -> str:
        """``ok``, ``bad`` or ``wait`` for a dependency."""
        if name is None:
            return "ok"
        if name in outcomes:
            return "ok" if outcomes[name].status in ("done", "finished") else "bad"
        return "wait" if name in planned else "bad"

    def timed(run: Run) -> tuple[int, float]:
        t0 = time.perf_counter()
        return runner(run), time.perf_counter() - t0

    running: dict[Future, Run] = {}
    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        while pending or running:
            for run in list(pending):
                if len(running) >= max(1, workers):
                    break
                dep = state_of(run.after)
                if dep == "bad":
                    pending.remove(run)
                    outcomes[run.name] = Outcome(
                        run, "blocked", last_line=f"its init run {run.after} did not finish"
                    )
                    on_outcome(outcomes[run.name])
                elif dep == "ok":
                    pending.remove(run)
                    on_start(run)
                    running[pool.submit(timed, run)] = run
            if not running:
                if pending and all(state_of(r.after) == "wait" for r in pending):
                    # cannot happen with plan(): dependencies always come first; never spin forever
                    for run in pending:
                        outcomes[run.name] = Outcome(run, "blocked", last_line=f"{run.after} never ran")
                        on_outcome(outcomes[run.name])
                    pending.clear()
                continue
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in done:
                run = running.pop(fut)
                try:
                    code, seconds = fut.result()
                except Exception as exc:  # noqa: BLE001 -- the runner broke: a failed run, not a lost one
                    code, seconds = -1, 0.0
                    outcome = Outcome(run, "failed", code, seconds, last_line=f"runner error: {exc!r}")
                else:
                    ok = code == 0 and is_finished(run.folder, run.games)
                    outcome = Outcome(
                        run, "done" if ok else "failed", code, seconds, read_win_ratio(run.folder)
                    )
                    if not ok:
                        outcome.last_line = last_log_line(run.folder)
                        if code == 0:
                            outcome.last_line = (
                                f"exit 0 but no complete summary.json; log: {outcome.last_line}"
                            )
                outcomes[run.name] = outcome
                on_outcome(outcome)
    return [outcomes[run.name] for run in runs]


# ---------------------------------------------------------------- the record of sittings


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


@dataclass
class Sitting:
    """One invocation of the sweep: appended to ``<out>/sweep.json``'s ``sittings``."""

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
    runs_skipped: int = 0
    runs_failed: list = field(default_factory=list)
    interrupted: bool = True
    """stays true unless the sweep got to its end"""


def record_sitting(out: Path, sitting: Sitting) -> dict:
    """Append ``sitting`` to ``<out>/sweep.json``; the total wall time is the sum over sittings."""
    path = Path(out) / "sweep.json"
    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError):
        record = {"sittings": []}
    record["sittings"].append(asdict(sitting))
    record["wall_time_s"] = round(sum(s["wall_time_s"] for s in record["sittings"]), 1)
    record["machine"] = sitting.machine
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(record, indent=2) + "\n")
    return record


# ---------------------------------------------------------------- Hydra launchers (clusters)


def multirun_commands(
    runs: Sequence[Run],
    experiments: dict[str, Experiment],
    out: Path,
    launcher: str,
    opponent: str | None = None,
    trainer: Sequence[str] = ("scrl",),
    launcher_overrides: Sequence[str] = (),
) -> list[tuple[str, ...]]:
    """``runs`` as Hydra multiruns, one per experiment with its seeds swept, through ``launcher``.

    Each job's folder is ``<out>/runs/<experiment>/seed<k>`` (``hydra.sweep.subdir``), as in a local
    sweep, and an incremental job's ``init`` names its seed's folder by interpolation. Incremental
    experiments must be launched after the runs they start from have finished.
    """
    seeds: dict[str, list[int]] = {}
    games: dict[str, int] = {}
    for run in runs:
        seeds.setdefault(run.experiment, []).append(run.seed)
        games[run.experiment] = run.games
    commands = []
    for name, exp_seeds in seeds.items():
        exp = experiments[name]
        init = Path(out) / "runs" / exp.init_from / "seed${seed}" if exp.init_from else None
        overrides = train_overrides(exp, 0, games[name], opponent or exp.opponent, init)
        overrides[2] = "seed=" + ",".join(str(s) for s in exp_seeds)
        commands.append(
            (
                *trainer,
                "train",
                "-m",
                *overrides,
                f"hydra/launcher={launcher}",
                *launcher_overrides,
                f"hydra.sweep.dir={Path(out) / 'runs' / name}",
                "hydra.sweep.subdir=seed${seed}",
            )
        )
    return commands


def run_multiruns(commands: Sequence[Sequence[str]], log_dir: Path) -> list[int]:
    """Start every multirun at once (each waits for its own jobs), then wait for all; exit codes."""
    log_dir.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, **SINGLE_THREAD_ENV}
    procs = []
    for cmd in commands:
        sweep_dir = next(a for a in cmd if a.startswith("hydra.sweep.dir=")).split("=", 1)[1]
        log = open(log_dir / f"multirun_{Path(sweep_dir).name}.log", "a")  # noqa: SIM115 -- closed below
        procs.append(
            (
                subprocess.Popen(
                    cmd, stdout=log, stderr=subprocess.STDOUT, env=env, stdin=subprocess.DEVNULL
                ),
                log,
            )
        )
    codes = []
    for proc, log in procs:
        codes.append(proc.wait())
        log.close()
    return codes


def execute_with_launcher(
    runs: Sequence[Run],
    experiments: dict[str, Experiment],
    out: Path,
    launcher: str,
    opponent: str | None,
    trainer: Sequence[str],
    launcher_overrides: Sequence[str] = (),
    on_outcome: Callable[[Outcome], None] = lambda outcome: None,
) -> list[Outcome]:
    """Like execute(), through a Hydra launcher: unfinished non-incremental runs as one multirun per
    experiment (all at once), then the incremental runs whose init run finished. Outcomes are read
    back from the run folders."""
    outcomes: dict[str, Outcome] = {}
    for run in runs:
        if is_finished(run.folder, run.games):
            outcomes[run.name] = Outcome(run, "finished", win_ratio=read_win_ratio(run.folder))
    for stage in (False, True):
        todo = [r for r in runs if r.name not in outcomes and (r.after is not None) == stage]
        ready = [
            r
            for r in todo
            if r.after is None or outcomes.get(r.after, Outcome(r, "failed")).status in ("done", "finished")
        ]
        for r in todo:
            if r not in ready:
                outcomes[r.name] = Outcome(r, "blocked", last_line=f"its init run {r.after} did not finish")
        t0 = time.perf_counter()
        if ready:
            run_multiruns(
                multirun_commands(ready, experiments, out, launcher, opponent, trainer, launcher_overrides),
                Path(out) / "runs",
            )
        for r in ready:
            ok = is_finished(r.folder, r.games)
            outcomes[r.name] = Outcome(
                r,
                "done" if ok else "failed",
                0 if ok else None,
                time.perf_counter() - t0,
                read_win_ratio(r.folder),
                ""
                if ok
                else f"no complete summary.json; see {Path(out) / 'runs'}/multirun_{r.experiment}.log",
            )
    result = [outcomes[run.name] for run in runs]
    for o in result:
        on_outcome(o)
    return result


# ---------------------------------------------------------------- the command line


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m starcraft_rl.sweep", description=__doc__.split("\n\n")[0])
    p.add_argument(
        "--games", type=int, default=None, help="games a run (default: the experiment files', 50000)"
    )
    p.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 of every experiment (Sec. IV-A: 5)")
    p.add_argument(
        "--workers", type=int, default=os.cpu_count() or 1, help="runs at once (default: all cores)"
    )
    p.add_argument("--out", type=Path, default=Path("results"), help="runs go to OUT/runs, the report to OUT")
    p.add_argument(
        "--opponent", default=None, help="scripted opponent of every run (default: the files', focus_fire)"
    )
    p.add_argument(
        "--experiments",
        nargs="+",
        default=None,
        metavar="NAME",
        help="only these (and the 3v3 runs they start from); default: every file in --experiments-dir",
    )
    p.add_argument("--experiments-dir", type=Path, default=EXPERIMENTS_DIR)
    p.add_argument("--dry-run", action="store_true", help="print the plan and stop")
    p.add_argument("--no-report", action="store_true", help="do not write the report at the end")
    p.add_argument(
        "--launcher",
        default="local",
        help="'local' (a process pool here) or a Hydra launcher: submitit_slurm, submitit_local, ray, ...",
    )
    p.add_argument(
        "--launcher-override",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="extra Hydra override for the launcher, e.g. hydra.launcher.partition=cpu (repeatable)",
    )
    return p.parse_args(argv)


def shown(command: Sequence[str]) -> str:
    """A command as it is printed: the trainer relative to the current folder when it is inside it."""
    head = command[0]
    if os.path.isabs(head) and Path(head).resolve().is_relative_to(Path.cwd().resolve()):
        head = os.path.relpath(head)
    return shlex.join([head, *command[1:]])


def _fmt_seconds(s: float) -> str:
    s = round(s)
    return f"{s // 3600}h{s % 3600 // 60:02d}m{s % 60:02d}s" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def main(
    argv: Sequence[str] | None = None,
    runner: Runner = subprocess_runner,
    trainer: Sequence[str] | None = None,
) -> int:
    """The sweep; returns the exit code (1 if any run failed or was blocked)."""
    args = parse_args(argv)
    console = Console(highlight=False)
    experiments = select(load_experiments(args.experiments_dir), args.experiments)
    trainer = tuple(trainer) if trainer is not None else default_trainer()
    runs = plan(experiments, args.seeds, args.out, args.games, args.opponent, trainer)

    console.print(
        f"[bold]Plan[/]: {len(runs)} runs ({len(experiments)} experiments x {args.seeds} seeds), "
        + (
            f"{args.workers} at a time here"
            if args.launcher == "local"
            else f"through Hydra's {args.launcher}"
        )
        + "; each run logs to <run folder>/train.log",
        soft_wrap=True,
    )
    for i, run in enumerate(runs, 1):
        mark = "  [dim](finished: skipped)[/]" if is_finished(run.folder, run.games) else ""
        after = f"  [dim](after {run.after})[/]" if run.after else ""
        console.print(f"{i:3d}. {escape(shown(run.command))}{after}{mark}", soft_wrap=True)
    if args.launcher != "local":
        console.print("Through Hydra's launcher, as (incremental ones after the others):")
        for cmd in multirun_commands(
            runs, experiments, args.out, args.launcher, args.opponent, trainer, args.launcher_override
        ):
            console.print(f"     {escape(shown(cmd))}", soft_wrap=True)
    if args.dry_run:
        return 0

    sitting = Sitting(
        started=datetime.now(timezone.utc).isoformat(timespec="seconds"),
        games=args.games,
        seeds=args.seeds,
        workers=args.workers,
        opponent=args.opponent,
        launcher=args.launcher,
        runs_planned=len(runs),
    )
    t0 = time.perf_counter()
    try:
        if args.launcher == "local":
            outcomes = _execute_with_progress(runs, args.workers, runner, console)
        else:
            outcomes = execute_with_launcher(
                runs,
                experiments,
                args.out,
                args.launcher,
                args.opponent,
                trainer,
                args.launcher_override,
                lambda o: _print_outcome(console, o),
            )
        failed = [o for o in outcomes if o.status in ("failed", "blocked")]
        sitting.runs_trained = sum(o.status == "done" for o in outcomes)
        sitting.runs_skipped = sum(o.status == "finished" for o in outcomes)
        sitting.runs_failed = [o.run.name for o in failed]
        sitting.interrupted = False
    finally:
        sitting.wall_time_s = round(time.perf_counter() - t0, 1)
        record = record_sitting(args.out, sitting)

    console.print(
        f"[bold]Sweep[/]: {sitting.runs_trained} trained, {sitting.runs_skipped} finished before, "
        f"{len(failed)} failed, in {_fmt_seconds(sitting.wall_time_s)} "
        f"(all sittings: {_fmt_seconds(record['wall_time_s'])}); {escape(str(args.out / 'sweep.json'))}",
        soft_wrap=True,
    )
    for o in failed:
        code = "" if o.returncode is None else f" exit {o.returncode}"
        console.print(
            f"[red]FAILED[/] {o.run.name} ({o.status}{code}): {escape(o.last_line)}  "
            f"(log: {escape(str(o.run.folder / 'train.log'))})",
            soft_wrap=True,
        )
    if not args.no_report:
        from starcraft_rl.report import report

        report(str(args.out / "runs"), str(args.out))
    return 1 if failed else 0


def _print_outcome(console: Console, o: Outcome) -> None:
    ratio = "" if o.win_ratio is None else f"  win ratio (last 1000) {o.win_ratio:.3f}"
    if o.status == "done":
        console.print(f"[green]done[/] {o.run.name}{ratio}  in {_fmt_seconds(o.seconds)}")
    elif o.status == "finished":
        console.print(f"[dim]finished before[/] {o.run.name}{ratio}")
    else:
        code = "" if o.returncode is None else f" exit {o.returncode}"
        console.print(f"[red]{o.status}[/] {o.run.name}{code}: {escape(o.last_line)}", soft_wrap=True)


def _execute_with_progress(
    runs: Sequence[Run], workers: int, runner: Runner, console: Console
) -> list[Outcome]:
    """execute() under a rich display: runs done/total and elapsed, a games bar per running run,
    and a line with each run's final win ratio as it finishes."""
    progress = Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
    )
    total = progress.add_task("runs", total=len(runs))
    live: dict[str, tuple[TaskID, Run]] = {}
    lock = threading.Lock()

    def on_start(run: Run) -> None:
        with lock:
            live[run.name] = (progress.add_task(f"  {run.name}", total=run.games), run)

    def on_outcome(o: Outcome) -> None:
        with lock:
            if o.run.name in live:
                progress.remove_task(live.pop(o.run.name)[0])
        progress.advance(total)
        _print_outcome(progress.console, o)

    stop = threading.Event()

    def poll() -> None:  # each running run's games so far, counted in its games.csv
        while not stop.wait(2.0):
            with lock:
                for task, run in list(live.values()):
                    progress.update(task, completed=games_played(run.folder))

    with progress:
        watcher = threading.Thread(target=poll, daemon=True)
        watcher.start()
        try:
            return execute(runs, workers, runner, on_start, on_outcome)
        finally:
            stop.set()
            watcher.join()


if __name__ == "__main__":
    sys.exit(main())
