"""A 3v3 battle for the tests that play rules.tick frame by frame against a copy of it
(tests/test_bench_tick.py)."""

from __future__ import annotations

import numpy as np

from starcraft_rl.sim.battle import (
    N_EVENTS,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    place_units,
)
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()
RED_ATTACKS_AT = 40  # the frame from which red attacks (attack_from_red)


def three_against_three(seed: int, dice: int) -> list[np.ndarray]:
    """[u, ev, reach, dist, engine dice]: blue at random in one corner attacking red, red at random in
    the other walking toward blue's corner (walking, turning, collisions, then shots, bullets and
    deaths once red attacks too)."""
    rng = np.random.default_rng(seed)
    blue = [(float(x), float(y)) for x, y in rng.uniform(100, 300, (3, 2))]
    red = [(float(x), float(y)) for x, y in rng.uniform(400, 600, (3, 2))]
    u = place_units(blue, red, TABLE)
    for i in range(3):
        u[i, ORDER], u[i, ORDER_TARGET] = ORDER_ATTACK, 3 + i
        u[3 + i, ORDER], u[3 + i, ORDER_X], u[3 + i, ORDER_Y] = ORDER_MOVE, 150.0, 150.0
    n = u.shape[0]
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    return [u, np.zeros((n, N_EVENTS)), reach, dist, np.array([dice], dtype=np.uint64)]


def attack_from_red(u: np.ndarray) -> None:
    """Red's units attack blue's, unit for unit (at frame RED_ATTACKS_AT)."""
    for i in range(3):
        u[3 + i, ORDER], u[3 + i, ORDER_TARGET] = ORDER_ATTACK, i
