"""benchmarks/tick.py: the step-by-step tick it times plays exactly rules.tick, and it is opt-in."""

from __future__ import annotations

import numpy as np
import pytest
from battles import RED_ATTACKS_AT, TABLE, attack_from_red, three_against_three

from benchmarks import tick
from starcraft_rl.sim.battle import ALIVE
from starcraft_rl.sim.rules import CH_ALL
from starcraft_rl.sim.rules import tick as rules_tick

x86_64_only = pytest.mark.skipif(not tick.X86_64, reason="the cycle counter is read on x86-64 only")


@x86_64_only
def test_the_tick_in_steps_plays_rules_tick_through_a_whole_battle():
    # three against three, each blue unit attacking a red one, red walking toward blue's corner,
    # then attacking: walking, turning, collisions, shots, bullets and deaths, frame by frame
    u, ev, reach, dist, dice = three_against_three(7, 12345)
    events = 0
    for frame in range(600):
        if frame == RED_ATTACKS_AT:
            attack_from_red(u)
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
