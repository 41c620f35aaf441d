"""A run folder: what ``scrl train`` writes there, and what it must find there to resume.

    identity.json         what the run is (IDENTITY_KEYS: scenario, learner and agent settings,
                          opponent, seed, init, time limit) and its target games; written first
    games.csv             one row per game, appended in blocks just before each checkpoint; a
                          published run holds games.csv.gz instead (run/publish.py), which counts
                          the same here and is decompressed back, byte for byte, before a resume
    checkpoints/last.pt   networks, NFS window, next game, wall time so far (run/checkpoint.py); the
                          first is written before the first game, so rows never exist without one
    weights.npz           the final networks, compact (run/checkpoint.py), when the target is reached
    summary.json          the run's numbers, written last: it exists only for a run complete at its
                          target
    .lock                 locked (flock) by the one process writing the folder; holds its id

Before anything is written, ``check_run`` compares the folder with the command: another identity,
``games=`` below the games played, or a games.csv that disagrees with the checkpoint (missing,
empty, shorter, a torn or misnumbered row among the checkpoint's games) is refused in one line and
nothing is changed. Rows past the checkpoint are what a kill leaves behind (they were appended
before the checkpoint that would have counted them): on resume the file is cut back to the
checkpoint, so after any interruption (kill -9 included) it equals what an uninterrupted run
writes. Folders written before identity.json existed (the published runs) are identified by their
.hydra/config.yaml, else their summary.json.

``init`` is recorded relative, so that results can move: relative to the results folder (the one
above the nearest ``runs`` folder the run folder is in: ``runs/3v3_nfs/seed0``), or, outside such a
layout, relative to the run folder itself (``../other``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import json
import os
import socket
from collections.abc import Iterator
from pathlib import Path
from typing import Any, NamedTuple

import yaml

from starcraft_rl.config import TrainConfig, UsageError
from starcraft_rl.paths import existing_folder, writable_folder
from starcraft_rl.run import checkpoint
from starcraft_rl.run.checkpoint import CHECKPOINT
from starcraft_rl.run.games import games_file, read_games_bytes
from starcraft_rl.sim.settings import GameSettings


class GameRow(NamedTuple):
    """One game of a run: a row of games.csv."""

    game: int
    won: int  # 1 if blue won
    draw: int  # 1 for a draw (both sides emptied in one frame, or the time limit)
    frames: int
    ally_survivors: int
    enemy_survivors: int
    reward: float  # every reward paid to blue in the game (scaled, as learned)
    temperature: float  # the Boltzmann temperature of the game
    decisions: int  # phase-two decisions


COLUMNS = GameRow._fields
HEADER = ",".join(COLUMNS) + "\n"
IDENTITY_FILE = "identity.json"
LOCK_FILE = ".lock"
IDENTITY_FORMAT = 3
IDENTITY_FORMATS = (1, 2, 3)
IDENTITY_KEYS = ("scenario", "algo", "agent", "seed", "opponent", "init", "init_output",
                 "init_exploration", "time_limit", "latency",
                 "timing", "formation")
"""what makes two runs different runs; ``games`` may change (a run is extended by raising it), and
``checkpoint_every`` and ``progress`` change no game"""


FORMAT_1_RULES = {"agent": {"end_reward": "all", "timeout_reward": -60.0}, "latency": 0}
"""The rules a folder written before identity format 2 was made under, where it does not record them:
every unit that decided got the end reward, no command latency (format 2 made ``living`` and a
latency of 2 frames the defaults, and recorded the latency)."""
UNRECORDED_SETTINGS = {"algo": {"precision": "float64"}}
"""Settings that came after some folders were written and whose default changed later, with the
value a folder silent on them was made with (in any format): ``algo.precision``, float64 the only
arithmetic before it existed (float32 became the default after it)."""
FORMAT_2_RULES = {"timing": "frame", "formation": "line"}
"""The rules a folder written before identity format 3 was made under (format 3 made the engine's
order timer, committed shots and remembered chases, ``timing=engine``, and the engine's placement,
``formation=placed``, the defaults, and records both; sim/rules.py, sim/scenarios.py)."""
FORMAT_1_OPPONENTS = {"builtin": "legacy_builtin"}
"""Format 2 rewrote ``builtin`` after OpenBW; a folder written before played the first version,
which lives on as ``legacy_builtin``."""


class RunFolderError(UsageError):
    """The run folder and the command disagree, or the folder is damaged or in use (one line)."""


# --- rows and json ----------------------------------------------------------------------------------
def format_row(row: tuple) -> str:
    game, won, draw, frames, ally, enemy, reward, temp, dec = row
    return f"{game},{won},{draw},{frames},{ally},{enemy},{reward:.6f},{temp:.6f},{dec}\n"


def truncate_to(path: Path, games: int) -> None:
    """Keep the header and the first ``games`` rows (create the file with a header if missing).
    ``check_run`` has made sure that they are there."""
    if not path.exists() or games == 0:
        path.write_text(HEADER)
        return
    with open(path, "rb+") as f:
        f.readline()
        for _ in range(games):
            if not f.readline().endswith(b"\n"):
                raise RunFolderError(f"'{path}' holds fewer than {games} games; the run folder is damaged")
        f.truncate(f.tell())


def append_rows(path: Path, rows: list[tuple]) -> None:
    with open(path, "a") as f:
        f.write("".join(format_row(r) for r in rows))
        f.flush()
        os.fsync(f.fileno())


def write_json(path: Path, obj: dict) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(obj, indent=2) + "\n")
    os.replace(tmp, path)


# --- one writer per folder ----------------------------------------------------------------------------
_HELD: dict[str, list] = {}  # resolved folder -> [file descriptor, depth]: the locks this process holds


@contextlib.contextmanager
def lock(run_dir: Path) -> Iterator[None]:
    """Hold the folder's exclusive lock (made if need be) for the block; RunFolderError naming the
    process that holds it otherwise. Re-entrant within a process (``scrl train`` takes it before
    Hydra writes .hydra/, then ``train`` takes it again). The system drops the lock however the
    process ends, so a killed run never leaves its folder locked."""
    run_dir = Path(run_dir)
    key = str(run_dir.resolve())
    if key in _HELD:
        _HELD[key][1] += 1
        try:
            yield
        finally:
            _HELD[key][1] -= 1
        return
    run_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(run_dir / LOCK_FILE, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = os.pread(fd, 200, 0).decode(errors="replace").strip() or "unknown"
        os.close(fd)
        raise RunFolderError(_in_use(run_dir, holder)) from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"{os.getpid()} on {socket.gethostname()}\n".encode(), 0)
    _HELD[key] = [fd, 1]
    try:
        yield
    finally:
        del _HELD[key]
        os.close(fd)  # releases the lock; the file stays (removing it would race a new writer)


def check_not_in_use(run_dir: Path) -> None:
    """RunFolderError naming the holder if another process holds the folder's lock (reads only:
    a shared lock tried and dropped; no file is made)."""
    path = Path(run_dir) / LOCK_FILE
    if str(Path(run_dir).resolve()) in _HELD or not path.exists():
        return
    fd = os.open(path, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except OSError:
        holder = os.pread(fd, 200, 0).decode(errors="replace").strip() or "unknown"
        raise RunFolderError(_in_use(run_dir, holder)) from None
    finally:
        os.close(fd)


def _in_use(run_dir: Path, holder: str) -> str:
    return (f"run folder '{run_dir}' is being written by process {holder}: one writer per folder; "
            "wait for it to end, or give another runs= or seed=")


# --- init, recorded relative --------------------------------------------------------------------------
def results_root(run_dir: Path) -> Path | None:
    """The folder above the nearest ``runs`` folder that holds ``run_dir`` (absolute), if any."""
    run_dir = Path(os.path.abspath(run_dir))
    for parent in run_dir.parents:
        if parent.name == "runs":
            return parent.parent
    return None


def recorded_init(init: str | None, run_dir: Path) -> str | None:
    """``init`` as a run folder records it (module docstring): relative, with forward slashes."""
    if init is None:
        return None
    target = Path(os.path.abspath(init))
    run_dir = Path(os.path.abspath(run_dir))
    root = results_root(run_dir)
    if root is not None and target.is_relative_to(root):
        return target.relative_to(root).as_posix()
    return Path(os.path.relpath(target, run_dir)).as_posix()


def recorded_config(cfg: TrainConfig, run_dir: Path) -> dict:
    """``cfg`` as a run's checkpoints and final networks record it: a dict, ``init`` as recorded_init."""
    config = dataclasses.asdict(cfg)
    config["init"] = recorded_init(cfg.init, run_dir)
    return config


def resolve_init(recorded: str, run_dir: Path) -> Path:
    """The folder a recorded ``init`` names (the inverse of ``recorded_init``)."""
    root = results_root(run_dir)
    if recorded.startswith("../") or root is None:
        return Path(os.path.normpath(Path(os.path.abspath(run_dir)) / recorded))
    return root / recorded


def legacy_init(value: str | None) -> str | None:
    """An ``init`` as written before it was recorded relative (absolute, or as typed): from its
    last ``runs`` folder on (``/work/main/results/runs/3v3_nfs/seed0`` -> ``runs/3v3_nfs/seed0``),
    which is what ``recorded_init`` gives for the usual layout; unchanged without a ``runs`` part."""
    if value is None:
        return None
    parts = Path(value).parts
    if "runs" in parts:
        last = len(parts) - 1 - parts[::-1].index("runs")
        return Path(*parts[last:]).as_posix()
    return value


# --- identity ------------------------------------------------------------------------------------------
def identity(cfg: TrainConfig, run_dir: Path) -> dict:
    """What ``cfg`` makes of ``run_dir``: IDENTITY_KEYS and the target ``games``."""
    full = dataclasses.asdict(cfg)
    ident = {key: full[key] for key in IDENTITY_KEYS}
    ident["init"] = recorded_init(cfg.init, run_dir)
    return {"format": IDENTITY_FORMAT, **ident, "games": cfg.games}


def _merged(base: dict, over: dict) -> dict:
    """``base`` with the values of ``over``, one level deep (a section such as ``algo`` is merged
    key by key)."""
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = {**out[key], **value}
        else:
            out[key] = value
    return out


def _with_defaults(recorded: dict, fmt: int = IDENTITY_FORMAT) -> dict:
    # a setting added after the folder was written had its default then (a new setting's default
    # keeps the old behaviour), so it is compared with that: today's default, or UNRECORDED_SETTINGS
    # where the default changed since; format 2 changed defaults, so a folder of an earlier format
    # takes FORMAT_1_RULES where it is silent, and FORMAT_1_OPPONENTS
    out = {key: value for key, value in dataclasses.asdict(TrainConfig()).items() if key in IDENTITY_KEYS}
    out = _merged(out, UNRECORDED_SETTINGS)
    if fmt < 2:
        recorded = {**recorded}
        if recorded.get("opponent") in FORMAT_1_OPPONENTS:
            recorded["opponent"] = FORMAT_1_OPPONENTS[recorded["opponent"]]
        out = _merged(out, FORMAT_1_RULES)
    if fmt < 3:
        out = _merged(out, FORMAT_2_RULES)
    return _merged(out, recorded)


def _read_identity(run_dir: Path) -> tuple[dict | None, str, dict, int]:
    """recorded_identity's (identity, source), and what the file itself says (without the defaults)
    and its format (1 for a folder from before identity.json)."""
    run_dir = Path(run_dir)
    path = run_dir / IDENTITY_FILE
    if path.exists():
        try:
            data = json.loads(path.read_text())
            assert isinstance(data, dict) and data.get("format") in IDENTITY_FORMATS
        except (OSError, ValueError, AssertionError):
            raise RunFolderError(f"'{path}' is damaged; nothing was changed") from None
        raw = {k: v for k, v in data.items() if k != "format"}
        return _with_defaults(raw, data["format"]), IDENTITY_FILE, raw, data["format"]
    if not (games_file(run_dir).exists() or (run_dir / "summary.json").exists()):
        return None, "", {}, IDENTITY_FORMAT
    hydra = run_dir / ".hydra" / "config.yaml"
    if hydra.exists():
        try:
            data = yaml.safe_load(hydra.read_text())
            assert isinstance(data, dict)
        except (OSError, yaml.YAMLError, AssertionError):
            raise RunFolderError(f"'{hydra}' is damaged; nothing was changed") from None
        ident = {key: data[key] for key in (*IDENTITY_KEYS, "games") if key in data}
        ident["init"] = legacy_init(ident.get("init"))
        return _with_defaults(ident, 1), ".hydra/config.yaml", ident, 1
    summary = read_summary(run_dir)
    if summary is not None:
        ident = {key: summary[key] for key in ("scenario", "seed", "opponent", "init") if key in summary}
        if "init" in ident:
            ident["init"] = legacy_init(ident["init"])
        if "algo" in summary:
            ident["algo"] = {"name": summary["algo"]}
        if ident.get("opponent") in FORMAT_1_OPPONENTS:
            ident["opponent"] = FORMAT_1_OPPONENTS[ident["opponent"]]
        return ident, "summary.json", ident, 1
    return None, "", {}, IDENTITY_FORMAT


def own_game_settings(run_dir: Path, config: dict) -> GameSettings:
    """The game settings a run folder was trained under (its recorded identity, read as the rules it
    was made under: FORMAT_1_RULES for a folder of format 1), or, for a folder with no record of
    its games yet, those of ``config`` (its networks' TrainConfig as a dict)."""
    recorded, _ = recorded_identity(run_dir)
    source = recorded if recorded is not None and "scenario" in recorded else _with_defaults(config, IDENTITY_FORMAT)
    defaults = TrainConfig()
    return GameSettings(str(source["scenario"]), False, int(source.get("time_limit", defaults.time_limit)),
                        int(source.get("latency", defaults.latency)), str(source.get("timing", defaults.timing)),
                        str(source.get("formation", defaults.formation)))


def recorded_identity(run_dir: Path) -> tuple[dict | None, str]:
    """(identity, where it came from) of a folder: identity.json; for a folder written before it,
    its .hydra/config.yaml or summary.json (only when it holds games: a .hydra/ alone is Hydra's
    copy of the command now starting). (None, "") for a new folder."""
    recorded, source, _, _ = _read_identity(run_dir)
    return recorded, source


def own_rules(run_dir: Path) -> list[str]:
    """The overrides that make ``scrl train`` play a folder's games by the rules it was made under,
    added to its recorded command (.hydra/overrides.yaml): none for format 2, FORMAT_1_RULES and
    FORMAT_1_OPPONENTS for a folder written before; and UNRECORDED_SETTINGS
    (``algo.precision=float64``) where the folder does not record them."""
    recorded, _, raw, fmt = _read_identity(run_dir)
    if recorded is None:
        return []
    out = []
    if fmt < 2:
        out = [f"agent.{key}={value}" for key, value in FORMAT_1_RULES["agent"].items()]
        out.append(f"latency={FORMAT_1_RULES['latency']}")
        if recorded.get("opponent") in FORMAT_1_OPPONENTS.values():
            out.append(f"opponent={recorded['opponent']}")
    if fmt < 3:
        out += [f"{key}={value}" for key, value in FORMAT_2_RULES.items()]
    for section, settings in UNRECORDED_SETTINGS.items():
        given = raw.get(section) if isinstance(raw.get(section), dict) else {}
        out += [f"{section}.{key}={value}" for key, value in settings.items() if key not in given]
    return out


def _flat(d: dict, prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in d.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}."))
        else:
            out[prefix + key] = value
    return out


def differences(recorded: dict, current: dict) -> list[str]:
    """``key=now (the folder's: then)`` for each identity key the two disagree on."""
    now = _flat({k: v for k, v in current.items() if k in IDENTITY_KEYS})
    then = _flat({k: v for k, v in recorded.items() if k in IDENTITY_KEYS})
    return [f"{key}={now[key]!r} (the folder's: {then[key]!r})" for key in then if key in now and now[key] != then[key]]


# --- the folder's state ----------------------------------------------------------------------------------
class RunState(NamedTuple):
    status: str
    """``new`` (no game played), ``resume`` (games to play after ``played``) or ``complete``"""
    played: int
    """games in the checkpoint (the rows of games.csv that count)"""


def read_summary(run_dir: Path) -> dict | None:
    path = Path(run_dir) / "summary.json"
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text())
        assert isinstance(data, dict)
    except (OSError, ValueError, AssertionError):
        raise RunFolderError(f"'{path}' is damaged; nothing was changed") from None
    return data


class CsvState(NamedTuple):
    rows: int
    """whole rows (ending in a newline) after the header"""
    torn: bool
    """the file ends in a part of a row"""
    header: bool
    """the first line is the header"""


def scan_csv(path: Path, numbered: int) -> tuple[CsvState, str]:
    """The file's state (games.csv, or games.csv.gz decompressed), and the first problem among its
    first ``numbered`` rows ('' if none): each must have every column and be game k in row k."""
    try:
        data = read_games_bytes(path)
    except (EOFError, OSError) as e:  # a damaged .gz (a damaged games.csv is found by its rows)
        raise RunFolderError(f"'{path}' cannot be read ({type(e).__name__}); nothing was changed") from None
    lines = data.split(b"\n")
    torn = lines[-1] != b""
    body = lines[1:-1] if len(lines) > 1 else []
    state = CsvState(len(body), torn, data.startswith(HEADER.encode()))
    for k, line in enumerate(body[:numbered]):
        fields = line.split(b",")
        if len(fields) != len(COLUMNS) or fields[0] != str(k).encode():
            return state, f"row {k + 1} is not game {k}"
    return state, ""


def check_paths(cfg: TrainConfig, run_dir: Path, key: str = "run folder") -> None:
    """The paths of a training run, before anything is written: a run folder that can be written
    (``key`` names it in the message), and an ``init`` folder that exists (that it holds networks is
    checked when they are loaded: a sweep checks its runs before the runs they start from have
    finished)."""
    runs = Path(cfg.runs)
    if Path(os.path.abspath(run_dir)).is_relative_to(os.path.abspath(runs)):  # the run folder under runs=
        if runs.exists() and not runs.is_dir():
            raise RunFolderError(f"runs={cfg.runs!r} is a file; give a folder for the runs")
        writable_folder("runs", cfg.runs)
    writable_folder(key, str(run_dir))
    if cfg.init is not None:
        existing_folder("init", cfg.init, "a run folder whose networks start this run")
        check_init(cfg)


INIT_KEYS = ("algo.name", "algo.precision", "opponent", "time_limit", "latency", "timing", "formation", "agent")
"""what a run that starts from another (``init=``) must share with it: the learner, the networks'
arithmetic, the opponent and the rules (every ``agent.*`` setting, the time limit, the latency, the
timing and the formation (a folder of identity format 2 is read as timing=frame formation=line);
a folder of identity format 1 is read with the rules it was made under, FORMAT_1_RULES); the scenario
too where the init folder is named for an experiment (``3v3_nfs/seed0``: that file's scenario)"""


def _init_scenario(init: Path) -> str | None:
    """The scenario the experiment file ``init``'s folder is named for (``runs/3v3_nfs/seed0``: 3v3),
    or None when the folder is not named for one."""
    from starcraft_rl import conf

    name = Path(os.path.abspath(init)).parent.name
    if name not in conf.experiment_choices():
        return None
    scenario = conf.experiment_fixes(name).get("scenario")
    return None if scenario is None else str(scenario)


def start_differences(cfg: TrainConfig, start: TrainConfig) -> list[str]:
    """``key=start's (this run: cfg's)`` for each INIT_KEYS setting in which the run ``cfg`` and the
    run ``start`` it is to start from differ (check_init's rule, before either folder exists)."""
    now, then = _flat(dataclasses.asdict(cfg)), _flat(dataclasses.asdict(start))
    return [f"{key}={then[key]!r} (this run: {now[key]!r})" for key in now
            if key.startswith(INIT_KEYS) and key in then and now[key] != then[key]]


def check_init(cfg: TrainConfig) -> None:
    """``init`` is checked like a resume: the run it names must be finished (its summary.json complete
    at its target) and be the run this one expects to start from (INIT_KEYS); RunFolderError in one
    line naming what differs otherwise. Reads only."""
    init = Path(cfg.init)
    where = f"init={cfg.init!r}"
    summary = read_summary(init)
    if summary is None or not summary.get("complete") or summary.get("games") != summary.get("games_target", summary.get("games")):
        recorded = recorded_identity(init)[0] or {}
        try:
            played = checkpoint.played(init / CHECKPOINT) if (init / CHECKPOINT).exists() else 0
        except checkpoint.CheckpointError:
            played = 0  # damaged: unfinished all the same
        target = recorded.get("games")
        of = f" of its {target}" if target else ""
        raise RunFolderError(
            f"{where} is not a finished run ({played}{of} games played, no complete summary.json): "
            "finish it first (rerun its scrl train command), or name a finished run"
        )
    recorded, source = recorded_identity(init)
    if recorded is None:
        return  # nothing recorded of what it is: its networks are checked when they are loaded
    expected = {key: value for key, value in identity(cfg, init).items() if key.split(".")[0] in IDENTITY_KEYS}
    scenario = _init_scenario(init)
    expected["scenario"] = scenario if scenario is not None else recorded.get("scenario")
    now = {k: v for k, v in _flat(expected).items() if k == "scenario" or k.startswith(INIT_KEYS)}
    then = _flat(recorded)
    diff = [f"{key}={then[key]!r} (this run: {now[key]!r})" for key in now if key in then and now[key] != then[key]]
    if diff:
        raise RunFolderError(
            f"{where} is another run than this one starts from ({source}): {'; '.join(diff)}; "
            "give this run its settings, or name a run made with them"
        )


def check_run(cfg: TrainConfig, run_dir: Path) -> RunState:
    """What ``train(cfg, run_dir)`` would do with the folder: start, resume or nothing (complete);
    RunFolderError (one line, nothing written) when the folder and the command disagree or the
    folder is damaged. Reads only."""

    run_dir = Path(run_dir)
    where = f"run folder '{run_dir}'"
    if not run_dir.exists():
        return RunState("new", 0)
    check_not_in_use(run_dir)  # first: a folder being written may look half-done
    recorded, source = recorded_identity(run_dir)
    if recorded is not None:
        diff = differences(recorded, identity(cfg, run_dir))
        if diff:
            raise RunFolderError(
                f"{where} holds another run ({source}): {'; '.join(diff)}; use its settings, or another runs= or seed="
            )
    summary = read_summary(run_dir)
    csv = games_file(run_dir)  # games.csv, or a published run's games.csv.gz
    damaged = f"{where} is damaged, nothing was changed:"
    if (run_dir / CHECKPOINT).exists():
        try:
            played = checkpoint.played(run_dir / CHECKPOINT)
        except checkpoint.CheckpointError as e:
            raise RunFolderError(f"{damaged} {e}") from None
        if not csv.exists():
            raise RunFolderError(f"{damaged} games.csv is missing but the checkpoint is at game {played}")
        state, problem = scan_csv(csv, played)
        if played and not state.header:
            raise RunFolderError(f"{damaged} games.csv does not start with its header ({','.join(COLUMNS[:3])},...)")
        if state.rows < played:
            raise RunFolderError(
                f"{damaged} games.csv holds {state.rows} whole games but the checkpoint is at game {played}"
            )
        if problem:
            raise RunFolderError(f"{damaged} games.csv {problem}")
        if summary is not None and (summary.get("games") != played or state.rows != played or state.torn):
            raise RunFolderError(
                f"{damaged} summary.json says {summary.get('games')} games, the checkpoint {played}, "
                f"games.csv {state.rows}{' and a torn row' if state.torn else ''}"
            )
        has_checkpoint = True
    else:
        state = scan_csv(csv, 0)[0] if csv.exists() else CsvState(0, False, True)
        has_checkpoint = False
        played = 0
        if summary is not None and summary.get("complete") and summary.get("games") == state.rows and not state.torn:
            played = state.rows  # a published run: its games and summary, no checkpoint
            if scan_csv(csv, played)[1]:
                raise RunFolderError(f"{damaged} games.csv {scan_csv(csv, played)[1]}")
        elif state.rows or state.torn or summary is not None:
            raise RunFolderError(
                f"{damaged} games.csv holds {state.rows} games but there is no checkpoint "
                f"({CHECKPOINT.as_posix()}) they belong to"
            )
    if cfg.games < played:
        raise RunFolderError(
            f"games={cfg.games} is fewer than the {played} games {where} has played; "
            f"give games={played} or more (or another runs= or seed=)"
        )
    if summary is not None and summary.get("complete") and played == cfg.games:
        return RunState("complete", played)
    if not has_checkpoint and played:
        raise RunFolderError(
            f"{where} has {played} finished games but no checkpoint ({CHECKPOINT.as_posix()}) to go on "
            f"from to games={cfg.games} (published runs keep only their final weights)"
        )
    return RunState("resume" if played else "new", played)
