"""Scenarios: how many units a side, the arena, and the start formation.

``3v3``, ``6v6`` or any ``NvM`` up to ``MAX_SIDE`` a side (marines), or two armies of any playable
types (``3marine+1zealot_vs_6zergling``: sim/settings.py parse_armies). Teams start on opposite sides of the
arena, facing each other, blue on the left, in one of three formations (``formation=``,
sim/settings.py FORMATIONS):

- ``placed`` (the default): each side's units are created one after another at the side's start
  point and placed as the engine places units a map trigger creates (``trigger_create_unit``,
  ``find_unit_placement``: sim/placement.py), a clump around the point. The paper does not say how
  its units start; a map's trigger is how a scenario map starts them. The point is shifted by a
  seeded whole number of pixels in [-jitter, jitter] in x and y (the placement is on the engine's
  8-pixel grid, so the shift changes the clump's shape); with ``mirror`` red is blue's exact mirror
  image. Without it each side is placed by the rule around its own point, red's in the mirrored
  arena: the engine's search order makes a clump lean towards +x, and placed as they stand blue's
  would lean towards red and red's away, a bias of its own (focus_fire against itself won 0.66 of
  2000 3v3 games as blue); mirrored, each clump leans the same way relative to its enemy.
- ``line``: columns of up to ``COLUMN_UNITS`` (8) units, ``ROW_SPACING`` apart, each unit jittered
  by uniform(-jitter, +jitter) (so 6v6 is one line of 6 a side, all in range at once): the start of
  run identity formats 1 and 2, kept so that their runs reproduce.
- ``columns``: the same with columns of 2, a deeper start (for the ablations).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    BULLET_TARGET,
    HP,
    HX,
    HY,
    LIST_RANK,
    N_FIELDS,
    ORDER_TARGET,
    RED,
    SEEN_TARGET,
    SHIELDS,
    SHOT_TARGET,
    TEAM,
    TYPE,
    VEL_X,
    VEL_Y,
    X,
    Y,
)
from starcraft_rl.sim.jit import kernel
from starcraft_rl.sim.placement import place_around
from starcraft_rl.sim.rng import randint, uniform
from starcraft_rl.sim.settings import (
    FORMATION,
    FORMATIONS,
    MAX_SIDE,
    TIMINGS,
    UNIT_NAMES,
    Game,
    GameSettings,
    ScenarioError,
    check_rules,
    parse_armies,
    parse_sides,
    scenario_name,
)
from starcraft_rl.sim.units import (
    ACCEL,
    BOX_DOWN,
    BOX_LEFT,
    BOX_RIGHT,
    BOX_UP,
    HP_MAX,
    SHIELDS_MAX,
    unit_table,
)

__all__ = ["MAX_SIDE", "Scenario", "ScenarioError", "arena_of", "game_of", "make_scenario", "parse_sides",
           "reset_battle", "scenario_array", "shuffle_unit_list"]

COLUMN_UNITS = 8  # a formation=line column holds at most this many units
DEEP_COLUMN_UNITS = 2  # a formation=columns column
PLACED_PITCH = 24.0  # px between neighbours of a placed clump (marines: sim/placement.py)
FORMATION_PLACED, FORMATION_COLUMNS = (FORMATIONS.index(f) for f in ("placed", "columns"))
ROW_SPACING = 32.0  # px between centres within a column (boxes are 20 px tall)
COLUMN_SPACING = 28.0  # px between columns (boxes are 17 px wide)
BOX_W, BOX_H = 17.0, 20.0  # the largest unit box; starts must not overlap even with full jitter


@dataclass(frozen=True)
class Scenario:
    """A battle set-up. Sizes in pixels; defaults are ours (the paper does not give its map)."""

    n_blue: int
    n_red: int
    width: float
    height: float
    start_gap: float = 320.0
    """px between the two front lines' centres: about 3 s of walking before weapons reach (ours)"""
    jitter: float = 5.0
    """px: each unit's start is shifted by uniform(-jitter, +jitter) in x and y"""
    mirror: bool = False
    """if true, red's start is blue's mirrored (same jitter), for unbiased mirror matches"""
    formation: str = FORMATION
    """sim/settings.py FORMATIONS (module docstring)"""
    types: tuple[str, ...] = ()
    """each unit row's type name, blue's then red's (``type_names``); () for marines only"""

    @property
    def n_units(self) -> int:
        return self.n_blue + self.n_red

    @property
    def type_names(self) -> tuple[str, ...]:
        """Each unit row's type, blue's rows first."""
        return self.types or ("marine",) * self.n_units

    @property
    def name(self) -> str:
        names = self.type_names
        return scenario_name(names[: self.n_blue], names[self.n_blue:])

    @property
    def table_types(self) -> tuple[str, ...]:
        """The unit table's rows (type id i is row i): ``table_types``."""
        return table_types(self.type_names)


def table_types(names: tuple[str, ...]) -> tuple[str, ...]:
    """The unit table's rows for units of these types: the types present, in UNIT_NAMES' order, so a
    marine is type 0 wherever it plays and a marines-only game's table is the one it always was."""
    present = set(names)
    return tuple(t for t in UNIT_NAMES if t in present)


def _column_units(formation: str) -> int:
    return DEEP_COLUMN_UNITS if formation == "columns" else COLUMN_UNITS


def make_scenario(name: str, width: float = 0.0, height: float = 0.0, start_gap: float = 320.0,
                  jitter: float = 5.0, mirror: bool = False, formation: str = FORMATION) -> Scenario:
    """The scenario ``name`` (``NvM`` or two armies); width/height 0 means: sized to fit the formations
    with room to move."""
    blue, red = parse_armies(name)
    n_blue, n_red = len(blue), len(red)
    if formation not in FORMATIONS:
        raise ScenarioError(f"formation={formation!r}: use one of {', '.join(FORMATIONS)}")
    check_rules(name, None, formation)
    types = () if set(blue) | set(red) == {"marine"} else blue + red
    max_jitter = min(ROW_SPACING - BOX_H, COLUMN_SPACING - BOX_W) / 2.0
    if not 0.0 <= jitter <= max_jitter:
        raise ScenarioError(f"jitter={jitter}: must lie in [0, {max_jitter}] px so that start boxes never overlap")
    if start_gap < 2 * BOX_W:
        raise ScenarioError(f"start_gap={start_gap}: must be at least {2 * BOX_W} px")
    n_max = max(n_blue, n_red)
    if formation == "placed":  # a clump about sqrt(n) neighbours across (sim/placement.py)
        table = unit_table(table_types(blue + red))
        widest = max((table[:, BOX_LEFT] + table[:, BOX_RIGHT] + 1.0).max(), (table[:, BOX_UP] + table[:, BOX_DOWN] + 1.0).max())
        pitch = max(PLACED_PITCH, float(widest) + 4.0)  # marines (17 x 20 px): PLACED_PITCH, as it always was
        extent = (math.ceil(math.sqrt(n_max)) + 1) * pitch
        if width <= 0:
            width = float(start_gap + extent + 2 * 200.0)
        if height <= 0:
            height = float(max(480.0, 2 * extent + 320.0))
    else:
        per_column = _column_units(formation)
        cols = math.ceil(n_max / per_column)
        rows = min(n_max, per_column)
        if width <= 0:
            width = float(start_gap + 2 * (cols - 1) * COLUMN_SPACING + 2 * 200.0)
        if height <= 0:
            height = float(max(480.0, rows * ROW_SPACING + 320.0))
    return Scenario(n_blue, n_red, float(width), float(height), float(start_gap), float(jitter), bool(mirror),
                    formation, types)


# columns of the scenario array
SC_N_BLUE, SC_N_RED, SC_WIDTH, SC_HEIGHT, SC_START_GAP, SC_JITTER, SC_MIRROR, SC_FORMATION, SC_TYPES = range(9)


def scenario_array(s: Scenario) -> np.ndarray:
    """The numbers the compiled loops need, in the columns SC_*: n_blue, n_red, width, height,
    start_gap, jitter, mirror (1.0 or 0.0), formation (FORMATIONS index), then from SC_TYPES each
    unit row's type id (its row of the unit table, ``Scenario.table_types``)."""
    ids = [float(s.table_types.index(t)) for t in s.type_names]
    return np.array([s.n_blue, s.n_red, s.width, s.height, s.start_gap, s.jitter, float(s.mirror),
                     float(FORMATIONS.index(s.formation))] + ids)


def arena_of(settings: GameSettings) -> Scenario:
    """The arena and formation of a game's settings (sim/settings.py)."""
    return make_scenario(settings.scenario, mirror=settings.mirror, formation=settings.formation)


def game_of(settings: GameSettings) -> Game:
    """A game's settings as the compiled loops read them: scenario array, unit table, time limit,
    latency, timing."""
    scn = arena_of(settings)
    return Game(scenario_array(scn), unit_table(scn.table_types), int(settings.time_limit), int(settings.latency),
                TIMINGS.index(settings.timing))


@kernel
def _slot(k: int, n: int, per_column: int):
    """Offset (back, down) of formation slot k of n: columns of ``per_column``, centred vertically."""
    col = k // per_column
    in_col = min(n - col * per_column, per_column)
    row = k - col * per_column
    return col * COLUMN_SPACING, (row - (in_col - 1) / 2.0) * ROW_SPACING


@kernel
def reset_battle(u, sc, table, rng) -> None:
    """Fill ``u`` (n_blue + n_red rows) with the start of a game of scenario array ``sc``."""
    n_blue, n_red = int(sc[SC_N_BLUE]), int(sc[SC_N_RED])
    width, height, gap, jitter = sc[SC_WIDTH], sc[SC_HEIGHT], sc[SC_START_GAP], sc[SC_JITTER]
    mirror = sc[SC_MIRROR] > 0.5
    formation = int(sc[SC_FORMATION])
    cx, cy = width / 2.0, height / 2.0
    for i in range(n_blue + n_red):
        for k in range(N_FIELDS):
            u[i, k] = 0.0
        u[i, SHOT_TARGET] = -1.0
        u[i, BULLET_TARGET] = -1.0
        u[i, ORDER_TARGET] = -1.0
        u[i, SEEN_TARGET] = -1.0
        t = int(sc[SC_TYPES + i])
        u[i, TYPE] = t
        u[i, HP] = table[t, HP_MAX]
        u[i, SHIELDS] = table[t, SHIELDS_MAX]
        u[i, ALIVE] = 1.0
        u[i, TEAM] = BLUE if i < n_blue else RED
        u[i, HX], u[i, HY] = (1.0, 0.0) if i < n_blue else (-1.0, 0.0)
        if table[t, ACCEL] > 0.0:  # a flingy mover's velocity starts along its heading
            u[i, VEL_X], u[i, VEL_Y] = u[i, HX], u[i, HY]
    if formation == FORMATION_PLACED:
        _place_sides(u, n_blue, n_red, cx, cy, gap, jitter, mirror, table, width, height, rng)
        return
    per_column = DEEP_COLUMN_UNITS if formation == FORMATION_COLUMNS else COLUMN_UNITS
    for k in range(n_blue):
        back, down = _slot(k, n_blue, per_column)
        jx = (2.0 * uniform(rng) - 1.0) * jitter
        jy = (2.0 * uniform(rng) - 1.0) * jitter
        u[k, X] = cx - gap / 2.0 - back + jx
        u[k, Y] = cy + down + jy
        if mirror and k < n_red:
            r = n_blue + k
            u[r, X] = width - 1.0 - u[k, X]
            u[r, Y] = u[k, Y]
    for k in range(n_red):
        r = n_blue + k
        if mirror and k < n_blue:
            continue
        back, down = _slot(k, n_red, per_column)
        jx = (2.0 * uniform(rng) - 1.0) * jitter
        jy = (2.0 * uniform(rng) - 1.0) * jitter
        u[r, X] = cx + gap / 2.0 + back + jx
        u[r, Y] = cy + down + jy


@kernel
def _shift(rng, jitter: float) -> float:
    """A seeded whole number of pixels in [-floor(jitter), floor(jitter)]."""
    j = math.floor(jitter)
    return float(min(math.floor(uniform(rng) * (2 * j + 1)), 2 * j) - j)


@kernel
def _place_sides(u, n_blue: int, n_red: int, cx: float, cy: float, gap: float, jitter: float, mirror: bool,
                 table, width: float, height: float, rng) -> None:
    """formation=placed (module docstring): each side around its start point, gap apart; with
    ``mirror`` and no more red units than blue, red is blue's mirror image."""
    mirrored = mirror and n_red <= n_blue
    px = math.floor(cx - gap / 2.0) + _shift(rng, jitter)
    py = math.floor(cy) + _shift(rng, jitter)
    if not place_around(u, 0, n_blue, px, py, table, width, height):
        raise ValueError("formation=placed: a unit found no place in the arena")
    if mirrored:
        for k in range(n_red):
            u[n_blue + k, X] = width - 1.0 - u[k, X]
            u[n_blue + k, Y] = u[k, Y]
        return
    # red is placed by the rule in the mirrored arena (its point on the left, as blue's), then
    # mirrored back: the engine's clump leans towards +x, so placed as it stands blue's clump would
    # lean towards the enemy and red's away (focus_fire against itself won 0.66 of 2000 3v3 games
    # as blue that way, 0.47 at 6v6)
    px = math.floor(cx + gap / 2.0) + _shift(rng, jitter)
    py = math.floor(cy) + _shift(rng, jitter)
    if not place_around(u, n_blue, n_red, width - 1.0 - px, py, table, width, height):
        raise ValueError("formation=placed: a unit found no place in the arena")
    for k in range(n_red):
        u[n_blue + k, X] = width - 1.0 - u[n_blue + k, X]


@kernel
def shuffle_unit_list(u, rng) -> None:
    """``timing=engine``: the units' places in the engine's unit list (``LIST_RANK``,
    rules.restagger), a seeded shuffle (Fisher-Yates), drawn after the formation (sim/game.py
    start_game)."""
    n = u.shape[0]
    for i in range(n):
        u[i, LIST_RANK] = i
    for i in range(n - 1, 0, -1):
        k = randint(rng, i + 1)
        r = u[i, LIST_RANK]
        u[i, LIST_RANK] = u[k, LIST_RANK]
        u[k, LIST_RANK] = r
