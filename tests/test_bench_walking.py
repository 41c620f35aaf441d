"""benchmarks/walking.py: the bound on a walking-frames shortcut, on battles whose answer is plain."""

from __future__ import annotations

import numpy as np

from benchmarks import walking
from starcraft_rl.sim.battle import ORDER, ORDER_MOVE, ORDER_X, ORDER_Y, place_units
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()


def _bounds(blue, red, walkers):
    u = place_units(blue, red, TABLE)
    for i in walkers:
        u[i, ORDER], u[i, ORDER_X], u[i, ORDER_Y] = ORDER_MOVE, 0.0, 0.0
    n = u.shape[0]
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    return walking._bounds(u, dist, TABLE)


def test_units_touching_allow_no_jump_and_far_ones_allow_many():
    # a blue walker 18 px right of a friend: boxes 1 px apart, so no tick is sure to be free
    assert _bounds([(100.0, 100.0), (118.0, 100.0)], [(900.0, 100.0)], [1])[1] == 0
    # a lone walker 800 px from its enemy: the collision and range bounds are large, and red's
    # choice has no second enemy to swap with, so it sets no bound
    k, kc, kr, ka = _bounds([(100.0, 100.0)], [(900.0, 100.0)], [0])
    assert kc >= 80 and kr >= 70 and k == min(kc, kr, ka)


def test_a_near_tie_in_attack_closests_choice_allows_no_jump():
    # red's two enemies at 300 and 301 px: one tick could swap them
    _, _, _, ka = _bounds([(100.0, 100.0), (99.0, 160.0)], [(400.0, 100.0)], [0])
    assert ka == 0


def test_walking_is_opt_in_under_benchmarks_run():
    from benchmarks import run

    assert "walking" in run.benchmark_names() and "walking" in run.OPT_IN
