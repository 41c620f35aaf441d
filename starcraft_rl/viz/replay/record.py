"""Recording one game frame by frame, and the recording's file format.

A recording holds the battle matrix of every frame (battle.py columns, orders included: the action
each unit chose) and the event matrix of every frame (shots, hits, deaths), frame 0 being the start
before anyone acts and frame f the state after the f-th tick. On disk it is one compressed ``.npz``:

    header   JSON text: format, package version, scenario (name, arena size, start gap, jitter,
             mirror), seed, game, players, time limit, the agent settings (for vision grids),
             column names of both matrices, frames
    battle   float64 (frames + 1, units, N_FIELDS)
    events   float64 (frames + 1, units, N_EVENTS)
    result   float64 (N_RESULTS,): the game's result row (battle.R_*)

Both kinds of game are played by the loops that play every other game, with a record buffer
(``sim.game.Record``): a scripted game by the simulator's own (``sim.game.record_scripted_game``), a
trained run's by the agent's (``agent.controller.play_agent_game``). ``events_from_battle`` rebuilds
the events from consecutive battle matrices (a test holds it to the simulator's own).
"""

from __future__ import annotations

import dataclasses
import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from starcraft_rl import __version__, interrupt
from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import AgentConfig
from starcraft_rl.learn.exploration import POLICY_GREEDY
from starcraft_rl.learn.qnet import Weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.registry import SCRIPTS
from starcraft_rl.sim import battle as B
from starcraft_rl.sim.game import new_record, record_scripted_game
from starcraft_rl.sim.rules import land_bullets, regenerate, regenerates
from starcraft_rl.sim.scenarios import Scenario, arena_of, game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import FRAMES_PER_SECOND, GameSettings

FORMAT = 6
"""6: the battle's ``flingy_speed``, ``vel_x`` and ``vel_y`` (the vulture's flingy movement); a format 5
recording (35 fields) is read with them zero. 5: the battle's ``hit_next`` field (the firebat's flames) and ``bullet_x``, ``bullet_y`` and
``bullet_speed`` (the dragoon's flying shot); a format 4 recording (31 fields) is read with them zero. 4: the battle's ``walk_phase`` and ``hits_left`` fields and the header's ``scenario.types``
(other unit types than the marine, issue 26); a format 3 recording (29 fields, marines only) is read
with them zero. 3: the battle's ``shields`` field (issue 26). 2: the battle's fields of ``timing=engine`` (order and
chase timers, chase destination, the order last seen, the unit list's rank) and the header's
``timing`` and ``scenario.formation``. A format 2 recording (28 fields, marines only) is read with no
shields; a format 1 recording (19 fields, made under run format 2's rules: ``timing=frame``,
``formation=line``) with all those fields zero and those rules named."""
FORMATS = (1, 2, 3, 4, 5, 6)
FIELD_NAMES = (
    "x", "y", "hx", "hy", "hp", "alive", "team", "type", "cooldown", "windup", "lock", "order",
    "order_target", "order_x", "order_y", "shot_target", "bullet_target", "bullet_timer", "in_range",
    "order_timer", "move_timer", "dest_x", "dest_y", "seen_order", "seen_target", "seen_x", "seen_y", "list_rank",
    "shields", "walk_phase", "hits_left", "hit_next", "bullet_x", "bullet_y", "bullet_speed",
    "flingy_speed", "vel_x", "vel_y",
)
FORMAT_1_FIELDS = 19
FORMAT_2_FIELDS = 28
FORMAT_3_FIELDS = 29
FORMAT_4_FIELDS = 31
FORMAT_5_FIELDS = 35
EVENT_NAMES = ("dealt", "received", "kills", "shots", "died", "hit_by", "hit_on")
assert len(FIELD_NAMES) == B.N_FIELDS and len(EVENT_NAMES) == B.N_EVENTS


class RecordingError(ValueError):
    """A recording that does not exist, is damaged, or is not one of ours (one-line message)."""


@dataclass
class Recording:
    """One recorded game. ``battle``: (frames + 1, units, N_FIELDS); ``events``: (frames + 1, units,
    N_EVENTS); ``result``: (N_RESULTS,); ``header``: the JSON header as a dict."""

    header: dict
    battle: np.ndarray
    events: np.ndarray
    result: np.ndarray

    @property
    def frames(self) -> int:
        """Ticks played (the recording holds frames + 1 states)."""
        return self.battle.shape[0] - 1

    @property
    def scenario(self) -> Scenario:
        s = self.header["scenario"]
        return Scenario(s["n_blue"], s["n_red"], s["width"], s["height"], s["start_gap"], s["jitter"], s["mirror"],
                        s["formation"], tuple(s.get("types", ())))  # format 1 has formation filled in by load;
        #                                                                    formats 1-3 are marines

    @property
    def timing(self) -> str:
        return str(self.header["timing"])  # likewise

    @property
    def agent(self) -> AgentConfig:
        return AgentConfig(**self.header["agent"])


def _header(scn: Scenario, seed: int, game: int, blue: dict, red: dict, time_limit: int, agent: AgentConfig,
            frames: int, timing: str) -> dict:
    return {
        "format": FORMAT,
        "version": __version__,
        "scenario": {"name": scn.name, "n_blue": scn.n_blue, "n_red": scn.n_red, "width": scn.width,
                     "height": scn.height, "start_gap": scn.start_gap, "jitter": scn.jitter, "mirror": scn.mirror,
                     "formation": scn.formation, "types": list(scn.types)},
        "timing": timing,
        "seed": int(seed),
        "game": int(game),
        "players": {"blue": blue, "red": red},
        "time_limit": int(time_limit),
        "frames_per_second": FRAMES_PER_SECOND,
        "agent": dataclasses.asdict(agent),
        "fields": list(FIELD_NAMES),
        "events": list(EVENT_NAMES),
        "frames": int(frames),
    }


def player_label(player: dict) -> str:
    """``focus_fire`` for a script, ``greedy agent (runs/3v3_nfs/seed0)`` for a run."""
    if player.get("kind") == "run":
        return f"{player.get('policy', 'greedy')} agent ({player.get('run', '?')})"
    return str(player.get("name", "?"))


# --- playing and recording ----------------------------------------------------------------------
def _recording(scn: Scenario, seed: int, game: int, blue: dict, red: dict, settings: GameSettings,
               agent: AgentConfig, rec, result: np.ndarray) -> Recording:
    """The Recording of a game played into Record ``rec`` (its first frames + 1 rows hold it)."""
    frames = int(result[B.R_FRAMES])
    header = _header(scn, seed, game, blue, red, settings.time_limit, agent, frames, settings.timing)
    return Recording(header, rec.battle[: frames + 1].copy(), rec.events[: frames + 1].copy(), result)


def record_scripted(settings: GameSettings, blue: str, red: str, seed: int, game: int,
                    agent: AgentConfig | None = None) -> Recording:
    """Play game ``game`` of ``seed`` between two scripts in the games of ``settings``, recording
    every frame: the simulator's own loop (``sim.game.record_scripted_game``), so it is the game
    ``scrl duel`` plays."""
    for key, name in (("blue", blue), ("red", red)):
        if name not in SCRIPTS:
            raise ValueError(f"{key}={name!r} is not one of {', '.join(SCRIPTS)}")
    scn = arena_of(settings)
    rec = new_record(settings.time_limit + 1, scn.n_units)
    with interrupt.deferred():  # Ctrl-C: after the compiled game
        result = record_scripted_game(seed, game, game_of(settings), script_index(blue), script_index(red), rec)
    return _recording(scn, seed, game, {"kind": "script", "name": blue}, {"kind": "script", "name": red},
                      settings, agent or AgentConfig(), rec, result)


def record_agent(weights, agent: AgentConfig, settings: GameSettings, red: str, seed: int, game: int,
                 run_label: str = "") -> Recording:
    """Play game ``game`` of ``seed`` with the networks ``weights`` as blue (greedy policy, no
    learning) against the script ``red`` in the games of ``settings``, recording every frame: the
    agent's own loop (``agent.controller.play_agent_game``), so it is the game ``scrl evaluate``
    plays."""
    if red not in SCRIPTS:
        raise ValueError(f"red={red!r} is not one of {', '.join(SCRIPTS)}")
    scn = arena_of(settings)
    if max(scn.n_blue, scn.n_red) > agent.max_units:
        raise ValueError(f"scenario '{scn.name}' needs more unit slots than the run's networks have "
                         f"({agent.max_units} a side)")
    ap = agent_params(agent)
    weights = Weights(*weights)
    if ap.input_size != weights.w1.shape[1]:
        raise ValueError(f"the networks have {weights.w1.shape[1]} inputs; the run's agent settings need "
                         f"{ap.input_size}")
    setup = make_setup(game_of(settings), ap, script_index(red))
    rec = new_record(settings.time_limit + 1, scn.n_units)
    result = np.zeros(B.N_RESULTS)
    with interrupt.deferred():  # Ctrl-C: after the compiled game (starcraft_rl/interrupt.py)
        play_agent_game(seed, game, setup, weights, new_store(16, 16), POLICY_GREEDY, 1.0, False, result, rec)
    blue = {"kind": "run", "run": run_label, "policy": "greedy"}
    return _recording(scn, seed, game, blue, {"kind": "script", "name": red}, settings, agent, rec, result)


def events_from_battle(battle: np.ndarray, table: np.ndarray) -> np.ndarray:
    """The event matrices (frames + 1, units, N_EVENTS) of a game, rebuilt from its battle matrices.

    A shot fired in frame f leaves a bullet at f's end where none was left after f's landing; the bullets of frame
    f land as the tick lands them: the simulator's own ``rules.land_bullets`` on a copy of frame
    f - 1, after that frame's regeneration (``rules.regenerate``), so hits, damage and kills are the
    tick's. (A test holds the whole to the simulator's recorded events.)
    """
    n_frames, n, _ = battle.shape
    ev = np.zeros((n_frames, n, B.N_EVENTS))
    ev[:, :, B.HIT_BY] = -1.0
    ev[:, :, B.HIT_ON] = -1.0
    regen = regenerates(table)
    for f in range(1, n_frames):
        prev, now, e = battle[f - 1], battle[f], ev[f]
        u = prev.copy()
        if regen:
            regenerate(u, table)
        land_bullets(u, e, table)
        # a unit with a bullet whose last one (if any) landed in this frame's landing has just fired
        e[:, B.SHOTS] = (now[:, B.BULLET_TARGET] >= 0) & (u[:, B.BULLET_TARGET] < 0)
        e[:, B.DIED] = (prev[:, B.ALIVE] == 1.0) & (now[:, B.ALIVE] == 0.0)
    return ev


# --- the file -----------------------------------------------------------------------------------
def save(rec: Recording, path: str | Path) -> Path:
    """Write ``rec`` to ``path`` (compressed .npz; the suffix is added if missing)."""
    path = Path(path)
    if path.suffix != ".npz":
        path = path.with_name(path.name + ".npz")
    path.parent.mkdir(parents=True, exist_ok=True)
    header = dict(rec.header, frames=rec.frames)
    # a KeyboardInterrupt inside numpy's zip writer turns into its ValueError ("Can't close the ZIP
    # file while there is an open writing handle"): the write (a fraction of a second) finishes first
    with interrupt.deferred():
        np.savez_compressed(path, header=np.array(json.dumps(header)), battle=rec.battle, events=rec.events,
                            result=rec.result)
    return path


def load(path: str | Path) -> Recording:
    """The recording in ``path``; RecordingError (one line) if it is missing, damaged or not ours."""
    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"recording '{path}' does not exist")
    bad = f"recording '{path}' is damaged or not a starcraft_rl replay recording"
    try:
        with np.load(path, allow_pickle=False) as z:
            header = json.loads(str(z["header"][()]))
            battle, events, result = z["battle"], z["events"], z["result"]
    except (zipfile.BadZipFile, OSError, ValueError, KeyError, EOFError, zipfile.LargeZipFile) as e:
        raise RecordingError(f"{bad} ({type(e).__name__})") from None
    if not isinstance(header, dict) or header.get("format") not in FORMATS:
        raise RecordingError(f"{bad} (not format {' or '.join(map(str, FORMATS))})")
    if header["format"] == 1 and battle.ndim == 3 and battle.shape[2] == FORMAT_1_FIELDS:
        # made under run format 2's rules; the fields that came later are zero (FORMAT)
        battle = np.concatenate([battle, np.zeros(battle.shape[:2] + (B.N_FIELDS - FORMAT_1_FIELDS,))], axis=2)
        header = {**header, "timing": "frame", "fields": list(FIELD_NAMES),
                  "scenario": {**header.get("scenario", {}), "formation": "line"}}
    elif battle.ndim == 3 and battle.shape[2] == {2: FORMAT_2_FIELDS, 3: FORMAT_3_FIELDS, 4: FORMAT_4_FIELDS,
                                                            5: FORMAT_5_FIELDS}.get(header["format"]):
        # formats 2 and 3, marines only: no shields, walk phase or hits to come; format 4: no firebat or
        # dragoon; format 5: no vulture (FORMAT)
        battle = np.concatenate([battle, np.zeros(battle.shape[:2] + (B.N_FIELDS - battle.shape[2],))], axis=2)
        header = {**header, "fields": list(FIELD_NAMES)}
    try:
        s = header["scenario"]
        n = int(s["n_blue"]) + int(s["n_red"])
        frames = int(header["frames"])
        AgentConfig(**header["agent"])
    except (KeyError, TypeError, ValueError) as e:
        raise RecordingError(f"{bad} (header: {type(e).__name__} {e})") from None
    if (battle.shape != (frames + 1, n, B.N_FIELDS) or events.shape != (frames + 1, n, B.N_EVENTS)
            or result.shape != (B.N_RESULTS,)):
        raise RecordingError(f"{bad} (arrays do not match the header: {frames + 1} frames of {n} units)")
    return Recording(header, battle, events, result)
