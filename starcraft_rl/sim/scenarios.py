"""Scenarios: how many units a side, the arena, and the start formation.

``3v3``, ``6v6`` or any ``NvM`` up to ``MAX_SIDE`` a side. Teams start in formation on opposite
sides of the arena, facing each other, with seeded jitter; blue on the left.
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
    N_FIELDS,
    ORDER_TARGET,
    RED,
    SHOT_TARGET,
    TEAM,
    TYPE,
    X,
    Y,
)
from starcraft_rl.sim.jit import kernel
from starcraft_rl.sim.rng import uniform
from starcraft_rl.sim.settings import MAX_SIDE, Game, GameSettings, ScenarioError, parse_sides
from starcraft_rl.sim.units import HP_MAX, unit_table

__all__ = ["MAX_SIDE", "Scenario", "ScenarioError", "arena_of", "game_of", "make_scenario", "parse_sides",
           "reset_battle", "scenario_array"]

COLUMN_UNITS = 8  # a formation column holds at most this many units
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

    @property
    def n_units(self) -> int:
        return self.n_blue + self.n_red

    @property
    def name(self) -> str:
        return f"{self.n_blue}v{self.n_red}"


def make_scenario(name: str, width: float = 0.0, height: float = 0.0, start_gap: float = 320.0,
                  jitter: float = 5.0, mirror: bool = False) -> Scenario:
    """The scenario ``NvM``; width/height 0 means: sized to fit the formations with room to move."""
    n_blue, n_red = parse_sides(name)
    max_jitter = min(ROW_SPACING - BOX_H, COLUMN_SPACING - BOX_W) / 2.0
    if not 0.0 <= jitter <= max_jitter:
        raise ScenarioError(f"jitter={jitter}: must lie in [0, {max_jitter}] px so that start boxes never overlap")
    if start_gap < 2 * BOX_W:
        raise ScenarioError(f"start_gap={start_gap}: must be at least {2 * BOX_W} px")
    n_max = max(n_blue, n_red)
    cols = math.ceil(n_max / COLUMN_UNITS)
    rows = min(n_max, COLUMN_UNITS)
    if width <= 0:
        width = float(start_gap + 2 * (cols - 1) * COLUMN_SPACING + 2 * 200.0)
    if height <= 0:
        height = float(max(480.0, rows * ROW_SPACING + 320.0))
    return Scenario(n_blue, n_red, float(width), float(height), float(start_gap), float(jitter), bool(mirror))


# columns of the scenario array
SC_N_BLUE, SC_N_RED, SC_WIDTH, SC_HEIGHT, SC_START_GAP, SC_JITTER, SC_MIRROR = range(7)


def scenario_array(s: Scenario) -> np.ndarray:
    """The numbers the compiled loops need, in the columns SC_*: n_blue, n_red, width, height,
    start_gap, jitter, mirror (1.0 or 0.0)."""
    return np.array([s.n_blue, s.n_red, s.width, s.height, s.start_gap, s.jitter, float(s.mirror)])


def arena_of(settings: GameSettings) -> Scenario:
    """The arena and formation of a game's settings (sim/settings.py)."""
    return make_scenario(settings.scenario, mirror=settings.mirror)


def game_of(settings: GameSettings) -> Game:
    """A game's settings as the compiled loops read them: scenario array, unit table, time limit,
    latency."""
    return Game(scenario_array(arena_of(settings)), unit_table(), int(settings.time_limit), int(settings.latency))


@kernel
def _slot(k: int, n: int):
    """Offset (back, down) of formation slot k of n: columns of COLUMN_UNITS, centred vertically."""
    col = k // COLUMN_UNITS
    in_col = min(n - col * COLUMN_UNITS, COLUMN_UNITS)
    row = k - col * COLUMN_UNITS
    return col * COLUMN_SPACING, (row - (in_col - 1) / 2.0) * ROW_SPACING


@kernel
def reset_battle(u, sc, table, rng) -> None:
    """Fill ``u`` (n_blue + n_red rows) with the start of a game of scenario array ``sc``."""
    n_blue, n_red = int(sc[SC_N_BLUE]), int(sc[SC_N_RED])
    width, height, gap, jitter = sc[SC_WIDTH], sc[SC_HEIGHT], sc[SC_START_GAP], sc[SC_JITTER]
    mirror = sc[SC_MIRROR] > 0.5
    cx, cy = width / 2.0, height / 2.0
    for i in range(n_blue + n_red):
        for k in range(N_FIELDS):
            u[i, k] = 0.0
        u[i, SHOT_TARGET] = -1.0
        u[i, BULLET_TARGET] = -1.0
        u[i, ORDER_TARGET] = -1.0
        u[i, TYPE] = 0.0
        u[i, HP] = table[0, HP_MAX]
        u[i, ALIVE] = 1.0
    for k in range(n_blue):
        back, down = _slot(k, n_blue)
        jx = (2.0 * uniform(rng) - 1.0) * jitter
        jy = (2.0 * uniform(rng) - 1.0) * jitter
        u[k, X] = cx - gap / 2.0 - back + jx
        u[k, Y] = cy + down + jy
        u[k, TEAM] = BLUE
        u[k, HX], u[k, HY] = 1.0, 0.0
        if mirror and k < n_red:
            r = n_blue + k
            u[r, X] = width - 1.0 - u[k, X]
            u[r, Y] = u[k, Y]
    for k in range(n_red):
        r = n_blue + k
        u[r, TEAM] = RED
        u[r, HX], u[r, HY] = -1.0, 0.0
        if mirror and k < n_blue:
            continue
        back, down = _slot(k, n_red)
        jx = (2.0 * uniform(rng) - 1.0) * jitter
        jy = (2.0 * uniform(rng) - 1.0) * jitter
        u[r, X] = cx + gap / 2.0 + back + jx
        u[r, Y] = cy + down + jy
