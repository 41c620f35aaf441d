"""``scrl <command> key=value ...``: thin Hydra entry points for every command.

Each command is a Hydra app whose primary config is ``conf/<command>.yaml`` over the structured
config of config.py (registered in Hydra's ConfigStore as ``<command>_schema``, so Hydra checks
every key and type). Before Hydra runs, the overrides' keys and types are checked (cli/validate.py),
then every value (each config's ``check()``), and for ``train`` its run folder (run/folder.py:
writable, the same run, consistent, not in use), so bad input gives one line on stderr and exit
status 2, and nothing is written. ``train`` then holds the run folder's lock while Hydra and the run
write there. Each command function converts its DictConfig to the dataclass once and calls a plain
function that tests call too.

Imports of Hydra, OmegaConf and the commands' own modules are inside the functions that need them, to
keep them lazy: ``scrl --help`` and a misspelt command answer without them, and a command imports only
its own module (numba, torch and matplotlib are what the commands' modules bring).

The studies (``sweep``, ``ablations``, ``unit-types``, ``calibration``, ``publish``) run many runs or games and write
nothing through Hydra: each is called on the config that the preflight composed and checked, outside
a Hydra app (the sweep, the ablations and unit-types compose ``scrl train``'s config for every run themselves),
and its return value is the exit status (1: a run failed; 128 + a signal's number when one stopped it).
"""

from __future__ import annotations

import contextlib
import json
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from starcraft_rl import conf, config, interrupt
from starcraft_rl.config import UsageError
from starcraft_rl.run import layout

# conf/train.yaml names run folders with ${scrl.experiment:...}; registered on import, so that a
# launcher's job process (which unpickles a command of this module) resolves it too
layout.register_resolvers()

USAGE_EXIT = 2


@dataclass(frozen=True)
class Command:
    schema: type
    summary: str
    example: str
    paths: str = ""
    """``module:function`` that checks the command's paths (starcraft_rl/paths.py), called with the
    checked config before Hydra runs; imported then, since it imports the command's own module"""
    study: bool = False
    """called on the preflight's checked config, not inside a Hydra app; returns the exit status"""


COMMANDS: dict[str, Command] = {
    "duel": Command(
        conf.SCHEMAS["duel"],
        "play scripted players against each other; win rate with a 95% interval, games per second",
        "scrl duel scenario=3v3 blue=attack_closest red=focus_fire games=10000 seed=0",
    ),
    "train": Command(
        conf.SCHEMAS["train"],
        "train the agent with online Sarsa or neural-fitted Sarsa (run folder: runs/EXPERIMENT/seedN)",
        "scrl train algo=nfs scenario=3v3 seed=0   (or experiment=3v3_nfs)",
    ),
    "evaluate": Command(
        conf.SCHEMAS["evaluate"],
        "play a trained run's greedy agent against a scripted player; win rate with a 95% interval",
        "scrl evaluate run=runs/3v3_nfs/seed0 games=1000 opponent=builtin",
        "starcraft_rl.run.evaluate:check_paths",
    ),
    "inspect": Command(
        conf.SCHEMAS["inspect"],
        "draw one unit's vision grids at one frame of a scripted game",
        "scrl inspect scenario=3v3 seed=0 frame=40 unit=0 out=grids.png",
        "starcraft_rl.viz.inspect:check_paths",
    ),
    "report": Command(
        conf.SCHEMAS["report"],
        "tables and figures from finished runs",
        "scrl report runs=runs   (writes beside the runs; out=... for another folder)",
        "starcraft_rl.report:check_paths",
    ),
    "replay": Command(
        conf.SCHEMAS["replay"],
        "record one game and render it",
        "scrl replay scenario=3v3 blue=focus_fire red=builtin seed=0 game=0 out=replay.gif",
        "starcraft_rl.viz.replay:check_paths",
    ),
    "sweep": Command(
        conf.SCHEMAS["sweep"],
        "the paper's experiments x seeds as scrl train runs, then Table II (make reproduce-table2)",
        "scrl sweep games=3000 seeds=2 workers=2   (-> outputs/sweep_3000games_2seeds)",
        study=True,
    ),
    "ablations": Command(
        conf.SCHEMAS["ablations"],
        "our free choices changed one at a time (conf/ablation/), a table of their effects (make ablations)",
        "scrl ablations games=30 seeds=2 experiments=[3v3_sarsa] variants=[reward_scale_1]",
        study=True,
    ),
    "unit-types": Command(
        conf.SCHEMAS["unit-types"],
        "marines learning against builtin armies of other unit types, sized near even (make unit-types)",
        "scrl unit-types games=30 seeds=1 duel_games=20 eval_games=20 enemies=[zergling]",
        study=True,
    ),
    "calibration": Command(
        conf.SCHEMAS["calibration"],
        "every scripted player against builtin, a markdown table (make calibration)",
        "scrl calibration games=200 out=/tmp/calibration.md",
        "starcraft_rl.run.calibration:check_paths",
        study=True,
    ),
    "publish": Command(
        conf.SCHEMAS["publish"],
        "store a sweep's finished runs as published: games.csv.gz, networks of some seeds (make publish)",
        "scrl publish runs=results/runs weights_seeds=[0]",
        "starcraft_rl.run.publish:check_paths",
        study=True,
    ),
}


# --- the commands: DictConfig -> dataclass once, then the plain function ----------------------
def _to_object(cfg):
    from omegaconf import OmegaConf

    return OmegaConf.to_object(cfg)


def duel_command(cfg) -> None:
    from starcraft_rl.run.duel import print_duel, run_duel

    duel_cfg = _to_object(cfg)
    print_duel(run_duel(duel_cfg), duel_cfg)


def _entry_point(module: str, name: str):
    """``module.name``, imported now; a command whose module does not exist yet fails in one line."""
    import importlib

    try:
        # a Ctrl-C while a C extension initialises (numba, torch, matplotlib's ft2font) would leave it
        # half made and the interpreter dies at exit: the import finishes first (starcraft_rl/interrupt.py)
        with interrupt.deferred():
            return getattr(importlib.import_module(module), name)
    except ModuleNotFoundError as e:
        if e.name is not None and (module == e.name or module.startswith(e.name + ".")):
            raise UsageError(f"this command is not available yet: {module} is missing") from None
        raise


def _user_errors(call, *args):
    """``call(*args)``, its input errors (ValueError naming the value, a bad checkpoint) as UsageError."""
    from starcraft_rl.run.checkpoint import CheckpointError

    try:
        return call(*args)
    except (ValueError, CheckpointError) as e:
        raise UsageError(str(e).splitlines()[0] if str(e) else type(e).__name__) from e


def train_command(cfg) -> None:
    from hydra.core.hydra_config import HydraConfig

    train = _entry_point("starcraft_rl.run.train", "train")

    run_dir = Path(HydraConfig.get().runtime.output_dir)
    train_cfg = _to_object(cfg)
    title = f"{train_cfg.scenario} {train_cfg.algo.name} seed {train_cfg.seed}"
    with run_log(run_dir / "train.log", title, train_cfg.progress) as progress:
        _user_errors(train, train_cfg, run_dir, progress)


def _is_stderr(path: Path) -> bool:
    try:
        return os.path.samestat(os.fstat(sys.stderr.fileno()), os.stat(path))
    except (OSError, ValueError, AttributeError):
        return False


@contextlib.contextmanager
def run_log(path: Path, title: str, show_bar: bool):
    """The run's ``train.log`` as a sweep's runs have it (sweep/pool.py appends their output there):
    a line ``# <UTC time> <command line>``, then the sitting's last progress line and, if it did not
    finish, its one line (``interrupted: ...``, ``error: ...``). Yields the progress callable for
    ``train``: the progress bar on stderr (``show_bar``), the values kept for the log. When stderr
    already is that file (a sweep's run), the file is left to it."""
    import shlex
    from datetime import datetime, timezone

    own = not _is_stderr(path)
    last: list = []

    def write(*lines: str) -> None:
        if own:
            with open(path, "a") as log:
                log.write("".join(line + "\n" for line in lines))

    def last_line() -> list[str]:
        if not last:
            return []
        from starcraft_rl.run.train import progress_line

        return [progress_line(title, *last)]

    now = datetime.now(timezone.utc).isoformat(timespec="seconds")  # as the sweep's header line
    write("", f"# {now} {shlex.join(['scrl', 'train', *sys.argv[1:]])}")
    try:
        with contextlib.ExitStack() as stack:
            bar = []  # started at the first game: an error before it is one line, with no empty bar

            def progress(*values) -> None:
                last[:] = values
                if show_bar and not bar:
                    from starcraft_rl.run.train import progress_bar

                    bar.append(stack.enter_context(progress_bar(title)))
                if bar:
                    bar[0](*values)

            yield progress
    except BaseException as e:
        first = str(e).splitlines()[0] if str(e) else ""
        kind = "interrupted" if isinstance(e, KeyboardInterrupt) else "error"
        write(*last_line(), f"{kind}: {first}" if first else kind)
        raise
    write(*last_line())


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def evaluate_command(cfg) -> None:
    from starcraft_rl.run.duel import format_text

    evaluate = _entry_point("starcraft_rl.run.evaluate", "evaluate")

    eval_cfg = _to_object(cfg)
    summary = _user_errors(evaluate, eval_cfg, _say)
    print(json.dumps(summary) if eval_cfg.format == "json" else format_text(summary))


def inspect_command(cfg) -> None:
    inspect = _entry_point("starcraft_rl.viz.inspect", "inspect")

    print(_user_errors(inspect, _to_object(cfg)))


def report_command(cfg) -> None:
    report = _entry_point("starcraft_rl.report", "report")

    report_cfg = _to_object(cfg)
    _user_errors(report, report_cfg.runs, report_cfg.out, report_cfg.games, report_cfg.beside)


def replay_command(cfg) -> None:
    replay = _entry_point("starcraft_rl.viz.replay", "replay")

    print(_user_errors(replay, _to_object(cfg), _say))


# the studies: called on the checked dataclass itself; ``hooks`` are tests' stand-ins (trainer, start, ...)
def sweep_command(cfg: config.SweepConfig, **hooks) -> int:
    return _entry_point("starcraft_rl.sweep.cli", "run_sweep")(cfg, **hooks)


def ablations_command(cfg: config.AblationsConfig, **hooks) -> int:
    return _entry_point("starcraft_rl.sweep.ablations", "run_ablations")(cfg, **hooks)


def unit_types_command(cfg: config.UnitTypesConfig, **hooks) -> int:
    return _entry_point("starcraft_rl.sweep.unit_types", "run_unit_types")(cfg, **hooks)


def calibration_command(cfg: config.CalibrationConfig) -> int:
    return _entry_point("starcraft_rl.run.calibration", "calibrate")(cfg)


def publish_command(cfg: config.PublishConfig) -> int:
    return _entry_point("starcraft_rl.run.publish", "publish_runs")(cfg)


TASKS: dict[str, Callable] = {
    "duel": duel_command,
    "train": train_command,
    "evaluate": evaluate_command,
    "inspect": inspect_command,
    "report": report_command,
    "replay": replay_command,
    "sweep": sweep_command,
    "ablations": ablations_command,
    "unit-types": unit_types_command,
    "calibration": calibration_command,
    "publish": publish_command,
}


# --- configuration: starcraft_rl/conf.py ------------------------------------------------------------
def groups_of(command: str) -> dict[str, tuple[str, ...]]:
    return {"algo": conf.algo_choices(), "experiment": conf.experiment_choices()} if command == "train" else {}


# --- checking the command line before Hydra runs ----------------------------------------------
def parse_hydra_args(argv: list[str]):
    """Hydra's own argument parser, raising UsageError instead of printing a usage block."""
    from hydra._internal.utils import get_args_parser

    parser = get_args_parser()

    def fail(message: str):
        raise UsageError(message)

    parser.error = fail  # type: ignore[method-assign]
    return parser.parse_args(argv)


@dataclass(frozen=True)
class Job:
    """One job that ``scrl <command>`` will run: its checked config and, for ``train``, its run
    folder (None where Hydra alone can name it: a folder built from Hydra's runtime values)."""

    config: Any
    run_dir: Path | None = None
    state: Any = None
    """run/folder.py RunState of the run folder, as found before anything was written"""


def preflight(command: str, argv: list[str]) -> list[Job]:
    """Check the overrides of ``scrl <command> argv``: keys, types, then every value (composing
    the config as Hydra will), then each ``train`` job's run folder, reading only. Raises
    UsageError with one line; returns the jobs (none for --help and the like)."""
    import itertools

    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import HydraException
    from omegaconf import OmegaConf
    from omegaconf.errors import MissingMandatoryValue, OmegaConfBaseException

    from starcraft_rl.cli.validate import (
        MAX_SWEEP_JOBS,
        check_experiment,
        check_override,
        unreadable_override,
    )
    from starcraft_rl.conf import one_line

    args = parse_hydra_args(argv)
    if args.help or args.hydra_help or args.shell_completion or args.info:
        return []  # Hydra prints help; nothing runs
    schema = COMMANDS[command].schema
    groups = groups_of(command)
    parser = OverridesParser.create()
    try:
        overrides = parser.parse_overrides(args.overrides)
    except HydraException as e:
        raise UsageError(unreadable_override(args.overrides, parser.parse_overrides) or one_line(e)) from None
    if any(o.is_sweep_override() for o in overrides) and not args.multirun:
        sweep = next(o for o in overrides if o.is_sweep_override())
        raise UsageError(f"{sweep.input_line}: a list of values runs several jobs; add --multirun (-m)")
    for override in overrides:
        check_override(command, schema, groups, override)
    # every job of a sweep (the first MAX_SWEEP_JOBS) is composed and checked
    choices = [
        [f"{o.get_key_element()}={v}" for v in o.sweep_string_iterator()]
        if o.is_sweep_override()
        else [o.input_line]
        for o in overrides
    ]
    runs = command == "train" and args.cfg is None  # --cfg prints the config; nothing runs
    jobs = []
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(conf.conf_dir()), version_base="1.3", job_name=command):
        for job in itertools.islice(itertools.product(*choices), MAX_SWEEP_JOBS):
            try:
                cfg = compose(config_name=command, overrides=list(job), return_hydra_config=runs)
                if command == "train":
                    check_experiment(cfg, list(job))
                run_dir = _run_dir(cfg, args.multirun) if runs else None
                obj = OmegaConf.to_object(cfg)
            except MissingMandatoryValue as e:
                key = getattr(e, "full_key", "") or "a key"
                raise UsageError(f"{key} is required: give {key}=...") from None
            except (HydraException, OmegaConfBaseException) as e:
                raise UsageError(one_line(e)) from None
            obj.check()
            if COMMANDS[command].paths:
                module, name = COMMANDS[command].paths.split(":")
                _entry_point(module, name)(obj)
            state = None
            if run_dir is not None:
                state = _check_run_dir(obj, run_dir, _run_dir_key(job, args.multirun))
            jobs.append(Job(obj, run_dir, state))
    GlobalHydra.instance().clear()
    return jobs


def _run_dir(cfg, multirun: bool) -> Path | None:
    """The job's run folder as Hydra will name it, and the config without Hydra's part."""
    from omegaconf import OmegaConf, open_dict
    from omegaconf.errors import OmegaConfBaseException

    try:
        if multirun:
            parts = (OmegaConf.select(cfg, "hydra.sweep.dir"), OmegaConf.select(cfg, "hydra.sweep.subdir"))
        else:
            parts = (OmegaConf.select(cfg, "hydra.run.dir"),)
        folder = None if None in parts else Path(*(str(p) for p in parts))
        if not multirun and not str(parts[0]).strip():
            raise UsageError(f"hydra.run.dir={parts[0]!r}: give the run folder (or leave it out: "
                             "<runs>/<experiment>/seed<k>, with runs= for the root)")
    except OmegaConfBaseException:
        folder = None  # it needs Hydra's runtime values (e.g. ${hydra.job.num}); train() checks it
    with open_dict(cfg):
        del cfg["hydra"]
    return folder


def _run_dir_key(overrides, multirun: bool) -> str:
    """How a message names the run folder: Hydra's key where the command line gave it, else as the
    folder that ``runs=`` and the settings name (the documented way to choose it)."""
    key = "hydra.sweep" if multirun else "hydra.run.dir"
    given = any(o.lstrip("+~").startswith(key) for o in overrides)
    return ("hydra.sweep.dir" if multirun else "hydra.run.dir") if given else "run folder"


def _check_run_dir(cfg: config.TrainConfig, run_dir: Path, key: str):
    from starcraft_rl.learn import needs_torchrl
    from starcraft_rl.run.folder import check_paths, check_run

    if cfg.algo.name == "ppo":
        needs_torchrl()
    check_paths(cfg, run_dir, key)
    return check_run(cfg, run_dir)


@contextlib.contextmanager
def claim_run_folder(jobs: list[Job], multirun: bool):
    """For a single ``train`` run: the folder's lock, held while Hydra and the run write there,
    and the folder checked again under it; yields the folder's state. Jobs of a multirun take their
    locks as they start (a launcher may run them in other processes)."""
    from starcraft_rl.run.folder import check_run, lock

    if multirun or len(jobs) != 1 or jobs[0].run_dir is None:
        yield None
        return
    job = jobs[0]
    if job.state.status == "complete":
        yield job.state  # nothing will be written: no lock (nor its file) needed
        return
    with lock(job.run_dir):
        yield check_run(job.config, job.run_dir)


# --- entry point --------------------------------------------------------------------------------
def usage() -> str:
    width = max(len(n) for n in COMMANDS)
    lines = [
        "usage: scrl <command> [key=value ...] [--cfg job] [--help]",
        "",
        "Reproduction of Shantia, Begue & Wiering (2011): Sarsa and neural-fitted Sarsa for StarCraft marine",
        "micro, on a Brood War combat simulator. Settings are Hydra overrides; `scrl <command> --help` lists",
        "a command's keys and defaults, `scrl <command> --cfg job` prints its config.",
        "",
        "commands:",
    ]
    for name, command in COMMANDS.items():
        lines.append(f"  {name:<{width}}  {command.summary}")
        lines.append(f"  {'':<{width}}    e.g. {command.example}")
    return "\n".join(lines)


def fail(message: str) -> int:
    print(f"error: {message}", file=sys.stderr)
    return USAGE_EXIT


def _interrupt_in(error: BaseException) -> bool:
    """Whether ``error`` was raised while a KeyboardInterrupt unwound (a library's clean-up failing
    after Ctrl-C, e.g. an open zip file): then the Ctrl-C is what happened, not an input error."""
    seen = set()
    while error is not None and id(error) not in seen:
        if isinstance(error, KeyboardInterrupt):
            return True
        seen.add(id(error))
        error = error.__cause__ or error.__context__
    return False


class _Abort(BaseException):
    """A UsageError raised inside a Hydra job, carried past Hydra (which reports an Exception
    with an extra line of its own) to ``main``."""


def run_hydra(command: str, argv: list[str]) -> None:
    """Run ``TASKS[command]`` as a Hydra app, with ``argv`` as its command line."""
    import functools

    import hydra

    task = TASKS[command]

    @functools.wraps(task)
    def guarded(cfg) -> None:
        try:
            task(cfg)
        except Exception as e:
            if _interrupt_in(e):
                raise KeyboardInterrupt from None
            if isinstance(e, UsageError):
                raise _Abort(str(e)) from None
            raise

    app = hydra.main(version_base="1.3", config_path=str(conf.conf_dir()), config_name=command)(guarded)
    saved = sys.argv
    sys.argv = [f"scrl {command}", *argv]
    try:
        app()
    finally:
        sys.argv = saved


def main(argv: list[str] | None = None, **hooks) -> int:
    """``scrl argv``; returns the exit status. ``hooks``: keyword arguments for a study's plain function
    (tests: a stand-in trainer, in-process runs)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv:
        return fail(f"no command given; commands: {', '.join(COMMANDS)} (scrl --help for examples)")
    if argv[0] in ("-h", "--help", "help"):
        print(usage())
        return 0
    command, rest = argv[0], argv[1:]
    if command not in COMMANDS:
        return fail(
            f"unknown command {command!r}; commands: {', '.join(COMMANDS)} (scrl --help for examples)"
        )
    # Hydra re-raises instead of printing its multi-line reports, so that they are condensed below
    os.environ["HYDRA_FULL_ERROR"] = "1"
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    from starcraft_rl.conf import one_line

    try:
        conf.register_configs()
        with interrupt.deferred():  # the checks import matplotlib and the command's modules: see _entry_point
            jobs = preflight(command, rest)
        args = parse_hydra_args(rest)
        multirun = bool(args.multirun)
        if COMMANDS[command].study and jobs and args.cfg is None:
            if multirun:
                raise UsageError(f"scrl {command} runs once: --multirun (-m) is not for it")
            return TASKS[command](jobs[0].config, **hooks)
        with claim_run_folder(jobs if command == "train" else [], multirun) as state:
            if state is not None and state.status == "complete":
                # a finished run is left as it is: Hydra does not even rewrite its .hydra/
                print(f"run folder '{jobs[0].run_dir}' is complete at {state.played} games; nothing to do",
                      file=sys.stderr)
                return 0
            run_hydra(command, rest)
    except (UsageError, _Abort) as e:
        if _interrupt_in(e):  # a study's (called outside Hydra)
            return _interrupted(KeyboardInterrupt())
        return fail(str(e))
    except (HydraException, OmegaConfBaseException) as e:
        return fail(one_line(e))
    except KeyboardInterrupt as e:
        return _interrupted(e)
    return 0


def _interrupted(e: KeyboardInterrupt) -> int:
    print(f"interrupted: {e}" if str(e) else "interrupted", file=sys.stderr)
    return 130


if __name__ == "__main__":
    sys.exit(main())
