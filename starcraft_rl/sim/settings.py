"""A game's settings: each default written once, and the one bundle every loop reads.

``GameSettings`` (scenario, formation, mirror, time limit, command latency, timing) is built once from a command's
config (config.py: each command's ``game_settings()``) and handed to every loop: the scripted loop
(sim/game.py), the agent's controller (agent/controller.py), evaluation, replays, ``inspect``, the
environments and the benchmarks. The compiled code reads its ``Game`` (the scenario array, the unit
table, the time limit and the latency as numba takes them), which sim/scenarios.py's ``game_of``
builds from the settings, and ``arena_of`` the arena and formation.

This module imports nothing of the package, and no numba, so that config.py can take the defaults
and bounds from it without compiling anything.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

TIME_LIMIT = 2400
"""frames before a game is stopped, a draw: 100 game seconds at Fastest (ours; the paper plays until
a side is gone, and no game of its experiments needs that long)"""
MAX_TIME_LIMIT = 86_400
"""frames of one game at most: an hour of game time at Fastest"""
LATENCY = 2
"""frames before a commanded order takes effect: BWAPI's ``Latency::SinglePlayer`` (bwapi
``BWAPILIB/include/BWAPI/Latency.h``: ``SinglePlayer = 2``), the latency of the paper's single-player
games (sim/latency.py); 0 turns it off"""
MAX_LATENCY = 24
"""frames (one game second): far above any BWAPI setting (LanLow 5 ... BattlenetHigh 6, in turns of
2 frames: at most 12 frames at the fastest speed)"""
FRAMES_PER_SECOND = 23.81
"""Brood War at Fastest: 42 ms a frame (../shared/reference)"""
MAX_SIDE = 64
"""units a side at most"""
TIMINGS = ("frame", "engine")
"""how a unit's order acts (sim/rules.py): ``engine``, the engine's order timer, committed shots and
chases to a remembered point (run identity format 3); ``frame``, the rules of formats 1 and 2
(an attack starts on any frame, a target leaving range cancels it, a chase walks to where the
target is); the index is the compiled code's ``rules.TIMING_*``"""
TIMING = "engine"
FORMATIONS = ("line", "placed", "columns")
"""how each side starts (sim/scenarios.py): ``placed``, around the side's start point as the engine
places units a map trigger creates (sim/placement.py); ``line``, the formats 1 and 2 start, columns
of up to 8 facing the enemy (so 6v6 is one line of 6 a side); ``columns``, the same with columns of
2 (a deeper start, for the ablations); the index is the scenario array's SC_FORMATION"""
FORMATION = "placed"
UNIT_NAMES = ("marine", "firebat", "vulture", "zergling", "hydralisk", "zealot", "dragoon")
"""Brood War's ground combat units (sim/units.py COMBAT), in the order a scenario name lists them"""
PLAYABLE = UNIT_NAMES
"""the types the tick plays (sim/units.py UNIT_TYPES, which asserts the two agree): all of them"""
_NOT_YET: dict[str, str] = {}
"""a type of UNIT_NAMES the tick cannot play yet, and the rule it lacks (none now)"""
_NVM = re.compile(r"^(\d+)v(\d+)$")
_GROUP = re.compile(r"^(\d+)([a-z]+)$")


class ScenarioError(ValueError):
    pass


def _army(name: str, side: str) -> tuple[str, ...]:
    """One side of an army scenario name, ``3marine+1zealot``: its units' type names, row by row."""
    types: list[str] = []
    last = -1
    for group in side.split("+"):
        m = _GROUP.match(group)
        if not m:
            raise ScenarioError(f"scenario '{name}': '{group}' is not a count and a unit name (e.g. 3zergling)")
        count, unit = int(m.group(1)), m.group(2)
        if unit not in UNIT_NAMES:
            raise ScenarioError(f"scenario '{name}': unknown unit '{unit}'; units: {', '.join(PLAYABLE)}")
        if unit not in PLAYABLE:
            raise ScenarioError(f"scenario '{name}': the {unit} does not play yet (the tick lacks {_NOT_YET[unit]}); "
                                f"units: {', '.join(PLAYABLE)}")
        if count < 1 or group != f"{count}{unit}":
            raise ScenarioError(f"scenario '{name}': '{group}' needs a count of 1 or more, written without "
                                f"leading zeros")
        if UNIT_NAMES.index(unit) <= last:
            raise ScenarioError(f"scenario '{name}': list each unit once, in the order {', '.join(PLAYABLE)}")
        last = UNIT_NAMES.index(unit)
        types += [unit] * count
    if len(types) > MAX_SIDE:
        raise ScenarioError(f"scenario '{name}': each side needs 1 to {MAX_SIDE} units, got {len(types)}")
    return tuple(types)


def parse_armies(name: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The unit types of each side, row by row, of a scenario name: ``NvM`` (marines, ``3v3``) or
    an army of each side, the counts and unit names joined by ``+`` and the sides by ``_vs_``
    (``3marine+1zealot_vs_6zergling``), each unit once and in ``UNIT_NAMES``' order. One spelling a
    scenario (it names the run folder): a marines-only army is written ``NvM``. Raises
    ScenarioError naming the value and what is allowed."""
    text = str(name)
    m = _NVM.match(text)
    if m:
        n_blue, n_red = int(m.group(1)), int(m.group(2))
        for n in (n_blue, n_red):
            if not 1 <= n <= MAX_SIDE:
                raise ScenarioError(f"scenario '{name}': each side needs 1 to {MAX_SIDE} units, got {n}")
        return ("marine",) * n_blue, ("marine",) * n_red
    sides = text.split("_vs_")
    if len(sides) != 2 or not re.match(r"^\d", text):
        raise ScenarioError(f"unknown scenario '{name}': use NvM (marines, e.g. 3v3, 6v6, 5v6; 1 to {MAX_SIDE} a "
                            f"side) or two armies such as 3marine_vs_4zergling (units: {', '.join(PLAYABLE)})")
    blue, red = _army(text, sides[0]), _army(text, sides[1])
    if set(blue) == set(red) == {"marine"}:
        raise ScenarioError(f"scenario '{name}': write it {len(blue)}v{len(red)} (marines against marines are NvM)")
    return blue, red


def scenario_name(blue: tuple[str, ...], red: tuple[str, ...]) -> str:
    """The one spelling of the scenario with these armies (``parse_armies``' inverse)."""
    if set(blue) == set(red) == {"marine"}:
        return f"{len(blue)}v{len(red)}"

    def side(types):
        return "+".join(f"{types.count(t)}{t}" for t in UNIT_NAMES if t in types)
    return f"{side(blue)}_vs_{side(red)}"


def parse_sides(name: str) -> tuple[int, int]:
    """``"3v3"`` -> (3, 3), ``"3marine_vs_4zergling"`` -> (3, 4): units a side (``parse_armies``)."""
    blue, red = parse_armies(name)
    return len(blue), len(red)


class Game(NamedTuple):
    """A game's settings as the compiled loops read them."""

    sc: np.ndarray  # the scenario array (scenarios.SC_*)
    table: np.ndarray  # the unit table (units.py)
    time_limit: int  # frames
    latency: int  # frames before a commanded order takes effect (sim/latency.py)
    timing: int = TIMINGS.index(TIMING)  # rules.TIMING_FRAME or rules.TIMING_ENGINE: TIMINGS.index(settings.timing)


def check_rules(scenario: str, timing: str | None, formation: str) -> None:
    """A scenario with other units than marines plays under today's rules only: ``timing=engine``
    and ``formation=placed`` (``frame`` and ``line``/``columns`` are kept for the marine runs of
    earlier formats; their numbers are counted for the marine). ``timing`` None: the formation only."""
    blue, red = parse_armies(scenario)
    if set(blue) | set(red) != {"marine"}:
        if timing is not None and timing != "engine":
            raise ScenarioError(f"timing={timing!r}: scenario {scenario} needs timing=engine (timing=frame is the "
                                f"marine rule of run formats 1 and 2)")
        if formation != "placed":
            raise ScenarioError(f"formation={formation!r}: scenario {scenario} needs formation=placed (line and "
                                f"columns are starts for marines)")


@dataclass(frozen=True)
class GameSettings:
    """What fixes a game apart from its seed and its players: one bundle, built once, read by every
    loop (module docstring)."""

    scenario: str
    """``NvM`` or two armies (``parse_armies``; sim/scenarios.py)"""
    mirror: bool = False
    """red starts as blue's mirror image (same jitter)"""
    time_limit: int = TIME_LIMIT
    latency: int = LATENCY
    timing: str = TIMING
    """one of TIMINGS"""
    formation: str = FORMATION
    """one of FORMATIONS"""

    def __post_init__(self) -> None:
        if self.timing not in TIMINGS:
            raise ScenarioError(f"timing={self.timing!r}: use one of {', '.join(TIMINGS)}")
        if self.formation not in FORMATIONS:
            raise ScenarioError(f"formation={self.formation!r}: use one of {', '.join(FORMATIONS)}")
        check_rules(self.scenario, self.timing, self.formation)

    @property
    def sides(self) -> tuple[int, int]:
        return parse_sides(self.scenario)

    @property
    def n_units(self) -> int:
        return sum(self.sides)

    def described(self) -> str:
        """``3v3, placed start, engine timing, time limit 2400 frames, latency 2 frames`` (and
        ``mirrored starts``)."""
        mirror = ", mirrored starts" if self.mirror else ""
        return (f"{self.scenario}, {self.formation} start{mirror}, {self.timing} timing, time limit "
                f"{self.time_limit} frames, latency {self.latency} frames")
