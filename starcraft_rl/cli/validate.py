"""Every check of user input, in one place: the values of each command's config, the keys and types
of command-line overrides, and the condensing of Hydra's and OmegaConf's errors into one line.

A problem is raised as ``UsageError`` whose message is one line naming the bad value and what is
allowed; ``scrl`` prints it as ``error: <message>`` and exits with status 2. The plain functions
(``run_duel`` and the others) call the same value checks, so a bad config fails the same way
whether it came from the command line or from Python.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import typing
from pathlib import Path
from typing import Any

from starcraft_rl.config import (
    ALGOS,
    FORMATS,
    OPPONENTS,
    PRECISIONS,
    AgentConfig,
    DuelConfig,
    EvaluateConfig,
    InspectConfig,
    LearnerConfig,
    ReplayConfig,
    ReportConfig,
    TrainConfig,
)

DEAD_REWARDS = ("mean_living", "own")
MAX_WORKERS = 256
MAX_SWEEP_JOBS = 200  # a multirun sweep larger than this is checked only for its first jobs


class UsageError(ValueError):
    """Bad user input. The message is one line: the bad value and what is allowed."""


# --- value checks -------------------------------------------------------------------------------
def one_of(key: str, value: Any, choices: typing.Iterable[str]) -> None:
    choices = tuple(choices)
    if value not in choices:
        raise UsageError(f"{key}={value!r} is not one of {', '.join(choices)}")


def at_least(key: str, value: Any, minimum: float, what: str = "") -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or math.isnan(value) or value < minimum:
        hint = f" ({what})" if what else ""
        raise UsageError(f"{key}={value!r}: must be at least {minimum}{hint}")


def above(key: str, value: Any, minimum: float, what: str = "") -> None:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or math.isnan(value)
        or value <= minimum
    ):
        hint = f" ({what})" if what else ""
        raise UsageError(f"{key}={value!r}: must be more than {minimum}{hint}")


def within(key: str, value: Any, low: float, high: float) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
        raise UsageError(f"{key}={value!r}: must lie in [{low}, {high}]")


def scenario_sides(value: Any, key: str = "scenario") -> tuple[int, int]:
    """(n_blue, n_red) of an ``NvM`` scenario name; UsageError naming the value otherwise."""
    from starcraft_rl.sim.scenarios import ScenarioError, parse_sides

    try:
        return parse_sides(str(value))
    except ScenarioError as e:
        message = str(e)
        if key != "scenario":
            message = message.replace("scenario", key, 1)
        raise UsageError(message) from None


def script(key: str, value: Any) -> None:
    from starcraft_rl.sim.scripts import SCRIPTS

    one_of(key, value, SCRIPTS)


def seed(value: Any, key: str = "seed") -> None:
    # the random streams take the seed as an unsigned 64-bit integer (sim/rng.py)
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < 2**63:
        raise UsageError(f"{key}={value!r}: must be an integer in [0, 2^63)")


def existing_folder(key: str, value: Any, what: str) -> None:
    if not value or not Path(str(value)).is_dir():
        raise UsageError(f"{key}={value!r}: no such folder ({what})")


def output_file(key: str, value: Any) -> None:
    if not str(value).strip():
        raise UsageError(f"{key}={value!r}: give a file name")


def validate_agent(cfg: AgentConfig, prefix: str = "agent.") -> None:
    at_least(prefix + "max_units", cfg.max_units, 1, "input slots a side")
    at_least(prefix + "grid_cells", cfg.grid_cells, 1)
    above(prefix + "cell_size", cfg.cell_size, 0, "px")
    above(prefix + "near_distance", cfg.near_distance, 0, "px")
    at_least(prefix + "action_time_limit", cfg.action_time_limit, 1, "frames")
    at_least(prefix + "reach_margin", cfg.reach_margin, 0, "px")
    at_least(prefix + "surrounded_threshold", cfg.surrounded_threshold, 0)
    at_least(prefix + "evade_hold_frames", cfg.evade_hold_frames, 0, "frames")
    within(prefix + "stmr_decay", cfg.stmr_decay, 0.0, 1.0)
    above(prefix + "reward_scale", cfg.reward_scale, 0)
    one_of(prefix + "dead_reward", cfg.dead_reward, DEAD_REWARDS)


def validate_learner(cfg: LearnerConfig, prefix: str = "algo.") -> None:
    one_of(prefix + "name", cfg.name, ALGOS)
    at_least(prefix + "hidden", cfg.hidden, 1, "hidden units")
    above(prefix + "learning_rate", cfg.learning_rate, 0)
    within(prefix + "discount", cfg.discount, 0.0, 1.0)
    above(prefix + "temperature_start", cfg.temperature_start, 0)
    within(prefix + "temperature_decay", cfg.temperature_decay, 0.0, 1.0)
    at_least(prefix + "temperature_every", cfg.temperature_every, 1, "games")
    at_least(prefix + "nfs_every", cfg.nfs_every, 1, "games")
    at_least(prefix + "nfs_passes", cfg.nfs_passes, 1)
    at_least(prefix + "nfs_window", cfg.nfs_window, 1, "games")
    at_least(prefix + "nfs_epochs", cfg.nfs_epochs, 1)
    above(prefix + "init_scale", cfg.init_scale, 0)
    one_of(prefix + "precision", cfg.precision, PRECISIONS)


def validate_duel(cfg: DuelConfig) -> None:
    scenario_sides(cfg.scenario)
    script("blue", cfg.blue)
    script("red", cfg.red)
    at_least("games", cfg.games, 1, "a count of games")
    seed(cfg.seed)
    within("workers", cfg.workers, 1, MAX_WORKERS)
    at_least("time_limit", cfg.time_limit, 1, "frames")
    one_of("format", cfg.format, FORMATS)


def validate_train(cfg: TrainConfig) -> None:
    n_blue, n_red = scenario_sides(cfg.scenario)
    validate_learner(cfg.algo)
    validate_agent(cfg.agent)
    if max(n_blue, n_red) > cfg.agent.max_units:
        raise UsageError(
            f"scenario '{cfg.scenario}' has more units a side than agent.max_units={cfg.agent.max_units}; "
            "raise agent.max_units (the networks' input size follows it)"
        )
    seed(cfg.seed)
    at_least("games", cfg.games, 1, "a count of games")
    one_of("opponent", cfg.opponent, OPPONENTS)
    if cfg.init is not None:
        # a folder is enough: a sweep checks its commands before the 3v3 runs have written their
        # networks; train() itself rejects a folder without a checkpoint (one line, via the CLI)
        existing_folder("init", cfg.init, "a run folder whose networks start this run")
    at_least("time_limit", cfg.time_limit, 1, "frames")
    at_least("checkpoint_every", cfg.checkpoint_every, 1, "games")


def validate_evaluate(cfg: EvaluateConfig) -> None:
    existing_folder("run", cfg.run, "the run folder of a `scrl train`")
    if not (Path(cfg.run) / "checkpoints" / "last.pt").is_file():  # see checkpoint.final_weights_path
        raise UsageError(f"run={cfg.run!r}: holds no checkpoint (checkpoints/last.pt); is it a finished run?")
    at_least("games", cfg.games, 1, "a count of games")
    one_of("opponent", cfg.opponent, OPPONENTS)
    if cfg.scenario is not None:
        scenario_sides(cfg.scenario)
    seed(cfg.seed)
    within("workers", cfg.workers, 1, MAX_WORKERS)
    at_least("time_limit", cfg.time_limit, 1, "frames")
    one_of("format", cfg.format, FORMATS)


def validate_inspect(cfg: InspectConfig) -> None:
    n_blue, n_red = scenario_sides(cfg.scenario)
    seed(cfg.seed)
    at_least("game", cfg.game, 0, "a game index")
    at_least("frame", cfg.frame, 0)
    if isinstance(cfg.unit, bool) or not isinstance(cfg.unit, int) or not 0 <= cfg.unit < n_blue + n_red:
        raise UsageError(f"unit={cfg.unit!r}: scenario {cfg.scenario} has units 0 to {n_blue + n_red - 1}")
    script("blue", cfg.blue)
    script("red", cfg.red)
    output_file("out", cfg.out)
    validate_agent(cfg.agent)


def validate_report(cfg: ReportConfig) -> None:
    existing_folder("runs", cfg.runs, "the folder holding `scrl train` runs")
    output_file("out", cfg.out)


def validate_replay(cfg: ReplayConfig) -> None:
    if cfg.run is not None:
        existing_folder("run", cfg.run, "the run folder of a `scrl train`")
    if cfg.file is not None and not Path(str(cfg.file)).is_file():
        raise UsageError(f"file={cfg.file!r}: the recording (.npz) to render does not exist")
    n_blue, n_red = scenario_sides(cfg.scenario)
    script("blue", cfg.blue)
    script("red", cfg.red)
    if cfg.opponent is not None:
        script("opponent", cfg.opponent)
    seed(cfg.seed)
    at_least("game", cfg.game, 0, "a game index")
    at_least("time_limit", cfg.time_limit, 1, "frames")
    output_file("out", cfg.out)
    above("fps", cfg.fps, 0, "drawn frames a second")
    at_least("skip", cfg.skip, 1, "draw every skip-th frame")
    # a recording's own scenario is checked when it is read
    if cfg.grids_of is not None and cfg.file is None and not 0 <= cfg.grids_of < n_blue + n_red:
        raise UsageError(
            f"grids_of={cfg.grids_of!r}: scenario {cfg.scenario} has units 0 to {n_blue + n_red - 1}"
        )


VALIDATORS = {
    DuelConfig: validate_duel,
    TrainConfig: validate_train,
    EvaluateConfig: validate_evaluate,
    InspectConfig: validate_inspect,
    ReportConfig: validate_report,
    ReplayConfig: validate_replay,
}


def validate(cfg: Any) -> None:
    """Check a command's config (one of the dataclasses of config.py); UsageError if bad."""
    VALIDATORS[type(cfg)](cfg)


# --- command-line overrides ---------------------------------------------------------------------
def _field_types(schema: type) -> dict[str, Any]:
    return typing.get_type_hints(schema)


def _expected(tp: Any) -> tuple[Any, bool]:
    """(base type, None allowed) of a field annotation."""
    args = typing.get_args(tp)
    if typing.get_origin(tp) is typing.Union and type(None) in args:
        rest = [a for a in args if a is not type(None)]
        return (rest[0] if len(rest) == 1 else Any), True
    return tp, False


def _check_type(key: str, value: Any, tp: Any) -> None:
    base, nullable = _expected(tp)
    if value is None:
        if nullable:
            return
        raise UsageError(f"{key}=null: a value is required here")
    if base is bool:
        if not isinstance(value, bool):
            raise UsageError(f"{key}={value!r} is not a boolean (true or false)")
    elif base is int:
        if isinstance(value, bool) or not (
            isinstance(value, int) or (isinstance(value, float) and value.is_integer())
        ):
            raise UsageError(f"{key}={value!r} is not an integer")
    elif base is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise UsageError(f"{key}={value!r} is not a number")
    elif base is str and isinstance(value, (list, dict)):
        raise UsageError(f"{key}={value!r} is not a single value")


def _values(override: Any) -> list[Any]:
    if override.is_sweep_override():
        return list(itertools.islice(override.sweep_iterator(), MAX_SWEEP_JOBS))
    return [override.value()]


def check_override(command: str, schema: type, groups: dict[str, tuple[str, ...]], override: Any) -> None:
    """Check one parsed override's key (a field of ``schema`` or a group) and the type of its value."""
    key = override.key_or_group
    if key == "hydra" or key.startswith(("hydra.", "hydra/")):
        return  # Hydra's own settings: Hydra checks them (hydra.run.dir=... and the like)
    if override.is_delete():
        raise UsageError(f"~{key}: keys of scrl {command} cannot be deleted; set a value instead")
    if key in groups:
        for value in _values(override):
            one_of(key, value, groups[key])
        return
    node: Any = schema
    parts = key.split(".")
    for depth, part in enumerate(parts):
        types = _field_types(node)
        if part not in types:
            where = ".".join(parts[:depth])
            allowed = ", ".join(sorted(set(types) | (set(groups) if depth == 0 else set())))
            scope = f"scrl {command}" if depth == 0 else f"'{where}'"
            raise UsageError(f"unknown key '{key}' for {scope}; allowed: {allowed}")
        tp = types[part]
        if depth < len(parts) - 1:
            if not dataclasses.is_dataclass(tp):
                raise UsageError(f"unknown key '{key}': '{'.'.join(parts[: depth + 1])}' has no fields")
            node = tp
    if dataclasses.is_dataclass(tp):
        allowed = ", ".join(f"{key}.{f.name}" for f in dataclasses.fields(tp))
        raise UsageError(f"'{key}' is a group of settings; set one of {allowed}")
    for value in _values(override):
        _check_type(key, value, tp)


def one_line(ex: BaseException) -> str:
    """Condense a Hydra/OmegaConf exception (and its cause) to one line without Hydra's boilerplate."""
    parts: list[str] = []
    seen: BaseException | None = ex
    while seen is not None and len(parts) < 3:
        for line in str(seen).splitlines():
            line = line.strip()
            if line and not line.startswith(("See https://", "Set the environment variable")):
                if line not in parts:
                    parts.append(line)
                break
        seen = seen.__cause__
    full_key = getattr(ex.__cause__, "full_key", None) or getattr(ex, "full_key", None)
    text = ": ".join(parts) or type(ex).__name__
    if full_key and str(full_key) not in text:
        text += f" (key '{full_key}')"
    return text
