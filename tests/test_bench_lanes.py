"""benchmarks/lanes.py: its tick for many games side by side plays exactly rules.tick, and it is opt-in."""

from __future__ import annotations

import numpy as np
import pytest
from battles import RED_ATTACKS_AT, TABLE, attack_from_red, three_against_three

from benchmarks import lanes
from starcraft_rl.sim.battle import ALIVE
from starcraft_rl.sim.rules import CH_ALL
from starcraft_rl.sim.rules import tick as rules_tick

x86_64_only = pytest.mark.skipif(not lanes.X86_64, reason="the cycle counter is read on x86-64 only")


@x86_64_only
@pytest.mark.slow
def test_tick_lanes_plays_rules_tick_through_whole_battles():
    # five different battles side by side, frame by frame: walking, turning, collisions, shots,
    # bullets and deaths, each lane compared with rules.tick on its own battle. Battles 0, 3 and 7
    # end within 200 frames; in 1 and 5 units stand idle once their targets died (they stop).
    seeds = (0, 1, 3, 5, 7)
    games = [three_against_three(seed, 1000 + seed) for seed in seeds]
    n = games[0][0].shape[0]
    U, E, R, D, rng, S, CI, CHG = buf = lanes.lane_buffers(n, len(games))
    for g, (u, ev, reach, dist, dice) in enumerate(games):
        U[:, :, g], E[:, :, g], R[:, :, g], D[:, :, g], rng[g] = u.T, ev.T, reach, dist, dice[0]
    events = 0
    for frame in range(250):
        if frame == RED_ATTACKS_AT:
            for g in range(len(games)):
                for u in (games[g][0], U[:, :, g].T):  # the battle, and its lane (a view of U)
                    attack_from_red(u)
        # (a battle that has ended goes on ticking, in both)
        changed = [rules_tick(u, ev, TABLE, reach, dist, 1000.0, 1000.0, dice) for u, ev, reach, dist, dice in games]
        lanes.tick_lanes(*buf[:5], TABLE, 1000.0, 1000.0, S, CI, CHG, np.zeros(5, dtype=np.uint64))
        for g, (u, ev, reach, dist, dice) in enumerate(games):
            np.testing.assert_array_equal(U[:, :, g], u.T)
            np.testing.assert_array_equal(E[:, :, g], ev.T)
            np.testing.assert_array_equal(R[:, :, g], reach)
            np.testing.assert_array_equal(D[:, :, g], dist)
            assert rng[g] == dice[0] and CHG[g] == changed[g]
            events |= changed[g]
    ended = [seed for seed, (u, *_) in zip(seeds, games) if u[:3, ALIVE].sum() == 0 or u[3:, ALIVE].sum() == 0]
    assert events == CH_ALL and ended == [0, 3, 7]  # every kind of change happened


@x86_64_only
@pytest.mark.slow
def test_the_benchmark_checks_every_lane_against_rules_tick():
    # measure() raises if a lane's result differs from rules.tick's on a captured state
    r = lanes.measure(games=2, lanes=(1, 3), passes=1)
    assert r["states"] > 100 and r["scalar"] > 0
    for v in r["lanes"].values():
        assert 0 < sum(v[s] for s in lanes.STEPS) <= v["tick"]


def test_lanes_is_opt_in_under_benchmarks_run():
    from benchmarks import run

    assert "lanes" in run.benchmark_names() and "lanes" in run.OPT_IN
