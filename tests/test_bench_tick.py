"""benchmarks/tick.py: the step-by-step tick it times plays exactly rules.tick, and it is opt-in."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks import tick
from starcraft_rl.sim.battle import (
    ALIVE,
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
from starcraft_rl.sim.rules import CH_ALL
from starcraft_rl.sim.rules import tick as rules_tick
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()
x86_64_only = pytest.mark.skipif(not tick.X86_64, reason="the cycle counter is read on x86-64 only")


@x86_64_only
def test_the_tick_in_steps_plays_rules_tick_through_a_whole_battle():
    # three against three, each blue unit attacking a red one, red walking toward blue's corner,
    # then attacking: walking, turning, collisions, shots, bullets and deaths, frame by frame
    rng = np.random.default_rng(7)
    blue = [(float(x), float(y)) for x, y in rng.uniform(100, 300, (3, 2))]
    red = [(float(x), float(y)) for x, y in rng.uniform(400, 600, (3, 2))]
    u = place_units(blue, red, TABLE)
    n = u.shape[0]
    for i in range(3):
        u[i, ORDER], u[i, ORDER_TARGET] = ORDER_ATTACK, 3 + i
        u[3 + i, ORDER], u[3 + i, ORDER_X], u[3 + i, ORDER_Y] = ORDER_MOVE, 150.0, 150.0
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    ev = np.zeros((n, N_EVENTS))
    dice = np.array([12345], dtype=np.uint64)
    events = 0
    for frame in range(600):
        if frame == 40:
            for i in range(3):
                u[3 + i, ORDER], u[3 + i, ORDER_TARGET] = ORDER_ATTACK, i
        a = [x.copy() for x in (u, ev, reach, dist, dice)]
        changed = rules_tick(u, ev, TABLE, reach, dist, 1000.0, 1000.0, dice)
        cycles = np.zeros(5, dtype=np.uint64)
        assert tick._tick_in_steps(*a[:2], TABLE, *a[2:4], 1000.0, 1000.0, a[4], cycles) == changed
        for mine, theirs in zip(a, (u, ev, reach, dist, dice)):
            np.testing.assert_array_equal(mine, theirs)
        assert cycles.min() > 0
        events |= changed
        if u[:3, ALIVE].sum() == 0 or u[3:, ALIVE].sum() == 0:
            break
    assert events == CH_ALL and frame < 599  # every kind of change happened, and a side won


@x86_64_only
@pytest.mark.slow
def test_the_benchmark_checks_every_play_against_rules_tick():
    # measure() raises if a play of a captured state differs from rules.tick's
    r = tick.measure(games=2, passes=2)
    assert r["states"] > 100 and 0 < r["walking"] < r["states"]
    for (_, timing), v in r["rows"].items():
        assert v["tick"] > 0
        if timing == "in steps":
            assert 0 < sum(v[s] for s in tick.STEPS) <= v["tick"]


def test_tick_is_opt_in_under_benchmarks_run():
    from benchmarks import run

    assert "tick" in run.benchmark_names() and "tick" in run.OPT_IN
